// The page's copy of the mesh's connectivity: the brush's k-rings, the wireframe's edges, the
// smooth normals' incident faces and the picking's candidate triangles all come from it. Typed
// arrays in compressed-row form, because the 400k-vertex meshes have 800k triangles and arrays of
// arrays there cost seconds and hundreds of MB.

// Compressed rows: row v is items[offsets[v] .. offsets[v+1]).
function compressedRows(n, count, forEachPair) {
  const offsets = new Uint32Array(n + 1);
  forEachPair((row) => { offsets[row + 1]++; });
  for (let v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  const fill = offsets.slice(0, n);
  const items = new Uint32Array(offsets[n]);
  forEachPair((row, item) => { items[fill[row]++] = item; });
  return { offsets, items, count };
}

export class Topology {
  // n: vertex count; triangles: flat Uint32Array of vertex ids, 3 per triangle; polygons: optional
  // array of arrays (the file's faces) whose edges are the wireframe's, so that a quad mesh shows
  // its quads and not the triangulation's diagonals.
  constructor(n, triangles, polygons = null) {
    if (triangles.length % 3 !== 0) throw new Error('the triangle list is not a multiple of 3 long');
    for (let i = 0; i < triangles.length; ++i)
      if (!(triangles[i] < n)) throw new Error(`triangle corner ${i} names vertex ${triangles[i]} of ${n}`);
    this.n = n;
    this.triangles = triangles;
    const t = triangles.length / 3;
    this.vertexFaces = compressedRows(n, t, (add) => {
      for (let f = 0; f < t; ++f) {
        add(triangles[3 * f], f);
        add(triangles[3 * f + 1], f);
        add(triangles[3 * f + 2], f);
      }
    });
    // Edges, each once (a < b), from the polygons when given, else from the triangles.
    const edgeList = [];
    const addLoop = (ids, count, at) => {
      for (let i = 0; i < count; ++i) {
        const a = ids[at + i], b = ids[at + ((i + 1) % count)];
        if (a !== b) edgeList.push(a < b ? a : b, a < b ? b : a);
      }
    };
    if (polygons) for (const p of polygons) addLoop(p, p.length, 0);
    else for (let f = 0; f < t; ++f) addLoop(triangles, 3, 3 * f);
    this.edges = uniqueEdges(n, edgeList);
    // Vertex neighbours through the triangles' edges (the k-ring of a polygon mesh crosses its
    // diagonals too, as the library's triangulation does).
    const triEdges = polygons ? uniqueEdges(n, (() => {
      const l = [];
      for (let f = 0; f < t; ++f) for (let i = 0; i < 3; ++i) {
        const a = triangles[3 * f + i], b = triangles[3 * f + ((i + 1) % 3)];
        if (a !== b) l.push(a < b ? a : b, a < b ? b : a);
      }
      return l;
    })()) : this.edges;
    const m = triEdges.length / 2;
    this.neighbours = compressedRows(n, m, (add) => {
      for (let e = 0; e < m; ++e) {
        add(triEdges[2 * e], triEdges[2 * e + 1]);
        add(triEdges[2 * e + 1], triEdges[2 * e]);
      }
    });
    this._mark = new Uint32Array(n); // BFS visit stamps, so that a k-ring costs its size, not n
    this._stamp = 0;
  }

  // The vertices within k edges of the seeds (k = 0: the seeds), in BFS order.
  kRing(seeds, k) {
    if (++this._stamp === 0xffffffff) { this._mark.fill(0); this._stamp = 1; }
    const stamp = this._stamp, mark = this._mark;
    const { offsets, items } = this.neighbours;
    const out = [];
    for (const s of seeds) if (mark[s] !== stamp) { mark[s] = stamp; out.push(s); }
    let begin = 0;
    for (let ring = 0; ring < k; ++ring) {
      const end = out.length;
      for (let i = begin; i < end; ++i) {
        const v = out[i];
        for (let j = offsets[v]; j < offsets[v + 1]; ++j) {
          const w = items[j];
          if (mark[w] !== stamp) { mark[w] = stamp; out.push(w); }
        }
      }
      begin = end;
    }
    return out;
  }

  // The mean edge length at the given positions (the brush circle's unit).
  meanEdgeLength(positions) {
    const e = this.edges;
    const m = e.length / 2;
    if (m === 0) return 0;
    const step = Math.max(1, Math.floor(m / 20000)); // a sample is enough for a radius
    let sum = 0, count = 0;
    for (let i = 0; i < m; i += step) {
      const a = 3 * e[2 * i], b = 3 * e[2 * i + 1];
      sum += Math.hypot(positions[a] - positions[b], positions[a + 1] - positions[b + 1], positions[a + 2] - positions[b + 2]);
      ++count;
    }
    return sum / count;
  }
}

// The faces of a polygon mesh from the server's triangles and face sizes (doc/studio.md, face
// sizes frame): a face of k corners is the next k - 2 triangles, the fan (c0, c_i, c_i+1), so its
// loop is c0, c1, then the third corner of each of its triangles.
export function fanLoops(triangles, sizes) {
  const loops = [];
  let t = 0;
  for (const k of sizes) {
    if (k < 3 || 3 * (t + k - 2) > triangles.length) throw new Error(`the face sizes do not match the ${triangles.length / 3} triangles`);
    const loop = [triangles[3 * t], triangles[3 * t + 1]];
    for (let i = 0; i < k - 2; ++i, ++t) loop.push(triangles[3 * t + 2]);
    loops.push(loop);
  }
  if (3 * t !== triangles.length) throw new Error(`the face sizes cover ${t} of the ${triangles.length / 3} triangles`);
  return loops;
}

// Sorts the (a, b) pairs by a then b with a counting sort on a, and drops repeats.
function uniqueEdges(n, list) {
  const m = list.length / 2;
  const rows = compressedRows(n, m, (add) => { for (let e = 0; e < m; ++e) add(list[2 * e], list[2 * e + 1]); });
  const out = new Uint32Array(list.length);
  let k = 0;
  for (let a = 0; a < n; ++a) {
    const row = rows.items.subarray(rows.offsets[a], rows.offsets[a + 1]).sort();
    for (let i = 0; i < row.length; ++i)
      if (i === 0 || row[i] !== row[i - 1]) { out[k++] = a; out[k++] = row[i]; }
  }
  return out.slice(0, k);
}

// Smooth vertex normals, recomputed for a set of moved vertices only and in slices of bounded
// time, so that a 400k-vertex frame never holds the main thread for a whole normal pass: a moved
// vertex dirties the normals of its incident triangles' corners.
export class NormalUpdater {
  constructor(topology, positions, normals) {
    this.topo = topology;
    this.positions = positions;
    this.normals = normals;
    this.dirty = new Uint8Array(topology.n);
    this.queue = new Uint32Array(topology.n);
    this.head = 0;
    this.count = 0;
    this.min = Infinity; // the range of normals written since the last upload
    this.max = -1;
  }

  // Marks vertices first..first+count-1 moved.
  markRun(first, count) {
    const { offsets, items } = this.topo.vertexFaces;
    const tris = this.topo.triangles;
    for (let v = first; v < first + count; ++v)
      for (let j = offsets[v]; j < offsets[v + 1]; ++j) {
        const f = 3 * items[j];
        this._push(tris[f]); this._push(tris[f + 1]); this._push(tris[f + 2]);
      }
  }

  markAll() {
    this.dirty.fill(1);
    for (let v = 0; v < this.topo.n; ++v) this.queue[v] = v;
    this.head = 0;
    this.count = this.topo.n;
  }

  // A ring buffer: each vertex is queued at most once while dirty, so n slots always suffice.
  _push(v) {
    if (this.dirty[v]) return;
    this.dirty[v] = 1;
    let at = this.head + this.count++;
    if (at >= this.queue.length) at -= this.queue.length;
    this.queue[at] = v;
  }

  get pending() { return this.count; }

  // Recomputes queued normals until the queue is empty or budgetMs has passed; returns true when
  // something was written.
  run(budgetMs) {
    if (this.count === 0) return false;
    const t0 = performance.now();
    const P = this.positions, N = this.normals, tris = this.topo.triangles;
    const { offsets, items } = this.topo.vertexFaces;
    const size = this.queue.length;
    while (this.count > 0) {
      for (let batch = Math.min(this.count, 2048); batch > 0; --batch) {
        const v = this.queue[this.head];
        if (++this.head === size) this.head = 0;
        --this.count;
        this.dirty[v] = 0;
        let nx = 0, ny = 0, nz = 0;
        for (let j = offsets[v]; j < offsets[v + 1]; ++j) {
          const f = 3 * items[j];
          const a = 3 * tris[f], b = 3 * tris[f + 1], c = 3 * tris[f + 2];
          const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
          const wx = P[c] - P[a], wy = P[c + 1] - P[a + 1], wz = P[c + 2] - P[a + 2];
          // area-weighted: the unnormalised cross product
          nx += uy * wz - uz * wy; ny += uz * wx - ux * wz; nz += ux * wy - uy * wx;
        }
        const len = Math.hypot(nx, ny, nz) || 1;
        N[3 * v] = nx / len; N[3 * v + 1] = ny / len; N[3 * v + 2] = nz / len;
        if (v < this.min) this.min = v;
        if (v > this.max) this.max = v;
      }
      if (performance.now() - t0 > budgetMs) break;
    }
    return true;
  }

  // The range of normal components written since the last call, or null.
  takeRange() {
    if (this.max < 0) return null;
    const r = { start: 3 * this.min, count: 3 * (this.max - this.min + 1) };
    this.min = Infinity;
    this.max = -1;
    return r;
  }
}

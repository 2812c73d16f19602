// The page's protocol decoding and topology, in Node (node --test): the frames the server sends
// (doc/studio.md, "Binary frames"), the brush's k-rings, edges and normals, the polygon faces'
// loops of the wireframe, and the rigidity overlay's colour map.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decodeFrame, applyFrame, encodeFrame, FRAME_POSITIONS_F32, FRAME_POSITIONS_F64, FRAME_TRIANGLES, FRAME_SELECTION, FRAME_RIGIDITY, FRAME_FACE_SIZES } from '../protocol.js';
import { Topology, NormalUpdater, fanLoops } from '../topology.js';
import { RAMP, clampValue, rampColour } from '../colour_map.js';

// A frame written byte by byte as doc/studio.md lays it out, independently of encodeFrame.
function handFrame(kind, update, n, runs, bytesPer) {
  const parts = [];
  const u32 = (x) => { const b = Buffer.alloc(4); b.writeUInt32LE(x); parts.push(b); };
  u32(kind); u32(update); u32(n); u32(runs.length);
  for (const r of runs) {
    const perItem = kind === FRAME_SELECTION || kind === FRAME_RIGIDITY || kind === FRAME_FACE_SIZES ? 1 : 3;
    u32(r.first); u32(r.values.length / perItem);
    for (const v of r.values) {
      const b = Buffer.alloc(bytesPer);
      if (kind === FRAME_POSITIONS_F64) b.writeDoubleLE(v);
      else if (kind === FRAME_POSITIONS_F32 || kind === FRAME_RIGIDITY) b.writeFloatLE(v);
      else b.writeUInt32LE(v);
      parts.push(b);
    }
  }
  const all = Buffer.concat(parts);
  return all.buffer.slice(all.byteOffset, all.byteOffset + all.length);
}

test('a positions frame with two runs lands in the right vertices', () => {
  const buf = handFrame(FRAME_POSITIONS_F32, 7, 6, [{ first: 1, values: [1, 2, 3, 4, 5, 6] }, { first: 5, values: [-1, -2, -3] }], 4);
  const f = decodeFrame(buf);
  assert.equal(f.kind, FRAME_POSITIONS_F32);
  assert.equal(f.update, 7);
  assert.equal(f.vertices, 6);
  const target = new Float32Array(18).fill(9);
  const touched = [];
  const range = applyFrame(f, target, (first, count) => touched.push([first, count]));
  assert.deepEqual(Array.from(target), [9, 9, 9, 1, 2, 3, 4, 5, 6, 9, 9, 9, 9, 9, 9, -1, -2, -3]);
  assert.deepEqual(range, [1, 6]);
  assert.deepEqual(touched, [[1, 2], [5, 1]]);
});

test('f64 positions keep every bit, and the views are in place (no copy)', () => {
  const values = [Math.PI, -1 / 3, 1e-300, 2 ** 52 + 1, -0, 5e-324];
  const buf = handFrame(FRAME_POSITIONS_F64, 1, 2, [{ first: 0, values }], 8);
  const f = decodeFrame(buf);
  assert.equal(f.runs[0].data.buffer, buf);
  assert.deepEqual(Array.from(f.runs[0].data), values);
  assert.ok(Object.is(f.runs[0].data[4], -0));
});

test('triangles and selection codes decode as integers', () => {
  const t = decodeFrame(handFrame(FRAME_TRIANGLES, 0, 2, [{ first: 0, values: [0, 1, 2, 2, 1, 70000] }], 4));
  assert.deepEqual(Array.from(t.runs[0].data), [0, 1, 2, 2, 1, 70000]);
  const s = decodeFrame(handFrame(FRAME_SELECTION, 0, 4, [{ first: 2, values: [1, 65] }], 4));
  const codes = new Uint8Array(4);
  applyFrame(s, codes);
  assert.deepEqual(Array.from(codes), [0, 0, 1, 65]);
});

test('rigidity errors decode as one float per vertex, face sizes as one integer per face', () => {
  const r = decodeFrame(handFrame(FRAME_RIGIDITY, 5, 3, [{ first: 0, values: [0, 0.25, 3] }], 4));
  assert.equal(r.kind, FRAME_RIGIDITY);
  assert.equal(r.update, 5);
  const errors = new Float32Array(3);
  applyFrame(r, errors);
  assert.deepEqual(Array.from(errors), [0, 0.25, 3]);
  const s = decodeFrame(handFrame(FRAME_FACE_SIZES, 0, 2, [{ first: 0, values: [4, 5] }], 4));
  const sizes = new Uint32Array(2);
  applyFrame(s, sizes);
  assert.deepEqual(Array.from(sizes), [4, 5]);
});

test('encodeFrame writes what decodeFrame reads, byte for byte as the layout says', () => {
  const runs = [{ first: 3, values: [0.5, 1.5, 2.5] }];
  const a = Buffer.from(encodeFrame(FRAME_POSITIONS_F32, 9, 4, runs));
  const b = Buffer.from(handFrame(FRAME_POSITIONS_F32, 9, 4, runs, 4));
  assert.ok(a.equals(b));
});

test('malformed frames are refused with the reason', () => {
  assert.throws(() => decodeFrame(new ArrayBuffer(8)), /shorter than its header/);
  assert.throws(() => decodeFrame(handFrame(9, 0, 1, [], 4)), /unknown kind 9/);
  const overflow = handFrame(FRAME_POSITIONS_F32, 0, 2, [{ first: 1, values: [1, 2, 3, 4, 5, 6] }], 4);
  assert.throws(() => decodeFrame(overflow), /covers items 1\.\.2 of 2/);
  const cut = handFrame(FRAME_POSITIONS_F32, 0, 2, [{ first: 0, values: [1, 2, 3] }], 4).slice(0, 30);
  assert.throws(() => decodeFrame(cut), /cut in the values of run 0/);
  const trailing = Buffer.concat([Buffer.from(handFrame(FRAME_SELECTION, 0, 1, [], 4)), Buffer.alloc(4)]);
  assert.throws(() => decodeFrame(trailing.buffer.slice(trailing.byteOffset, trailing.byteOffset + trailing.length)), /4 bytes after its last run/);
  // A run count that claims more runs than the bytes hold.
  const lying = Buffer.from(handFrame(FRAME_SELECTION, 0, 1, [], 4));
  lying.writeUInt32LE(1000, 12);
  assert.throws(() => decodeFrame(lying.buffer.slice(lying.byteOffset, lying.byteOffset + 16)), /cut in run 0 of 1000/);
  // first + count wrapping around 2^32 is no way past the check.
  const wrap = Buffer.from(handFrame(FRAME_SELECTION, 0, 4, [{ first: 1, values: [1] }], 4));
  wrap.writeUInt32LE(0xffffffff, 16);
  assert.throws(() => decodeFrame(wrap.buffer.slice(wrap.byteOffset, wrap.byteOffset + wrap.length)), /covers items/);
});

// A k x k grid of vertices, two triangles per square.
function grid(k) {
  const tris = [];
  const id = (i, j) => i * k + j;
  for (let i = 0; i + 1 < k; ++i) for (let j = 0; j + 1 < k; ++j) tris.push(id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i + 1, j)); // counter-clockwise seen from +z
  const P = new Float32Array(3 * k * k);
  for (let i = 0; i < k; ++i) for (let j = 0; j < k; ++j) P.set([j, i, 0], 3 * id(i, j));
  return { topo: new Topology(k * k, Uint32Array.from(tris)), P, id };
}

test('k-rings grow by one edge per ring, and each vertex comes once', () => {
  const { topo, id } = grid(5);
  assert.deepEqual(topo.kRing([id(2, 2)], 0), [id(2, 2)]);
  const r1 = topo.kRing([id(2, 2)], 1).sort((a, b) => a - b);
  // The triangulation's diagonals go (i, j)-(i+1, j+1): six neighbours.
  assert.deepEqual(r1, [id(1, 1), id(1, 2), id(2, 1), id(2, 2), id(2, 3), id(3, 2), id(3, 3)].sort((a, b) => a - b));
  assert.equal(topo.kRing([id(2, 2)], 2).length, 19);
  assert.equal(topo.kRing([id(2, 2)], 10).length, 25);
  assert.equal(new Set(topo.kRing([id(0, 0), id(0, 1)], 3)).size, topo.kRing([id(0, 0), id(0, 1)], 3).length);
});

test('edges are unique and counted as the Euler formula says', () => {
  const { topo } = grid(5);
  // A triangulated k x k grid: 3(k-1)^2 + 2(k-1) edges.
  assert.equal(topo.edges.length / 2, 3 * 16 + 8);
  const keys = new Set();
  for (let e = 0; e < topo.edges.length; e += 2) { assert.ok(topo.edges[e] < topo.edges[e + 1]); keys.add(topo.edges[e] * 100 + topo.edges[e + 1]); }
  assert.equal(keys.size, topo.edges.length / 2);
  assert.equal(Math.round(topo.meanEdgeLength(grid(5).P) * 1e6) / 1e6, Math.round(((40 + 16 * Math.SQRT2) / 56) * 1e6) / 1e6);
});

test('a corner index past the vertex count is refused', () => {
  assert.throws(() => new Topology(3, Uint32Array.from([0, 1, 3])), /names vertex 3 of 3/);
});

test('incremental normals equal a full recomputation after a partial move', () => {
  const { topo, P, id } = grid(5);
  const N = new Float32Array(P.length);
  const nu = new NormalUpdater(topo, P, N);
  nu.markAll();
  nu.run(1000);
  assert.deepEqual(nu.takeRange(), { start: 0, count: 75 });
  for (let v = 0; v < 25; ++v) assert.deepEqual(Array.from(N.subarray(3 * v, 3 * v + 3)), [0, 0, 1]);
  // Lift the centre vertex: the normals of it and its neighbours tilt, the rest stay.
  P[3 * id(2, 2) + 2] = 1;
  nu.markRun(id(2, 2), 1);
  assert.equal(nu.pending, 7);
  nu.run(1000);
  const full = new Float32Array(P.length);
  const fresh = new NormalUpdater(topo, P, full);
  fresh.markAll();
  fresh.run(1000);
  for (let i = 0; i < P.length; ++i) assert.ok(Math.abs(N[i] - full[i]) < 1e-6, `component ${i}`);
  assert.ok(N[3 * id(2, 1)] < -0.1); // the left neighbour leans left, away from the bump
  assert.deepEqual(nu.takeRange(), { start: 3 * id(1, 1), count: 3 * (id(3, 3) - id(1, 1) + 1) });
});

test('a time-sliced normal pass resumes where it stopped', () => {
  const { topo, P } = grid(60); // more vertices than one batch
  const N = new Float32Array(P.length);
  const nu = new NormalUpdater(topo, P, N);
  nu.markAll();
  let slices = 0;
  while (nu.pending) { nu.run(0); ++slices; } // a zero budget: one batch per call
  assert.ok(slices > 1);
  for (let v = 0; v < topo.n; ++v) assert.equal(N[3 * v + 2], 1);
});

test('a polygon mesh\'s wireframe has its faces\' edges, not the fans\' diagonals', () => {
  // A quad 0 1 4 3 and a pentagon 1 2 5 7 4 on a strip, as the server fans them from their first corner.
  const triangles = Uint32Array.from([0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 7, 1, 7, 4]);
  const loops = fanLoops(triangles, [4, 5]);
  assert.deepEqual(loops, [[0, 1, 4, 3], [1, 2, 5, 7, 4]]);
  const topo = new Topology(8, triangles, loops);
  const edges = [];
  for (let e = 0; e < topo.edges.length; e += 2) edges.push(`${topo.edges[e]}-${topo.edges[e + 1]}`);
  assert.deepEqual(edges.sort(), ['0-1', '0-3', '1-2', '1-4', '2-5', '3-4', '4-7', '5-7']);
  // The brush still crosses the diagonals (the library deforms the triangulation).
  assert.ok(topo.kRing([0], 1).includes(4));
  assert.throws(() => fanLoops(triangles, [4, 4]), /cover 4 of the 5 triangles/);
  assert.throws(() => fanLoops(triangles, [4, 9]), /do not match/);
  assert.throws(() => fanLoops(triangles, [2, 5]), /do not match/);
});

test('the rigidity ramp runs from the surface colour at 0 to red at the clamp', () => {
  const out = new Float32Array(6);
  rampColour(0, 0.1, out, 0);
  assert.deepEqual(Array.from(out.subarray(0, 3)), RAMP[0].map(Math.fround));
  rampColour(0.5, 0.1, out, 3); // above the clamp: the last stop
  assert.deepEqual(Array.from(out.subarray(3, 6)), RAMP.at(-1).map(Math.fround));
  rampColour(0.05, 0.1, out, 0); // half way: between the second and third stops
  for (let c = 0; c < 3; ++c) assert.ok(Math.abs(out[c] - (RAMP[1][c] + RAMP[2][c]) / 2) < 1e-6);
  rampColour(1, 0, out, 0); // a rigid shape (clamp 0): everything at the first stop
  assert.deepEqual(Array.from(out.subarray(0, 3)), RAMP[0].map(Math.fround));
  // The clamp: the 95th percentile of the positive errors; the zeros outside the region do not count.
  const errors = new Float32Array(300);
  for (let i = 0; i < 100; ++i) errors[200 + i] = i + 1;
  assert.equal(clampValue(errors), 96);
  assert.equal(clampValue(new Float32Array(5)), 0);
});

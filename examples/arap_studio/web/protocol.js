// The studio protocol's binary frames (doc/studio.md, "Binary frames"), decoded without copies:
// each run's values are a typed-array view on the received buffer, which the page copies straight
// into the BufferGeometry's Float32Array with one set().

export const FRAME_POSITIONS_F32 = 1;
export const FRAME_POSITIONS_F64 = 2;
export const FRAME_TRIANGLES = 4;  // n is the number of triangles, runs of triangles (3 u32 each)
export const FRAME_SELECTION = 5;  // one u32 code per vertex
export const FRAME_RIGIDITY = 6;   // one f32 rigidity error per vertex
export const FRAME_FACE_SIZES = 7; // n is the number of faces, one u32 (its corners) per face

const HEADER_BYTES = 16;
const RUN_HEADER_BYTES = 8;

const littleEndian = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

function layout(kind) {
  switch (kind) {
    case FRAME_POSITIONS_F32: return { components: 3, bytes: 4, Array: Float32Array };
    case FRAME_POSITIONS_F64: return { components: 3, bytes: 8, Array: Float64Array };
    case FRAME_TRIANGLES: return { components: 3, bytes: 4, Array: Uint32Array };
    case FRAME_SELECTION: return { components: 1, bytes: 4, Array: Uint32Array };
    case FRAME_RIGIDITY: return { components: 1, bytes: 4, Array: Float32Array };
    case FRAME_FACE_SIZES: return { components: 1, bytes: 4, Array: Uint32Array };
    default: return null;
  }
}

// Reads a frame's header and runs. Throws an Error with the reason on a frame that does not parse
// (a server bug, never something to render half of).
export function decodeFrame(buffer) {
  if (!(buffer instanceof ArrayBuffer)) throw new Error('a binary frame must be an ArrayBuffer');
  if (buffer.byteLength < HEADER_BYTES) throw new Error(`binary frame of ${buffer.byteLength} bytes, shorter than its header`);
  const view = new DataView(buffer);
  const kind = view.getUint32(0, true);
  const update = view.getUint32(4, true);
  const vertices = view.getUint32(8, true);
  const runCount = view.getUint32(12, true);
  const l = layout(kind);
  if (!l) throw new Error(`binary frame of unknown kind ${kind}`);
  const runs = [];
  let at = HEADER_BYTES;
  for (let r = 0; r < runCount; ++r) {
    if (at + RUN_HEADER_BYTES > buffer.byteLength) throw new Error(`binary frame cut in run ${r} of ${runCount}`);
    const first = view.getUint32(at, true);
    const count = view.getUint32(at + 4, true);
    at += RUN_HEADER_BYTES;
    if (first + count > vertices || first + count < first)
      throw new Error(`binary frame run ${r} covers items ${first}..${first + count - 1} of ${vertices}`);
    const values = count * l.components;
    const bytes = values * l.bytes;
    if (at + bytes > buffer.byteLength) throw new Error(`binary frame cut in the values of run ${r}`);
    let data;
    if (littleEndian && at % l.bytes === 0) data = new l.Array(buffer, at, values);
    else {
      // A big-endian machine or a misaligned run: read value by value.
      data = new l.Array(values);
      for (let i = 0; i < values; ++i) {
        const o = at + i * l.bytes;
        data[i] = l.bytes === 8 ? view.getFloat64(o, true) : l.Array === Float32Array ? view.getFloat32(o, true) : view.getUint32(o, true);
      }
    }
    runs.push({ first, count, data });
    at += bytes;
  }
  if (at !== buffer.byteLength) throw new Error(`binary frame has ${buffer.byteLength - at} bytes after its last run`);
  return { kind, update, vertices, runs };
}

// Copies a decoded frame into target (n * components values); returns the range of vertices
// written as [min, max + 1), or null for a frame without runs.
export function applyFrame(frame, target, onRun) {
  const c = layout(frame.kind).components;
  let lo = Infinity, hi = -1;
  for (const run of frame.runs) {
    target.set(run.data, run.first * c);
    if (onRun) onRun(run.first, run.count);
    if (run.first < lo) lo = run.first;
    if (run.first + run.count > hi) hi = run.first + run.count;
  }
  return hi < 0 ? null : [lo, hi];
}

// Builds a frame (the tests' and the mock's side of the same layout): runs is a list of
// {first, values} with values an array of count * components numbers.
export function encodeFrame(kind, update, vertices, runs) {
  const l = layout(kind);
  if (!l) throw new Error(`unknown frame kind ${kind}`);
  let bytes = HEADER_BYTES;
  for (const r of runs) bytes += RUN_HEADER_BYTES + r.values.length * l.bytes;
  const buffer = new ArrayBuffer(bytes);
  const view = new DataView(buffer);
  view.setUint32(0, kind, true);
  view.setUint32(4, update, true);
  view.setUint32(8, vertices, true);
  view.setUint32(12, runs.length, true);
  let at = HEADER_BYTES;
  for (const r of runs) {
    if (r.values.length % l.components) throw new Error('a run holds a whole number of vertices');
    view.setUint32(at, r.first, true);
    view.setUint32(at + 4, r.values.length / l.components, true);
    at += RUN_HEADER_BYTES;
    for (const v of r.values) {
      if (l.bytes === 8) view.setFloat64(at, v, true);
      else if (l.Array === Float32Array) view.setFloat32(at, v, true);
      else view.setUint32(at, v, true);
      at += l.bytes;
    }
  }
  return buffer;
}

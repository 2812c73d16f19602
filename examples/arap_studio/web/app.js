// The page's shared state: `app`, which the modules read and write and which the browser tests and
// the benchmark read as window.studio; the element lookup `$`; and the messages in the page's
// corner (toasts), which every concern raises. It imports nothing, so it is whole before any other
// module's code runs.
export const $ = (id) => document.getElementById(id);

export const app = {
  ws: null,
  token: new URLSearchParams(location.search).get('token') || '',
  nextId: 1,
  pending: new Map(), // message id -> what it was, for the error messages
  mesh: null,         // the server's mesh message
  n: 0,
  topo: null,
  geometry: null,
  surface: null,
  wire: null,
  normals: null,
  codes: null,        // Uint8Array of selection codes (the server's)
  preview: null,      // the codes shown during a stroke (the server's plus the stroke)
  groups: 0,
  groupInfo: [],      // the state's groups: {vertices, matrix, center}
  groupCounts: [],
  activeGroup: -1,
  pivots: [],         // per group: an Object3D at matrix * rest centroid
  pivotRest: [],      // per group: the translation to the rest centroid (Matrix4)
  nextStroke: 1,
  dirtyGroups: new Set(),
  settings: {},
  undo: 0,
  redo: 0,
  tool: 'brush',
  brush: 'roi',
  k: 2,
  smooth: true,
  update: 0,
  status: null,
  needsRender: true,
  positionRange: null, // [lo, hi) vertices written since the last upload
  colourDirty: false,
  meanEdge: 0,
  // measurements (the overlay and the benchmark read them)
  stats: {
    frames: 0,
    pageMs: 0,            // decode + upload + draw of the last positions update
    decodeMs: 0,
    latencies: [],        // input event -> the end of the draw of the first frame that shows it (ms)
    pageMsAll: [],
    longTasks: [],        // the longtask observer's durations (tasks over 50 ms)
    longestTask: 0,
    updatesShown: 0,
  },
};
window.studio = app; // the browser tests and the benchmark read the page's state from here

// Messages in the page.
export function toast(kind, title, detail) {
  const t = document.createElement('div');
  t.className = 'toast ' + kind;
  const b = document.createElement('b');
  b.textContent = title;
  t.appendChild(b);
  if (detail) t.appendChild(document.createTextNode(detail));
  $('toasts').appendChild(t);
  setTimeout(() => t.remove(), kind === 'error' ? 9000 : 4000);
  if (kind === 'error') (app.errors ||= []).push(`${title}: ${detail || ''}`);
}

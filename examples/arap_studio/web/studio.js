// ARAP Studio's page. The server deforms and is authoritative; the page paints selections, moves
// the groups' gizmos, sends their transforms at most once per animation frame, and draws the
// positions the server sends (doc/studio.md). Nothing here blocks the main thread for long: binary
// frames are copied straight into the geometry's Float32Array, and smooth normals are recomputed
// for the moved vertices only, in time slices.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { decodeFrame, applyFrame, FRAME_POSITIONS_F32, FRAME_POSITIONS_F64, FRAME_TRIANGLES, FRAME_SELECTION } from './protocol.js';
import { Topology, NormalUpdater } from './topology.js';

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------------------------------------
// Colours: the region outside the ROI, the fixed ring (outside the ROI, next to it: the boundary
// condition), the ROI, and one colour per control group.
const COLOUR_OUTSIDE = new THREE.Color('#aeb4be');
const COLOUR_FIXED = new THREE.Color('#5a78a8');
const COLOUR_ROI = new THREE.Color('#e8b931');
const GROUP_COLOURS = ['#e4572e', '#2fb36d', '#9b5de5', '#00a6d6', '#f15bb5', '#ff9f1c', '#7fb800', '#c0392b', '#1abc9c', '#8e7dbe']
  .map((c) => new THREE.Color(c));
const groupColour = (g) => GROUP_COLOURS[g % GROUP_COLOURS.length];
const cssColour = (c) => '#' + c.getHexString();

// Selection codes (doc/studio.md, "state"): 0 outside the ROI, 1 in the ROI, 2 + g control of group g.
const CODE_OUTSIDE = 0, CODE_ROI = 1, CODE_CONTROL0 = 2;

// ---------------------------------------------------------------------------------------------
// The scene.
const canvas = $('canvas');
// Multisampling quadruples the fragments; on a GPU that is free, on the software renderer that
// headless chromium falls back to (SwiftShader) it costs more than half of each frame, so it is off
// there (and with ?antialias=0).
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}
const antialias = new URLSearchParams(location.search).get('antialias') !== '0' && !softwareRenderer();
const renderer = new THREE.WebGLRenderer({ canvas, antialias, preserveDrawingBuffer: false });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setClearColor(0x000000, 0); // the viewport's CSS gradient shows through
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
camera.position.set(0, 0, 3);
scene.add(camera);
scene.add(new THREE.HemisphereLight(0xf2f4ff, 0x40352a, 1.4));
const headLight = new THREE.DirectionalLight(0xffffff, 1.9);
headLight.position.set(0.6, 0.8, 1);
camera.add(headLight); // a light that follows the view, as mesh viewers have
camera.add(headLight.target);

// OrbitControls takes the camera's up vector when it is made: a new mesh with another up axis
// gets new controls.
let orbit = null;
function makeOrbit() {
  const target = orbit ? orbit.target.clone() : new THREE.Vector3();
  if (orbit) orbit.dispose();
  orbit = new OrbitControls(camera, canvas);
  orbit.target.copy(target);
  orbit.enableDamping = false; // a damped camera would keep re-rendering after the hand stops
  orbit.screenSpacePanning = true;
  orbit.mouseButtons = { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.PAN };
  orbit.addEventListener('change', () => { app.needsRender = true; });
}
makeOrbit();

const gizmo = new TransformControls(camera, canvas);
gizmo.setSize(0.9);
scene.add(gizmo.getHelper());
gizmo.addEventListener('dragging-changed', (e) => {
  orbit.enabled = !e.value;
  if (e.value) onGizmoDragStart();
  else onGizmoReleased();
});
gizmo.addEventListener('objectChange', () => {
  if (app.activeGroup >= 0) markTransformDirty(app.activeGroup);
});

const app = {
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
// Client coordinates of a world point, and of a vertex or a group's pivot (the tests aim the mouse).
app.toClient = (p) => {
  const r = canvas.getBoundingClientRect();
  const q = p.clone().project(camera);
  return { x: r.left + (q.x + 1) / 2 * r.width, y: r.top + (1 - q.y) / 2 * r.height, visible: q.z > -1 && q.z < 1 };
};
app.vertexClient = (v) => app.toClient(new THREE.Vector3().fromArray(app.geometry.attributes.position.array, 3 * v));
app.pivotClient = (g) => app.toClient(app.pivots[g].getWorldPosition(new THREE.Vector3()));
app.pickAt = (x, y) => pick(x, y);
app.send = (msg, what) => send(msg, what);
app._render = () => renderer.render(scene, camera);

// The measurements' lists keep the last 10,000 values: a long session does not grow them forever.
function keep(list, value) {
  if (list.length >= 10000) list.splice(0, list.length - 9999);
  list.push(value);
}

// ---------------------------------------------------------------------------------------------
// Connection.
function connect() {
  const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const url = `${proto}//${location.host}/ws` + (app.token ? `?token=${encodeURIComponent(app.token)}` : '');
  const ws = new WebSocket(url);
  ws.binaryType = 'arraybuffer';
  app.ws = ws;
  setConn('connecting', 'connecting…');
  ws.onopen = () => { setConn('on', 'connected'); $('banner').hidden = true; send({ type: 'hello' }); };
  ws.onclose = (e) => {
    setConn('off', 'offline');
    const why = e.code === 1006 ? 'the connection was refused or dropped' : `code ${e.code}${e.reason ? ': ' + e.reason : ''}`;
    showBanner(`Disconnected from the studio server (${why}). Is arap_studio still running, and is the address's token right?`);
  };
  ws.onmessage = (e) => {
    if (typeof e.data === 'string') onJson(e.data);
    else onBinary(e.data);
  };
}

function setConn(cls, text) {
  const c = $('conn');
  c.className = 'conn ' + (cls === 'on' ? 'on' : cls === 'off' ? 'off' : '');
  c.textContent = text;
}

function showBanner(text) {
  const b = $('banner');
  b.textContent = text;
  const again = document.createElement('button');
  again.textContent = 'Reconnect';
  again.onclick = () => connect();
  b.appendChild(again);
  b.hidden = false;
}

// Sends a message; `what` names it in an error toast ("Loading the selection").
function send(msg, what) {
  if (!app.ws || app.ws.readyState !== WebSocket.OPEN) {
    if (what) toast('error', `${what}: not connected to the server`);
    return -1;
  }
  const id = app.nextId++;
  msg.id = id;
  if (what) app.pending.set(id, what);
  app.ws.send(JSON.stringify(msg));
  return id;
}

function onJson(text) {
  let m;
  try { m = JSON.parse(text); } catch (err) { toast('error', 'The server sent a message that is not JSON', String(err)); return; }
  const what = m.id !== undefined ? app.pending.get(m.id) : undefined;
  if (m.id !== undefined) app.pending.delete(m.id);
  switch (m.type) {
    case 'mesh': onMesh(m); break;
    case 'state': onState(m); break;
    case 'status': onStatus(m); break;
    case 'error': toast('error', what ? `${what} failed` : 'The server refused a request', m.message); break;
    case 'file': onFile(m, what); break;
    case 'ok': if (what) toast('ok', `${what}: done`); break;
    default: break; // a newer server's message: nothing to do with it
  }
}

function onBinary(buffer) {
  const t0 = performance.now();
  let frame;
  try { frame = decodeFrame(buffer); } catch (err) { toast('error', 'A binary frame from the server does not parse', err.message); return; }
  if (frame.kind === FRAME_TRIANGLES) { if (app.mesh && frame.vertices === app.mesh.triangles) buildMesh(frame); return; }
  if (!app.geometry || frame.vertices !== app.n) return; // a frame of a mesh we no longer show
  if (frame.kind === FRAME_POSITIONS_F32) {
    const pos = app.geometry.attributes.position;
    const range = applyFrame(frame, pos.array, app.smooth ? (first, count) => app.normals.markRun(first, count) : null);
    if (range) {
      app.positionRange = app.positionRange ? [Math.min(app.positionRange[0], range[0]), Math.max(app.positionRange[1], range[1])] : range;
    }
    app.update = frame.update;
    app.pendingShow = true;
    app.stats.decodeMs = performance.now() - t0;
  } else if (frame.kind === FRAME_SELECTION) {
    applyFrame(frame, app.codes);
    if (!stroke.active) app.preview.set(app.codes);
    app.colourDirty = true;
    refreshGroups();
  } else if (frame.kind === FRAME_POSITIONS_F64) {
    app.lastF64 = frame; // get_positions: the tests read it
  }
}

// ---------------------------------------------------------------------------------------------
// The mesh.
// The mesh message announces the triangles frame that follows; the geometry is built from both.
function onMesh(m) {
  disposeMesh();
  app.mesh = m;
  app.n = m.vertices;
  fillSettingsChoices(m);
}

function buildMesh(trianglesFrame) {
  const m = app.mesh;
  const t0 = performance.now();
  const faces = new Uint32Array(3 * m.triangles);
  applyFrame(trianglesFrame, faces);
  app.topo = new Topology(app.n, faces);
  const geometry = new THREE.BufferGeometry();
  const positions = new THREE.BufferAttribute(new Float32Array(3 * app.n), 3);
  positions.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', positions);
  const normals = new THREE.BufferAttribute(new Float32Array(3 * app.n), 3);
  normals.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('normal', normals);
  const colours = new THREE.BufferAttribute(new Float32Array(3 * app.n), 3);
  geometry.setAttribute('color', colours);
  const ids = new Float32Array(app.n);
  for (let i = 0; i < app.n; ++i) ids[i] = i;
  geometry.setAttribute('vid', new THREE.BufferAttribute(ids, 1));
  geometry.setIndex(new THREE.BufferAttribute(faces, 1));
  app.geometry = geometry;
  app.normals = new NormalUpdater(app.topo, positions.array, normals.array);

  app.surface = new THREE.Mesh(geometry, surfaceMaterial(app.smooth));
  app.surface.frustumCulled = false; // the bounding sphere of the rest shape says nothing of the deformed one
  scene.add(app.surface);

  const wireGeometry = new THREE.BufferGeometry();
  wireGeometry.setAttribute('position', positions); // shared: the wireframe follows every frame
  wireGeometry.setIndex(new THREE.BufferAttribute(app.topo.edges, 1));
  app.wire = new THREE.LineSegments(wireGeometry, new THREE.LineBasicMaterial({ color: 0x1a1d22, transparent: true, opacity: 0.55 }));
  app.wire.frustumCulled = false;
  app.wire.visible = $('view-wire').checked;
  scene.add(app.wire);

  pickMesh = new THREE.Mesh(geometry, pickMaterial);
  pickMesh.frustumCulled = false;
  pickScene.add(pickMesh);

  app.codes = new Uint8Array(app.n);
  app.preview = new Uint8Array(app.n);
  app.groups = 0;
  app.groupInfo = [];
  app.activeGroup = -1;
  app.framed = false;
  const base = (m.name || 'mesh').split(/[\\/]/).pop();
  $('ov-name').textContent = base;
  $('ov-vertices').textContent = app.n.toLocaleString('en');
  $('mesh-meta').textContent = `${base} · ${app.n.toLocaleString('en')} vertices · ${m.triangles.toLocaleString('en')} triangles` +
    (m.tetrahedral ? ` · tetrahedral (${(m.interior_vertices || 0).toLocaleString('en')} inside)` : '') +
    (m.polygon_faces ? ' · polygon faces (drawn as fans)' : '');
  app.stats.meshMs = performance.now() - t0;
}

function disposeMesh() {
  for (const o of [app.surface, app.wire]) if (o) { scene.remove(o); o.geometry.dispose(); o.material.dispose(); }
  if (pickMesh) pickScene.remove(pickMesh);
  for (const p of app.pivots) scene.remove(p);
  gizmo.detach();
  app.surface = app.wire = pickMesh = null;
  app.geometry = null;
  app.topo = null;
  app.pivots = []; app.pivotRest = [];
}

// Frames the camera on the current positions (F, and after the first positions frame).
function frameMesh() {
  if (!app.geometry) return;
  app.geometry.computeBoundingSphere();
  const s = app.geometry.boundingSphere;
  const r = Math.max(s.radius, 1e-9);
  const dir = camera.position.clone().sub(orbit.target);
  if (!app.framed && Array.isArray(app.mesh.bbox)) {
    // The first view: along the box's thinnest side, slightly from above, its longest side up
    // (the cactus faces the viewer with its arms spread, the plane is seen at an angle).
    const b = app.mesh.bbox;
    const ext = [b[3] - b[0], b[4] - b[1], b[5] - b[2]];
    const order = [0, 1, 2].sort((i, j) => ext[i] - ext[j]);
    const axis = (i) => new THREE.Vector3(i === 0, i === 1, i === 2);
    dir.copy(axis(order[0])).addScaledVector(axis(order[1]), 0.45).addScaledVector(axis(order[2]), 0.3);
    camera.up.copy(axis(order[2]));
    makeOrbit();
  }
  if (dir.lengthSq() < 1e-30) dir.set(0, 0, 1);
  dir.normalize();
  orbit.target.copy(s.center);
  camera.position.copy(s.center).addScaledVector(dir, r / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.15);
  camera.near = r / 100;
  camera.far = r * 100;
  camera.updateProjectionMatrix();
  orbit.update();
  app.needsRender = true;
}

// ---------------------------------------------------------------------------------------------
// Selection state, groups and colours.
function onState(m) {
  if (Array.isArray(m.groups)) {
    app.groupInfo = m.groups;
    app.groups = m.groups.length;
  }
  if (m.settings) { app.settings = m.settings; showSettings(); }
  if (typeof m.undo === 'number') app.undo = m.undo;
  if (typeof m.redo === 'number') app.redo = m.redo;
  $('btn-undo').disabled = !(app.undo > 0);
  $('btn-redo').disabled = !(app.redo > 0);
  if (app.wantGroup !== undefined && app.groups > app.wantGroup) { app.activeGroup = app.wantGroup; app.wantGroup = undefined; }
  $('sel-meta').textContent = `${(m.roi ?? 0).toLocaleString('en')} in the ROI · ${(m.controls ?? 0).toLocaleString('en')} controls`;
  if (app.geometry) refreshGroups();
}

// Places each group's pivot at M_g * centre_g (the state's matrix and centre of its origins), and
// the gizmo on the active group's; the pivot being dragged is left alone, since the state of an
// earlier transform would pull it back.
function refreshGroups() {
  const counts = new Array(app.groups).fill(0);
  for (let v = 0; v < app.n; ++v) {
    const c = app.codes[v];
    if (c >= CODE_CONTROL0 && c - CODE_CONTROL0 < app.groups) counts[c - CODE_CONTROL0]++;
  }
  app.groupCounts = counts;
  if (app.activeGroup >= app.groups) app.activeGroup = app.groups - 1;
  if (app.activeGroup < 0 && app.groups > 0) app.activeGroup = 0;
  while (app.pivots.length > app.groups) scene.remove(app.pivots.pop());
  app.pivotRest.length = app.groups;
  for (let g = 0; g < app.groups; ++g) {
    let pivot = app.pivots[g];
    if (!pivot) {
      pivot = new THREE.Object3D();
      const marker = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ depthTest: false, transparent: true, opacity: 0.9 }));
      marker.renderOrder = 5;
      pivot.add(marker);
      scene.add(pivot);
      app.pivots[g] = pivot;
    }
    const marker = pivot.children[0];
    marker.userData.group = g;
    marker.material.color.copy(groupColour(g));
    marker.visible = counts[g] > 0;
    const info = app.groupInfo[g] || {};
    const centre = Array.isArray(info.center) ? info.center : [0, 0, 0];
    const rest = new THREE.Matrix4().makeTranslation(centre[0], centre[1], centre[2]);
    const M = new THREE.Matrix4();
    if (Array.isArray(info.matrix) && info.matrix.length === 16) M.fromArray(info.matrix);
    const dragged = gizmo.dragging && gizmo.object === pivot;
    if (!dragged) {
      app.pivotRest[g] = rest;
      M.multiply(rest).decompose(pivot.position, pivot.quaternion, pivot.scale);
      pivot.updateMatrixWorld(true);
    }
  }
  attachGizmo();
  renderGroupList();
  renderLegend();
  updateHint();
  app.needsRender = true;
}

function attachGizmo() {
  const g = app.activeGroup;
  if (app.tool === 'move' && g >= 0 && g < app.pivots.length && app.groupCounts[g] > 0) gizmo.attach(app.pivots[g]);
  else gizmo.detach();
  updateMarkerSizes();
}

function updateMarkerSizes() {
  const s = Math.max(app.meanEdge * 1.6, 1e-6);
  for (const p of app.pivots) for (const m of p.children) m.scale.setScalar(s / Math.max(p.scale.x, 1e-12));
}

function renderGroupList() {
  const ul = $('groups');
  ul.textContent = '';
  if (app.groups === 0) {
    const li = document.createElement('li');
    li.className = 'empty';
    li.textContent = 'none yet: paint with the Control brush';
    ul.appendChild(li);
  }
  for (let g = 0; g < app.groups; ++g) {
    const li = document.createElement('li');
    if (g === app.activeGroup) li.className = 'active';
    li.innerHTML = `<span class="sw" style="background:${cssColour(groupColour(g))}"></span><span class="name">Group ${g + 1}</span>` +
      `<span class="count">${app.groupCounts[g] || 0} vertices</span><button class="del" title="Delete this group (Del)">✕</button>`;
    li.onclick = (e) => {
      if (e.target.classList.contains('del')) { send({ type: 'delete_group', group: g }, `Deleting group ${g + 1}`); return; }
      setActiveGroup(g);
    };
    ul.appendChild(li);
  }
  $('btn-save-sel').disabled = !app.mesh;
}

function renderLegend() {
  const items = [['outside the ROI', COLOUR_OUTSIDE], ['fixed', COLOUR_FIXED], ['ROI', COLOUR_ROI]];
  for (let g = 0; g < app.groups; ++g) items.push([`group ${g + 1}`, groupColour(g)]);
  $('legend').innerHTML = items.map(([t, c]) => `<span><i style="background:${cssColour(c)}"></i>${t}</span>`).join('');
}

function setActiveGroup(g) {
  app.activeGroup = g;
  attachGizmo();
  renderGroupList();
  app.needsRender = true;
}

// Writes the per-vertex colours from the codes shown (the server's, or the stroke's preview).
function recolour() {
  const C = app.geometry.attributes.color.array;
  const codes = app.preview;
  const { offsets, items } = app.topo.neighbours;
  for (let v = 0; v < app.n; ++v) {
    const c = codes[v];
    let col;
    if (c >= CODE_CONTROL0) col = groupColour(c - CODE_CONTROL0);
    else if (c === CODE_ROI) col = COLOUR_ROI;
    else {
      col = COLOUR_OUTSIDE;
      for (let j = offsets[v]; j < offsets[v + 1]; ++j) if (codes[items[j]] !== CODE_OUTSIDE) { col = COLOUR_FIXED; break; }
    }
    C[3 * v] = col.r; C[3 * v + 1] = col.g; C[3 * v + 2] = col.b;
  }
  app.geometry.attributes.color.needsUpdate = true;
  app.colourDirty = false;
  app.needsRender = true;
}

// The surface's shading: a headlight and a key light, diffuse plus a little specular, lit per
// vertex (smooth) or per fragment from the screen-space derivatives' normal (flat). A small shader
// on purpose: without a GPU (SwiftShader in headless chromium) three.js's physically based
// material takes seconds to compile and most of each frame's time to shade.
function surfaceMaterial(smooth) {
  const light = `
    vec3 shade(vec3 n, vec3 viewDir, vec3 albedo) {
      if (dot(n, viewDir) < 0.0) n = -n; // two-sided: the inside of an open surface is lit too
      vec3 key = normalize(vec3(-0.45, 0.65, 0.6)); // from the upper left, in view space
      float d = 0.68 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, viewDir), 0.0);
      float s = pow(max(dot(n, normalize(key + viewDir)), 0.0), 48.0);
      return albedo * (0.2 + d) + vec3(0.14 * s);
    }`;
  return new THREE.ShaderMaterial({
    vertexColors: true,
    side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1, // the wireframe draws on top
    defines: smooth ? { SMOOTH: 1 } : {},
    vertexShader: `
      varying vec3 vColour;
      varying vec3 vView;
      ${light}
      void main() {
        vec4 mv = modelViewMatrix * vec4(position, 1.0);
        vView = -mv.xyz;
        #ifdef SMOOTH
          vColour = shade(normalize(normalMatrix * normal), normalize(vView), color);
        #else
          vColour = color;
        #endif
        gl_Position = projectionMatrix * mv;
      }`,
    fragmentShader: `
      varying vec3 vColour;
      varying vec3 vView;
      ${light}
      void main() {
        #ifdef SMOOTH
          gl_FragColor = vec4(vColour, 1.0);
        #else
          vec3 n = normalize(cross(dFdx(vView), dFdy(vView)));
          gl_FragColor = vec4(shade(-n, normalize(vView), vColour), 1.0);
        #endif
        #include <colorspace_fragment>
      }`,
  });
}

// ---------------------------------------------------------------------------------------------
// Picking: the mesh drawn into a 1x1 target with each fragment's provoking vertex id, then the
// ray against that vertex's triangles for the exact point. A constant cost per pick, however
// large the mesh and however it deformed (no acceleration structure to refit).
const pickScene = new THREE.Scene();
let pickMesh = null;
const pickTarget = new THREE.WebGLRenderTarget(1, 1);
// (three.js compiles ShaderMaterial as GLSL ES 3.0, so `flat` varyings are available.)
const pickMaterial = new THREE.ShaderMaterial({
  side: THREE.DoubleSide,
  vertexShader: `
    attribute float vid;
    flat varying float vId;
    void main() { vId = vid; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }`,
  fragmentShader: `
    flat varying float vId;
    void main() {
      float id = vId + 1.0;
      gl_FragColor = vec4(mod(id, 256.0), mod(floor(id / 256.0), 256.0), floor(id / 65536.0), 255.0) / 255.0;
    }`,
});
const pickPixel = new Uint8Array(4);
const raycaster = new THREE.Raycaster();

// Returns {vertex, point, normal} under the client coordinates, or null.
function pick(clientX, clientY) {
  if (!pickMesh) return null;
  const rect = canvas.getBoundingClientRect();
  const x = clientX - rect.left, y = clientY - rect.top;
  if (x < 0 || y < 0 || x >= rect.width || y >= rect.height) return null;
  const dpr = renderer.getPixelRatio();
  camera.setViewOffset(rect.width * dpr, rect.height * dpr, Math.floor(x * dpr), Math.floor(y * dpr), 1, 1);
  renderer.setRenderTarget(pickTarget);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.render(pickScene, camera);
  renderer.readRenderTargetPixels(pickTarget, 0, 0, 1, 1, pickPixel);
  renderer.setRenderTarget(null);
  camera.clearViewOffset();
  const id = pickPixel[0] + 256 * pickPixel[1] + 65536 * pickPixel[2];
  if (id === 0 || id > app.n) return null;
  const v0 = id - 1;
  // The exact hit: the ray against the triangles around the provoking vertex.
  raycaster.setFromCamera(new THREE.Vector2((x / rect.width) * 2 - 1, -(y / rect.height) * 2 + 1), camera);
  const P = app.geometry.attributes.position.array, tris = app.topo.triangles;
  const { offsets, items } = app.topo.vertexFaces;
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3(), hit = new THREE.Vector3();
  let best = null, bestT = Infinity;
  for (let j = offsets[v0]; j < offsets[v0 + 1]; ++j) {
    const f = items[j];
    a.fromArray(P, 3 * tris[3 * f]); b.fromArray(P, 3 * tris[3 * f + 1]); c.fromArray(P, 3 * tris[3 * f + 2]);
    if (raycaster.ray.intersectTriangle(a, b, c, false, hit)) {
      const t = hit.distanceTo(raycaster.ray.origin);
      if (t < bestT) { bestT = t; best = { f, point: hit.clone(), normal: new THREE.Triangle(a, b, c).getNormal(new THREE.Vector3()) }; }
    }
  }
  if (!best) {
    const point = new THREE.Vector3().fromArray(P, 3 * v0);
    return { vertex: v0, point, normal: raycaster.ray.direction.clone().negate() };
  }
  // The brush's centre: the hit triangle's corner nearest the hit point.
  let vertex = tris[3 * best.f], d = Infinity;
  for (let i = 0; i < 3; ++i) {
    const w = tris[3 * best.f + i];
    const dd = a.fromArray(P, 3 * w).distanceToSquared(best.point);
    if (dd < d) { d = dd; vertex = w; }
  }
  if (best.normal.dot(raycaster.ray.direction) > 0) best.normal.negate();
  return { vertex, point: best.point, normal: best.normal };
}

// ---------------------------------------------------------------------------------------------
// The brush: a circle of the k-ring's size on the surface; a stroke paints locally at once and
// goes to the server as one select message (one undo step) when the button comes up.
const brushCircle = (() => {
  const pts = [];
  for (let i = 0; i <= 64; ++i) { const t = (i / 64) * Math.PI * 2; pts.push(new THREE.Vector3(Math.cos(t), Math.sin(t), 0)); }
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0xffffff, depthTest: false, transparent: true }));
  line.renderOrder = 10;
  line.visible = false;
  scene.add(line);
  return line;
})();

// A stroke's new vertices go to the server once per animation frame, all with the stroke's id (one
// undo step); the page shows them at once in the preview codes.
const stroke = { active: false, id: 0, vertices: [], mark: null, pointer: null, orbitWas: true, group: 0 };

function brushColour() {
  return app.brush === 'roi' ? COLOUR_ROI : app.brush === 'control' ? groupColour(Math.max(0, strokeGroup())) : new THREE.Color('#ffffff');
}

function strokeGroup() {
  if (stroke.active) return stroke.group;
  // Painting controls with no group yet makes group 0 (the protocol: group = number of groups).
  return app.groups === 0 ? 0 : Math.max(0, app.activeGroup);
}

function brushRadius() {
  return (app.k + 0.5) * app.meanEdge;
}

function showBrush(hit) {
  if (!hit || !(app.tool === 'brush' || stroke.shift)) { brushCircle.visible = false; return; }
  brushCircle.visible = true;
  brushCircle.position.copy(hit.point).addScaledVector(hit.normal, app.meanEdge * 0.05);
  brushCircle.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), hit.normal);
  brushCircle.scale.setScalar(brushRadius());
  brushCircle.material.color.copy(brushColour());
  app.needsRender = true;
}

function paintAt(hit) {
  const ring = app.topo.kRing([hit.vertex], app.k);
  const code = app.brush === 'roi' ? CODE_ROI : app.brush === 'erase' ? CODE_OUTSIDE : CODE_CONTROL0 + strokeGroup();
  for (const v of ring) {
    if (!stroke.mark[v]) { stroke.mark[v] = 1; stroke.vertices.push(v); }
    // The preview of the server's rules: ROI paint keeps controls, control paint implies ROI.
    if (app.brush === 'roi') { if (app.preview[v] === CODE_OUTSIDE) app.preview[v] = CODE_ROI; }
    else app.preview[v] = code;
  }
  app.colourDirty = true;
}

function flushStroke() {
  if (stroke.vertices.length === 0) return;
  const msg = { type: 'select', mode: app.brush, vertices: stroke.vertices, stroke: stroke.id };
  if (app.brush === 'control') msg.group = stroke.group;
  send(msg, app.brush === 'roi' ? 'Painting the ROI' : app.brush === 'control' ? 'Painting controls' : 'Erasing');
  stroke.vertices = [];
}

function endStroke() {
  if (!stroke.active) return;
  flushStroke();
  stroke.active = false;
  stroke.mark = null;
  orbit.enabled = stroke.orbitWas;
  if (app.brush === 'control' && app.activeGroup < 0) app.activeGroup = stroke.group;
}

canvas.addEventListener('pointerdown', (e) => {
  canvas.focus();
  if (e.button !== 0 || !app.topo) return;
  const wantsPaint = app.tool === 'brush' || e.shiftKey;
  if (!wantsPaint) { maybePickPivot(e); return; }
  const hit = pick(e.clientX, e.clientY);
  if (!hit) return; // off the mesh: the orbit controls take it
  // Registered before OrbitControls' own listener (capture), so it never starts an orbit.
  stroke.group = strokeGroup();
  stroke.active = true;
  stroke.id = app.nextStroke++;
  stroke.shift = e.shiftKey;
  stroke.orbitWas = orbit.enabled;
  orbit.enabled = false;
  stroke.mark = new Uint8Array(app.n);
  stroke.vertices = [];
  canvas.setPointerCapture(e.pointerId);
  paintAt(hit);
  showBrush(hit);
}, { capture: true });

canvas.addEventListener('pointermove', (e) => {
  // Capture phase: before TransformControls' own listener, whose objectChange reads this time.
  app.lastEventTime = e.timeStamp;
  stroke.pointer = { x: e.clientX, y: e.clientY, shift: e.shiftKey };
  app.pointerMoved = true; // picked once per animation frame, not per event
}, { capture: true });
canvas.addEventListener('pointerup', () => endStroke());
canvas.addEventListener('pointercancel', () => endStroke());
canvas.addEventListener('pointerleave', () => { if (!stroke.active) { brushCircle.visible = false; app.needsRender = true; } });

// Move tool: a click on another group's pivot marker makes that group active.
function maybePickPivot(e) {
  if (app.pivots.length === 0 || gizmo.dragging) return;
  const rect = canvas.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1), camera);
  const markers = app.pivots.flatMap((p) => p.children).filter((m) => m.visible);
  const hits = raycaster.intersectObjects(markers, false);
  if (hits.length && hits[0].object.userData.group !== app.activeGroup) setActiveGroup(hits[0].object.userData.group);
}

// ---------------------------------------------------------------------------------------------
// Transforms: at most one message per group per animation frame, the newest pose.
function markTransformDirty(g) {
  app.dirtyGroups.add(g);
  app.inputTime = app.lastEventTime ?? performance.now();
}

function groupMatrix(g) {
  const pivot = app.pivots[g];
  pivot.updateMatrixWorld(true);
  return pivot.matrixWorld.clone().multiply(app.pivotRest[g].clone().invert());
}

function flushTransforms(end = false) {
  for (const g of app.dirtyGroups) {
    if (!app.pivots[g]) continue;
    const m = groupMatrix(g);
    const msg = { type: 'transform', group: g, matrix: Array.from(m.elements) };
    if (end) msg.end = true;
    const id = send(msg, end ? `Moving group ${g + 1}` : undefined);
    if (id > 0 && tracker.group === g) tracker.sent(m, app.inputTime);
  }
  app.dirtyGroups.clear();
}

function onGizmoDragStart() {
  tracker.start(app.activeGroup);
}

function onGizmoReleased() {
  // The drag's end: the last pose with "end", which closes the move's undo step.
  const g = app.activeGroup;
  if (g >= 0 && app.pivots[g]) {
    app.dirtyGroups.add(g);
    flushTransforms(true);
  }
}

// Input-event-to-pixels: a control vertex is at its target in every update (a hard constraint),
// so the probe vertex's position in a shown frame tells which transform the frame includes: the
// sent one whose matrix maps the probe's origin there. Each input event's latency runs to the
// end of the draw of the first frame showing it or a newer one (a coalesced event waited too).
const tracker = {
  group: -1, vertex: -1, origin: null, queue: [],
  start(g) {
    this.group = -1;
    this.queue = [];
    if (g < 0 || !app.geometry) return;
    let v = -1;
    for (let i = 0; i < app.n; ++i) if (app.codes[i] === CODE_CONTROL0 + g) { v = i; break; }
    if (v < 0) return;
    const info = app.groupInfo[g];
    const M = new THREE.Matrix4();
    if (info && Array.isArray(info.matrix)) M.fromArray(info.matrix);
    this.origin = new THREE.Vector3().fromArray(app.geometry.attributes.position.array, 3 * v).applyMatrix4(M.invert());
    this.vertex = v;
    this.group = g;
  },
  sent(matrix, eventTime) {
    this.queue.push({ eventTime, expected: this.origin.clone().applyMatrix4(matrix) });
  },
  // Called after drawing a frame that holds new positions.
  shown(now) {
    if (this.group < 0 || this.queue.length === 0) return;
    const p = new THREE.Vector3().fromArray(app.geometry.attributes.position.array, 3 * this.vertex);
    const tol = 2e-6 * (app.mesh.diagonal || 1);
    let k = -1;
    for (let i = this.queue.length - 1; i >= 0; --i) if (this.queue[i].expected.distanceTo(p) <= tol) { k = i; break; }
    if (k < 0) return;
    for (let i = 0; i <= k; ++i) keep(app.stats.latencies, now - this.queue[i].eventTime);
    this.queue.splice(0, k + 1);
    app.stats.lastLatency = now - app.inputTime;
  },
};

// ---------------------------------------------------------------------------------------------
// Status and the overlay.
function onStatus(m) {
  app.status = m;
  const num = (x) => typeof x === 'number' && isFinite(x);
  $('ov-update').textContent = m.update ?? '–';
  $('ov-ups').textContent = num(m.updates_per_second) ? m.updates_per_second.toFixed(1) : '–';
  $('ov-server-ms').textContent = num(m.server_ms) ? m.server_ms.toFixed(1) : '–';
  $('ov-rounds').textContent = m.rounds === undefined ? '–' : `${m.rounds}` + (num(m.total_rounds) ? ` (${m.total_rounds} since the change)` : '');
  // The library reports the energy of a converged shape only; the distance from the second round.
  $('ov-energy').textContent = num(m.energy) ? m.energy.toPrecision(5) : '–';
  $('ov-distance').textContent = num(m.distance) ? m.distance.toExponential(2) : '–';
  const badge = $('ov-converged');
  const phase = m.phase || (m.converged ? 'converged' : 'deforming');
  const labels = { preprocessing: 'preprocessing…', meshing: 'meshing the volume…', deforming: 'deforming…', converged: 'converged', stopped: 'stopped: iterations ran out', failed: 'failed' };
  badge.className = 'badge ' + (phase === 'converged' ? 'ok' : phase === 'failed' || phase === 'stopped' ? 'stop' : 'run');
  badge.textContent = labels[phase] || phase;
  badge.title = m.reason || '';
  if (phase === 'failed' && m.reason && m.reason !== app.lastFailure) toast('error', 'The deformation failed', m.reason);
  app.lastFailure = phase === 'failed' ? m.reason : null;
}

// ---------------------------------------------------------------------------------------------
// Settings.
const ACCELERATIONS = ['automatic', 'anderson', 'lbfgs', 'newton', 'none'];
const WEIGHTS = ['cotangent', 'intrinsic-delaunay', 'uniform'];
const MESHERS = ['tetgen', 'cgal', 'wrap'];

function fillSelect(sel, values, labels) {
  sel.textContent = '';
  for (const v of values) {
    const o = document.createElement('option');
    o.value = v;
    o.textContent = labels ? labels(v) : v;
    sel.appendChild(o);
  }
}

function fillSettingsChoices(m) {
  const energies = Array.isArray(m.energies) && m.energies.length ? m.energies : [{ name: 'spokes-and-rims', family: 'surface' }];
  app.energies = energies;
  fillSelect($('set-energy'), energies.map((e) => e.name), (v) => {
    const e = energies.find((x) => x.name === v);
    return e.family === 'volume' ? `${v} (through the volume)` : v;
  });
  for (const o of $('set-energy').options) {
    const e = energies.find((x) => x.name === o.value);
    if (e.available === false) { o.disabled = true; o.textContent += ' (not in this build)'; }
    if (e.summary) o.title = e.summary;
  }
  fillSelect($('set-weights'), m.weights || WEIGHTS);
  fillSelect($('set-acceleration'), m.accelerations || ACCELERATIONS);
  fillSelect($('set-mesher'), m.meshers || MESHERS);
  if (m.defaults) { app.settings = { ...m.defaults, ...app.settings }; showSettings(); }
}

function showSettings() {
  const s = app.settings;
  if (s.energy) $('set-energy').value = s.energy;
  if (typeof s.alpha === 'number') $('set-alpha').value = s.alpha;
  if (s.weights) $('set-weights').value = s.weights;
  if (s.acceleration) $('set-acceleration').value = s.acceleration;
  if (s.mesher) $('set-mesher').value = s.mesher;
  if (typeof s.frame_budget_ms === 'number') $('set-budget').value = s.frame_budget_ms;
  if (typeof s.converge_to === 'number') $('set-converge').value = s.converge_to;
  const e = (app.energies || []).find((x) => x.name === $('set-energy').value);
  $('set-alpha').disabled = !(e && e.smooth_rotations);
  const volume = e && e.family === 'volume';
  $('set-mesher').disabled = !(volume && !app.mesh?.tetrahedral);
  $('set-weights').disabled = !!volume; // the weights are the surface energies'
}

function sendSetting(field, value, label) {
  send({ type: 'settings', [field]: value }, `Switching ${label} to ${value}`);
}

$('set-energy').onchange = (e) => { sendSetting('energy', e.target.value, 'the energy'); showSettings(); };
$('set-alpha').onchange = (e) => {
  const a = Number(e.target.value);
  if (!(a >= 0) || !isFinite(a)) { toast('error', 'SR-ARAP α', 'α is a number from 0 up'); showSettings(); return; }
  sendSetting('alpha', a, 'α');
};
$('set-weights').onchange = (e) => sendSetting('weights', e.target.value, 'the weights');
$('set-acceleration').onchange = (e) => sendSetting('acceleration', e.target.value, 'the acceleration');
$('set-mesher').onchange = (e) => sendSetting('mesher', e.target.value, 'the mesher');
$('set-budget').onchange = (e) => {
  const b = Number(e.target.value);
  if (!(b >= 1 && b <= 1000)) { toast('error', 'Frame budget', 'a whole number of milliseconds from 1 to 1000'); showSettings(); return; }
  sendSetting('frame_budget_ms', b, 'the frame budget');
};
$('set-converge').onchange = (e) => {
  const d = Number(e.target.value);
  if (!(d >= 0 && d <= 1)) { toast('error', 'Converge to', 'a fraction of the diagonal from 0 to 1 (0: the relative-energy rule)'); showSettings(); return; }
  sendSetting('converge_to', d, 'the distance bound');
};

// ---------------------------------------------------------------------------------------------
// Files.
const fileInput = $('file-input');
function chooseFile(accept, onFile) {
  fileInput.accept = accept;
  fileInput.value = '';
  fileInput.onchange = () => { if (fileInput.files[0]) onFile(fileInput.files[0]); };
  fileInput.click();
}

function base64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

function checkSize(file, what) {
  const limit = app.mesh?.limits?.max_upload_bytes;
  if (limit && file.size > limit) {
    toast('error', `${what}: ${file.name} is too large`, `${file.size.toLocaleString('en')} bytes; the studio takes at most ${limit.toLocaleString('en')}`);
    return false;
  }
  return true;
}

$('btn-load-mesh').onclick = () => chooseFile('.off,.obj,.ply,.stl,.mesh,.vtk,.vtu,.node,.ele', async (f) => {
  if (!checkSize(f, 'Opening a mesh')) return;
  const data = base64(new Uint8Array(await f.arrayBuffer()));
  send({ type: 'load_mesh', name: f.name, data }, `Opening ${f.name}`);
});
$('btn-load-sel').onclick = () => chooseFile('.sel,.txt', async (f) => {
  if (!checkSize(f, 'Loading a selection')) return;
  send({ type: 'load_selection', sel: await f.text() }, `Loading the selection ${f.name}`);
});
$('btn-load-def').onclick = () => chooseFile('.def,.txt', async (f) => {
  if (!checkSize(f, 'Loading a transform')) return;
  const msg = { type: 'load_transform', def: await f.text() };
  if (app.activeGroup >= 0) msg.group = app.activeGroup;
  send(msg, `Loading the transform ${f.name}`);
});
$('btn-save-mesh').onclick = () => send({ type: 'save', what: 'mesh', format: $('save-format').value }, 'Saving the mesh');
$('btn-save-sel').onclick = () => send({ type: 'save', what: 'selection' }, 'Saving the selection');
$('btn-save-session').onclick = () => send({ type: 'save', what: 'session' }, 'Saving the session');

function onFile(m, what) {
  const files = Array.isArray(m.files) ? m.files : [{ name: m.name, text: m.text }];
  for (const f of files) if (f.name && typeof f.text === 'string') download(f.name, f.text);
  if (m.what === 'session') $('cmdline').value = m.command || `no command line: ${m.note || 'the server gave none'}`;
  const where = m.folder ? ` (also written to ${m.folder})` : '';
  toast('ok', what ? `${what}: done` : 'Saved', files.map((f) => f.name).join(', ') + where);
  if (m.what === 'session' && !m.command && m.note) toast('error', 'The session has no arap_deform command line', m.note);
  app.lastFile = m;
}

function download(name, text) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

// ---------------------------------------------------------------------------------------------
// Buttons, tools and keys.
function setTool(t) {
  app.tool = t;
  for (const b of document.querySelectorAll('#tool-seg button')) b.classList.toggle('active', b.dataset.tool === t);
  if (t !== 'brush') brushCircle.visible = false;
  attachGizmo();
  updateHint();
  app.needsRender = true;
}
function setBrush(b) {
  app.brush = b;
  for (const x of document.querySelectorAll('#brush-seg button')) x.classList.toggle('active', x.dataset.brush === b);
  setTool('brush');
}
function setK(k) {
  app.k = Math.max(0, Math.min(12, k));
  $('brush-size').value = app.k;
  $('brush-k').textContent = app.k;
  if (brushCircle.visible) brushCircle.scale.setScalar(brushRadius());
  app.needsRender = true;
}
function setGizmoMode(m) {
  gizmo.setMode(m);
  for (const b of document.querySelectorAll('#gizmo-seg button')) b.classList.toggle('active', b.dataset.gizmo === m);
  updateHint();
  app.needsRender = true;
}
function setShading(smooth) {
  app.smooth = smooth;
  for (const b of document.querySelectorAll('#shade-seg button')) b.classList.toggle('active', (b.dataset.shade === 'smooth') === smooth);
  if (app.surface) {
    app.surface.material.dispose();
    app.surface.material = surfaceMaterial(smooth);
    if (smooth) app.normals.markAll(); // flat shading let them go stale
  }
  app.needsRender = true;
}
function setWire(on) { $('view-wire').checked = on; if (app.wire) app.wire.visible = on; app.needsRender = true; }
function updateHint() {
  const h = app.tool === 'brush'
    ? `Brush: ${app.brush === 'roi' ? 'ROI' : app.brush === 'control' ? `controls of group ${strokeGroup() + 1}` : 'erase'} · ${app.k}-ring · drag on the mesh`
    : `Move: ${gizmo.mode} group ${app.activeGroup + 1 || '–'} · drag the gizmo`;
  $('mode-hint').textContent = h;
}
function toggleHelp(show) { $('help').hidden = !(show ?? $('help').hidden); }

for (const b of document.querySelectorAll('#tool-seg button')) b.onclick = () => setTool(b.dataset.tool);
for (const b of document.querySelectorAll('#brush-seg button')) b.onclick = () => setBrush(b.dataset.brush);
for (const b of document.querySelectorAll('#gizmo-seg button')) b.onclick = () => setGizmoMode(b.dataset.gizmo);
for (const b of document.querySelectorAll('#shade-seg button')) b.onclick = () => setShading(b.dataset.shade === 'smooth');
$('brush-size').oninput = (e) => setK(Number(e.target.value));
$('view-wire').onchange = (e) => setWire(e.target.checked);
$('gizmo-local').onchange = (e) => { gizmo.setSpace(e.target.checked ? 'local' : 'world'); app.needsRender = true; };
$('btn-all-roi').onclick = () => send({ type: 'select_all_roi' }, 'Putting every vertex in the ROI');
$('btn-clear-sel').onclick = () => send({ type: 'clear_selection' }, 'Clearing the selection');
$('btn-new-group').onclick = () => newGroup();
$('btn-undo').onclick = () => send({ type: 'undo' }, 'Undo');
$('btn-redo').onclick = () => send({ type: 'redo' }, 'Redo');
$('btn-reset').onclick = () => send({ type: 'reset' }, 'Reset');
$('btn-overwrite').onclick = () => send({ type: 'overwrite_initial_geometry' }, 'Overwriting the initial geometry');
$('btn-frame').onclick = () => frameMesh();
$('btn-help').onclick = () => toggleHelp(true);
$('help-close').onclick = () => toggleHelp(false);
$('help').onclick = (e) => { if (e.target.id === 'help') toggleHelp(false); };

function newGroup() {
  send({ type: 'new_group' }, 'Making a new group');
  // The new group becomes the active one when the server's state names it.
  app.wantGroup = app.groups;
  setBrush('control');
}

window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
  const k = e.key;
  const ctrl = e.ctrlKey || e.metaKey;
  if (ctrl && (k === 'z' || k === 'Z')) { e.preventDefault(); send({ type: e.shiftKey ? 'redo' : 'undo' }, e.shiftKey ? 'Redo' : 'Undo'); return; }
  if (ctrl && (k === 'y' || k === 'Y')) { e.preventDefault(); send({ type: 'redo' }, 'Redo'); return; }
  if (ctrl && (k === 's' || k === 'S')) { e.preventDefault(); $('btn-save-session').click(); return; }
  if (ctrl && (k === 'a' || k === 'A')) { e.preventDefault(); $('btn-all-roi').click(); return; }
  if (ctrl || e.altKey) return;
  switch (k) {
    case 'w': case 'W': case 't': case 'T': case 'g': case 'G': setGizmoMode('translate'); if (app.tool !== 'move') setTool('move'); break;
    case 'e': case 'E': case 'r': case 'R': setGizmoMode('rotate'); if (app.tool !== 'move') setTool('move'); break;
    case 'q': case 'Q': $('gizmo-local').click(); break;
    case 'b': case 'B': setTool('brush'); break;
    case 'm': case 'M': setTool('move'); break;
    case '1': setBrush('roi'); break;
    case '2': setBrush('control'); break;
    case '3': setBrush('erase'); break;
    case '[': setK(app.k - 1); break;
    case ']': setK(app.k + 1); break;
    case 'n': case 'N': newGroup(); break;
    case 'Tab': e.preventDefault(); if (app.groups) setActiveGroup((app.activeGroup + 1) % app.groups); break;
    case 'Delete': case 'Backspace': if (app.activeGroup >= 0) send({ type: 'delete_group', group: app.activeGroup }, `Deleting group ${app.activeGroup + 1}`); break;
    case 'f': case 'F': frameMesh(); break;
    case 'z': setWire(!$('view-wire').checked); break;
    case 'Z': setShading(!app.smooth); break;
    case 'h': case 'H': case '?': toggleHelp(); break;
    case 'Escape': toggleHelp(false); break;
    default: return;
  }
  updateHint();
});

// ---------------------------------------------------------------------------------------------
// Messages in the page.
function toast(kind, title, detail) {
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

// ---------------------------------------------------------------------------------------------
// The frame loop: send the newest transforms, upload what arrived, slice the normals, draw.
function resize() {
  const r = canvas.parentElement.getBoundingClientRect();
  renderer.setSize(r.width, r.height, false);
  camera.aspect = r.width / Math.max(1, r.height);
  camera.updateProjectionMatrix();
  app.needsRender = true;
}
window.addEventListener('resize', resize);

// Normals left after a frame's slice go on between frames, in tasks of at most 6 ms, so that a slow
// frame rate (a software renderer, a large mesh) does not hold them back; the next frame uploads
// what they wrote.
let normalsTask = false;
function scheduleNormals() {
  if (normalsTask || !app.normals || !app.normals.pending) return;
  normalsTask = true;
  setTimeout(() => {
    normalsTask = false;
    if (!app.smooth || !app.normals || !app.normals.pending) return;
    app.normals.run(6);
    app.needsRender = true;
    scheduleNormals();
  }, 0);
}

function frame(now) {
  requestAnimationFrame(frame);
  if (app.dirtyGroups.size) flushTransforms();
  if (!app.geometry) return;
  if (stroke.active) flushStroke();
  const t0 = performance.now();
  if (app.pointerMoved && stroke.pointer) {
    app.pointerMoved = false;
    const wants = app.tool === 'brush' || stroke.active || stroke.pointer.shift;
    const hit = wants && !gizmo.dragging ? pick(stroke.pointer.x, stroke.pointer.y) : null;
    stroke.shift = stroke.pointer.shift;
    showBrush(hit);
    if (stroke.active && hit) paintAt(hit);
  }
  const pos = app.geometry.attributes.position;
  let shown = false;
  const firstFrame = !app.framed; // the first frame also frames, colours and builds: not an update's cost
  if (app.positionRange) {
    const [lo, hi] = app.positionRange;
    pos.clearUpdateRanges();
    pos.addUpdateRange(3 * lo, 3 * (hi - lo));
    pos.needsUpdate = true;
    app.positionRange = null;
    if (!app.framed) {
      app.meanEdge = app.topo.meanEdgeLength(pos.array);
      frameMesh();
      app.framed = true;
      recolour();
      updateMarkerSizes();
      if (app.smooth) app.normals.markAll();
    }
    shown = app.pendingShow;
    app.pendingShow = false;
    app.needsRender = true;
  }
  if (app.smooth && app.normals.pending) {
    // The first full pass may take several frames on a large mesh; later ones touch the moved part.
    app.normals.run(6);
    scheduleNormals();
  }
  if (app.smooth) {
    const r = app.normals.takeRange();
    if (r) {
      const nrm = app.geometry.attributes.normal;
      nrm.clearUpdateRanges();
      nrm.addUpdateRange(r.start, r.count);
      nrm.needsUpdate = true;
      app.needsRender = true;
    }
  }
  if (app.colourDirty) recolour();
  if (app.needsRender) {
    app.needsRender = false;
    renderer.render(scene, camera);
    app.stats.frames++;
  }
  if (shown && !firstFrame) {
    const ms = performance.now() - t0 + app.stats.decodeMs;
    app.stats.pageMs = ms;
    app.stats.updatesShown++;
    keep(app.stats.pageMsAll, ms);
    $('ov-page-ms').textContent = ms.toFixed(1);
    tracker.shown(performance.now());
  }
}

if ('PerformanceObserver' in window && PerformanceObserver.supportedEntryTypes?.includes('longtask')) {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) { app.stats.longestTask = Math.max(app.stats.longestTask, e.duration); keep(app.stats.longTasks, Math.round(e.duration)); }
  }).observe({ type: 'longtask', buffered: true });
}

setTool('brush');
setBrush('roi');
setK(2);
setGizmoMode('translate');
setShading(true);
renderGroupList();
renderLegend();
resize();
connect();
requestAnimationFrame(frame);

// ARAP Studio's page. The server deforms and is authoritative; the page paints selections, moves
// the groups' gizmos, sends their transforms at most once per animation frame, and draws the
// positions the server sends (doc/studio.md). Nothing here blocks the main thread for long: binary
// frames are copied straight into the geometry's Float32Array, and smooth normals are recomputed
// for the moved vertices only, in time slices.
//
// The entry module (index.html loads this one): it imports the others, each one concern and named
// after it, puts on window.studio the functions the browser tests and the benchmark call, and
// starts the page. app.js (the shared state) and viewer.js (the scene, the camera, the orbit
// controls and the gizmo) import nothing else of the page's, so they are whole before any module
// that adds to the scene or listens on the canvas.
import * as THREE from 'three';
import { app } from './app.js';
import { canvas, renderer, scene, camera, resize } from './viewer.js';
import { pick } from './picking.js';
import { setShading } from './mesh.js';
import { renderGroupList, renderLegend } from './groups.js';
import './brush.js';
import './overlay.js';
import './settings.js';
import './files.js';
import { setTool, setBrush, setK, setGizmoMode } from './tools.js';
import './keys.js';
import { connect, send } from './connection.js';
import { frame } from './frame_loop.js';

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

// The page's first state, then the connection and the frame loop.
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

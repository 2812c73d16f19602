// The three.js view: the renderer on the page's canvas, the scene, the camera and its lights, the
// orbit controls, the canvas's size, and framing the camera on the mesh. The groups' gizmo
// (TransformControls) is made here too, beside the orbit controls: both take the camera and the
// canvas, and this module imports nothing of the page's but app.js, so the two controls and their
// pointer listeners exist before any other module adds its own. What the gizmo does is groups.js's.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { $, app } from './app.js';

export const canvas = $('canvas');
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
export const renderer = new THREE.WebGLRenderer({ canvas, antialias, preserveDrawingBuffer: false });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setClearColor(0x000000, 0); // the viewport's CSS gradient shows through
export const scene = new THREE.Scene();
export const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
camera.position.set(0, 0, 3);
scene.add(camera);
scene.add(new THREE.HemisphereLight(0xf2f4ff, 0x40352a, 1.4));
const headLight = new THREE.DirectionalLight(0xffffff, 1.9);
headLight.position.set(0.6, 0.8, 1);
camera.add(headLight); // a light that follows the view, as mesh viewers have
camera.add(headLight.target);

// OrbitControls takes the camera's up vector when it is made: a new mesh with another up axis
// gets new controls.
export let orbit = null;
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

// The groups' gizmo; groups.js puts it on the active group's pivot and sends what it drags.
export const gizmo = new TransformControls(camera, canvas);
gizmo.setSize(0.9);
scene.add(gizmo.getHelper());

// Frames the camera on the current positions (F, and after the first positions frame).
export function frameMesh() {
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

// The canvas fills the viewport; the drawing buffer follows its size.
export function resize() {
  const r = canvas.parentElement.getBoundingClientRect();
  renderer.setSize(r.width, r.height, false);
  camera.aspect = r.width / Math.max(1, r.height);
  camera.updateProjectionMatrix();
  app.needsRender = true;
}
window.addEventListener('resize', resize);

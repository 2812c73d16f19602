// Picking: the mesh drawn into a 1x1 target with each fragment's provoking vertex id, then the
// ray against that vertex's triangles for the exact point. A constant cost per pick, however
// large the mesh and however it deformed (no acceleration structure to refit).
import * as THREE from 'three';
import { app } from './app.js';
import { canvas, renderer, camera } from './viewer.js';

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
export const raycaster = new THREE.Raycaster();

// The mesh that the pick draws: the shown geometry (its positions follow every frame) with the ids'
// material.
export function showPickMesh(geometry) {
  pickMesh = new THREE.Mesh(geometry, pickMaterial);
  pickMesh.frustumCulled = false;
  pickScene.add(pickMesh);
}

export function removePickMesh() {
  if (pickMesh) pickScene.remove(pickMesh);
  pickMesh = null;
}

// Returns {vertex, point, normal} under the client coordinates, or null.
export function pick(clientX, clientY) {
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

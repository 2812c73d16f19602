// The mesh on screen: the geometry built from the server's mesh message and the triangles frame that
// follows it (positions, normals, colours, the vertex ids that picking reads), the surface's small
// shader with smooth or flat shading, the wireframe, and the per-vertex colours of the selection
// codes.
import * as THREE from 'three';
import { applyFrame } from './protocol.js';
import { Topology, NormalUpdater, fanLoops } from './topology.js';
import { $, app } from './app.js';
import { COLOUR_OUTSIDE, COLOUR_FIXED, COLOUR_ROI, groupColour, CODE_OUTSIDE, CODE_ROI, CODE_CONTROL0 } from './colours.js';
import { scene, gizmo } from './viewer.js';
import { showPickMesh, removePickMesh } from './picking.js';
import { fillSettingsChoices } from './settings.js';
import { rigidityColour } from './rigidity.js';

// The mesh message announces the triangles frame that follows (and, for polygon faces, the face
// sizes frame after it); the geometry is built from them.
export function onMesh(m) {
  disposeMesh();
  app.mesh = m;
  app.n = m.vertices;
  app.framed = false; // until this mesh's first positions
  app.rigidity = null;
  fillSettingsChoices(m);
}

// `sizesFrame`: the corners of each face, whose loops the wireframe draws (null: the triangles).
export function buildMesh(trianglesFrame, sizesFrame = null) {
  const m = app.mesh;
  const t0 = performance.now();
  const faces = new Uint32Array(3 * m.triangles);
  applyFrame(trianglesFrame, faces);
  let polygons = null;
  if (sizesFrame) {
    const sizes = new Uint32Array(sizesFrame.vertices);
    applyFrame(sizesFrame, sizes);
    polygons = fanLoops(faces, sizes);
  }
  app.topo = new Topology(app.n, faces, polygons);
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

  showPickMesh(geometry);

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
    (m.polygon_faces ? ` · ${(m.faces || 0).toLocaleString('en')} polygon faces (shaded as fans)` : '');
  app.stats.meshMs = performance.now() - t0;
}

function disposeMesh() {
  for (const o of [app.surface, app.wire]) if (o) { scene.remove(o); o.geometry.dispose(); o.material.dispose(); }
  removePickMesh();
  for (const p of app.pivots) scene.remove(p);
  gizmo.detach();
  app.surface = app.wire = null;
  app.geometry = null;
  app.topo = null;
  app.pivots = []; app.pivotRest = [];
}

// Writes the per-vertex colours from the codes shown (the server's, or the stroke's preview), and
// the rigidity errors in place of the ROI and fixed colours while the overlay is on.
export function recolour() {
  const C = app.geometry.attributes.color.array;
  const codes = app.preview;
  const { offsets, items } = app.topo.neighbours;
  for (let v = 0; v < app.n; ++v) {
    const c = codes[v];
    let col;
    if (c >= CODE_CONTROL0) col = groupColour(c - CODE_CONTROL0);
    else if (rigidityColour(v, C)) continue;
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

export function setShading(smooth) {
  app.smooth = smooth;
  for (const b of document.querySelectorAll('#shade-seg button')) b.classList.toggle('active', (b.dataset.shade === 'smooth') === smooth);
  if (app.surface) {
    app.surface.material.dispose();
    app.surface.material = surfaceMaterial(smooth);
    if (smooth) app.normals.markAll(); // flat shading let them go stale
  }
  app.needsRender = true;
}
export function setWire(on) { $('view-wire').checked = on; if (app.wire) app.wire.visible = on; app.needsRender = true; }

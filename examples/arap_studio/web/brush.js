// The brush: a circle of the k-ring's size on the surface, and its strokes, which paint the page's
// preview codes at once and go to the server as select messages with the stroke's id (one undo
// step); and the pointer's listeners on the canvas (the Move tool's click on a pivot marker is
// groups.js's).
import * as THREE from 'three';
import { app } from './app.js';
import { COLOUR_ROI, groupColour, CODE_OUTSIDE, CODE_ROI, CODE_CONTROL0 } from './colours.js';
import { canvas, scene, orbit } from './viewer.js';
import { pick } from './picking.js';
import { send } from './connection.js';
import { maybePickPivot } from './groups.js';

export const brushCircle = (() => {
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
export const stroke = { active: false, id: 0, vertices: [], mark: null, pointer: null, orbitWas: true, group: 0 };

function brushColour() {
  return app.brush === 'roi' ? COLOUR_ROI : app.brush === 'control' ? groupColour(Math.max(0, strokeGroup())) : new THREE.Color('#ffffff');
}

export function strokeGroup() {
  if (stroke.active) return stroke.group;
  // Painting controls with no group yet makes group 0 (the protocol: group = number of groups).
  return app.groups === 0 ? 0 : Math.max(0, app.activeGroup);
}

export function brushRadius() {
  return (app.k + 0.5) * app.meanEdge;
}

export function showBrush(hit) {
  if (!hit || !(app.tool === 'brush' || stroke.shift)) { brushCircle.visible = false; return; }
  brushCircle.visible = true;
  brushCircle.position.copy(hit.point).addScaledVector(hit.normal, app.meanEdge * 0.05);
  brushCircle.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), hit.normal);
  brushCircle.scale.setScalar(brushRadius());
  brushCircle.material.color.copy(brushColour());
  app.needsRender = true;
}

export function paintAt(hit) {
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

export function flushStroke() {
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

// The control groups: the server's state message (groups, settings, undo and redo, counts), each
// group's pivot and marker, the panel's group list and the legend, the active group and the gizmo on
// its pivot, and the gizmo's drags sent as transforms (at most one message per group per animation
// frame, the newest pose; the last with "end", one undo step).
import * as THREE from 'three';
import { $, app } from './app.js';
import { COLOUR_OUTSIDE, COLOUR_FIXED, COLOUR_ROI, groupColour, cssColour, CODE_CONTROL0 } from './colours.js';
import { canvas, scene, camera, orbit, gizmo } from './viewer.js';
import { raycaster } from './picking.js';
import { send } from './connection.js';
import { showSettings } from './settings.js';
import { setBrush, updateHint } from './tools.js';
import { tracker } from './overlay.js';

gizmo.addEventListener('dragging-changed', (e) => {
  orbit.enabled = !e.value;
  if (e.value) onGizmoDragStart();
  else onGizmoReleased();
});
gizmo.addEventListener('objectChange', () => {
  if (app.activeGroup >= 0) markTransformDirty(app.activeGroup);
});

export function onState(m) {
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
export function refreshGroups() {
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

export function attachGizmo() {
  const g = app.activeGroup;
  if (app.tool === 'move' && g >= 0 && g < app.pivots.length && app.groupCounts[g] > 0) gizmo.attach(app.pivots[g]);
  else gizmo.detach();
  updateMarkerSizes();
}

export function updateMarkerSizes() {
  const s = Math.max(app.meanEdge * 1.6, 1e-6);
  for (const p of app.pivots) for (const m of p.children) m.scale.setScalar(s / Math.max(p.scale.x, 1e-12));
}

export function renderGroupList() {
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

export function renderLegend() {
  const items = [['outside the ROI', COLOUR_OUTSIDE], ['fixed', COLOUR_FIXED], ['ROI', COLOUR_ROI]];
  for (let g = 0; g < app.groups; ++g) items.push([`group ${g + 1}`, groupColour(g)]);
  $('legend').innerHTML = items.map(([t, c]) => `<span><i style="background:${cssColour(c)}"></i>${t}</span>`).join('');
}

export function setActiveGroup(g) {
  app.activeGroup = g;
  attachGizmo();
  renderGroupList();
  app.needsRender = true;
}

// Move tool: a click on another group's pivot marker makes that group active.
export function maybePickPivot(e) {
  if (app.pivots.length === 0 || gizmo.dragging) return;
  const rect = canvas.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1), camera);
  const markers = app.pivots.flatMap((p) => p.children).filter((m) => m.visible);
  const hits = raycaster.intersectObjects(markers, false);
  if (hits.length && hits[0].object.userData.group !== app.activeGroup) setActiveGroup(hits[0].object.userData.group);
}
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

export function flushTransforms(end = false) {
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

export function newGroup() {
  send({ type: 'new_group' }, 'Making a new group');
  // The new group becomes the active one when the server's state names it.
  app.wantGroup = app.groups;
  setBrush('control');
}

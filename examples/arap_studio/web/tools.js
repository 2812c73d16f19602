// The panel's tools and buttons: the tool (brush or move), the brush, its size, the gizmo's mode,
// the shading and wireframe switches, the one-request buttons (undo, redo, reset, ...), the mode
// hint under the viewport, and the help.
import { $, app } from './app.js';
import { gizmo, frameMesh } from './viewer.js';
import { brushCircle, brushRadius, strokeGroup } from './brush.js';
import { attachGizmo, newGroup } from './groups.js';
import { setShading, setWire } from './mesh.js';
import { send } from './connection.js';

export function setTool(t) {
  app.tool = t;
  for (const b of document.querySelectorAll('#tool-seg button')) b.classList.toggle('active', b.dataset.tool === t);
  if (t !== 'brush') brushCircle.visible = false;
  attachGizmo();
  updateHint();
  app.needsRender = true;
}
export function setBrush(b) {
  app.brush = b;
  for (const x of document.querySelectorAll('#brush-seg button')) x.classList.toggle('active', x.dataset.brush === b);
  setTool('brush');
}
export function setK(k) {
  app.k = Math.max(0, Math.min(12, k));
  $('brush-size').value = app.k;
  $('brush-k').textContent = app.k;
  if (brushCircle.visible) brushCircle.scale.setScalar(brushRadius());
  app.needsRender = true;
}
export function setGizmoMode(m) {
  gizmo.setMode(m);
  for (const b of document.querySelectorAll('#gizmo-seg button')) b.classList.toggle('active', b.dataset.gizmo === m);
  updateHint();
  app.needsRender = true;
}
export function updateHint() {
  const h = app.tool === 'brush'
    ? `Brush: ${app.brush === 'roi' ? 'ROI' : app.brush === 'control' ? `controls of group ${strokeGroup() + 1}` : 'erase'} · ${app.k}-ring · drag on the mesh`
    : `Move: ${gizmo.mode} group ${app.activeGroup + 1 || '–'} · drag the gizmo`;
  $('mode-hint').textContent = h;
}
export function toggleHelp(show) { $('help').hidden = !(show ?? $('help').hidden); }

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

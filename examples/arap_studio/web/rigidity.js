// The rigidity overlay (doc/studio.md, `overlay`): the display panel's switch asks the server for
// the per-vertex rigidity errors; each rigidity frame replaces the page's copy, whose colours
// (colour_map.js) then take the place of the ROI and fixed colours, the controls keeping theirs so
// that the handles stay visible; the legend says the scale.
import { $, app } from './app.js';
import { applyFrame } from './protocol.js';
import { clampValue, rampColour, rampGradient, CLAMP_PERCENTILE } from './colour_map.js';
import { send } from './connection.js';

$('rigidity-ramp').style.background = rampGradient();
$('view-rigidity').onchange = (e) => setRigidity(e.target.checked);

export function setRigidity(on) {
  $('view-rigidity').checked = on;
  $('rigidity-legend').hidden = !on;
  app.rigidityOn = on;
  if (!on) app.rigidity = null;
  send({ type: 'overlay', rigidity: on }, on ? 'Showing the rigidity error' : 'Hiding the rigidity error');
  app.colourDirty = true;
}

// A rigidity frame: the errors of every vertex, for the update it names.
export function onRigidity(frame) {
  if (!app.rigidityOn) return; // a frame sent before the server heard the switch go off
  if (!app.rigidity || app.rigidity.length !== app.n) app.rigidity = new Float32Array(app.n);
  applyFrame(frame, app.rigidity);
  app.rigidityClamp = clampValue(app.rigidity);
  app.rigidityUpdate = frame.update;
  $('rigidity-clamp').textContent = app.rigidityClamp > 0 ? app.rigidityClamp.toExponential(2) : '0';
  $('rigidity-scale').title = `red at and above the ${Math.round(100 * CLAMP_PERCENTILE)}th percentile of the errors ` +
    'in the region: the relative fitting error of each rotation cell (0 for a rigid motion, (s - 1)² for a scale by s)';
  app.colourDirty = true;
}

// Writes vertex v's overlay colour into C; false when the overlay is off or has no values yet.
export function rigidityColour(v, C) {
  if (!app.rigidityOn || !app.rigidity) return false;
  rampColour(app.rigidity[v], app.rigidityClamp, C, 3 * v);
  return true;
}

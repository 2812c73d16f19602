// The settings panel: the energy, α, weights, acceleration, mesher, frame budget and distance bound.
// The choices are the server's mesh message's (the names it accepts, doc/studio.md "mesh"); the
// values are its state's, and a change goes to it as one settings message.
import { $, app, toast } from './app.js';
import { send } from './connection.js';

function fillSelect(sel, values, labels) {
  sel.textContent = '';
  for (const v of values) {
    const o = document.createElement('option');
    o.value = v;
    o.textContent = labels ? labels(v) : v;
    sel.appendChild(o);
  }
}

export function fillSettingsChoices(m) {
  // The mesh message always holds the lists (Studio::mesh_message): the server's tables, so a name
  // the server learns (an acceleration, an energy) is a choice here with no change to the page.
  const energies = m.energies;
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
  fillSelect($('set-weights'), m.weights);
  fillSelect($('set-acceleration'), m.accelerations);
  fillSelect($('set-mesher'), m.meshers);
  if (m.defaults) { app.settings = { ...m.defaults, ...app.settings }; showSettings(); }
}

export function showSettings() {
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

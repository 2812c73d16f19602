// The overlay (top left): the server's status message; and the page's own measurements, which
// window.studio.stats holds for the benchmark (the input-to-pixels latency, the page's milliseconds
// per update, the longtask observer's durations).
import * as THREE from 'three';
import { $, app, toast } from './app.js';
import { CODE_CONTROL0 } from './colours.js';

export function onStatus(m) {
  app.status = m;
  const num = (x) => typeof x === 'number' && isFinite(x);
  $('ov-update').textContent = m.update ?? '–';
  $('ov-ups').textContent = num(m.updates_per_second) ? m.updates_per_second.toFixed(1) : '–';
  $('ov-server-ms').textContent = num(m.server_ms) ? m.server_ms.toFixed(1) : '–';
  $('ov-rounds').textContent = m.rounds === undefined ? '–' : `${m.rounds}` + (num(m.total_rounds) ? ` (${m.total_rounds} since the change)` : '');
  // The server reports the energy and the estimated distance in the settle after a drag only (its
  // second round on); the plain updates while the handles move have neither (doc/studio.md).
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

// The measurements' lists keep the last 10,000 values: a long session does not grow them forever.
export function keep(list, value) {
  if (list.length >= 10000) list.splice(0, list.length - 9999);
  list.push(value);
}

// Input-event-to-pixels: a control vertex is at its target in every update (a hard constraint),
// so the probe vertex's position in a shown frame tells which transform the frame includes: the
// sent one whose matrix maps the probe's origin there. Each input event's latency runs to the
// end of the draw of the first frame showing it or a newer one (a coalesced event waited too).
export const tracker = {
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

if ('PerformanceObserver' in window && PerformanceObserver.supportedEntryTypes?.includes('longtask')) {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) { app.stats.longestTask = Math.max(app.stats.longestTask, e.duration); keep(app.stats.longTasks, Math.round(e.duration)); }
  }).observe({ type: 'longtask', buffered: true });
}

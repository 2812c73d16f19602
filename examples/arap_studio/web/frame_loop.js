// The frame loop: send the newest transforms, upload what arrived, slice the normals, draw.
import { $, app } from './app.js';
import { renderer, scene, camera, gizmo, frameMesh } from './viewer.js';
import { pick } from './picking.js';
import { recolour } from './mesh.js';
import { flushTransforms, updateMarkerSizes } from './groups.js';
import { stroke, flushStroke, showBrush, paintAt } from './brush.js';
import { keep, tracker } from './overlay.js';

// Normals left after a frame's slice go on between frames, in tasks of at most 6 ms, so that a slow
// frame rate (a software renderer, a large mesh) does not hold them back; the next frame uploads
// what they wrote.
let normalsTask = false;
function scheduleNormals() {
  if (normalsTask || !app.normals || !app.normals.pending) return;
  normalsTask = true;
  setTimeout(() => {
    normalsTask = false;
    if (!app.smooth || !app.normals || !app.normals.pending) return;
    app.normals.run(6);
    app.needsRender = true;
    scheduleNormals();
  }, 0);
}

export function frame(now) {
  requestAnimationFrame(frame);
  if (app.dirtyGroups.size) flushTransforms();
  if (!app.geometry) return;
  if (stroke.active) flushStroke();
  const t0 = performance.now();
  if (app.pointerMoved && stroke.pointer) {
    app.pointerMoved = false;
    const wants = app.tool === 'brush' || stroke.active || stroke.pointer.shift;
    const hit = wants && !gizmo.dragging ? pick(stroke.pointer.x, stroke.pointer.y) : null;
    stroke.shift = stroke.pointer.shift;
    showBrush(hit);
    if (stroke.active && hit) paintAt(hit);
  }
  const pos = app.geometry.attributes.position;
  let shown = false;
  const firstFrame = !app.framed; // the first frame also frames, colours and builds: not an update's cost
  if (app.positionRange) {
    const [lo, hi] = app.positionRange;
    pos.clearUpdateRanges();
    pos.addUpdateRange(3 * lo, 3 * (hi - lo));
    pos.needsUpdate = true;
    app.positionRange = null;
    if (!app.framed) {
      app.meanEdge = app.topo.meanEdgeLength(pos.array);
      frameMesh();
      app.framed = true;
      recolour();
      updateMarkerSizes();
      if (app.smooth) app.normals.markAll();
    }
    shown = app.pendingShow;
    app.pendingShow = false;
    app.needsRender = true;
  }
  if (app.smooth && app.normals.pending) {
    // The first full pass may take several frames on a large mesh; later ones touch the moved part.
    app.normals.run(6);
    scheduleNormals();
  }
  if (app.smooth) {
    const r = app.normals.takeRange();
    if (r) {
      const nrm = app.geometry.attributes.normal;
      nrm.clearUpdateRanges();
      nrm.addUpdateRange(r.start, r.count);
      nrm.needsUpdate = true;
      app.needsRender = true;
    }
  }
  if (app.colourDirty) recolour();
  if (app.needsRender) {
    app.needsRender = false;
    renderer.render(scene, camera);
    app.stats.frames++;
  }
  if (shown && !firstFrame) {
    const ms = performance.now() - t0 + app.stats.decodeMs;
    app.stats.pageMs = ms;
    app.stats.updatesShown++;
    keep(app.stats.pageMsAll, ms);
    $('ov-page-ms').textContent = ms.toFixed(1);
    tracker.shown(performance.now());
  }
}

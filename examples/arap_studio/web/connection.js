// The connection: the WebSocket to arap_studio (the token of the page's address), its state in the
// header and the banner when it drops, sending requests (each with an id, so that an error reply
// names what failed), and the dispatch of the server's JSON messages and binary frames.
import { decodeFrame, applyFrame, FRAME_POSITIONS_F32, FRAME_POSITIONS_F64, FRAME_TRIANGLES, FRAME_SELECTION, FRAME_RIGIDITY, FRAME_FACE_SIZES } from './protocol.js';
import { $, app, toast } from './app.js';
import { onMesh, buildMesh } from './mesh.js';
import { onState, refreshGroups } from './groups.js';
import { onStatus } from './overlay.js';
import { onFile, fillSaveFormats } from './files.js';
import { stroke } from './brush.js';
import { onRigidity } from './rigidity.js';

export function connect() {
  const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const url = `${proto}//${location.host}/ws` + (app.token ? `?token=${encodeURIComponent(app.token)}` : '');
  const ws = new WebSocket(url);
  ws.binaryType = 'arraybuffer';
  app.ws = ws;
  setConn('connecting', 'connecting…');
  ws.onopen = () => {
    setConn('on', 'connected');
    $('banner').hidden = true;
    send({ type: 'hello' });
    if (app.rigidityOn) send({ type: 'overlay', rigidity: true }); // a new connection starts without it
  };
  ws.onclose = (e) => {
    setConn('off', 'offline');
    const why = e.code === 1006 ? 'the connection was refused or dropped' : `code ${e.code}${e.reason ? ': ' + e.reason : ''}`;
    showBanner(`Disconnected from the studio server (${why}). Is arap_studio still running, and is the address's token right?`);
  };
  ws.onmessage = (e) => {
    if (typeof e.data === 'string') onJson(e.data);
    else onBinary(e.data);
  };
}

function setConn(cls, text) {
  const c = $('conn');
  c.className = 'conn ' + (cls === 'on' ? 'on' : cls === 'off' ? 'off' : '');
  c.textContent = text;
}

function showBanner(text) {
  const b = $('banner');
  b.textContent = text;
  const again = document.createElement('button');
  again.textContent = 'Reconnect';
  again.onclick = () => connect();
  b.appendChild(again);
  b.hidden = false;
}

// Sends a message; `what` names it in an error toast ("Loading the selection").
export function send(msg, what) {
  if (!app.ws || app.ws.readyState !== WebSocket.OPEN) {
    if (what) toast('error', `${what}: not connected to the server`);
    return -1;
  }
  const id = app.nextId++;
  msg.id = id;
  if (what) app.pending.set(id, what);
  app.ws.send(JSON.stringify(msg));
  return id;
}

function onJson(text) {
  let m;
  try { m = JSON.parse(text); } catch (err) { toast('error', 'The server sent a message that is not JSON', String(err)); return; }
  const what = m.id !== undefined ? app.pending.get(m.id) : undefined;
  if (m.id !== undefined) app.pending.delete(m.id);
  switch (m.type) {
    case 'mesh': onMesh(m); fillSaveFormats(m); break;
    case 'state': onState(m); break;
    case 'status': onStatus(m); break;
    case 'error': toast('error', what ? `${what} failed` : 'The server refused a request', m.message); break;
    case 'file': onFile(m, what); break;
    case 'ok': if (what) toast('ok', `${what}: done`); break;
    default: break; // a newer server's message: nothing to do with it
  }
}

function onBinary(buffer) {
  const t0 = performance.now();
  let frame;
  try { frame = decodeFrame(buffer); } catch (err) { toast('error', 'A binary frame from the server does not parse', err.message); return; }
  if (frame.kind === FRAME_TRIANGLES) {
    if (!app.mesh || frame.vertices !== app.mesh.triangles) return;
    // A polygon mesh's face sizes follow: the mesh is built when they arrive.
    if (app.mesh.faces > 0) app.trianglesFrame = frame; else buildMesh(frame);
    return;
  }
  if (frame.kind === FRAME_FACE_SIZES) {
    if (app.trianglesFrame && app.mesh && frame.vertices === app.mesh.faces) buildMesh(app.trianglesFrame, frame);
    app.trianglesFrame = null;
    return;
  }
  if (!app.geometry || frame.vertices !== app.n) return; // a frame of a mesh we no longer show
  if (frame.kind === FRAME_POSITIONS_F32) {
    const pos = app.geometry.attributes.position;
    const range = applyFrame(frame, pos.array, app.smooth ? (first, count) => app.normals.markRun(first, count) : null);
    if (range) {
      app.positionRange = app.positionRange ? [Math.min(app.positionRange[0], range[0]), Math.max(app.positionRange[1], range[1])] : range;
    }
    app.update = frame.update;
    app.pendingShow = true;
    app.stats.decodeMs = performance.now() - t0;
  } else if (frame.kind === FRAME_SELECTION) {
    applyFrame(frame, app.codes);
    if (!stroke.active) app.preview.set(app.codes);
    app.colourDirty = true;
    refreshGroups();
  } else if (frame.kind === FRAME_RIGIDITY) {
    onRigidity(frame);
  } else if (frame.kind === FRAME_POSITIONS_F64) {
    app.lastF64 = frame; // get_positions: the tests read it
  }
}

// Files: opening a mesh, loading a .sel or a .def through the page's file chooser (sent to the
// server as text or base64), and saving the mesh (in the formats its kind allows), the selection or
// the session (the server's file message, downloaded).
import { $, app, toast } from './app.js';
import { send } from './connection.js';

const fileInput = $('file-input');
function chooseFile(accept, onFile) {
  fileInput.accept = accept;
  fileInput.value = '';
  fileInput.onchange = () => { if (fileInput.files[0]) onFile(fileInput.files[0]); };
  fileInput.click();
}

function base64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

function checkSize(file, what) {
  const limit = app.mesh?.limits?.max_upload_bytes;
  if (limit && file.size > limit) {
    toast('error', `${what}: ${file.name} is too large`, `${file.size.toLocaleString('en')} bytes; the studio takes at most ${limit.toLocaleString('en')}`);
    return false;
  }
  return true;
}

$('btn-load-mesh').onclick = () => chooseFile('.off,.obj,.ply,.stl,.mesh,.vtk,.vtu,.node,.ele', async (f) => {
  if (!checkSize(f, 'Opening a mesh')) return;
  const data = base64(new Uint8Array(await f.arrayBuffer()));
  send({ type: 'load_mesh', name: f.name, data }, `Opening ${f.name}`);
});
$('btn-load-sel').onclick = () => chooseFile('.sel,.txt', async (f) => {
  if (!checkSize(f, 'Loading a selection')) return;
  send({ type: 'load_selection', sel: await f.text() }, `Loading the selection ${f.name}`);
});
$('btn-load-def').onclick = () => chooseFile('.def,.txt', async (f) => {
  if (!checkSize(f, 'Loading a transform')) return;
  const msg = { type: 'load_transform', def: await f.text() };
  if (app.activeGroup >= 0) msg.group = app.activeGroup;
  send(msg, `Loading the transform ${f.name}`);
});
// The save menu's formats: a tetrahedral mesh is also written whole (doc/studio.md, save), a
// surface only as a surface. The choice stays when the new mesh offers it.
const SURFACE_FORMATS = [['off', 'OFF'], ['obj', 'OBJ'], ['ply', 'PLY']];
const VOLUME_FORMATS = [['mesh', 'MEDIT .mesh (tetrahedra)'], ['vtk', 'VTK (tetrahedra)'], ['vtu', 'VTU (tetrahedra)']];
export function fillSaveFormats(m) {
  const select = $('save-format');
  const was = select.value;
  select.replaceChildren();
  for (const [value, label] of m.tetrahedral ? [...SURFACE_FORMATS, ...VOLUME_FORMATS] : SURFACE_FORMATS) {
    const o = document.createElement('option');
    o.value = value;
    o.textContent = label;
    select.appendChild(o);
  }
  select.value = [...select.options].some((o) => o.value === was) ? was : 'off';
  select.title = m.tetrahedral ? 'format of the saved mesh: its boundary (OFF, OBJ, PLY) or its tetrahedra' : 'format of the saved mesh';
}

$('btn-save-mesh').onclick = () => send({ type: 'save', what: 'mesh', format: $('save-format').value }, 'Saving the mesh');
$('btn-save-sel').onclick = () => send({ type: 'save', what: 'selection' }, 'Saving the selection');
$('btn-save-session').onclick = () => send({ type: 'save', what: 'session' }, 'Saving the session');

export function onFile(m, what) {
  const files = Array.isArray(m.files) ? m.files : [{ name: m.name, text: m.text }];
  for (const f of files) if (f.name && typeof f.text === 'string') download(f.name, f.text);
  if (m.what === 'session') $('cmdline').value = m.command || `no command line: ${m.note || 'the server gave none'}`;
  const where = m.folder ? ` (also written to ${m.folder})` : '';
  toast('ok', what ? `${what}: done` : 'Saved', files.map((f) => f.name).join(', ') + where);
  if (m.what === 'session' && !m.command && m.note) toast('error', 'The session has no arap_deform command line', m.note);
  app.lastFile = m;
}

function download(name, text) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

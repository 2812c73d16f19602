// The keyboard shortcuts (the help lists them; doc/studio_page.md). Keys typed into the panel's
// fields are theirs.
import { $, app } from './app.js';
import { frameMesh } from './viewer.js';
import { send } from './connection.js';
import { setTool, setBrush, setK, setGizmoMode, updateHint, toggleHelp } from './tools.js';
import { newGroup, setActiveGroup } from './groups.js';
import { setShading, setWire } from './mesh.js';

window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
  const k = e.key;
  const ctrl = e.ctrlKey || e.metaKey;
  if (ctrl && (k === 'z' || k === 'Z')) { e.preventDefault(); send({ type: e.shiftKey ? 'redo' : 'undo' }, e.shiftKey ? 'Redo' : 'Undo'); return; }
  if (ctrl && (k === 'y' || k === 'Y')) { e.preventDefault(); send({ type: 'redo' }, 'Redo'); return; }
  if (ctrl && (k === 's' || k === 'S')) { e.preventDefault(); $('btn-save-session').click(); return; }
  if (ctrl && (k === 'a' || k === 'A')) { e.preventDefault(); $('btn-all-roi').click(); return; }
  if (ctrl || e.altKey) return;
  switch (k) {
    case 'w': case 'W': case 't': case 'T': case 'g': case 'G': setGizmoMode('translate'); if (app.tool !== 'move') setTool('move'); break;
    case 'e': case 'E': case 'r': case 'R': setGizmoMode('rotate'); if (app.tool !== 'move') setTool('move'); break;
    case 'q': case 'Q': $('gizmo-local').click(); break;
    case 'b': case 'B': setTool('brush'); break;
    case 'm': case 'M': setTool('move'); break;
    case '1': setBrush('roi'); break;
    case '2': setBrush('control'); break;
    case '3': setBrush('erase'); break;
    case '[': setK(app.k - 1); break;
    case ']': setK(app.k + 1); break;
    case 'n': case 'N': newGroup(); break;
    case 'Tab': e.preventDefault(); if (app.groups) setActiveGroup((app.activeGroup + 1) % app.groups); break;
    case 'Delete': case 'Backspace': if (app.activeGroup >= 0) send({ type: 'delete_group', group: app.activeGroup }, `Deleting group ${app.activeGroup + 1}`); break;
    case 'f': case 'F': frameMesh(); break;
    case 'z': setWire(!$('view-wire').checked); break;
    case 'Z': setShading(!app.smooth); break;
    case 'h': case 'H': case '?': toggleHelp(); break;
    case 'Escape': toggleHelp(false); break;
    default: return;
  }
  updateHint();
});

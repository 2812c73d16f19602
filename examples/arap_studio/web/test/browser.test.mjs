// The studio in a real browser: arap_studio on a mesh, its page in headless chromium driven by
// real mouse and key events (puppeteer-core), checked against the library through arap_deform.
//
//   node browser.test.mjs --server arap_studio --tool arap_deform --mesh cactus.off --work DIR
//                         [--chromium /usr/bin/chromium] [--screenshot doc/fig/studio_drag.png]
//
// What it checks: the access rules (no token, a wrong token, a foreign Host or Origin, paths out of
// the web folder: refused); that the mesh is drawn (the pixels the GPU pick says the mesh covers
// differ from the background, the others do not); that a ROI painted with the brush, a handle
// painted with the control brush and a drag of its gizmo give, once converged, the positions of
// arap_deform run on the saved .sel/.def with the saved command line (to 1e-9 of the diagonal);
// that a bad upload through the page's file chooser leaves the session bit for bit as it was; that the
// rigidity overlay colours the shape by its errors; and that the save menu offers a tetrahedral
// mesh's formats and a quad mesh is drawn by its quads.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';
import { launch } from './chromium.mjs';

const WEB = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { values: opt } = parseArgs({
  options: {
    server: { type: 'string' }, tool: { type: 'string' }, mesh: { type: 'string' }, work: { type: 'string' },
    chromium: { type: 'string' }, screenshot: { type: 'string' },
  },
});
for (const k of ['server', 'tool', 'mesh', 'work']) if (!opt[k]) { console.error(`browser.test.mjs: --${k} is required`); process.exit(2); }
for (const k of ['server', 'tool', 'mesh', 'work', 'screenshot']) if (opt[k]) opt[k] = path.resolve(opt[k]);
if (opt.chromium) process.env.ARAP_CHROMIUM = opt.chromium;
fs.rmSync(opt.work, { recursive: true, force: true });
fs.mkdirSync(opt.work, { recursive: true });
const OUT = path.join(opt.work, 'out');
const DOWNLOADS = path.join(opt.work, 'downloads');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// ---------------------------------------------------------------------------------------------
// The server: its first line on stdout is the page's address with the token.
let server, url, port, token, browser, closeBrowser, page;
const serverLog = [];

async function startServer() {
  server = spawn(opt.server, [opt.mesh, '--port', '0', '--out-dir', OUT, '--web-dir', WEB], { stdio: ['ignore', 'pipe', 'pipe'] });
  server.stderr.on('data', (d) => serverLog.push(d.toString()));
  const first = await new Promise((resolve, reject) => {
    let buf = '';
    const timer = setTimeout(() => reject(new Error(`no address from arap_studio in 60 s; stderr: ${serverLog.join('')}`)), 60000);
    server.stdout.on('data', (d) => {
      buf += d.toString();
      const nl = buf.indexOf('\n');
      if (nl >= 0) { clearTimeout(timer); resolve(buf.slice(0, nl).trim()); }
    });
    server.on('exit', (code) => reject(new Error(`arap_studio exited (${code}) before printing its address: ${serverLog.join('')}`)));
  });
  const m = /^http:\/\/127\.0\.0\.1:(\d+)\/\?token=([0-9a-f]{32})$/.exec(first);
  assert.ok(m, `the first line is the address with its token: ${first}`);
  url = first;
  port = Number(m[1]);
  token = m[2];
}

// A raw HTTP/1.1 request (Host and Origin exactly as given, which http.request would not allow
// for Host): the status code of the reply.
function rawStatus(lines) {
  return new Promise((resolve, reject) => {
    const s = net.connect(port, '127.0.0.1', () => s.write(lines.join('\r\n') + '\r\n\r\n'));
    let data = '';
    s.setTimeout(10000, () => { s.destroy(); reject(new Error('no reply in 10 s')); });
    s.on('data', (d) => {
      data += d.toString('latin1');
      const m = /^HTTP\/1\.1 (\d{3})/.exec(data);
      if (m) { s.destroy(); resolve(Number(m[1])); }
    });
    s.on('error', reject);
    s.on('close', () => resolve(/^HTTP\/1\.1 (\d{3})/.exec(data)?.[1] ? Number(/^HTTP\/1\.1 (\d{3})/.exec(data)[1]) : -1));
  });
}
const get = (target, headers = []) => rawStatus([`GET ${target} HTTP/1.1`, `Host: 127.0.0.1:${port}`, 'Connection: close', ...headers]);
const upgrade = (target, origin, host = `127.0.0.1:${port}`) => rawStatus([
  `GET ${target} HTTP/1.1`, `Host: ${host}`, 'Upgrade: websocket', 'Connection: Upgrade',
  'Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==', 'Sec-WebSocket-Version: 13', ...(origin ? [`Origin: ${origin}`] : [])]);

// ---------------------------------------------------------------------------------------------
// The page.
async function waitFor(fn, what, timeout = 60000, ...args) {
  try {
    await page.waitForFunction(fn, { timeout, polling: 50 }, ...args);
  } catch (e) {
    const st = await page.evaluate(() => JSON.stringify({ status: window.studio?.status, errors: window.studio?.errors })).catch(() => '');
    throw new Error(`${what}: not within ${timeout / 1000} s (${st}); server: ${serverLog.join('').slice(-2000)}`);
  }
}

// Waits for a converged status newer than `after` (the update number).
async function converged(after, what) {
  await waitFor((u) => studio.status && studio.status.phase === 'converged' && studio.status.update > u && !studio.pendingShow && !studio.positionRange,
    what, 90000, after);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function positionsF64() {
  return page.evaluate(async () => {
    const before = studio.lastF64;
    studio.send({ type: 'get_positions', precision: 'f64' });
    while (studio.lastF64 === before) await new Promise((r) => setTimeout(r, 20));
    const f = studio.lastF64;
    const out = new Array(3 * f.vertices);
    for (const run of f.runs) for (let i = 0; i < run.data.length; ++i) out[3 * run.first + i] = run.data[i];
    return out;
  });
}

// Pixels of a screenshot at the given points, decoded by the browser's own PNG decoder.
async function screenshotPixels(points) {
  const png = await page.screenshot({ encoding: 'base64' });
  return page.evaluate(async (b64, pts) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    return pts.map(([x, y]) => { const i = 4 * (Math.round(y) * bmp.width + Math.round(x)); return [d[i], d[i + 1], d[i + 2]]; });
  }, png, points);
}

function readOffVertices(file) {
  const words = fs.readFileSync(file, 'utf8').split('\n').filter((l) => !l.trim().startsWith('#')).join(' ').trim().split(/\s+/);
  assert.equal(words[0], 'OFF', `${file} is an OFF file`);
  const n = Number(words[1]);
  return words.slice(4, 4 + 3 * n).map(Number);
}

function maxDistance(a, b) {
  assert.equal(a.length, b.length, 'as many coordinates');
  let worst = 0;
  for (let i = 0; i < a.length; i += 3) worst = Math.max(worst, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return worst;
}

test.before(async () => {
  await startServer();
  ({ browser, close: closeBrowser } = await launch({ width: 1280, height: 800 }));
  page = await browser.newPage();
  const cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: DOWNLOADS });
  page.on('pageerror', (e) => serverLog.push(`page error: ${e.message}\n`));
});

test.after(async () => {
  if (closeBrowser) await closeBrowser();
  if (server && server.exitCode === null) {
    server.kill('SIGTERM');
    const code = await new Promise((r) => { server.on('exit', (c, sig) => r(c ?? sig)); setTimeout(() => r('no exit in 10 s'), 10000); });
    assert.equal(code, 0, `arap_studio exits with 0 on SIGTERM; its standard error: ${serverLog.join('').slice(-1500)}`);
  }
});

test('the server refuses a missing or wrong token, foreign Hosts and Origins, and paths out of its folder', async () => {
  assert.equal(await get(`/?token=${token}`), 200);
  assert.equal(await get('/'), 403, 'no token');
  assert.equal(await get(`/?token=${'0'.repeat(32)}`), 403, 'a wrong token');
  assert.equal(await get(`/static/studio.js?token=${token}`), 200);
  assert.equal(await get('/static/studio.js'), 403, 'a static file without the token');
  assert.equal(await get('/static/studio.js', [`Cookie: arap_token=${token}`]), 200, 'the cookie is the token');
  assert.equal(await rawStatus([`GET /?token=${token} HTTP/1.1`, `Host: attacker.example:${port}`, 'Connection: close']), 403, 'DNS rebinding: a foreign Host');
  for (const target of ['/static/../package.json', '/static/..%2fpackage.json', '/static/%2e%2e/package.json', '/../../etc/passwd',
    '/static/node_modules/three/package.json', '/static/test/browser.test.mjs', '/static//etc/passwd', '/static/three/package.json'])
    assert.equal(await get(`${target}${target.includes('?') ? '&' : '?'}token=${token}`), 404, target);
  assert.equal(await get(`/static/three/build/three.module.js?token=${token}`), 200, 'three.js is served');
  assert.equal(await upgrade(`/ws?token=${token}`, 'http://attacker.example'), 403, 'a foreign Origin');
  assert.equal(await upgrade(`/ws?token=${token}`, null), 403, 'no Origin');
  assert.equal(await upgrade('/ws', `http://127.0.0.1:${port}`), 403, 'the WebSocket without the token');
  assert.equal(await upgrade(`/ws?token=${token}`, `http://127.0.0.1:${port}`), 101, 'the page\'s own upgrade');
});

test('the page draws the mesh', async () => {
  await page.goto(url, { waitUntil: 'load' });
  const t0 = Date.now();
  await waitFor(() => window.studio && studio.framed && studio.normals && studio.normals.pending === 0, 'the mesh shown');
  console.log(`# the page showed the mesh ${Date.now() - t0} ms after the navigation; its longest task: ${await page.evaluate(() => studio.stats.longestTask)} ms`);
  const { points, onMesh } = await page.evaluate(() => {
    const r = document.getElementById('canvas').getBoundingClientRect();
    const points = [], onMesh = [];
    for (let i = 0; i < 24; ++i) for (let j = 0; j < 16; ++j) {
      const x = r.left + (i + 0.5) * r.width / 24, y = r.top + (j + 0.5) * r.height / 16;
      if (document.elementFromPoint(x, y) !== document.getElementById('canvas')) continue; // under the overlay
      points.push([x, y]);
      onMesh.push(!!studio.pickAt(x, y));
    }
    return { points, onMesh };
  });
  const covered = onMesh.filter(Boolean).length;
  assert.ok(covered >= 20, `the mesh covers ${covered} of ${points.length} sample points`);
  const withMesh = await screenshotPixels(points);
  await page.evaluate(() => { studio.surface.visible = false; studio.wire.visible = false; studio.needsRender = true; });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const background = await screenshotPixels(points);
  await page.evaluate(() => { studio.surface.visible = true; studio.wire.visible = document.getElementById('view-wire').checked; studio.needsRender = true; });
  const differs = withMesh.map((p, i) => Math.abs(p[0] - background[i][0]) + Math.abs(p[1] - background[i][1]) + Math.abs(p[2] - background[i][2]) > 12);
  let hitDiffers = 0, missSame = 0;
  for (let i = 0; i < points.length; ++i) { if (onMesh[i] && differs[i]) ++hitDiffers; if (!onMesh[i] && !differs[i]) ++missSame; }
  // Antialiased silhouettes blur a few samples either way.
  assert.ok(hitDiffers >= 0.95 * covered, `${hitDiffers} of the ${covered} samples on the mesh differ from the background`);
  assert.ok(missSame >= 0.95 * (points.length - covered), `${missSame} of the ${points.length - covered} samples off the mesh are background`);
});

let dragged; // the converged positions after the drag

test('a painted ROI, a handle and a mouse drag give arap_deform\'s deformation of the saved session', async () => {
  const diagonal = await page.evaluate(() => studio.mesh.diagonal);
  // A tight distance rule, so that the server's shape (reached through the drag) and the tool's
  // (from rest) are the same minimum to far below 1e-9 of the diagonal.
  await page.evaluate(() => { const i = document.getElementById('set-converge'); i.value = '1e-11'; i.dispatchEvent(new Event('change')); });
  await waitFor(() => studio.settings.converge_to === 1e-11, 'the converge_to setting');

  // The ROI: the whole arm on the right, as a person paints a tube: three strokes of the brush
  // (key 1, a 12-ring) down its straight part, along its left side, its middle and its right side,
  // so that the k-rings meet behind it (a strip left fixed at the back would make the drag a
  // different problem from the one the saved files pose, with several minima).
  const tip = await page.evaluate(() => {
    const n = studio.n, xs = new Float64Array(n), ys = new Float64Array(n);
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let v = 0; v < n; ++v) {
      const c = studio.vertexClient(v); xs[v] = c.x; ys[v] = c.y;
      x0 = Math.min(x0, c.x); x1 = Math.max(x1, c.x); y0 = Math.min(y0, c.y); y1 = Math.max(y1, c.y);
    }
    // the topmost vertices right of the middle, nearest the top first, the first one the pick sees
    const right = [];
    for (let v = 0; v < n; ++v) if (xs[v] > x0 + 0.65 * (x1 - x0)) right.push(v);
    right.sort((a, b) => ys[a] - ys[b]);
    for (const v of right.slice(0, 60)) {
      if (!studio.pickAt(xs[v], ys[v] + 3)) continue;
      // the arm's width on the screen a little below the tip
      const y = ys[v] + 0.06 * (y1 - y0);
      let left = Infinity, rightEdge = -Infinity;
      for (let x = xs[v] - 80; x <= xs[v] + 80; x += 2) if (studio.pickAt(x, y)) { left = Math.min(left, x); rightEdge = Math.max(rightEdge, x); }
      return { v, x: xs[v], y: ys[v] + 3, height: y1 - y0, left, right: rightEdge, below: y };
    }
    return null;
  });
  assert.ok(tip && tip.right - tip.left > 10, `the arm on the right, its tip and width on the screen: ${JSON.stringify(tip)}`);
  await page.keyboard.press('1');
  for (let i = 0; i < 10; ++i) await page.keyboard.press(']');
  const w = tip.right - tip.left;
  for (const x of [tip.left + 0.15 * w, (tip.left + tip.right) / 2, tip.right - 0.15 * w]) {
    await page.mouse.move(x, tip.below);
    await page.mouse.down();
    for (let i = 1; i <= 12; ++i) { await page.mouse.move(x, tip.below + (i / 12) * tip.height / 8); await sleep(16); }
    await page.mouse.up();
  }
  await waitFor(() => document.getElementById('sel-meta').textContent.match(/^[1-9]/), 'the ROI painted');
  const roi = await page.evaluate(() => studio.codes.reduce((a, c) => a + (c >= 1), 0));
  assert.ok(roi > 100, `the stroke painted ${roi} vertices into the ROI`);

  // The handle: the control brush (key 2, a 2-ring) clicked on the tip.
  await page.keyboard.press('2');
  for (let i = 0; i < 10; ++i) await page.keyboard.press('[');
  await page.mouse.click(tip.x, tip.y + 2);
  await waitFor(() => studio.groups === 1 && studio.groupCounts[0] > 0 && studio.pivots[0], 'the handle group');
  const handles = await page.evaluate(() => studio.groupCounts[0]);
  assert.ok(handles >= 3, `the handle has ${handles} vertices`);
  const u0 = await page.evaluate(() => studio.status?.update ?? 0);
  await converged(u0 - 1, 'the shape after the selection');

  // The drag: W, then the gizmo's centre handle dragged with real mouse events.
  await page.keyboard.press('w');
  await sleep(100);
  const p0 = await page.evaluate(() => studio.pivotClient(0));
  await page.mouse.move(p0.x, p0.y);
  await sleep(50);
  await page.mouse.down();
  const sent0 = await page.evaluate(() => studio.nextId);
  for (let i = 1; i <= 40; ++i) { await page.mouse.move(p0.x + i * 1.6, p0.y + i * 0.3); await sleep(16); }
  await page.mouse.up();
  const sent = await page.evaluate((s) => studio.nextId - s, sent0);
  assert.ok(sent >= 5, `the drag sent ${sent} messages`);
  const u1 = await page.evaluate(() => studio.status?.update ?? 0);
  await converged(u1, 'the shape after the drag');
  const moved = await page.evaluate(() => studio.groupInfo[0].matrix.slice(12, 15));
  assert.ok(Math.hypot(...moved) > 0.01 * diagonal, `the handle moved by ${moved}`);
  if (opt.screenshot) await page.screenshot({ path: opt.screenshot });
  await page.screenshot({ path: path.join(opt.work, 'studio_drag.png') });

  dragged = await positionsF64();
  const rest = readOffVertices(opt.mesh);
  assert.ok(maxDistance(dragged, rest) > 0.01 * diagonal, 'the drag deformed the mesh');

  // The session as the page saves it: Ctrl+S.
  const before = await page.evaluate(() => studio.lastFile);
  await page.keyboard.down('Control'); await page.keyboard.press('s'); await page.keyboard.up('Control');
  await waitFor((b) => studio.lastFile && studio.lastFile !== b && studio.lastFile.what === 'session', 'the saved session', 30000, before);
  const file = await page.evaluate(() => studio.lastFile);
  assert.ok(file.command, `the session has a command line (note: ${file.note})`);
  const dir = path.join(opt.work, 'session');
  fs.mkdirSync(dir, { recursive: true });
  for (const f of file.files) {
    assert.match(f.name, /^[A-Za-z0-9_.-]+$/);
    fs.writeFileSync(path.join(dir, f.name), f.text);
    assert.equal(fs.readFileSync(path.join(OUT, f.name), 'utf8'), f.text, `${f.name} is also in the output folder`);
  }
  // The page hands each file to the browser as a download.
  for (const f of file.files) {
    const where = path.join(DOWNLOADS, f.name);
    for (let t = 0; t < 100 && !fs.existsSync(where); ++t) await sleep(50);
    assert.equal(fs.readFileSync(where, 'utf8'), f.text, `${f.name} downloaded`);
  }
  // The command line as saved, with the tool's path for its first word.
  const words = file.command.trim().split(/\s+/);
  assert.equal(words[0], 'arap_deform');
  assert.ok(!/[;&|`$<>]/.test(file.command), 'a plain command line');
  const outIndex = words.indexOf('--out');
  assert.ok(outIndex > 0, 'the command names its output');
  execFileSync(opt.tool, [...words.slice(1), '--quiet'], { cwd: dir, stdio: ['ignore', 'ignore', 'inherit'], timeout: 120000 });
  const byTool = readOffVertices(path.join(dir, words[outIndex + 1]));
  const d = maxDistance(dragged, byTool) / diagonal;
  console.log(`# the server's converged drag against arap_deform on the saved session: ${d.toExponential(2)} of the diagonal`);
  assert.ok(d <= 1e-9, `server and arap_deform differ by ${d} of the diagonal`);
  // And on the original mesh file, with the saved selection and transform only.
  const sel = words[words.indexOf('--sel') + 1], def = words[words.indexOf('--def') + 1];
  const energy = words.includes('--energy') ? ['--energy', words[words.indexOf('--energy') + 1]] : [];
  execFileSync(opt.tool, [opt.mesh, '--sel', path.join(dir, sel), '--def', path.join(dir, def), ...energy, '--converge-to', '1e-11',
    '--out', path.join(dir, 'from_original.off'), '--quiet'], { stdio: ['ignore', 'ignore', 'inherit'], timeout: 120000 });
  const d2 = maxDistance(dragged, readOffVertices(path.join(dir, 'from_original.off'))) / diagonal;
  assert.ok(d2 <= 1e-9, `server and arap_deform on the original mesh differ by ${d2} of the diagonal`);
});

test('a bad upload gets a message in the page and leaves the session as it was', async () => {
  assert.ok(dragged, 'after the drag');
  const again = await positionsF64();
  assert.equal(maxDistance(again, dragged), 0, 'a converged session stands still');
  const state0 = await page.evaluate(() => JSON.stringify({ n: studio.n, name: studio.mesh.name, groups: studio.groupInfo, codes: Array.from(studio.codes) }));
  const bad = path.join(opt.work, 'broken.off');
  fs.writeFileSync(bad, 'OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 7\n');
  const errors0 = await page.evaluate(() => (studio.errors || []).length);
  const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 10000 }), page.click('#btn-load-mesh')]);
  await chooser.accept([bad]);
  await waitFor((e0) => (studio.errors || []).length > e0, 'the error message', 30000, errors0);
  const message = await page.evaluate(() => studio.errors.at(-1));
  assert.match(message, /^Opening broken\.off failed: .{10,}/, `the server's reason is shown: ${message}`);
  const shown = await page.evaluate(() => [...document.querySelectorAll('#toasts .toast.error')].map((t) => t.textContent).join(' | '));
  assert.match(shown, /broken\.off/, 'the message is on the page');
  await sleep(300);
  const state1 = await page.evaluate(() => JSON.stringify({ n: studio.n, name: studio.mesh.name, groups: studio.groupInfo, codes: Array.from(studio.codes) }));
  assert.equal(state1, state0, 'mesh, groups and selection unchanged');
  const after = await positionsF64();
  const changed = after.reduce((k, x, i) => k + (x !== dragged[i]), 0);
  assert.equal(changed, 0, `${changed} coordinates changed, by up to ${maxDistance(after, dragged)}`);
});

test('the rigidity overlay colours the dragged shape by its errors, the handles keeping their colour', async () => {
  assert.ok(dragged, 'after the drag');
  const colourOf = (v) => page.evaluate((i) => Array.from(studio.geometry.attributes.color.array.slice(3 * i, 3 * i + 3)), v);
  const roiVertex = await page.evaluate(() => studio.codes.findIndex((c) => c === 1));
  const roiColour = await colourOf(roiVertex);
  await page.click('#view-rigidity');
  await waitFor(() => studio.rigidity && studio.rigidity.length === studio.n && studio.rigidityClamp > 0 && !studio.colourDirty,
    'the rigidity errors shown');
  assert.equal(await page.evaluate(() => document.getElementById('rigidity-legend').hidden), false, 'the legend is shown');
  const picked = await page.evaluate(() => {
    const e = studio.rigidity, c = studio.codes;
    let control = -1, high = -1, outside = -1, largest = 0;
    for (let v = 0; v < studio.n; ++v) {
      if (!(e[v] >= 0) || !Number.isFinite(e[v])) return { bad: v };
      largest = Math.max(largest, e[v]);
      if (c[v] >= 2 && control < 0) control = v;
      else if (c[v] === 1 && e[v] >= studio.rigidityClamp && high < 0) high = v;
      else if (c[v] === 0 && e[v] === 0 && outside < 0) outside = v;
    }
    return { control, high, outside, largest, clamp: studio.rigidityClamp, legend: document.getElementById('rigidity-clamp').textContent };
  });
  assert.ok(picked.bad === undefined, `vertex ${picked.bad} has a negative or non-finite error`);
  assert.ok(picked.control >= 0 && picked.high >= 0 && picked.outside >= 0, JSON.stringify(picked));
  assert.equal(picked.legend, picked.clamp.toExponential(2), 'the legend says the clamp');
  const { RAMP } = await import('../colour_map.js');
  const near = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-6);
  assert.ok(near(await colourOf(picked.high), RAMP.at(-1)), 'an error at the clamp is red');
  assert.ok(near(await colourOf(picked.outside), RAMP[0]), 'no error: the surface colour');
  assert.ok(!near(await colourOf(picked.control), RAMP[0]) && !near(await colourOf(picked.control), RAMP.at(-1)), 'a handle keeps its colour');
  await page.screenshot({ path: path.join(opt.work, 'studio_rigidity.png') });
  await page.click('#view-rigidity');
  await waitFor(() => !studio.rigidity && !studio.colourDirty, 'the overlay off');
  assert.deepEqual(await colourOf(roiVertex), roiColour, 'the ROI colour is back');
});

test('a tetrahedral mesh is offered its volume formats, and a quad mesh is drawn by its quads', async () => {
  const formats = () => page.$$eval('#save-format option', (os) => os.map((o) => o.value));
  assert.deepEqual(await formats(), ['off', 'obj', 'ply'], 'a surface: the surface formats');
  const upload = async (file, done, what) => {
    const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 10000 }), page.click('#btn-load-mesh')]);
    await chooser.accept([file]);
    await waitFor(done, what, 60000);
  };
  await upload(path.resolve(path.dirname(opt.mesh), '../tet/cactus.mesh'),
    () => studio.mesh && studio.mesh.tetrahedral && studio.framed, 'the tetrahedral mesh shown');
  assert.deepEqual(await formats(), ['off', 'obj', 'ply', 'mesh', 'vtk', 'vtu'], 'a tetrahedral mesh: its tetrahedra too');
  const before = await page.evaluate(() => studio.lastFile);
  await page.select('#save-format', 'vtu');
  await page.click('#btn-save-mesh');
  await waitFor((b) => studio.lastFile && studio.lastFile !== b, 'the saved mesh', 30000, before);
  const file = await page.evaluate(() => studio.lastFile);
  assert.equal(file.files[0].name, 'cactus_deformed.vtu');
  assert.match(file.files[0].text, /<VTKFile[^>]*UnstructuredGrid/);

  // A 3 x 2 grid of quads: 17 edges; the fans' 6 diagonals are not drawn.
  const quads = path.join(opt.work, 'quads.off');
  const lines = ['OFF', '12 6 0'];
  for (let j = 0; j < 3; ++j) for (let i = 0; i < 4; ++i) lines.push(`${i} ${j} 0`);
  for (let j = 0; j < 2; ++j) for (let i = 0; i < 3; ++i) { const v = 4 * j + i; lines.push(`4 ${v} ${v + 1} ${v + 5} ${v + 4}`); }
  fs.writeFileSync(quads, lines.join('\n') + '\n');
  await upload(quads, () => studio.mesh && studio.mesh.name === 'quads.off' && studio.framed, 'the quad mesh shown');
  assert.deepEqual(await formats(), ['off', 'obj', 'ply'], 'a surface again');
  assert.equal(await page.$eval('#save-format', (s) => s.value), 'off');
  const wire = await page.evaluate(() => ({ edges: studio.topo.edges.length / 2, drawn: studio.wire.geometry.index.count / 2, triangles: studio.mesh.triangles }));
  assert.deepEqual(wire, { edges: 17, drawn: 17, triangles: 12 });
});

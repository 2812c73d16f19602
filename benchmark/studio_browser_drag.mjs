// ARAP Studio in a real browser: a scripted drag of the handle's gizmo (real mouse events, one per
// animation frame) on the real page in headless chromium, with arap_studio deforming. Reports the
// updates per second the page shows, the time from each input event to the end of the draw that
// shows it (median, 95th percentile), the longest main-thread task (a Chrome trace of the drag), the
// time from a brush stroke's mouse-up to the first update with the new selection, and, for the same
// mesh and handles, benchmark/drag_latency's library time per drag.
//
//   node benchmark/studio_browser_drag.mjs --build BUILD [--frames 240] [--meshes plane,cactus3]
//        [--json OUT.json] [--plot OUT.png]
//
// BUILD holds examples/arap_studio, benchmark/drag_latency and benchmark/loop_problem
// (-DARAP_BUILD_BENCHMARKS=ON). Meshes: `plane` is the Botsch08 plane (40k vertices) with its
// selection; `cactusL` the Botsch08 cactus Loop-subdivided L times by loop_problem, as compare_cgal
// and drag_latency make it (cactus3: 337k vertices). The handles start at rest (no .def), as in
// drag_latency. A benchmark, not a test: it prints a Markdown table and exits 0.
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const WEB = path.join(ROOT, 'examples/arap_studio/web');
const { launch } = await import(path.join(WEB, 'test/chromium.mjs'));
const { values: opt } = parseArgs({
  options: {
    build: { type: 'string', default: path.join(ROOT, 'build') },
    frames: { type: 'string', default: '240' },
    meshes: { type: 'string', default: 'plane,cactus3' },
    json: { type: 'string' },
    plot: { type: 'string' },
    'library-drags': { type: 'string', default: '30' },
    'from-json': { type: 'string' }, // table and plot of an earlier run's --json, without running
  },
});
const FRAMES = Number(opt.frames);
const BIN = (rel) => {
  const p = path.join(opt.build, rel);
  if (!fs.existsSync(p)) { console.error(`studio_browser_drag: ${p} is missing (build it: cmake --build ${opt.build} --target ${path.basename(rel)})`); process.exit(2); }
  return p;
};
const SERVER = BIN('examples/arap_studio');
const DRAG_LATENCY = BIN('benchmark/drag_latency');
const LOOP_PROBLEM = BIN('benchmark/loop_problem');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'arap-studio-bench-'));
process.on('exit', () => fs.rmSync(tmp, { recursive: true, force: true }));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const quantile = (xs, q) => { const s = [...xs].sort((a, b) => a - b); return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN; };

function meshFiles(name) {
  if (name === 'plane') return { label: 'plane', off: path.join(ROOT, 'data/botsch08/plane.off'), sel: path.join(ROOT, 'data/botsch08/plane.sel'), library: 'plane' };
  const m = /^cactus(\d)$/.exec(name);
  if (!m) throw new Error(`unknown mesh ${name}: plane or cactusL`);
  const stem = path.join(tmp, `cactus_loop${m[1]}`);
  execFileSync(LOOP_PROBLEM, ['cactus', m[1], stem], { stdio: ['ignore', 'ignore', 'inherit'] });
  return { label: `cactus+loop×${m[1]}`, off: `${stem}.off`, sel: `${stem}.sel`, library: 'cactus', levels: Number(m[1]) };
}

// drag_latency's row for the mesh: seconds per drag of 5 plain rounds, ours (no CGAL).
function libraryFigure(files) {
  const out = execFileSync(DRAG_LATENCY, ['--levels', String(files.levels || 0), '--no-cgal', '--drags', opt['library-drags']], { encoding: 'utf8' });
  const want = files.library === 'plane' ? /^\| plane \|/ : /^\| cactus/;
  const row = out.split('\n').find((l) => want.test(l));
  const cells = row.split('|').map((c) => c.trim());
  return { vertices: Number(cells[2]), rounds: Number(cells[3]), seconds: Number(cells[5]) };
}

async function startServer(files) {
  const server = spawn(SERVER, [files.off, '--sel', files.sel, '--port', '0', '--out-dir', path.join(tmp, 'out'), '--web-dir', WEB, '--quiet'],
    { stdio: ['ignore', 'pipe', 'inherit'] });
  const url = await new Promise((resolve, reject) => {
    let buf = '';
    server.stdout.on('data', (d) => { buf += d; if (buf.includes('\n')) resolve(buf.split('\n')[0].trim()); });
    server.on('exit', (c) => reject(new Error(`arap_studio exited with ${c}`)));
  });
  return { server, url };
}

async function run(name) {
  const files = meshFiles(name);
  const library = libraryFigure(files);
  const { server, url } = await startServer(files);
  const { browser, close } = await launch({ width: 1280, height: 800, protocolTimeout: 900000 });
  try {
    return await measure(files, library, url, browser);
  } finally {
    await close();
    server.kill('SIGTERM');
  }
}

async function measure(files, library, url, browser) {
  const name = files.label.replace(/[^A-Za-z0-9]+/g, '_');
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url, { waitUntil: 'load' });
  // Settled: the shape converged (or its iterations ran out) and the page drew it.
  const ready = () => page.waitForFunction(() => window.studio?.framed && ['converged', 'stopped'].includes(studio.status?.phase) &&
    !studio.pendingShow && !studio.positionRange && studio.normals.pending === 0 && studio.pivots[0], { timeout: 600000, polling: 100 });
  await ready();

  // A brush stroke (ROI, on the mesh's free part) and the time to the first update with it.
  const stroke = await page.evaluate(() => {
    // a visible ROI vertex: the ROI vertices nearest the middle of the view first, a few picks only
    const r = document.getElementById('canvas').getBoundingClientRect();
    const cands = [];
    for (let v = 0; v < studio.n; ++v) if (studio.codes[v] === 1) {
      const c = studio.vertexClient(v);
      cands.push([Math.hypot(c.x - r.width / 2, c.y - r.height / 2), v, c]);
    }
    cands.sort((a, b) => a[0] - b[0]);
    for (const [, v, c] of cands.slice(0, 20)) { const h = studio.pickAt(c.x, c.y); if (h && h.vertex === v) return c; }
    return null;
  });
  let strokeMs = NaN;
  if (stroke) {
    await page.keyboard.press('3'); // erase a 2-ring, then paint it back: the ROI changes twice
    const u0 = await page.evaluate(() => studio.status.update);
    await page.mouse.click(stroke.x, stroke.y);
    const t0 = Date.now();
    await page.waitForFunction((u) => studio.status.update > u && studio.status.phase !== 'preprocessing', { timeout: 300000, polling: 5 }, u0);
    strokeMs = Date.now() - t0;
    await page.keyboard.press('1');
    await page.mouse.click(stroke.x, stroke.y);
    await ready();
  }

  await page.keyboard.press('w');
  await sleep(200);
  const p0 = await page.evaluate(() => studio.pivotClient(0));
  await page.evaluate(() => {
    studio.stats.latencies = [];
    studio.stats.updatesShown = 0;
    studio.stats.longestTask = 0;
    studio.stats.longTasks = [];
    studio.stats.pageMsAll = [];
    studio.statusLog = [];
    const on = studio.ws.onmessage;
    studio.ws.onmessage = (e) => { if (typeof e.data === 'string' && e.data.includes('"status"')) studio.statusLog.push(JSON.parse(e.data)); on(e); };
  });
  await page.tracing.start({ path: path.join(tmp, `${name}.trace.json`), categories: ['toplevel'] });
  await page.mouse.move(p0.x, p0.y);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
  await page.mouse.down();
  const tStart = await page.evaluate(() => performance.now());
  // One mouse event every 1/60 s, as a hand on a 60 Hz display moves it, whatever the page's frame
  // rate: the gizmo's centre moves in the view plane, half a pixel a frame (120 pixels in all,
  // along an arc). The page coalesces what arrives between two of its frames.
  const t0 = Date.now();
  for (let i = 1; i <= FRAMES; ++i) {
    const a = (i / FRAMES) * Math.PI;
    await page.mouse.move(p0.x + 0.5 * i, p0.y - 40 * Math.sin(a));
    const wait = t0 + (i * 1000) / 60 - Date.now();
    if (wait > 0) await sleep(wait);
  }
  const tEnd = await page.evaluate(() => performance.now());
  const shownDuringDrag = await page.evaluate(() => studio.stats.updatesShown);
  await page.mouse.up();
  await sleep(1000); // the last inputs' frames
  await page.tracing.stop();
  const stats = await page.evaluate(() => ({
    latencies: studio.stats.latencies, pageMs: studio.stats.pageMsAll, statuses: studio.statusLog.map((s) => ({ u: s.updates_per_second, ms: s.server_ms, r: s.rounds, phase: s.phase })),
    longtask: studio.stats.longestTask, longTasks: studio.stats.longTasks.length, n: studio.n,
  }));

  // The longest task on the page's main thread during the drag, from the trace.
  const trace = JSON.parse(fs.readFileSync(path.join(tmp, `${name}.trace.json`), 'utf8'));
  const events = trace.traceEvents || trace;
  // Every renderer's main thread is named CrRendererMain; the page's is the busiest one.
  const mains = new Set(events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  const perThread = new Map();
  for (const e of events) {
    const key = `${e.pid}:${e.tid}`;
    if (!mains.has(key) || !/RunTask$/.test(e.name) || !e.dur) continue;
    const t = perThread.get(key) || { count: 0, longest: 0 };
    t.count++;
    t.longest = Math.max(t.longest, e.dur / 1000);
    perThread.set(key, t);
  }
  const longest = [...perThread.values()].sort((a, b) => b.count - a.count)[0]?.longest ?? NaN;

  const seconds = (tEnd - tStart) / 1000;
  const dragStatuses = stats.statuses.filter((s) => s.phase === 'deforming' || s.phase === 'converged');
  return {
    mesh: files.label, vertices: stats.n, frames: FRAMES, seconds,
    updates_shown: shownDuringDrag, updates_per_second: shownDuringDrag / seconds,
    server_updates_per_second: quantile(dragStatuses.map((s) => s.u).filter((x) => x > 0), 0.5),
    server_ms_median: quantile(dragStatuses.map((s) => s.ms), 0.5), rounds_median: quantile(dragStatuses.map((s) => s.r), 0.5),
    page_ms_median: quantile(stats.pageMs, 0.5), page_ms_max: Math.max(...stats.pageMs),
    latency_median: quantile(stats.latencies, 0.5), latency_p95: quantile(stats.latencies, 0.95), inputs_measured: stats.latencies.length,
    longest_main_thread_task_ms: longest, longtask_observer_ms: stats.longtask, tasks_over_50ms: stats.longTasks, stroke_to_update_ms: strokeMs,
    library: { rounds: library.rounds, seconds_per_drag: library.seconds, drags_per_second: 1 / library.seconds },
    latencies: stats.latencies,
  };
}

const results = opt['from-json'] ? JSON.parse(fs.readFileSync(opt['from-json'], 'utf8')) : [];
for (const name of opt['from-json'] ? [] : opt.meshes.split(',')) {
  results.push(await run(name));
  const { latencies, ...summary } = results.at(-1);
  console.error(JSON.stringify(summary)); // each mesh's figures as soon as they are there
  if (opt.json) fs.writeFileSync(opt.json, JSON.stringify(results, null, 1));
}

const f = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : '–');
console.log('| mesh | vertices | drag frames | updates/s shown | server updates/s | rounds per update | server ms per update | page ms per update (median, max) | input to pixels ms (median, p95) | longest main-thread task ms | stroke to update ms | drag_latency: s per drag (5 rounds), drags/s |');
console.log('|---|---|---|---|---|---|---|---|---|---|---|---|');
for (const r of results)
  console.log(`| ${r.mesh} | ${r.vertices} | ${r.frames} | ${f(r.updates_per_second)} | ${f(r.server_updates_per_second)} | ${f(r.rounds_median, 0)} | ${f(r.server_ms_median)} | ${f(r.page_ms_median)}, ${f(r.page_ms_max)} | ${f(r.latency_median)}, ${f(r.latency_p95)} | ${f(r.longest_main_thread_task_ms)} | ${f(r.stroke_to_update_ms, 0)} | ${r.library.seconds_per_drag.toFixed(4)}, ${f(r.library.drags_per_second)} |`);
if (opt.plot) await plot(results, opt.plot);
fs.rmSync(tmp, { recursive: true, force: true });

// The plot: each input's latency over the drag, per mesh, with the 16.7 and 33 ms lines; drawn
// as SVG and rendered to PNG by the same chromium (no plotting package needed).
async function plot(rs, file) {
  const W = 900, H = 230 * rs.length + 40, L = 70, R = 20;
  let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="DejaVu Sans, sans-serif" font-size="12"><rect width="100%" height="100%" fill="#fff"/>`;
  rs.forEach((r, k) => {
    const top = 30 + k * 230, h = 170;
    const ymax = Math.max(50, quantile(r.latencies, 0.99) * 1.15);
    const y = (v) => top + h - (Math.min(v, ymax) / ymax) * h;
    const x = (i) => L + (i / Math.max(1, r.latencies.length - 1)) * (W - L - R);
    svg += `<text x="${L}" y="${top - 8}" font-weight="bold">${r.mesh} (${r.vertices.toLocaleString('en')} vertices): ${f(r.updates_per_second)} updates/s shown; input to pixels median ${f(r.latency_median)} ms, p95 ${f(r.latency_p95)} ms</text>`;
    svg += `<rect x="${L}" y="${top}" width="${W - L - R}" height="${h}" fill="none" stroke="#888"/>`;
    for (const [v, c, t] of [[16.7, '#2a9d8f', '16.7 ms'], [33.3, '#e76f51', '33 ms']]) if (v < ymax && ymax < 400)
      svg += `<line x1="${L}" x2="${W - R}" y1="${y(v)}" y2="${y(v)}" stroke="${c}" stroke-dasharray="4 3"/><text x="${W - R - 50}" y="${y(v) - 3}" fill="${c}">${t}</text>`;
    const raw = ymax / 5, mag = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 5, 10].map((m) => m * mag).find((st) => st >= raw);
    for (let t = 0; t <= ymax; t += step)
      svg += `<text x="${L - 8}" y="${y(t) + 4}" text-anchor="end">${t}</text><line x1="${L}" x2="${L + 4}" y1="${y(t)}" y2="${y(t)}" stroke="#888"/>`;
    svg += `<polyline fill="none" stroke="#264653" stroke-width="1.2" points="${r.latencies.map((v, i) => `${x(i).toFixed(1)},${y(v).toFixed(1)}`).join(' ')}"/>`;
    svg += `<text x="18" y="${top + h / 2}" transform="rotate(-90 18 ${top + h / 2})" text-anchor="middle">ms</text>`;
    svg += `<text x="${(L + W - R) / 2}" y="${top + h + 18}" text-anchor="middle">input events of the drag (mouse moves at 60 Hz), in order; drag_latency: ${r.library.seconds_per_drag.toFixed(4)} s per drag of ${r.library.rounds} rounds</text>`;
  });
  svg += '</svg>';
  const { browser, close } = await launch({ width: W, height: H });
  const page = await browser.newPage();
  await page.setContent(`<body style="margin:0">${svg}</body>`);
  await page.screenshot({ path: file, clip: { x: 0, y: 0, width: W, height: H } });
  await close();
}

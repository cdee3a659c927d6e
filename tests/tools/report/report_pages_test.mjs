// The report pages in a real browser: bifurc writes a run, a suite and a sweep, and
// headless Chromium (cdp.mjs) opens each report.html from the file system. Checked against the
// folders' own files, read here independently of the page: no console error and no failed
// request; the verdict and every metric shown equal result.json; the frame slider and keys reach
// the last frame of sweep/frames.csv and show its image; the 3D view and the charts draw
// (screenshots with coloured pixels); the suite's links open the run pages, each with its own
// verdict; the sweep's best configuration, aggregate and saved runs match its files.
//
//   node tests/tools/report/report_pages_test.mjs run|suite|sweep --bifurc build/bin/bifurc
//        [--work DIR] [--screenshots DIR]      (run from the repository root; ctest ReportPages.*)
//   node tests/tools/report/report_pages_test.mjs measure PAGE.html [PAGE.html...]
//        (weight and load time: bench/report_load.sh)
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { Browser } from './cdp.mjs';

const args = process.argv.slice(2);
const kind = args[0];
const opt = (name, fallback = null) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const bifurc = resolve(opt('--bifurc', 'build/bin/bifurc'));
const shots = opt('--screenshots');
const work = opt('--work') || mkdtempSync(join(tmpdir(), 'bifurc-report-test-'));
const keep = !!opt('--work');

// --- Files, read independently of the report code ----------------------------------------------

const readJson = (p) => JSON.parse(readFileSync(p, 'utf8'));
function readCsv(p) {
  const lines = readFileSync(p, 'utf8').split('\n').filter((l) => l.length);
  const split = (l) => { const out = []; let cell = '', q = false;
    for (let i = 0; i < l.length; i++) { const c = l[i];
      if (q) { if (c === '"' && l[i + 1] === '"') { cell += '"'; i++; } else if (c === '"') q = false; else cell += c; }
      else if (c === '"') q = true; else if (c === ',') { out.push(cell); cell = ''; } else cell += c; }
    out.push(cell); return out; };
  const header = split(lines[0]);
  return lines.slice(1).map((l) => Object.fromEntries(split(l).map((v, i) => [header[i], v])));
}
function walk(dir, base = dir, out = []) {
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) walk(p, base, out); else out.push(relative(base, p));
  }
  return out;
}
function sh(cmdArgs, { allowFail = false } = {}) {
  try {
    return execFileSync(bifurc, cmdArgs, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    if (allowFail) return e;
    throw new Error(`bifurc ${cmdArgs.join(' ')} failed (${e.status}): ${e.stderr}`);
  }
}
const url = (p) => pathToFileURL(resolve(p)).href;

// The metric registry as docs/metrics.md states it (generated from pipeline/scoring/metrics.h; a
// ctest case fails while it is stale): each run metric's and aggregate's label and table heading,
// in the registry's order. The pages must show exactly these.
function registryFromDocs() {
  const text = readFileSync(resolve(dirname(fileURLToPath(import.meta.url)), '../../../docs/metrics.md'), 'utf8');
  const parts = text.split('## Aggregates');
  const rows = (part, shownCol) => [...part.matchAll(/^\| `([a-z0-9_]+)` \|(.*)\|$/gm)].map((m) => {
    const cells = m[2].split(' | ').map((c) => c.trim());
    const shown = cells[shownCol];
    const c = /^(.*) \(column: (.*)\)$/.exec(shown);
    return { name: m[1], label: c ? c[1] : shown, column: c ? c[2] : '' };
  });
  return { run: rows(parts[0], 4), aggregate: rows(parts[1], 5) };
}
const REGISTRY = registryFromDocs();
assert.ok(REGISTRY.run.length >= 15 && REGISTRY.aggregate.length >= 15, 'docs/metrics.md lists the registry');

// A value as the page shows it: yes/no, a dash for null, else a number with its decimals.
function expectShown(text, value, what) {
  text = text.trim();
  if (value === null || value === undefined) return assert.equal(text, '\u2014', `${what}: null shown as ${text}`);
  if (typeof value === 'boolean') return assert.equal(text, value ? 'yes' : 'no', `${what}: ${value} shown as ${text}`);
  if (typeof value === 'string') return assert.equal(text, value, `${what}: ${value} shown as ${text}`);  // a category
  const shown = Number.parseFloat(text);
  assert.ok(Number.isFinite(shown), `${what}: ${value} shown as "${text}"`);
  const decimals = (text.split('.')[1] || '').replace(/[^0-9].*$/, '').length;
  assert.ok(Math.abs(shown - value) <= 0.5 * 10 ** -decimals + 1e-9, `${what}: ${value} shown as ${text}`);
}

// No console error, no failed request, and nothing asked of the network: every request is for
// a file (of the folder) or inline data.
function assertNoProblems(page, what) {
  const p = page.problems();
  assert.deepEqual(p, [], `${what}: ${p.join('; ')}`);
  const remote = page.requested().filter((u) => !/^(file|data):/.test(u));
  assert.deepEqual(remote, [], `${what}: requests beyond the file system`);
}

// Every relative link of the page points at an existing file.
async function checkLinks(page, dir, what) {
  const hrefs = await page.evaluate(`[...document.querySelectorAll('a[href]')].map((a) => a.getAttribute('href')).filter((h) => !h.startsWith('#'))`);
  for (const h of hrefs) assert.ok(existsSync(join(dir, decodeURI(h))), `${what}: link ${h} points at no file`);
  return hrefs;
}

// A screenshot of `selector` with coloured pixels; a chart is first scrolled into view and
// waited for (charts below the first screen are drawn when they come near it).
async function drawn(page, stats, selector, { minSaturated = 200, minColours = 30 } = {}) {
  await page.evaluate(`new Promise((resolve, reject) => {
    const e = document.querySelector(${JSON.stringify(selector)});
    if (!e) return reject(new Error('no ${selector}'));
    e.scrollIntoView({block: 'center'});
    if (!e.classList.contains('plot') && !e.classList.contains('plot3d')) return resolve();
    const t0 = Date.now();
    const poll = () => (e.dataset.drawn === 'true' ? resolve() : Date.now() - t0 > 60000 ? reject(new Error('${selector} never drawn')) : setTimeout(poll, 20));
    poll();
  })`);
  const png = await page.screenshot(selector);
  const s = await stats.pixelStats(png);
  assert.ok(s.saturated >= minSaturated && s.colours >= minColours,
    `${selector} looks blank: ${JSON.stringify(s)} (saturated >= ${minSaturated}, colours >= ${minColours} wanted)`);
  return s;
}

// A screenshot for the docs (--screenshots DIR): 1280 px wide from the top of the page, or from
// the section `selector`, `height` px tall, at 3/4 scale (docs/report_*.png).
async function saveShot(page, name, { selector = null, height = 1400 } = {}) {
  if (!shots) return;
  mkdirSync(shots, { recursive: true });
  await page.evaluate('document.activeElement && document.activeElement.blur()');
  const y = selector ? await page.evaluate(`document.querySelector(${JSON.stringify(selector)}).getBoundingClientRect().top + window.scrollY`) : 0;
  if (selector) await drawnOnly(page, selector);
  await page.evaluate(`window.scrollTo(0, ${y})`);
  await new Promise((r) => setTimeout(r, 300));
  writeFileSync(join(shots, name), await page.screenshot(null, { clip: { x: 0, y: y, width: 1280, height: height, scale: 0.75 } }));
}

// Waits until every chart inside `selector` is drawn (scrolled to first).
async function drawnOnly(page, selector) {
  await page.evaluate(`new Promise(async (resolve) => {
    for (const e of document.querySelectorAll(${JSON.stringify(selector)} + ' .plot, ' + ${JSON.stringify(selector)} + ' .plot3d')) {
      e.scrollIntoView();
      const t0 = Date.now();
      while (e.dataset.drawn !== 'true' && Date.now() - t0 < 60000) await new Promise((r) => setTimeout(r, 20));
    }
    resolve();
  })`);
}

// The docs' screenshots of a run page: its top at the frame nearest the first detection, and its
// 3D view after merging.
async function runShots(page, dir) {
  if (!shots) return;
  const result = readJson(join(dir, 'result.json'));
  const frames = readCsv(join(dir, 'sweep', 'frames.csv'));
  const t = result.detections.length ? result.detections[0].time_s : 0;
  let k = 0;
  frames.forEach((f, i) => { if (Math.abs(Number(f.time_s) - t) < Math.abs(Number(frames[k].time_s) - t)) k = i; });
  await page.evaluate(`(() => { const s = document.getElementById('frame-slider'); s.value = ${k}; s.dispatchEvent(new Event('input'));
    document.querySelector('input[name=tracks-view][value=after]').click(); })()`);
  await saveShot(page, 'report_run.png', { height: 1500 });
  await saveShot(page, 'report_run_3d.png', { selector: '#tracks', height: 820 });
  if (existsSync(join(dir, 'needle'))) await saveShot(page, 'report_run_needle.png', { selector: '#needle', height: 900 });
}

// --- Run ------------------------------------------------------------------------------------------

// The diagnosis section against result.json's `diagnosis`: the target's stage, one row per false
// positive with its cause, one per frame of the trail; a frame link shows that frame in the
// viewer, a track link highlights that track in the 3D view (its trace drawn widest).
async function checkDiagnosis(page, result, frames) {
  const G = result.diagnosis;
  assert.ok(G && G.diagnosed, 'the run has a diagnosis');
  const text = await page.evaluate(`document.getElementById('diagnosis-target').textContent`);
  const stage = G.target.stage === 'found' ? 'Target found' : G.target.stage === 'not_covered' ? 'not covered' : 'lost at ' + G.target.stage;
  assert.ok(text.includes(stage), `diagnosis says "${text}", result.json ${G.target.stage}`);
  const causes = await page.evaluate(`[...document.querySelectorAll('#diagnosis-fps [data-fp-cause]')].map((e) => e.dataset.fpCause)`);
  assert.deepEqual(causes.sort(), G.false_positives.map((f) => f.cause).sort(), 'one row per false positive with its cause');
  const trail = await page.evaluate(`document.querySelectorAll('#diagnosis-trail tbody tr').length`);
  assert.equal(trail, G.target.frames.length, 'one row per frame of the trail');
  const frameLinks = await page.evaluate(`[...document.querySelectorAll('#diagnosis .frame-link')].map((a) => Number(a.dataset.frame))`);
  assert.ok(frameLinks.length > 0, 'the diagnosis links to frames');
  const want = frameLinks[frameLinks.length - 1];
  await page.evaluate(`[...document.querySelectorAll('#diagnosis .frame-link')].pop().click()`);
  const shownNumber = Number(await page.evaluate(`document.getElementById('frame-number').textContent`));
  const nearest = frames.reduce((b, f) => (Math.abs(Number(f.frame) - want) < Math.abs(Number(b.frame) - want) ? f : b), frames[0]);
  assert.equal(shownNumber, Number(nearest.frame), `the link to frame ${want} shows frame ${shownNumber}`);
  const trackLinks = await page.evaluate(`[...document.querySelectorAll('#diagnosis .track-link')].map((a) => [a.dataset.trackKind, a.dataset.track])`);
  assert.ok(trackLinks.length > 0, 'the diagnosis links to tracks');
  for (const [kindOf, id] of [trackLinks[0], trackLinks.find(([k]) => k === 'merged')].filter((x) => x)) {
    await page.evaluate(`document.querySelector('#diagnosis .track-link[data-track-kind=${kindOf}][data-track="${id}"]').click()`);
    const wide = await page.evaluate(`new Promise((resolve) => { const t0 = Date.now(); const poll = () => {
      const e = document.getElementById('tracks-3d');
      const w = e.data ? e.data.filter((t) => t.line && t.line.width === 12 && t.visible !== false).map((t) => t.hovertemplate) : [];
      if (w.length || Date.now() - t0 > 20000) resolve(w); else setTimeout(poll, 50); }; poll(); })`);
    const name = (kindOf === 'merged' ? 'merged track ' : 'tracking track ') + id + '<br>';
    assert.ok(wide.length === 1 && wide[0].startsWith(name), `${kindOf} track ${id}: highlighted traces ${JSON.stringify(wide)}`);
  }
  await page.evaluate(`document.querySelector('input[name=tracks-view][value=after]').click()`);
}

// The needle section against result.json's `needle` and the needle frames' files (needle/tips.csv,
// --save needle): the class, the lumens entered in order, the site image, and the frames' slider
// reaching the last frame with its image, its tip as tips.csv has it and its marks drawn.
async function checkNeedle(page, stats, dir, result) {
  const N = result.needle;
  assert.ok(N && N.sent, 'the run sends a needle');
  const O = N.outcome;
  const cls = await page.evaluate(`document.getElementById('needle-class').textContent`);
  const want = O.cannulation_success ? N.punctured_artery + ' cannulated' : O.low_stick ? 'LOW STICK' : O.high_stick ? 'HIGH STICK' : O.needle_miss ? 'MISSED' : 'NOT a clean';
  assert.ok(cls.includes(want), `needle class "${cls}", result.json ${JSON.stringify(O)}`);
  const text = await page.evaluate(`document.getElementById('needle').textContent`);
  if (N.lumens_entered.length) assert.ok(text.includes(N.lumens_entered.join(' \u2192 ')), `lumens entered ${N.lumens_entered} not shown`);
  await drawn(page, stats, '#needle-site-box', { minSaturated: 30, minColours: 20 });
  const tips = readCsv(join(dir, 'needle', 'tips.csv'));
  assert.equal(tips.length, N.frames.count, 'tips.csv has a row per needle frame');
  const n = tips.length;
  const info = await page.evaluate(`document.getElementById('needle-frame-info').textContent`);
  assert.ok(info.startsWith(`frame ${n} of ${n}: advance ${Number(tips[n - 1].advance_mm).toFixed(1)} mm`), `needle frame info "${info}"`);
  assert.ok(info.includes(`(${Number(tips[n - 1].u_px).toFixed(1)}, ${Number(tips[n - 1].v_px).toFixed(1)}) px`), `tip not as tips.csv: "${info}"`);
  const img = await page.evaluate(`new Promise((resolve) => { const im = document.getElementById('needle-frame-image');
    const done = () => resolve({src: im.getAttribute('src'), w: im.naturalWidth}); if (im.complete) done(); else im.addEventListener('load', done, {once: true}); })`);
  assert.ok(img.src.endsWith(`needle/${String(n - 1).padStart(5, '0')}.jpg`) && img.w > 0, `last needle frame shows ${JSON.stringify(img)}`);
  const marks = await page.evaluate(`['needle-outline', 'needle-tip'].map((l) => document.querySelectorAll('#' + l + ' > *').length)`);
  const [W, H] = readJson(join(dir, 'needle', 'needle.json')).image_px;
  const u = Number(tips[n - 1].u_px), v = Number(tips[n - 1].v_px);
  const tipInImage = u >= -0.5 && u <= W - 0.5 && v >= -0.5 && v <= H - 0.5;
  assert.deepEqual(marks, [Number(tips[n - 1].needle_px) > 0 ? 1 : 0, tipInImage ? 1 : 0], `needle marks ${marks}`);
  await drawn(page, stats, '#needle-frame-box', { minSaturated: 10, minColours: 20 });
  // The first frame: the needle at the skin, not yet in the image.
  await page.evaluate(`(() => { const s = document.getElementById('needle-slider'); s.value = 0; s.dispatchEvent(new Event('input')); })()`);
  assert.ok((await page.evaluate(`document.getElementById('needle-frame-info').textContent`)).startsWith(`frame 1 of ${n}: advance 0.0 mm`));
  await page.evaluate(`(() => { const s = document.getElementById('needle-slider'); s.value = s.max; s.dispatchEvent(new Event('input')); })()`);
}

async function checkRunPage(browser, stats, dir, { full = true, shared = false } = {}) {
  const page = await browser.newPage();
  const load = await page.open(url(join(dir, 'report.html')));
  assert.equal(load.state, 'true', 'run page never became ready');
  assertNoProblems(page, dir);
  const result = readJson(join(dir, 'result.json'));
  const m = result.metrics;
  const verdict = await page.evaluate(`document.getElementById('verdict-text').textContent`);
  assert.ok(m.success ? /SUCCESS/.test(verdict) : /FAILURE/.test(verdict), `verdict "${verdict}" for success=${m.success}`);
  const shown = await page.evaluate(`Object.fromEntries([...document.querySelectorAll('[data-metric]')].map((e) => [e.dataset.metric, e.textContent]))`);
  assert.deepEqual(Object.keys(shown).sort(), Object.keys(m).sort(), 'the metrics shown are those of result.json');
  for (const [k, v] of Object.entries(m)) expectShown(shown[k], v, `metric ${k}`);
  // Each metric with the registry's label, in the registry's order (success first).
  const labels = await page.evaluate(`[...document.querySelectorAll('#metrics-table tr')].map((tr) => [tr.querySelector('td').dataset.metric, tr.querySelector('th').firstChild.textContent.trim()])`);
  const known = REGISTRY.run.filter((r) => r.name in m);
  assert.deepEqual(labels.map(([k]) => k), ['success', ...known.map((r) => r.name).filter((k) => k !== 'success')], 'metrics in the registry order');
  for (const [k, label] of labels) assert.equal(label, REGISTRY.run.find((r) => r.name === k).label, `label of ${k}`);
  if (!full) {
    // A run page of a suite or sweep loads the folder's shared copy of the plotting library.
    if (shared) {
      assert.ok(await page.evaluate(`!!document.getElementById('app').dataset.plottingSrc`), `${dir}: no shared plotting library`);
      await drawn(page, stats, '#tracks-3d', { minSaturated: 300, minColours: 40 });
      assertNoProblems(page, dir + ' after drawing its 3D view');
    }
    await page.close();
    return { load };
  }

  // Stage times.
  const times = await page.evaluate(`Object.fromEntries([...document.querySelectorAll('[data-stage]')].map((e) => [e.dataset.stage, e.textContent]))`);
  for (const [k, v] of Object.entries(result.timing_s))
    if ((result.cached_stages || []).includes(k)) assert.equal(times[k], 'cached'); else expectShown(times[k], v, `stage time ${k}`);

  // Frames: the recorded sweep's frames.csv is the independent list.
  const frames = readCsv(join(dir, 'sweep', 'frames.csv'));
  const truePoses = readCsv(join(dir, 'sweep', 'true_poses.csv'));
  const n = frames.length;
  assert.equal(n, result.frames, 'frames.csv rows = result.json frames');
  const frameText = () => page.evaluate(`document.getElementById('frame-index').textContent`);
  assert.equal(await frameText(), `1 of ${n}`);
  await page.evaluate(`document.getElementById('frame-viewer').focus()`);
  await page.press('End', 'End', 35);
  assert.equal(await frameText(), `${n} of ${n}`, 'End goes to the last frame');
  await page.press('Home', 'Home', 36);
  await page.press('ArrowRight', 'ArrowRight', 39);
  assert.equal(await frameText(), `2 of ${n}`, 'ArrowRight steps one frame');
  await page.press('PageDown', 'PageDown', 34);
  assert.equal(await frameText(), `12 of ${n}`, 'PageDown steps ten frames');
  // The slider itself, to its end, as a mouse drag would set it.
  await page.evaluate(`(() => { const s = document.getElementById('frame-slider'); s.value = s.max; s.dispatchEvent(new Event('input')); })()`);
  assert.equal(await frameText(), `${n} of ${n}`, 'the slider reaches the last frame');
  const last = frames[n - 1];
  const lastNumber = String(Number(last.frame)).padStart(5, '0');
  const img = await page.evaluate(`new Promise((resolve) => { const im = document.getElementById('frame-image');
    const done = () => resolve({src: im.getAttribute('src'), w: im.naturalWidth, complete: im.complete});
    if (im.complete) done(); else im.addEventListener('load', done, {once: true}); })`);
  assert.ok(img.src.endsWith(`/${lastNumber}.jpg`), `last frame shows ${img.src}, not frame ${last.frame}`);
  assert.ok(img.complete && img.w > 0, `the last frame's image did not load: ${JSON.stringify(img)}`);
  const time = await page.evaluate(`document.getElementById('frame-time').textContent`);
  expectShown(time, Number(last.time_s), 'last frame time');
  const yKey = Object.keys(truePoses[0]).find((k) => /^(py_mm|y_mm)$/.test(k));
  if (yKey) {
    const y = Number(truePoses[n - 1][yKey]) * (yKey.endsWith('_mm') ? 1 : 1000);
    expectShown(await page.evaluate(`document.getElementById('frame-y').textContent`), y, 'last frame y (mm)');
  }
  const box = await drawn(page, stats, '#frame-box', { minSaturated: 0, minColours: 20 });
  assert.ok(box.notBackground > box.pixels * 0.2, `the last frame looks empty: ${JSON.stringify(box)}`);
  // The overlays, on the first frame with a detection in detections.csv: truth, segmentation
  // and the detection's mark are drawn, in colour.
  const detections = readCsv(join(dir, 'detections.csv'));
  const k = frames.findIndex((f) => detections.some((d) => d.frame === f.frame));
  assert.ok(k >= 0, 'a frame with a detection');
  await page.evaluate(`(() => { const s = document.getElementById('frame-slider'); s.value = ${k}; s.dispatchEvent(new Event('input')); })()`);
  const marks = await page.evaluate(`['truth', 'segmentation', 'detections'].map((l) => document.querySelectorAll('#layer-' + l + ' > *').length)`);
  assert.ok(marks.every((x) => x > 0), `frame ${k + 1}: truth, segmentation, detection marks ${marks}`);
  await page.evaluate(`new Promise((r) => { const im = document.getElementById('frame-image'); if (im.complete) r(); else im.onload = r; })`);
  await drawn(page, stats, '#frame-box', { minSaturated: 50, minColours: 20 });
  // The 3D view and the charts.
  await drawn(page, stats, '#tracks-3d', { minSaturated: 300, minColours: 40 });
  await drawn(page, stats, '#frame-chart', { minSaturated: 100, minColours: 20 });
  await drawn(page, stats, '#times-chart', { minSaturated: 50, minColours: 10 });
  // Before merging: the tracking tracks (one trace each in the 3D view) become visible, the
  // merged tracks hidden: as many visible track traces as tracks.csv has source tracks.
  const tracks = readCsv(join(dir, 'tracks.csv'));
  const visibleTracks = () => page.evaluate(`document.getElementById('tracks-3d').data
    .filter((t) => t.visible !== false && /track/.test(t.legendgroup || '')).length`);
  assert.equal(await visibleTracks(), new Set(tracks.map((t) => t.track)).size, 'after merging: one trace per merged track');
  await page.evaluate(`document.querySelector('input[name=tracks-view][value=before]').click()`);
  assert.equal(await visibleTracks(), new Set(tracks.map((t) => t.source_track)).size, 'before merging: one trace per tracking track');
  await checkDiagnosis(page, result, frames);
  await checkNeedle(page, stats, dir, result);
  // Links: every file of the folder, each pointing at a file.
  const hrefs = await checkLinks(page, dir, 'run page');
  const files = walk(dir).filter((f) => f !== 'report.html');
  for (const f of files) assert.ok(hrefs.includes(encodeURI(f.split('\\').join('/'))), `no link to ${f}`);
  assertNoProblems(page, dir + ' after the interactions');
  return { load, page };
}

async function runCase(browser, stats) {
  const dir = join(work, 'run');
  // 120 frames (30 mm/s over 119 mm at 30 fps), as bench/report_load.sh measures.
  sh(['run', 'scenarios/default.yaml', '--set', 'scan.speed_mm_s=30', '--set', 'scan.length_mm=119', '--save', 'images,masks,segmentation,needle', '--quiet', '--out', dir]);
  const { load, page } = await checkRunPage(browser, stats, dir);
  console.log(`run page: ${statSync(join(dir, 'report.html')).size} bytes, ready after ${load.readyMs.toFixed(0)} ms (load event ${load.loadMs.toFixed(0)} ms)`);
  await runShots(page, dir);
}

// --- Suite ----------------------------------------------------------------------------------------

async function suiteCase(browser, stats) {
  const dir = join(work, 'suite'), baseline = join(work, 'baseline.json'), junit = join(work, 'junit.xml');
  const suite = 'tests/tools/report/report_suite.yaml';
  sh(['suite', suite, '--quiet', '--out', join(work, 'suite0'), '--baseline', baseline, '--update-baseline']);
  // A threshold that makes it regress: the page must say so, run by run as the JUnit file does.
  const r = sh(['suite', suite, '--quiet', '--out', dir, '--baseline', baseline, '--junit', junit, '--set', 'pipeline.delta_bd_mm=0.5'], { allowFail: true });
  assert.equal(r.status, 1, 'the suite with delta_bd_mm=0.5 regresses (exit 1)');
  const result = readJson(join(dir, 'result.json'));
  const aggregate = readJson(join(dir, 'aggregate.json'));
  const runs = readCsv(join(dir, 'results.csv'));
  const page = await browser.newPage();
  const load = await page.open(url(join(dir, 'report.html')));
  assertNoProblems(page, 'suite page');
  const verdict = await page.evaluate(`document.getElementById('verdict-text').textContent`);
  assert.ok(result.regressions.length > 0 && /REGRESSION/.test(verdict) && !/NO REGRESSION/.test(verdict), `verdict "${verdict}"`);
  const shown = await page.evaluate(`Object.fromEntries([...document.querySelectorAll('[data-aggregate]')].map((e) => [e.dataset.aggregate, e.textContent]))`);
  for (const [k, v] of Object.entries(aggregate)) if (k !== 'causes') expectShown(shown[k], v, `aggregate ${k}`);
  await checkCauses(page, runs, (r) => r.run.split('/')[0], aggregate.causes);
  // Per run: failed in JUnit <=> FAIL on the page.
  const xml = readFileSync(junit, 'utf8');
  // <testcase classname="SUITE.LABEL" name="seedN">, with a <failure> when the run regressed.
  const failedInJunit = new Set([...xml.matchAll(/<testcase classname="[^".]+\.([^"]+)" name="([^"]+)"[^>]*>\s*<failure/g)].map((x) => x[1] + '/' + x[2]));
  const rows = await page.evaluate(`[...document.querySelectorAll('#runs-table tbody tr')].map((tr) => ({run: tr.cells[0].textContent.trim(),
    href: tr.querySelector('a.run-link') && tr.querySelector('a.run-link').getAttribute('href'), baseline: tr.cells[tr.cells.length - 1].textContent}))`);
  assert.equal(rows.length, runs.length, 'one row per run of results.csv');
  // The runs table's metric columns are the registry's, with its headings (success first).
  const headings = await page.evaluate(`[...document.querySelectorAll('#runs-table thead th')].map((th) => [th.dataset.key, th.textContent.trim()])`);
  const columns = REGISTRY.run.filter((r) => r.column);
  const expected = [columns.find((r) => r.name === 'success'), ...columns.filter((r) => r.name !== 'success')];
  assert.deepEqual(headings.filter(([k]) => REGISTRY.run.some((r) => r.name === k && r.column)), expected.map((r) => [r.name, r.column]),
    'the runs table shows the registry\'s columns');
  for (const row of rows) {
    const failed = failedInJunit.has(row.run);
    assert.equal(/FAIL/.test(row.baseline), failed, `run ${row.run}: page "${row.baseline}", JUnit failed=${failed}`);
  }
  // Sorting by error: ascending with empty cells last, then descending.
  const col = await page.evaluate(`[...document.querySelectorAll('#runs-table thead th')].findIndex((th) => th.dataset.key === 'target_bifurcation_error_mm')`);
  const errors = () => page.evaluate(`[...document.querySelectorAll('#runs-table tbody tr')].map((tr) => tr.cells[${col}].textContent)`);
  await page.click(`#runs-table thead th:nth-child(${col + 1}) button`);
  const asc = (await errors()).filter((t) => t !== '\u2014').map(Number);
  assert.deepEqual(asc, [...asc].sort((a, b) => a - b), 'ascending after one click');
  await page.click(`#runs-table thead th:nth-child(${col + 1}) button`);
  const desc = (await errors()).filter((t) => t !== '\u2014').map(Number);
  assert.deepEqual(desc, [...desc].sort((a, b) => b - a), 'descending after two');
  await checkLinks(page, dir, 'suite page');
  await saveShot(page, 'report_suite.png');
  console.log(`suite page: ${statSync(join(dir, 'report.html')).size} bytes, ready after ${load.readyMs.toFixed(0)} ms`);
  // The links open the run pages, each with its own verdict and metrics.
  for (const [i, row] of rows.entries()) {
    assert.ok(row.href, `run ${row.run} has no link`);
    await checkRunPage(browser, stats, join(dir, decodeURI(row.href), '..'), { full: false, shared: i === 0 });
  }
}

// The cause table of a suite or sweep page against the runs' own failure_cause in results.csv,
// counted here per group (`groupOf` of a row): one row per group and one for all, each failed
// run under its cause, and the JSON's counts the same.
async function checkCauses(page, rows, groupOf, causes) {
  const want = new Map();
  for (const r of rows) {
    const g = groupOf(r);
    if (!want.has(g)) want.set(g, { runs: 0, failed: 0, failure: {} });
    const w = want.get(g);
    w.runs++;
    if (r.success === '1' || r.success === 'true') continue;
    w.failed++;
    const f = r.failure_cause || 'not_diagnosed';
    w.failure[f] = (w.failure[f] || 0) + 1;
  }
  assert.deepEqual(causes.groups.map((g) => g.group), [...want.keys()], 'the cause table has one group per label or configuration');
  for (const g of causes.groups) {
    const w = want.get(g.group);
    assert.deepEqual([g.runs, g.failed, g.failure], [w.runs, w.failed, w.failure], `causes of ${g.group}`);
  }
  const shown = await page.evaluate(`[...document.querySelectorAll('#causes-table tbody tr')].map((tr) => ({group: tr.cells[0].textContent,
    runs: Number(tr.cells[1].textContent), failed: Number(tr.cells[2].textContent),
    failure: Object.fromEntries([...tr.querySelectorAll('[data-cause]')].map((e) => [e.dataset.cause, parseInt(e.textContent, 10)]).filter(([, n]) => n > 0))}))`);
  const expected = [...want.entries()].map(([group, w]) => ({ group, ...w }));
  if (want.size > 1) {
    const all = { group: 'all', runs: 0, failed: 0, failure: {} };
    for (const w of want.values()) {
      all.runs += w.runs; all.failed += w.failed;
      for (const [k, n] of Object.entries(w.failure)) all.failure[k] = (all.failure[k] || 0) + n;
    }
    expected.push(all);
  }
  assert.deepEqual(shown, expected, 'the page\'s cause table');
}

// --- Sweep ----------------------------------------------------------------------------------------

async function sweepCase(browser, stats) {
  const dir = join(work, 'sweep');
  sh(['sweep', 'scenarios/default.yaml', '--param', 'seed=1..2', '--param', 'pipeline.delta_bd_mm=2:14:4',
      '--param', 'pipeline.delta_s_px=4:12:4', '--save-runs', '1', '--jobs', '2', '--quiet', '--out', dir]);
  const result = readJson(join(dir, 'result.json'));
  const aggregate = readCsv(join(dir, 'aggregate.csv'));
  const results = readCsv(join(dir, 'results.csv'));
  const page = await browser.newPage();
  const load = await page.open(url(join(dir, 'report.html')));
  assertNoProblems(page, 'sweep page');
  const verdict = await page.evaluate(`document.getElementById('verdict-text').textContent`);
  assert.equal(verdict, `BEST: config ${result.best_config}`);
  const best = await page.evaluate(`document.querySelector('#best-table tbody tr').cells[1].textContent`);
  assert.equal(best, String(result.best_config), 'the first best configuration is result.json best_config');
  const rows = await page.evaluate(`document.querySelectorAll('#aggregate-table tbody tr').length`);
  assert.equal(rows, aggregate.length, 'one aggregate row per configuration');
  // The aggregate columns are the registry's with a heading, in its order (success rate first).
  const aggHeadings = await page.evaluate(`[...document.querySelectorAll('#aggregate-table thead th')].map((th) => [th.dataset.key, th.textContent.trim()])`);
  const inCsv = REGISTRY.aggregate.filter((r) => r.column && r.name in aggregate[0]);
  const aggExpected = [inCsv.find((r) => r.name === 'success_rate'), ...inCsv.filter((r) => r.name !== 'success_rate')];
  assert.deepEqual(aggHeadings.filter(([k]) => REGISTRY.aggregate.some((r) => r.name === k && r.column)), aggExpected.map((r) => [r.name, r.column]),
    'the aggregate table shows the registry\'s columns');
  // Success rate of each configuration as shown vs aggregate.csv.
  const col = await page.evaluate(`[...document.querySelectorAll('#aggregate-table thead th')].findIndex((th) => th.dataset.key === 'success_rate')`);
  const shown = await page.evaluate(`[...document.querySelectorAll('#aggregate-table tbody tr')].map((tr) => [tr.cells[1].textContent, tr.cells[${col}].textContent])`);
  for (const [config, text] of shown) {
    const a = aggregate.find((x) => x.config === config);
    expectShown(text, a.success_rate === '' ? null : Number(a.success_rate), `config ${config} success rate`);
  }
  // Why runs failed, per configuration: causes.json against results.csv's failure_cause.
  const causes = readJson(join(dir, 'causes.json'));
  const nameOf = new Map(causes.groups.map((g) => [String(g.config), g.group]));
  assert.equal(nameOf.size, aggregate.length, 'causes.json has every configuration');
  await checkCauses(page, results, (r) => nameOf.get(r.config), causes);
  // The heatmap (two keys) and, with y = none, the line plots.
  await drawn(page, stats, '#sweep-plot-0', { minSaturated: 300, minColours: 20 });
  await saveShot(page, 'report_sweep.png');
  await page.evaluate(`(() => { const s = document.getElementById('plot-y'); s.value = ''; s.dispatchEvent(new Event('change')); })()`);
  await new Promise((r) => setTimeout(r, 300));
  for (const i of [0, 1, 2]) await drawn(page, stats, `#sweep-plot-${i}`, { minSaturated: 60, minColours: 10 });
  await checkLinks(page, dir, 'sweep page');
  assertNoProblems(page, 'sweep page after the interactions');
  // Saved runs: the best configuration on both anatomies, each with the metrics of its row.
  const saved = await page.evaluate(`[...document.querySelectorAll('#saved-table a.saved-run-link')].map((a) => a.getAttribute('href'))`);
  assert.equal(saved.length, 2, 'two saved runs (the best configuration x 2 anatomies)');
  for (const href of saved) {
    const runDir = join(dir, decodeURI(href), '..');
    assert.ok(runDir.includes(`config${result.best_config}`), `${href} is not of the best configuration`);
    const m = readJson(join(runDir, 'result.json')).metrics;
    const member = href.split('/').slice(2, 4).join('/');
    const row = results.find((x) => x.config === String(result.best_config) && x.run === member);
    assert.ok(row, `no results.csv row for ${member}`);
    assert.equal(m.success ? '1' : '0', row.success, `${member}: saved run's success differs from its row`);
    assert.equal(String(m.false_positives), row.false_positives, `${member}: false positives differ`);
    await checkRunPage(browser, stats, runDir, { full: false });
  }
  console.log(`sweep page: ${statSync(join(dir, 'report.html')).size} bytes, ready after ${load.readyMs.toFixed(0)} ms`);
}

// --- Measure ---------------------------------------------------------------------------------------

async function measure(browser, pages) {
  for (const p of pages) {
    const dir = dirname(resolve(p));
    const ready = [];
    let problems = [];
    for (let i = 0; i < 5; i++) {
      const page = await browser.newPage();
      const load = await page.open(url(p));
      ready.push(load.readyMs);
      problems = page.problems();
      await page.close();
    }
    const page = await browser.newPage();
    await page.open(url(p));
    // Then every chart below the first screen, scrolled to one after the other.
    const rest = await page.evaluate(`new Promise(async (resolve) => {
      const t0 = performance.now();
      for (const e of document.querySelectorAll('.plot, .plot3d')) {
        e.scrollIntoView();
        while (e.dataset.drawn !== 'true' && performance.now() - t0 < 60000) await new Promise((r) => setTimeout(r, 10));
      }
      resolve(Math.round(performance.now() - t0));
    })`);
    const images = page.requested().filter((u) => u.startsWith('file:')).length;
    const kind = await page.evaluate('document.getElementById("app").dataset.kind');
    if (kind === 'run' && existsSync(join(dir, 'sweep', 'frames.csv'))) await runShots(page, dir);
    else await saveShot(page, `report_${kind}${kind === 'sweep' ? '_lines' : ''}.png`);
    const marks = await page.evaluate(`performance.getEntriesByType('mark').concat(performance.getEntriesByType('measure'))
      .concat(performance.getEntriesByType('paint')).filter((e) => e.name.startsWith('bifurc:') || e.entryType === 'paint')
      .map((e) => e.name + ' ' + Math.round(e.startTime) + (e.duration ? '+' + Math.round(e.duration) : '')).join(', ')`);
    const sorted = [...ready].sort((a, b) => a - b);
    console.log(JSON.stringify({ page: relative(process.cwd(), p), bytes: statSync(p).size, requests: images,
      ready_ms: { first: Math.round(ready[0]), median: Math.round(sorted[2]), min: Math.round(sorted[0]), max: Math.round(sorted[4]) }, rest_of_charts_ms: rest, marks, problems }));
  }
}

// --- Main ------------------------------------------------------------------------------------------

const cases = { run: runCase, suite: suiteCase, sweep: sweepCase };
const browser = await Browser.launch();
let failed = null;
try {
  const stats = await browser.newPage();  // a blank page that decodes screenshots
  if (kind === 'measure') await measure(browser, args.slice(1).filter((a, i, all) => !a.startsWith('--') && !(i > 0 && all[i - 1].startsWith('--'))));
  else if (cases[kind]) await cases[kind](browser, stats);
  else throw new Error(`unknown case ${kind} (run | suite | sweep | measure)`);
} catch (e) {
  failed = e;
} finally {
  await browser.close();
  if (!keep) rmSync(work, { recursive: true, force: true });
}
if (failed) {
  console.error(`report_pages_test ${kind}: FAILED: ${failed.stack || failed.message}`);
  process.exit(1);
}
console.log(`report_pages_test ${kind}: passed`);

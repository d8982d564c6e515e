// The page as a person enjoys it (issue 18), in headless chromium against a real `helixscan serve`:
// how long it takes to load (cold and on reload, measured and printed), that a reload restores the
// server's state, that errors sit beside their fields, that a cold virtual rig warms while one
// waits and START asks before sampling a cold sensor, that a mesh is lit (pixel variance inside
// the surface), that the numbers follow a re-mesh, a download and a reload, the scans manager, and
// that a large cloud is decimated while the camera moves. Panel screenshots go to
// HELIX_WEB_ARTIFACTS (docs/images/ holds copies).
//
//   node --test web/tests/app.test.mjs     (HELIXSCAN_BIN=build/release/src/cli/helixscan)
import assert from 'node:assert/strict';
import { mkdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { launch } from './browser.mjs';
import { startServer } from './server.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const bin = process.env.HELIXSCAN_BIN || join(root, 'build', 'release', 'src', 'cli', 'helixscan');
const artifacts = process.env.HELIX_WEB_ARTIFACTS || join(root, 'build', 'web-artifacts');
mkdirSync(artifacts, { recursive: true });
const SCENE = 'sim:two-objects';

let server;
let browser;
let context;
let page;
const pageErrors = [];
const failedRequests = [];
// What the next dialog gets: true accepts, false dismisses, a string answers a prompt.
let dialogAnswer = true;
const dialogs = [];

const text = (selector) => page.locator(selector).textContent();
const ready = () => page.waitForSelector('body[data-ready="true"]', { timeout: 60000 });
const panelShot = (id, name) => page.locator(`#${id}`).screenshot({ path: join(artifacts, `${name}.png`) });

function watch(p) {
  p.on('pageerror', (e) => pageErrors.push(String(e)));
  p.on('console', (m) => { if (m.type() === 'error' && !/Failed to load resource/.test(m.text())) pageErrors.push(m.text()); });
  p.on('response', (r) => { if (r.status() >= 400) failedRequests.push(`${r.status()} ${r.request().method()} ${new URL(r.url()).pathname}`); });
  p.on('dialog', (d) => {
    dialogs.push(d.message());
    const a = dialogAnswer;
    if (typeof a === 'string') d.accept(a); else if (a) d.accept(); else d.dismiss();
  });
}

/** The navigation's load event, ms after it started (the Navigation Timing entry). */
const loadEventMs = () => page.evaluate(() => performance.getEntriesByType('navigation')[0].loadEventEnd);

before(async () => {
  server = await startServer({ bin });
  browser = await launch();
  context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
  page = await context.newPage();
  watch(page);
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test('load: cold and on reload, precompressed, cached and revalidated', async (t) => {
  // A page in its own fresh context has an empty cache: the cold load.
  const encodings = new Map();
  page.on('response', (r) => {
    const path = new URL(r.url()).pathname;
    if (path.endsWith('three.core.js')) encodings.set('three', { encoding: r.headers()['content-encoding'], cache: r.headers()['cache-control'] });
  });
  await page.goto(`${server.base}/`);
  await ready();
  const cold = await loadEventMs();
  await page.reload();
  await ready();
  const reload = await loadEventMs();
  const line = `load event: cold ${cold.toFixed(0)} ms, reload ${reload.toFixed(0)} ms (goal < 2000 / < 1000 ms on a quiet machine)`;
  t.diagnostic(line);
  console.log(line);
  assert.ok(Number.isFinite(cold) && cold > 0 && Number.isFinite(reload) && reload > 0);
  // three.js (1.5 MB) arrives as the brotli file built beside it and may be kept for a year.
  assert.deepEqual(encodings.get('three'), { encoding: 'br', cache: 'public, max-age=31536000, immutable' });
  // The page itself is revalidated: its ETag answers 304.
  const first = await fetch(`${server.base}/`, { headers: { 'Accept-Encoding': 'br' } });
  assert.equal(first.headers.get('cache-control'), 'no-cache');
  const again = await fetch(`${server.base}/`, { headers: { 'Accept-Encoding': 'br', 'If-None-Match': first.headers.get('etag') } });
  assert.equal(again.status, 304);
  // A fresh load asks for the acquisition state and gets a 200, not a 404.
  assert.deepEqual(failedRequests, []);
  assert.deepEqual(pageErrors, []);
});

test('errors: beside the field, once, with the rig\'s own range; empty and fractional refused', async () => {
  await page.fill('#acq-sample_rate_hz', '0');
  await page.waitForSelector('#acq-sample_rate_hz.invalid');
  const rate = await text('#acq-sample_rate_hz-hint');
  assert.match(rate, /\[32, 50000\] Hz/);
  assert.doesNotMatch(rate, /--sample-rate:/, 'no prefix, let alone a doubled one');
  assert.equal(await text('#plan-error'), '', 'nothing below the form: the error sits beside its field');
  assert.equal(await page.isDisabled('#start-sampling'), true);
  await page.fill('#acq-sample_rate_hz', '20000');
  await page.waitForFunction(() => !document.querySelector('#acq-sample_rate_hz.invalid'));

  await page.fill('#acq-buffer_size_samples', '');
  await page.waitForSelector('#acq-buffer_size_samples.invalid');
  assert.match(await text('#acq-buffer_size_samples-hint'), /enter a value/);
  await page.fill('#acq-buffer_size_samples', '60000.5');
  await page.waitForFunction(() => /whole number/.test(document.querySelector('#acq-buffer_size_samples-hint').textContent));
  await page.fill('#acq-buffer_size_samples', '60000');
  await page.waitForFunction(() => !document.querySelector('#acq-buffer_size_samples.invalid'));
  await panelShot('params-panel', 'web-params');
});

test('a cold virtual rig warms while the page waits; START asks before sampling it', async () => {
  await page.selectOption('#device-select', SCENE);
  await page.click('#device-sim-options summary');
  await page.fill('#sim-powered_s', '0');  // a cold start
  await page.fill('#sim-seed', '7');
  await page.uncheck('#device-fast');
  await page.click('#device-open');
  await page.waitForFunction(() => document.querySelector('#device-status').textContent.includes('cold start'));
  const device = await (await fetch(`${server.base}/api/device`)).json();
  assert.equal(device.sim.powered_s, 0);
  assert.equal(device.sim.seed, 7);
  await page.click('#measure-temperature-button');
  await page.waitForFunction(() => document.querySelector('#measure-temperature').textContent !== '—');
  const t0 = Number(await text('#measure-temperature'));
  assert.match(await text('#warm-indicator'), /wait before sampling/);
  await page.click('#measure-wait-warm');
  await page.waitForSelector('#warm-progress:not([hidden])');
  // The sensor warms on the wall clock while the rig stands open (2.4.2): the reading rises.
  await page.waitForFunction((start) => Number(document.querySelector('#measure-temperature').textContent) > start + 0.05, t0, { timeout: 20000 });
  await panelShot('measure-panel', 'web-measure-warming');
  await page.click('#measure-wait-warm');  // stop waiting
  await page.uncheck('#sampling-time-auto');
  await page.fill('#acq-sampling_time_s', '2');
  await page.waitForFunction(() => !document.querySelector('#start-sampling').disabled);
  dialogAnswer = false;
  dialogs.length = 0;
  await page.click('#start-sampling');
  await page.waitForFunction(() => /not started/.test(document.querySelector('#status-line').textContent));
  assert.equal(dialogs.length, 1);
  assert.match(dialogs[0], /not warm yet/);
  const acq = await (await fetch(`${server.base}/api/acquisition`)).json();
  assert.equal(acq.running, false);
  assert.equal(acq.scan, null);
  dialogAnswer = true;
});

async function sampleFast(seconds, mirrorDegMin = 95) {
  await page.selectOption('#device-select', SCENE);
  // Warmed up (the default): the field may sit in the closed options box.
  await page.evaluate(() => { document.querySelector('#sim-powered_s').value = '1800'; });
  await page.check('#device-fast');
  await page.click('#device-open');
  await page.waitForFunction(() => /as fast as possible/.test(document.querySelector('#device-status').textContent));
  await page.click('#measure-temperature-button');
  await page.waitForFunction(() => /warm \(/.test(document.querySelector('#warm-indicator').textContent));
  await page.uncheck('#sampling-time-auto');
  await page.fill('#acq-sampling_time_s', String(seconds));
  await page.fill('#acq-mirror_speed_deg_min', String(mirrorDegMin));
  await page.waitForFunction(() => !document.querySelector('#start-sampling').disabled);
  const acquisition = async () => (await fetch(`${server.base}/api/acquisition`)).json();
  const before = (await acquisition()).scan;
  await page.click('#start-sampling');
  // The summary of an earlier acquisition also starts with "finished": wait for this one's scan.
  const deadline = Date.now() + 120000;
  let now = await acquisition();
  while ((now.running || now.scan === before) && Date.now() < deadline) {
    await new Promise((r) => setTimeout(r, 100));
    now = await acquisition();
  }
  assert.notEqual(now.scan, before, 'a new acquisition finished');
  await page.waitForFunction(() => document.querySelector('#sampling-summary').textContent.startsWith('finished'), null, { timeout: 120000 });
  return now.scan;
}

let scanA;
test('reload restores the device, its buttons and the finished acquisition', async () => {
  // A fast mirror sweeps 40° of elevation in 8 s: enough tours for a surface to light.
  scanA = await sampleFast(8, 300);
  const before = await text('#sampling-summary');
  failedRequests.length = 0;
  await page.reload();
  await ready();
  await page.waitForFunction(() => document.querySelector('#device-status').textContent.startsWith('open'));
  assert.equal(await page.inputValue('#device-select'), SCENE);
  assert.equal(await page.isChecked('#device-fast'), true);
  for (const id of ['#measure-temperature-button', '#measure-wait-warm', '#measure-mirror-button', '#measure-scanner-button', '#measure-max-range-button']) {
    assert.equal(await page.isDisabled(id), false, `${id} is enabled after the reload`);
  }
  await page.waitForFunction(() => !document.querySelector('#start-sampling').disabled);
  await page.waitForFunction(() => document.querySelector('#sampling-summary').textContent.startsWith('finished'));
  assert.equal(await text('#sampling-summary'), before);
  assert.deepEqual(failedRequests, []);
  // Replays are named by their scan, without the data directory's path.
  await page.click('#device-refresh');
  const labels = await page.locator('#device-select option').allTextContents();
  assert.ok(labels.some((l) => l.startsWith(`scan ${scanA} `)), labels.join(' | '));
  assert.ok(!labels.some((l) => l.includes('scans/')));
  await panelShot('device-panel', 'web-device');
  await panelShot('sampling-panel', 'web-sampling');
});

test('a processing error sits beside its field; the processed scan survives a reload', async () => {
  await page.selectOption('#process-scan', scanA);
  await page.fill('#proc-triangulate-stepsize', '0');
  await page.click('#process-data');
  await page.waitForSelector('#proc-triangulate-stepsize.invalid');
  assert.match(await text('#proc-triangulate-stepsize-hint'), /stepsize/);
  assert.equal(await text('#process-status'), '');
  await page.fill('#proc-triangulate-stepsize', '1.5');
  await page.click('#process-data');
  await page.waitForFunction(() => /whole number/.test(document.querySelector('#proc-triangulate-stepsize-hint').textContent));
  await page.fill('#proc-triangulate-stepsize', '1');
  await page.click('#process-data');
  await page.waitForFunction(() => document.querySelector('#process-status').textContent.startsWith('processed'), null, { timeout: 120000 });
  await page.reload();
  await ready();
  await page.waitForFunction(() => /stepsize 1:/.test(document.querySelector('#report-mesh')?.textContent || ''));
  // The buffer-fill plot comes from the statistics stored with the recording.
  await page.waitForSelector('#plot-buffer-fill canvas');
  assert.equal(await page.isDisabled('#get-view'), false);
});

/** Luminance statistics of the canvas pixels that are not background. */
function surfaceStats(selector) {
  return page.evaluate((sel) => {
    const source = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(source, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    const [r0, g0, b0] = [data[0], data[1], data[2]];
    const lum = [];
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0);
      if (d > 40) lum.push(0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2]);
    }
    const mean = lum.reduce((a, b) => a + b, 0) / Math.max(1, lum.length);
    const sd = Math.sqrt(lum.reduce((a, b) => a + (b - mean) ** 2, 0) / Math.max(1, lum.length));
    return { surface: lum.length, total: data.length / 4, mean, sd, levels: new Set(lum.map(Math.round)).size };
  }, selector);
}

test('the first 3D view: a lit, shaded mesh and eye-dome-lit points', async () => {
  await page.click('#get-view');
  await page.waitForFunction(() => document.querySelector('#view-panel').dataset.drawn);
  // One flat colour per vertex (noise mode: all gray): any variation is the lighting's.
  await page.selectOption('#view-display', 'mesh');
  await page.selectOption('#view-color', 'noise');
  const mesh = await surfaceStats('#view-3d canvas');
  await page.locator('#view-3d').screenshot({ path: join(artifacts, 'web-view-lit-mesh.png') });
  assert.ok(mesh.surface > 0.01 * mesh.total, `the mesh covers the view (${mesh.surface} px)`);
  assert.ok(mesh.sd > 8 && mesh.levels > 30, `shaded, not one flat gray: luminance sd ${mesh.sd.toFixed(1)}, ${mesh.levels} levels`);
  await page.selectOption('#view-display', 'points');
  await page.selectOption('#view-color', 'height');
  const points = await surfaceStats('#view-3d canvas');
  assert.ok(points.surface > 0.005 * points.total, `points drawn (${points.surface} px)`);
  assert.match(await text('#view-perf'), /drawn: [\d,]+ points · 0 triangles · frame [\d.]+ ms/);
  await page.selectOption('#view-display', 'both');
  await page.selectOption('#view-color', 'segment');
  await panelShot('view-panel', 'web-view');
});

test('numbers follow a re-mesh, a download and a tour beyond the scan', async () => {
  await page.fill('#view-tri-stepsize', '4');
  await page.click('#view-remesh');
  await page.waitForFunction(() => /stepsize 4:/.test(document.querySelector('#report-mesh').textContent), null, { timeout: 60000 });
  await page.waitForFunction(() => /stepsize 4,/.test(document.querySelector('#report-mesh-shown').textContent));
  const report = await (await fetch(`${server.base}/api/scans/${scanA}/report`)).json();
  assert.match(await text('#report-mesh'), new RegExp(`${report.mesh.triangles.toLocaleString('en-US')} triangles`));
  await panelShot('report-panel', 'web-report');
  // An export not written yet has no size; its first download writes it and the size appears.
  const link = '#downloads-list a[data-file="points.xyz"]';
  await page.waitForSelector(link);
  assert.equal(await page.getAttribute(link, 'data-size'), '');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(link)]);
  await download.path();
  await page.waitForFunction((sel) => document.querySelector(sel)?.dataset.size !== '', link, { timeout: 10000 });
  await page.fill('#topview-tour', '9999');
  await page.waitForFunction(() => /no tour 9999/.test(document.querySelector('#topview-info').textContent));
  assert.equal(await page.locator('#topview-tour.invalid').count(), 1);
  await page.fill('#topview-tour', '0');
  await panelShot('plots-panel', 'web-plots');
});

test('scans manager: list, compare, rename, import, delete', async () => {
  const scanB = await sampleFast(1);
  await page.selectOption('#process-scan', scanB);
  await page.click('#process-data');
  await page.waitForFunction(() => document.querySelector('#process-status').textContent.startsWith('processed'), null, { timeout: 120000 });
  await page.waitForFunction(() => document.querySelectorAll('#scans-table tbody tr[data-scan]').length === 2);
  const list = (await (await fetch(`${server.base}/api/scans`)).json()).scans;
  const a = list.find((s) => s.id === scanA);
  assert.equal(a.processed, true);
  assert.equal(a.device, SCENE);
  assert.ok(a.samples > 0 && Math.abs(a.duration_s - 8) < 0.1 && a.lost_samples === 0, JSON.stringify(a));
  const row = await page.locator(`#scans-table tr[data-scan="${scanA}"]`).textContent();
  assert.match(row, new RegExp(a.samples.toLocaleString('en-US')));
  await page.waitForSelector(`#scans-table tr[data-scan="${scanB}"] input.scan-pick:not([disabled])`);
  await page.check(`#scans-table tr[data-scan="${scanA}"] input.scan-pick`);
  await page.check(`#scans-table tr[data-scan="${scanB}"] input.scan-pick`);
  await page.click('#scans-compare');
  await page.waitForSelector('#scans-compare-table');
  const head = await page.locator('#scans-compare-table thead th').allTextContents();
  assert.deepEqual(head.slice(1), [scanA, scanB]);
  assert.ok(await page.locator('#scans-compare-table tbody tr').count() >= 8);
  dialogAnswer = 'office, first try';
  await page.click(`#scan-rename-${scanA}`);
  await page.waitForFunction((id) => document.querySelector(`#scans-table tr[data-scan="${id}"] .scan-name`)?.textContent === 'office, first try', scanA);
  await panelShot('scans-panel', 'web-scans');
  // Import the second recording back (within the server's body limit) as a new scan.
  const bytes = Buffer.from(await (await fetch(`${server.base}/api/scans/${scanB}/files/recording.hxs`)).arrayBuffer());
  const info = await (await fetch(`${server.base}/api/info`)).json();
  if (bytes.length <= info.max_body_bytes) {
    await page.setInputFiles('#scans-import-file', { name: 'office.hxs', mimeType: 'application/octet-stream', buffer: bytes });
    await page.click('#scans-import');
    await page.waitForFunction(() => /imported office.hxs as scan/.test(document.querySelector('#scans-status').textContent));
    await page.waitForFunction(() => document.querySelectorAll('#scans-table tbody tr[data-scan]').length === 3);
  } else {
    console.log(`import skipped: the recording has ${bytes.length} B, the body limit is ${info.max_body_bytes} B`);
  }
  // Delete asks first; dismissed, the scan stays; accepted, it goes.
  dialogAnswer = false;
  await page.click(`#scan-delete-${scanB}`);
  assert.equal(await page.locator(`#scans-table tr[data-scan="${scanB}"]`).count(), 1);
  dialogAnswer = true;
  await page.click(`#scan-delete-${scanB}`);
  await page.waitForFunction((id) => !document.querySelector(`#scans-table tr[data-scan="${id}"]`), scanB);
  assert.equal((await fetch(`${server.base}/api/scans/${scanB}`)).status, 404);
});

test('a large cloud is decimated while the camera moves, whole at rest', async () => {
  const counts = await page.evaluate(async () => {
    const { Viewer3D, MOVING_POINTS } = await import('./js/viewer3d.js');
    const box = document.createElement('div');
    box.style.cssText = 'width:400px;height:300px';
    document.body.append(box);
    const v = new Viewer3D(box);
    const n = 1000000;
    const xyz = new Float32Array(3 * n);
    for (let i = 0; i < xyz.length; ++i) xyz[i] = Math.sin(i * 12.9898) * 5;
    v.addPoints(xyz, new Float32Array(3 * n).fill(0.8));
    v.frame();
    const rest = v.counts().points;
    v.setMoving(true);
    const moving = v.counts().points;
    const movingMs = v.frameMs;
    v.setMoving(false);
    box.remove();
    return { rest, moving, movingMs, limit: MOVING_POINTS };
  });
  assert.equal(counts.rest, 1000000);
  assert.ok(counts.moving <= counts.limit && counts.moving > counts.limit / 2, JSON.stringify(counts));
  console.log(`1 M points: ${counts.moving} drawn while moving, frame ${counts.movingMs.toFixed(1)} ms (headless, software GL)`);
  assert.deepEqual(pageErrors, []);
});

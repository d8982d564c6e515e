// The page tested as a person uses it (SPEC §6, issue 6): headless chromium drives `helixscan serve`
// from device to 3D view — pick a scene, measure, start a short scan and watch its progress reach
// the end, process, get the view, check that the canvas shows something, that the object list is
// the report's, download a PLY, EXIT. Screenshots go to HELIX_WEB_ARTIFACTS.
//
//   node --test web/tests/ui.test.mjs     (HELIXSCAN_BIN=build/release/src/cli/helixscan)
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { launch } from './browser.mjs';
import { startServer } from './server.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const bin = process.env.HELIXSCAN_BIN || join(root, 'build', 'release', 'src', 'cli', 'helixscan');
const artifacts = process.env.HELIX_WEB_ARTIFACTS || join(root, 'build', 'web-artifacts');
const SCENE = process.env.HELIX_WEB_SCENE || 'sim:two-objects';
// ≈ 5 tours at 460 °/s: short, yet enough rows for a mesh and objects (docs/images: 20 s).
const SAMPLING_TIME_S = Number(process.env.HELIX_WEB_SAMPLING_TIME_S || 4);
mkdirSync(artifacts, { recursive: true });

let server;
let browser;
let page;
const pageErrors = [];

const shot = (name) => page.screenshot({ path: join(artifacts, `${name}.png`), fullPage: true });

/** Counts pixels of a canvas that differ from its background colour (the pixel check). */
function countLitPixels(selector) {
  return page.evaluate((sel) => {
    const source = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(source, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    const [r0, g0, b0] = [data[0], data[1], data[2]];  // a corner is background
    let lit = 0;
    const hues = new Set();
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0);
      if (d > 40) {
        lit += 1;
        hues.add(`${data[i] >> 5},${data[i + 1] >> 5},${data[i + 2] >> 5}`);
      }
    }
    return { lit, total: data.length / 4, colours: hues.size };
  }, selector);
}

const text = (selector) => page.locator(selector).textContent();
const number = async (selector) => Number((await text(selector)).replace(/[^0-9.-]/g, ''));

before(async () => {
  server = await startServer({ bin });
  browser = await launch();
  page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  // Refused requests (404 before the first scan, 400 from the planner) are logged by the browser; the page handles them.
  page.on('console', (m) => { if (m.type() === 'error' && !/Failed to load resource/.test(m.text())) pageErrors.push(m.text()); });
  page.on('dialog', (d) => d.accept());
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test('the page loads its modules from helixscan itself, no CDN', async () => {
  const external = [];
  page.on('request', (r) => { if (!r.url().startsWith(server.base)) external.push(r.url()); });
  await page.goto(`${server.base}/`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 15000 });
  assert.deepEqual(external, []);
  // three.js under its versioned vendor directory, as the import map names it.
  const map = await page.evaluate(() => JSON.parse(document.querySelector('script[type=importmap]').textContent).imports);
  assert.match(map.three, /^\.\/vendor\/three-\d+\.\d+\.\d+-[0-9a-f]{10}\/three\.module\.js$/);
  const three = await fetch(new URL(map.three, `${server.base}/`));
  assert.equal(three.status, 200);
  assert.deepEqual(pageErrors, []);
});

test('device: pick a scene and open it', async () => {
  const options = await page.locator('#device-select option').evaluateAll((os) => os.map((o) => o.value));
  assert.ok(options.includes(SCENE), `the device list offers ${SCENE} (got ${options.join(', ')})`);
  await page.selectOption('#device-select', SCENE);
  await page.check('#device-fast');
  await page.click('#device-open');
  await page.waitForFunction(() => document.querySelector('#device-status').textContent.startsWith('open'));
  assert.match(await text('#device-status'), /open: sim:/);
});

test('before sampling: temperature, mirror speed, scanner speed, max range', async () => {
  await page.click('#measure-temperature-button');
  await page.waitForFunction(() => document.querySelector('#measure-temperature').textContent !== '—');
  const temp = await number('#measure-temperature');
  assert.ok(temp > 0 && temp < 60, `temperature ${temp} °C`);
  assert.match(await text('#warm-indicator'), /warm/);
  for (const [button, out] of [['#measure-mirror-button', '#measure-mirror-speed'], ['#measure-scanner-button', '#measure-scanner-speed'], ['#measure-max-range-button', '#measure-max-range']]) {
    await page.click(button);
    await page.waitForFunction((sel) => document.querySelector(sel).textContent !== '—', out, { timeout: 30000 });
  }
  const mirror = await number('#measure-mirror-speed');
  const scanner = await number('#measure-scanner-speed');
  assert.ok(mirror > 60 && mirror < 130, `mirror speed ${mirror} °/min`);
  assert.ok(scanner > 300 && scanner < 700, `scanner speed ${scanner} °/s`);
  // The measured speeds land in the parameter form, and the planner re-plans with them.
  await page.waitForFunction((s) => Math.abs(Number(document.querySelector('#acq-scanner_speed_deg_s').value) - s) < 1, scanner);
  await shot('01-measured');
});

test('parameters: the planner refuses an invalid combination beside the field', async () => {
  await page.fill('#acq-callback_threshold_samples', '900000');
  await page.waitForSelector('#acq-callback_threshold_samples.invalid');
  assert.match(await text('#acq-callback_threshold_samples-hint'), /callback threshold/i);
  assert.equal(await page.isDisabled('#start-sampling'), true);
  await page.fill('#acq-callback_threshold_samples', '1000');
  await page.waitForFunction(() => !document.querySelector('#acq-callback_threshold_samples.invalid'));
  // The planner's recommendation sits beside the sample rate; use it, then a short sampling time.
  await page.waitForSelector('#use-sample_rate_hz');
  await page.click('#use-sample_rate_hz');
  await page.uncheck('#sampling-time-auto');
  await page.fill('#acq-sampling_time_s', String(SAMPLING_TIME_S));
  await page.waitForFunction(() => !document.querySelector('#start-sampling').disabled);
});

test('user manual shows the planner\'s numbers', async () => {
  await page.click('#manual-toggle');
  const manual = await text('#manual-list');
  assert.match(manual, /Sample rate/);
  assert.match(manual, /Callback threshold/);
  const min = await page.evaluate(async () => {
    const r = await fetch('/api/plan', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: '{}' });
    return (await r.json()).plan.buffer_size_thesis;
  });
  assert.ok(Number.isFinite(min));
});

let scan;
test('START SAMPLING: live progress reaches the end, tours appear in the preview', async () => {
  await page.click('#start-sampling');
  await page.waitForFunction(() => Number(document.querySelector('#stat-tours').textContent.replace(/,/g, '')) > 0, null, { timeout: 60000 });
  await page.waitForFunction(() => document.querySelector('#sampling-summary').textContent.startsWith('finished'), null, { timeout: 120000 });
  await shot('02-sampled');
  assert.equal(await page.locator('#sampling-progress').evaluate((p) => p.value), 1);
  const acq = await (await fetch(`${server.base}/api/acquisition`)).json();
  scan = acq.scan;
  assert.ok(acq.summary.received > 0);
  assert.equal(acq.summary.dropped, 0);
  // The sampling time typed last is the one used: 4 s at the recommended rate, not the 20 s default.
  const expected = SAMPLING_TIME_S * acq.summary.actual_sample_rate_hz;
  assert.ok(Math.abs(acq.summary.received - expected) < 0.02 * expected, `received ${acq.summary.received} ≈ ${expected}`);
  assert.equal(await number('#stat-received'), acq.stats.received);
  assert.ok(await number('#stat-tours') >= 2);
  const preview = await countLitPixels('#preview-3d canvas');
  assert.ok(preview.lit > 200, `the live preview shows the tours (${preview.lit} lit pixels)`);
});

let report;
test('PROCESS DATA shows the report and its objects', async () => {
  await page.waitForFunction((id) => [...document.querySelectorAll('#process-scan option')].some((o) => o.value === id), scan);
  await page.selectOption('#process-scan', scan);
  await page.click('#process-data');
  await page.waitForFunction(() => document.querySelector('#process-status').textContent.startsWith('processed'), null, { timeout: 120000 });
  report = await (await fetch(`${server.base}/api/scans/${scan}/report`)).json();
  assert.equal(report.schema, 'helixscan.report/1');
  const ids = await page.locator('#objects-table tbody tr').evaluateAll((rows) => rows.map((r) => Number(r.dataset.objectId)));
  assert.deepEqual(ids, report.objects.map((o) => o.id));
  assert.ok(report.objects.length >= 1);
  const points = await page.locator('#objects-table tbody tr td:nth-child(3)').allTextContents();
  assert.deepEqual(points.map((p) => Number(p.replace(/,/g, ''))), report.objects.map((o) => o.points));
  assert.match(await text('#report-mesh'), new RegExp(`${report.mesh.triangles.toLocaleString('en-US')} triangles`));
});

test('GET VIEW draws points and mesh; colour modes and re-mesh work', async () => {
  await page.click('#get-view');
  await page.waitForFunction(() => document.querySelector('#view-panel').dataset.drawn);
  const amplitude = await countLitPixels('#view-3d canvas');
  assert.ok(amplitude.lit > 0.01 * amplitude.total, `the 3D view is not blank (${amplitude.lit} of ${amplitude.total} pixels lit)`);
  await page.locator('#view-panel').screenshot({ path: join(artifacts, '03-view-amplitude.png') });
  await page.selectOption('#view-color', 'segment');
  const segment = await countLitPixels('#view-3d canvas');
  assert.ok(segment.colours > amplitude.colours, `segment colours add hues (${segment.colours} vs ${amplitude.colours})`);
  await page.locator('#view-panel').screenshot({ path: join(artifacts, '04-view-segment.png') });
  // Re-mesh with a larger stepsize: fewer triangles, no new sampling.
  const before = report.mesh.triangles;
  await page.fill('#view-tri-stepsize', '5');
  await page.click('#view-remesh');
  await page.waitForFunction(() => /stepsize 5\b/.test(document.querySelector('#view-info').textContent), null, { timeout: 60000 });
  const after = (await (await fetch(`${server.base}/api/scans/${scan}/report`)).json()).mesh;
  assert.equal(after.stepsize, 5);
  assert.ok(after.triangles < before, `stepsize 5 gives fewer triangles (${after.triangles} < ${before})`);
  const top = await countLitPixels('#topview-canvas');
  assert.ok(top.lit > 100, `the top view of tour 0 shows its points (${top.lit})`);
  await page.locator('#topview-panel').screenshot({ path: join(artifacts, '05-topview.png') });
  for (const id of ['#plot-jumps', '#plot-buffer-fill', '#plot-resolution', '#plot-range-histogram']) {
    assert.equal(await page.locator(`${id} canvas`).count(), 1, `${id} is drawn`);
  }
  await shot('06-full-page');
});

test('downloads: the PLY holds the processed points', async () => {
  await page.waitForSelector('#downloads-list a[data-file="points.ply"]');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#downloads-list a[data-file="points.ply"]')]);
  const path = join(artifacts, 'points.ply');
  await download.saveAs(path);
  const bytes = readFileSync(path);
  const head = bytes.subarray(0, Math.min(bytes.length, 2048)).toString('latin1');
  assert.match(head, /^ply\n/);
  const vertices = Number(/element vertex (\d+)/.exec(head)[1]);
  const bin = await (await fetch(`${server.base}/api/scans/${scan}/points.bin`)).arrayBuffer();
  assert.equal(vertices, new DataView(bin).getUint32(8, true), 'the PLY has every point the view shows');
  assert.ok(vertices > 0);
  assert.deepEqual(pageErrors, []);
});

test('EXIT stops the server', async () => {
  await page.click('#exit-button');
  await page.waitForSelector('#goodbye');
  const { code } = await server.exited;
  assert.equal(code, 0);
});

test('with --token the page works from /?token=T and is refused without it', async () => {
  const guarded = await startServer({ bin, extraArgs: ['--token', 'web-ui-test-token'], infoHeaders: { Authorization: 'Bearer web-ui-test-token' } });
  try {
    const tab = await browser.newPage();
    const refused = await tab.goto(`${guarded.base}/`);
    assert.equal(refused.status(), 401);
    await tab.goto(`${guarded.base}/?token=web-ui-test-token`);
    await tab.waitForSelector('body[data-ready="true"]', { timeout: 15000 });
    const scenes = await tab.locator('#device-select option').count();
    assert.ok(scenes > 0, 'the device list arrived through the token');
    await tab.close();
  } finally {
    await guarded.stop();
  }
});

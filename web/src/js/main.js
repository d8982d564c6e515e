// Wires the panels of the one application (Fig. 2.15) together: device → measurements →
// parameters → sampling → processing → view, plots and downloads; EXIT stops the server.
import { getJson, paramTables, postJson } from './api.js';
import { el } from './dom.js';
import { initDevicePanel } from './device-panel.js';
import { initDownloadsPanel } from './downloads-panel.js';
import { initManualPanel } from './manual-panel.js';
import { initMeasurePanel } from './measure-panel.js';
import { initObjectsPanel } from './objects-panel.js';
import { initParamsPanel } from './params-panel.js';
import { initPlotsPanel } from './plots-panel.js';
import { initProcessPanel } from './process-panel.js';
import { initReportPanel } from './report-panel.js';
import { initSamplingPanel } from './sampling-panel.js';
import { initScansPanel } from './scans-panel.js';
import { say } from './state.js';
import { initTopViewPanel } from './topview-panel.js';
import { initViewPanel } from './view-panel.js';

const $ = (id) => document.getElementById(id);

async function main() {
  const info = await getJson('/api/info');
  document.title = `helixscan ${info.version} — data acquisition and processing`;
  initMeasurePanel($('measure-panel'));
  initManualPanel($('manual-panel'), $('manual-toggle'));
  initSamplingPanel($('sampling-panel'));
  initObjectsPanel($('objects-panel'));
  initReportPanel($('report-panel'));
  initPlotsPanel($('plots-panel'));
  initDownloadsPanel($('downloads-panel'));
  initTopViewPanel($('topview-panel'));
  const processing = await initProcessPanel($('process-panel'));
  const view = initViewPanel($('view-panel'), processing.triangulateTable);
  await initParamsPanel($('params-panel'));
  await initDevicePanel($('device-panel'), (await paramTables()).sim || []);
  initScansPanel($('scans-panel'), { openScan: (id, processed) => openScan(id, processed, processing, view), maxBodyBytes: info.max_body_bytes });
  $('exit-button').addEventListener('click', exit);
  // A reload shows the newest processed scan again (its report from the server).
  const latest = (await getJson('/api/scans')).scans.find((s) => s.processed);
  if (latest) await processing.show(latest.id).catch(() => {});
  document.body.dataset.ready = 'true';
  say(`ready · data directory ${info.data_dir}`);
}

/** The scans manager's "open": the stored report, then the view (processed again when the
 * server no longer keeps its geometry, 409). */
async function openScan(id, processed, processing, view) {
  if (!processed) {
    await processing.processScan(id);
    return view.load();
  }
  await processing.show(id);
  try {
    await view.load();
  } catch (error) {
    if (error.status !== 409) throw error;
    await processing.processScan(id);
    await view.load();
  }
}

async function exit() {
  if (!window.confirm('Stop helixscan? A running acquisition is stopped and its recording finalised.')) return;
  await postJson('/api/exit');
  document.body.replaceChildren(el('div', { class: 'goodbye', id: 'goodbye' }, 'helixscan has stopped. You can close this tab.'));
}

main().catch((error) => {
  say(`the page could not start: ${error.message}`, true);
  document.body.dataset.ready = 'error';
});

// PROCESS DATA: the processing stages' parameters (stepsize, the three constants, noise method,
// segmentation method and its parameters, line fitting), built from the server's tables, run on a
// recording; the report goes to the other panels.
import { getJson, paramTables, postJson } from './api.js';
import { button, clear, el } from './dom.js';
import { buildForm } from './form.js';
import { emit, on, say, state } from './state.js';

const STAGES = [['triangulate', 'Triangulation (3.3.2.4)'], ['noise', 'Noisy points (3.3.2.2)'], ['segment', 'Segmentation (3.3.2.3)'],
  ['sharp_features', 'Sharp edges and corners']];
// The stages in the only order they run (GET /api/params has the tables of those with options).
const PIPELINE = ['preprocess', 'resolution', 'noise', 'segment', 'triangulate', 'sharp_features', 'line_fit'];

export async function initProcessPanel(panel) {
  const tables = await paramTables();
  const scanSelect = el('select', { id: 'process-scan', 'aria-label': 'recording to process' });
  const run = button('process-data', 'PROCESS DATA', () => process().catch(fail), { class: 'primary', disabled: true });
  panel.append(el('div', { class: 'row' }, el('label', { for: 'process-scan' }, 'Recording'), scanSelect));
  const forms = {};
  for (const [stage, title] of STAGES) {
    if (!tables[stage]) continue;
    const box = el('div', { id: `process-${stage}` });
    panel.append(el('h3', {}, title), box);
    forms[stage] = buildForm(box, tables[stage], `proc-${stage}`);
  }
  const lineFit = el('input', { id: 'proc-line-fit', type: 'checkbox' });
  let lineForm = null;
  if (tables.line_fit) {
    const box = el('div', { id: 'process-line_fit' });
    panel.append(el('h3', {}, 'Line fitting (3.3.2.5)'), el('div', { class: 'row' }, el('label', {}, lineFit, ' fit lines per object and tour, project and re-mesh')), box);
    lineForm = buildForm(box, tables.line_fit, 'proc-line_fit');
  }
  const timing = el('div', { id: 'process-status', class: 'hint' });
  panel.append(el('div', { class: 'row' }, run), timing);

  // A stage's error goes beside its field (ApiError.key: the parameter its message names).
  function fail(error) {
    say(error.message, true);
    const all = [...Object.values(forms), ...(lineForm ? [lineForm] : [])];
    const marked = all.map((form) => form.markError(error)).some(Boolean);
    timing.textContent = marked ? '' : error.message;
    timing.classList.toggle('bad', !marked);
    run.disabled = !scanSelect.value;
  }

  /** Empty or fractional fields marked beside themselves; true when there were any. */
  function markLocalProblems() {
    let count = 0;
    for (const form of Object.values(forms)) count += form.markRows(form.problems());
    if (lineForm && lineFit.checked) count += lineForm.markRows(lineForm.problems());
    if (count) say('fix the marked processing parameters first', true);
    return count > 0;
  }

  async function refreshScans(select) {
    const { scans } = await getJson('/api/scans');
    const previous = select ?? scanSelect.value;
    clear(scanSelect);
    for (const s of scans.filter((x) => x.recording)) {
      scanSelect.append(el('option', { value: s.id }, `${s.id}${s.processed ? ' (processed)' : ''}`));
    }
    if (previous && [...scanSelect.options].some((o) => o.value === previous)) scanSelect.value = previous;
    run.disabled = !scanSelect.value || state.sampling;
  }

  async function process() {
    const scan = scanSelect.value;
    if (!scan) throw new Error('no recording to process: start sampling first');
    // The pipeline list of `--pipeline FILE` (docs/processing.md): every stage in run order with
    // its form's values; line fitting only when ticked.
    if (markLocalProblems()) return;
    for (const form of Object.values(forms)) form.clearInvalid();
    const withLineFit = Boolean(lineForm && lineFit.checked);
    const body = PIPELINE.filter((stage) => stage !== 'line_fit' || withLineFit)
      .map((stage) => ({ stage, ...(stage === 'line_fit' ? lineForm.values() : forms[stage]?.values()) }));
    run.disabled = true;
    say(`processing ${scan}…`);
    const t0 = performance.now();
    const report = await postJson(`/api/scans/${encodeURIComponent(scan)}/process`, body);
    run.disabled = false;
    timing.classList.remove('bad');
    timing.textContent = `processed in ${Math.round(performance.now() - t0)} ms: ${report.preprocess?.points ?? '?'} points, ` +
      `${report.objects?.length ?? 0} objects, ${report.mesh?.triangles ?? 0} triangles`;
    state.result = { scan, report, lineFit: withLineFit, triangulate: forms.triangulate?.values() };
    say(`processed ${scan}`);
    emit('processed', state.result);
    refreshScans(scan).catch(() => {});
  }

  /** Shows scan `scan` as processed from its stored report (a reload, the scans manager). */
  async function showProcessed(scan) {
    const report = await getJson(`/api/scans/${encodeURIComponent(scan)}/report`);
    if ([...scanSelect.options].some((o) => o.value === scan)) scanSelect.value = scan;
    timing.classList.remove('bad');
    timing.textContent = `processed: ${report.preprocess?.points ?? '?'} points, ${report.objects?.length ?? 0} objects, ${report.mesh?.triangles ?? 0} triangles`;
    state.result = { scan, report, lineFit: Boolean(report.line_fit), triangulate: triangulateOf(report) };
    emit('processed', state.result);
  }

  on('recorded', ({ scan }) => refreshScans(scan).catch(fail));
  on('sampling', (running) => { run.disabled = running || !scanSelect.value; });
  await refreshScans();
  /** Processes scan `scan` with the form's parameters (the scans manager's "open" of a scan
   * whose geometry is not kept since the server started). */
  async function processScan(scan) {
    await refreshScans(scan);
    scanSelect.value = scan;
    await process();
  }
  return { forms, triangulateTable: tables.triangulate, refreshScans, show: showProcessed, processScan };
}

/** The triangulation parameters a report was meshed with (stepsize and the three constants). */
function triangulateOf(report) {
  const m = report.mesh || {};
  const out = {};
  for (const key of ['stepsize', 'horconst', 'verconst', 'diaconst']) if (m[key] !== undefined) out[key] = m[key];
  return out;
}

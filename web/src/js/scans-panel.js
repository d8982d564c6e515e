// The scans manager: every recording of the data directory with its date, device, samples,
// duration, lost samples and whether it is processed; open one in the view, rename, delete (after
// a confirmation), import a file, and compare two scans' reports side by side.
import { ApiError, deleteJson, getJson, postBytes, postJson } from './api.js';
import { button, el, fmt, fmtTime } from './dom.js';
import { on, say } from './state.js';

/** "20261220-112233-…" → "2026-12-20 11:22:33 UTC", else the folder's modification time. */
export function scanDate(row) {
  const m = /^(\d{4})(\d{2})(\d{2})-(\d{2})(\d{2})(\d{2})/.exec(row.id);
  return m ? `${m[1]}-${m[2]}-${m[3]} ${m[4]}:${m[5]}:${m[6]} UTC` : (row.modified || '').replace('T', ' ').replace('Z', ' UTC');
}

// The rows of the side-by-side comparison: [caption, value of a report].
const COMPARE = [
  ['samples', (r) => fmt(r.input?.samples)],
  ['points', (r) => fmt(r.preprocess?.points)],
  ['tours', (r) => fmt(r.preprocess?.tours)],
  ['jumps', (r) => fmt(r.preprocess?.jumps)],
  ['noisy points', (r) => `${fmt(r.noise?.noisy_points)} (${r.noise?.method ?? '—'})`],
  ['segments', (r) => `${fmt(r.segmentation?.segments)} (${r.segmentation?.method ?? '—'})`],
  ['objects', (r) => fmt(r.objects?.length)],
  ['mesh', (r) => `stepsize ${r.mesh?.stepsize ?? '—'}: ${fmt(r.mesh?.triangles)} triangles`],
  ['processing', (r) => `${fmt(Object.values(r.timing_ms || {}).reduce((a, b) => a + b, 0), 0)} ms`],
];

export function initScansPanel(panel, { openScan, maxBodyBytes }) {
  const table = el('table', { id: 'scans-table' });
  const file = el('input', { id: 'scans-import-file', type: 'file', accept: '.hxs,.txt' });
  const importButton = button('scans-import', 'IMPORT', () => importFile().catch(fail));
  const compareButton = button('scans-compare', 'COMPARE', () => compare().catch(fail), { disabled: true });
  const refreshButton = button('scans-refresh', '↻', () => refresh().catch(fail), { title: 'refresh the list' });
  const status = el('div', { id: 'scans-status', class: 'hint' });
  const comparison = el('div', { id: 'scans-comparison' });
  panel.append(
    el('div', { class: 'row' }, refreshButton, file, importButton,
      el('span', { class: 'hint' }, `a .hxs recording or a thesis acquisition text, at most ${fmt(maxBodyBytes / 1048576, 1)} MiB`)),
    el('div', { class: 'table-scroll' }, table),
    el('div', { class: 'row' }, compareButton, el('span', { class: 'hint' }, 'tick two processed scans')),
    status, comparison);

  function fail(error) {
    status.textContent = error.message;
    status.classList.add('bad');
    say(error.message, true);
  }
  const done = (text) => { status.textContent = text; status.classList.remove('bad'); };

  // The ticks outlive a refresh of the list (another panel may refresh it meanwhile).
  const picks = new Set();
  let processedIds = new Set();
  const picked = () => [...picks].filter((id) => processedIds.has(id));
  function pickChanged(event) {
    if (event?.target) { if (event.target.checked) picks.add(event.target.value); else picks.delete(event.target.value); }
    compareButton.disabled = picked().length !== 2;
  }
  let asked = 0;  // refreshes overlap (each panel's event asks): only the newest answer is shown

  async function refresh() {
    const ticket = ++asked;
    const { scans } = await getJson('/api/scans');
    if (ticket !== asked) return;
    processedIds = new Set(scans.filter((s) => s.processed).map((s) => s.id));
    const head = el('tr', {}, ['', 'scan', 'date', 'device', 'samples', 'duration', 'lost', 'processed', ''].map((h) => el('th', {}, h)));
    const rows = scans.map((s) => el('tr', { dataset: { scan: s.id } },
      el('td', {}, el('input', { type: 'checkbox', class: 'scan-pick', value: s.id, disabled: !s.processed, checked: picks.has(s.id) && s.processed, onchange: pickChanged, 'aria-label': `pick ${s.id}` })),
      el('td', { class: 'scan-name', title: s.id }, s.name || s.id),
      el('td', {}, scanDate(s)),
      el('td', {}, s.device || '—'),
      el('td', {}, fmt(s.samples)),
      el('td', {}, s.duration_s !== null && s.duration_s !== undefined ? fmtTime(s.duration_s) : '—'),
      el('td', { class: s.lost_samples ? 'bad' : '' }, fmt(s.lost_samples)),
      el('td', {}, s.processed ? 'yes' : 'no'),
      el('td', { class: 'actions' },
        button(`scan-open-${s.id}`, 'open', () => open(s).catch(fail), { disabled: !s.recording, class: 'use', title: s.processed ? 'show in the view' : 'process with the PROCESS DATA parameters, then show' }),
        button(`scan-rename-${s.id}`, 'rename', () => rename(s).catch(fail), { class: 'use' }),
        button(`scan-delete-${s.id}`, 'delete', () => remove(s).catch(fail), { class: 'use danger' }))));
    table.replaceChildren(el('thead', {}, head), el('tbody', {}, rows.length ? rows : el('tr', {}, el('td', { colspan: 9 }, 'no scans in the data directory yet'))));
    pickChanged();
  }

  async function open(s) {
    say(`opening ${s.id}…`);
    await openScan(s.id, s.processed);
    done(`opened ${s.name || s.id}`);
  }

  async function rename(s) {
    const name = window.prompt(`New name of scan ${s.id}:`, s.name || '');
    if (name === null) return;
    await postJson(`/api/scans/${encodeURIComponent(s.id)}/rename`, { name: name.trim() });
    await refresh();
    done(`renamed ${s.id} to ${name.trim()}`);
  }

  async function remove(s) {
    if (!window.confirm(`Delete scan ${s.name || s.id} and every file in its folder (recording, report, exports)? This cannot be undone.`)) return;
    await deleteJson(`/api/scans/${encodeURIComponent(s.id)}`);
    await refresh();
    done(`deleted ${s.id}`);
  }

  async function importFile() {
    const f = file.files?.[0];
    if (!f) throw new Error('choose a file to import first');
    if (f.size > maxBodyBytes) throw new ApiError(413, `${f.name} is ${fmt(f.size)} B; the server takes at most ${fmt(maxBodyBytes)} B (serve --max-body)`, null);
    const name = f.name.replace(/[^A-Za-z0-9._-]/g, '-').replace(/^\.+/, '');
    const answer = await postBytes(`/api/scans/import?name=${encodeURIComponent(name)}`, await f.arrayBuffer());
    await refresh();
    done(answer.scan ? `imported ${name} as scan ${answer.scan}` : `imported ${name} into ${answer.path}: open it as a replay in the device list`);
  }

  async function compare() {
    const [a, b] = picked();
    const [ra, rb] = await Promise.all([a, b].map((id) => getJson(`/api/scans/${encodeURIComponent(id)}/report`)));
    comparison.replaceChildren(el('table', { id: 'scans-compare-table' },
      el('thead', {}, el('tr', {}, el('th', {}, ''), el('th', {}, a), el('th', {}, b))),
      el('tbody', {}, COMPARE.map(([caption, value]) => {
        const [va, vb] = [value(ra), value(rb)];
        return el('tr', { class: va === vb ? '' : 'differs' }, el('td', {}, caption), el('td', {}, va), el('td', {}, vb));
      }))));
    done(`comparing ${a} and ${b}`);
  }

  on('recorded', () => refresh().catch(fail));
  on('processed', () => refresh().catch(fail));
  refresh().catch(fail);
  return { refresh };
}

// Downloads of every output of a scan (recording, thesis texts, report, PLY/OBJ/PCD/XYZ/CSV).
// An export is written by its first download: the list is read again after each, so its size
// appears, and after every re-mesh (the mesh files change).
import { getJson, url } from './api.js';
import { el, fmt } from './dom.js';
import { on, say, state } from './state.js';

export function initDownloadsPanel(panel) {
  const list = el('div', { id: 'downloads-list', class: 'downloads hint' }, 'nothing recorded yet');
  panel.append(list);
  let current = null;

  async function show(scan) {
    current = scan;
    const info = await getJson(`/api/scans/${encodeURIComponent(scan)}`);
    if (current !== scan) return;
    list.replaceChildren(el('div', {}, `scan ${info.id}:`),
      ...info.files.map((f) => el('a', {
        href: url(f.url), download: f.name, dataset: { file: f.name, size: f.size_bytes ?? '' },
        onclick: () => setTimeout(() => refresh(scan), 1500),
      }, `${f.name} (${f.size_bytes === null || f.size_bytes === undefined ? 'written on first download' : `${fmt(f.size_bytes)} B`})`)));
  }
  const refresh = (scan) => show(scan).catch((e) => say(e.message, true));
  on('recorded', ({ scan }) => refresh(scan));
  on('processed', ({ scan }) => refresh(scan));
  on('remeshed', () => { if (state.result) refresh(state.result.scan); });
}

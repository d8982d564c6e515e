// Downloads of every output of a scan (recording, thesis texts, report, PLY/OBJ/PCD/XYZ/CSV).
import { getJson, url } from './api.js';
import { el, fmt } from './dom.js';
import { on, say, state } from './state.js';

export function initDownloadsPanel(panel) {
  const list = el('div', { id: 'downloads-list', class: 'downloads hint' }, 'nothing recorded yet');
  panel.append(list);

  async function show(scan) {
    const info = await getJson(`/api/scans/${encodeURIComponent(scan)}`);
    list.replaceChildren(el('div', {}, `scan ${info.id}:`),
      ...info.files.map((f) => el('a', { href: url(f.url), download: f.name, dataset: { file: f.name } },
        `${f.name}${f.size_bytes ? ` (${fmt(f.size_bytes)} B)` : ''}`)));
  }
  const refresh = (scan) => show(scan).catch((e) => say(e.message, true));
  on('recorded', ({ scan }) => refresh(scan));
  on('processed', ({ scan }) => refresh(scan));
  on('remeshed', () => { if (state.result) refresh(state.result.scan); });
}

// Plots: RawE1 jumps along the scan, buffer fill over time, per-tour resolutions, range histogram.
import { getJson } from './api.js';
import { el } from './dom.js';
import { ranges } from './geometry.js';
import { on } from './state.js';
import { plotBufferFill, plotJumps, plotRangeHistogram, plotResolutions } from './plots.js';

export function initPlotsPanel(panel) {
  const box = (id) => el('div', { id, class: 'plot' });
  const jumps = box('plot-jumps');
  const fill = box('plot-buffer-fill');
  const res = box('plot-resolution');
  const hist = box('plot-range-histogram');
  panel.append(el('div', { class: 'plots' }, jumps, fill, res, hist));

  // Live while sampling (from the progress events, redrawn at most once a second), then replaced
  // by the server's full 250 ms history when the acquisition ends.
  let live = { t: [], f: [], drawn: 0 };
  on('sampling-start', () => { live = { t: [], f: [], drawn: 0 }; });
  on('stats', (s) => {
    if (live.t.length && (s.elapsed_s || 0) <= live.t[live.t.length - 1]) return;  // uPlot needs rising x
    live.t.push(s.elapsed_s || 0);
    live.f.push(100 * (s.buffer_fill || 0));
    if (performance.now() - live.drawn > 1000) { live.drawn = performance.now(); plotBufferFill(fill, live.t, live.f); }
  });
  on('history', (h) => plotBufferFill(fill, h.elapsed_s, h.buffer_fill.map((f) => 100 * f)));
  on('processed', ({ scan, report }) => {
    plotJumps(jumps, report.preprocess?.jump_positions || [], report.input?.samples || 0);
    plotResolutions(res, report.resolution || []);
    // The statistics stored with the recording (acquisition.json "history"): any scan, any tab.
    getJson(`/api/scans/${encodeURIComponent(scan)}`).then((info) => {
      const h = info.summary?.history;
      if (h?.elapsed_s?.length) plotBufferFill(fill, h.elapsed_s, h.buffer_fill.map((f) => 100 * f));
      else fill.replaceChildren(el('div', { class: 'hint' }, 'no buffer statistics were stored with this recording (recorded outside helixscan serve, or before they were)'));
    }).catch(() => {});
  });
  on('view', ({ points }) => plotRangeHistogram(hist, ranges(points.xyz)));
}

// Plots: RawE1 jumps along the scan, buffer fill over time, per-tour resolutions, range histogram.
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

  on('history', (h) => plotBufferFill(fill, h.elapsed_s, h.buffer_fill.map((f) => 100 * f)));
  on('processed', ({ report }) => {
    plotJumps(jumps, report.preprocess?.jump_positions || [], report.input?.samples || 0);
    plotResolutions(res, report.resolution || []);
  });
  on('view', ({ points }) => plotRangeHistogram(hist, ranges(points.xyz)));
}

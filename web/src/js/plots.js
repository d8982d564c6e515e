// The four plots (uPlot): RawE1 jumps along the scan, buffer fill over time, per-tour resolutions,
// and the range histogram. Each plot is created on first data and replaced on new data.
import uPlot from 'uplot';

const WIDTH = 520;
const HEIGHT = 200;

/** uPlot's axis-size hook: the widest tick label in pixels plus the ticks and a gap. */
function yAxisSize(u, values, axisIdx, cycleNum) {
  const axis = u.axes[axisIdx];
  if (cycleNum > 1) return axis._size;  // settled: keeps uPlot's size loop from oscillating
  let size = axis.ticks.size + axis.gap;
  const longest = (values ?? []).reduce((a, v) => (String(v).length > a.length ? String(v) : a), '');
  if (longest) {
    u.ctx.font = axis.font[0];
    size += u.ctx.measureText(longest).width / devicePixelRatio;
  }
  return Math.ceil(size) + 4;
}

function makePlot(container, title, series, data, opts = {}) {
  container.replaceChildren();
  return new uPlot({
    title, width: container.clientWidth || WIDTH, height: HEIGHT,
    scales: { x: { time: false } },
    series: [{ label: series[0] }, ...series.slice(1).map((s) => (typeof s === 'string' ? { label: s, stroke: '#4aa3ff', width: 1.5 } : s))],
    // The y axis as wide as its longest label ("12,345"), so no label is clipped.
    axes: [{ stroke: '#aaa', grid: { stroke: '#333' } }, { stroke: '#aaa', grid: { stroke: '#333' }, size: yAxisSize }],
    ...opts,
  }, data, container);
}

/** Jumps (Eq. 3.20) along the scan: cumulative count against the sample position of each jump. */
export function plotJumps(container, jumpPositions, totalSamples) {
  const xs = [0];
  const ys = [0];
  jumpPositions.forEach((p, i) => { xs.push(p); ys.push(i + 1); });
  if (totalSamples > xs[xs.length - 1]) { xs.push(totalSamples); ys.push(jumpPositions.length); }
  return makePlot(container, 'RawE1 jumps along the scan (cumulative)', ['sample', { label: 'jumps', stroke: '#ff7a45', width: 1.5, paths: uPlot.paths.stepped({ align: 1 }) }], [xs, ys]);
}

/** Buffer fill (0..100 %) against elapsed seconds, from the live progress events. */
export function plotBufferFill(container, times, fills) {
  return makePlot(container, 'Buffer fill over time', ['elapsed (s)', { label: 'fill (%)', stroke: '#36cfc9', width: 1.5 }], [times, fills],
    { scales: { x: { time: false }, y: { range: [0, 100] } } });
}

/** Horizontal, vertical and diagonal resolution per tour (Eqs. 3.25–3.29), in mm. */
export function plotResolutions(container, resolution) {
  const tours = resolution.map((r) => r.tour);
  return makePlot(container, 'Per-tour resolution (mm)', ['tour',
    { label: 'horizontal', stroke: '#4aa3ff', width: 1.5 },
    { label: 'vertical', stroke: '#95de64', width: 1.5 },
    { label: 'diagonal', stroke: '#ffc53d', width: 1.5 }],
  [tours, resolution.map((r) => r.horizontal_mm), resolution.map((r) => r.vertical_mm), resolution.map((r) => r.diagonal_mm)]);
}

/** A histogram of ranges (metres) in `bins` bins over [0, max]. */
export function rangeHistogram(ranges, bins = 60) {
  let max = 0;
  for (const r of ranges) if (r > max) max = r;
  const width = (max || 1) / bins;
  const counts = new Array(bins).fill(0);
  for (const r of ranges) if (r > 0) counts[Math.min(bins - 1, Math.floor(r / width))] += 1;
  return { centres: counts.map((_, i) => (i + 0.5) * width), counts };
}

export function plotRangeHistogram(container, ranges) {
  const { centres, counts } = rangeHistogram(ranges);
  return makePlot(container, 'Range histogram', ['range (m)',
    { label: 'points', stroke: '#b37feb', fill: 'rgba(179,127,235,0.35)', width: 1, paths: uPlot.paths.bars({ size: [0.9] }) }],
  [centres, counts]);
}

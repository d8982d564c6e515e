// The objects of the report with their fitted planes (normal, offset, RMS) and shape; the
// environment (walls, floor) marked apart. Swatches use the segment colours of the 3D view.
import { el, fmt } from './dom.js';
import { segmentColor } from './colors.js';
import { on } from './state.js';

const vec = (v, d = 0) => (v ? `(${v.map((x) => fmt(x, d)).join(', ')})` : '—');

export function initObjectsPanel(panel) {
  const table = el('table', { id: 'objects-table' });
  panel.append(table);
  on('processed', ({ report }) => {
    const objects = report.objects || [];
    const head = el('tr', {}, ['id', 'kind', 'points', 'bbox min (mm)', 'bbox max (mm)', 'plane normal', 'offset (mm)', 'rms (mm)', 'shape'].map((h) => el('th', {}, h)));
    const rows = objects.map((o) => {
      const [r, g, b] = segmentColor(o.id).map((c) => Math.round(c * 255));
      return el('tr', { dataset: { objectId: o.id } },
        el('td', {}, el('span', { class: 'swatch', style: o.environment ? 'background:#9e9e9e' : `background:rgb(${r},${g},${b})` }), String(o.id)),
        el('td', {}, o.environment ? 'environment' : 'object'),
        el('td', {}, fmt(o.points)),
        el('td', {}, vec(o.bbox_min_mm)), el('td', {}, vec(o.bbox_max_mm)),
        el('td', {}, vec(o.plane?.normal, 3)), el('td', {}, fmt(o.plane?.offset_mm, 1)), el('td', {}, fmt(o.plane?.rms_mm, 2)),
        el('td', {}, o.shape || '—'));
    });
    table.replaceChildren(el('thead', {}, head), el('tbody', {}, rows));
  });
}

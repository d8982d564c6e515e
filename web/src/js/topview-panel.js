// The top view of one chosen tour (Fig. 4.10: "Top View of the First Tour"), from the points'
// grid cells: tour = ⌊cell / cols⌋.
import { el } from './dom.js';
import { on } from './state.js';
import { drawTopView } from './topview.js';

export function initTopViewPanel(panel) {
  const tour = el('input', { id: 'topview-tour', type: 'number', min: 0, step: 1, value: 0 });
  const canvas = el('canvas', { id: 'topview-canvas', width: 520, height: 520 });
  const info = el('span', { id: 'topview-info', class: 'hint' });
  panel.append(el('div', { class: 'row' }, el('label', { for: 'topview-tour' }, 'tour'), tour, info), canvas);
  let points = null;

  function draw() {
    if (!points) return;
    tour.max = String(Math.max(0, points.rows - 1));
    const wanted = Number(tour.value);
    // A tour the scan does not have is said so, not replaced by the nearest one.
    const bad = tour.value.trim() === '' || !Number.isInteger(wanted) || wanted < 0 || wanted >= points.rows;
    tour.classList.toggle('invalid', bad);
    info.classList.toggle('bad', bad);
    if (bad) {
      info.textContent = `no tour ${tour.value || '(empty)'}: this scan has tours 0…${points.rows - 1}`;
      return;
    }
    const xs = [];
    const zs = [];
    const noisy = [];
    for (let i = 0; i < points.count; ++i) {
      if (Math.floor(points.cell[i] / points.cols) !== wanted) continue;
      xs.push(points.xyz[3 * i]);
      zs.push(points.xyz[3 * i + 2]);
      noisy.push(points.noisy[i]);
    }
    drawTopView(canvas, xs, zs, noisy);
    info.textContent = `tour ${wanted} of 0…${points.rows - 1}: ${xs.length} points (x right, z up; sensor red)`;
  }

  tour.addEventListener('input', draw);
  on('view', (v) => { points = v.points; draw(); });
}

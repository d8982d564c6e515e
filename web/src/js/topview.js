// The top view of one tour (Fig. 4.10): the tour's points seen from above in the horizontal x–z
// plane, the sensor at the origin, with a metre grid. Drawn on a 2D canvas.
import { VIOLET } from './colors.js';

export function drawTopView(canvas, xs, zs, noisy) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width;
  const h = canvas.height;
  ctx.fillStyle = '#10141a';
  ctx.fillRect(0, 0, w, h);
  let extent = 0.5;
  for (let i = 0; i < xs.length; ++i) extent = Math.max(extent, Math.abs(xs[i]), Math.abs(zs[i]));
  const scale = (Math.min(w, h) / 2 - 16) / extent;
  // x to the right, z up the screen (azimuth Q1 from x towards z, counter-clockwise seen from above).
  const px = (x) => w / 2 + x * scale;
  const pz = (z) => h / 2 - z * scale;
  ctx.strokeStyle = '#2a313b';
  ctx.fillStyle = '#8893a0';
  ctx.font = '11px sans-serif';
  const step = extent > 6 ? 2 : extent > 2.5 ? 1 : 0.5;
  for (let g = -Math.floor(extent / step) * step; g <= extent; g += step) {
    ctx.beginPath(); ctx.moveTo(px(g), 0); ctx.lineTo(px(g), h); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(0, pz(g)); ctx.lineTo(w, pz(g)); ctx.stroke();
    if (g !== 0) ctx.fillText(`${g} m`, px(g) + 2, h / 2 - 3);
  }
  ctx.fillText('x →', w - 28, h / 2 + 12);
  ctx.fillText('z ↑', w / 2 + 4, 12);
  for (let i = 0; i < xs.length; ++i) {
    ctx.fillStyle = noisy && noisy[i] ? `rgb(${VIOLET.map((c) => Math.round(c * 255)).join(',')})` : '#e8e8e8';
    ctx.fillRect(px(xs[i]) - 1, pz(zs[i]) - 1, 2, 2);
  }
  ctx.fillStyle = '#ff4d4f';
  ctx.beginPath(); ctx.arc(px(0), pz(0), 4, 0, 2 * Math.PI); ctx.fill();
}

// The processing report (helixscan.report/1, SPEC §4.1): the headline numbers and the full JSON.
import { el, fmt } from './dom.js';
import { on } from './state.js';

export function initReportPanel(panel) {
  const summary = el('div', { id: 'report-summary' });
  const raw = el('pre', { id: 'report-json', class: 'report' });
  panel.append(summary, el('details', {}, el('summary', {}, 'report.json'), raw));
  on('processed', ({ report }) => {
    const p = report.preprocess || {};
    const rows = [
      ['input', `${report.input?.path ?? '—'} (${report.input?.format ?? '?'}, ${fmt(report.input?.samples)} samples)`],
      ['preprocess', `${fmt(p.jumps)} jumps (largest ${fmt(p.max_jump_counts)} counts) · ${fmt(p.averaged_from_samples)} samples → ${fmt(p.points)} points in ${fmt(p.tours)} tours`],
      ['noise', `${report.noise?.method ?? '—'}: ${fmt(report.noise?.noisy_points)} noisy points`],
      ['segmentation', `${report.segmentation?.method ?? '—'}: ${fmt(report.segmentation?.segments)} segments, ${fmt(report.objects?.length ?? 0)} objects`],
      ['mesh', `stepsize ${report.mesh?.stepsize ?? '—'}: ${fmt(report.mesh?.vertices)} vertices, ${fmt(report.mesh?.triangles)} triangles`],
      ['timing', Object.entries(report.timing_ms || {}).map(([k, v]) => `${k} ${fmt(v, 1)} ms`).join(' · ')],
    ];
    // What the reader recovered from a damaged or cut recording (input.recovery, .hxs only).
    const r = report.input?.recovery;
    if (r) {
      rows.splice(1, 0, ['recovery', r.intact
        ? `intact · ${fmt(report.input?.lost_samples)} samples lost in the device`
        : `damaged: ${fmt(r.samples_lost_to_damage)} samples lost to damage · ${fmt(r.damaged_regions)} regions (${fmt(r.damaged_bytes)} bytes) skipped · `
          + `${r.cut_bytes ? `cut short (${fmt(r.cut_bytes)} bytes lost) · ` : ''}${r.clean_close ? 'closed cleanly' : 'not closed cleanly'}`]);
    }
    if (p.damaged_samples) rows.splice(2, 0, ['damaged', `${fmt(p.damaged_samples)} samples with a non-finite or impossible range or E2 skipped`]);
    summary.replaceChildren(...rows.map(([k, v]) => el('div', { class: 'result' }, el('span', {}, k), el('span', { id: `report-${k}` }, v))));
    raw.textContent = JSON.stringify(report, null, 2);
  });
}

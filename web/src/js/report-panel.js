// The processing report (helixscan.report/1, SPEC §4.1): the headline numbers and the full JSON.
// It follows the scan: read again from the server after a re-mesh (report.json is rewritten),
// and the mesh the view shows (of the points or of the line-fitted points) has its own row.
import { getJson } from './api.js';
import { el, fmt } from './dom.js';
import { on, say, state } from './state.js';

export function initReportPanel(panel) {
  const summary = el('div', { id: 'report-summary' });
  const shown = el('div', { class: 'result' }, el('span', {}, 'mesh shown'), el('span', { id: 'report-mesh-shown' }, '—'));
  const raw = el('pre', { id: 'report-json', class: 'report' });
  panel.append(summary, shown, el('details', {}, el('summary', {}, 'report.json'), raw));

  function showReport(report) {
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
  }

  on('processed', ({ report }) => { showReport(report); shown.lastChild.textContent = '—'; });
  on('remeshed', async () => {
    if (!state.result) return;
    try {
      const report = await getJson(`/api/scans/${encodeURIComponent(state.result.scan)}/report`);
      state.result.report = report;
      showReport(report);
    } catch (error) { say(error.message, true); }
  });
  on('mesh-shown', ({ variant, mesh }) => {
    shown.lastChild.textContent = `${variant === 'line_fit' ? 'of the line-fitted points' : 'of the points'}: stepsize ${mesh.stepsize}, ${fmt(mesh.vertices)} vertices, ${fmt(mesh.triangles)} triangles`;
  });
}

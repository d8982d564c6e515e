// The user manual (2.4, "User Manual" button): explains each parameter and, instead of the thesis'
// tables (2.6–2.9), shows the planner's numbers for the speeds and parameters currently set.
import { el, fmt } from './dom.js';
import { suggestedTime } from './params-panel.js';
import { on, state } from './state.js';

const TEXT = [
  ['Sensor temperature', () => 'At power-on the sensor is at room temperature and needs 10–15 min to reach its 33–34 °C set point; range readings drift until then (2.4.2). Use "Wait until warm" before sampling.' +
    (state.measured.temperature_c !== undefined ? ` Now: ${fmt(state.measured.temperature_c, 1)} °C, ${state.measured.warm ? 'warm' : 'still warming up'}.` : '')],
  ['Mirror speed', (p) => `The elevation motor turns the mirror at about 90–100 °/min; the beam rises twice as fast (a flat mirror deflects by 2θ). Measure it: the sampling time follows from it. Current: ${fmt(p.mirror_speed_deg_min, 1)} °/min.`],
  ['Scanner speed', (p) => `The azimuth head spins at 350–620 °/s without a servo, so its speed ripples. It sets the minimum sample rate. Current: ${fmt(p.scanner_speed_deg_s, 1)} °/s.`],
  ['Sample rate', (p, plan) => `Samples per second (32–50 000), set as whole microseconds: the interface runs at 1e6 / round(1e6 / rate). Too low a rate skips encoder counts ("jumps", holes in the image). For ${fmt(p.scanner_speed_deg_s, 0)} °/s the planner's minimum with no jumps is ${b(fmt(plan.min_sample_rate_hz, 0))} samples/s, it recommends ${b(fmt(plan.recommended_sample_rate_hz, 0))}; your ${fmt(p.sample_rate_hz, 0)} is ${b(fmt(plan.sample_interval_us))} µs, an actual ${b(fmt(plan.actual_sample_rate_hz, 2))} samples/s, with about ${b(fmt(plan.expected_jumps, 0))} jumps expected. (The head's mean count rate is ${fmt(plan.mean_count_rate_hz, 0)} counts/s; its ripple lets the peak reach ${fmt(plan.peak_speed_factor, 3)}× that.)`],
  ['Buffer size', (p, plan) => `The library's sample buffer (at least 5000). The thesis needed sampling time × sample rate = ${b(fmt(plan.buffer_size_thesis))} samples because its program wrote to disk slower than the sensor; helixscan's recorder keeps up and needs ${b(fmt(plan.buffer_size_needed))}. When the buffer is full, samples are counted as dropped, never silently overwritten.`],
  ['Callback threshold', (p, plan) => `Samples handed to the recorder per block (default 1000, at most the buffer size). The thesis lost the last partial block; helixscan always flushes it. Current: ${fmt(p.callback_threshold_samples)}, a block every ${b(fmt(1000 * (plan.callback_interval_s ?? NaN), 0))} ms.`],
  ['Enable filtering, min / max range', (p) => `The library drops ranges outside [min, max] (2.4.9). Measure "Appr. max range" and set max range slightly above it to drop far noise. Current: ${p.filter_enabled === false ? 'off' : `${fmt(p.min_range_m, 2)}–${fmt(p.max_range_m, 2)} m`}.`
    + (state.measured.suggested_max_range_m !== undefined ? ` Suggested max range: ${fmt(state.measured.suggested_max_range_m, 2)} m.` : '')],
  ['Vertical scanning range', (p, plan) => `How far the beam elevation sweeps. ${fmt(p.vertical_range_deg, 0)}° gives ${b(fmt(plan.expected_tours, 1))} tours (head revolutions, the rows of the image) of ${b(fmt(plan.points_per_tour, 0))} points; at ${fmt(plan.resolution_range_m, 1)} m the points are ${b(fmt(1000 * (plan.horizontal_resolution_m ?? NaN), 1))} mm apart along a tour and the tours ${b(fmt(1000 * (plan.vertical_resolution_m ?? NaN), 1))} mm apart.`],
  ['Sampling time', (p, plan) => `Vertical scanning range / (2 × mirror speed) (2.4.10): for ${fmt(p.vertical_range_deg, 0)}° at ${fmt(p.mirror_speed_deg_min, 1)} °/min that is ${b(fmt(suggestedTime(plan), 1))} s. Leave "sampling time from the mirror speed" ticked to use it.`],
];

function b(text) { return `\u0001${text}\u0002`; }

/** Renders "…\u0001bold\u0002…" as text with <b> parts, without innerHTML. */
function rich(text) {
  const parts = [];
  for (const chunk of text.split('\u0001')) {
    const [bold, rest] = chunk.includes('\u0002') ? chunk.split('\u0002') : [null, chunk];
    if (bold !== null) parts.push(el('b', {}, bold));
    parts.push(rest);
  }
  return parts;
}

export function initManualPanel(panel, toggle) {
  const list = el('dl', { id: 'manual-list', class: 'manual' });
  panel.append(el('p', { class: 'hint' }, 'Numbers in bold are the planner\'s, for the parameters set now; they change as you edit.'), list);
  toggle.addEventListener('click', () => { panel.hidden = !panel.hidden; render(); });

  function render() {
    if (panel.hidden) return;
    const p = state.params || {};
    const plan = state.plan || {};
    list.replaceChildren(...TEXT.flatMap(([term, explain]) => [el('dt', {}, term), el('dd', {}, rich(explain(p, plan)))]));
    if (plan.warnings?.length) list.append(el('dt', {}, 'Planner warnings'), el('dd', {}, plan.warnings.join(' · ')));
  }
  on('plan', render);
  on('measured', render);
}

// Parameters (Fig. 2.15): every acquisition field, built from the server's table, validated by the
// planner (POST /api/plan) as the user types, with the planner's recommendations beside each field.
import { paramTables, postJson } from './api.js';
import { button, el, fmt } from './dom.js';
import { buildForm } from './form.js';
import { emit, on, state } from './state.js';

// Fig. 2.15's order and captions; keys the server adds later are appended in the table's order.
const ORDER = ['sample_rate_hz', 'buffer_size_samples', 'callback_threshold_samples', 'filter_enabled',
  'max_range_m', 'min_range_m', 'vertical_range_deg', 'sampling_time_s', 'scanner_speed_deg_s', 'mirror_speed_deg_min'];
const CAPTIONS = {
  sample_rate_hz: 'Sample rate', buffer_size_samples: 'Buffer size', callback_threshold_samples: 'Callback threshold',
  filter_enabled: 'Enable filtering', max_range_m: 'Max range', min_range_m: 'Min range',
  vertical_range_deg: 'Vertical scanning range', sampling_time_s: 'Sampling time',
  scanner_speed_deg_s: 'Scanner speed', mirror_speed_deg_min: 'Mirror speed',
};

export async function initParamsPanel(panel) {
  const tables = await paramTables();
  const table = [...tables.acquisition].sort((a, b) => rank(a.key) - rank(b.key));
  const fields = el('div', { id: 'acq-fields' });
  const auto = el('input', { id: 'sampling-time-auto', type: 'checkbox', checked: true });
  const warnings = el('ul', { id: 'plan-warnings', class: 'warnings' });
  const error = el('div', { id: 'plan-error', class: 'invalid-msg', role: 'alert' });
  panel.append(fields,
    el('div', { class: 'row' }, el('label', {}, auto, ' sampling time from the mirror speed (vertical range / (2 × mirror speed), 2.4.10)')),
    error, warnings);
  let timer = null;
  const form = buildForm(fields, table, 'acq', { captions: CAPTIONS, onChange: schedule });
  const hint = (key) => form.rows.get(key)?.hint;
  const useButton = (key, text, value) => button(`use-${key}`, text, () => { form.set(key, value); schedule(); }, { class: 'use' });

  function schedule() {
    clearTimeout(timer);
    timer = setTimeout(() => validate().catch(() => {}), 150);
  }

  function filterRows() {
    const enabled = form.value('filter_enabled') !== false;
    for (const key of ['min_range_m', 'max_range_m']) {
      const row = form.rows.get(key);
      if (row) row.input.disabled = !enabled;
    }
  }

  /** Asks the planner; shows its numbers or the invalid field. Returns the plan (or null). */
  async function validate() {
    filterRows();
    const values = form.values();
    if (auto.checked) delete values.sampling_time_s;
    // An empty or fractional field is refused here, beside it, before the planner is asked
    // (an empty one would otherwise fall back to the default unseen).
    const local = form.problems({ skip: auto.checked ? ['sampling_time_s'] : [] });
    if (local.length) {
      state.planValid = false;
      form.markRows(local);
      error.textContent = '';
      emit('plan', null);
      return null;
    }
    try {
      const answer = await postJson('/api/plan', values);
      form.clearInvalid();
      error.textContent = '';
      const suggested = suggestedTime(answer.plan);
      state.params = { ...values, ...(auto.checked ? { sampling_time_s: suggested } : {}) };
      state.plan = answer.plan;
      state.planValid = true;
      if (auto.checked && suggested !== undefined) form.set('sampling_time_s', round(suggested, 3));
      showPlan(answer.plan);
      emit('plan', answer.plan);
      return answer.plan;
    } catch (e) {
      state.planValid = false;
      // Beside the field it names; below the form only what belongs to no field.
      error.textContent = form.markError(e) ? '' : e.message;
      emit('plan', null);
      return null;
    }
  }

  function showPlan(plan) {
    const rate = form.value('sample_rate_hz');
    const h = hint('sample_rate_hz');
    if (h) {
      h.replaceChildren(`min ${fmt(plan.min_sample_rate_hz, 0)} (no jumps) · recommended ${fmt(plan.recommended_sample_rate_hz, 0)} · actual ${fmt(plan.actual_sample_rate_hz, 2)} `,
        useButton('sample_rate_hz', 'use', plan.recommended_sample_rate_hz));
      h.classList.toggle('warn', rate < plan.min_sample_rate_hz);
    }
    hint('buffer_size_samples')?.replaceChildren(`thesis bound ${fmt(plan.buffer_size_thesis)} · helixscan needs ${fmt(plan.buffer_size_needed)} `,
      useButton('buffer_size_samples', 'use', plan.buffer_size_needed));
    hint('callback_threshold_samples')?.replaceChildren(`≤ buffer size; a block every ${fmt(1000 * (plan.callback_interval_s ?? NaN), 0)} ms; the remainder is always flushed`);
    const suggested = state.measured.suggested_max_range_m;
    hint('max_range_m')?.replaceChildren(...(suggested !== undefined
      ? [`measured max ${fmt(state.measured.max_range_m, 2)} m → suggest ${fmt(suggested, 2)} `, useButton('max_range_m', 'use', round(suggested, 2))]
      : ['measure "Appr. max range" for a suggestion']));
    hint('min_range_m')?.replaceChildren('below max range');
    hint('vertical_range_deg')?.replaceChildren(`${fmt(plan.expected_tours, 1)} tours × ${fmt(plan.points_per_tour, 0)} points`);
    hint('sampling_time_s')?.replaceChildren(`appr. sampling time ${fmt(suggestedTime(plan), 1)} s` +
      (plan.swept_elevation_deg !== undefined ? ` · sweeps ${fmt(plan.swept_elevation_deg, 1)}° of elevation` : ''));
    hint('scanner_speed_deg_s')?.replaceChildren(state.measured.scanner_speed_deg_s !== undefined ? 'measured' : 'typical 350–620 °/s');
    hint('mirror_speed_deg_min')?.replaceChildren(state.measured.mirror_speed_deg_min !== undefined ? 'measured' : 'typical 90–100 °/min');
    warnings.replaceChildren(...(plan.warnings || []).map((w) => el('li', {}, w)));
  }

  auto.addEventListener('change', () => {
    const row = form.rows.get('sampling_time_s');
    if (row) row.input.readOnly = auto.checked;
    schedule();
  });
  form.rows.get('sampling_time_s').input.readOnly = true;

  on('measured', (m) => {
    if (m.scanner_speed_deg_s !== undefined) form.set('scanner_speed_deg_s', round(m.scanner_speed_deg_s, 1));
    if (m.mirror_speed_deg_min !== undefined) form.set('mirror_speed_deg_min', round(m.mirror_speed_deg_min, 2));
    schedule();
  });

  // START SAMPLING asks for a fresh plan first, so an edit still inside the debounce counts.
  state.validateParams = () => { clearTimeout(timer); return validate(); };
  await validate();
  return { form, validate, setAuto(v) { auto.checked = v; auto.dispatchEvent(new Event('change')); } };
}

/** Vertical range / (2 × mirror speed) (2.4.10): the planner's suggestion, whatever time is set. */
export function suggestedTime(plan) {
  return plan.sampling_time_for_range_s ?? plan.sampling_time_s;
}

function rank(key) {
  const i = ORDER.indexOf(key);
  return i < 0 ? ORDER.length : i;
}

function round(x, digits) {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}

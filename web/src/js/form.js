// Builds a form from one of the server's parameter tables (GET /api/params): one row per key with
// its unit, range and help, so the page never duplicates a parameter's definition.
import { el, fieldRow } from './dom.js';

/**
 * table: [{key, flag, unit, help, kind, default, min?, max?, choices?}], in the table's order.
 * Returns { rows: Map key→{input, hint, row}, values(), set(key, value), entry(key) }.
 */
export function buildForm(container, table, idPrefix, { captions = {}, onChange = () => {} } = {}) {
  const rows = new Map();
  for (const entry of table) {
    const id = `${idPrefix}-${entry.key}`;
    let input;
    if (entry.kind === 'boolean') {
      input = el('input', { id, type: 'checkbox', checked: Boolean(entry.default) });
    } else if (entry.kind === 'choice') {
      input = el('select', { id }, (entry.choices || []).map((c) => el('option', { value: c, selected: c === entry.default }, c)));
    } else if (entry.kind === 'text') {
      input = el('input', { id, type: 'text', value: entry.default ?? '' });
    } else {
      input = el('input', {
        id, type: 'number', value: entry.default, min: entry.min, max: entry.max,
        step: entry.kind === 'integer' ? 1 : 'any',
      });
    }
    input.dataset.key = entry.key;
    input.title = entry.help || '';
    input.addEventListener(entry.kind === 'boolean' || entry.kind === 'choice' ? 'change' : 'input', () => onChange(entry.key));
    const caption = captions[entry.key] || humanize(entry.key);
    const { row, hint } = fieldRow(caption, input, entry.unit && entry.kind !== 'boolean' ? entry.unit : '');
    hint.id = `${id}-hint`;
    container.append(row);
    rows.set(entry.key, { input, hint, row, entry });
  }

  function value(key) {
    const { input, entry } = rows.get(key);
    if (entry.kind === 'boolean') return input.checked;
    if (entry.kind === 'choice' || entry.kind === 'text') return input.value;
    if (input.value.trim() === '') return undefined;
    return entry.kind === 'integer' ? Number.parseInt(input.value, 10) : Number(input.value);
  }

  return {
    rows,
    values() {
      const out = {};
      for (const key of rows.keys()) {
        const v = value(key);
        if (v !== undefined && !(typeof v === 'number' && Number.isNaN(v))) out[key] = v;
      }
      return out;
    },
    value,
    set(key, v) {
      const row = rows.get(key);
      if (!row) return;
      if (row.entry.kind === 'boolean') row.input.checked = Boolean(v);
      else row.input.value = v;
    },
    /** Marks the row whose CLI flag or key is `where` invalid with `message`; clears the others. */
    markInvalid(where, message) {
      for (const { input, hint, entry } of rows.values()) {
        const hit = where && (where === `--${entry.flag}` || where === entry.key || where === entry.flag);
        input.classList.toggle('invalid', Boolean(hit));
        if (hit) { hint.textContent = message; hint.classList.add('bad'); } else hint.classList.remove('bad');
      }
    },
    clearInvalid() {
      for (const { input, hint } of rows.values()) { input.classList.remove('invalid'); hint.classList.remove('bad'); }
    },
  };
}

/** "sample_rate_hz" → "Sample rate" (the unit is shown in its own column). */
export function humanize(key) {
  const suffixes = ['_hz', '_samples', '_m', '_s', '_deg_s', '_deg_min', '_deg', '_mm', '_rad'];
  let name = key;
  for (const s of suffixes.sort((a, b) => b.length - a.length)) {
    if (name.endsWith(s)) { name = name.slice(0, -s.length); break; }
  }
  name = name.replace(/_/g, ' ');
  return name.charAt(0).toUpperCase() + name.slice(1);
}

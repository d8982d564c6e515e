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
    // Number, not parseInt: 1.5 samples goes to the server as 1.5 and is refused, not truncated.
    return Number(input.value);
  }

  /** What the page itself can tell is wrong before asking the server: [{key, message}]. */
  function problems({ skip = [] } = {}) {
    const out = [];
    for (const [key, { input, entry }] of rows) {
      if (skip.includes(key) || input.disabled || entry.kind === 'boolean' || entry.kind === 'choice' || entry.kind === 'text') continue;
      // A number input holding "1e" or "--" reports an empty value but a bad input.
      if (input.validity?.badInput) out.push({ key, message: 'not a number' });
      else if (input.value.trim() === '') out.push({ key, message: 'enter a value' });
      else if (!Number.isFinite(Number(input.value))) out.push({ key, message: 'not a number' });
      else if (entry.kind === 'integer' && !Number.isInteger(Number(input.value))) out.push({ key, message: `a whole number${entry.unit ? ' of ' + entry.unit : ''}, got ${input.value}` });
    }
    return out;
  }

  /** The row an API error belongs to: its CLI flag or key as `where`, or the key its message names. */
  function rowOf(where, key) {
    for (const [k, row] of rows) {
      const flag = row.entry.flag;
      if (where && (where === `--${flag}` || where === k || where === flag)) return k;
      if (key && key === k) return k;
    }
    return null;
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
    problems,
    rowOf,
    /**
     * Marks the rows of `marks` ([{key, message}]) invalid, the message beside each field, and
     * clears the others. Returns how many rows were marked.
     */
    markRows(marks) {
      const byKey = new Map(marks.map((m) => [m.key, m.message]));
      for (const [key, { input, hint }] of rows) {
        const message = byKey.get(key);
        input.classList.toggle('invalid', message !== undefined);
        input.setAttribute('aria-invalid', String(message !== undefined));
        if (message !== undefined) { hint.textContent = message; hint.classList.add('bad'); } else if (hint.classList.contains('bad')) {
          hint.textContent = '';
          hint.classList.remove('bad');
        }
      }
      return byKey.size;
    },
    /** Marks the row an API error belongs to (see rowOf); true when one was found. */
    markInvalid(where, message, key = '') {
      const hit = rowOf(where, key);
      this.markRows(hit ? [{ key: hit, message }] : []);
      return Boolean(hit);
    },
    /** Marks the row of ApiError `error` (or clears all); true when the error had a row here. */
    markError(error) {
      return this.markInvalid(error?.where, error?.message, error?.key);
    },
    clearInvalid() { this.markRows([]); },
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

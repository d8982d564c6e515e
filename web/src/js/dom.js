// Small DOM helpers shared by the panels: element creation, labelled fields, number formatting.

/** el('div', {class: 'x', onclick: f}, child, 'text') → HTMLElement */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on') && typeof value === 'function') node.addEventListener(key.slice(2), value);
    else if (key === 'dataset') Object.assign(node.dataset, value);
    else if (value === true) node.setAttribute(key, '');
    else node.setAttribute(key, String(value));
  }
  for (const child of children.flat()) {
    if (child === undefined || child === null || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

/** A <label> row: caption, control, unit, and a slot for a hint or validation message. */
export function fieldRow(caption, control, unit = '', hintId = undefined) {
  const hint = el('span', { class: 'hint', id: hintId });
  const row = el('div', { class: 'field' }, el('label', { for: control.id }, caption), control,
    el('span', { class: 'unit' }, unit), hint);
  return { row, hint };
}

export function numberInput(id, value, attrs = {}) {
  return el('input', { id, type: 'number', value, step: 'any', ...attrs });
}

export function button(id, text, onclick, attrs = {}) {
  return el('button', { id, type: 'button', onclick, ...attrs }, text);
}

/** A read-only "label: value" output. */
export function output(id, caption) {
  const value = el('output', { id }, '—');
  return { row: el('div', { class: 'result' }, el('span', {}, caption), value), value };
}

export function fmt(x, digits = 1) {
  if (x === undefined || x === null || Number.isNaN(x)) return '—';
  if (typeof x !== 'number') return String(x);
  if (Number.isInteger(x)) return x.toLocaleString('en-US');
  return x.toLocaleString('en-US', { maximumFractionDigits: digits, minimumFractionDigits: digits });
}

export function fmtTime(seconds) {
  if (seconds === undefined || seconds === null || !Number.isFinite(seconds)) return '—';
  const s = Math.max(0, Math.round(seconds));
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}

export function clear(node) {
  while (node.firstChild) node.removeChild(node.firstChild);
  return node;
}

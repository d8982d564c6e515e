// Before sampling (2.4.2–2.4.5): sensor temperature with a wait-until-warm indicator, mirror speed,
// scanner speed and approximate maximum range — each a button with its result.
import { postJson } from './api.js';
import { button, el, fmt } from './dom.js';
import { emit, on, say, state } from './state.js';

export function initMeasurePanel(panel) {
  const temp = el('output', { id: 'measure-temperature' }, '—');
  const warmth = el('span', { id: 'warm-indicator', class: 'hint' });
  const warmBar = el('progress', { id: 'warm-progress', max: 1, value: 0, hidden: true });
  const mirror = el('output', { id: 'measure-mirror-speed' }, '—');
  const scanner = el('output', { id: 'measure-scanner-speed' }, '—');
  const maxRange = el('output', { id: 'measure-max-range' }, '—');
  let waiting = null;

  const buttons = [
    button('measure-temperature-button', 'Sensor temp.', () => run(measureTemperature)),
    button('measure-wait-warm', 'Wait until warm', () => run(toggleWait)),
    button('measure-mirror-button', 'Mirror speed', () => run(() => measure('mirror-speed'))),
    button('measure-scanner-button', 'Scanner speed', () => run(() => measure('scanner-speed'))),
    button('measure-max-range-button', 'Appr. max range', () => run(() => measure('max-range'))),
  ];
  const [tempButton, waitButton, mirrorButton, scannerButton, rangeButton] = buttons;
  panel.append(
    el('div', { class: 'result' }, tempButton, el('span', {}, temp, ' °C ', warmth)),
    el('div', { class: 'row' }, waitButton, warmBar),
    el('div', { class: 'result' }, mirrorButton, el('span', {}, mirror, ' °/min')),
    el('div', { class: 'result' }, scannerButton, el('span', {}, scanner, ' °/s')),
    el('div', { class: 'result' }, rangeButton, el('span', {}, maxRange)));

  const setEnabled = (enabled) => { for (const b of buttons) b.disabled = !enabled; };
  setEnabled(false);
  on('device', (device) => setEnabled(Boolean(device) && !device.in_use));
  on('sampling', (running) => { setEnabled(!running && Boolean(state.device)); if (running && waiting) stopWaiting(); });
  on('device', () => { if (waiting) { stopWaiting(); warmBar.hidden = true; } });

  async function run(task) {
    try { await task(); } catch (error) { say(error.message, true); }
  }

  function showTemperature(r) {
    r.warm = r.warm ?? r.reached ?? false;  // docs/api.md: `warm`; the measure verb's wait says `reached`
    temp.textContent = fmt(r.temperature_c, 1);
    warmth.textContent = r.warm ? `warm (set point ${fmt(r.set_point_c, 1)} °C)` : `warming up towards ${fmt(r.set_point_c, 1)} °C — wait before sampling`;
    warmth.className = r.warm ? 'warm' : 'cold';
    state.measured.temperature_c = r.temperature_c;
    state.measured.warm = r.warm;
  }

  async function measureTemperature() {
    const r = await postJson('/api/measure/temperature', { params: state.params });
    showTemperature(r);
    emit('measured', state.measured);
    return r;
  }

  const stopWaiting = () => { clearInterval(waiting); waiting = null; waitButton.textContent = 'Wait until warm'; };

  // Polls the temperature every 2 s until the sensor reaches its set point (2.4.2: 10–15 min),
  // with the time left estimated from the rise so far. The virtual rig warms on the wall clock
  // while it stands open in real time; as fast as possible its clock runs only while sampling.
  async function toggleWait() {
    if (waiting) { stopWaiting(); warmBar.hidden = true; return; }
    const first = await measureTemperature();
    if (first.warm) { say('sensor is warm'); return; }
    if (state.device?.as_fast_as_possible) {
      say('as fast as possible the rig\'s clock runs only while sampling: the sensor cannot warm while waiting; open it in real time to wait', true);
      return;
    }
    const start = { t: performance.now(), c: first.temperature_c };
    warmBar.hidden = false;
    waitButton.textContent = 'Stop waiting';
    waiting = setInterval(async () => {
      try {
        const r = await measureTemperature();
        warmBar.value = Math.max(0, Math.min(1, (r.temperature_c - start.c) / Math.max(0.1, r.set_point_c - start.c)));
        const rise = (r.temperature_c - start.c) / ((performance.now() - start.t) / 1000);  // °C/s
        const left = rise > 0 ? (r.set_point_c - r.temperature_c) / rise : NaN;
        warmth.textContent += Number.isFinite(left) ? ` · about ${Math.ceil(left / 60)} min left` : '';
        if (r.warm) { stopWaiting(); say('sensor is warm: sampling may start'); }
      } catch (error) { stopWaiting(); say(error.message, true); }
    }, 2000);
  }

  async function measure(what) {
    say(`measuring ${what}…`);
    // The session's parameters go along: a virtual rig's motors follow the speeds set (docs/api.md).
    const r = await postJson(`/api/measure/${what}`, { params: state.params });
    if (what === 'mirror-speed') { mirror.textContent = fmt(r.mirror_speed_deg_min, 1); state.measured.mirror_speed_deg_min = r.mirror_speed_deg_min; }
    if (what === 'scanner-speed') { scanner.textContent = fmt(r.scanner_speed_deg_s, 1); state.measured.scanner_speed_deg_s = r.scanner_speed_deg_s; }
    if (what === 'max-range') {
      maxRange.textContent = `${fmt(r.max_range_m, 2)} m (suggested max-range filter ${fmt(r.suggested_max_range_m, 2)} m)`;
      state.measured.max_range_m = r.max_range_m;
      state.measured.suggested_max_range_m = r.suggested_max_range_m;
    }
    say(`${what} measured`);
    emit('measured', state.measured);
  }
}

// START SAMPLING / STOP with live progress over Server-Sent Events (samples, actual rate, buffer
// fill, dropped, jumps, tours, elapsed/remaining) and a live 3D preview of the tours as they arrive.
import { getBinary, getJson, postJson, subscribe } from './api.js';
import { button, el, fmt, fmtTime } from './dom.js';
import { fillColors } from './colors.js';
import { decodeTour } from './geometry.js';
import { emit, on, say, state } from './state.js';
import { Viewer3D } from './viewer3d.js';

const STATS = [
  ['received', 'samples received'], ['written', 'written'], ['actual_rate_hz', 'actual rate (samples/s)'],
  ['buffer_fill', 'buffer fill'], ['dropped', 'dropped'], ['gaps', 'gaps'], ['jumps', 'jumps'], ['tours', 'tours'],
  ['temperature_c', 'temperature (°C)'], ['elapsed_s', 'elapsed'], ['remaining_s', 'remaining'],
];

export function initSamplingPanel(panel) {
  const start = button('start-sampling', 'START SAMPLING', () => begin().catch(fail), { class: 'primary', disabled: true });
  const stop = button('stop-sampling', 'STOP', () => halt().catch(fail), { class: 'danger', disabled: true });
  const bar = el('progress', { id: 'sampling-progress', max: 1, value: 0 });
  const outputs = new Map();
  const grid = el('div', { class: 'stats' }, STATS.map(([key, label]) => {
    const out = el('output', { id: `stat-${key}` }, '—');
    outputs.set(key, out);
    return el('div', {}, el('span', {}, label), out);
  }));
  const summary = el('div', { id: 'sampling-summary', class: 'hint' });
  const previewBox = el('div', { id: 'preview-3d', class: 'canvas3d preview3d' });
  panel.append(el('div', { class: 'row' }, start, stop), bar, grid, summary,
    el('h3', {}, 'Live preview (tours as they arrive)'), previewBox);
  const preview = new Viewer3D(previewBox, { pointSize: 1.5 });
  let source = null;
  let framed = false;
  const shownTours = new Set();

  function fail(error) { say(error.message, true); }
  const canStart = () => Boolean(state.device) && state.planValid && !state.sampling;
  const refreshButtons = () => { start.disabled = !canStart(); stop.disabled = !state.sampling; };
  on('device', refreshButtons);
  on('plan', refreshButtons);

  function showStats(s) {
    for (const [key] of STATS) {
      const out = outputs.get(key);
      const v = s[key];
      if (key === 'buffer_fill') out.textContent = `${fmt(100 * (v || 0), 1)} %`;
      else if (key === 'elapsed_s' || key === 'remaining_s') out.textContent = fmtTime(v);
      else if (key === 'actual_rate_hz' || key === 'temperature_c') out.textContent = fmt(v, 1);
      else out.textContent = fmt(v);
    }
    const total = (s.elapsed_s || 0) + (s.remaining_s || 0);
    bar.value = s.finished ? 1 : total > 0 ? (s.elapsed_s || 0) / total : 0;
  }

  async function addTour(event) {
    if (shownTours.has(event.tour)) return;
    shownTours.add(event.tour);
    const tour = decodeTour(await getBinary(event.url));
    preview.addPoints(tour.xyz, fillColors('amplitude', tour.count, { amplitude: tour.amplitude }));
    if (!framed) { preview.frame(); framed = true; }
  }

  function listen() {
    source?.close();
    source = subscribe('/api/acquisition/events', ['stats', 'tour', 'finished', 'error'], (name, data) => {
      if (name === 'stats') { showStats(data.stats); emit('stats', data.stats); }
      else if (name === 'tour') addTour(data).catch(fail);
      else if (name === 'finished') finish(data).catch(fail);
      else if (name === 'error' && data) {
        say(`acquisition failed: ${data.error?.message}`, true);
        setSampling(false);
      }
    });
  }

  function setSampling(running) {
    state.sampling = running;
    refreshButtons();
    emit('sampling', running);
  }

  async function begin() {
    if (state.validateParams) await state.validateParams();
    if (!state.planValid) throw new Error('fix the parameters first');
    // The page said "wait before sampling": going on is the user's choice, asked for.
    if (state.measured.warm === false && !window.confirm(`The sensor is not warm yet (${fmt(state.measured.temperature_c, 1)} °C): its ranges drift until it is (2.4.2). Start sampling anyway?`)) {
      say('sampling not started: the sensor is still warming up');
      return;
    }
    preview.clear();
    shownTours.clear();
    emit('sampling-start');
    framed = false;
    summary.textContent = '';
    const started = await postJson('/api/acquisition', { params: state.params });
    state.recording = started.scan;
    say(`sampling into ${started.recording}`);
    setSampling(true);
    listen();
  }

  async function halt() {
    await postJson('/api/acquisition/stop');
    say('stopping: the rest of the buffer is being written');
  }

  async function finish(data) {
    const s = data.summary || {};
    showSummary(s);
    const last = await getJson('/api/acquisition');
    showStats({ ...last.stats, finished: true });
    setSampling(false);
    say(`recording ${data.scan} finished`);
    emit('recorded', { scan: data.scan, summary: s });
    source?.close();
    source = null;
    getJson('/api/acquisition/history').then((h) => emit('history', h)).catch(() => {});
  }

  function showSummary(s) {
    summary.textContent = `finished: received ${fmt(s.received)}, written ${fmt(s.written)}, dropped ${fmt(s.dropped)}, ` +
      `gaps ${fmt(s.gaps)}, jumps ${fmt(s.jumps)}, tours ${fmt(s.tours)}, actual ${fmt(s.actual_sample_rate_hz, 2)} samples/s → ${s.output || ''}`;
  }

  // A reloaded page re-attaches to an acquisition still running (the stream replays its tours)
  // or shows how the last one ended.
  getJson('/api/acquisition').then((a) => {
    if (!a.scan) return;  // nothing started since the server started
    state.recording = a.scan;
    if (a.running) {
      setSampling(true);
      listen();
      return;
    }
    showStats({ ...a.stats, finished: true });
    if (a.summary) showSummary(a.summary);
    getJson('/api/acquisition/history').then((h) => emit('history', h)).catch(() => {});
  }).catch(fail);
}

// Device panel: choose the virtual rig (a scene), a replay file from the data directory, or a
// hardware device when the server lists one; open it; show its status (2.4.1 "Open Comm. Port").
// The virtual rig's own options (seed, a cold start, a slow consumer: the `sim` table of
// GET /api/params) sit under it. A reloaded page shows the device the server has open.
import { deleteJson, getJson, postJson } from './api.js';
import { button, clear, el, fmt } from './dom.js';
import { buildForm } from './form.js';
import { emit, say, state } from './state.js';

// The options a person sets; the rest (threads, encoder tracking) keep their defaults.
const SIM_KEYS = ['seed', 'room_temperature_c', 'powered_s', 'consumer_rate_samples_s'];
const SIM_CAPTIONS = {
  seed: 'Seed', room_temperature_c: 'Room temperature', powered_s: 'Powered before (0 = cold start)',
  consumer_rate_samples_s: 'Slow consumer (0 = keeps up)',
};

/** "scans/ID/recording.hxs" → "ID" (the scan it belongs to), any other path as it is. */
export function replayLabel(path) {
  const m = /^scans\/([^/]+)\/recording\.hxs$/.exec(path);
  return m ? `scan ${m[1]}` : path;
}

export async function initDevicePanel(panel, simTable = []) {
  const select = el('select', { id: 'device-select', 'aria-label': 'device' });
  const fast = el('input', { id: 'device-fast', type: 'checkbox' });
  const status = el('div', { id: 'device-status', class: 'hint' }, 'no device open');
  const openButton = button('device-open', 'OPEN', () => open().catch(fail), { class: 'primary' });
  const closeButton = button('device-close', 'CLOSE', () => close().catch(fail), { disabled: true });
  const refreshButton = button('device-refresh', '↻', () => refresh().catch(fail), { title: 'refresh the list' });
  const simBox = el('div', { id: 'device-sim' });
  const simDetails = el('details', { id: 'device-sim-options' }, el('summary', {}, 'Virtual rig options'), simBox);
  const error = el('div', { id: 'device-error', class: 'invalid-msg', role: 'alert' });
  panel.append(
    el('div', { class: 'row' }, select, refreshButton),
    el('div', { class: 'row' }, el('label', {}, fast, ' as fast as possible (no real-time pacing; sim and replay only)')),
    simDetails,
    el('div', { class: 'row' }, openButton, closeButton),
    status, error);
  const simForm = buildForm(simBox, simTable.filter((e) => SIM_KEYS.includes(e.key)), 'sim', { captions: SIM_CAPTIONS });
  const isSim = () => select.value.startsWith('sim:');
  select.addEventListener('change', () => { simDetails.hidden = !isSim(); });

  function fail(e) {
    say(e.message, true);
    error.textContent = simForm.markError(e) ? '' : e.message;
  }

  async function refresh() {
    const list = await getJson('/api/devices');
    const previous = select.value;
    clear(select);
    const scenes = el('optgroup', { label: 'Virtual rig (simulator scene)' },
      (list.scenes || []).map((s) => el('option', { value: s.spec, title: s.description || '' }, `${s.name}${s.description ? ' — ' + s.description : ''}`)));
    const replays = el('optgroup', { label: 'Replay file (data directory)' },
      (list.replays || []).map((r) => el('option', { value: r.spec, title: r.path }, `${replayLabel(r.path)} (${r.format}, ${fmt(r.size_bytes)} B)`)));
    select.append(scenes);
    if ((list.replays || []).length) select.append(replays);
    if ((list.hardware || []).length) {
      select.append(el('optgroup', { label: 'Hardware' },
        list.hardware.map((h) => el('option', { value: h.spec }, h.name || h.spec))));
    }
    if (previous && [...select.options].some((o) => o.value === previous)) select.value = previous;
    simDetails.hidden = !isSim();
  }

  function show(device) {
    state.device = device.open ? device : null;
    closeButton.disabled = !device.open;
    if (!device.open) { status.textContent = 'no device open'; return; }
    const s = device.status || {};
    const sim = device.sim && device.sim.powered_s === 0 ? ' · cold start' : '';
    status.textContent = `open: ${device.name || device.spec}${device.as_fast_as_possible ? ' (as fast as possible)' : ''}${sim}` +
      (device.in_use ? ' · sampling' : ` · temperature ${fmt(s.temperature_c, 1)} °C · delivered ${fmt(s.delivered_samples)} · lost ${fmt(s.lost_samples)}`) +
      `${s.running ? ' · running' : ''}`;
  }

  async function open() {
    if (!select.value) throw new Error('choose a scene or a replay file first');
    error.textContent = '';
    const body = { spec: select.value, as_fast_as_possible: fast.checked };
    if (isSim()) {
      const problems = simForm.problems();
      if (simForm.markRows(problems)) throw new Error('fix the marked virtual rig options first');
      body.sim = simForm.values();
    }
    say(`opening ${select.value}…`);
    const device = await postJson('/api/device', body);
    simForm.clearInvalid();
    show(device);
    say(`device ${device.name || device.spec} open`);
    emit('device', device);
  }

  async function close() {
    await deleteJson('/api/device');
    show({ open: false });
    emit('device', null);
  }

  /** The page as the server has it: the open device, its options, selected. */
  function restore(device) {
    if (!device.open) return;
    if ([...select.options].some((o) => o.value === device.spec)) select.value = device.spec;
    fast.checked = Boolean(device.as_fast_as_possible);
    for (const [key, value] of Object.entries(device.sim || {})) simForm.set(key, value);
    simDetails.hidden = !isSim();
  }

  await refresh();
  const current = await getJson('/api/device');
  restore(current);
  show(current);
  if (current.open) emit('device', current);
  // Keep the status fresh (temperature, delivered samples) without hammering the server.
  setInterval(() => { if (state.device) getJson('/api/device').then(show).catch(() => {}); }, 3000);
  return { refresh };
}

// Device panel: choose the virtual rig (a scene), a replay file from the data directory, or a
// hardware device when the server lists one; open it; show its status (2.4.1 "Open Comm. Port").
import { deleteJson, getJson, postJson } from './api.js';
import { button, clear, el, fmt } from './dom.js';
import { emit, say, state } from './state.js';

export async function initDevicePanel(panel) {
  const select = el('select', { id: 'device-select', 'aria-label': 'device' });
  const fast = el('input', { id: 'device-fast', type: 'checkbox' });
  const status = el('div', { id: 'device-status', class: 'hint' }, 'no device open');
  const openButton = button('device-open', 'OPEN', () => open().catch(fail), { class: 'primary' });
  const closeButton = button('device-close', 'CLOSE', () => close().catch(fail), { disabled: true });
  const refreshButton = button('device-refresh', '↻', () => refresh().catch(fail), { title: 'refresh the list' });
  panel.append(
    el('div', { class: 'row' }, select, refreshButton),
    el('div', { class: 'row' }, el('label', {}, fast, ' as fast as possible (no real-time pacing; sim and replay only)')),
    el('div', { class: 'row' }, openButton, closeButton),
    status);

  function fail(error) { say(error.message, true); }

  async function refresh() {
    const list = await getJson('/api/devices');
    const previous = select.value;
    clear(select);
    const scenes = el('optgroup', { label: 'Virtual rig (simulator scene)' },
      (list.scenes || []).map((s) => el('option', { value: s.spec, title: s.description || '' }, `${s.name}${s.description ? ' — ' + s.description : ''}`)));
    const replays = el('optgroup', { label: 'Replay file (data directory)' },
      (list.replays || []).map((r) => el('option', { value: r.spec }, `${r.path} (${r.format}, ${fmt(r.size_bytes)} B)`)));
    select.append(scenes);
    if ((list.replays || []).length) select.append(replays);
    if ((list.hardware || []).length) {
      select.append(el('optgroup', { label: 'Hardware' },
        list.hardware.map((h) => el('option', { value: h.spec }, h.name || h.spec))));
    }
    if (previous && [...select.options].some((o) => o.value === previous)) select.value = previous;
  }

  function show(device) {
    state.device = device.open ? device : null;
    closeButton.disabled = !device.open;
    if (!device.open) { status.textContent = 'no device open'; return; }
    const s = device.status || {};
    status.textContent = `open: ${device.name || device.spec}${device.as_fast_as_possible ? ' (as fast as possible)' : ''}` +
      ` · temperature ${fmt(s.temperature_c)} °C · delivered ${fmt(s.delivered_samples)} · lost ${fmt(s.lost_samples)}` +
      `${s.running ? ' · running' : ''}`;
  }

  async function open() {
    if (!select.value) throw new Error('choose a scene or a replay file first');
    say(`opening ${select.value}…`);
    const device = await postJson('/api/device', { spec: select.value, as_fast_as_possible: fast.checked });
    show(device);
    say(`device ${device.name || device.spec} open`);
    emit('device', device);
  }

  async function close() {
    await deleteJson('/api/device');
    show({ open: false });
    emit('device', null);
  }

  await refresh();
  show(await getJson('/api/device'));
  // Keep the status fresh (temperature, delivered samples) without hammering the server.
  setInterval(() => { if (state.device) getJson('/api/device').then(show).catch(() => {}); }, 3000);
  return { refresh };
}

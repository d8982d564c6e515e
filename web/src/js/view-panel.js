// GET VIEW: the processed scan in three.js — points, mesh or both, coloured by amplitude, segment,
// noise or height; stepsize and the three constants re-mesh the kept grid without re-sampling.
import { getBinary, postJson } from './api.js';
import { button, el, fmt } from './dom.js';
import { fillColors } from './colors.js';
import { decodeMesh, decodePoints } from './geometry.js';
import { buildForm } from './form.js';
import { emit, on, say, state } from './state.js';
import { Viewer3D } from './viewer3d.js';

export function initViewPanel(panel, triangulateTable) {
  const getView = button('get-view', 'GET VIEW', () => load().catch(fail), { class: 'primary', disabled: true });
  const display = el('select', { id: 'view-display', 'aria-label': 'display' },
    ['points', 'mesh', 'both'].map((v) => el('option', { value: v, selected: v === 'both' }, v)));
  const color = el('select', { id: 'view-color', 'aria-label': 'colour by' },
    [['amplitude', 'amplitude (grayscale)'], ['segment', 'segment'], ['noise', 'noise (violet)'], ['height', 'height']].map(([v, t]) => el('option', { value: v }, t)));
  const variant = el('select', { id: 'view-variant', 'aria-label': 'mesh variant' },
    el('option', { value: '' }, 'mesh of the points'), el('option', { value: 'line_fit' }, 'mesh of the line-fitted points'));
  const reset = button('view-reset', 'reset camera', () => viewer.frame());
  const meshBox = el('div', { id: 'view-mesh-params' });
  const remesh = button('view-remesh', 'RE-MESH', () => remeshNow().catch(fail), { disabled: true });
  const info = el('div', { id: 'view-info', class: 'hint' });
  const perf = el('div', { id: 'view-perf', class: 'hint' });
  const box = el('div', { id: 'view-3d', class: 'canvas3d' });
  panel.append(
    el('div', { class: 'row' }, getView, el('label', {}, 'show ', display), el('label', {}, 'colour by ', color), variant, reset),
    box, info, perf,
    el('h3', {}, 'Re-mesh without re-sampling (stepsize, horconst, verconst, diaconst)'), meshBox,
    el('div', { class: 'row' }, remesh));
  const viewer = new Viewer3D(box);
  // What is drawn this frame and what it cost (a large cloud is decimated while orbiting).
  viewer.onFrame = (v) => {
    const c = v.counts();
    perf.textContent = `drawn: ${fmt(c.points)} points · ${fmt(c.triangles)} triangles · frame ${fmt(v.frameMs, 1)} ms${v.moving ? ' (moving: decimated)' : ''}`;
  };
  const meshForm = triangulateTable ? buildForm(meshBox, triangulateTable, 'view-tri', { onChange: schedule }) : null;
  let points = null;
  let mesh = null;
  let timer = null;
  let inFlight = null;  // one re-mesh at a time; a change made meanwhile re-meshes once more after it
  let again = false;

  function fail(error) { say(error.message, true); }

  function environmentIds() {
    return new Set((state.result?.report?.objects || []).filter((o) => o.environment).map((o) => o.id));
  }

  function draw() {
    viewer.clear();
    const mode = color.value;
    const env = environmentIds();
    if (points && display.value !== 'mesh') {
      viewer.addPoints(points.xyz, fillColors(mode, points.count, points, undefined, env));
    }
    if (mesh && display.value !== 'points') {
      viewer.addMesh(mesh.xyz, mesh.index, fillColors(mode, mesh.vertices, mesh, undefined, env));
    }
    info.textContent = `${fmt(points?.count ?? 0)} points · ${fmt(mesh?.vertices ?? 0)} mesh vertices · ` +
      `${fmt(mesh?.triangles ?? 0)} triangles (stepsize ${mesh?.stepsize ?? '—'}) · drag to orbit, wheel to zoom, right-drag to pan`;
    viewer.render();
    panel.dataset.drawn = String(Date.now());
  }

  async function loadMesh() {
    const scan = encodeURIComponent(state.result.scan);
    const query = variant.value ? `?variant=${variant.value}` : '';
    mesh = decodeMesh(await getBinary(`/api/scans/${scan}/mesh.bin${query}`));
    emit('mesh-shown', { scan: state.result.scan, variant: variant.value || 'points', mesh });
  }

  async function load() {
    if (!state.result) throw new Error('process a recording first');
    say('loading the view…');
    const scan = encodeURIComponent(state.result.scan);
    points = decodePoints(await getBinary(`/api/scans/${scan}/points.bin`));
    await loadMesh();
    draw();
    viewer.frame();
    remesh.disabled = !meshForm;
    say(`view of ${state.result.scan}: ${fmt(points.count)} points, ${fmt(mesh.triangles)} triangles`);
    emit('view', { points, mesh });
  }

  function schedule() {
    if (!points) return;
    clearTimeout(timer);
    timer = setTimeout(() => remeshNow().catch(fail), 400);
  }

  async function remeshNow() {
    clearTimeout(timer);
    if (inFlight) { again = true; return inFlight; }
    inFlight = remeshOnce().finally(() => { inFlight = null; });
    await inFlight;
    if (again) { again = false; await remeshNow(); }
  }

  async function remeshOnce() {
    if (!state.result || !meshForm) return;
    if (meshForm.markRows(meshForm.problems())) return;
    const scan = encodeURIComponent(state.result.scan);
    try {
      const answer = await postJson(`/api/scans/${scan}/mesh`, [{ stage: 'triangulate', ...meshForm.values() }]);
      if (state.result.report) state.result.report.mesh = answer.mesh;
    } catch (error) {
      meshForm.markError(error);
      throw error;
    }
    await loadMesh();
    draw();
    say(`re-meshed: stepsize ${mesh.stepsize}, ${fmt(mesh.triangles)} triangles`);
    emit('remeshed', mesh);
  }

  display.addEventListener('change', draw);
  color.addEventListener('change', draw);
  variant.addEventListener('change', () => { if (points) loadMesh().then(draw).catch(fail); });
  on('processed', (result) => {
    getView.disabled = false;
    variant.querySelector('option[value=line_fit]').disabled = !result.lineFit;
    if (!result.lineFit) variant.value = '';
    if (meshForm) for (const [key, value] of Object.entries(result.triangulate || {})) meshForm.set(key, value);
  });
  return { viewer, load };
}

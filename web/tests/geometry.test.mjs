// The page's binary decoders against blocks laid out by hand exactly as docs/api.md specifies,
// and the colour modes of GET VIEW. Plain node, no browser.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { fillColors, segmentColor, VIOLET } from '../src/js/colors.js';
import { decodeMesh, decodePoints, decodeTour, ranges } from '../src/js/geometry.js';

function block(magic, headerWords, bodies, headerBytes) {
  const size = bodies.reduce((end, [offset, bytes]) => Math.max(end, offset + bytes.byteLength), headerBytes);
  const buffer = new ArrayBuffer(size);
  new Uint8Array(buffer).set([...magic].map((c) => c.charCodeAt(0)), 0);
  const view = new DataView(buffer);
  headerWords.forEach((w, i) => view.setUint32(4 + 4 * i, w, true));
  for (const [offset, bytes] of bodies) new Uint8Array(buffer).set(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength), offset);
  return buffer;
}

test('HXPT points: every channel at its offset', () => {
  const xyz = new Float32Array([1, 2, 3, -4, 5, -6, 0.5, 0, 0]);
  const amplitude = new Uint8Array([10, 200, 255]);
  const noisy = new Uint8Array([0, 1, 0]);
  const segment = new Int32Array([2, -1, 0]);
  const cell = new Uint32Array([5, 6152 + 7, 2 * 6152]);
  // xyz at 64 (36 bytes) → amplitude 100, noisy 104 (4-aligned), segment 108, cell 120
  const buf = block('HXPT', [1, 3, 3, 6152, 1, 64, 100, 104, 108, 120],
    [[64, xyz], [100, amplitude], [104, noisy], [108, segment], [120, cell]], 64);
  const p = decodePoints(buf);
  assert.equal(p.count, 3);
  assert.equal(p.rows, 3);
  assert.equal(p.cols, 6152);
  assert.equal(p.helix, true);
  assert.deepEqual([...p.xyz], [...xyz]);
  assert.deepEqual([...p.amplitude], [10, 200, 255]);
  assert.deepEqual([...p.noisy], [0, 1, 0]);
  assert.deepEqual([...p.segment], [2, -1, 0]);
  assert.deepEqual([...p.cell].map((k) => Math.floor(k / p.cols)), [0, 1, 2]);
});

test('HXMS mesh and HXTR tour', () => {
  const xyz = new Float32Array([0, 0, 1, 1, 0, 1, 0, 1, 1]);
  const index = new Uint32Array([0, 1, 2]);
  const mesh = decodeMesh(block('HXMS', [1, 3, 1, 50, 64, 100, 104, 116],
    [[64, xyz], [100, new Uint8Array([1, 2, 3])], [104, new Int32Array([0, 0, 1])], [116, index]], 64));
  assert.equal(mesh.vertices, 3);
  assert.equal(mesh.triangles, 1);
  assert.equal(mesh.stepsize, 50);
  assert.deepEqual([...mesh.index], [0, 1, 2]);
  assert.deepEqual([...mesh.segment], [0, 0, 1]);
  const tour = decodeTour(block('HXTR', [1, 4, 1, 32, 44], [[32, new Float32Array([3, 4, 0])], [44, new Uint8Array([77])]], 32));
  assert.equal(tour.tour, 4);
  assert.equal(tour.count, 1);
  assert.deepEqual([...ranges(tour.xyz)], [5]);
  assert.equal(tour.amplitude[0], 77);
});

test('a block of another kind or version is refused', () => {
  const wrong = block('HXMS', [1, 0, 0, 1, 64, 64, 64, 64], [], 64);
  assert.throws(() => decodePoints(wrong), /expected a HXPT block/);
  const future = block('HXPT', [2, 0, 0, 0, 0, 64, 64, 64, 64, 64], [], 64);
  assert.throws(() => decodePoints(future), /version 2/);
});

test('colour modes: amplitude gray, noisy violet, environment gray, objects in colour', () => {
  const attrs = { amplitude: new Uint8Array([0, 255, 128]), noisy: new Uint8Array([0, 0, 1]), segment: new Int32Array([0, 1, 1]) };
  const gray = fillColors('amplitude', 3, attrs);
  assert.equal(gray[0], gray[1]);
  assert.ok(gray[3] > gray[0], 'brighter for a stronger return');
  assert.ok(Math.abs(gray[6] - gray[7]) < 1e-6, 'amplitude mode is gray even for noisy points');
  const noise = fillColors('noise', 3, attrs);
  assert.deepEqual([...noise.slice(6, 9)].map((c) => c.toFixed(2)), VIOLET.map((c) => c.toFixed(2)));
  const seg = fillColors('segment', 3, attrs, undefined, new Set([0]));
  assert.equal(seg[0], seg[1], 'environment gray');
  assert.deepEqual([...seg.slice(3, 6)].map((c) => c.toFixed(3)), segmentColor(1).map((c) => c.toFixed(3)));
  assert.notDeepEqual(segmentColor(1), segmentColor(2));
});

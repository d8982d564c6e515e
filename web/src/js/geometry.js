// Decoders for the binary geometry of docs/api.md (little-endian, 4-byte aligned offsets), so a
// 1 M-point scan arrives as typed arrays over one ArrayBuffer, without JSON.

function header(buffer, magic) {
  const view = new DataView(buffer);
  const got = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (got !== magic) throw new Error(`expected a ${magic} block, got "${got}"`);
  const version = view.getUint32(4, true);
  if (version !== 1) throw new Error(`${magic} version ${version} is not supported (expected 1)`);
  return (offset) => view.getUint32(offset, true);
}

/** HXTR: one tour of the live preview → { tour, count, xyz: Float32Array, amplitude: Uint8Array } */
export function decodeTour(buffer) {
  const u32 = header(buffer, 'HXTR');
  const count = u32(12);
  return {
    tour: u32(8), count,
    xyz: new Float32Array(buffer, u32(16), 3 * count),
    amplitude: new Uint8Array(buffer, u32(20), count),
  };
}

/** HXPT: every valid point of a processed scan. */
export function decodePoints(buffer) {
  const u32 = header(buffer, 'HXPT');
  const count = u32(8);
  return {
    count, rows: u32(12), cols: u32(16), helix: (u32(20) & 1) === 1,
    xyz: new Float32Array(buffer, u32(24), 3 * count),
    amplitude: new Uint8Array(buffer, u32(28), count),
    noisy: new Uint8Array(buffer, u32(32), count),
    segment: new Int32Array(buffer, u32(36), count),
    cell: new Uint32Array(buffer, u32(40), count),
  };
}

/** HXMS: the triangle mesh. */
export function decodeMesh(buffer) {
  const u32 = header(buffer, 'HXMS');
  const vertices = u32(8);
  const triangles = u32(12);
  return {
    vertices, triangles, stepsize: u32(16),
    xyz: new Float32Array(buffer, u32(20), 3 * vertices),
    amplitude: new Uint8Array(buffer, u32(24), vertices),
    segment: new Int32Array(buffer, u32(28), vertices),
    index: new Uint32Array(buffer, u32(32), 3 * triangles),
  };
}

/** Ranges |p| in metres of xyz triples (the range histogram). */
export function ranges(xyz) {
  const out = new Float32Array(xyz.length / 3);
  for (let i = 0; i < out.length; ++i) out[i] = Math.hypot(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  return out;
}

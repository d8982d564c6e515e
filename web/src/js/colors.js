// Per-point colours for the colour modes of GET VIEW: amplitude as grayscale, segment (one hue
// per object, environment gray), noise (noisy points violet, the rest gray) — SPEC §4 and §6 —
// and height (y, up) on a perceptually even ramp.

export const VIOLET = [0.56, 0.0, 1.0];
const ENV_GRAY = 0.62;

/** An object id → a well-spread hue (golden-angle steps), as RGB 0..1. */
export function segmentColor(id) {
  if (id < 0) return [0.35, 0.35, 0.35];
  const h = (id * 137.508) % 360;
  return hslToRgb(h / 360, 0.72, 0.52);
}

function hslToRgb(h, s, l) {
  const f = (n) => {
    const k = (n + h * 12) % 12;
    return l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0), f(8), f(4)];
}

// Viridis at five stops: dark blue (low) → green → yellow (high), even in lightness.
const RAMP = [[0.267, 0.005, 0.329], [0.231, 0.322, 0.545], [0.129, 0.569, 0.549], [0.369, 0.788, 0.384], [0.993, 0.906, 0.144]];

/** t in [0, 1] → RGB on the ramp. */
export function rampColor(t) {
  const x = Math.max(0, Math.min(1, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  const f = x - i;
  return [0, 1, 2].map((c) => RAMP[i][c] + f * (RAMP[i + 1][c] - RAMP[i][c]));
}

function heightRange(xyz, count) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < count; ++i) { const y = xyz[3 * i + 1]; if (y < lo) lo = y; if (y > hi) hi = y; }
  return [lo, hi > lo ? hi : lo + 1];
}

/**
 * Fills a Float32Array(count*3) of colours for `mode` ('amplitude' | 'segment' | 'noise' | 'height').
 * attrs: { amplitude: Uint8Array|Float32Array, noisy: Uint8Array, segment: Int32Array } indexed by
 * `index(i)` (identity for clouds; the vertex→cell map for meshes). `environment` is a Set of ids.
 */
export function fillColors(mode, count, attrs, index = (i) => i, environment = new Set()) {
  const out = new Float32Array(count * 3);
  const { amplitude, noisy, segment, xyz } = attrs;
  const [lo, hi] = mode === 'height' && xyz ? heightRange(xyz, count) : [0, 1];
  for (let i = 0; i < count; ++i) {
    const k = index(i);
    let c;
    if (mode === 'height' && xyz) c = rampColor((xyz[3 * i + 1] - lo) / (hi - lo));
    else if (noisy && noisy[k] && mode !== 'amplitude') c = VIOLET;
    else if (mode === 'segment' && segment) {
      const id = segment[k];
      c = environment.has(id) ? [ENV_GRAY, ENV_GRAY, ENV_GRAY] : segmentColor(id);
    } else if (mode === 'noise') c = [0.7, 0.7, 0.7];
    else {
      // Amplitude 0..255 is ≈ logarithmic in received power already: a linear gray ramp reads well.
      const g = amplitude ? 0.12 + 0.88 * Math.min(1, amplitude[k] / 255) : 0.8;
      c = [g, g, g];
    }
    out[3 * i] = c[0];
    out[3 * i + 1] = c[1];
    out[3 * i + 2] = c[2];
  }
  return out;
}

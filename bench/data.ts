/**
 * Seeded random inputs for the benchmark, generated once before anything is timed, in each
 * library's own layout so that no benchmark pays for a conversion.
 */

// The same seeded generator as the course's own exercise variants and tests.
export { mulberry32 } from "../src/math/random";

/**
 * n unit quaternions, uniform on the 3-sphere (Shoemake's method), stored w, x, y, z. Uniform
 * matters: half the pairs then have p·q < 0, so the short-way flip is as unpredictable for
 * the branch predictor as it is in real animation data, and angles cover (0, π/2] rather
 * than clustering where any one library's small-angle shortcut would kick in.
 */
export function randomUnitQuats(rand: () => number, n: number): Float64Array {
  const out = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const u1 = rand();
    const a = 2 * Math.PI * rand();
    const b = 2 * Math.PI * rand();
    const r1 = Math.sqrt(1 - u1);
    const r2 = Math.sqrt(u1);
    out[4 * i] = r1 * Math.sin(a);
    out[4 * i + 1] = r1 * Math.cos(a);
    out[4 * i + 2] = r2 * Math.sin(b);
    out[4 * i + 3] = r2 * Math.cos(b);
  }
  return out;
}

/** n numbers uniform in [lo, hi). */
export function randomUniform(rand: () => number, n: number, lo: number, hi: number): Float64Array {
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = lo + (hi - lo) * rand();
  return out;
}

/** The same quaternions as `wxyz`, reordered to x, y, z, w for three.js and gl-matrix. */
export function toXyzw(wxyz: Float64Array): Float64Array {
  const out = new Float64Array(wxyz.length);
  for (let j = 0; j < wxyz.length; j += 4) {
    out[j] = wxyz[j + 1]!;
    out[j + 1] = wxyz[j + 2]!;
    out[j + 2] = wxyz[j + 3]!;
    out[j + 3] = wxyz[j]!;
  }
  return out;
}

/**
 * Interpolation between two rotations: lerp, nlerp, slerp and fast slerp (lesson 7).
 *
 * Every function takes unit quaternions p, q (w first) and t in [0, 1], and an option
 * `shortest` (default true). With it, q is replaced by −q when p·q < 0, so the path turns
 * through the smaller angle. The slides say "take −p"; negating q gives the same
 * rotations along the way, and keeping p fixed means the path still starts at p exactly.
 * `{ shortest: false }` takes the long way, for the lesson that shows it.
 *
 * Antipodal inputs on the long way (q = −p, shortest: false): p and −p are one rotation,
 * and all half great circles from p to −p have the same length, so "the long way" is
 * not defined. slerp then returns p (cos πt + i sin πt), a full turn about p's own x axis;
 * nlerp and fastSlerp, whose chord passes through 0 there, return slerp's value wherever
 * that chord is too short to normalize, and ±p elsewhere. lerp returns the raw (1 − 2t) p.
 *
 * The batch kernels (…Flat) take Float64Arrays of quaternions stored w, x, y, z, and do
 * the same arithmetic without allocating per element: the sphere-path sampler and the
 * benchmark run through them.
 */
import type { Quat } from "./quat";
import { dot, neg, normalize, quat } from "./quat";

export interface InterpolationOptions {
  /** Negate q when p·q < 0, to go the short way. Default true. */
  readonly shortest?: boolean;
}

/** Blow's spline constants, as on the slide (Game Developer, March 2002). */
export const FAST_SLERP_ATTENUATION = 0.7878088;
export const FAST_SLERP_K = 0.5069269;

// Below sin²α = ε (α < 1.5e-8), 1 − cos²α has no significant digits left, and nlerp
// differs from slerp by O(α³) < 1e-23: the division by sin α is skipped.
const SLERP_MIN_SIN_SQ = Number.EPSILON;
// A lerp shorter than this is normalized only at a loss of all its digits (it arises only
// between antipodal quaternions on the long way); slerp's value is used instead.
const NLERP_MIN_NORM_SQ = 1e-24;

function farEnd(p: Quat, q: Quat, opts: InterpolationOptions | undefined): Quat {
  return opts?.shortest !== false && dot(p, q) < 0 ? neg(q) : q;
}

/** The raw (1 − t) p + t q, NOT normalized: its norm dips below 1 in the middle. */
export function lerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const r = farEnd(p, q, opts);
  const s = 1 - t;
  return quat(s * p.w + t * r.w, s * p.x + t * r.x, s * p.y + t * r.y, s * p.z + t * r.z);
}

/** lerp, then normalize: on the sphere, but faster in the middle than at the ends. */
export function nlerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const l = lerp(p, q, t, opts);
  if (dot(l, l) < NLERP_MIN_NORM_SQ) return slerp(p, q, t, opts);
  return normalize(l);
}

/**
 * slerp(p, q; t) = sin((1 − t)α)/sin α · p + sin(tα)/sin α · q, with α the angle between p
 * and q on the unit sphere. Never NaN for identical, nearly identical or antipodal inputs.
 */
export function slerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  ONE_P[0] = p.w;
  ONE_P[1] = p.x;
  ONE_P[2] = p.y;
  ONE_P[3] = p.z;
  ONE_Q[0] = q.w;
  ONE_Q[1] = q.x;
  ONE_Q[2] = q.y;
  ONE_Q[3] = q.z;
  slerpFlat(ONE_OUT, ONE_P, ONE_Q, t, opts);
  return quat(ONE_OUT[0]!, ONE_OUT[1]!, ONE_OUT[2]!, ONE_OUT[3]!);
}

// The value API runs the batch kernel on one element, so that the two cannot disagree and
// slerp allocates only the Quat it returns. JavaScript runs one call at a time, and nothing
// holds on to these.
const ONE_P = new Float64Array(4);
const ONE_Q = new Float64Array(4);
const ONE_OUT = new Float64Array(4);

/**
 * Blow's correction of t, as the slide intends it: t' = 2k t³ − 3k t² + (1 + k) t with
 * k = 0.5069269 (1 − 0.7878088 cos α)², evaluated by Horner's rule as t((2k t − 3k) t + 1 + k).
 * The slide's last line, t = t*(b*t + c) + d, drops one factor of t: it computes
 * 2k t² − 3k t + 1 + k, which is 1 + k at t = 0 instead of 0 (see the errata).
 * t' fixes 0, ½ and 1, and runs slower than t in the middle, where nlerp runs fast.
 */
export function fastSlerpT(t: number, cosAlpha: number): number {
  const f0 = 1 - FAST_SLERP_ATTENUATION * cosAlpha;
  const k = FAST_SLERP_K * f0 * f0;
  return t * ((2 * k * t - 3 * k) * t + 1 + k);
}

/** The slide's version of the last line, kept only to show what it does (lesson 7). */
export function fastSlerpTAsOnSlide(t: number, cosAlpha: number): number {
  let f = 1 - FAST_SLERP_ATTENUATION * cosAlpha;
  let k = FAST_SLERP_K;
  f *= f;
  k *= f;
  const b = 2 * k;
  const c = -3 * k;
  const d = 1 + k;
  return t * (b * t + c) + d;
}

/**
 * Fast slerp: nlerp with Blow's corrected t. cos α is taken after the short-way flip, so
 * the correction is the one for the arc actually travelled.
 */
export function fastSlerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const r = farEnd(p, q, opts);
  const tc = fastSlerpT(t, dot(p, r));
  return nlerp(p, r, tc, { shortest: false });
}

/** The long way, d < 0 (only with shortest: false, so not worth the boxing cost above). */
function slerpLongInto(
  out: Float64Array,
  o: number,
  pw: number,
  px: number,
  py: number,
  pz: number,
  qw: number,
  qx: number,
  qy: number,
  qz: number,
  d: number,
  t: number,
): void {
  // Near α = π, 1 − d² and the two large, nearly opposite terms of the textbook formula
  // cancel, so the arc is built instead from p and the unit part u of q perpendicular to p:
  // p cos(tα) + u sin(tα). Where q has no such part (q = −p), u = p·i = (−x, w, z, −y), a
  // full turn about p's own x.
  let uw = qw - d * pw;
  let ux = qx - d * px;
  let uy = qy - d * py;
  let uz = qz - d * pz;
  let un = Math.sqrt(uw * uw + ux * ux + uy * uy + uz * uz);
  const alpha = Math.atan2(un, d);
  // 1e-12: below it the perpendicular part of q is rounding noise, not a direction.
  if (!(un > 1e-12)) {
    uw = -px;
    ux = pw;
    uy = pz;
    uz = -py;
    un = Math.sqrt(uw * uw + ux * ux + uy * uy + uz * uz);
  }
  const c = Math.cos(t * alpha);
  const sn = Math.sin(t * alpha) / un;
  const w = c * pw + sn * uw;
  const x = c * px + sn * ux;
  const y = c * py + sn * uy;
  const z = c * pz + sn * uz;
  // u is perpendicular to p only to rounding/|u|: renormalize so the path stays on the sphere.
  const inv = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
  out[o] = w * inv;
  out[o + 1] = x * inv;
  out[o + 2] = y * inv;
  out[o + 3] = z * inv;
}

/** t for each of n elements: one array entry per quaternion, or one number for all. */
export type TArray = Float64Array | number;

function countOf(out: Float64Array, p: Float64Array, q: Float64Array, t: TArray): number {
  const n = out.length >> 2;
  if (p.length < 4 * n || q.length < 4 * n || (typeof t !== "number" && t.length < n)) {
    throw new RangeError("batch interpolation: p, q (4 numbers each) and t must cover every output");
  }
  return n;
}

/** Batch slerp: out[i] = slerp(p[i], q[i], t[i]) for every quaternion slot of `out`. */
export function slerpFlat(
  out: Float64Array,
  p: Float64Array,
  q: Float64Array,
  t: TArray,
  opts?: InterpolationOptions,
): Float64Array {
  // The one slerp implementation (the value API runs it too). It is written out in the
  // loop rather than called per element because V8 did not inline such a call, and every
  // double passed to a call that is not inlined is boxed on the heap: that made the kernel
  // 3× slower. Every input of an element is read before its output is written, so `out`
  // may alias p or q.
  const n = countOf(out, p, q, t);
  const shortest = opts?.shortest !== false;
  const scalar = typeof t === "number";
  for (let i = 0, j = 0; i < n; i++, j += 4) {
    const t0 = scalar ? t : t[i]!;
    const pw = p[j]!;
    const px = p[j + 1]!;
    const py = p[j + 2]!;
    const pz = p[j + 3]!;
    let qw = q[j]!;
    let qx = q[j + 1]!;
    let qy = q[j + 2]!;
    let qz = q[j + 3]!;
    let d = pw * qw + px * qx + py * qy + pz * qz;
    if (shortest && d < 0) {
      d = -d;
      qw = -qw;
      qx = -qx;
      qy = -qy;
      qz = -qz;
    }
    if (d >= 0) {
      const sinSq = 1 - d * d;
      if (sinSq > SLERP_MIN_SIN_SQ) {
        // acos and sin rather than atan2(√(1 − d²), d): the same angle from the same d, at
        // two thirds of the cost, and sin α taken of α itself keeps t = 0 and 1 exact.
        const alpha = Math.acos(d);
        const inv = 1 / Math.sin(alpha);
        const a = Math.sin((1 - t0) * alpha) * inv;
        const b = Math.sin(t0 * alpha) * inv;
        out[j] = a * pw + b * qw;
        out[j + 1] = a * px + b * qx;
        out[j + 2] = a * py + b * qy;
        out[j + 3] = a * pz + b * qz;
        continue;
      }
      // α < 1.5e-8: nlerp, exact to O(α³).
      const s = 1 - t0;
      const w = s * pw + t0 * qw;
      const x = s * px + t0 * qx;
      const y = s * py + t0 * qy;
      const z = s * pz + t0 * qz;
      const inv = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
      out[j] = w * inv;
      out[j + 1] = x * inv;
      out[j + 2] = y * inv;
      out[j + 3] = z * inv;
      continue;
    }
    slerpLongInto(out, j, pw, px, py, pz, qw, qx, qy, qz, d, t0);
  }
  return out;
}

/** Batch lerp, raw (1 − t) p + t q. */
export function lerpFlat(
  out: Float64Array,
  p: Float64Array,
  q: Float64Array,
  t: TArray,
  opts?: InterpolationOptions,
): Float64Array {
  return chordFlat(out, p, q, t, opts, false, false);
}

/** Batch nlerp. */
export function nlerpFlat(
  out: Float64Array,
  p: Float64Array,
  q: Float64Array,
  t: TArray,
  opts?: InterpolationOptions,
): Float64Array {
  return chordFlat(out, p, q, t, opts, true, false);
}

/** Batch fast slerp. */
export function fastSlerpFlat(
  out: Float64Array,
  p: Float64Array,
  q: Float64Array,
  t: TArray,
  opts?: InterpolationOptions,
): Float64Array {
  return chordFlat(out, p, q, t, opts, true, true);
}

/** lerp, nlerp and fast slerp share one loop: they differ only in t and the final scaling. */
function chordFlat(
  out: Float64Array,
  p: Float64Array,
  q: Float64Array,
  t: TArray,
  opts: InterpolationOptions | undefined,
  normalizeResult: boolean,
  correctT: boolean,
): Float64Array {
  const n = countOf(out, p, q, t);
  const shortest = opts?.shortest !== false;
  const scalar = typeof t === "number";
  for (let i = 0, j = 0; i < n; i++, j += 4) {
    const pw = p[j]!;
    const px = p[j + 1]!;
    const py = p[j + 2]!;
    const pz = p[j + 3]!;
    let qw = q[j]!;
    let qx = q[j + 1]!;
    let qy = q[j + 2]!;
    let qz = q[j + 3]!;
    let d = pw * qw + px * qx + py * qy + pz * qz;
    if (shortest && d < 0) {
      d = -d;
      qw = -qw;
      qx = -qx;
      qy = -qy;
      qz = -qz;
    }
    const t0 = scalar ? t : t[i]!;
    let tt = t0;
    if (correctT) {
      const f0 = 1 - FAST_SLERP_ATTENUATION * d;
      const k = FAST_SLERP_K * f0 * f0;
      tt = t0 * ((2 * k * t0 - 3 * k) * t0 + 1 + k);
    }
    const s = 1 - tt;
    const w = s * pw + tt * qw;
    const x = s * px + tt * qx;
    const y = s * py + tt * qy;
    const z = s * pz + tt * qz;
    if (!normalizeResult) {
      out[j] = w;
      out[j + 1] = x;
      out[j + 2] = y;
      out[j + 3] = z;
      continue;
    }
    const nn = w * w + x * x + y * y + z * z;
    if (nn < NLERP_MIN_NORM_SQ) {
      // Antipodal on the long way, at the chord's midpoint: see the module comment.
      // (|lerp| that small needs q ≈ −p, so d ≈ −1 here.)
      slerpLongInto(out, j, pw, px, py, pz, qw, qx, qy, qz, d, tt);
      continue;
    }
    const inv = 1 / Math.sqrt(nn);
    out[j] = w * inv;
    out[j + 1] = x * inv;
    out[j + 2] = y * inv;
    out[j + 3] = z * inv;
  }
  return out;
}

/**
 * The float32 panel's plot and words without the DOM: a log–log plot of the error against α
 * (the sweep of src/math/float32-slerp), failures (NaN) as bars in a band above it, and the
 * sentences that say what the sweep shows, measured from it.
 */
import type { SweepFindings, SweepPoint } from "../../math/float32-slerp";
import { FLOAT32_GUARD_ALPHA, FLOAT32_NLERP_BELOW } from "../../math/float32-slerp";
import { DEG_PER_RAD, MINUS, showDegrees } from "../kit/format";

export const F32_BOX = { width: 480, height: 250, left: 56, right: 14, top: 40, bottom: 42 } as const;
export const F32_PLOT_LEFT = F32_BOX.left;
export const F32_PLOT_RIGHT = F32_BOX.width - F32_BOX.right;
export const F32_PLOT_TOP = F32_BOX.top;
export const F32_PLOT_BOTTOM = F32_BOX.height - F32_BOX.bottom;
/** The band of failures above the plot: a bar's height is the share of pairs that gave NaN. */
export const FAIL_BAND = { top: 6, bottom: 30 } as const;

/** α from 10⁻⁸ to 10⁻¹ rad, left to right. */
export const X_MIN_EXP = -8;
export const X_MAX_EXP = -1;
/** Error from 10⁻⁷° (below float32's floor, ~10⁻⁵°) to 1°. */
export const Y_MIN_EXP = -7;
export const Y_MAX_EXP = 0;

/**
 * Below this α a float32 p·q can no longer be told from 1: 1 − cos α is under one float32 step
 * below 1 (2⁻²⁴), α < √(2·2⁻²⁴) ≈ 3.5e-4 rad.
 */
export const COS_ROUNDS_TO_ONE = Math.sqrt(2 * 2 ** -24);

export function xOfAlpha(alpha: number): number {
  const e = Math.log10(alpha);
  const c = Math.min(1, Math.max(0, (e - X_MIN_EXP) / (X_MAX_EXP - X_MIN_EXP)));
  return F32_PLOT_LEFT + c * (F32_PLOT_RIGHT - F32_PLOT_LEFT);
}

/** y of an error in degrees; 0 and anything below 10⁻⁷ sit on the floor. */
export function yOfError(deg: number): number {
  const e = deg > 0 ? Math.log10(deg) : -Infinity;
  const c = Math.min(1, Math.max(0, (e - Y_MIN_EXP) / (Y_MAX_EXP - Y_MIN_EXP)));
  return F32_PLOT_BOTTOM - c * (F32_PLOT_BOTTOM - F32_PLOT_TOP);
}

const r1 = (n: number): string => (Math.round(n * 10) / 10).toString();

export type F32Series = "plainDeg" | "guardedDeg" | "alphaErrorDeg";

/** The polyline of one series, broken where a point has no finite value (all its pairs failed). */
export function f32Path(points: readonly SweepPoint[], key: F32Series): string {
  let d = "";
  let pen = false;
  for (const p of points) {
    const v = p[key];
    if (!Number.isFinite(v)) {
      pen = false;
      continue;
    }
    d += `${pen ? "L" : "M"}${r1(xOfAlpha(p.alpha))} ${r1(yOfError(v))}`;
    pen = true;
  }
  return d;
}

export interface FailBar {
  readonly x: number;
  readonly y: number;
  readonly height: number;
  readonly share: number;
}

/** A bar per α at which the textbook formula failed for some pairs. */
export function failBars(points: readonly SweepPoint[]): FailBar[] {
  return points
    .filter((p) => p.plainFailures > 0)
    .map((p) => {
      const share = p.plainFailures / p.samples;
      const height = share * (FAIL_BAND.bottom - FAIL_BAND.top);
      return { x: xOfAlpha(p.alpha), y: FAIL_BAND.bottom - height, height, share };
    });
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  "0": "⁰",
  "1": "¹",
  "2": "²",
  "3": "³",
  "4": "⁴",
  "5": "⁵",
  "6": "⁶",
  "7": "⁷",
  "8": "⁸",
  "9": "⁹",
  "-": "⁻",
};

export function superscript(n: number): string {
  // Digits and a minus only: one code unit each.
  return String(n).replace(/[-0-9]/g, (c) => SUPERSCRIPT[c] ?? c);
}

/** 2.05 × 10⁻⁵, with 3 significant digits (the scale is logarithmic). */
export function showSci(v: number, digits = 3): string {
  if (v === 0) return "0";
  if (!Number.isFinite(v)) return "no number";
  const e = Math.floor(Math.log10(Math.abs(v)));
  let m = v / 10 ** e;
  let exp = e;
  if (Number(m.toFixed(digits - 1)) >= 10) {
    m /= 10;
    exp += 1;
  }
  const mant = m.toFixed(digits - 1).replace("-", MINUS);
  if (exp === 0) return mant;
  return `${mant} × 10${superscript(exp)}`;
}

/** Decade labels of an axis: 10⁻⁸ … 10⁻¹. */
export function decadeLabel(exp: number): string {
  return exp === 0 ? "1" : `10${superscript(exp)}`;
}

export interface F32Words {
  readonly method: string;
  readonly plain: string;
  readonly guard: string;
}

/** What the sweep shows, in words, with the measured numbers. */
export function f32Words(f: SweepFindings): F32Words {
  const method =
    "The slide's formula run in float32, rounded after every operation (acos, sin, each product, quotient and sum), " +
    "for random pairs p, q an angle α apart on the sphere, from 10⁻¹ down to 10⁻⁸ rad. " +
    "Error: the rotation between its result and float64 slerp, in degrees.";
  const plain =
    Number.isNaN(f.firstFailureAlpha) || f.firstFailureAlpha <= 0
      ? `The textbook formula never failed here; its worst error is ${showSci(f.plainWorstDeg)}°.`
      : `Where it gives a number, its error stays at float32's floor (at most ${showSci(f.plainWorstDeg)}°), ` +
        `although its own angle acos(p·q) is off by a factor of up to ${showSci(f.alphaRelWorst + 1, 2)} ` +
        `for tiny α: the ratios sin(tα)/sin α hide a wrong small angle. ` +
        `The instability is a cliff: from α = ${showSci(f.firstFailureAlpha, 2)} rad down, where cos α rounds to 1 ` +
        `(1 − cos α is less than one float32 step, 2⁻²⁴, for α < ${showSci(COS_ROUNDS_TO_ONE, 2)}), ` +
        `it divides 0 by 0 and returns NaN ` +
        `for ${Math.round(f.failureShareBelow * 100)}% of the pairs.`;
  const guard =
    `Guarded: where 1 − cos α < 2⁻¹⁴ = ${showSci(FLOAT32_NLERP_BELOW)} (α < ${showSci(FLOAT32_GUARD_ALPHA)} rad, ` +
    `a ${showDegrees(2 * FLOAT32_GUARD_ALPHA * DEG_PER_RAD, 2)} turn) it uses nlerp, whose own error there, ` +
    `α³/(18√3) = ${showSci(FLOAT32_GUARD_ALPHA ** 3 / (18 * Math.sqrt(3)), 2)} rad, is already below float32's ` +
    `2⁻²⁴ ≈ 6 × 10⁻⁸, while 1 − cos α has only 10 of its 24 bits left. ` +
    (f.guardedFailures === 0
      ? `It never fails: worst error ${showSci(f.guardedWorstDeg)}° over the whole range.`
      : `It failed ${f.guardedFailures} times.`);
  return { method, plain, guard };
}

/**
 * The analysis plots of <slerp-sphere> without the DOM: scales, ticks, paths, marker shapes,
 * number formats and the sentences that say what each plot shows, measured from the series
 * (src/math/interp-series) rather than written in advance. plots.ts draws them.
 */
import type { ApproxMethod, Extremum, HemisphereMax, Method, Series } from "../../math/interp-series";
import type { MarkerShape } from "./palette";
import { METHOD_LABELS } from "./palette";
import { DEG_PER_RAD, showDegrees, showNumber } from "../kit/format";

/** One plot's box in SVG units; text sizes are in the same units. */
export const BOX = { width: 320, height: 200, left: 46, right: 10, top: 14, bottom: 38 } as const;
export const PLOT_LEFT = BOX.left;
export const PLOT_RIGHT = BOX.width - BOX.right;
export const PLOT_TOP = BOX.top;
export const PLOT_BOTTOM = BOX.height - BOX.bottom;

export interface Scale {
  readonly lo: number;
  readonly hi: number;
  readonly ticks: readonly number[];
}

/** x of t ∈ [0, 1]. */
export function xOfT(t: number): number {
  return PLOT_LEFT + t * (PLOT_RIGHT - PLOT_LEFT);
}

/** y of a value on a scale, clamped to the plot so that nothing is drawn outside its box. */
export function yOf(v: number, s: Scale): number {
  const c = Math.min(1, Math.max(0, (v - s.lo) / (s.hi - s.lo)));
  return PLOT_BOTTOM - c * (PLOT_BOTTOM - PLOT_TOP);
}

/** A tick step of 1, 2 or 5 × 10ⁿ giving about `count` intervals over [0, span]. */
export function niceStep(span: number, count: number): number {
  const raw = span / count;
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

/**
 * A scale from the last tick at or below lo to the first at or above hi; a flat or empty
 * range (p = q: nothing moves, nothing errs) gets a unit range so that the plot still has an
 * axis.
 */
export function niceScale(lo: number, hi: number, count = 4): Scale {
  if (!(hi > lo) || !Number.isFinite(hi)) return niceScale(lo, lo + 1, count);
  const step = niceStep(hi - lo, count);
  // 1e-9: a bound that is a tick up to rounding (0.3 / 0.1 = 2.9999999999999996) is that tick.
  const first = Math.floor(lo / step + 1e-9);
  const last = Math.ceil(hi / step - 1e-9);
  const ticks: number[] = [];
  for (let k = first; k <= last; k++) ticks.push(Number((k * step).toPrecision(12)));
  return { lo: ticks[0]!, hi: ticks.at(-1)!, ticks };
}

/** t ticks: quarters. */
export const T_TICKS: readonly number[] = [0, 0.25, 0.5, 0.75, 1];

const r1 = (n: number): string => (Math.round(n * 10) / 10).toString();

/** The polyline through (t_i, ys_i), broken where a value is not finite. */
export function seriesPath(ts: ArrayLike<number>, ys: ArrayLike<number>, s: Scale): string {
  let d = "";
  let pen = false;
  for (let i = 0; i < ts.length; i++) {
    const y = ys[i]!;
    if (!Number.isFinite(y)) {
      pen = false;
      continue;
    }
    d += `${pen ? "L" : "M"}${r1(xOfT(ts[i]!))} ${r1(yOf(y, s))}`;
    pen = true;
  }
  return d;
}

/** A marker of `shape` centred at (x, y), about 2s across. */
export function markerPath(shape: MarkerShape, x: number, y: number, s: number): string {
  const n = (v: number): string => r1(v);
  switch (shape) {
    case "circle":
      return `M${n(x - s)} ${n(y)}a${n(s)} ${n(s)} 0 1 0 ${n(2 * s)} 0a${n(s)} ${n(s)} 0 1 0 ${n(-2 * s)} 0Z`;
    case "square":
      return `M${n(x - 0.85 * s)} ${n(y - 0.85 * s)}h${n(1.7 * s)}v${n(1.7 * s)}h${n(-1.7 * s)}Z`;
    case "triangle":
      return `M${n(x)} ${n(y - 1.1 * s)}L${n(x + s)} ${n(y + 0.75 * s)}L${n(x - s)} ${n(y + 0.75 * s)}Z`;
    case "diamond":
      return `M${n(x)} ${n(y - 1.15 * s)}L${n(x + s)} ${n(y)}L${n(x)} ${n(y + 1.15 * s)}L${n(x - s)} ${n(y)}Z`;
  }
}

/* ------------------------------------------------------------------ numbers */

/** A tick label: as few decimals as the step needs (0.25 needs two, 0.5 one). */
export function tickLabel(v: number, step: number): string {
  let decimals = 0;
  while (decimals < 8 && Math.abs(Math.round(step * 10 ** decimals) - step * 10 ** decimals) > 1e-6)
    decimals++;
  return showNumber(v, decimals);
}

/** The value of samples ys (at t_i = i/n) at t, linearly between samples. */
export function sampleAt(ys: ArrayLike<number>, t: number): number {
  const n = ys.length - 1;
  const x = Math.min(n, Math.max(0, t * n));
  const i = Math.min(n - 1, Math.floor(x));
  const a = ys[i]!;
  const b = ys[i + 1]!;
  return a + (b - a) * (x - i);
}

function finiteRange(ys: ArrayLike<number>): { min: number; max: number } {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < ys.length; i++) {
    const y = ys[i]!;
    if (!Number.isFinite(y)) continue;
    if (y < min) min = y;
    if (y > max) max = y;
  }
  return { min, max };
}

/* ------------------------------------------------------------------ scales of the three plots */

/** Speeds in degrees of rotation per unit t. */
export function speedDeg(series: Series, m: Method): Float64Array {
  return series.speed[m].map((v) => v * DEG_PER_RAD);
}

/**
 * The speeds' own range, padded, rather than from 0: nlerp's bulge over slerp is 17% at a 90°
 * turn, which a scale from 0 would flatten. The padding is at least 1% of the top speed, so
 * that for nearby p, q (all four turning at the same rate to 10⁻⁶) rounding is not blown up
 * into a bulge.
 */
export function speedScale(series: Series): Scale {
  let lo = Infinity;
  let hi = 0;
  for (const m of ["nlerp", "slerp", "fast"] as const) {
    const r = finiteRange(speedDeg(series, m));
    lo = Math.min(lo, r.min);
    hi = Math.max(hi, r.max);
  }
  if (!Number.isFinite(lo)) return niceScale(0, 1);
  const pad = Math.max(0.1 * (hi - lo), 0.01 * hi);
  return niceScale(Math.max(0, lo - pad), hi + pad);
}

/** |lerp|, from the tenth at or below its minimum (at most 0.9, so a small dip still shows) up to 1. */
export function normScale(series: Series): Scale {
  const lo = Math.min(0.9, Math.max(0, Math.floor(series.normMin.value * 10 + 1e-9) / 10));
  return niceScale(lo, 1, 4);
}

export function errorScale(series: Series): Scale {
  return niceScale(0, Math.max(series.maxErrorDeg.nlerp.value, series.maxErrorDeg.fast.value));
}

/* ------------------------------------------------------------------ what they show */

export interface Summaries {
  readonly speed: string;
  readonly norm: string;
  readonly error: string;
}

/** The largest error, as printed on the plot: "max 8.1491° at t = 0.2386". */
export function maxLabel(e: Extremum): string {
  return `max ${showDegrees(e.value)} at t = ${showNumber(e.t)}`;
}

/** Below this (degrees of rotation per unit t, or of error) nothing visibly moves or errs. */
const STILL = 1e-9;

function rangeWords(ys: Float64Array): string {
  const { min, max } = finiteRange(ys);
  return max - min < 5e-5 ? `a constant ${showDegrees(max)}` : `${showDegrees(min)} to ${showDegrees(max)}`;
}

export function speedSummary(series: Series): string {
  const slerp = speedDeg(series, "slerp");
  if (finiteRange(slerp).max < STILL) return "Turn rate: p and q are the same rotation, so nothing turns.";
  const nl = finiteRange(speedDeg(series, "nlerp"));
  const fast = finiteRange(speedDeg(series, "fast"));
  return (
    `Turn rate, degrees of rotation per unit of t: slerp ${rangeWords(slerp)} (twice the ${showDegrees(
      series.alpha * DEG_PER_RAD,
    )} between p and q on the sphere); ` +
    `nlerp and lerp (the same rotations) ${showDegrees(nl.min)} to ${showDegrees(nl.max)}, fastest in the middle; ` +
    `fast slerp ${showDegrees(fast.min)} to ${showDegrees(fast.max)}.`
  );
}

export function normSummary(series: Series): string {
  return (
    `Length of lerp: |lerp(t)| = √(1 − 2t(1 − t)(1 − cos α)) dips from 1 to ${showNumber(
      series.normMin.value,
    )} = cos(α/2) at t = ${showNumber(series.normMin.t, 2)}` +
    (series.normMin.value < 1 - 1e-9
      ? ": inside the sphere, lerp's points are not rotation quaternions until normalized."
      : ": p and q are the same rotation.")
  );
}

export function errorSummary(series: Series, worst?: Readonly<Record<ApproxMethod, HemisphereMax>>): string {
  const nl = series.maxErrorDeg.nlerp;
  const fs = series.maxErrorDeg.fast;
  let s =
    nl.value < STILL
      ? "Angle error against slerp: none, nlerp and fast slerp follow slerp exactly here."
      : `Angle error against slerp, degrees of rotation: nlerp's largest is ${showDegrees(nl.value)} at t = ${showNumber(
          nl.t,
        )}, fast slerp's ${showDegrees(fs.value)} at t = ${showNumber(fs.t)}` +
        (fs.value > STILL ? `, ${showNumber(nl.value / fs.value, 1)} times smaller.` : ".");
  if (worst) {
    s += ` Over all pairs the short way, the worst are ${showDegrees(worst.nlerp.deg)} and ${showDegrees(
      worst.fast.deg,
    )}, at a ${showNumber(2 * worst.nlerp.alpha * DEG_PER_RAD, 0)}° turn.`;
  }
  return s;
}

export function summaries(series: Series, worst?: Readonly<Record<ApproxMethod, HemisphereMax>>): Summaries {
  return { speed: speedSummary(series), norm: normSummary(series), error: errorSummary(series, worst) };
}

/** The legend's words for each curve of the speed plot: lerp draws under nlerp's curve. */
export const SPEED_LABELS: Readonly<Record<"nlerp" | "slerp" | "fast", string>> = {
  slerp: METHOD_LABELS.slerp,
  nlerp: `${METHOD_LABELS.nlerp} = ${METHOD_LABELS.lerp}`,
  fast: METHOD_LABELS.fast,
};

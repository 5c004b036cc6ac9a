/**
 * The float32 plot of <shortest-arc>, without the DOM: two panels (near parallel, θ → 0;
 * near antiparallel, θ → 180°), each with the angle from its end on a log scale across and
 * the error of each method on a log scale up, failures (NaN, ∞) in a band above. Pure
 * geometry and words: scales, paths, ticks, the current pair's marks, and the summary that
 * says what the series show, measured from them rather than written in advance.
 */
import type { End, Method, SweepPoint } from "./float32";
import { SWEEP_FROM_DEG, SWEEP_TO_DEG } from "./float32";
import type { ShortestArcState } from "./readout";
import { RAD_PER_DEG } from "../kit/format";
import { showSci, superscript } from "./readout";

/** One panel's box in SVG units. */
export const PANEL = { width: 330, height: 236, left: 48, right: 14, top: 30, bottom: 40 } as const;
/** The error axis: 10⁻⁹ (below float32's ε ≈ 6 × 10⁻⁸) to 10 (a q stretching by 11). */
export const ERROR_MIN_EXP = -9;
export const ERROR_MAX_EXP = 1;
/** Where failures (no finite q) are drawn: a band above the plot area. */
export const FAIL_Y = PANEL.top - 14;

const plotRight = PANEL.width - PANEL.right;
const plotBottom = PANEL.height - PANEL.bottom;
const X_MIN_EXP = Math.log10(SWEEP_FROM_DEG);
const X_MAX_EXP = Math.log10(SWEEP_TO_DEG);

/** The x of an angle from the end (degrees), clamped to the panel; `clamped` says it was outside. */
export function xOf(fromEndDeg: number): { x: number; clamped: boolean } {
  const e = fromEndDeg > 0 ? Math.log10(fromEndDeg) : -Infinity;
  const t = (e - X_MIN_EXP) / (X_MAX_EXP - X_MIN_EXP);
  const c = Math.min(1, Math.max(0, t));
  return { x: PANEL.left + c * (plotRight - PANEL.left), clamped: c !== t };
}

/** The y of an error: the fail band for no answer, the floor for 0 and below 10⁻⁹, the top above 10. */
export function yOf(error: number): { y: number; fail: boolean; clamped: boolean } {
  if (!Number.isFinite(error)) return { y: FAIL_Y, fail: true, clamped: false };
  const e = error > 0 ? Math.log10(error) : -Infinity;
  const t = (e - ERROR_MIN_EXP) / (ERROR_MAX_EXP - ERROR_MIN_EXP);
  const c = Math.min(1, Math.max(0, t));
  return { y: plotBottom - c * (plotBottom - PANEL.top), fail: false, clamped: c !== t };
}

const r1 = (n: number): string => (Math.round(n * 10) / 10).toString();

/** The series as an SVG path, broken where the method fails (those points go in the band). */
export function seriesPath(points: readonly SweepPoint[], method: Method): string {
  let d = "";
  let pen = false;
  for (const p of points) {
    const { y, fail } = yOf(p[method]);
    if (fail) {
      pen = false;
      continue;
    }
    d += `${pen ? "L" : "M"}${r1(xOf(p.fromEndDeg).x)} ${r1(y)}`;
    pen = true;
  }
  return d;
}

/** Each point of a series: where to put its marker, and whether it is a failure. */
export function seriesMarks(
  points: readonly SweepPoint[],
  method: Method,
): { x: number; y: number; fail: boolean }[] {
  return points.map((p) => {
    const { y, fail } = yOf(p[method]);
    return { x: xOf(p.fromEndDeg).x, y, fail };
  });
}

export interface Tick {
  readonly at: number;
  readonly label: string;
}

function powerLabel(exp: number): string {
  if (exp === 0) return "1";
  if (exp === 1) return "10";
  return exp >= -2 ? String(10 ** exp) : `10${superscript(exp)}`;
}

/** A gridline at every decade of degrees, labelled every other one, and 90° at the end. */
export function xTicks(): Tick[] {
  const ticks: Tick[] = [];
  for (let e = Math.ceil(X_MIN_EXP); e <= Math.floor(X_MAX_EXP); e++) {
    ticks.push({ at: xOf(10 ** e).x, label: (e - Math.ceil(X_MIN_EXP)) % 2 === 0 ? powerLabel(e) : "" });
  }
  ticks.push({ at: xOf(SWEEP_TO_DEG).x, label: "90" });
  return ticks;
}

/** A gridline at every decade of error, labelled every other one. */
export function yTicks(): Tick[] {
  const ticks: Tick[] = [];
  for (let e = ERROR_MIN_EXP; e <= ERROR_MAX_EXP; e++) {
    ticks.push({ at: yOf(10 ** e).y, label: (e - ERROR_MIN_EXP) % 2 === 0 ? powerLabel(e) : "" });
  }
  return ticks;
}

export interface PairMark {
  /** The panel the current pair belongs in: near parallel up to 90°, near antiparallel beyond. */
  readonly end: End;
  /** Its angle from that end, degrees. */
  readonly fromEndDeg: number;
  readonly x: number;
  /** The pair is nearer its end than the plot reaches (or exactly at it): drawn at the edge. */
  readonly clampedX: boolean;
  readonly arccos: { y: number; fail: boolean; clamped: boolean };
  readonly melax: { y: number; fail: boolean; clamped: boolean };
}

export function pairMark(s: ShortestArcState): PairMark {
  const deg = s.theta / RAD_PER_DEG;
  const end: End = deg <= 90 ? "parallel" : "antiparallel";
  const fromEndDeg = end === "parallel" ? deg : 180 - deg;
  const { x, clamped } = xOf(fromEndDeg);
  return {
    end,
    fromEndDeg,
    x,
    clampedX: clamped,
    arccos: yOf(s.arccos32.error),
    melax: yOf(s.melax32.error),
  };
}

/* -------------------------------------------------------------- what it shows */

/** An angle in degrees with two significant digits: the scale is logarithmic. */
export function showDegShort(deg: number): string {
  if (deg >= 10) return `${Math.round(deg)}°`;
  if (deg >= 0.01) return `${Number(deg.toPrecision(2))}°`;
  return `${showSci(deg)}°`;
}

/** The least-squares slope of log error against log angle, over the finite points in [from, to] degrees. */
export function logSlope(points: readonly SweepPoint[], method: Method, from: number, to: number): number {
  const xs: number[] = [];
  const ys: number[] = [];
  for (const p of points) {
    if (p.fromEndDeg < from || p.fromEndDeg > to || !(p[method] > 0) || !Number.isFinite(p[method])) continue;
    xs.push(Math.log10(p.fromEndDeg));
    ys.push(Math.log10(p[method]));
  }
  const n = xs.length;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0;
  let sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += ((xs[i] ?? 0) - mx) * ((ys[i] ?? 0) - my);
    sxx += ((xs[i] ?? 0) - mx) ** 2;
  }
  return sxy / sxx;
}

/**
 * Where the slopes near antiparallel are fitted: above the 0.017° where Melax's trick stops
 * answering at all, and below the few degrees where the errors are still float32's floor.
 */
export const SLOPE_FROM_DEG = 0.03;
export const SLOPE_TO_DEG = 1;

export interface Findings {
  /** Near parallel: the largest error of Melax's trick (finite at every angle). */
  readonly melaxMaxNearParallel: number;
  readonly melaxFailsNearParallel: number;
  /** Near parallel, below 10°: at how many of how many angles the trick is the more accurate. */
  readonly melaxWins: number;
  readonly anglesBelow10: number;
  /** The arccos way's worst error near parallel, and where. */
  readonly arccosPeak: number;
  readonly arccosPeakDeg: number;
  /** The arccos way's worst error over Melax's at the same angle, near parallel. */
  readonly worstRatio: number;
  /** The largest angle at which most pairs' â·b̂ rounded to 1 (the arccos way gave the identity). */
  readonly identityBelowDeg: number;
  /** Below 0.01°, the arccos way's worst pair: â·b̂ rounded to the float32 just below 1. */
  readonly arccosWorstTiny: number;
  /** Near antiparallel, the log–log slopes of the two errors between SLOPE_FROM_DEG and SLOPE_TO_DEG. */
  readonly arccosSlope: number;
  readonly melaxSlope: number;
  /** The largest angle from 180° at which most pairs made the trick fail (s = 0 or NaN). */
  readonly melaxFailsBelowDeg: number;
  /** The arccos way's worst error near antiparallel (it never fails there: the check is enough). */
  readonly arccosWorstNearAnti: number;
  readonly arccosFailsNearAnti: number;
}

export function findings(parallel: readonly SweepPoint[], antiparallel: readonly SweepPoint[]): Findings {
  const below10 = parallel.filter((p) => p.fromEndDeg < 10);
  let peak = parallel[0];
  let worstRatio = 0;
  for (const p of parallel) {
    if (!peak || p.arccos > peak.arccos) peak = p;
    if (p.melax > 0) worstRatio = Math.max(worstRatio, p.arccos / p.melax);
  }
  const majority = (n: number, p: SweepPoint): boolean => n > p.pairs / 2;
  const maxAngle = (points: readonly SweepPoint[]): number =>
    points.reduce((m, p) => Math.max(m, p.fromEndDeg), 0);
  return {
    melaxMaxNearParallel: Math.max(...parallel.map((p) => p.melax)),
    melaxFailsNearParallel: parallel.reduce((n, p) => n + p.melaxFailed, 0),
    melaxWins: below10.filter((p) => p.melax < p.arccos).length,
    anglesBelow10: below10.length,
    arccosPeak: peak?.arccos ?? NaN,
    arccosPeakDeg: peak?.fromEndDeg ?? NaN,
    worstRatio,
    identityBelowDeg: maxAngle(parallel.filter((p) => majority(p.arccosIdentity, p))),
    arccosWorstTiny: Math.max(...parallel.filter((p) => p.fromEndDeg < 0.01).map((p) => p.arccosWorst)),
    arccosSlope: logSlope(antiparallel, "arccos", SLOPE_FROM_DEG, SLOPE_TO_DEG),
    melaxSlope: logSlope(antiparallel, "melax", SLOPE_FROM_DEG, SLOPE_TO_DEG),
    melaxFailsBelowDeg: maxAngle(antiparallel.filter((p) => majority(p.melaxFailed, p))),
    arccosWorstNearAnti: Math.max(...antiparallel.map((p) => p.arccos)),
    arccosFailsNearAnti: antiparallel.reduce((n, p) => n + p.arccosFailed, 0),
  };
}

function round1(n: number): string {
  return (Math.round(n * 10) / 10).toFixed(1).replace("-", "\u2212");
}

/** The two paragraphs under the plot, with the numbers measured from its series. */
export function summary(f: Findings): { parallel: string; antiparallel: string } {
  return {
    parallel:
      `Near parallel, Melax's trick stays within ${showSci(f.melaxMaxNearParallel)} at every angle: ` +
      `float32's own rounding. The arccos way is worse at ${f.melaxWins === f.anglesBelow10 ? "all" : `${f.melaxWins} of the`} ${f.anglesBelow10} angles below 10°, ` +
      `by a factor of up to ${showSci(f.worstRatio, 1)}, with its worst error ${showSci(f.arccosPeak)} at θ ≈ ${showDegShort(f.arccosPeakDeg)}: ` +
      `acos near 1 magnifies the rounding of â·b̂. Below θ ≈ ${showDegShort(f.identityBelowDeg)}, float32 rounds â·b̂ to exactly 1, ` +
      `acos gives 0, and the arccos way returns the identity, wrong by the whole angle; for a few pairs it rounds to the float32 just below 1 ` +
      `instead, and acos turns that into ${showSci(f.arccosWorstTiny)} rad however small the angle.`,
    antiparallel:
      `Near antiparallel, both lose digits. The arccos way's error grows about tenfold for every tenfold step towards 180° ` +
      `(slope ${round1(f.arccosSlope)} on the log–log plot; at worst ${showSci(f.arccosWorstNearAnti)}): ` +
      `acos near −1 magnifies the rounding of â·b̂, and closest to 180° the rounding in the short cross product tilts the axis off perpendicular to â. ` +
      `Melax's error grows about a hundredfold ` +
      `(slope ${round1(f.melaxSlope)}): 1 + â·b̂ cancels, so s loses its digits and q stops being a unit quaternion. ` +
      `Within ${showDegShort(f.melaxFailsBelowDeg)} of 180°, 1 + â·b̂ rounds to 0 in float32 for most pairs: s = 0, r/s is infinite, ` +
      `and the trick fails, while |r| is still not 0, so the collinearity check on |r| does not catch it. ` +
      `A float32 program should test s (or 1 + â·b̂) too, or do what the course's fromTo does: the angle from atan2 and the axis made perpendicular to â.`,
  };
}

/** The rows of the table that stands in for the plot: one per decade of the angle, and 90°. */
export function tableRows(points: readonly SweepPoint[]): SweepPoint[] {
  const rows: SweepPoint[] = [];
  const targets: number[] = [];
  for (let e = Math.ceil(X_MIN_EXP); e <= Math.floor(X_MAX_EXP); e++) targets.push(10 ** e);
  targets.push(SWEEP_TO_DEG);
  for (const t of targets) {
    let best: SweepPoint | undefined;
    for (const p of points) {
      if (!best || Math.abs(Math.log10(p.fromEndDeg / t)) < Math.abs(Math.log10(best.fromEndDeg / t)))
        best = p;
    }
    if (best && !rows.includes(best)) rows.push(best);
  }
  return rows;
}

export function showError(e: number): string {
  return Number.isFinite(e) ? showSci(e) : "fails (∞ or NaN)";
}

/**
 * The two shortest-arc formulas of lesson 5 as a float32 program would run them: the arccos
 * way, (cos θ/2, sin θ/2 · r̂) with θ = arccos(â·b̂), and Melax's trick (s/2, r/s) with
 * s = √(2(1 + â·b̂)). Every operation (each product, sum, difference, quotient, square root,
 * acos, sin and cos) is rounded to float32 with Math.fround as it happens, not once at the
 * end: rounding at the end would keep float64's 53 bits through the cancellation in
 * 1 ± â·b̂, which is exactly the loss these formulas differ in.
 *
 * A product, sum, quotient or square root of two float32 values, computed in float64 and
 * rounded once, is what float32 hardware gives (53 ≥ 2·24 + 2, so the double rounding is
 * harmless); acos, sin and cos rounded from float64 are a correctly rounded float32 libm.
 *
 * The error of a result is measured in float64 with src/math: how far the practical formula
 * q â q* puts â from b̂, |q₃₂ â q₃₂* − b̂|, for the float32 inputs. It counts both ways a q can
 * be wrong: a wrong direction (for small errors, the angle in radians) and a wrong length
 * (a q with |q|² = 1 + η stretches by 1 + η). Pure: no DOM.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, isFiniteQuat, quat, rotate, rotateByConjugate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { mulberry32 } from "../../math/random";
import { RAD_PER_DEG } from "../kit/format";

const f = Math.fround;

export type Method = "arccos" | "melax";

/** The vector as a float32 program stores it. */
export function toFloat32(v: Vec3): Vec3 {
  return V.vec3(f(v.x), f(v.y), f(v.z));
}

function dot32(a: Vec3, b: Vec3): number {
  return f(f(f(a.x * b.x) + f(a.y * b.y)) + f(a.z * b.z));
}

function cross32(a: Vec3, b: Vec3): Vec3 {
  return V.vec3(
    f(f(a.y * b.z) - f(a.z * b.y)),
    f(f(a.z * b.x) - f(a.x * b.z)),
    f(f(a.x * b.y) - f(a.y * b.x)),
  );
}

function length32(a: Vec3): number {
  return f(Math.sqrt(dot32(a, a)));
}

/** a / |a|, divided component by component as the formula writes it; 0/0 is NaN, as in C. */
function normalize32(a: Vec3): Vec3 {
  const n = length32(a);
  return V.vec3(f(a.x / n), f(a.y / n), f(a.z / n));
}

/**
 * src/math's perpendicular(â) in float32: the axis perpendicular to â nearest +Y, or nearest
 * +X when |â_y| ≥ 0.9, so that both programs choose the same half-turn.
 */
function perpendicular32(n: Vec3): Vec3 {
  const ref = Math.abs(n.y) < 0.9 ? V.Y_AXIS : V.X_AXIS;
  const k = dot32(ref, n);
  return normalize32(V.vec3(f(ref.x - f(n.x * k)), f(ref.y - f(n.y * k)), f(ref.z - f(n.z * k))));
}

export type Branch = "formula" | "parallel" | "antiparallel";

export interface Float32Result {
  readonly method: Method;
  /** Every component a float32 value, or NaN or ±∞ where the formula broke down. */
  readonly q: Quat;
  /** The collinearity check's verdict: "formula" when the formula itself ran. */
  readonly branch: Branch;
  /** â·b̂ in float32. */
  readonly d: number;
  /** |r| in float32 (for the arccos way, r = a × b; for Melax, r = â × b̂). */
  readonly rLength: number;
  /** The arccos way's θ = acos(d), radians; NaN for Melax. */
  readonly theta: number;
  /** Melax's s = √(2(1 + d)); NaN for the arccos way. */
  readonly s: number;
}

export interface Float32Options {
  /**
   * The collinearity check of the implementation advice: when |r| rounds to exactly 0 there
   * is no axis to normalize, and the parallel (identity) or antiparallel (a half-turn about
   * the perpendicular src/math chooses) answer is returned instead. On by default; off shows
   * what the bare formula does.
   */
  readonly check?: boolean;
}

function collinear(method: Method, ah: Vec3, d: number, rLength: number): Float32Result {
  const u = perpendicular32(ah);
  const q = d > 0 ? quat(1, 0, 0, 0) : quat(0, u.x, u.y, u.z);
  return { method, q, branch: d > 0 ? "parallel" : "antiparallel", d, rLength, theta: NaN, s: NaN };
}

/**
 * θ = arccos(â·b̂), r̂ = (a × b)/|a × b|, q = (cos θ/2, sin θ/2 · r̂), in float32 (lesson 5,
 * with the arccos-normalize-axis erratum applied). The dot product is clamped to [−1, 1]:
 * rounding can push it an ulp past 1, and acos of that is NaN, a failure any careful
 * program avoids; what is left is the precision that acos itself loses near ±1.
 */
export function arccosWay32(a: Vec3, b: Vec3, { check = true }: Float32Options = {}): Float32Result {
  const a32 = toFloat32(a);
  const b32 = toFloat32(b);
  const ah = normalize32(a32);
  const bh = normalize32(b32);
  const d = dot32(ah, bh);
  const r = cross32(a32, b32);
  const rLength = length32(r);
  if (check && rLength === 0) return collinear("arccos", ah, d, rLength);
  const theta = f(Math.acos(Math.min(1, Math.max(-1, d))));
  const half = f(theta / 2);
  const c = f(Math.cos(half));
  const sn = f(Math.sin(half));
  const q = quat(c, f(sn * f(r.x / rLength)), f(sn * f(r.y / rLength)), f(sn * f(r.z / rLength)));
  return { method: "arccos", q, branch: "formula", d, rLength, theta, s: NaN };
}

/**
 * Melax's trick (Game Programming Gems 1), with the melax-scalar-part erratum applied:
 * r = â × b̂, s = √(2(1 + â·b̂)), q = (s/2, r/s), in float32. No trigonometry, one square root,
 * and its weak point is s itself: near antiparallel 1 + â·b̂ cancels, and once it rounds to 0
 * (or below), s is 0 (or NaN) and r/s is infinite although |r| is not 0, so the collinearity
 * check on |r| does not catch it.
 */
export function melax32(a: Vec3, b: Vec3, { check = true }: Float32Options = {}): Float32Result {
  const ah = normalize32(toFloat32(a));
  const bh = normalize32(toFloat32(b));
  const d = dot32(ah, bh);
  const r = cross32(ah, bh);
  const rLength = length32(r);
  if (check && rLength === 0) return collinear("melax", ah, d, rLength);
  const s = f(Math.sqrt(f(2 * f(1 + d))));
  const q = quat(f(s / 2), f(r.x / s), f(r.y / s), f(r.z / s));
  return { method: "melax", q, branch: "formula", d, rLength, theta: NaN, s };
}

/**
 * |q â q* − b̂| in float64, for the float32 inputs' own directions (so that rounding the
 * inputs is not counted against the formula); Infinity when q is not finite: no answer.
 */
export function errorOf(q: Quat, a: Vec3, b: Vec3): number {
  if (!isFiniteQuat(q)) return Infinity;
  const ah = V.normalize(toFloat32(a));
  const bh = V.normalize(toFloat32(b));
  return V.length(V.sub(rotateByConjugate(q, ah), bh));
}

/* ------------------------------------------------------------- the plot's series */

export type End = "parallel" | "antiparallel";

export interface SweepPoint {
  /** The angle from the end, degrees: θ near parallel, 180° − θ near antiparallel (the median of the pairs'). */
  readonly fromEndDeg: number;
  /** The median error of each method over the pairs; Infinity when most of them failed. */
  readonly arccos: number;
  readonly melax: number;
  /** How many of the pairs each method failed on (NaN or ∞). */
  readonly arccosFailed: number;
  readonly melaxFailed: number;
  /** How many pairs the arccos way turned by exactly 0: float32 rounded â·b̂ to 1. */
  readonly arccosIdentity: number;
  /** The worst error of each method over the pairs (Infinity when any failed). */
  readonly arccosWorst: number;
  readonly melaxWorst: number;
  readonly pairs: number;
}

export interface SweepOptions {
  /** The smallest angle from the end, degrees. */
  readonly fromDeg?: number;
  /** The largest, degrees. */
  readonly toDeg?: number;
  readonly perDecade?: number;
  /** How many pairs, in directions drawn from a fixed seed, each point is the median of. */
  readonly pairs?: number;
  readonly seed?: number;
}

/** The plot's range: below 10⁻⁵° the float32 inputs themselves move the angle by a third. */
export const SWEEP_FROM_DEG = 1e-5;
export const SWEEP_TO_DEG = 90;

function randomUnit(rand: () => number): Vec3 {
  for (;;) {
    const v = V.vec3(2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1);
    const l = V.lengthSq(v);
    if (l > 0.01 && l < 1) return V.normalize(v);
  }
}

function median(values: readonly number[]): number {
  const s = [...values].sort((x, y) => x - y);
  const n = s.length;
  if (n === 0) return NaN;
  return n % 2 === 1 ? (s[(n - 1) / 2] ?? NaN) : ((s[n / 2 - 1] ?? NaN) + (s[n / 2] ?? NaN)) / 2;
}

/**
 * Pairs (a, b) at log-spaced angles from one end, in random directions (a fixed seed, so the
 * same plot every time): generic directions, because along the coordinate axes the cross
 * and dot products round less than they do for real data.
 */
export function sweep(end: End, options: SweepOptions = {}): SweepPoint[] {
  const from = options.fromDeg ?? SWEEP_FROM_DEG;
  const to = options.toDeg ?? SWEEP_TO_DEG;
  const perDecade = options.perDecade ?? 8;
  const pairs = options.pairs ?? 15;
  const rand = mulberry32(options.seed ?? 5);
  const directions = Array.from({ length: pairs }, () => {
    const a = randomUnit(rand);
    const axis = V.normalize(V.cross(a, randomUnit(rand)));
    return { a, axis };
  });
  // Whole fractions of a decade from `from`, so that the decades themselves are points (the
  // table reads them), and `to` last.
  const angles: number[] = [];
  for (let k = 0; from * 10 ** (k / perDecade) < to * (1 - 1e-9); k++)
    angles.push(from * 10 ** (k / perDecade));
  angles.push(to);
  const points: SweepPoint[] = [];
  for (const x of angles) {
    const theta = end === "parallel" ? x * RAD_PER_DEG : Math.PI - x * RAD_PER_DEG;
    const errors: Record<Method, number[]> = { arccos: [], melax: [] };
    const actual: number[] = [];
    let identity = 0;
    for (const { a, axis } of directions) {
      const b = rotate(fromAxisAngle(axis, theta), a);
      const angle = V.angleBetween(toFloat32(a), toFloat32(b)) / RAD_PER_DEG;
      actual.push(end === "parallel" ? angle : 180 - angle);
      const arccos = arccosWay32(a, b);
      if (arccos.theta === 0) identity++;
      errors.arccos.push(errorOf(arccos.q, a, b));
      errors.melax.push(errorOf(melax32(a, b).q, a, b));
    }
    points.push({
      fromEndDeg: median(actual),
      arccos: median(errors.arccos),
      melax: median(errors.melax),
      arccosFailed: errors.arccos.filter((e) => !Number.isFinite(e)).length,
      melaxFailed: errors.melax.filter((e) => !Number.isFinite(e)).length,
      arccosIdentity: identity,
      arccosWorst: Math.max(...errors.arccos),
      melaxWorst: Math.max(...errors.melax),
      pairs,
    });
  }
  return points;
}

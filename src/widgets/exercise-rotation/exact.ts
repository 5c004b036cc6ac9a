/**
 * The rotation exercises' right answers, exactly (src/math/exact.ts): every problem has
 * angles that are multiples of 30° or 45° and integer axes, so each value is a sum of
 * rationals and square roots, √2/2 and not 0.7071. Pure; a test checks each against the
 * checker's doubles.
 */
import type { Exact, ExactQuat } from "../../math/exact";
import { E0, E1, eAdd, eDiv, eMul, eNeg, eQuat, eSub, eqMul, rational, sqrtOf } from "../../math/exact";
import type { AxisAngleProblem, ComplexRotate, Compose, Turn } from "./problems";

const HALF = rational(1, 2);
/** cos of 0°, 30°, 45°, 60°, 90°: the table every exact value here is built from. */
const FIRST_QUADRANT: Readonly<Record<number, Exact>> = {
  0: E1,
  30: eMul(sqrtOf(3), HALF),
  45: eMul(sqrtOf(2), HALF),
  60: HALF,
  90: E0,
};

/** cos d for d a multiple of 30° or 45° (any sign); undefined for other angles. */
export function exactCos(degrees: number): Exact | undefined {
  const d = ((degrees % 360) + 360) % 360;
  const fold = (a: number): Exact | undefined => FIRST_QUADRANT[a];
  if (d <= 90) return fold(d);
  if (d <= 180) {
    const c = fold(180 - d);
    return c && eNeg(c);
  }
  if (d <= 270) {
    const c = fold(d - 180);
    return c && eNeg(c);
  }
  return fold(360 - d);
}

export function exactSin(degrees: number): Exact | undefined {
  return exactCos(90 - degrees);
}

function must<T>(v: T | undefined): T {
  // The problems use only multiples of 30° and 45° (problems.ts): a test sweeps them all.
  if (v === undefined) throw new RangeError("an angle without an exact cosine");
  return v;
}

export const cosOf = (d: number): Exact => must(exactCos(d));
export const sinOf = (d: number): Exact => must(exactSin(d));

/** The exact product z·e^{iθ}, part by part. */
export function exactComplexAnswer(p: ComplexRotate): { re: Exact; im: Exact } {
  const c = cosOf(p.degrees);
  const s = sinOf(p.degrees);
  const a = rational(p.re);
  const b = rational(p.im);
  return { re: eSub(eMul(a, c), eMul(b, s)), im: eAdd(eMul(a, s), eMul(b, c)) };
}

/** |r|² for the integer axis, and r̂ = r/|r| exactly. */
export function unitAxis(p: AxisAngleProblem): {
  lengthSq: number;
  length: Exact;
  unit: [Exact, Exact, Exact];
} {
  const { x, y, z } = p.axis;
  const lengthSq = x * x + y * y + z * z;
  const length = sqrtOf(lengthSq);
  const over = (v: number): Exact => must(eDiv(rational(v), length));
  return { lengthSq, length, unit: [over(x), over(y), over(z)] };
}

export function exactAxisAngle(p: AxisAngleProblem): ExactQuat {
  const half = p.degrees / 2;
  const s = sinOf(half);
  const [x, y, z] = unitAxis(p).unit;
  return eQuat(cosOf(half), eMul(s, x), eMul(s, y), eMul(s, z));
}

export function exactTurn(t: Turn): ExactQuat {
  const c = cosOf(t.degrees / 2);
  const s = sinOf(t.degrees / 2);
  return eQuat(c, t.axis === "x" ? s : E0, t.axis === "y" ? s : E0, t.axis === "z" ? s : E0);
}

/** q2q1, exactly. */
export function exactComposite(p: Compose): ExactQuat {
  return eqMul(exactTurn(p.q2), exactTurn(p.q1));
}

/**
 * Shared tolerances and random generators for the math tests. Every tolerance says why it
 * is the size it is; a test that needs another one names it here.
 */
import fc from "fast-check";
import type { Quat } from "../../src/math/quat";
import { normalize, quat } from "../../src/math/quat";
import type { Vec3 } from "../../src/math/vec3";
import { vec3 } from "../../src/math/vec3";
import { mulberry32 } from "../../src/math/random";

/** A few dozen roundings of unit-sized numbers (ε = 2.2e-16): one or two products deep. */
export const ROUNDING = 1e-14;
/** Longer chains (three products, a matrix round trip, trig): still far below anything visible. */
export const CHAIN = 1e-12;
/** The bound for fromTo: every component of rotate(q, â) − b̂. */
export const FROM_TO = 1e-12;

/** Random runs for identity checks: thousands, as the issue asks, at a few ms each. */
export const RUNS = 2000;

const unitInterval = fc.double({ min: -1, max: 1, noNaN: true });

/** A unit quaternion, uniform enough: a random direction in 4D, kept away from zero before normalizing. */
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
  .filter(([w, x, y, z]) => w * w + x * x + y * y + z * z > 1e-4)
  .map(([w, x, y, z]) => normalize(quat(w, x, y, z)));

/** Any quaternion with components of moderate size (for algebra identities). */
export const anyQuat: fc.Arbitrary<Quat> = fc
  .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
  .map(([w, x, y, z]) => quat(4 * w, 4 * x, 4 * y, 4 * z));

/** A non-zero vector of moderate size. */
export const vector: fc.Arbitrary<Vec3> = fc
  .tuple(unitInterval, unitInterval, unitInterval)
  .filter(([x, y, z]) => x * x + y * y + z * z > 1e-4)
  .map(([x, y, z]) => vec3(10 * x, 10 * y, 10 * z));

export const tUnit = fc.double({ min: 0, max: 1, noNaN: true });

/** Closeness of two numbers, with the difference in the failure message. */
export function near(actual: number, expected: number, tolerance: number): boolean {
  return Math.abs(actual - expected) <= tolerance;
}

/** A seeded PRNG for deterministic sweeps outside fast-check. */
export const prng = mulberry32;

function componentsOf(a: Quat | Vec3): number[] {
  return "w" in a ? [a.w, a.x, a.y, a.z] : [a.x, a.y, a.z];
}

/** Asserts that every component of `actual` is within `tolerance` of `expected`. */
export function expectClose(actual: Quat | Vec3, expected: Quat | Vec3, tolerance: number): void {
  const a = componentsOf(actual);
  const e = componentsOf(expected);
  const worst = Math.max(...a.map((v, n) => Math.abs(v - e[n]!)));
  if (!(worst <= tolerance) || a.length !== e.length) {
    throw new Error(
      `expected (${a.join(", ")}) to be within ${tolerance} of (${e.join(", ")}), but a component is off by ${worst}`,
    );
  }
}

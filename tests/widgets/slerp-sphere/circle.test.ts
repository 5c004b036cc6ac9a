/**
 * The quaternion circle of <slerp-sphere>: the plane through p and q in 4D, and where each
 * method's points fall in it.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { METHODS, interpolateBy } from "../../../src/math/interp-series";
import * as Q from "../../../src/math/quat";
import {
  ARC_STEPS,
  PERP_MIN,
  circleFigure,
  offPlane,
  planeOf,
  project,
} from "../../../src/widgets/slerp-sphere/circle";
import { CHAIN, RUNS, tUnit, unitQuat } from "../../math/support";

/** A few roundings deep (a dot product, a normalization, a projection): far below a pixel. */
const TIGHT = 1e-12;
/** Keeps q away from ±p, where the plane through them is not fixed by them. */
const apart = (p: Q.Quat, q: Q.Quat): boolean => Math.abs(Q.dot(p, q)) < 1 - 1e-6;

describe("the plane through p and q", () => {
  it("has an orthonormal basis e1 = p, e2 in which q = (cos α, sin α) with sin α ≥ 0", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        fc.pre(apart(p, q));
        const { e1, e2, chosen } = planeOf(p, q);
        expect(chosen).toBe(false);
        expect(Math.abs(Q.dot(e1, e1) - 1)).toBeLessThan(TIGHT);
        expect(Math.abs(Q.dot(e2, e2) - 1)).toBeLessThan(TIGHT);
        expect(Math.abs(Q.dot(e1, e2))).toBeLessThan(TIGHT);
        const at = project(planeOf(p, q), q);
        expect(Math.abs(at.x - Q.dot(p, q))).toBeLessThan(TIGHT);
        expect(at.y).toBeGreaterThan(0);
        expect(Math.abs(Math.hypot(at.x, at.y) - 1)).toBeLessThan(TIGHT);
        expect(offPlane(planeOf(p, q), q)).toBeLessThan(CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("holds every point of every method, both ways, so the 2D view loses nothing", () => {
    // Where q is within PERP_MIN of ±p the plane is chosen, and what it drops of q is that small.
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, fc.boolean(), (p, q, t, shortest) => {
        const plane = planeOf(p, q);
        for (const end of [q, Q.neg(q)]) {
          for (const m of METHODS) {
            expect(offPlane(plane, interpolateBy(m, p, end, t, { shortest }))).toBeLessThan(CHAIN + PERP_MIN);
          }
        }
      }),
      { numRuns: RUNS },
    );
  });

  it("is chosen through p·i when q = ±p: the circle slerp's long way from p to −p runs on", () => {
    fc.assert(
      fc.property(unitQuat, tUnit, (p, t) => {
        for (const q of [p, Q.neg(p)]) {
          const plane = planeOf(p, q);
          expect(plane.chosen).toBe(true);
          expect(Math.abs(Q.dot(plane.e1, plane.e2))).toBeLessThan(TIGHT);
          expect(offPlane(plane, I(p, Q.neg(p), t))).toBeLessThan(CHAIN);
        }
      }),
      { numRuns: 200 },
    );
    function I(p: Q.Quat, q: Q.Quat, t: number): Q.Quat {
      return interpolateBy("slerp", p, q, t, { shortest: false });
    }
  });

  // nlerp's and fast slerp's chords pass within 1e-12 of 0 there, and their normalized points
  // jump (±p, or slerp's value where the chord cannot be normalized: see interpolate.ts).
  it("holds slerp's long way when q is within PERP_MIN of p, where slerp turns through p·i", () => {
    const p = Q.IDENTITY;
    for (const y of [5e-13, 1e-12, 2e-12, 1e-9]) {
      const q = Q.normalize(Q.quat(1, 0, y, 0));
      const plane = planeOf(p, q);
      for (let k = 0; k <= 20; k++) {
        const r = interpolateBy("slerp", p, Q.neg(q), k / 20, { shortest: false });
        expect(offPlane(plane, r), `at y = ${y}, t = ${k / 20}`).toBeLessThan(CHAIN + PERP_MIN);
      }
    }
  });
});

describe("the circle figure", () => {
  it("puts slerp's ticks at equal arcs t·α from p: equal steps of t, equal angles", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (p, q, shortest) => {
        fc.pre(apart(p, q));
        const fig = circleFigure(p, q, 0.5, shortest);
        const end = fig.taken.ticks.slerp.at(-1)!;
        const alpha = Math.atan2(Math.abs(end.y), end.x);
        fig.taken.ticks.slerp.forEach((pt, k) => {
          expect(Math.abs(Math.hypot(pt.x, pt.y) - 1)).toBeLessThan(CHAIN);
          // Unsigned angle from p, precise at both ends; every tick on the end's side.
          expect(Math.abs(Math.atan2(Math.abs(pt.y), pt.x) - (alpha * k) / 10)).toBeLessThan(CHAIN);
          expect(pt.y * end.y).toBeGreaterThanOrEqual(-CHAIN);
        });
      }),
      { numRuns: 500 },
    );
  });

  it("draws lerp's points on the chord, inside the circle, and nlerp's on the rays from 0 through them", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (p, q, shortest) => {
        fc.pre(apart(p, q));
        const fig = circleFigure(p, q, 0.3, shortest);
        const a = fig.p;
        const b = fig.taken.ticks.lerp.at(-1)!;
        fig.taken.ticks.lerp.forEach((l, k) => {
          const t = k / 10;
          // On the chord at t: (1 − t) p + t end.
          expect(Math.abs(l.x - ((1 - t) * a.x + t * b.x))).toBeLessThan(CHAIN);
          expect(Math.abs(l.y - ((1 - t) * a.y + t * b.y))).toBeLessThan(CHAIN);
          expect(Math.hypot(l.x, l.y)).toBeLessThanOrEqual(1 + CHAIN);
          const n = fig.taken.ticks.nlerp[k]!;
          expect(Math.abs(Math.hypot(n.x, n.y) - 1)).toBeLessThan(CHAIN);
          // Same direction from 0: nlerp is lerp pushed out to the circle.
          const r = Math.hypot(l.x, l.y);
          expect(Math.abs(l.x / r - n.x)).toBeLessThan(1e-9);
          expect(Math.abs(l.y / r - n.y)).toBeLessThan(1e-9);
        });
      }),
      { numRuns: 500 },
    );
  });

  it("shows the lesson's worked example: q 45° round from p, lerp's midpoint at cos 22.5°", () => {
    const p = Q.IDENTITY;
    const q = Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0);
    const fig = circleFigure(p, q, 0.5, true);
    expect(fig.q.x).toBeCloseTo(Math.cos(Math.PI / 4), 14);
    expect(fig.q.y).toBeCloseTo(Math.sin(Math.PI / 4), 14);
    expect(Math.hypot(fig.taken.at.lerp.x, fig.taken.at.lerp.y)).toBeCloseTo(Math.cos(Math.PI / 8), 14);
    expect(Math.atan2(fig.taken.at.slerp.y, fig.taken.at.slerp.x)).toBeCloseTo(Math.PI / 8, 14);
    expect(fig.negated).toBe(false);
    expect(fig.taken.arc).toHaveLength(ARC_STEPS + 1);
  });

  it("takes −q, opposite q on the circle, exactly when the short way is on and p·q < 0", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (p, q, shortest) => {
        fc.pre(apart(p, q));
        const fig = circleFigure(p, q, 0.5, shortest);
        expect(fig.negated).toBe(shortest && Q.dot(p, q) < 0);
        expect(fig.minusQ.x).toBeCloseTo(-fig.q.x, 12);
        expect(fig.minusQ.y).toBeCloseTo(-fig.q.y, 12);
        const ends = [fig.taken.ticks.slerp.at(-1)!, fig.other.ticks.slerp.at(-1)!];
        const [taken, other] = fig.negated ? [fig.minusQ, fig.q] : [fig.q, fig.minusQ];
        expect(ends[0]!.x).toBeCloseTo(taken.x, 12);
        expect(ends[0]!.y).toBeCloseTo(taken.y, 12);
        expect(ends[1]!.x).toBeCloseTo(other.x, 12);
        expect(ends[1]!.y).toBeCloseTo(other.y, 12);
      }),
      { numRuns: 500 },
    );
  });
});

import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { Quaternion, Vector3 } from "three";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { expectClose, FROM_TO, prng, ROUNDING, RUNS, vector } from "./support";

/** The worst component of rotate(fromTo(a, b), â) − b̂. */
function mappingError(a: V.Vec3, b: V.Vec3): number {
  return V.maxAbsDiff(Q.rotate(Q.fromTo(a, b), V.normalize(a)), V.normalize(b));
}

/** A unit vector that makes the angle `angle` with the unit vector `a`, in a random plane. */
function atAngle(a: V.Vec3, angle: number, rand: () => number): V.Vec3 {
  const r = V.vec3(rand() - 0.5, rand() - 0.5, rand() - 0.5);
  const u = V.normalize(V.sub(r, V.scale(a, V.dot(r, a))));
  return V.add(V.scale(a, Math.cos(angle)), V.scale(u, Math.sin(angle)));
}

function randomUnit(rand: () => number): V.Vec3 {
  for (;;) {
    const v = V.vec3(2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1);
    if (V.lengthSq(v) > 0.01 && V.lengthSq(v) < 1) return V.normalize(v);
  }
}

describe("fromTo, the shortest arc from a to b", () => {
  it("maps â to b̂ within 1e-12 for random pairs of any lengths", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        expect(mappingError(a, b)).toBeLessThanOrEqual(FROM_TO);
      }),
      { numRuns: RUNS },
    );
  });

  it("is a unit quaternion whose axis is perpendicular to both vectors", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const q = Q.fromTo(a, b);
        expect(Math.abs(Q.norm(q) - 1)).toBeLessThan(ROUNDING);
        const v = Q.vectorPart(q);
        expect(V.dot(v, V.normalize(a))).toBeCloseTo(0, 12);
        expect(V.dot(v, V.normalize(b))).toBeCloseTo(0, 12);
        // The shortest arc: its angle is the angle between the vectors, never more.
        expect(Q.toAxisAngle(q).angle).toBeCloseTo(V.angleBetween(a, b), 12);
      }),
      { numRuns: RUNS },
    );
  });

  it("maps â to b̂ within 1e-12 when they are nearly parallel or nearly antiparallel, down to 1e-15 rad", () => {
    const rand = prng(7);
    let worst = 0;
    for (let n = 0; n < 4000; n++) {
      const a = randomUnit(rand);
      const gap = 10 ** (-15 + 12 * rand()); // 1e-15 … 1e-3 rad
      const b = atAngle(a, n % 2 === 0 ? gap : Math.PI - gap, rand);
      worst = Math.max(worst, mappingError(a, b));
    }
    expect(worst).toBeLessThanOrEqual(FROM_TO);
  });

  it("is more accurate than three.js's setFromUnitVectors next to antiparallel", () => {
    const rand = prng(11);
    let ours = 0;
    let theirs = 0;
    for (let n = 0; n < 2000; n++) {
      const a = randomUnit(rand);
      const b = atAngle(a, Math.PI - 10 ** (-8 - 4 * rand()), rand);
      ours = Math.max(ours, mappingError(a, b));
      const t = new Quaternion().setFromUnitVectors(new Vector3(a.x, a.y, a.z), new Vector3(b.x, b.y, b.z));
      const r = new Vector3(a.x, a.y, a.z).applyQuaternion(t);
      theirs = Math.max(theirs, Math.abs(r.x - b.x), Math.abs(r.y - b.y), Math.abs(r.z - b.z));
    }
    expect(ours).toBeLessThanOrEqual(FROM_TO);
    // three.js's error there is of the order of 1e-8…1e-4; ours is rounding.
    expect(theirs).toBeGreaterThan(1e4 * ours);
  });

  it("returns the identity for parallel vectors of different lengths", () => {
    expectClose(Q.fromTo(V.vec3(1, 2, 3), V.vec3(2, 4, 6)), Q.IDENTITY, 0);
  });

  it("turns exactly antiparallel vectors by a half-turn about the axis perpendicular to a nearest +Y", () => {
    expectClose(Q.fromTo(V.Z_AXIS, V.neg(V.Z_AXIS)), Q.quat(0, 0, 1, 0), 0);
    expectClose(Q.fromTo(V.X_AXIS, V.neg(V.X_AXIS)), Q.quat(0, 0, 1, 0), 0);
    // Along Y there is no such axis: the one nearest +X is used.
    expectClose(Q.fromTo(V.Y_AXIS, V.neg(V.Y_AXIS)), Q.quat(0, 1, 0, 0), 0);
    fc.assert(
      fc.property(vector, (a) => {
        const q = Q.fromTo(a, V.neg(a));
        expect(q.w).toBe(0);
        expect(Math.abs(V.dot(Q.vectorPart(q), V.normalize(a)))).toBeLessThan(ROUNDING);
        expectClose(Q.rotate(q, V.normalize(a)), V.neg(V.normalize(a)), ROUNDING);
      }),
      { numRuns: RUNS },
    );
  });

  it("refuses a zero or non-finite vector with a RangeError", () => {
    expect(() => Q.fromTo(V.ZERO, V.X_AXIS)).toThrow(RangeError);
    expect(() => Q.fromTo(V.X_AXIS, V.ZERO)).toThrow(RangeError);
    expect(() => Q.fromTo(V.vec3(NaN, 0, 0), V.X_AXIS)).toThrow(RangeError);
  });
});

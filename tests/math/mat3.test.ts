import { describe, expect, it } from "vitest";
import fc from "fast-check";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { fromMat3, mulVec, toMat3 } from "../../src/math/mat3";
import { CHAIN, expectClose, RUNS, unitQuat, vector } from "./support";

describe("the 3×3 matrix of a rotation", () => {
  it("toMat3(q) v = rotate(q, v)", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        expectClose(mulVec(toMat3(q), v), Q.rotate(q, v), 1e-11);
      }),
      { numRuns: RUNS },
    );
  });

  it("is orthogonal with determinant 1", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = toMat3(q);
        const r0 = V.vec3(m[0], m[1], m[2]);
        const r1 = V.vec3(m[3], m[4], m[5]);
        const r2 = V.vec3(m[6], m[7], m[8]);
        expect(V.dot(r0, r1)).toBeCloseTo(0, 14);
        expect(V.dot(V.cross(r0, r1), r2)).toBeCloseTo(1, 14);
      }),
      { numRuns: RUNS },
    );
  });

  it("fromMat3(toMat3(q)) = ±q for every rotation", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(Q.sameRotation(fromMat3(toMat3(q)), q, CHAIN)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("fromMat3 is accurate near every branch of Shepperd's method: half-turns about x, y, z and diagonals", () => {
    const axes = [V.X_AXIS, V.Y_AXIS, V.Z_AXIS, V.vec3(1, 1, 0), V.vec3(1, -1, 1), V.vec3(0, 1, -1)];
    for (const axis of axes) {
      for (const angle of [Math.PI, Math.PI - 1e-9, Math.PI + 1e-7, 1e-9, 2.5]) {
        const q = Q.fromAxisAngle(axis, angle);
        expect(Q.sameRotation(fromMat3(toMat3(q)), q, CHAIN)).toBe(true);
      }
    }
  });

  it("returns w ≥ 0 and refuses malformed input", () => {
    expect(fromMat3(toMat3(Q.quat(-0.5, 0.5, 0.5, 0.5))).w).toBeGreaterThan(0);
    expect(() => fromMat3([1, 0, 0])).toThrow(RangeError);
    expect(() => fromMat3([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toThrow(RangeError);
  });

  it("toMat3 of a non-unit q is the rotation of its normalized self, as q p q⁻¹ is", () => {
    const q = Q.quat(1, 2, 3, 4);
    expectClose(mulVec(toMat3(q), V.X_AXIS), Q.rotate(Q.normalize(q), V.X_AXIS), 1e-15);
  });
});

import { describe, expect, it } from "vitest";
import fc from "fast-check";
import * as V from "../../src/math/vec3";
import { expectClose, ROUNDING, RUNS, vector } from "./support";

describe("the dot and cross products", () => {
  it("x × y = z, y × z = x, z × x = y", () => {
    expectClose(V.cross(V.X_AXIS, V.Y_AXIS), V.Z_AXIS, 0);
    expectClose(V.cross(V.Y_AXIS, V.Z_AXIS), V.X_AXIS, 0);
    expectClose(V.cross(V.Z_AXIS, V.X_AXIS), V.Y_AXIS, 0);
  });

  it("a × b is perpendicular to both, with |a × b|² + (a·b)² = |a|²|b|²", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const c = V.cross(a, b);
        const scale = V.lengthSq(a) * V.lengthSq(b);
        expect(V.dot(c, a) / scale).toBeCloseTo(0, 13);
        expect(V.dot(c, b) / scale).toBeCloseTo(0, 13);
        expect((V.lengthSq(c) + V.dot(a, b) ** 2) / scale).toBeCloseTo(1, 13);
      }),
      { numRuns: RUNS },
    );
  });

  it("a × b = −(b × a)", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        expectClose(V.cross(a, b), V.neg(V.cross(b, a)), 0);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("normalize", () => {
  it("gives a unit vector in the same direction", () => {
    fc.assert(
      fc.property(vector, (a) => {
        const n = V.normalize(a);
        expect(Math.abs(V.length(n) - 1)).toBeLessThan(ROUNDING);
        expectClose(V.scale(n, V.length(a)), a, 1e-13);
      }),
      { numRuns: RUNS },
    );
  });

  it("neither overflows near 1e300 nor underflows near 1e-300", () => {
    for (const s of [1e300, 1.7e308, 1e-300, 5e-324]) {
      expectClose(V.normalize(V.vec3(s, 0, 0)), V.X_AXIS, 0);
      expectClose(V.normalize(V.vec3(s, s, 0)), V.vec3(Math.SQRT1_2, Math.SQRT1_2, 0), ROUNDING);
      expect(V.length(V.vec3(0, s, 0)) / s).toBeCloseTo(1, 15);
    }
  });

  it("refuses the zero vector and non-finite vectors with a RangeError", () => {
    expect(() => V.normalize(V.ZERO)).toThrow(RangeError);
    expect(() => V.normalize(V.vec3(NaN, 1, 0))).toThrow(RangeError);
    expect(() => V.normalize(V.vec3(Infinity, 1, 0))).toThrow(RangeError);
  });
});

describe("angleBetween and perpendicular", () => {
  it("angleBetween is precise near 0 and π, where acos of the dot product is not", () => {
    const tiny = 1e-9;
    expect(V.angleBetween(V.X_AXIS, V.vec3(Math.cos(tiny), Math.sin(tiny), 0))).toBeCloseTo(tiny, 22);
    expect(V.angleBetween(V.X_AXIS, V.vec3(-Math.cos(tiny), Math.sin(tiny), 0))).toBeCloseTo(
      Math.PI - tiny,
      15,
    );
  });

  it("perpendicular(a) is a unit vector perpendicular to a, nearest +Y", () => {
    fc.assert(
      fc.property(vector, (a) => {
        const p = V.perpendicular(a);
        // A few roundings, magnified up to 1/0.43 by the last normalization: ROUNDING, not
        // the half-ulp that toBeCloseTo(…, 15) asked for and random inputs sometimes missed.
        expect(Math.abs(V.length(p) - 1)).toBeLessThan(ROUNDING);
        expect(Math.abs(V.dot(p, V.normalize(a)))).toBeLessThan(ROUNDING);
      }),
      { numRuns: RUNS },
    );
    expectClose(V.perpendicular(V.Z_AXIS), V.Y_AXIS, 0);
    expectClose(V.perpendicular(V.Y_AXIS), V.X_AXIS, 0);
  });
});

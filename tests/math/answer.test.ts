/**
 * The one answer model (src/math/answer.ts): a typed number is right to the precision it was
 * typed with, between FLOOR and CEILING; exact forms are held to the doubles' rounding; a
 * right answer typed too roughly is "coarse", never wrong.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import {
  CEILING,
  EXACT_TOLERANCE,
  FLOOR,
  NEEDED_DECIMALS,
  agrees,
  coarseText,
  compare,
  literalDecimals,
  readComplex,
  readNumber,
  readQuat,
  readVec3,
  tolerance,
  trigInDegrees,
} from "../../src/math/answer";

const S2 = Math.SQRT1_2;
const S3 = Math.sqrt(3) / 2;

describe("the precision typed", () => {
  test.each([
    ["0.612", 3],
    ["0.5", 1],
    ["7.071e-1", 4],
    ["1e-3", 3],
    ["2.", 0],
    ["2.5E2", 0],
    ["5", 0],
  ])("%s has %i decimals", (text, d) => {
    expect(literalDecimals(text)).toBe(d);
  });

  test("a decimal comma counts the same digits", () => {
    expect(readNumber("0,612")).toEqual({ value: 0.612, decimals: 3 });
    expect(readNumber("20,0")).toEqual({ value: 20, decimals: 1 });
  });

  test("whole numbers have 0 decimals; fractions, roots, π and angles are exact forms", () => {
    expect(readNumber("0").decimals).toBe(0);
    expect(readNumber("−2").decimals).toBe(0);
    for (const exact of ["1/2", "√2/2", "sqrt(3)/2", "cos(45°)", "π/4", "2^(1/2)", "½"]) {
      expect(readNumber(exact).decimals, exact).toBeUndefined();
    }
  });

  test("a mix is as precise as its coarsest decimal", () => {
    expect(readNumber("0.5·√2").decimals).toBe(1);
    expect(readNumber("0.866 · 0.7071").decimals).toBe(3);
  });

  test("each component of w + xi + yj + zk has the precision of the terms that land in it", () => {
    expect(readQuat("0.612 + 0.35i + 0.6124j").map((t) => t.decimals)).toEqual([3, 2, 4, undefined]);
    expect(readQuat("(1 + i)(1 + j)/2").every((t) => t.decimals === undefined)).toBe(true);
    expect(readQuat("(0,612; 0,354; 0,612; 0,354)").map((t) => t.decimals)).toEqual([3, 3, 3, 3]);
    expect(readComplex("0.5 + √3/2 i").map((t) => t.decimals)).toEqual([1, undefined]);
    expect(readVec3("1, 0.50, −√2").map((t) => t.decimals)).toEqual([0, 2, undefined]);
  });
});

describe("right to the precision typed, within FLOOR and CEILING", () => {
  test("half a unit in the last digit, so three decimals of √2/2 pass and a fourth-decimal slip does not", () => {
    expect(agrees([readNumber("0.707")], [S2])).toBe(true);
    expect(agrees([readNumber("0.708")], [S2])).toBe(false);
    expect(agrees([readNumber("0.612")], [S3 * S2])).toBe(true);
    expect(tolerance(readNumber("0.612"), 0.6)).toBeCloseTo(5e-4, 9);
  });

  test("never looser than CEILING: 0.7 and 0.71 are not √2/2, they are coarse", () => {
    expect(CEILING).toBe(1e-3);
    expect(compare([readNumber("0.7")], [S2])).toMatchObject({ kind: "coarse", decimals: 1 });
    expect(compare([readNumber("0.71")], [S2])).toMatchObject({ kind: "coarse", decimals: 2, cutOff: false });
    expect(coarseText({ decimals: 2, typed: 2, cutOff: false })).toBe(
      `Right to 2 decimals: give ${NEEDED_DECIMALS}.`,
    );
  });

  test("never stricter than FLOOR: four or more decimals pass rounded or cut off", () => {
    expect(FLOOR).toBe(1e-4);
    expect(agrees([readNumber("0.7071")], [S2])).toBe(true);
    expect(agrees([readNumber("0.8661")], [S3])).toBe(true);
    expect(agrees([readNumber("0.7071067")], [S2])).toBe(true);
    expect(agrees([readNumber("0.3535")], [S2 / 2])).toBe(true);
  });

  test("three decimals cut off, not rounded, are coarse, and said so", () => {
    // √2/4 = 0.35355…: 0.353 is right to 2 decimals only.
    const c = compare([readNumber("0.353")], [S2 / 2]);
    expect(c).toEqual({ kind: "coarse", decimals: 2, typed: 3, cutOff: true, component: 0 });
    if (c.kind === "coarse")
      expect(coarseText(c)).toMatch(
        /not to the 3 decimals typed: keep more digits.*round the last one, not cut it off/u,
      );
  });

  test("a whole number is held to CEILING, like 0.000", () => {
    expect(agrees([readNumber("0")], [4e-4])).toBe(true);
    expect(agrees([readNumber("1")], [0.9991])).toBe(true);
    expect(compare([readNumber("1")], [S3])).toEqual({ kind: "wrong", component: 0 });
  });

  test("exact forms are compared to EXACT_TOLERANCE: 1/3 is not 0.3334", () => {
    expect(agrees([readNumber("√2/2")], [S2])).toBe(true);
    expect(agrees([readNumber("cos(45°)")], [S2])).toBe(true);
    expect(agrees([readNumber("1/3")], [0.3334])).toBe(false);
    expect(agrees([readNumber("1/3")], [1 / 3 + EXACT_TOLERANCE / 2])).toBe(true);
  });

  test("a component far off is wrong, and named, even when another is only coarse", () => {
    expect(compare(readQuat("(0.71, 0.5, 0.9, 0)"), [S2, 0.5, 0.5, 0])).toEqual({
      kind: "wrong",
      component: 2,
    });
    expect(compare(readQuat("(0.71, 0.5, 0.5, 0)"), [S2, 0.5, 0.5, 0])).toMatchObject({
      kind: "coarse",
      decimals: 2,
      component: 0,
    });
  });

  test("any value rounded to 3 or more decimals is accepted, and one a unit further off is not", () => {
    fc.assert(
      fc.property(fc.double({ min: -5, max: 5, noNaN: true }), fc.integer({ min: 3, max: 8 }), (v, d) => {
        const text = v.toFixed(d);
        expect(agrees([readNumber(text)], [v]), text).toBe(true);
        const off = (Number(text) + 2 * Math.max(10 ** -d, FLOOR)).toFixed(d);
        expect(agrees([readNumber(off)], [v]), off).toBe(false);
      }),
    );
  });

  test("rounded to 1 or 2 decimals, a value that needs more is coarse, never wrong", () => {
    fc.assert(
      fc.property(fc.double({ min: -5, max: 5, noNaN: true }), fc.integer({ min: 1, max: 2 }), (v, d) => {
        const text = v.toFixed(d);
        const c = compare([readNumber(text)], [v]);
        expect(c.kind === "right" || (c.kind === "coarse" && c.decimals === d), text).toBe(true);
      }),
    );
  });
});

describe("cos(45) read as if the degree sign were there", () => {
  test("gives what cos(45°) would be, or undefined when no bare angle was typed", () => {
    const q = trigInDegrees("(cos(45), 0, 0, sin(45))", "quaternion")!;
    [S2, 0, 0, S2].forEach((v, n) => {
      expect(q[n]).toBeCloseTo(v, 12);
    });
    expect(trigInDegrees("cos(45°) + sin(45°)k", "quaternion")).toBeUndefined();
    expect(trigInDegrees("cos(π/4) + sin(π/4)k", "quaternion")).toBeUndefined();
    expect(trigInDegrees("(0.7071, 0, 0, 0.7071)", "quaternion")).toBeUndefined();
    const z = trigInDegrees("cos(60) + sin(60)i", "complex")!;
    expect(z[0]).toBeCloseTo(0.5, 12);
    expect(z[1]).toBeCloseTo(S3, 12);
  });
});

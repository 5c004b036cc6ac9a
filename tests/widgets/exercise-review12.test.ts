/**
 * The review of issue 12's answer model (/work/brief/review-12.md): answers a student would
 * type that the checkers misjudged, one test per finding. Each asserts what a student must
 * be told; none loosens what counts as right.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { checkQuatAnswers } from "../../src/widgets/exercise-interp/checker";
import type { Problem as InterpProblem } from "../../src/widgets/exercise-interp/problems";
import { problemFor } from "../../src/widgets/exercise-interp/problems";

type QuatProblem = Exclude<InterpProblem, { kind: "gimbal" }>;

describe("finding 1: exact forms against data shown rounded to 4 decimals", () => {
  const lesson = problemFor("short-way", 0) as QuatProblem;

  test("the lesson's short way, typed exactly, is right: (√3/2, 0, 0, −1/2) and cos(15°) − sin(15°)k", () => {
    const r = checkQuatAnswers(lesson, { a1: "(√3/2, 0, 0, −1/2)", a2: "cos(15°) − sin(15°)k" });
    expect(r.fields).toEqual({ a1: { kind: "right" }, a2: { kind: "right" } });
    expect(r.score).toBe(2);
  });

  test("a quaternion of length 1 to three decimals is never told to divide by its norm", () => {
    // The answer scaled by 1.0002 … 1.0009, typed exactly: off by more than FLOOR, yet a unit
    // quaternion to the three decimals asked for, so "Divide by the norm" would contradict itself.
    fc.assert(
      fc.property(fc.integer({ min: 10002, max: 10009 }), (n) => {
        const v = checkQuatAnswers(lesson, { a1: `(√3/2·${n}/10000, 0, 0, −${n}/20000)`, a2: "" }).fields.a1;
        expect(v?.kind).not.toBe("not-normalized");
        expect(v?.kind).not.toBe("right");
      }),
    );
  });
});

import { describe, expect, it } from "vitest";
import { UNCHECKED } from "../../../../src/widgets/kit/summaries/exercise";
import {
  EXERCISE_PRODUCT_PURPOSE,
  summarizeExerciseProduct,
} from "../../../../src/widgets/kit/summaries/exercise-product";

describe("summarizeExerciseProduct", () => {
  it("says what it asks of the lesson's pair, not checked yet", () => {
    expect(
      summarizeExerciseProduct({
        variant: "The lesson's pair.",
        progress: UNCHECKED,
        hints: { shown: 0, total: 5 },
      }),
    ).toEqual([
      "The exercise asks for both products of the pair given, q1q2 and q2q1.",
      "The lesson's pair.",
      "Not checked yet.",
    ]);
  });

  it("says a variant with one of two products right and a hint open", () => {
    expect(
      summarizeExerciseProduct({
        variant: "Variant 3: a new pair of unit quaternions.",
        progress: { kind: "scored", score: 1, max: 2 },
        hints: { shown: 1, total: 5 },
      }),
    ).toEqual([
      "The exercise asks for both products of the pair given, q1q2 and q2q1.",
      "Variant 3: a new pair of unit quaternions.",
      "Last check: 1 of 2 right.",
      "1 of 4 hints shown.",
    ]);
  });

  it("describes the exercise without the lesson's own numbers, which a variant does not show", () => {
    expect(EXERCISE_PRODUCT_PURPOSE).not.toMatch(/√|\d\/\d/u);
  });
});

import { describe, expect, it } from "vitest";
import { KINDS } from "../../../../src/widgets/exercise-rotation/problems";
import { UNCHECKED } from "../../../../src/widgets/kit/summaries/exercise";
import {
  exerciseRotationPurpose,
  summarizeExerciseRotation,
} from "../../../../src/widgets/kit/summaries/exercise-rotation";

describe("summarizeExerciseRotation", () => {
  it("says what lesson 1's exercise asks, on the lesson's numbers, not checked yet", () => {
    expect(
      summarizeExerciseRotation({
        kind: "complex-rotate",
        variant: "The lesson's numbers.",
        progress: UNCHECKED,
        hints: { shown: 0, total: 3 },
      }),
    ).toEqual([
      "The exercise asks for the point z turned by θ about 0, as a + bi.",
      "The lesson's numbers.",
      "Not checked yet.",
    ]);
  });

  it("says a variant of the composition checked right, with the solution shown", () => {
    expect(
      summarizeExerciseRotation({
        kind: "compose",
        variant: "Variant 17: new numbers.",
        progress: { kind: "scored", score: 1, max: 1 },
        hints: { shown: 3, total: 3 },
      }),
    ).toEqual([
      "The exercise asks where the composite q2q1, q1 first, sends the point p.",
      "Variant 17: new numbers.",
      "Last check: right.",
      "The solution is shown.",
    ]);
  });

  it("gives each kind a description of its own, naming its lesson and no other kind", () => {
    const lessons = {
      "complex-rotate": "lesson 1",
      "axis-angle": "lesson 3",
      compose: "lesson 4",
      cross: "lesson 2",
    };
    for (const kind of KINDS) {
      const text = exerciseRotationPurpose(kind);
      expect(text).toContain(lessons[kind]);
      for (const other of KINDS) if (other !== kind) expect(text).not.toContain(lessons[other]);
    }
    expect(exerciseRotationPurpose("cross")).toBe(
      "A checked exercise (the review in lesson 2): compute a cross product. Type the answer, check it, and get a hint for each common mistake.",
    );
  });
});

import { describe, expect, it } from "vitest";
import { KINDS } from "../../../../src/widgets/exercise-interp/problems";
import { UNCHECKED } from "../../../../src/widgets/kit/summaries/exercise";
import {
  exerciseInterpPurpose,
  summarizeExerciseInterp,
} from "../../../../src/widgets/kit/summaries/exercise-interp";

describe("summarizeExerciseInterp", () => {
  it("says what lesson 6's gimbal exercise asks, and only that", () => {
    const said = summarizeExerciseInterp({
      kind: "gimbal",
      variant: "The lesson's numbers.",
      progress: UNCHECKED,
      hints: { shown: 0, total: 4 },
    });
    expect(said).toEqual([
      "The exercise asks whether the yaw, pitch and roll given are in gimbal lock, then for an angle: the combination of yaw and roll that still matters if locked, or how far pitch is from the lock if not.",
      "The lesson's numbers.",
      "Not checked yet.",
    ]);
    expect(said.join(" ")).not.toMatch(/slerp|shortest|mean/u);
  });

  it("says a checked average: not right, then right", () => {
    const facts = {
      kind: "average",
      variant: "Variant 5: new numbers.",
      hints: { shown: 0, total: 3 },
    } as const;
    expect(summarizeExerciseInterp({ ...facts, progress: { kind: "scored", score: 0, max: 1 } })).toEqual([
      "The exercise asks for the mean rotation of three measurements given with mixed signs, as a unit quaternion.",
      "Variant 5: new numbers.",
      "Last check: not right.",
    ]);
    expect(summarizeExerciseInterp({ ...facts, progress: { kind: "scored", score: 1, max: 1 } })[2]).toBe(
      "Last check: right.",
    );
  });

  it("gives lesson 6's exercise a description of gimbal lock alone, and each kind its own", () => {
    expect(exerciseInterpPurpose("gimbal")).toBe(
      "A checked exercise (lesson 6): whether a yaw, pitch and roll are in gimbal lock, and what is left. Answer, check it, and get a hint for each common mistake.",
    );
    const lessons = {
      "shortest-arc": "lesson 5",
      gimbal: "lesson 6",
      "short-way": "lesson 7",
      average: "lesson 8",
    };
    for (const kind of KINDS) {
      const text = exerciseInterpPurpose(kind);
      expect(text).toContain(lessons[kind]);
      for (const other of KINDS) if (other !== kind) expect(text).not.toContain(lessons[other]);
    }
  });
});

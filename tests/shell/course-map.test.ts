import { describe, expect, it } from "vitest";
import { exercisesLabel, visitedLabel, wishState } from "../../src/shell/course-map";
import { emptyProgress } from "../../src/shell/progress";

const visited = (...slugs: string[]) => ({
  ...emptyProgress(),
  visited: Object.fromEntries(slugs.map((s) => [s, "2026-12-14T10:00:00.000Z"])),
});

describe("the course map's wishes", () => {
  it("a wish is done once every lesson that fulfils it is visited", () => {
    expect(
      wishState(["02-quaternion-algebra", "04-rotating-vectors"], visited("02-quaternion-algebra")),
    ).toEqual({
      done: false,
      label: "1 of 2 lessons",
    });
    expect(
      wishState(
        ["02-quaternion-algebra", "04-rotating-vectors"],
        visited("04-rotating-vectors", "02-quaternion-algebra"),
      ),
    ).toEqual({ done: true, label: "done" });
  });

  it("no visits: not yet; a wish no lesson fulfils is never done", () => {
    expect(wishState(["03-rotation-quaternions"], emptyProgress())).toEqual({
      done: false,
      label: "not yet",
    });
    expect(wishState([], visited("01-complex-numbers")).done).toBe(false);
  });

  it("inherited object keys are not visits", () => {
    expect(wishState(["constructor"], emptyProgress()).done).toBe(false);
  });
});

describe("the lesson cards", () => {
  it("say when a lesson was visited, or that it was not", () => {
    expect(visitedLabel(undefined)).toBe("Not visited yet");
    expect(visitedLabel("2026-12-14T10:00:00.000Z", "en-GB")).toBe("Visited on 14 Dec 2026");
  });
});

describe("the lesson cards' exercise results", () => {
  it("list the lesson's own exercises, and only those", () => {
    const progress = {
      ...emptyProgress(),
      exercises: {
        "02-quaternion-algebra/exercise-1": { score: 2, max: 2, at: "2026-12-14T10:00:00.000Z" },
        "03-rotation-quaternions/exercise-1": { score: 0, max: 2, at: "2026-12-14T10:00:00.000Z" },
      },
    };
    expect(exercisesLabel("02-quaternion-algebra", progress)).toBe("exercise 1: 2 of 2");
    expect(exercisesLabel("01-complex-numbers", progress)).toBe("");
  });
});

import { describe, expect, it } from "vitest";
import { loadSite } from "../../src/content/site";
import { exercisesLabel, visitedLabel, wishState } from "../../src/shell/course-map";
import { exerciseTitle, exerciseTitlesIn } from "../../src/widgets/exercise-titles";
import { emptyProgress } from "../../src/core/progress";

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

  it("name each result by its exercise's title when the build gave one", () => {
    const progress = {
      ...emptyProgress(),
      exercises: {
        "03-rotation-quaternions/axis-angle": { score: 1, max: 1, at: "2026-12-14T10:00:00.000Z" },
      },
    };
    const titles = { "axis-angle": "The quaternion of an axis and an angle" };
    expect(exercisesLabel("03-rotation-quaternions", progress, titles)).toBe(
      "The quaternion of an axis and an angle: 1 of 1",
    );
  });
});

describe("the exercises' titles, found in the lessons at build time", () => {
  it("title every checked exercise of the course by its widget and kind, in its section", () => {
    const site = loadSite(process.cwd());
    const all = Object.fromEntries(site.lessons.map((l) => [l.slug, exerciseTitlesIn(l.doc.sections)]));
    expect(all["02-quaternion-algebra"]).toEqual({
      "dot-cross": "The cross product a × b",
      "exercise-1": "Exercise 1: q1 q2 and q2 q1",
    });
    expect(all["03-rotation-quaternions"]).toEqual({
      "axis-angle": "The quaternion of an axis and an angle",
    });
    expect(Object.values(all["06-gimbal-lock"] ?? {})).toEqual(["Gimbal lock or not"]);
    // Every lesson with an exercise has its title: none falls back to a section id.
    const count = Object.values(all).reduce((n, t) => n + Object.keys(t).length, 0);
    expect(count).toBe(9);
    expect(exerciseTitle("quat-calculator")).toBeUndefined();
  });
});

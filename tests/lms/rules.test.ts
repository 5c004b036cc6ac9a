import { describe, expect, it } from "vitest";
import {
  exitOf,
  finalScore,
  masteryFrom,
  reportedScore,
  recordsAttempt,
  reportedStatus,
  scoreOf,
  statusBeforeEmptyFinish,
  statusOf,
  triedAll,
} from "../../src/lms/rules";
import type { Course } from "../../src/lms/rules";
import type { CourseState, Score } from "../../src/lms/suspend-data";

const COURSE: Course = { lessons: ["l1", "l2"], exercises: ["l1/e", "l2/e"] };
const NO_EXERCISES: Course = { lessons: ["l1", "l2"], exercises: [] };
const MASTERY = 80;

function state(visited: string[], best: [string, Score][] = []): CourseState {
  return { visited: new Set(visited), best: new Map(best) };
}

describe("the score: the mean of every exercise's best result, on 0–100", () => {
  it("an exercise not tried counts 0", () => {
    expect(scoreOf(COURSE, state([], [["l1/e", { score: 2, max: 2 }]]))).toBe(50);
  });

  it("each exercise weighs the same whatever its maximum", () => {
    expect(
      scoreOf(
        COURSE,
        state(
          [],
          [
            ["l1/e", { score: 1, max: 2 }],
            ["l2/e", { score: 3, max: 3 }],
          ],
        ),
      ),
    ).toBe(75);
  });

  it("is rounded to two decimals (a valid CMIDecimal)", () => {
    const three: Course = { lessons: [], exercises: ["a", "b", "c"] };
    expect(scoreOf(three, state([], [["a", { score: 1, max: 1 }]]))).toBe(33.33);
  });

  it("exercises outside the course do not count", () => {
    expect(scoreOf(COURSE, state([], [["embed/x", { score: 1, max: 1 }]]))).toBe(0);
  });

  it("a course without exercises has no score", () => {
    expect(scoreOf(NO_EXERCISES, state(["l1"]))).toBeUndefined();
  });
});

describe("the score sent: none until every exercise is tried", () => {
  it("part-way, no score at all, however high the part", () => {
    const part = state(["l1", "l2"], [["l1/e", { score: 2, max: 2 }]]);
    expect(triedAll(COURSE, part)).toBe(false);
    expect(finalScore(COURSE, part)).toBeUndefined();
  });

  it("every exercise tried, right or wrong: the mean", () => {
    const done = state(
      [],
      [
        ["l1/e", { score: 0, max: 2 }],
        ["l2/e", { score: 1, max: 4 }],
      ],
    );
    expect(triedAll(COURSE, done)).toBe(true);
    expect(finalScore(COURSE, done)).toBe(12.5);
  });

  it("a course without exercises never has one", () => {
    expect(triedAll(NO_EXERCISES, state(["l1", "l2"]))).toBe(false);
    expect(finalScore(NO_EXERCISES, state(["l1", "l2"]))).toBeUndefined();
  });
});

describe("the lesson status: incomplete, then passed or failed (completed without exercises)", () => {
  it("incomplete until every lesson is visited or every exercise tried", () => {
    expect(statusOf(COURSE, state(["l1"], [["l1/e", { score: 2, max: 2 }]]), MASTERY)).toBe("incomplete");
  });

  it("still incomplete with every lesson visited while an exercise is untried: Moodle would open a completed attempt in review mode", () => {
    expect(statusOf(COURSE, state(["l1", "l2"], [["l1/e", { score: 2, max: 2 }]]), MASTERY)).toBe(
      "incomplete",
    );
  });

  it("passed once every exercise is tried and the score reaches the mastery score", () => {
    const done = state(
      [],
      [
        ["l1/e", { score: 2, max: 2 }],
        ["l2/e", { score: 3, max: 5 }],
      ],
    );
    expect(scoreOf(COURSE, done)).toBe(80);
    expect(statusOf(COURSE, done, MASTERY)).toBe("passed");
  });

  it("failed when every exercise is tried and the score stays below it", () => {
    const done = state(
      ["l1", "l2"],
      [
        ["l1/e", { score: 2, max: 2 }],
        ["l2/e", { score: 0, max: 2 }],
      ],
    );
    expect(statusOf(COURSE, done, MASTERY)).toBe("failed");
  });

  it("a course without exercises is completed by visiting every lesson", () => {
    expect(statusOf(NO_EXERCISES, state(["l1", "l2"]), MASTERY)).toBe("completed");
  });

  it("a course with no lessons either (a broken or missing scorm-data) stays incomplete, so the attempt stays open", () => {
    const none: Course = { lessons: [], exercises: [] };
    expect(statusOf(none, state([]), MASTERY)).toBe("incomplete");
    expect(statusOf(none, state(["l1"]), MASTERY)).toBe("incomplete");
    expect(exitOf(none, statusOf(none, state([]), MASTERY))).toBe("suspend");
  });

  it("never goes below what the LMS already records", () => {
    expect(reportedStatus("incomplete", "passed")).toBe("passed");
    expect(reportedStatus("failed", "passed")).toBe("passed");
    expect(reportedStatus("passed", "failed")).toBe("passed");
    expect(reportedStatus("incomplete", "not attempted")).toBe("incomplete");
    expect(reportedStatus("completed", "incomplete")).toBe("completed");
    expect(reportedStatus("incomplete", "something else")).toBe("incomplete");
  });

  it("nor does the score", () => {
    expect(reportedScore(25, "50")).toBe(50);
    expect(reportedScore(75, "50")).toBe(75);
    expect(reportedScore(25, "")).toBe(25);
    expect(reportedScore(25, "not a number")).toBe(25);
    expect(reportedScore(undefined, "")).toBeUndefined();
  });
});

describe("cmi.core.exit and the mastery score", () => {
  it("suspend while something is left, so the next launch resumes; empty once passed", () => {
    expect(exitOf(COURSE, "incomplete")).toBe("suspend");
    expect(exitOf(COURSE, "completed")).toBe("suspend");
    expect(exitOf(COURSE, "failed")).toBe("suspend");
    expect(exitOf(COURSE, "passed")).toBe("");
    expect(exitOf(NO_EXERCISES, "completed")).toBe("");
  });

  it("the LMS's mastery score wins when it is a number from 0 to 100, else the course's", () => {
    expect(masteryFrom("70", MASTERY)).toBe(70);
    expect(masteryFrom("", MASTERY)).toBe(MASTERY);
    expect(masteryFrom("120", MASTERY)).toBe(MASTERY);
    expect(masteryFrom("high", MASTERY)).toBe(MASTERY);
  });
});

describe("which sessions count", () => {
  it("normal mode with credit counts; review, browse and no-credit do not", () => {
    expect(recordsAttempt("normal", "credit")).toBe(true);
    expect(recordsAttempt("", "")).toBe(true);
    expect(recordsAttempt("review", "no-credit")).toBe(false);
    expect(recordsAttempt("review", "credit")).toBe(false);
    expect(recordsAttempt("browse", "credit")).toBe(false);
    expect(recordsAttempt("normal", "no-credit")).toBe(false);
  });

  it("a finish with nothing set leaves no attempt marked done: not attempted becomes incomplete (browsed in browse mode)", () => {
    expect(statusBeforeEmptyFinish("not attempted", "normal")).toBe("incomplete");
    expect(statusBeforeEmptyFinish("", "")).toBe("incomplete");
    expect(statusBeforeEmptyFinish("not attempted", "browse")).toBe("browsed");
    expect(statusBeforeEmptyFinish("incomplete", "normal")).toBeUndefined();
    expect(statusBeforeEmptyFinish("failed", "review")).toBeUndefined();
  });
});

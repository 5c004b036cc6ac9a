import { describe, expect, it } from "vitest";
import { UNCHECKED, progressWords } from "../../../../src/widgets/kit/summaries/exercise";

const NO_HINTS = { shown: 0, total: 4 };

describe("progressWords", () => {
  it("says an exercise not checked yet", () => {
    expect(progressWords(UNCHECKED, NO_HINTS)).toEqual(["Not checked yet."]);
  });

  it("says the last check's score: part right, all right, right", () => {
    expect(progressWords({ kind: "scored", score: 2, max: 3 }, NO_HINTS)).toEqual([
      "Last check: 2 of 3 right.",
    ]);
    expect(progressWords({ kind: "scored", score: 0, max: 2 }, NO_HINTS)).toEqual([
      "Last check: 0 of 2 right.",
    ]);
    expect(progressWords({ kind: "scored", score: 2, max: 2 }, NO_HINTS)).toEqual([
      "Last check: both right.",
    ]);
    expect(progressWords({ kind: "scored", score: 1, max: 1 }, NO_HINTS)).toEqual(["Last check: right."]);
    expect(progressWords({ kind: "scored", score: 3, max: 3 }, NO_HINTS)).toEqual([
      "Last check: all 3 right.",
    ]);
    expect(progressWords({ kind: "scored", score: 0, max: 1 }, NO_HINTS)).toEqual(["Last check: not right."]);
  });

  it("says an unreadable answer", () => {
    expect(progressWords({ kind: "unreadable" }, NO_HINTS)).toEqual([
      "Last check: an answer could not be read.",
    ]);
  });

  it("counts the hints open, the last step being the solution", () => {
    expect(progressWords(UNCHECKED, { shown: 1, total: 4 })).toEqual([
      "Not checked yet.",
      "1 of 3 hints shown.",
    ]);
    expect(progressWords(UNCHECKED, { shown: 1, total: 2 })).toEqual([
      "Not checked yet.",
      "1 of 1 hint shown.",
    ]);
    expect(progressWords(UNCHECKED, { shown: 4, total: 4 })).toEqual([
      "Not checked yet.",
      "The solution is shown.",
    ]);
  });
});

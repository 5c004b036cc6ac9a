import { describe, expect, it } from "vitest";
import { staleText } from "../../src/widgets/quat-calculator/readout";

describe("the calculator's stale marker", () => {
  it("says nothing while every field is valid", () => {
    expect(staleText([])).toBe("");
  });

  it("names the last valid value of each invalid field", () => {
    expect(staleText([{ name: "p", shown: "1" }])).toBe("Showing results for the last valid p = 1.");
    expect(
      staleText([
        { name: "p", shown: "1 + i" },
        { name: "q", shown: "k" },
      ]),
    ).toBe("Showing results for the last valid p = 1 + i and q = k.");
  });
});

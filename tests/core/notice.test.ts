import { describe, expect, it } from "vitest";
import { MAX_IGNORED_SHOWN, ignoredName, summaryText } from "../../src/core/notice";

describe("notices", () => {
  it("shows three ignored parameters one by one", () => {
    expect(MAX_IGNORED_SHOWN).toBe(3);
  });

  it("reads the name an ignored-parameter notice gives, capped", () => {
    expect(ignoredName("Ignored ?plane.z: not a vector")).toBe("?plane.z");
    expect(ignoredName("Ignored #<script>: no such section")).toBe("#<script>");
    expect(ignoredName("Link copied to the clipboard.")).toBeUndefined();
    expect(ignoredName(`Ignored ?${"k".repeat(40)}: unknown setting`)).toBe(`?${"k".repeat(23)}…`);
  });

  it("sums up the rest in one notice that names the first few", () => {
    expect(summaryText(["?a"])).toBe("And 1 more ignored parameter: a.");
    expect(summaryText(["?a", "#top"])).toBe("And 2 more ignored parameters: a, #top.");
    const many = Array.from({ length: 300 }, (_, i) => `?k${i}`);
    const text = summaryText(many);
    expect(text.startsWith("And 300 more ignored parameters: k0, k1,")).toBe(true);
    expect(text).not.toContain("k12,");
    expect(text.endsWith(", k11, …")).toBe(true);
  });
});

/**
 * The content fixes of the second review: the figures and words the lessons, the notes, the
 * errata and the math module's comments give are the ones the math says.
 */
import { readFileSync } from "node:fs";
import { describe, expect, test } from "vitest";
import { ERRATA } from "../../src/content/errata";
import { maxErrorOverHemisphere } from "../../src/math/interp-series";
import { lessonText } from "./lecture-formulas";

describe("lesson 7", () => {
  test("quotes nlerp's worst error at a 180° turn as the math rounds it to two decimals: 8.15°", () => {
    const shown = maxErrorOverHemisphere("nlerp").deg.toFixed(2);
    expect(shown).toBe("8.15");
    const text = lessonText("07-interpolation");
    expect(text.match(/\$8\.15\^\\circ\$/gu)?.length).toBe(2);
    expect(text).not.toMatch(/8\.1\^\\circ/u);
  });

  test("the notes say the widget draws the plane through p, q and the origin, not through 1", () => {
    const text = lessonText("07-interpolation");
    expect(text).toContain("the plane through p, q and the origin");
    expect(text).not.toContain("through 1, p and q");
  });
});

describe("the Euler-identity erratum", () => {
  test("says the slide's chain, read right to left, is a valid proof, and what is circular", () => {
    const e = ERRATA.find((x) => x.id === "euler-identity-chain");
    expect(e?.reason).not.toMatch(/proves nothing/u);
    expect(e?.reason).toMatch(/right to left.*valid proof/u);
    expect(e?.reason).toMatch(/circular/u);
    const notes = lessonText("01-complex-numbers");
    expect(notes).toMatch(/read from right to left it proves the identity/u);
  });

  test("names the first link, 0 = e^{πi} + 1, as the only unjustified one, not every step as holding by itself", () => {
    const e = ERRATA.find((x) => x.id === "euler-identity-chain");
    expect(e?.reason).not.toMatch(/each step is an equality that holds by itself/u);
    expect(e?.reason).toMatch(/first link.*only one.*assumes what is to be shown/u);
    const notes = lessonText("01-complex-numbers");
    expect(notes).not.toMatch(/every step is an equality that holds by\s+itself/u);
    expect(notes).toMatch(/first link[^]*only one not justified/u);
  });
});

describe("lesson 2's review of the dot product", () => {
  test("says a·b is 0 when the vectors are perpendicular or one of them is 0", () => {
    expect(lessonText("02-quaternion-algebra")).toMatch(
      /\$0\$ exactly when the vectors are perpendicular or one of\s+them\s+is\s+\$\\vec 0\$/u,
    );
  });
});

describe("src/math/euler.ts", () => {
  test("does not claim a pilot's signs: positive pitch lowers the nose here", () => {
    const source = readFileSync(new URL("../../src/math/euler.ts", import.meta.url), "utf8");
    expect(source).not.toContain("what a pilot means");
    expect(source).toMatch(/positive pitch lowers the nose/u);
  });
});

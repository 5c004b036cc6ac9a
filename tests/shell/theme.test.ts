import { describe, expect, it } from "vitest";
import { resolveTheme, searchAfterChoice, themeProblem } from "../../src/shell/theme";

describe("the theme in the URL", () => {
  it("names a value that is not a theme", () => {
    expect(themeProblem(undefined)).toBeUndefined();
    expect(themeProblem("dark")).toBeUndefined();
    expect(themeProblem("javascript:alert(1)")).toBe(
      "Ignored ?theme=javascript:alert(1): not a theme (light, dark, projector)",
    );
    expect(themeProblem("x".repeat(500))?.length).toBeLessThan(120);
    expect(resolveTheme("javascript:alert(1)", "dark")).toBe("dark");
  });

  it("follows the student's choice when the address has one, and System drops it", () => {
    expect(searchAfterChoice("?theme=dark&calc.p=1,0,0,0", "projector")).toBe(
      "?theme=projector&calc.p=1,0,0,0",
    );
    expect(searchAfterChoice("?calc.op=add&theme=dark", undefined)).toBe("?calc.op=add");
    expect(searchAfterChoice("?theme=dark&theme=light", "light")).toBe("?theme=light");
  });

  it("leaves an address without ?theme= alone: the stored choice survives a reload", () => {
    expect(searchAfterChoice("?calc.op=add", "dark")).toBe("?calc.op=add");
    expect(searchAfterChoice("", "dark")).toBe("");
  });
});

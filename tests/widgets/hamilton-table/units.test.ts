import { describe, expect, it } from "vitest";
import { quat } from "../../../src/math/quat";
import {
  UNITS,
  asUnit,
  isUnit,
  nextCell,
  product,
  ruleFor,
  spoken,
  unitName,
} from "../../../src/widgets/hamilton-table/units";

const NO_MODS = { ctrl: false, alt: false, meta: false };

describe("Hamilton's products", () => {
  it("are the table of the slides, row times column", () => {
    const table = UNITS.map((r) => UNITS.map((c) => product(r, c)));
    expect(table).toEqual([
      ["1", "i", "j", "k"],
      ["i", "−1", "k", "−j"],
      ["j", "−k", "−1", "i"],
      ["k", "j", "−i", "−1"],
    ]);
  });

  it("names a signed unit with a true minus, and 0 as 0", () => {
    expect(unitName(quat(0, 0, 0, -1))).toBe("−k");
    expect(unitName(quat(-1, 0, 0, 0))).toBe("−1");
    expect(unitName(quat(0, 0, 0, 0))).toBe("0");
  });

  it("gives each product the rule it follows", () => {
    expect(ruleFor("1", "k")).toBe("1 is the identity: 1x = x1 = x.");
    expect(ruleFor("j", "j")).toBe("i² = j² = k² = −1.");
    expect(ruleFor("k", "i")).toMatch(/^Forward in the cycle/u);
    expect(ruleFor("i", "k")).toMatch(/^Backward in the cycle/u);
  });

  it("says a minus sign in words, for a screen reader", () => {
    expect(spoken("−k")).toBe("minus k");
    expect(spoken("j")).toBe("j");
  });

  it("takes only the four units from the state", () => {
    expect(isUnit("k")).toBe(true);
    expect(isUnit("K")).toBe(false);
    expect(asUnit("x", "i")).toBe("i");
    expect(asUnit("1", "i")).toBe("1");
  });
});

describe("nextCell: the keys in the grid", () => {
  it("steps with the arrows and stops at the edges", () => {
    expect(nextCell("ArrowDown", NO_MODS, { r: 1, c: 2 })).toEqual({ r: 2, c: 2 });
    expect(nextCell("ArrowUp", NO_MODS, { r: 1, c: 2 })).toEqual({ r: 0, c: 2 });
    expect(nextCell("ArrowLeft", NO_MODS, { r: 1, c: 2 })).toEqual({ r: 1, c: 1 });
    expect(nextCell("ArrowRight", NO_MODS, { r: 1, c: 2 })).toEqual({ r: 1, c: 3 });
    expect(nextCell("ArrowUp", NO_MODS, { r: 0, c: 0 })).toEqual({ r: 0, c: 0 });
    expect(nextCell("ArrowRight", NO_MODS, { r: 3, c: 3 })).toEqual({ r: 3, c: 3 });
  });

  it("goes to the row's ends with Home and End, to the grid's corners with Ctrl", () => {
    expect(nextCell("Home", NO_MODS, { r: 2, c: 2 })).toEqual({ r: 2, c: 0 });
    expect(nextCell("End", NO_MODS, { r: 2, c: 1 })).toEqual({ r: 2, c: 3 });
    expect(nextCell("Home", { ...NO_MODS, ctrl: true }, { r: 2, c: 2 })).toEqual({ r: 0, c: 0 });
    expect(nextCell("End", { ...NO_MODS, ctrl: true }, { r: 2, c: 2 })).toEqual({ r: 3, c: 3 });
  });

  it("leaves other keys and the browser's combinations to the page", () => {
    const at = { r: 1, c: 1 };
    expect(nextCell("Tab", NO_MODS, at)).toBeUndefined();
    expect(nextCell("toString", NO_MODS, at)).toBeUndefined();
    expect(nextCell("ArrowDown", { ...NO_MODS, ctrl: true }, at)).toBeUndefined();
    expect(nextCell("ArrowLeft", { ...NO_MODS, alt: true }, at)).toBeUndefined();
    expect(nextCell("Home", { ...NO_MODS, meta: true, ctrl: true }, at)).toBeUndefined();
  });
});

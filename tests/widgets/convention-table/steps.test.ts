// @vitest-environment happy-dom
/**
 * <convention-table>'s clicker steps on a slide: the table first, then the four aeroplanes
 * (the two do not fit one slide at 24 px). Not state: the reading view shows both, always.
 */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/convention-table/index";
import { keepsContract, place, walk } from "../kit/step-walk";

describe("convention-table's step position", () => {
  it("runs from the table (0) to the aeroplanes (1) and back", () => {
    expect(walk(place("convention-table"))).toBe(1);
  });

  it("keeps the contract, and shows the part it is at", () => {
    expect(keepsContract(() => place("convention-table"))).toEqual({ at: 0, of: 1 });
    const w = place("convention-table");
    expect(w.dataset.slidePart).toBe("table");
    expect(w.step(1)).toBe(true);
    expect(w.dataset.slidePart).toBe("mistakes");
    expect(w.step(1)).toBe(false);
    expect(w.step(-1)).toBe(true);
    expect(w.dataset.slidePart).toBe("table");
  });
});

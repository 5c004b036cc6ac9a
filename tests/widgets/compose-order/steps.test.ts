// @vitest-environment happy-dom
/** <compose-order>'s clicker steps: s through 0, 1 (the first turn done) and 2 (both). */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/compose-order/index";
import { keepsContract, place, walk } from "../kit/step-walk";

describe("compose-order's step position", () => {
  it("runs 0 … 2 and back from s = 0 (lesson 4's compose-exercise-1), the counter ahead of the motion", () => {
    expect(walk(place("compose-order", { s: "0" }))).toBe(2);
  });

  it("is at its end where lesson 3's widget starts, with both turns done", () => {
    expect(place("compose-order").stepPosition()).toEqual({ at: 2, of: 2 });
  });

  it("counts the stop a motion is heading for: a second press goes on from there", () => {
    const w = place("compose-order", { s: "0" });
    expect(w.step(1)).toBe(true);
    expect(w.stepPosition()).toEqual({ at: 1, of: 2 });
    expect(w.step(1)).toBe(true);
    expect(w.stepPosition()).toEqual({ at: 2, of: 2 });
    expect(w.step(1)).toBe(false);
  });

  it("keeps the contract between stops and a hair off them", () => {
    const at = (s: string) => keepsContract(() => place("compose-order", { s }));
    expect(at("0.5")).toEqual({ at: 0, of: 2 });
    expect(at("1.5")).toEqual({ at: 1, of: 2 });
    expect(at("0.999")).toEqual({ at: 1, of: 2 });
    expect(at("1.999")).toEqual({ at: 2, of: 2 });
    expect(at("0.004")).toEqual({ at: 0, of: 2 });
  });
});

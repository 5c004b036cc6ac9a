// @vitest-environment happy-dom
/** <axis-angle sweep>'s clicker steps: θ from 0 to 720° by quarter turns; none without the demo. */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/axis-angle/index";
import { keepsContract, place, walk } from "../kit/step-walk";

describe("axis-angle's step position", () => {
  it("runs 0 … 8 and back from θ = 0 with the double-cover demo (lesson 4's double-cover)", () => {
    expect(walk(place("axis-angle", { axis: "0,0,1", angle: "0", sweep: "" }))).toBe(8);
  });

  it("has none without the demo (lesson 3's two widgets)", () => {
    expect(keepsContract(() => place("axis-angle", { axis: "0,0,1", angle: "90" }))).toBeUndefined();
    expect(keepsContract(() => place("axis-angle", { axis: "0,0,-1", angle: "270" }))).toBeUndefined();
  });

  it("keeps the contract between stops, at the ends, and for a θ below 0 (the same q as θ + 720°)", () => {
    const at = (angle: string) => keepsContract(() => place("axis-angle", { angle, sweep: "" }));
    expect(at("100")).toEqual({ at: 1, of: 8 });
    expect(at("45")).toEqual({ at: 0, of: 8 });
    expect(at("719.6")).toEqual({ at: 7, of: 8 });
    expect(at("720")).toEqual({ at: 8, of: 8 });
    expect(at("-90")).toEqual({ at: 7, of: 8 });
    expect(at("-720")).toEqual({ at: 0, of: 8 });
  });
});

// @vitest-environment happy-dom
/** <slerp-sphere>'s clicker steps, t through 0, ¼, ½, ¾, 1, as the deck counts them. */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/slerp-sphere/index";
import { keepsContract, place, walk } from "../kit/step-walk";

describe("slerp-sphere's step position", () => {
  it("runs 0 … 4 and back from t = 0, one widget-step event a step", () => {
    expect(walk(place("slerp-sphere", { t: "0" }))).toBe(4);
  });

  it("is where lesson 7's widgets start: ¼ is one step in, ½ two", () => {
    expect(place("slerp-sphere", { t: "0.25" }).stepPosition()).toEqual({ at: 1, of: 4 });
    expect(place("slerp-sphere", { t: "0.5", shortest: "false" }).stepPosition()).toEqual({ at: 2, of: 4 });
  });

  it("keeps the contract between stops, at the ends and a hair off a stop", () => {
    expect(keepsContract(() => place("slerp-sphere", { t: "0.3" }))).toEqual({ at: 1, of: 4 });
    expect(keepsContract(() => place("slerp-sphere", { t: "0.1" }))).toEqual({ at: 0, of: 4 });
    expect(keepsContract(() => place("slerp-sphere", { t: "0.999" }))).toEqual({ at: 3, of: 4 });
    expect(keepsContract(() => place("slerp-sphere", { t: "1" }))).toEqual({ at: 4, of: 4 });
    expect(keepsContract(() => place("slerp-sphere", { t: "0.7499999999999" }))).toEqual({ at: 3, of: 4 });
  });
});

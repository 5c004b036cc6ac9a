// @vitest-environment happy-dom
/** <rotate-vector>'s clicker steps: (0, p), then q p, then (q p) q⁻¹. */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/rotate-vector/index";
import { keepsContract, place, stepEvents, walk } from "../kit/step-walk";

describe("rotate-vector's step position", () => {
  it("runs 0 … 2 and back (lesson 4's two widgets start at p as (0, p))", () => {
    expect(walk(place("rotate-vector", { q: "(√2/2, 0, 0, √2/2)", p: "1,0,0" }))).toBe(2);
    expect(walk(place("rotate-vector", { q: "(√2, 0, 0, √2)", p: "1,0,0" }))).toBe(2);
  });

  it("follows the step buttons too, which change no state but what is shown", () => {
    const w = place("rotate-vector");
    const events = stepEvents();
    w.querySelector<HTMLButtonElement>('.rv-steps button[data-step="2"]')?.click();
    expect(w.stepPosition()).toEqual({ at: 2, of: 2 });
    expect(events.count).toBe(1);
    events.stop();
    const shown = (step: string) => () => {
      const v = place("rotate-vector");
      v.querySelector<HTMLButtonElement>(`.rv-steps button[data-step="${step}"]`)?.click();
      return v;
    };
    expect(keepsContract(shown("1"))).toEqual({ at: 1, of: 2 });
    expect(keepsContract(shown("2"))).toEqual({ at: 2, of: 2 });
  });
});

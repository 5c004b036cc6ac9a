// @vitest-environment happy-dom
/** <complex-plane>'s clicker steps: θ round the circle in 30° stops, in the euler and rotate modes only. */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/complex-plane/index";
import { keepsContract, place, stepEvents, walk } from "../kit/step-walk";

describe("complex-plane's step position", () => {
  it("runs 0 … 12 and back from θ = 0 in euler mode (lesson 1's euler-plane), one event a step", () => {
    expect(walk(place("complex-plane", { mode: "euler", theta: "0" }))).toBe(12);
  });

  it("does the same in rotate mode, where lesson 1's rotation-plane starts one stop in", () => {
    expect(walk(place("complex-plane", { mode: "rotate", theta: "0", snap: "" }))).toBe(12);
    const lesson = place("complex-plane", { mode: "rotate", z: "2,1,0", w: "0,1,0", theta: "30", snap: "" });
    expect(lesson.stepPosition()).toEqual({ at: 1, of: 12 });
  });

  it("has none in the product and scale modes, where θ is not shown", () => {
    expect(keepsContract(() => place("complex-plane", { z: "1,2,0", w: "3,-1,0" }))).toBeUndefined();
    expect(keepsContract(() => place("complex-plane", { mode: "scale", theta: "30" }))).toBeUndefined();
  });

  it("keeps the contract between stops, at the ends, and for a θ below 0 (shown where θ + 360° is)", () => {
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "45" }))).toEqual({
      at: 1,
      of: 12,
    });
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "15" }))).toEqual({
      at: 0,
      of: 12,
    });
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "350" }))).toEqual({
      at: 11,
      of: 12,
    });
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "360" }))).toEqual({
      at: 12,
      of: 12,
    });
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "-90" }))).toEqual({
      at: 9,
      of: 12,
    });
    expect(keepsContract(() => place("complex-plane", { mode: "euler", theta: "-20" }))).toEqual({
      at: 11,
      of: 12,
    });
  });

  it("tells the page when a change of mode gives it steps, and when the slider moves it", () => {
    const w = place("complex-plane", { theta: "0" });
    const events = stepEvents();
    const mode = w.querySelector<HTMLSelectElement>(".cp-mode select");
    if (!mode) throw new Error("no mode select");
    mode.value = "euler";
    mode.dispatchEvent(new Event("change"));
    expect(w.stepPosition()).toEqual({ at: 0, of: 12 });
    expect(events.count).toBe(1);
    const slider = w.querySelector<HTMLInputElement>(".cp-theta input[type=range]");
    if (!slider) throw new Error("no θ slider");
    slider.value = "20";
    slider.dispatchEvent(new Event("input"));
    // Still before the 30° stop: nothing for the deck to redraw.
    expect(events.count).toBe(1);
    slider.value = "100";
    slider.dispatchEvent(new Event("input"));
    expect(w.stepPosition()).toEqual({ at: 3, of: 12 });
    expect(events.count).toBe(2);
    events.stop();
  });
});

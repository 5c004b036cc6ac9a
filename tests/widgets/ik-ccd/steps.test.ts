// @vitest-environment happy-dom
/**
 * <ik-ccd>'s clicker steps: one CCD iteration each, from the starting pose until the arm has
 * reached the target or stopped getting closer.
 */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/ik-ccd/index";
import { keepsContract, place, walk } from "../kit/step-walk";

describe("ik-ccd's step position", () => {
  it("runs 0 … of and back for lesson 8's target, of being the iterations CCD needs", () => {
    const of = walk(place("ik-ccd"));
    // "About 30 to reach": a dozen passes over three joints, give or take.
    expect(of).toBeGreaterThan(10);
    expect(of).toBeLessThan(60);
  });

  it("keeps the contract part way, and past the end (the Step button goes on where the clicker stops)", () => {
    const of = place("ik-ccd").stepPosition()?.of ?? 0;
    expect(keepsContract(() => place("ik-ccd", { steps: "5" }))).toEqual({ at: 5, of });
    expect(keepsContract(() => place("ik-ccd", { steps: String(of + 20) }))).toEqual({ at: of, of });
  });

  it("counts to where CCD stalls for a target out of reach", () => {
    const p = keepsContract(() => place("ik-ccd", { target: "4,4,4" }));
    expect(p?.at).toBe(0);
    expect(p?.of).toBeGreaterThan(0);
  });

  it("tells the page when a new target changes how many iterations there are", () => {
    const w = place("ik-ccd");
    const before = w.stepPosition();
    let heard = 0;
    w.addEventListener("widget-step", () => heard++);
    const field = w.querySelector<HTMLInputElement>(".kin-target input");
    if (!field) throw new Error("no target field");
    field.value = "0.5, 1, 0.2";
    field.dispatchEvent(new Event("change"));
    const after = w.stepPosition();
    expect(after?.at).toBe(0);
    expect(after?.of).not.toBe(before?.of);
    expect(heard).toBe(1);
  });
});

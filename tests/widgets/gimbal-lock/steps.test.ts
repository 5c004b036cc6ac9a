// @vitest-environment happy-dom
/**
 * <gimbal-lock>'s clicker steps: the pitch from the lesson's own value up through 30°, 60°,
 * 80°, 89° to the lock at 90°, and back no further than where the lesson began.
 */
import { describe, expect, it } from "vitest";
import "../../../src/widgets/gimbal-lock/index";
import { keepsContract, place, walk } from "../kit/step-walk";

/** A widget whose lesson wrote `pitch`, with the pitch now at `now` (as a link would have it). */
function moved(pitch: string, now: string) {
  return () => {
    const id = `gimbal-moved-${pitch}-${now}`;
    history.replaceState(null, "", `?${id}.pitch=${now}`);
    const w = place("gimbal-lock", { id, yaw: "30", pitch, roll: "10" });
    history.replaceState(null, "", location.pathname);
    return w;
  };
}

describe("gimbal-lock's step position", () => {
  it("runs 0 … 5 and back from lesson 6's pitch of 20°", () => {
    expect(walk(place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" }))).toBe(5);
  });

  it("runs 0 … 5 from a pitch of 0°, the attribute's default, and 0 … 6 from below it", () => {
    expect(walk(place("gimbal-lock"))).toBe(5);
    expect(walk(place("gimbal-lock", { pitch: "-45" }))).toBe(6);
  });

  it("has none for lesson 6's locked gimbal, which starts at the lock", () => {
    expect(keepsContract(() => place("gimbal-lock", { yaw: "30", pitch: "90", roll: "0" }))).toBeUndefined();
  });

  it("keeps the contract for a pitch moved between stops, or below where the lesson began", () => {
    expect(keepsContract(moved("20", "45"))).toEqual({ at: 1, of: 5 });
    expect(keepsContract(moved("20", "25"))).toEqual({ at: 0, of: 5 });
    expect(keepsContract(moved("20", "-30"))).toEqual({ at: 0, of: 5 });
    expect(keepsContract(moved("20", "89.5"))).toEqual({ at: 4, of: 5 });
    expect(keepsContract(moved("90", "45"))).toBeUndefined();
  });
});

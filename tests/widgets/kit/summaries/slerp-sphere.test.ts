import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, quat } from "../../../../src/math/quat";
import type { Rotation } from "../../../../src/widgets/slerp-sphere/paths";
import { stateOf } from "../../../../src/widgets/slerp-sphere/readout";
import { SLERP_SPHERE_KEYS, summarizeSlerpSphere } from "../../../../src/widgets/kit/summaries/slerp-sphere";

const H = Math.SQRT1_2;
const P = IDENTITY;
/** Lesson 7's pairs: a quarter turn about x, and the pair whose q is on the far side (p·q < 0). */
const QUARTER = quat(H, H, 0, 0);
const FAR = quat(-H, H, 0, 0);

function said(q: Quat, t: number, shortest = true, rotation: Rotation = "inverse", p: Quat = P): string[] {
  const s = stateOf(p, q, t, shortest, rotation);
  return summarizeSlerpSphere({
    p: s.p,
    t: s.t,
    negated: s.negated,
    dot: s.dot,
    alpha: s.alpha,
    values: s.values,
    slerpTip: s.tips.slerp,
    rotation: s.rotation,
    view: IDENTITY,
  });
}

describe("summarizeSlerpSphere", () => {
  it("at t = 0 every method is at p, the nose toward the viewer", () => {
    expect(said(QUARTER, 0)).toEqual([
      "The methods go from p to q, the short way: a turn of 90° (a quarter turn).",
      "At t = 0.00, slerp's nose points straight toward you.",
      "All four methods are level with slerp here.",
    ]);
  });

  it("at t = 0.25 lerp and nlerp lag behind slerp; at 0.75 they are ahead; at 0.5 all meet", () => {
    expect(said(QUARTER, 0.25).at(-1)).toBe(
      "lerp and nlerp are 1° behind slerp here; fast slerp is level with slerp.",
    );
    expect(said(QUARTER, 0.75).slice(1)).toEqual([
      "At t = 0.75, slerp's nose points straight down.",
      "lerp and nlerp are 1° ahead of slerp here; fast slerp is level with slerp.",
    ]);
    expect(said(QUARTER, 0.5).slice(1)).toEqual([
      "At t = 0.50, slerp's nose points down and toward you.",
      "All four methods are level with slerp here.",
    ]);
  });

  it("at t = 1 the nose is where q puts it", () => {
    expect(said(QUARTER, 1)[1]).toBe("At t = 1.00, slerp's nose points straight down.");
  });

  it("p·q < 0: the test picks −q, the short way", () => {
    expect(said(FAR, 0.25)[0]).toBe(
      "The methods go from p to −q, the short way: a turn of 90° (a quarter turn).",
    );
  });

  it("p·q < 0 with the test off: the long way, where nlerp falls far behind", () => {
    expect(said(FAR, 0.25, false)).toEqual([
      "The methods go from p to q the long way, a turn of 270° (three quarters of a turn): the short-way test is off.",
      "At t = 0.25, slerp's nose points straight down.",
      "lerp and nlerp are 33° behind slerp here; fast slerp is 1° ahead of slerp.",
    ]);
  });

  it("a half turn: the lead is larger", () => {
    expect(said(quat(0, 1, 0, 0), 0.25).at(-1)).toBe(
      "lerp and nlerp are 8° behind slerp here; fast slerp is 1° ahead of slerp.",
    );
  });

  it("with q v q*, lerp's tip sinks inside the sphere between the ends", () => {
    expect(said(QUARTER, 0.25, true, "conjugate").at(-1)).toBe(
      "With q v q*, lerp's tip sinks inside the sphere.",
    );
    expect(said(QUARTER, 1, true, "conjugate")).toHaveLength(3);
  });

  it("p = q, and q = −p taken the short way: nothing moves", () => {
    expect(said(P, 0.25)[0]).toBe("p and q are the same orientation: nothing moves.");
    expect(said(quat(-1, 0, 0, 0), 0.25)[0]).toBe("p and q are the same orientation: nothing moves.");
  });

  it("a sentence stays the same while t moves within a hundredth", () => {
    expect(said(QUARTER, 0.251)).toEqual(said(QUARTER, 0.252));
  });

  it("lists its keys with N", () => {
    expect(SLERP_SPHERE_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Shift+arrow keys", "N"]);
  });
});

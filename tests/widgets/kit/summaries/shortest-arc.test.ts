import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, fromTo, mul } from "../../../../src/math/quat";
import type { Vec3 } from "../../../../src/math/vec3";
import { Z_AXIS, vec3 } from "../../../../src/math/vec3";
import { stateOf } from "../../../../src/widgets/shortest-arc/readout";
import { START_VIEW } from "../../../../src/widgets/shortest-arc/layout";
import { SHORTEST_ARC_KEYS, summarizeShortestArc } from "../../../../src/widgets/kit/summaries/shortest-arc";

function said(a: Vec3, b: Vec3, plane = false, view: Quat = IDENTITY): string[] {
  const s = stateOf(a, b);
  return summarizeShortestArc({
    a: s.ah,
    b: s.bh,
    theta: (s.theta * 180) / Math.PI,
    axis: s.axis,
    kind: s.case,
    plane: plane ? mul(s.q, fromTo(Z_AXIS, s.ah)) : undefined,
    view,
  });
}

describe("summarizeShortestArc", () => {
  it("the lesson's start: x onto y is a quarter turn about the axis toward you", () => {
    expect(said(vec3(1, 0, 0), vec3(0, 1, 0))).toEqual([
      "a points straight to the right; b points straight up.",
      "The shortest arc from a to b is a turn of 90° (a quarter turn) about the axis through the screen, pointing toward you.",
    ]);
  });

  it("exactly parallel: nothing to turn", () => {
    expect(said(vec3(0, 0, 1), vec3(0, 0, 2))).toEqual([
      "a points straight toward you; b points straight toward you.",
      "a and b point the same way: there is nothing to turn, and q is the identity.",
    ]);
  });

  it("exactly opposite: the collinearity check's half turn, about the perpendicular nearest up", () => {
    expect(said(vec3(1, 0, 0), vec3(-1, 0, 0))[1]).toBe(
      "a and b point opposite ways: any half turn about an axis perpendicular to a will do, and the collinearity check picks the vertical axis, pointing up.",
    );
  });

  it("nearly opposite: the axis is unstable, and said so", () => {
    const b = vec3(-Math.cos(0.01), Math.sin(0.01), 0);
    expect(said(vec3(1, 0, 0), b).slice(1)).toEqual([
      "The shortest arc from a to b is a turn of 179° about the axis through the screen, pointing toward you.",
      "a and b are nearly opposite: a tiny move of b swings this axis right round.",
    ]);
  });

  it("with the aeroplane: its nose ends along b", () => {
    expect(said(vec3(0, 0, 1), vec3(1, 0, 0), true)).toEqual([
      "a points straight toward you; b points straight to the right.",
      "The shortest arc from a to b is a turn of 90° (a quarter turn) about the vertical axis, pointing up.",
      "The aeroplane's nose points straight to the right, along b; its top (tail fin) points straight up.",
    ]);
  });

  it("says directions as the turned view shows them", () => {
    expect(said(vec3(1, 0, 0), vec3(0, 1, 0), false, START_VIEW)).toEqual([
      "a points to the right and toward you; b points straight up.",
      "The shortest arc from a to b is a turn of 90° (a quarter turn) about an axis pointing toward you and to the left.",
    ]);
  });

  it("lists Space with its keys", () => {
    expect(SHORTEST_ARC_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Space", "Shift+arrow keys", "N"]);
  });
});

import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, quat } from "../../../../src/math/quat";
import type { Vec3 } from "../../../../src/math/vec3";
import { vec3 } from "../../../../src/math/vec3";
import { START_VIEW } from "../../../../src/widgets/rotate-vector/layout";
import type { Step } from "../../../../src/widgets/rotate-vector/readout";
import { isZeroW, rotated, showScale, stateOf } from "../../../../src/widgets/rotate-vector/readout";
import {
  ROTATE_VECTOR_KEYS,
  summarizeRotateVector,
} from "../../../../src/widgets/kit/summaries/rotate-vector";

const H = Math.SQRT1_2;

function said(q: Quat, p: Vec3, step: Step = 0, view: Quat = IDENTITY): string[] {
  const s = stateOf(q, p);
  return summarizeRotateVector({
    p: s.p,
    rotated: rotated(s),
    axis: s.axis,
    angle: (s.angle * 180) / Math.PI,
    unit: s.unit,
    scale: showScale(s.normSq),
    step,
    middlePure: isZeroW(s, s.qp.w),
    view,
  });
}

describe("summarizeRotateVector", () => {
  it("the lesson's start: a quarter turn about z takes p from the right to straight up", () => {
    expect(said(quat(H, 0, 0, H), vec3(1, 0, 0))).toEqual([
      "q is a turn of 90° (a quarter turn) about the axis through the screen, pointing toward you.",
      "p points straight to the right; p′ = q p q⁻¹ points straight up.",
    ]);
  });

  it("says the axis and the vectors as the lesson's turned view shows them", () => {
    expect(said(quat(H, 0, 0, H), vec3(1, 0, 0), 0, START_VIEW)).toEqual([
      "q is a turn of 90° (a quarter turn) about an axis pointing toward you and to the left.",
      "p points to the right and slightly toward you; p′ = q p q⁻¹ points straight up.",
    ]);
  });

  it("step 1 with p perpendicular to the axis: q p stays pure", () => {
    expect(said(quat(H, 0, 0, H), vec3(1, 0, 0), 1)[2]).toBe(
      "Step 1: q p stays pure (w = 0), since p is perpendicular to the axis.",
    );
  });

  it("step 1 with p tilted toward the axis: out in the fourth dimension; step 2 back in 3D", () => {
    expect(said(quat(H, 0, 0, H), vec3(1, 0, 1), 1)[2]).toBe(
      "Step 1: q p has w ≠ 0: it is out in the fourth dimension.",
    );
    expect(said(quat(H, 0, 0, H), vec3(1, 0, 1), 2)[2]).toBe(
      "Step 2: (q p) q⁻¹ has w = 0 again: back in 3D, at p′.",
    );
  });

  it("p along the axis does not move", () => {
    expect(said(quat(H, 0, 0, H), vec3(0, 0, 2))[1]).toBe(
      "p points straight toward you, along the axis, so p′ = p: it does not move.",
    );
  });

  it("the identity and the zero vector", () => {
    expect(said(IDENTITY, vec3(0, 0, 0))).toEqual([
      "q is no turn at all.",
      "p is the zero vector: it has no direction, and p′ is zero too.",
    ]);
  });

  it("a half turn sends p to the opposite side", () => {
    expect(said(quat(0, 0, 1, 0), vec3(1, 0, 0))).toEqual([
      "q is a turn of 180° (a half turn) about the vertical axis, pointing up.",
      "p points straight to the right; p′ = q p q⁻¹ points straight to the left.",
    ]);
  });

  it("a q not of length 1: q p q* scales by |q|²", () => {
    expect(said(quat(1, 0, 0, 1), vec3(1, 0, 0)).at(-1)).toBe(
      "|q|² = 2, not 1: q p q⁻¹ keeps the length of p, while the slides' q p q* scales it by 2.",
    );
  });

  it("lists its keys with N", () => {
    expect(ROTATE_VECTOR_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Shift+arrow keys", "N"]);
  });
});

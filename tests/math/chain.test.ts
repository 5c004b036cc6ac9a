import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { chainPoses, endEffector } from "../../src/math/chain";
import { IDENTITY, fromAxisAngle, mul, normalize, quat, rotate } from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { CHAIN, expectClose, unitQuat } from "./support";

const OFFSETS = [V.vec3(0, 1.2, 0), V.vec3(0.3, 1, -0.2), V.vec3(0, 0.8, 0.5)];

describe("chainPoses: forward kinematics of quaternion joints", () => {
  it("Q_k = q1 … qk, each link starts at the last one's tip and ends at it plus its offset turned by Q_k", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, (q1, q2, q3) => {
        const base = V.vec3(0.5, -1, 2);
        const poses = chainPoses([q1, q2, q3], OFFSETS, base);
        const Q = [q1, mul(q1, q2), mul(mul(q1, q2), q3)];
        let tip = base;
        poses.forEach((p, k) => {
          const Qk = Q[k] ?? IDENTITY;
          expectClose(p.orientation, Qk, CHAIN);
          expectClose(p.start, tip, CHAIN);
          tip = V.add(tip, rotate(Qk, OFFSETS[k] ?? V.ZERO));
          expectClose(p.end, tip, CHAIN);
          // Rotations do not stretch: each link keeps its length.
          expect(V.distance(p.start, p.end)).toBeCloseTo(V.length(OFFSETS[k] ?? V.ZERO), 12);
        });
        expectClose(endEffector(poses).position, tip, CHAIN);
        return true;
      }),
      { numRuns: 300 },
    );
  });

  it("keeps each orientation a unit quaternion, even from joints that are not", () => {
    const poses = chainPoses([quat(2, 0, 0, 0), quat(0, 3, 0, 0), quat(1, 1, 0, 0)], OFFSETS);
    for (const p of poses)
      expect(Math.hypot(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)).toBeCloseTo(
        1,
        14,
      );
    // 1 · i · (1 + i) = −1 + i, scaled to unit length.
    expectClose(poses[2]?.orientation ?? IDENTITY, normalize(quat(-1, 1, 0, 0)), CHAIN);
  });

  it("a quarter turn at the first joint carries the whole arm with it", () => {
    const turn = fromAxisAngle(V.Z_AXIS, Math.PI / 2);
    const straight = endEffector(chainPoses([IDENTITY, IDENTITY, IDENTITY], OFFSETS)).position;
    const turned = endEffector(chainPoses([turn, IDENTITY, IDENTITY], OFFSETS)).position;
    expectClose(turned, rotate(turn, straight), CHAIN);
  });

  it("refuses joints and offsets of different counts, and puts the end of no links at the base", () => {
    expect(() => chainPoses([IDENTITY], OFFSETS)).toThrow(RangeError);
    expect(endEffector(chainPoses([], []))).toEqual({ position: V.ZERO, orientation: IDENTITY });
  });
});

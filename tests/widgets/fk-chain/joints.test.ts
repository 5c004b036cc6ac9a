import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { chainPoses, endEffector } from "../../../src/math/chain";
import { fromAxisAngle, mul, rotate } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { ARM_OFFSETS } from "../../../src/scene/arm-layout";
import { RAD_PER_DEG } from "../../../src/widgets/kit/format";
import { FK_AXES, jointQuats } from "../../../src/widgets/fk-chain/joints";
import { CHAIN, expectClose } from "../../math/support";

const angle = fc.double({ min: -180, max: 180, noNaN: true });

describe("forward kinematics of a chain of quaternion joints", () => {
  it("with every joint at 0° the arm stands straight up, 3 units tall", () => {
    const { position, orientation } = endEffector(chainPoses(jointQuats([0, 0, 0]), ARM_OFFSETS));
    expectClose(position, V.vec3(0, 3, 0), CHAIN);
    expectClose(orientation, { w: 1, x: 0, y: 0, z: 0 }, CHAIN);
  });

  it("a worked example: 90° at the shoulder lays links 2 and 3 along +Z", () => {
    const { position } = endEffector(chainPoses(jointQuats([0, 90, 0]), ARM_OFFSETS));
    expectClose(position, V.vec3(0, 1.2, 1.8), CHAIN);
  });

  it("link k is turned by q1 q2 … qk, and its tip is the sum of the rotated offsets", () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        const [q1, q2, q3] = [a, b, c].map((d, k) => fromAxisAngle(FK_AXES[k] ?? V.Y_AXIS, d * RAD_PER_DEG));
        if (!q1 || !q2 || !q3) return false;
        const Q2 = mul(q1, q2);
        const Q3 = mul(Q2, q3);
        const tip = V.add(
          V.add(rotate(q1, ARM_OFFSETS[0] ?? V.ZERO), rotate(Q2, ARM_OFFSETS[1] ?? V.ZERO)),
          rotate(Q3, ARM_OFFSETS[2] ?? V.ZERO),
        );
        const poses = chainPoses([q1, q2, q3], ARM_OFFSETS);
        expectClose(poses[2]?.end ?? V.ZERO, tip, CHAIN);
        expectClose(poses[2]?.orientation ?? q1, Q3, CHAIN);
        // Each link keeps its length: rotations do not stretch.
        poses.forEach((p, k) => {
          expect(V.distance(p.start, p.end)).toBeCloseTo(V.length(ARM_OFFSETS[k] ?? V.ZERO), 12);
        });
        return true;
      }),
      { numRuns: 300 },
    );
  });

  it("joint order matters: the same turns in another order put the tip elsewhere", () => {
    const axes = [V.X_AXIS, V.Z_AXIS, V.X_AXIS];
    const one = endEffector(chainPoses(jointQuats([90, 90, 0], axes), ARM_OFFSETS)).position;
    const two = endEffector(
      chainPoses(jointQuats([90, 90, 0], [V.Z_AXIS, V.X_AXIS, V.X_AXIS]), ARM_OFFSETS),
    ).position;
    expect(V.distance(one, two)).toBeGreaterThan(0.5);
  });
});

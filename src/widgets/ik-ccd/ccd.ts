/**
 * Cyclic coordinate descent (CCD) for a three-link arm with ball joints: one iteration
 * turns one joint, last to first and round again, by the shortest arc (src/math's fromTo)
 * that takes the direction from that joint to the end effector onto the direction from
 * it to the target. The state is (target, number of iterations) from one fixed starting
 * pose, so a link or a reload shows exactly the same arm.
 */
import type { LinkPose } from "../../math/chain";
import { chainPoses, endEffector } from "../../math/chain";
import type { Quat } from "../../math/quat";
import { conj, fromAxisAngle, fromTo, mul, normalize } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { ARM_OFFSETS } from "../../scene/arm-layout";
import { RAD_PER_DEG } from "../kit/format";

export const REACH = ARM_OFFSETS.reduce((s, o) => s + V.length(o), 0);
/** Close enough to call it reached: a hundredth of the shortest link, far below what the eye sees. */
export const TOLERANCE = 1e-3;
/**
 * Shorter than this, a vector has no direction worth turning towards: the target (or the
 * end effector) sits on the joint itself. Far above rounding (1e-16 of a unit arm), far
 * below anything visible.
 */
const NO_DIRECTION = 1e-9;
/** The arm starts bent, in the XY plane: a straight arm pointing away from the target is a poor first demo. */
export const START: readonly Quat[] = [
  fromAxisAngle(V.Z_AXIS, 15 * RAD_PER_DEG),
  fromAxisAngle(V.Z_AXIS, 35 * RAD_PER_DEG),
  fromAxisAngle(V.Z_AXIS, 35 * RAD_PER_DEG),
];

/** The joint the iteration with this index turns: the last joint first (the classic order). */
export function jointOf(iteration: number, joints = ARM_OFFSETS.length): number {
  return joints - 1 - (iteration % joints);
}

export interface Step {
  readonly locals: Quat[];
  /** False when the joint had no direction to turn by (the target or the end effector on it). */
  readonly turned: boolean;
}

/** One CCD iteration on joint j. */
export function ccdStep(locals: readonly Quat[], target: Vec3, j: number, offsets = ARM_OFFSETS): Step {
  const poses = chainPoses(locals, offsets);
  const joint = poses[j]?.start ?? V.ZERO;
  const toEnd = V.sub(endEffector(poses).position, joint);
  const toTarget = V.sub(target, joint);
  if (V.length(toEnd) < NO_DIRECTION || V.length(toTarget) < NO_DIRECTION)
    return { locals: [...locals], turned: false };
  // The turn is in world space; the joint's local quaternion is in its parent's frame:
  // Q_j' = r Q_j, so q_j' = Q_(j−1)⁻¹ r Q_(j−1) q_j.
  const r = fromTo(toEnd, toTarget);
  const parent = j > 0 ? poses[j - 1]?.orientation : undefined;
  const next = [...locals];
  const q = locals[j];
  if (!q) return { locals: next, turned: false };
  next[j] = normalize(parent ? mul(mul(conj(parent), mul(r, parent)), q) : mul(r, q));
  return { locals: next, turned: true };
}

export interface Solution {
  readonly locals: Quat[];
  readonly poses: LinkPose[];
  readonly end: Vec3;
  readonly distance: number;
  readonly reached: boolean;
  /** The target is farther from the base than the arm is long. */
  readonly outOfReach: boolean;
  /** The target is at the base: the first joint has no direction towards it. */
  readonly atBase: boolean;
  /** The joint the next iteration turns. */
  readonly nextJoint: number;
}

/** The arm after `iterations` CCD iterations towards `target`, from START. */
export function solve(target: Vec3, iterations: number): Solution {
  let locals = [...START];
  for (let i = 0; i < iterations; i++) locals = ccdStep(locals, target, jointOf(i)).locals;
  const poses = chainPoses(locals, ARM_OFFSETS);
  const end = endEffector(poses).position;
  const distance = V.distance(end, target);
  return {
    locals,
    poses,
    end,
    distance,
    reached: distance <= TOLERANCE,
    outOfReach: V.length(target) > REACH,
    atBase: V.length(target) < NO_DIRECTION,
    nextJoint: jointOf(iterations),
  };
}

/**
 * <fk-chain>'s joints, without the DOM: three links standing up (+Y), the base turning
 * about Y, the two others bending about X; from the angles in degrees, each joint's
 * quaternion and the end effector's position and orientation (src/math/chain.ts).
 */
import { chainPoses, endEffector } from "../../math/chain";
import type { Quat } from "../../math/quat";
import { fromAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { ARM_OFFSETS } from "../../scene/arm-layout";
import { RAD_PER_DEG } from "../kit/format";

export const FK_AXES: readonly Vec3[] = [V.Y_AXIS, V.X_AXIS, V.X_AXIS];
export const AXIS_NAMES = ["Y", "X", "X"] as const;

/** The joints' quaternions for angles in degrees, each about its own axis. */
export function jointQuats(anglesDeg: readonly number[], axes: readonly Vec3[] = FK_AXES): Quat[] {
  return anglesDeg.map((a, k) => fromAxisAngle(axes[k] ?? V.Y_AXIS, a * RAD_PER_DEG));
}

export interface FkState {
  readonly angles: readonly number[];
  readonly locals: Quat[];
  readonly position: Vec3;
  readonly orientation: Quat;
}

export function fkState(anglesDeg: readonly number[]): FkState {
  const locals = jointQuats(anglesDeg);
  const { position, orientation } = endEffector(chainPoses(locals, ARM_OFFSETS));
  return { angles: anglesDeg, locals, position, orientation };
}

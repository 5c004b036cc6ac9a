/**
 * Forward kinematics of a chain of joints, each joint a quaternion: link k's world
 * orientation is Q_k = q1 q2 … qk (each joint turns in the frame of the link before it),
 * and link k runs from the tip of link k − 1 to that point plus its offset turned by Q_k.
 * Pure, on mul and rotate; <fk-chain> poses its arm with it and <ik-ccd> searches with it.
 */
import type { Quat } from "./quat";
import { IDENTITY, mul, normalize, rotate } from "./quat";
import type { Vec3 } from "./vec3";
import * as V from "./vec3";

export interface LinkPose {
  /** Q_k = q1 … qk, the link's orientation in the world. */
  readonly orientation: Quat;
  /** Where the link starts: its joint. */
  readonly start: Vec3;
  /** Where it ends: the next joint, or the end effector for the last link. */
  readonly end: Vec3;
}

/**
 * The pose of every link, from the joints' local quaternions and the links' offsets (each
 * in its own link's frame). Renormalized after each product: a long chain of products
 * drifts off the unit sphere, and a drifted Q_k would scale nothing here (rotate divides
 * by |q|²) but would show in the orientation readout.
 */
export function chainPoses(
  locals: readonly Quat[],
  offsets: readonly Vec3[],
  base: Vec3 = V.ZERO,
): LinkPose[] {
  if (locals.length !== offsets.length) throw new RangeError("one offset per joint");
  const poses: LinkPose[] = [];
  let orientation = IDENTITY;
  let start = base;
  locals.forEach((q, k) => {
    orientation = normalize(mul(orientation, q));
    const end = V.add(start, rotate(orientation, offsets[k] ?? V.ZERO));
    poses.push({ orientation, start, end });
    start = end;
  });
  return poses;
}

/** The end effector: the last link's tip and orientation (the base and identity for no links). */
export function endEffector(poses: readonly LinkPose[]): { position: Vec3; orientation: Quat } {
  const last = poses.at(-1);
  return last
    ? { position: last.end, orientation: last.orientation }
    : { position: V.ZERO, orientation: IDENTITY };
}

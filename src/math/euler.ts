/**
 * Yaw–pitch–roll, in radians: yaw about Y (up), pitch about X, roll about Z (the nose),
 * intrinsic, so q = qYaw · qPitch · qRoll. This is three.js's order 'YXZ', and a gimbal
 * whose outermost ring is yaw. With the aeroplane of the 3D lessons (nose along +Z,
 * wings along X, up along Y) they turn about a pilot's axes, but are right-handed about
 * them, which is not a pilot's sign for all three: a positive pitch lowers the nose and a
 * positive yaw turns it to the left (+X), where a pilot's positive pitch raises the nose
 * and positive yaw turns it right; a positive roll dips the right wing, as a pilot's does.
 */
import type { Quat } from "./quat";
import { conj, mul, quat } from "./quat";
import { toMat3 } from "./mat3";

export interface Euler {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

export interface EulerReading extends Euler {
  /** Pitch is ±90° (within the tolerance): yaw and roll turn about one axis. */
  readonly locked: boolean;
}

/**
 * How close to ±90° pitch must be to count as locked: 1e-9 rad (5.7e-8°).
 * A quaternion built at exactly ±90° reads back within ~1e-15 rad of it (cos pitch is
 * found from entries of the matrix with rounding errors of a few ε), and one that went
 * through several products or a matrix round trip within ~1e-13; 1e-9 catches them
 * all. The split forced at the lock (roll = 0) then moves the round trip by at most
 * about tolerance × |roll| < 4e-9, far below what a student can see, while every pitch a
 * slider can set (steps of 0.1°, 1.7e-3 rad) away from ±90° is read as not locked.
 */
export const LOCK_TOLERANCE = 1e-9;

export function fromEuler({ yaw, pitch, roll }: Euler): Quat {
  const qYaw = quat(Math.cos(yaw / 2), 0, Math.sin(yaw / 2), 0);
  const qPitch = quat(Math.cos(pitch / 2), Math.sin(pitch / 2), 0, 0);
  const qRoll = quat(Math.cos(roll / 2), 0, 0, Math.sin(roll / 2));
  return mul(mul(qYaw, qPitch), qRoll);
}

/**
 * The yaw, pitch and roll of q, with yaw and roll in (−π, π] and pitch in [−π/2, π/2].
 *
 * With R = Ry(yaw) Rx(pitch) Rz(roll): m12 = −sin pitch, (m02, m22) = cos pitch ·
 * (sin yaw, cos yaw), (m10, m11) = cos pitch · (sin roll, cos roll). Pitch comes from
 * atan2(−m12, |(m02, m22)|) rather than asin(−m12), which loses half its digits near ±90°.
 *
 * At the lock (pitch ±90°) cos pitch = 0 and only yaw − roll (at +90°) or yaw + roll (at
 * −90°) is determined: it returns roll = 0 and puts all of that angle in yaw, read from
 * (m00, m20) = (cos, −sin)(yaw ∓ roll). fromEuler of the result is ±q.
 */
export function toEuler(q: Quat, tolerance: number = LOCK_TOLERANCE): EulerReading {
  const m = toMat3(q);
  const cosPitch = Math.hypot(m[2], m[8]);
  const pitch = Math.atan2(-m[5], cosPitch);
  if (Math.PI / 2 - Math.abs(pitch) <= tolerance) {
    return { yaw: angle(-m[6], m[0]), pitch, roll: 0, locked: true };
  }
  const yaw = angle(m[2], m[8]);
  // Near the lock, yaw is read from entries of size cos pitch and carries an error of
  // about ε / cos pitch. Reading roll from (m10, m11) would add an independent error of
  // the same size; reading it from what is left of q once yaw and pitch are undone makes
  // roll absorb yaw's error instead, so fromEuler(toEuler(q)) stays within rounding of ±q.
  const rest = mul(conj(fromEuler({ yaw, pitch, roll: 0 })), q);
  return { yaw, pitch, roll: wrap(2 * Math.atan2(rest.z, rest.w)), locked: false };
}

/** An angle in (−π, π]. */
export function wrap(a: number): number {
  if (a > Math.PI) return a - 2 * Math.PI;
  if (a <= -Math.PI) return a + 2 * Math.PI;
  return a;
}

/** atan2 in (−π, π]: Math.atan2 gives −π for a −0 sine, the same direction as π. */
export function angle(sin: number, cos: number): number {
  const a = Math.atan2(sin, cos);
  return a === -Math.PI ? Math.PI : a;
}

/**
 * The three classic mistakes of moving a rotation between tools, each as the rotation it
 * really gives, in the course's own convention (w first; right-handed, y up; yaw, pitch,
 * roll intrinsic Y, X, Z). Pure: the lesson's convention table draws and says them, and the
 * tests pin them. Each takes the rotation the student meant and returns the one they get.
 */
import type { Euler } from "./euler";
import type { Quat } from "./quat";
import { angleBetween } from "./quat";
import { fromComponents, fromEulerOrder, quatFromAxes, toComponents } from "./convention";

/**
 * 1. Numbers written w last (three.js, Unity, gl-matrix, SciPy: x, y, z, w) typed into a
 *    w-first API (the slides, R's `as.Q4`, Eigen's constructor): x is read as w, y as x, z
 *    as y and w as z. The four numbers are still a unit quaternion, so nothing complains.
 */
export function wLastReadAsWFirst(q: Quat): Quat {
  return fromComponents(toComponents(q, "xyzw"), "wxyz");
}

/**
 * 2. A quaternion of the course's right-handed axes given to Unity as it is. Unity reads the
 *    same four numbers in its left-handed axes, whose z points the other way: in the
 *    course's axes the result is the mirror image M R M of the rotation (M flips z), which
 *    is (w, −x, −y, z). Yaw and pitch turn the other way; roll, about the flipped axis, the
 *    same way (M R_Y(ψ) R_X(θ) R_Z(φ) M = R_Y(−ψ) R_X(−θ) R_Z(φ)).
 */
export function unconvertedInUnity(q: Quat): Quat {
  return quatFromAxes(q, "unity");
}

/**
 * 3. The course's yaw, pitch and roll (intrinsic Y, X, Z) typed into three.js's
 *    `new Euler(pitch, yaw, roll)`, whose default order is 'XYZ': the same three angles
 *    about the same axes, turned in another order (X first).
 */
export function wrongEulerOrder({ yaw, pitch, roll }: Euler): Quat {
  return fromEulerOrder({ x: pitch, y: yaw, z: roll }, "XYZ");
}

/** How far a mistaken pose is from the meant one: the angle of the turn between them, in [0, π]. */
export function offBy(meant: Quat, got: Quat): number {
  return angleBetween(meant, got);
}

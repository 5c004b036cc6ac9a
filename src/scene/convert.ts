/**
 * The one place where our quaternions (w FIRST, as on the slides) meet three.js's
 * (x, y, z, w). Every 3D widget converts through here, so the order is decided once.
 */
import { Quaternion } from "three";
import type { Quat } from "../math/quat";
import { quat } from "../math/quat";

/** Writes q into `out` (a new Quaternion by default), as three.js orders it: x, y, z, w. */
export function toThree(q: Quat, out: Quaternion = new Quaternion()): Quaternion {
  return out.set(q.x, q.y, q.z, q.w);
}

export function fromThree(t: Quaternion): Quat {
  return quat(t.w, t.x, t.y, t.z);
}

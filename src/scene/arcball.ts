/**
 * Shoemake's arcball, on quaternions: a drag from one point of the screen to another turns
 * the view by the shortest arc between the two points lifted onto a sphere. Unlike a
 * yaw/pitch orbit it has no angles to lock, so it turns freely at every orientation.
 * Pure (no DOM, no three.js): screen positions come in as camera-plane coordinates, x to
 * the right and y up, in the units of the scene. The camera looks down −Z, so camera
 * space is screen right = +X, up = +Y, towards the viewer = +Z.
 */
import type { Quat } from "../math/quat";
import { conj, fromAxisAngle, fromTo, mul, normalize, rotate } from "../math/quat";
import type { Vec3 } from "../math/vec3";
import { vec3 } from "../math/vec3";
import * as V from "../math/vec3";

/**
 * The point of the sphere of `radius` (centred on the origin) seen at (x, y): on its front
 * half when (x, y) is over the sphere, else the nearest point of its rim, so that a drag
 * beyond the edge still turns about the view axis, as Shoemake's arcball does.
 */
export function spherePoint(x: number, y: number, radius = 1): Vec3 {
  const d2 = x * x + y * y;
  const r2 = radius * radius;
  if (d2 < r2) return vec3(x, y, Math.sqrt(r2 - d2));
  const d = Math.sqrt(d2);
  // At the exact centre of a zero-size sphere there is no direction: face the viewer.
  if (d === 0) return vec3(0, 0, radius);
  return vec3((x / d) * radius, (y / d) * radius, 0);
}

/** The turn, in camera space, of a drag from `from` to `to` (both camera-plane points). */
export function arcballTurn(from: { x: number; y: number }, to: { x: number; y: number }, radius = 1): Quat {
  const a = spherePoint(from.x, from.y, radius);
  const b = spherePoint(to.x, to.y, radius);
  return normalize(fromTo(a, b));
}

/**
 * The view after a drag: the camera-space turn applied after the view at the drag's start.
 * Renormalized because a long drag is many products, and drift would show as a scaling.
 */
export function dragView(start: Quat, turn: Quat): Quat {
  return normalize(mul(turn, start));
}

/** A world direction seen at camera point (x, y) on the sphere, through the view rotation. */
export function worldDirectionAt(view: Quat, x: number, y: number, radius = 1): Vec3 {
  return V.normalize(rotate(conj(view), spherePoint(x, y, radius)));
}

export type ArrowKey = "ArrowLeft" | "ArrowRight" | "ArrowUp" | "ArrowDown";

export function isArrowKey(key: string): key is ArrowKey {
  return key === "ArrowLeft" || key === "ArrowRight" || key === "ArrowUp" || key === "ArrowDown";
}

/**
 * The camera-space turn of one arrow key by `step` radians: ←/→ about the screen's up
 * axis, ↑/↓ about its horizontal one, so that what is in front moves the way the arrow
 * points.
 */
export function keyTurn(key: ArrowKey, step: number): Quat {
  switch (key) {
    case "ArrowLeft":
      return fromAxisAngle(V.Y_AXIS, -step);
    case "ArrowRight":
      return fromAxisAngle(V.Y_AXIS, step);
    case "ArrowUp":
      return fromAxisAngle(V.X_AXIS, -step);
    case "ArrowDown":
      return fromAxisAngle(V.X_AXIS, step);
  }
}

/** A world vector turned by a camera-space turn, seen through `view`: conj(view) · turn · view. */
export function turnInView(view: Quat, turn: Quat, v: Vec3): Vec3 {
  return rotate(conj(view), rotate(turn, rotate(view, v)));
}

/**
 * Where <ik-ccd>'s target is on the screen, without the DOM: the camera sees the world
 * turned by the view and lowered by LIFT, and the target moves in the plane of the screen
 * at its own depth, so a drag or an arrow key changes only what the student sees change.
 */
import type { Quat } from "../../math/quat";
import { conj, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import type { ArrowKey } from "../../scene/arcball";
import { LIFT } from "../../scene/arm-layout";

/** An arrow key moves the target by a tenth of a unit in the plane of the screen. */
export const KEY_MOVE = 0.1;

const LOWERED = V.vec3(0, -LIFT, 0);

/** Two decimals for a dragged target: a shared link should not carry fifteen. */
export function round2(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 100) / 100 + 0;
  return V.vec3(r(v.x), r(v.y), r(v.z));
}

/** The camera-space position of a world point: turned by the view, then lowered with the world. */
export function toCamera(view: Quat, p: Vec3): Vec3 {
  return V.add(rotate(view, p), LOWERED);
}

export function fromCamera(view: Quat, c: Vec3): Vec3 {
  return rotate(conj(view), V.sub(c, LOWERED));
}

/** The target moved by an arrow key in the plane of the screen, its depth kept, to two decimals. */
export function keyMoved(view: Quat, target: Vec3, key: ArrowKey): Vec3 {
  const c = toCamera(view, target);
  const dx = key === "ArrowLeft" ? -KEY_MOVE : key === "ArrowRight" ? KEY_MOVE : 0;
  const dy = key === "ArrowDown" ? -KEY_MOVE : key === "ArrowUp" ? KEY_MOVE : 0;
  return round2(fromCamera(view, V.vec3(c.x + dx, c.y + dy, c.z)));
}

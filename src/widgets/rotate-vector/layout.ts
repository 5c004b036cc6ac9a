/**
 * Where <rotate-vector> puts things, in scene units: pure, so that the e2e tests can find
 * the tip of p on the screen from the same numbers the widget draws with.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul, rotate, vectorPart } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import type { RotateVectorState } from "./readout";
import { rotatedByConjugate } from "./readout";
import { RAD_PER_DEG } from "../kit/format";

/** Half the height the camera sees. */
export const HALF_HEIGHT = 1.9;
/** The longest arrow is drawn this long: the view's height with room for its label. */
export const FIT = 1.45;
/**
 * The view zooms out to fit q p q* at most this far: |q|² = 4 (the lesson's 2q) still fits,
 * and the sphere of p stays a quarter of the longest arrow, big enough to read and drag.
 * A longer q p q* runs off the view; its length is in the sentence below it.
 */
export const MAX_ZOOM_OUT = 4;
/** The starting view: a look from a little above and to the right, so the depth of p reads. */
export const START_VIEW: Quat = mul(
  fromAxisAngle(V.X_AXIS, 20 * RAD_PER_DEG),
  fromAxisAngle(V.Y_AXIS, -30 * RAD_PER_DEG),
);

/** The radius of the sphere p is dragged on: its own length, or 1 for the zero vector. */
export function sphereRadius(p: Vec3): number {
  const r = V.length(p);
  return r > 0 ? r : 1;
}

/** The world length that the view fits into FIT: the longest arrow, within MAX_ZOOM_OUT. */
export function extentOf(s: RotateVectorState): number {
  const r = sphereRadius(s.p);
  const longest = Math.max(r, V.length(vectorPart(s.qp)), s.unit ? 0 : V.length(rotatedByConjugate(s)));
  return Math.min(longest, MAX_ZOOM_OUT * r);
}

/** Scene units per world unit. */
export function sceneScale(s: RotateVectorState): number {
  return FIT / extentOf(s);
}

/** A world point as the camera sees it, in camera-plane scene units (x right, y up, z to the viewer). */
export function cameraOf(view: Quat, scale: number, world: Vec3): Vec3 {
  // The world group is turned by the view quaternion and its lengths drawn `scale` times.
  return V.scale(rotate(view, world), scale);
}

/**
 * Where <shortest-arc> puts things, in scene units: pure, so that the e2e tests find the
 * arrow tips on the screen from the same numbers the widget draws with.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import { X_AXIS, Y_AXIS } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";

/** The radius of the sphere the two directions are dragged on. */
export const SPHERE = 1.5;
/** Half the height the camera sees: the sphere and the arrow heads with a margin. */
export const HALF_HEIGHT = 1.9;
/** The starting view: a three-quarter look from above, so that the depth of a and b reads. */
export const START_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 20 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -35 * RAD_PER_DEG),
);

/**
 * The three-link arm of <fk-chain> and <ik-ccd> and the view of it, in scene units: pure,
 * so that the unit tests and the e2e tests find the arm (and the target) on the screen from
 * the same numbers the widgets draw with.
 */
import type { Quat } from "../math/quat";
import { fromAxisAngle, mul } from "../math/quat";
import type { Vec3 } from "../math/vec3";
import { X_AXIS, Y_AXIS, vec3 } from "../math/vec3";

/** The links standing up (+Y) from their joints, 1.2, 1.0 and 0.8 long: a reach of 3. */
export const ARM_OFFSETS: readonly Vec3[] = [vec3(0, 1.2, 0), vec3(0, 1.0, 0), vec3(0, 0.8, 0)];
/** Half the height the camera sees: an arm of reach 3 standing up, with a margin. */
export const HALF_HEIGHT = 2.7;
/** The world is lowered by this much, so that an arm standing on the floor fills the view. */
export const LIFT = 1.4;
/**
 * A look from a little above (20°), turned 45° about the vertical: <fk-chain>'s joints 2
 * and 3 bend in a plane turned 30° by joint 1, so this sees that plane 15° off square-on,
 * the bend clear and the depth still readable.
 */
export const START_VIEW: Quat = mul(fromAxisAngle(X_AXIS, Math.PI / 9), fromAxisAngle(Y_AXIS, Math.PI / 4));

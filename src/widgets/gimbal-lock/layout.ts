/**
 * Where <gimbal-lock> puts things, in scene units, and in which colours: pure, so that the
 * e2e tests can find the plane on the screen from the numbers the widget draws with.
 *
 * Each ring is drawn as the circle its axis turns things along (perpendicular to its axis,
 * as 3D editors draw a gimbal): so at the lock, where the roll axis has been pitched onto
 * the yaw axis, the yaw and roll rings lie in one plane.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import { X_AXIS, Y_AXIS } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";
import type { AngleName } from "./gimbal";

/** Ring radii, outermost first; the aeroplane's wing tips reach 1.22. */
export const RADIUS: Readonly<Record<AngleName, number>> = { yaw: 1.9, pitch: 1.64, roll: 1.38 };
/** The rings' tube radius, and that of the halo around a locked ring. */
export const TUBE = 0.035;
export const HALO_TUBE = 0.1;
/**
 * The stubs that show each ring's axis, from `inner` to `outer` along ±axis. The roll stubs
 * sit inside the yaw stubs' radius, so that at the lock they line up with them on one line.
 */
export const STUB: Readonly<Record<AngleName, { readonly inner: number; readonly outer: number }>> = {
  yaw: { inner: 1.98, outer: 2.34 },
  pitch: { inner: 1.7, outer: 1.96 },
  roll: { inner: 1.44, outer: 1.74 },
};
/** Half the height the camera sees: the yaw stubs with a margin. */
export const HALF_HEIGHT = 2.5;
/** The arcball's sphere: about the rings' size, so a drag across them is a half turn. */
export const ARCBALL_RADIUS = 2.0;

/**
 * Okabe and Ito's colour-blind-safe palette: blue, orange and reddish purple stay apart
 * for every common colour vision deficiency, and apart from the aeroplane's red nose.
 */
export const RING_COLOUR: Readonly<Record<AngleName, number>> = {
  yaw: 0x0072b2,
  pitch: 0xe69f00,
  roll: 0xcc79a7,
};
export const RING_CSS: Readonly<Record<AngleName, string>> = {
  yaw: "#0072b2",
  pitch: "#e69f00",
  roll: "#cc79a7",
};

/** The starting view: from the front right and a little above, so all three rings read as rings. */
export const START_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 22 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -40 * RAD_PER_DEG),
);

/* ------------------------------------------------------------ the comparison panel */

/** Half the height of the comparison view; its two stations sit left and right of the centre. */
export const COMPARE_HALF_HEIGHT = 1.55;
export const STATION_X = 1.6;
/** The sphere the nose's direction is traced on (the aeroplane inside it is drawn smaller). */
export const NOSE_SPHERE = 1.2;
/** Looking down from high above the front: the presets' paths run near the top of the sphere. */
export const COMPARE_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 58 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -30 * RAD_PER_DEG),
);
export const EULER_PATH_COLOUR = 0xd55e00;
export const SLERP_PATH_COLOUR = 0x009e73;

/**
 * Where <compose-order> puts things, in scene units, and the colours that tie each factor's
 * axis in the pictures to its name in the controls: pure, so that the e2e tests can aim
 * at the same numbers the widget draws with.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import { X_AXIS, Y_AXIS } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";

/** Half the length of the world axes drawn through the origin. */
export const AXIS_LENGTH = 1.55;
/** Half the length of a factor's axis: short of the world axes, so their letters stay clear. */
export const FACTOR_AXIS_LENGTH = 1.35;
/** The arc of a turn: its radius about the axis, its height along it, its thickness. */
export const ARC_RADIUS = 0.5;
export const ARC_HEIGHT = 1.1;
export const ARC_TUBE = 0.028;
/** Half the height the camera sees: the axes' labels and the wings with a margin. */
export const HALF_HEIGHT = 1.95;
/**
 * A three-quarter look from 28° above: all three world axes read, and an arc about the
 * vertical axis shows as an ellipse half as tall as wide rather than a sliver.
 */
export const START_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 28 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -35 * RAD_PER_DEG),
);
/**
 * q1's axis and q2's: magenta and teal, apart from the aeroplane's red, blue, green and
 * orange, and mid-tone, so that both read on the light and on the dark surface.
 */
export const Q1_COLOUR = 0xc2187a;
export const Q2_COLOUR = 0x08908a;
/** The world axes and their letters: a mid grey, quiet beside the two coloured axes. */
export const WORLD_AXIS_COLOUR = 0x80868f;

/**
 * Where <rotation-average> puts things, in camera-plane units (x right, y up): pure, so
 * that the e2e tests find a member on the screen from the same numbers the widget draws
 * with. The members sit on a ring, the two means side by side in its middle; the view
 * turns their orientations, never their places, so a member is always where it was.
 */
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import { X_AXIS, Y_AXIS } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";
import { MEMBERS } from "./cluster";

/** Half the height the camera sees: the ring and a member's wings with a margin. */
export const HALF_HEIGHT = 3.3;
/** The ring is wider than tall, to fill a 4:3 stage. */
const RING_X = 3.1;
const RING_Y = 2.35;
/** Members at this scale are about 1.2 units across: six fit round the ring without touching. */
export const MEMBER_SCALE = 0.5;
export const MEAN_SCALE = 0.62;
/** A press within this distance of a member's centre grabs it (about its wingspan). */
export const GRAB = 0.75;
/** The arcball radius of a member's own drag. */
export const MEMBER_BALL = 0.8;

export interface Point {
  readonly x: number;
  readonly y: number;
}

export const MEMBER_AT: readonly Point[] = Array.from({ length: MEMBERS }, (_, i) => {
  const a = (90 - 60 * i) * RAD_PER_DEG;
  return { x: RING_X * Math.cos(a), y: RING_Y * Math.sin(a) };
});

export const MARKLEY_AT: Point = { x: -0.85, y: 0 };
export const NAIVE_AT: Point = { x: 0.85, y: 0 };

/** A three-quarter look from above, so that each plane's depth reads. */
export const START_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 20 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -30 * RAD_PER_DEG),
);

/** The member nearest to camera point p, if p is close enough to grab it. */
export function memberAt(p: Point): number | undefined {
  let best: number | undefined;
  let bestD = GRAB;
  MEMBER_AT.forEach((m, i) => {
    const d = Math.hypot(m.x - p.x, m.y - p.y);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  });
  return best;
}

/**
 * What <compose-order> plays, without the DOM: the product A·B of two rotations built up
 * in two stages as the scrubber s runs from 0 to 2. Both readings end at A·B:
 *
 * - about the WORLD axes (the product read right to left): B first, then A, each about
 *   the fixed world axes. q(s) = B^s for s ≤ 1, A^(s−1) · B after.
 * - about the BODY axes (read left to right): A first, about the world axes, then B about
 *   the plane's own, already turned axes. q(s) = A^s for s ≤ 1, A · B^(s−1) after.
 *
 * q^t is the first fraction t of q's own turn, t·θ about q's axis: slerp(1, q; t) the long
 * way when θ is over 180°, so that q^1 is q itself and not −q. Pure: the unit tests and
 * the e2e tests check the widget against these, and these against src/math's mul.
 */
import type { Quat } from "../../math/quat";
import { IDENTITY, fromAxisAngle, mul, rotate, toAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import type { StepPosition } from "../base";
import { positionAmong, stopFrom } from "../kit/steps";

export type Frame = "world" | "body";
export const FRAMES: readonly Frame[] = ["world", "body"];

export function isFrame(text: string): text is Frame {
  return (FRAMES as readonly string[]).includes(text);
}

/** The scrubber's range: one unit of s per rotation. */
export const S_MAX = 2;

/** The factors of one view's product, left · right: q2 q1 has left q2, right q1. */
export interface Product {
  readonly left: Quat;
  readonly right: Quat;
}

export function clampS(s: number): number {
  return Number.isFinite(s) ? Math.min(S_MAX, Math.max(0, s)) : 0;
}

/**
 * q^t: the first fraction t ∈ [0, 1] of q's turn, t·θ about q's axis. This equals
 * slerp(1, q; t, { shortest: false }) (the unit tests check it), but is built from
 * toAxisAngle, the same axis the widget draws: for q = −1 + (a rounding-sized vector),
 * a full turn whose axis is anyone's guess, slerp would turn about +x while the drawn
 * axis points along that tiny vector.
 */
export function partial(q: Quat, t: number): Quat {
  const { axis, angle } = toAxisAngle(q);
  const c = Math.min(1, Math.max(0, t));
  // fromAxisAngle(axis, θ) is q within rounding; the ends are returned exactly.
  if (c === 1) return q;
  return angle === 0 || c === 0 ? IDENTITY : fromAxisAngle(axis, c * angle);
}

/** Which factor turns at s, about which axes, and how far through its turn. */
export interface Stage {
  /** 1 for s ≤ 1, 2 after: at s = 1 exactly the first turn is complete and the second not begun. */
  readonly index: 1 | 2;
  readonly factor: "left" | "right";
  /** The turn is about the fixed world axes, or about the plane's own (turned) axes. */
  readonly about: Frame;
  /** How far through its turn, in [0, 1]. */
  readonly t: number;
}

export function stageAt(frame: Frame, s: number): Stage {
  const c = clampS(s);
  const index = c <= 1 ? 1 : 2;
  const t = index === 1 ? c : c - 1;
  if (frame === "world") return { index, factor: index === 1 ? "right" : "left", about: "world", t };
  return { index, factor: index === 1 ? "left" : "right", about: index === 1 ? "world" : "body", t };
}

/** The factor that turns first in this reading: B about the world axes, or A. */
export function firstFactor(p: Product, frame: Frame): Quat {
  return frame === "world" ? p.right : p.left;
}

/** The orientation at s: identity at 0, the first factor at 1, the product left · right at 2. */
export function composeAt(p: Product, frame: Frame, s: number): Quat {
  const c = clampS(s);
  if (frame === "world") return c <= 1 ? partial(p.right, c) : mul(partial(p.left, c - 1), p.right);
  return c <= 1 ? partial(p.left, c) : mul(p.left, partial(p.right, c - 1));
}

/** The two views: q2 q1 on the left (q1 first about the world axes), q1 q2 on the right. */
export function products(q1: Quat, q2: Quat): { readonly left: Product; readonly right: Product } {
  return { left: { left: q2, right: q1 }, right: { left: q1, right: q2 } };
}

/** One factor's axis as drawn: where it points in the world at s, and whether it turns now. */
export interface AxisLine {
  readonly factor: "left" | "right";
  /** The world direction, or undefined when the factor is the identity (no turn, no axis). */
  readonly direction: Vec3 | undefined;
  /** Carried by the plane (a body axis) rather than fixed in the world. */
  readonly attached: boolean;
  /** This factor is the one turning at s. */
  readonly active: boolean;
  /** The factor's whole turn, radians, in [0, 2π]. */
  readonly angle: number;
  /** How much of it is done at s, radians. */
  readonly done: number;
}

function axisOf(q: Quat): { axis: Vec3 | undefined; angle: number } {
  const { axis, angle } = toAxisAngle(q);
  // toAxisAngle gives +X for the identity so that its axis is a unit vector; the identity
  // turns about nothing, so nothing is drawn.
  return { axis: angle === 0 ? undefined : axis, angle };
}

/**
 * Both axes of a view at s. About the world axes both stay where they are. About the body
 * axes the second factor's axis is the plane's own: it rides along with the first turn,
 * rotate(q(s), axis), and then stays put during its own turn, which leaves its axis fixed.
 */
export function axisLines(p: Product, frame: Frame, s: number): readonly [AxisLine, AxisLine] {
  const stage = stageAt(frame, s);
  const first = frame === "world" ? "right" : "left";
  const now = composeAt(p, frame, s);
  const line = (factor: "left" | "right"): AxisLine => {
    const { axis, angle } = axisOf(p[factor]);
    const attached = frame === "body" && factor === "right";
    const direction = axis && attached ? rotate(now, axis) : axis;
    const isFirst = factor === first;
    const done = isFirst ? (stage.index === 1 ? stage.t : 1) : stage.index === 2 ? stage.t : 0;
    return { factor, direction, attached, active: factor === stage.factor, angle, done: done * angle };
  };
  return [line("left"), line("right")];
}

/** Half a step of the scrubber (0.01): closer than this to a stop is on it. */
const STOP_SLACK = 0.005;

/** The clicker's stops: no turn, the first turn done, both. */
export const S_STOPS: readonly number[] = [0, 1, S_MAX];

/** Where s is in the clicker's steps: the stage boundaries it has reached (see kit/steps). */
export function sStepPosition(s: number): StepPosition | undefined {
  return positionAmong(S_STOPS, clampS(s), STOP_SLACK);
}

/** s one stage boundary further on (1 or 2), or undefined at the end. */
export function nextStop(s: number): number | undefined {
  return stopFrom(S_STOPS, clampS(s), 1, STOP_SLACK);
}

/** s one stage boundary back (1 or 0), or undefined at the start. */
export function previousStop(s: number): number | undefined {
  return stopFrom(S_STOPS, clampS(s), -1, STOP_SLACK);
}

/**
 * Words for rotations that several widgets' summaries share (kit/summaries/): where the
 * aeroplane's nose and top point, which axis a turn is about, a turn's size. Built on
 * words.ts, pure, and as the reader sees the picture: pass the widget's view rotation.
 *
 * The aeroplane of the 3D lessons has its nose along +Z and its top (the tail fin) along +Y
 * (src/scene/aeroplane.ts).
 */
import type { Quat } from "../../math/quat";
import { rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { Y_AXIS, Z_AXIS } from "../../math/vec3";
import { MINUS } from "./format";
import { directionWords, turnWords } from "./words";

/** Where the nose and the top of an aeroplane turned by `q` point: two phrases of directionWords. */
export function planeParts(q: Quat, view?: Quat): { readonly nose: string; readonly top: string } {
  return { nose: directionWords(rotate(q, Z_AXIS), view), top: directionWords(rotate(q, Y_AXIS), view) };
}

/** "The nose points up and to the left; the top (tail fin) points toward you." */
export function planeSentence(q: Quat, view?: Quat): string {
  const { nose, top } = planeParts(q, view);
  return `The nose points ${nose}; the top (tail fin) points ${top}.`;
}

/** The shorter form, after a name: "nose up and to the left, top toward you". */
export function planeShort(q: Quat, view?: Quat): string {
  const { nose, top } = planeParts(q, view);
  return `nose ${nose}, top ${top}`;
}

const STRAIGHT_AXES: Readonly<Record<string, string>> = {
  "straight up": "the vertical axis, pointing up",
  "straight down": "the vertical axis, pointing down",
  "straight to the right": "the horizontal axis, pointing to the right",
  "straight to the left": "the horizontal axis, pointing to the left",
  "straight toward you": "the axis through the screen, pointing toward you",
  "straight away from you": "the axis through the screen, pointing away from you",
};

/**
 * An axis in words, with its sense (the right-hand rule needs it): "the vertical axis,
 * pointing up" when it lies along one of the screen's axes, else "an axis pointing up and
 * to the left".
 */
export function axisWords(axis: Vec3, view?: Quat): string {
  const d = directionWords(axis, view);
  return STRAIGHT_AXES[d] ?? `an axis pointing ${d}`;
}

/**
 * A turn of `degrees` about `axis` in words: "a turn of 90° (a quarter turn) about the
 * vertical axis, pointing up"; "no turn at all" when it is (to the degree) none or there
 * is no axis. A negative angle keeps its sign: the axis is the one the student set.
 */
export function turnAboutWords(degrees: number, axis: Vec3 | undefined, view?: Quat): string {
  if (axis === undefined || Math.abs(degrees) < 0.5) return "no turn at all";
  const size = turnWords(degrees);
  return `a turn of ${degrees < 0 ? MINUS : ""}${size} about ${axisWords(axis, view)}`;
}

/**
 * Degrees as a person reads them off the picture: whole degrees, a tenth below 10° so that
 * "0.1° from the lock" is not "0°", and a true minus sign.
 */
export function degreesWords(degrees: number): string {
  const a = Math.abs(degrees);
  const r = a < 9.95 ? Math.round(a * 10) / 10 : Math.round(a);
  const sign = degrees < 0 && r !== 0 ? MINUS : "";
  return `${sign}${r}°`;
}

/** Capitalizes a sentence's first letter (the phrases above begin in lower case). */
export function sentenceCase(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}

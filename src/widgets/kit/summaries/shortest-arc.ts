/**
 * <shortest-arc>'s state in words: where a and b point as seen, the turn fromTo(a, b) makes
 * (its size and axis), what the collinearity check did when a and b are parallel or
 * opposite, and, with the aeroplane shown, where its nose and top end up. Angles to the
 * degree, so that a sentence changes only when what it says does.
 */
import type { Quat } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { directionWords } from "../words";
import { axisWords, planeParts, turnAboutWords } from "../rotation-words";
import { KEY_HELP } from "../strings";

export interface ShortestArcFacts {
  readonly a: Vec3;
  readonly b: Vec3;
  /** The angle between a and b, degrees. */
  readonly theta: number;
  /** fromTo(a, b)'s unit axis; undefined for the identity. */
  readonly axis: Vec3 | undefined;
  /** fromTo's collinearity verdict: â × b̂ exactly 0 or not. */
  readonly kind: "general" | "parallel" | "antiparallel";
  /** With the aeroplane shown: its orientation, q times the turn of its nose onto a. */
  readonly plane?: Quat | undefined;
  readonly view: Quat;
}

/** Closer than this to opposite (degrees), a tiny move of b swings the axis right round. */
const NEARLY_OPPOSITE = 5;

export function summarizeShortestArc(f: ShortestArcFacts): string[] {
  const lines = [`a points ${directionWords(f.a, f.view)}; b points ${directionWords(f.b, f.view)}.`];
  if (f.kind === "parallel") {
    lines.push("a and b point the same way: there is nothing to turn, and q is the identity.");
  } else if (f.kind === "antiparallel") {
    const about = f.axis ? axisWords(f.axis, f.view) : "an axis perpendicular to a";
    lines.push(
      `a and b point opposite ways: any half turn about an axis perpendicular to a will do, and the collinearity check picks ${about}.`,
    );
  } else {
    lines.push(`The shortest arc from a to b is ${turnAboutWords(Math.round(f.theta), f.axis, f.view)}.`);
    if (180 - f.theta < NEARLY_OPPOSITE) {
      lines.push("a and b are nearly opposite: a tiny move of b swings this axis right round.");
    }
  }
  if (f.plane) {
    const { nose, top } = planeParts(f.plane, f.view);
    lines.push(`The aeroplane's nose points ${nose}, along b; its top (tail fin) points ${top}.`);
  }
  return lines;
}

export const SHORTEST_ARC_KEYS: readonly KeyHelp[] = [
  { keys: KEY_HELP.arrows, does: "Turn the selected direction, a or b, by 5° about the screen's axes." },
  { keys: "Space", does: "Switch the arrow keys between a and b." },
  { keys: "Shift+arrow keys", does: "Turn the view." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

/**
 * <rotate-vector>'s state in words: the turn q stands for, where p and p′ = q p q⁻¹ point as
 * seen, what the step shown says about the fourth dimension, and, for a q not of length 1,
 * what the slides' q p q* does instead. Angles to the degree, directions in words, so that
 * a sentence changes only when what it says does.
 */
import type { Quat } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import * as V from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { directionWords } from "../words";
import { turnAboutWords } from "../rotation-words";
import { KEY_HELP } from "../strings";

export interface RotateVectorFacts {
  readonly p: Vec3;
  /** p′ = q p q⁻¹. */
  readonly rotated: Vec3;
  /** q's unit axis; undefined when q has no vector part. */
  readonly axis: Vec3 | undefined;
  /** q's rotation angle, degrees in [0, 360]. */
  readonly angle: number;
  /** q is of length 1 (to the widget's tolerance). */
  readonly unit: boolean;
  /** |q|² as the readout shows it ("2", "0.99998"). */
  readonly scale: string;
  /** The product step shown: 0 (p as (0, p)), 1 (q p), 2 ((q p) q⁻¹). */
  readonly step: 0 | 1 | 2;
  /** q p has w = 0 (up to rounding): p is perpendicular to the axis. */
  readonly middlePure: boolean;
  readonly view: Quat;
}

/** p this short is the zero vector for the picture: it has no direction to say. */
const NO_LENGTH = 1e-9;
/** Within this many degrees of the axis, p lies along it and does not move. */
const ALONG_DEG = 0.5;

export function summarizeRotateVector(f: RotateVectorFacts): string[] {
  const turn = turnAboutWords(Math.round(f.angle), f.axis, f.view);
  const lines = [`q is ${turn}.`];
  if (V.length(f.p) <= NO_LENGTH) {
    lines.push("p is the zero vector: it has no direction, and p′ is zero too.");
  } else {
    const along =
      f.axis !== undefined &&
      Math.min(V.angleBetween(f.p, f.axis), V.angleBetween(f.p, V.neg(f.axis))) * (180 / Math.PI) < ALONG_DEG;
    const p = directionWords(f.p, f.view);
    lines.push(
      along
        ? `p points ${p}, along the axis, so p′ = p: it does not move.`
        : `p points ${p}; p′ = q p q⁻¹ points ${directionWords(f.rotated, f.view)}.`,
    );
  }
  if (f.step === 1) {
    lines.push(
      f.middlePure
        ? "Step 1: q p stays pure (w = 0), since p is perpendicular to the axis."
        : "Step 1: q p has w ≠ 0: it is out in the fourth dimension.",
    );
  } else if (f.step === 2) {
    lines.push("Step 2: (q p) q⁻¹ has w = 0 again: back in 3D, at p′.");
  }
  if (!f.unit) {
    lines.push(
      `|q|² = ${f.scale}, not 1: q p q⁻¹ keeps the length of p, while the slides' q p q* scales it by ${f.scale}.`,
    );
  }
  return lines;
}

export const ROTATE_VECTOR_KEYS: readonly KeyHelp[] = [
  { keys: KEY_HELP.arrows, does: "Turn p by 5° about the screen's axes." },
  { keys: "Shift+arrow keys", does: "Turn the view." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

/**
 * <axis-angle>'s state in words: the turn (its size, its axis as seen, which way round by
 * the right-hand rule) and where it leaves the aeroplane's nose and top. Angles to the
 * degree, so a sentence stays put until what it says has changed.
 */
import type { Quat } from "../../../math/quat";
import { fromAxisAngle } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { RAD_PER_DEG } from "../format";
import { planeSentence, sentenceCase, turnAboutWords } from "../rotation-words";
import { KEY_HELP } from "../strings";

export interface AxisAngleFacts {
  /** The axis as set (any length but zero). */
  readonly axis: Vec3;
  /** θ in degrees, as set. */
  readonly angle: number;
  /** The widget's view rotation: "up" is the screen's up. */
  readonly view: Quat;
  /** The double-cover demo's sentence, when the widget has it (sweep). */
  readonly cover?: string | undefined;
}

export function summarizeAxisAngle(f: AxisAngleFacts): string[] {
  const whole = Math.round(f.angle);
  const turn = `${sentenceCase(turnAboutWords(whole, f.axis, f.view))}.`;
  const lines = [turn];
  if (whole !== 0) {
    // Whole turns leave the plane where it was; the way round is still the right-hand rule's.
    const way = whole > 0 ? "counterclockwise" : "clockwise";
    lines.push(`Seen from the axis's tip, it turns ${way}.`);
  }
  lines.push(planeSentence(fromAxisAngle(f.axis, whole * RAD_PER_DEG), f.view));
  if (f.cover !== undefined && f.cover !== "") lines.push(f.cover);
  return lines;
}

export const AXIS_ANGLE_KEYS: readonly KeyHelp[] = [
  { keys: KEY_HELP.arrows, does: "Turn the axis by 5° about the screen's axes." },
  { keys: "Shift+arrow keys", does: "Turn the view." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

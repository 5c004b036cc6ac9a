/**
 * <gimbal-lock>'s state in words: where the aeroplane's nose and top point, whether yaw and
 * roll have come to turn about one axis (the lock), how near it is, and, with the
 * comparison open, how far apart Euler-angle interpolation and slerp are. Degrees are whole
 * (a tenth close to the lock), so a sentence stays put until what it says has changed.
 */
import type { Quat } from "../../../math/quat";
import type { KeyHelp } from "../../base";
import { MINUS } from "../format";
import { degreesWords, planeSentence } from "../rotation-words";
import { KEY_HELP } from "../strings";

export interface GimbalLockFacts {
  /** The orientation shown. */
  readonly q: Quat;
  /** Pitch in degrees, in [−90°, 90°]. */
  readonly pitch: number;
  /** |pitch| is 90° to the readout's precision (gimbal.ts isLocked). */
  readonly locked: boolean;
  /** Within the warning band of the lock, not at it. */
  readonly near: boolean;
  readonly mode: "euler" | "quaternion";
  /** At the lock: the combination left ("ψ − φ") and its value, degrees. */
  readonly lock?: { readonly combination: string; readonly value: number } | undefined;
  /** With the comparison open: its t and how far apart the two orientations are, degrees. */
  readonly compare?: { readonly t: number; readonly apart: number } | undefined;
  readonly view: Quat;
}

function lockLines(f: GimbalLockFacts): string[] {
  if (f.locked) {
    const left = f.lock ? ` Only ${f.lock.combination} = ${degreesWords(f.lock.value)} matters.` : "";
    return f.mode === "quaternion"
      ? [
          "Yaw and roll now turn about the same vertical axis: gimbal lock.",
          `The Euler reading is singular here: it says roll 0 and puts the whole turn in yaw.`,
        ]
      : [`Yaw and roll now turn about the same vertical axis: gimbal lock.${left}`];
  }
  const away = degreesWords(90 - Math.abs(f.pitch));
  const side = f.pitch < 0 ? `${MINUS}90°` : "90°";
  if (f.near) {
    return [
      f.mode === "quaternion"
        ? `Near gimbal lock: pitch is ${away} from ${side}, so a small turn of the plane can swing yaw and roll far.`
        : `Near gimbal lock: pitch is ${away} from ${side}, so the yaw and roll axes are only ${away} apart.`,
    ];
  }
  return [
    `No gimbal lock: pitch is ${degreesWords(f.pitch)}, far from ±90°, and the three rings turn about three different axes.`,
  ];
}

export function summarizeGimbalLock(f: GimbalLockFacts): string[] {
  const lines = [planeSentence(f.q, f.view), ...lockLines(f)];
  if (f.compare) {
    const t = (Math.round(f.compare.t * 100) / 100).toFixed(2);
    const apart = Math.round(f.compare.apart);
    lines.push(
      apart === 0
        ? `At t = ${t} the Euler-angle path and slerp agree.`
        : `At t = ${t} the Euler-angle path and slerp are ${String(apart)}° apart.`,
    );
  }
  return lines;
}

/** The keys: in quaternion mode the arrows turn the plane, otherwise the view. */
export function gimbalLockKeys(mode: "euler" | "quaternion"): readonly KeyHelp[] {
  return [
    mode === "quaternion"
      ? { keys: KEY_HELP.arrows, does: "Turn the plane by 5° about the screen's axes (quaternion mode)." }
      : { keys: KEY_HELP.arrows, does: "Turn the view (the angles are set on the sliders)." },
    { keys: "Shift+arrow keys", does: "Turn the view." },
    { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
  ];
}

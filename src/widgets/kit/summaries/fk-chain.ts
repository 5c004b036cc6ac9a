/**
 * <fk-chain>'s state in words: how each joint is set, where the tip (the end effector) is
 * seen from the base, and where the last link points, both as the screen shows them (the
 * view's turn passed in, so "up" is the screen's up). Lengths to one decimal.
 */
import type { Quat } from "../../../math/quat";
import { rotate } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import { Y_AXIS, length } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { MINUS } from "../format";
import { KEY_HELP } from "../strings";
import { directionWords } from "../words";

export interface FkChainFacts {
  /** Joint angles in degrees: the base about the vertical, the two others bending about X. */
  readonly angles: readonly number[];
  /** The end effector's position, from the base. */
  readonly position: Vec3;
  /** The end effector's orientation, q1 q2 q3. */
  readonly orientation: Quat;
  /** The arm's full length. */
  readonly reach: number;
  /** The view's turn (the world as the camera sees it). */
  readonly view: Quat;
}

const deg = (a: number): string => `${String(Math.round(a)).replace("-", MINUS)}°`;
const oneDecimal = (n: number): string => String(Math.round(n * 10) / 10);

export function summarizeFkChain(f: FkChainFacts): string[] {
  const [a1 = 0, a2 = 0, a3 = 0] = f.angles;
  const joints =
    Math.round(a1) === 0 && Math.round(a2) === 0 && Math.round(a3) === 0
      ? "Every joint is at 0°: the arm stands straight up."
      : `Joint 1 turns the arm by ${deg(a1)} about the vertical; joint 2 bends it by ${deg(a2)} and joint 3 by ${deg(a3)}.`;
  const d = length(f.position);
  const away =
    Math.abs(d - f.reach) < 0.05 ? `${oneDecimal(d)} away, the arm's full reach` : `${oneDecimal(d)} away`;
  const tip =
    d < 0.05
      ? "The tip is back at the base."
      : `From the base, the tip is ${directionWords(f.position, f.view)}, ${away}.`;
  const link = `The last link points ${directionWords(rotate(f.orientation, Y_AXIS), f.view)}.`;
  return [joints, tip, link];
}

export const FK_CHAIN_KEYS: readonly KeyHelp[] = [
  {
    keys: "Arrow keys",
    does: "On the view: turn the view by 15° (a drag turns it freely). On a joint's slider: turn that joint by 1°.",
  },
  { keys: "Home, End", does: "On a joint's slider: set the joint to −180° or 180°." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

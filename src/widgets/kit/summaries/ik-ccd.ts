/**
 * <ik-ccd>'s state in words: where the target is seen from the base (as the turned view
 * shows it), whether the arm can reach it, and how far CCD has got: not started, on its
 * way (the joint it turns next), reached, or stopped short. Distances to two decimals, so
 * that the sentence changes with an iteration, not with rounding.
 */
import type { Quat } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import { length } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { KEY_HELP } from "../strings";
import { directionWords } from "../words";

export interface IkCcdFacts {
  readonly target: Vec3;
  readonly view: Quat;
  /** Iterations run. */
  readonly steps: number;
  /** Iterations worth running: after these CCD reaches the target or stops gaining. */
  readonly needed: number;
  /** The tip's distance from the target. */
  readonly distance: number;
  readonly reached: boolean;
  readonly outOfReach: boolean;
  readonly atBase: boolean;
  /** The joint the next iteration turns, from 0. */
  readonly nextJoint: number;
  /** The arm's full length. */
  readonly reach: number;
}

const twoDecimals = (n: number): string => String(Math.round(n * 100) / 100);
const iterations = (n: number): string => (n === 1 ? "1 iteration" : `${n} iterations`);

export function summarizeIkCcd(f: IkCcdFacts): string[] {
  if (f.atBase) {
    return [
      "The target is at the base.",
      "From joint 1 it has no direction, so CCD leaves that joint and the others fold the arm back toward the base.",
      `${iterations(f.steps)} run; the tip is ${twoDecimals(f.distance)} from the target.`,
    ];
  }
  const said = [
    `From the base, the red target is ${directionWords(f.target, f.view)}, ${twoDecimals(length(f.target))} away.`,
  ];
  if (f.outOfReach)
    said.push(
      `The target is out of reach: the arm is only ${twoDecimals(f.reach)} long, so CCD stretches it straight toward the target.`,
    );
  if (f.reached) {
    said.push(
      f.steps === 0
        ? "The tip starts on the target: nothing to do."
        : `Reached after ${iterations(f.steps)}: the tip is on the target.`,
    );
  } else if (f.steps === 0) {
    said.push(
      `No iteration yet: the tip is ${twoDecimals(f.distance)} from the target. Step or Play runs CCD, one joint at a time.`,
    );
  } else if (f.steps >= f.needed) {
    said.push(
      `After ${iterations(f.steps)} CCD has stopped gaining: the tip stays ${twoDecimals(f.distance)} from the target.`,
    );
  } else {
    said.push(
      `After ${iterations(f.steps)} the tip is ${twoDecimals(f.distance)} from the target; the next one turns joint ${f.nextJoint + 1}.`,
    );
  }
  return said;
}

export const IK_CCD_KEYS: readonly KeyHelp[] = [
  { keys: "Arrow keys", does: "On the view: move the target by 0.1 in the plane of the screen." },
  { keys: "Shift+arrow keys", does: "Turn the view by 15°." },
  { keys: "Enter", does: "In the target field: move the target to the x, y, z typed." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

/**
 * <rotation-average>'s state in words: where Markley's mean points its nose and its fin (as
 * the turned view shows it), how far the naive mean is from it and why, how many members
 * are stored as −q, how wide the cluster is, and where the member the arrows turn points.
 * Angles to the degree: a sentence changes when its fact visibly does.
 */
import type { Quat } from "../../../math/quat";
import { rotate } from "../../../math/quat";
import { Y_AXIS, Z_AXIS } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { KEY_HELP } from "../strings";
import { directionWords } from "../words";

export interface RotationAverageFacts {
  readonly markley: Quat;
  /** The angle from Markley's mean to the naive one, in degrees; undefined when the naive mean does not exist. */
  readonly between: number | undefined;
  /** The largest angle of a member from Markley's mean, in degrees. */
  readonly spread: number;
  /** Members stored on the other side of the mean (q · mean < 0), as −q. */
  readonly otherSide: number;
  readonly members: number;
  /** The member the arrow keys turn, from 0, and its orientation. */
  readonly selected: number;
  readonly selectedQuat: Quat;
  readonly view: Quat;
}

/** Closer than this, the naive mean is said to agree: under the half degree the sentence rounds to. */
const AGREES = 0.5;
/** Farther than this, with members on both sides, the naive mean is said to be broken by the signs. */
const BROKEN = 10;

/** "points its nose up and to the left" — the aeroplane's nose is its +Z, its fin +Y. */
function nose(q: Quat, view: Quat): string {
  return directionWords(rotate(q, Z_AXIS), view);
}

export function summarizeRotationAverage(f: RotationAverageFacts): string[] {
  const said = [
    `Markley's mean (teal) points its nose ${nose(f.markley, f.view)}, its fin ${directionWords(rotate(f.markley, Y_AXIS), f.view)}.`,
  ];
  if (f.between === undefined) {
    said.push("The naive mean (magenta) does not exist: the members' components cancel out.");
  } else if (f.between < AGREES) {
    said.push("The naive mean (magenta) agrees with Markley's.");
  } else {
    const off = `${Math.round(f.between)}°`;
    said.push(
      f.otherSide > 0 && f.between >= BROKEN
        ? `The naive mean (magenta) is ${off} off Markley's: adding q and −q cancels, so it is wrong.`
        : `The naive mean (magenta) is ${off} from Markley's.`,
    );
  }
  said.push(
    f.otherSide === 0
      ? `All ${f.members} members are on the mean's side.`
      : `${f.otherSide} of ${f.members} members ${f.otherSide === 1 ? "is" : "are"} stored as −q.`,
    Math.round(f.spread) === 0
      ? "Every member has the mean's orientation."
      : `Every member is within ${Math.round(f.spread)}° of Markley's mean.`,
    `Member ${f.selected + 1}, which the arrow keys turn, points its nose ${nose(f.selectedQuat, f.view)}.`,
  );
  return said;
}

export const ROTATION_AVERAGE_KEYS: readonly KeyHelp[] = [
  {
    keys: "Arrow keys",
    does: "On the view: turn the chosen member by 5° (a drag on a plane turns it freely). In Member to turn: choose another member.",
  },
  { keys: "Shift+arrow keys", does: "Turn the view by 15°; a drag off the planes turns it freely." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

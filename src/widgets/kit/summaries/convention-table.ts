/**
 * <convention-table>'s words: the table's caption and headings, the three classic mistakes
 * (what each is, what it does to the aeroplane and by how much the pose is off), and its
 * state in words for a screen reader. Pure: the facts (src/widgets/convention-table/facts.ts,
 * from src/math) come in, sentences go out. Directions are said as the screen shows them:
 * pass the view's turn.
 */
import type { Quat } from "../../../math/quat";
import type { KeyHelp } from "../../base";
import { MINUS, showNumber, showRounded } from "../format";
import { degreesWords, planeShort } from "../rotation-words";
import { KEY_HELP } from "../strings";
import { directionWords } from "../words";
import { rotate } from "../../../math/quat";
import { Z_AXIS } from "../../../math/vec3";

type MistakeId = "w-first" | "unity" | "order";

/** The mistakes' numbers, as the lesson lists them. */
const NUMBER: Readonly<Record<MistakeId, number>> = { "w-first": 1, unity: 2, order: 3 };

/** The name over a mistake's aeroplane, its number and its words: ["1.", " w last read as w first"]. */
export function mistakeLabel(id: MistakeId): readonly [string, string] {
  return [`${NUMBER[id]}.`, ` ${CONVENTION_TABLE.short[id]}`];
}

/** The course's angles, in degrees, as the widget's sliders set them. */
interface Angles {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

const deg = (d: number): string => `${showRounded(d, 1).text}°`;
const whole = (d: number): string => `${String(Math.round(d)).replace("-", MINUS)}°`;

export const CONVENTION_TABLE = {
  columns: { convention: "Convention", quaternion: "Quaternion", euler: "Euler angles" },
  /** After "Convention" in the reading view, whose rows also name their axes. */
  andAxes: " and axes",
  /** Under the Euler angles, listed in the order they are applied: about which axes they turn. */
  intrinsic: "in this order, about the moving axes",
  extrinsic: "in this order, about the fixed world axes",
  /** Beside the name of the row the toolbar's switch has chosen. */
  active: "in use",
  locked: "at the lock: only the sum or difference of the first and last angle counts",
  viewLabel:
    "Four aeroplanes: the pose meant, and beside it the pose each of the three classic mistakes gives",
  meantTitle: "Meant",
  mistakesTitle: "Three classic mistakes",
  titles: {
    "w-first": "1. x, y, z, w read as w, x, y, z",
    unity: "2. A right-handed quaternion used in Unity",
    order: "3. The wrong Euler order",
  } satisfies Readonly<Record<MistakeId, string>>,
  /** Short names, over each aeroplane (after its number) and in the summary. */
  short: {
    "w-first": "w last read as w first",
    unity: "Unity, not converted",
    order: "three.js's 'XYZ'",
  } satisfies Readonly<Record<MistakeId, string>>,
} as const;

/** Over a mistake's aeroplane: "off by 91°". */
export function offLabel(off: number): string {
  return `off by ${degreesWords(off)}`;
}

/** "The rotation yaw 60°, pitch 30°, roll 45° (this course: intrinsic Y, X, Z), in each convention." */
export function tableCaption(a: Angles): string {
  return `The rotation yaw ${deg(a.yaw)}, pitch ${deg(a.pitch)}, roll ${deg(a.roll)} of this course (turns about Y, then X, then Z), written in each convention`;
}

const quatText = (n: readonly number[]): string => `(${n.map((v) => showNumber(v)).join(", ")})`;

export interface MistakeFacts {
  readonly id: MistakeId;
  readonly meant: Quat;
  readonly pose: Quat;
  /** Degrees, in [0, 180]. */
  readonly off: number;
  /** The view's turn: directions as the screen shows them. */
  readonly view: Quat;
}

/** The part every mistake's sentence ends with: how far off, and where the nose went. */
function effect(m: MistakeFacts): string {
  if (Math.round(m.off) === 0) return "Here it happens to do no harm: the pose is the one meant.";
  const was = directionWords(rotate(m.meant, Z_AXIS), m.view);
  const now = directionWords(rotate(m.pose, Z_AXIS), m.view);
  const nose = was === now ? `its nose still points ${now}` : `its nose points ${now} instead of ${was}`;
  return `The pose is off by ${degreesWords(m.off)}: ${nose}.`;
}

/**
 * What each mistake is and does, with the numbers: three.js's four numbers for mistake 1
 * (`wLast`, x, y, z, w), and the angles for mistake 3.
 */
export function mistakeText(m: MistakeFacts, a: Angles, wLast: readonly number[]): string {
  switch (m.id) {
    case "w-first":
      return `three.js writes this rotation ${quatText(wLast)}, w last; typed into a w-first API (the slides, R's as.Q4) x is read as w, y as x, z as y and w as z, and it is still a unit quaternion, so nothing complains. ${effect(m)}`;
    case "unity":
      return `Unity's axes are left-handed: its z points away from you. The course's x, y, z, w used there unconverted give the mirror image of the rotation: yaw and pitch turn the other way, roll the same way. ${effect(m)}`;
    case "order":
      return `new THREE.Euler(${whole(a.pitch)}, ${whole(a.yaw)}, ${whole(a.roll)}) takes the same angles about the same axes, but its default order 'XYZ' turns about X first; this course turns about Y first ('YXZ'). ${effect(m)}`;
  }
}

export interface ConventionTableFacts {
  readonly angles: Angles;
  readonly meant: Quat;
  /** The name of the convention in use (the highlighted row). */
  readonly activeName: string;
  readonly mistakes: readonly MistakeFacts[];
  readonly view: Quat;
}

export function summarizeConventionTable(f: ConventionTableFacts): string[] {
  const said = f.mistakes.map((m) => {
    const title = `Mistake ${NUMBER[m.id]}, ${CONVENTION_TABLE.short[m.id]}`;
    if (Math.round(m.off) === 0) return `${title}: no harm here, the same pose.`;
    return `${title}: off by ${degreesWords(m.off)}, nose ${directionWords(rotate(m.pose, Z_AXIS), f.view)}.`;
  });
  return [
    `Yaw ${whole(f.angles.yaw)}, pitch ${whole(f.angles.pitch)}, roll ${whole(f.angles.roll)}: ${planeShort(f.meant, f.view)}.`,
    `The table writes it in each convention; the highlighted row is ${f.activeName}, the one in use.`,
    ...said,
  ];
}

export const CONVENTION_TABLE_KEYS: readonly KeyHelp[] = [
  {
    keys: "Arrow keys",
    does: "On the view: turn the view of the four aeroplanes by 15° (a drag turns it freely). On a slider: change that angle by 1°.",
  },
  { keys: "Home, End", does: "On a slider: set the angle to −180° or 180°." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

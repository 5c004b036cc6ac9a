/**
 * What <convention-table> shows, without the DOM: one rotation (the course's yaw, pitch and
 * roll) written in each preset convention, and the rotation each of the three classic
 * mistakes gives instead. All of it from src/math (convention.ts, convention-mistakes.ts);
 * here it is only gathered into rows and rounded for a person.
 */
import type { AxisLetter, Convention, PresetId } from "../../math/convention";
import {
  AXIS_LETTERS,
  PRESET_IDS,
  PRESETS,
  appliedAxes,
  componentNames,
  eulerToConvention,
  presetOf,
  quatToConvention,
  sameConvention,
} from "../../math/convention";
import {
  offBy,
  unconvertedInUnity,
  wLastReadAsWFirst,
  wrongEulerOrder,
} from "../../math/convention-mistakes";
import type { Euler } from "../../math/euler";
import { fromEuler } from "../../math/euler";
import type { Quat } from "../../math/quat";
import { DEG_PER_RAD, RAD_PER_DEG } from "../kit/format";

/** The widget's state: the course's yaw, pitch and roll, in degrees. */
export interface Angles {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

/** One Euler angle as a convention writes it: about which of its axes, and how far (degrees). */
export interface AxisTurn {
  readonly axis: AxisLetter;
  readonly degrees: number;
}

export interface ConventionRow {
  /** A preset, or "custom" for an active convention that is none of them. */
  readonly id: PresetId | "custom";
  readonly convention: Convention;
  /** The components' names in the convention's order: x, y, z, w. */
  readonly names: readonly string[];
  readonly components: readonly [number, number, number, number];
  /** The Euler angles in the order the convention applies them (Unity's: z, x, y). */
  readonly euler: readonly AxisTurn[];
  /** The middle angle is ±90°: the first and last axes coincide, and only their sum or difference counts. */
  readonly locked: boolean;
  /** The page's convention (the toolbar's switch): this row is highlighted. */
  readonly active: boolean;
}

export function radians({ yaw, pitch, roll }: Angles): Euler {
  return { yaw: yaw * RAD_PER_DEG, pitch: pitch * RAD_PER_DEG, roll: roll * RAD_PER_DEG };
}

/** The rotation the angles mean, in the course's convention. */
export function meant(a: Angles): Quat {
  return fromEuler(radians(a));
}

function row(id: PresetId | "custom", c: Convention, q: Quat, active: Convention): ConventionRow {
  const reading = eulerToConvention(q, c);
  const byAxis = [reading.angles.x, reading.angles.y, reading.angles.z];
  return {
    id,
    convention: c,
    names: componentNames(c.order),
    components: quatToConvention(q, c),
    euler: appliedAxes(c.euler).map((i) => ({
      axis: AXIS_LETTERS[i],
      degrees: (byAxis[i] ?? 0) * DEG_PER_RAD,
    })),
    locked: reading.locked,
    active: sameConvention(c, active),
  };
}

/**
 * The rotation in every preset, in PRESET_IDS order; an active convention that is none of
 * them gets a last row of its own, so that the highlighted row is always the one in use.
 */
export function conventionRows(q: Quat, active: Convention): ConventionRow[] {
  const rows = PRESET_IDS.map((id) => row(id, PRESETS[id], q, active));
  if (presetOf(active) === undefined) rows.push(row("custom", active, q, active));
  return rows;
}

export type MistakeId = "w-first" | "unity" | "order";
export const MISTAKE_IDS: readonly MistakeId[] = ["w-first", "unity", "order"];

export interface Mistake {
  readonly id: MistakeId;
  /** The pose the mistake gives, in the course's convention. */
  readonly pose: Quat;
  /** How far it is from the meant pose, in degrees, in [0, 180]. */
  readonly off: number;
}

/** The three classic mistakes made with these angles, in MISTAKE_IDS order. */
export function mistakes(a: Angles): Mistake[] {
  const q = meant(a);
  const poses: Readonly<Record<MistakeId, Quat>> = {
    "w-first": wLastReadAsWFirst(q),
    unity: unconvertedInUnity(q),
    order: wrongEulerOrder(radians(a)),
  };
  return MISTAKE_IDS.map((id) => ({ id, pose: poses[id], off: offBy(q, poses[id]) * DEG_PER_RAD }));
}

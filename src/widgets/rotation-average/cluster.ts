/**
 * What <rotation-average> computes and says, without the DOM: the presets (six orientations
 * each), the two means of src/math/average.ts, the angle between them, and the text of the
 * readout. Degrees appear only here, at the edge the student sees.
 */
import { showQuatIn } from "../kit/convention";
import { markleyMean, naiveMean } from "../../math/average";
import type { Quat } from "../../math/quat";
import { angleBetween, dot, fromAxisAngle, mul, neg, normalize, normSq } from "../../math/quat";
import { vec3 } from "../../math/vec3";
import { DEG_PER_RAD, RAD_PER_DEG, showDegrees } from "../kit/format";

export const MEMBERS = 6;
export type Preset = "tight" | "wide" | "straddle";
export const PRESETS: readonly Preset[] = ["tight", "wide", "straddle"];

/** The orientation every preset clusters around: 40° about (1, 1, 0), a turn the eye can read. */
export const CENTRE: Quat = fromAxisAngle(vec3(1, 1, 0), 40 * RAD_PER_DEG);

/**
 * The tight cluster: the centre turned by ±8° about each of the three axes. Pairs of
 * opposite turns cancel, so its mean is exactly CENTRE: a known answer to test against.
 */
const TIGHT_OFFSETS: readonly Quat[] = [
  fromAxisAngle(vec3(1, 0, 0), 8 * RAD_PER_DEG),
  fromAxisAngle(vec3(1, 0, 0), -8 * RAD_PER_DEG),
  fromAxisAngle(vec3(0, 1, 0), 8 * RAD_PER_DEG),
  fromAxisAngle(vec3(0, 1, 0), -8 * RAD_PER_DEG),
  fromAxisAngle(vec3(0, 0, 1), 8 * RAD_PER_DEG),
  fromAxisAngle(vec3(0, 0, 1), -8 * RAD_PER_DEG),
];

/** The wide cluster: turns of 25° to 60° about uneven axes, so its mean is no member's. */
const WIDE_OFFSETS: readonly Quat[] = [
  fromAxisAngle(vec3(1, 0.2, 0), 55 * RAD_PER_DEG),
  fromAxisAngle(vec3(-0.3, 1, 0.1), 40 * RAD_PER_DEG),
  fromAxisAngle(vec3(0, 0.4, 1), 60 * RAD_PER_DEG),
  fromAxisAngle(vec3(-1, -0.5, 0.2), 30 * RAD_PER_DEG),
  fromAxisAngle(vec3(0.2, -1, 0.6), 45 * RAD_PER_DEG),
  fromAxisAngle(vec3(0.5, 0.5, -1), 25 * RAD_PER_DEG),
];

/** The members of a preset, as stored: the straddling one keeps members 2, 4, 6 as −q. */
export function presetMembers(preset: Preset): Quat[] {
  const offsets = preset === "wide" ? WIDE_OFFSETS : TIGHT_OFFSETS;
  return offsets.map((o, i) => {
    const q = mul(CENTRE, o);
    return preset === "straddle" && i % 2 === 1 ? neg(q) : q;
  });
}

/** A member as stored in the state: the zero quaternion means "the preset's own". */
export function memberOf(preset: Preset, stored: Quat, index: number): Quat {
  if (normSq(stored) === 0) return presetMembers(preset)[index] ?? CENTRE;
  return normalize(stored);
}

export interface Means {
  readonly markley: Quat;
  /** Undefined when the components cancel out exactly: the naive mean does not exist. */
  readonly naive: Quat | undefined;
  /** The angle between the two means' rotations, in degrees (undefined without a naive mean). */
  readonly between: number | undefined;
  /** The largest angle of a member from Markley's mean, in degrees: how wide the cluster is. */
  readonly spread: number;
}

export function meansOf(members: readonly Quat[]): Means {
  const markley = markleyMean(members);
  let naive: Quat | undefined;
  try {
    naive = naiveMean(members);
  } catch {
    naive = undefined;
  }
  const spread = Math.max(...members.map((q) => angleBetween(markley, q))) * DEG_PER_RAD;
  return {
    markley,
    naive,
    between: naive === undefined ? undefined : angleBetween(markley, naive) * DEG_PER_RAD,
    spread,
  };
}

/** The sign of a stored member in words: which of q and −q the list holds. */
export function signOf(q: Quat, reference: Quat): "same side" | "other side" {
  return dot(q, reference) >= 0 ? "same side" : "other side";
}

export interface ReadoutLine {
  readonly name: string;
  readonly text: string;
}

export function readoutLines(members: readonly Quat[], m: Means): ReadoutLine[] {
  const lines: ReadoutLine[] = [
    { name: "markley", text: `Markley's mean (top eigenvector of Σ q qᵀ): ${showQuatIn(m.markley)}` },
    {
      name: "naive",
      text:
        m.naive === undefined
          ? "Naive mean: none: the components cancel out exactly"
          : `Naive mean (normalized sum of components): ${showQuatIn(m.naive)}`,
    },
    {
      name: "between",
      text:
        m.between === undefined
          ? "Angle between the means: undefined"
          : `Angle between the means: ${showDegrees(m.between)}`,
    },
    { name: "spread", text: `Farthest member from Markley's mean: ${showDegrees(m.spread)}` },
  ];
  members.forEach((q, i) => {
    lines.push({
      name: `m${i + 1}`,
      text: `Member ${i + 1}: ${showQuatIn(q)}, w ${q.w < 0 ? "< 0" : "≥ 0"}, ${signOf(q, m.markley) === "same side" ? "on the mean's side (q·mean ≥ 0)" : "stored as −q (q·mean < 0)"}`,
    });
  });
  return lines;
}

export function describe(m: Means, negated: number): string {
  const naive =
    m.naive === undefined
      ? "The naive mean does not exist: the components cancel."
      : `The naive mean is ${showDegrees(m.between ?? 0)} away from it.`;
  return `Markley's mean ${showQuatIn(m.markley)}. ${naive} ${negated} of ${MEMBERS} members are stored on the other side, as −q.`;
}

/** How many members lie on the other side of the mean (q·mean < 0). */
export function countOtherSide(members: readonly Quat[], mean: Quat): number {
  return members.filter((q) => dot(q, mean) < 0).length;
}

/**
 * How a variant of the interpolation exercises is drawn from its seed: whole-number
 * vectors, angles in steps of 5° or 30°, quaternions rounded to four decimals as shown.
 * The same `next` gives the same problem, always; problems.ts retries a draw until it is usable.
 */
import { fromAxisAngle, mul, neg, quat } from "../../math/quat";
import type { Quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { vec3 } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";
import type {
  AverageProblem,
  GimbalProblem,
  Kind,
  Problem,
  ShortWayProblem,
  ShortestArcProblem,
} from "./problems";

/** Rounded to four decimals, as shown; −0 becomes 0 so that it never shows as "−0". */
export function round4(v: number): number {
  const r = Math.round(v * 1e4) / 1e4;
  return r === 0 ? 0 : r;
}

function round4Quat(q: Quat): Quat {
  return quat(round4(q.w), round4(q.x), round4(q.y), round4(q.z));
}

function int(next: () => number, lo: number, hi: number): number {
  return lo + Math.floor(next() * (hi - lo + 1));
}

function pick<T>(next: () => number, items: readonly T[]): T {
  return items[Math.floor(next() * items.length)] ?? (items[0] as T);
}

function drawShortestArc(next: () => number): ShortestArcProblem {
  const v = (): Vec3 => vec3(int(next, -2, 2), int(next, -2, 2), int(next, -2, 2));
  return { kind: "shortest-arc", a: v(), b: v() };
}

const LOCK_PITCHES = [90, -90, 90, -90, 89, -89, 88, -88, 60, -45];

function drawGimbal(next: () => number): GimbalProblem {
  // Multiples of 5° in (−180, 180): easy to add and subtract in one's head.
  const angle = (): number => 5 * int(next, -35, 35);
  return { kind: "gimbal", yaw: angle(), pitch: pick(next, LOCK_PITCHES), roll: angle() };
}

// A table, a row per length (1, √2, √3), the order the seeds pick from.
// prettier-ignore
const AXES: readonly Vec3[] = ([
  [1, 0, 0], [0, 1, 0], [0, 0, 1],
  [1, 1, 0], [0, 1, 1], [1, 0, 1],
  [1, 1, 1], [1, -1, 1],
] as const).map(([x, y, z]) => vec3(x, y, z));
const TS = [0.25, 0.5, 0.75, 1 / 3, 2 / 3];

function drawShortWay(next: () => number): ShortWayProblem {
  const turn = (): Quat => fromAxisAngle(pick(next, AXES), 30 * int(next, 1, 11) * RAD_PER_DEG);
  let p = turn();
  let q = mul(p, turn());
  // Half the variants have p·q < 0, where the short way needs −q; written with either sign.
  if (next() < 0.5) p = neg(p);
  if (next() < 0.5) q = neg(q);
  return { kind: "short-way", p: round4Quat(p), q: round4Quat(q), t: pick(next, TS) };
}

function drawAverage(next: () => number): AverageProblem {
  const centre = fromAxisAngle(pick(next, AXES), 30 * int(next, 0, 11) * RAD_PER_DEG);
  const member = (): Quat =>
    mul(centre, fromAxisAngle(vec3(next() - 0.5, next() - 0.5, next() - 0.5), 0.15 + 0.25 * next()));
  // Mixed signs, as a sensor or a file would give them: at least one of each.
  const signs = pick(next, [
    [1, -1, 1],
    [-1, 1, 1],
    [1, 1, -1],
    [-1, -1, 1],
  ]);
  const qs = [member(), member(), member()].map((q, n) => round4Quat(signs[n] === 1 ? q : neg(q)));
  return { kind: "average", qs: qs as unknown as readonly [Quat, Quat, Quat] };
}

export const DRAW: { readonly [K in Kind]: (next: () => number) => Extract<Problem, { kind: K }> } = {
  "shortest-arc": drawShortestArc,
  gimbal: drawGimbal,
  "short-way": drawShortWay,
  average: drawAverage,
};

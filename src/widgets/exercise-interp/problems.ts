/**
 * The problems of <exercise-interp>, one kind per lesson (5 to 8), drawn from a seed with
 * src/math/random.ts so that `variant=17` is the same problem on every machine. Variant 0
 * is the lesson's own case. Pure, no DOM. Every value the student is shown is what the
 * checker uses: drawn quaternions are rounded to the four decimals on screen first.
 */
import { CEILING } from "../../math/answer";
import type { Axes } from "../../math/convention";
import { quatToAxes, vecToAxes } from "../../math/convention";
import { markleyMean, naiveMean } from "../../math/average";
import { fromEuler, toEuler } from "../../math/euler";
import { lerp, nlerp, slerp } from "../../math/interpolate";
import type { Quat } from "../../math/quat";
import { dot, fromTo, maxAbsDiff, neg, norm, normalize, quat, scale } from "../../math/quat";
import { mulberry32 } from "../../math/random";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { vec3 } from "../../math/vec3";
import { RAD_PER_DEG } from "../kit/format";
import { DRAW } from "./draw";

export const KINDS = ["shortest-arc", "gimbal", "short-way", "average"] as const;
export type Kind = (typeof KINDS)[number];

/** The largest seed "New numbers" draws and the URL accepts: four digits are easy to read out. */
export const MAX_VARIANT = 9999;

/**
 * Whether a typed answer is right is src/math/answer.ts's to say, as for every checked
 * exercise: to the precision typed, never looser than CEILING (three decimals). The draws
 * keep what must be told apart at least MARGIN (1.5 CEILING) apart, and every recognised
 * mistake at least DISTINCT away from the answer and from every other mistake, so that
 * nothing wrong passes and no hint is ambiguous.
 */
export const MARGIN = 1.5 * CEILING;
export const DISTINCT = 10 * MARGIN;
/** Degrees: the angles asked for are whole; their mistakes are a degree apart at least. */
export const DISTINCT_DEGREES = 1;

export interface ShortestArcProblem {
  readonly kind: "shortest-arc";
  readonly a: Vec3;
  readonly b: Vec3;
}

export interface GimbalProblem {
  readonly kind: "gimbal";
  /** Degrees, as shown. */
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

export interface ShortWayProblem {
  readonly kind: "short-way";
  readonly p: Quat;
  readonly q: Quat;
  readonly t: number;
}

export interface AverageProblem {
  readonly kind: "average";
  readonly qs: readonly [Quat, Quat, Quat];
}

export type Problem = ShortestArcProblem | GimbalProblem | ShortWayProblem | AverageProblem;

/** The lesson's fixed cases (variant 0). */
export const LESSON_CASES: { readonly [K in Kind]: Extract<Problem, { kind: K }> } = {
  // |a| = 1, |b| = 2: the arccos form with v1 × v2 unnormalized gives a non-unit quaternion.
  "shortest-arc": { kind: "shortest-arc", a: vec3(1, 0, 0), b: vec3(0, 2, 0) },
  // Locked at +90°: only yaw − roll = 20° is left.
  gimbal: { kind: "gimbal", yaw: 30, pitch: 90, roll: 10 },
  // A quarter turn about z and a 300° turn about z, written with w < 0: p·q < 0.
  "short-way": {
    kind: "short-way",
    p: quat(1, 0, 0, 0),
    q: quat(-0.866, 0, 0, 0.5),
    t: 0.5,
  },
  average: {
    kind: "average",
    qs: [quat(0.9659, 0.2588, 0, 0), quat(-0.9659, 0, -0.2588, 0), quat(0.9659, 0, 0, 0.2588)],
  },
};

/* ---------------------------------------------------------------- the answers */

/** The right answers of a problem, from src/math. */
export function shortestArcAnswer(p: ShortestArcProblem): Quat {
  return fromTo(p.a, p.b);
}

/** What the gimbal exercise expects: locked or not, and the one angle asked for. */
export interface GimbalAnswer {
  readonly locked: boolean;
  /** At the lock: "difference" (yaw − roll, pitch +90°) or "sum" (yaw + roll, pitch −90°). */
  readonly combination?: "difference" | "sum";
  /** Degrees: the combination's value in (−180, 180] when locked; else 90 − |pitch|. */
  readonly value: number;
}

export function gimbalAnswer(p: GimbalProblem): GimbalAnswer {
  const reading = toEuler(
    fromEuler({ yaw: p.yaw * RAD_PER_DEG, pitch: p.pitch * RAD_PER_DEG, roll: p.roll * RAD_PER_DEG }),
  );
  if (!reading.locked) return { locked: false, value: 90 - Math.abs(reading.pitch / RAD_PER_DEG) };
  // toEuler puts all of the one angle left in yaw (roll = 0): that is the combination.
  return {
    locked: true,
    combination: reading.pitch > 0 ? "difference" : "sum",
    value: reading.yaw / RAD_PER_DEG,
  };
}

export interface ShortWayAnswer {
  /** The end slerp heads for: q, or −q when p·q < 0. */
  readonly end: Quat;
  readonly at: Quat;
}

export function shortWayAnswer(p: ShortWayProblem): ShortWayAnswer {
  const { p: from, q } = unitPair(p);
  return { end: dot(from, q) < 0 ? neg(q) : q, at: slerp(from, q, p.t) };
}

/** The shown p and q are rounded; the math works with them normalized. */
export function unitPair(p: ShortWayProblem): { p: Quat; q: Quat } {
  return { p: normalize(p.p), q: normalize(p.q) };
}

export function averageAnswer(p: AverageProblem): Quat {
  return markleyMean(p.qs);
}

/**
 * The mean the way by hand, as the hints teach it: the members' signs made to agree with
 * Markley's mean, summed and normalized. Within MARGIN / 5 of Markley's for every variant
 * (see `usable`), yet not the same to four decimals: the checker accepts both.
 */
export function alignedMean(p: AverageProblem): Quat {
  const m = averageAnswer(p);
  return normalize(
    p.qs.reduce(
      (acc, q) => {
        const r = dot(q, m) < 0 ? neg(q) : q;
        return quat(acc.w + r.w, acc.x + r.x, acc.y + r.y, acc.z + r.z);
      },
      quat(0, 0, 0, 0),
    ),
  );
}

/* ---------------------------------------------------------------- mistakes */

/** What a typed quaternion can be recognised as. "right" and the *-same notes score; the rest do not. */
export type QuatMistake =
  | "right"
  | "melax-slide"
  | "axis-not-normalized"
  | "reverse"
  | "full-angle"
  | "long-way"
  | "needless-negation"
  | "lerp-not-normalized"
  | "nlerp"
  | "naive-mean"
  | "naive-sum";

export interface Candidate {
  readonly id: QuatMistake;
  readonly value: Quat;
}

/**
 * The right answer first, then each recognised mistake as the value it leads to, for the
 * one quaternion answer of shortest-arc and average, or for the end ("end") and the point
 * at t ("at") of short-way. −value is matched as well: it is the same rotation.
 */
export function candidates(p: Exclude<Problem, GimbalProblem>, field: "end" | "at" = "at"): Candidate[] {
  switch (p.kind) {
    case "shortest-arc": {
      const q = shortestArcAnswer(p);
      const ah = V.normalize(p.a);
      const bh = V.normalize(p.b);
      const r = V.cross(ah, bh);
      const s = Math.sqrt(2 * (1 + V.dot(ah, bh)));
      const theta = Math.acos(Math.min(1, Math.max(-1, V.dot(ah, bh))));
      const raw = V.cross(p.a, p.b);
      const axis = V.lengthSq(r) > 0 ? V.normalize(r) : V.X_AXIS;
      return [
        { id: "right", value: q },
        // The slide's (2s, r/s), see the erratum melax-scalar-part.
        { id: "melax-slide", value: quat(2 * s, r.x / s, r.y / s, r.z / s) },
        // (cos θ/2, sin θ/2 · v1 × v2) with v1 × v2 unnormalized: the erratum arccos-normalize-axis.
        {
          id: "axis-not-normalized",
          value: quat(
            Math.cos(theta / 2),
            Math.sin(theta / 2) * raw.x,
            Math.sin(theta / 2) * raw.y,
            Math.sin(theta / 2) * raw.z,
          ),
        },
        { id: "reverse", value: shortestArcAnswer({ ...p, a: p.b, b: p.a }) },
        {
          id: "full-angle",
          value: quat(
            Math.cos(theta),
            Math.sin(theta) * axis.x,
            Math.sin(theta) * axis.y,
            Math.sin(theta) * axis.z,
          ),
        },
      ];
    }
    case "short-way": {
      const { p: from, q } = unitPair(p);
      const answer = shortWayAnswer(p);
      const negative = dot(from, q) < 0;
      if (field === "end") {
        return [
          { id: "right", value: answer.end },
          { id: negative ? "long-way" : "needless-negation", value: neg(answer.end) },
        ];
      }
      const list: Candidate[] = [
        { id: "right", value: answer.at },
        {
          id: negative ? "long-way" : "needless-negation",
          value: slerp(from, neg(answer.end), p.t, { shortest: false }),
        },
        { id: "lerp-not-normalized", value: lerp(from, q, p.t) },
      ];
      // At t = ½ nlerp and slerp agree exactly (the chord's midpoint lies under the arc's):
      // nlerp is then no mistake at all.
      const n = nlerp(from, q, p.t);
      if (signFreeDistance(n, answer.at) >= DISTINCT) list.push({ id: "nlerp", value: n });
      return list;
    }
    case "average": {
      const sum = p.qs.reduce(
        (acc, q) => quat(acc.w + q.w, acc.x + q.x, acc.y + q.y, acc.z + q.z),
        quat(0, 0, 0, 0),
      );
      const list: Candidate[] = [{ id: "right", value: averageAnswer(p) }];
      try {
        list.push({ id: "naive-mean", value: naiveMean(p.qs) });
      } catch {
        // The components cancel: there is no naive mean to type.
      }
      list.push({ id: "naive-sum", value: quat(sum.w / 3, sum.x / 3, sum.y / 3, sum.z / 3) });
      return list;
    }
  }
}

/** The largest component difference between a and the nearer of ±b. */
export function signFreeDistance(a: Quat, b: Quat): number {
  return Math.min(maxAbsDiff(a, b), maxAbsDiff(a, neg(b)));
}

/** A problem whose recognised mistakes are all told apart, and whose answer is well defined. */
export function usable(p: Problem): boolean {
  switch (p.kind) {
    case "shortest-arc": {
      const c = V.cross(p.a, p.b);
      // Zero, parallel and antiparallel vectors: no axis, or infinitely many shortest arcs.
      if (V.lengthSq(p.a) === 0 || V.lengthSq(p.b) === 0 || V.lengthSq(c) === 0) return false;
      // A non-unit q has no other hint than "normalize": keep the mistakes apart from that too.
      return (
        apartQuats(candidates(p)) &&
        candidates(p)
          .slice(1)
          .every((m) => !proportional(m.value, shortestArcAnswer(p)))
      );
    }
    case "gimbal": {
      const v = gimbalValues(p);
      // 0 in the URL means "nothing typed": no value worth a hint may be 0.
      return (
        v.every((a) => angleDistance(a, 0) >= DISTINCT_DEGREES) &&
        v.every((a, n) => v.every((b, m) => m <= n || angleDistance(a, b) >= DISTINCT_DEGREES))
      );
    }
    case "short-way": {
      const { p: from, q } = unitPair(p);
      // Nearly ±q apart: the short way is then a coin toss, and nothing is learnt.
      if (Math.abs(dot(from, q)) < 0.15 || Math.abs(dot(from, q)) > 0.97) return false;
      const at = candidates(p, "at");
      // The end's two candidates are ±q: told apart by their sign, which matters there.
      // lerp's point may be proportional to the answer (at t = ½ it is): its own hint says "normalize".
      return (
        apartQuats(at) &&
        at.slice(1).every((m) => m.id === "lerp-not-normalized" || !proportional(m.value, at[0]!.value))
      );
    }
    case "average": {
      const c = candidates(p);
      const m = c[0]!.value;
      // Aligning the signs, summing and normalizing (the way by hand) must give Markley's
      // mean closely, so that both are one answer and no mistake lies between them.
      return (
        c.length === 3 &&
        signFreeDistance(alignedMean(p), m) < MARGIN / 5 &&
        apartQuats(c) &&
        !proportional(c[1]!.value, m)
      );
    }
  }
}

/** q is a multiple λ·p, λ ≠ 0 (so the normalized answer would be right), to within MARGIN. */
export function proportional(q: Quat, p: Quat): boolean {
  const n = norm(q);
  return n > 0 && signFreeDistance(scale(q, 1 / n), normalize(p)) < MARGIN;
}

function apartQuats(c: readonly Candidate[]): boolean {
  return c.every((a, n) => c.every((b, m) => m <= n || signFreeDistance(a.value, b.value) >= DISTINCT));
}

/** The right value and each recognised wrong value of the typed angle, in degrees. */
export function gimbalValues(p: GimbalProblem): number[] {
  const a = gimbalAnswer(p);
  if (a.locked) {
    const other = a.combination === "difference" ? p.yaw + p.roll : p.yaw - p.roll;
    return [a.value, other, -a.value];
  }
  return [a.value, 90 + Math.abs(p.pitch), Math.abs(p.pitch) - 90];
}

/** Degrees between two angles, the short way round the circle. */
export function angleDistance(a: number, b: number): number {
  const d = Math.abs(((((a - b) % 360) + 540) % 360) - 180);
  return d;
}

/** Draws are retried until the problem is usable; this many always suffice in practice (a test sweeps every seed). */
const MAX_DRAWS = 500;

/** The problem of variant `seed` (0: the lesson's case). The same seed gives the same problem, always. */
export function problemFor(kind: Kind, seed: number): Problem {
  if (seed === 0) return LESSON_CASES[kind];
  const next = mulberry32(seed * 2_654_435_761 + KINDS.indexOf(kind));
  let p: Problem = DRAW[kind](next);
  for (let n = 0; n < MAX_DRAWS && !usable(p); n++) p = DRAW[kind](next);
  return p;
}

/** A seed other than `current`, for "New numbers". */
export function nextSeed(current: number, next: () => number = Math.random): number {
  let seed = current;
  while (seed === current) seed = 1 + Math.floor(next() * MAX_VARIANT);
  return seed;
}

/**
 * The problem as a tool with other axes poses it: a and b are directions (vecToAxes), the
 * quaternions rotations (quatToAxes), so the tool's student computes with the same formulas
 * and gets the course's answer written in its axes. Each conversion is a signed permutation,
 * so a rounded quaternion stays exactly the four decimals shown, and every mistake stays as far
 * from the answer as in the course.
 *
 * The gimbal's yaw, pitch and roll stay the course's intrinsic Y, X, Z in every convention: the
 * exercise says so when the toolbar's Euler order is another (its lock, its merged pair and its
 * hints are about these three angles; the gimbal-lock widget shows the lock in every order).
 */
export function problemIn<P extends Problem>(p: P, axes: Axes): P {
  return poseIn(p, axes) as P;
}

function poseIn(p: Problem, axes: Axes): Problem {
  if (axes === "course") return p;
  const q = (r: Quat): Quat => clean(quatToAxes(r, axes));
  switch (p.kind) {
    case "gimbal":
      return p;
    case "shortest-arc": {
      const v = (a: Vec3): Vec3 => {
        const w = vecToAxes(a, axes);
        return vec3(w.x + 0, w.y + 0, w.z + 0);
      };
      return { ...p, a: v(p.a), b: v(p.b) };
    }
    case "short-way":
      return { ...p, p: q(p.p), q: q(p.q) };
    case "average":
      return { ...p, qs: [q(p.qs[0]), q(p.qs[1]), q(p.qs[2])] };
  }
}

/** −0 would show as "−0". */
function clean(r: Quat): Quat {
  return quat(r.w + 0, r.x + 0, r.y + 0, r.z + 0);
}

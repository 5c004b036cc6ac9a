/**
 * The rotation exercises of lessons 1, 3 and 4, as data: what is given, and the variants
 * "New numbers" draws from a seed (src/math/random.ts), so that `variant=17` in a URL is the
 * same problem on every machine. Variant 0 is the lesson's own problem. Angles are in
 * degrees here, as the student reads them; the math (src/math) gets radians.
 *
 * Every drawn problem has round numbers (angles that are multiples of 30° or 45°, small
 * integer axes and points), so that the answer has an exact form the student can type with
 * √, and every common mistake gives an answer of its own (see candidates.ts).
 */
import type { Axes } from "../../math/convention";
import { axisToAxes, vecToAxes } from "../../math/convention";
import { mulberry32 as random } from "../../math/random";
import type { Vec3 } from "../../math/vec3";
import { vec3 } from "../../math/vec3";

export type Kind = "complex-rotate" | "axis-angle" | "compose" | "cross";
/** Appended, never reordered: a kind's place seeds its variants. */
export const KINDS: readonly Kind[] = ["complex-rotate", "axis-angle", "compose", "cross"];

/** The largest seed "New numbers" draws and the URL accepts: four digits are easy to read out. */
export const MAX_VARIANT = 9999;

/** Lesson 1: turn the point z = re + im·i by θ. */
export interface ComplexRotate {
  readonly kind: "complex-rotate";
  readonly re: number;
  readonly im: number;
  readonly degrees: number;
}

/** Lesson 3: the unit quaternion of θ about the axis r (not always of length 1). */
export interface AxisAngleProblem {
  readonly kind: "axis-angle";
  readonly axis: Vec3;
  readonly degrees: number;
}

export type AxisName = "x" | "y" | "z";

/** A turn about a coordinate axis: the quarter and half turns of the lecture's examples. */
export interface Turn {
  readonly axis: AxisName;
  readonly degrees: number;
}

/** Lesson 4: where does q2q1 (q1 first) send p? */
export interface Compose {
  readonly kind: "compose";
  readonly q1: Turn;
  readonly q2: Turn;
  readonly p: Vec3;
}

/** Lesson 2's review: the cross product a × b of two integer vectors. */
export interface Cross {
  readonly kind: "cross";
  readonly a: Vec3;
  readonly b: Vec3;
}

export type Problem = ComplexRotate | AxisAngleProblem | Compose | Cross;

export const AXES: Readonly<Record<AxisName, Vec3>> = {
  x: vec3(1, 0, 0),
  y: vec3(0, 1, 0),
  z: vec3(0, 0, 1),
};

/** The lessons' own problems: each differs from the worked example printed just above it. */
export const LESSON_PROBLEMS: Readonly<Record<Kind, Problem>> = {
  "complex-rotate": { kind: "complex-rotate", re: 1, im: 2, degrees: 60 },
  "axis-angle": { kind: "axis-angle", axis: vec3(1, 1, 0), degrees: 90 },
  compose: {
    kind: "compose",
    q1: { axis: "z", degrees: 90 },
    q2: { axis: "x", degrees: 90 },
    p: vec3(1, 0, 0),
  },
  // The review's worked example is x × (1, 1, 0) = z: this one has every component non-zero.
  cross: { kind: "cross", a: vec3(1, 2, 0), b: vec3(0, 1, 3) },
};

function pick<T>(next: () => number, items: readonly T[]): T {
  return items[Math.floor(next() * items.length)] ?? (items[0] as T);
}

function vec3s(rows: readonly (readonly [number, number, number])[]): Vec3[] {
  return rows.map(([x, y, z]) => vec3(x, y, z));
}

/**
 * Angles whose cosine and sine are 0, ±1/2, ±√2/2, ±√3/2 or ±1. 180° is left out: turning
 * the other way by 180° lands on the same point, so that mistake could not be told apart.
 */
const COMPLEX_ANGLES = [30, 45, 60, 90, 120, 135, 150, 210, 225, 240, 270, 300, 315, 330];
const SMALL = [-3, -2, -1, 1, 2, 3];

/**
 * Angles whose half has an exact cosine (multiples of 30° or 45°); 180° is left out because
 * its conjugate is −q, the same rotation, so the "opposite angle" mistake would be right.
 */
const QUAT_ANGLES = [60, 90, 120, 240, 270, 300];
/** Axes with integer components whose normalization is exact: lengths 1, √2, √3, 2, 3 and 5. */
// A table, a row per length, the order the seeds pick from.
// prettier-ignore
const QUAT_AXES: readonly Vec3[] = vec3s([
  [1, 0, 0], [0, 1, 0], [0, 0, 1],
  [1, 1, 0], [1, 0, 1], [0, 1, 1],
  [1, 1, 1],
  [0, 0, 2], [2, 0, 0],
  [1, 2, 2], [2, 1, 2], [2, 2, 1],
  [0, 3, 4], [3, 0, 4],
]);

const TURN_ANGLES = [90, -90, 180];
// prettier-ignore
const POINTS: readonly Vec3[] = vec3s([
  [1, 0, 0], [0, 1, 0], [0, 0, 1],
  [1, 2, 0], [0, 1, 2], [2, 0, 1],
  [1, 1, 0], [1, 0, 2], [0, 2, 1],
]);

function withSigns(next: () => number, v: Vec3): Vec3 {
  const s = (): number => (next() < 0.5 ? -1 : 1);
  // 0 stays 0: a −0 component would show as "−0".
  return vec3(v.x === 0 ? 0 : s() * v.x, v.y === 0 ? 0 : s() * v.y, v.z === 0 ? 0 : s() * v.z);
}

function draw(kind: Kind, next: () => number): Problem {
  switch (kind) {
    case "complex-rotate":
      return { kind, re: pick(next, SMALL), im: pick(next, SMALL), degrees: pick(next, COMPLEX_ANGLES) };
    case "axis-angle":
      return { kind, axis: withSigns(next, pick(next, QUAT_AXES)), degrees: pick(next, QUAT_ANGLES) };
    case "compose": {
      const axes: AxisName[] = ["x", "y", "z"];
      const first = pick(next, axes);
      const second = pick(
        next,
        axes.filter((a) => a !== first),
      );
      return {
        kind,
        q1: { axis: first, degrees: pick(next, TURN_ANGLES) },
        q2: { axis: second, degrees: pick(next, TURN_ANGLES) },
        p: withSigns(next, pick(next, POINTS)),
      };
    }
    case "cross": {
      const v = (): Vec3 => vec3(pick(next, DIGITS), pick(next, DIGITS), pick(next, DIGITS));
      return { kind, a: v(), b: v() };
    }
  }
}

/** Components of the cross-product exercise: small, so that the products are done in one's head. */
const DIGITS = [-3, -2, -1, 0, 1, 2, 3];

/** Draws are retried until every mistake is told apart; this many always suffice in practice (a test sweeps every seed). */
const MAX_DRAWS = 200;

/**
 * The problem of variant `seed` (1…MAX_VARIANT) of `kind`; the same seed gives the same
 * problem, always. `distinct` says whether a draw's mistakes can all be told apart
 * (candidates.ts; passed in so that this module stays data).
 */
export function variant(kind: Kind, seed: number, distinct: (p: Problem) => boolean): Problem {
  const next = random(seed * 2_654_435_761 + KINDS.indexOf(kind));
  let problem = draw(kind, next);
  for (let n = 0; n < MAX_DRAWS && !distinct(problem); n++) problem = draw(kind, next);
  return problem;
}

/** A seed other than `current`, for the next "New numbers". */
export function nextSeed(current: number, next: () => number = Math.random): number {
  let seed = current;
  while (seed === current) seed = 1 + Math.floor(next() * MAX_VARIANT);
  return seed;
}

/**
 * The problem as a tool with other axes poses it: the same rotations and points, written in
 * `axes`, so that every number of the question, the answer and the worked solution is what a
 * student of that tool computes with the same formulas. An axis is axial (axisToAxes: Unity's
 * mirror flips it too), a point is a point; a turn about the course's x axis is a turn about
 * ±one of the tool's axes, and "−90° about x" is kept rather than "90° about −x".
 *
 * The complex plane is no 3D frame, and the cross product stays the numbers given: it is
 * lesson 2's algebra of number triples, the same formula in every frame; written in Unity's
 * mirrored axes a × b would be flipped (an axial vector), and its hints' right hand a left.
 * The conversions are signed permutations, so every mistake stays as far from the right
 * answer as in the course (`distinct` holds in every convention).
 */
export function problemIn(p: Problem, axes: Axes): Problem {
  if (axes === "course") return p;
  switch (p.kind) {
    case "complex-rotate":
    case "cross":
      return p;
    case "axis-angle":
      return { ...p, axis: clean(axisToAxes(p.axis, axes)) };
    case "compose":
      return { ...p, q1: turnIn(p.q1, axes), q2: turnIn(p.q2, axes), p: clean(vecToAxes(p.p, axes)) };
  }
}

function turnIn(t: Turn, axes: Axes): Turn {
  const v = axisToAxes(AXES[t.axis], axes);
  const [axis, sign]: [AxisName, number] = v.x !== 0 ? ["x", v.x] : v.y !== 0 ? ["y", v.y] : ["z", v.z];
  // 180° and −180° are one turn: the lesson's 180 stays 180.
  const degrees = sign < 0 && Math.abs(t.degrees) !== 180 ? -t.degrees : t.degrees;
  return { axis, degrees };
}

/** −0 would show as "−0". */
function clean(v: Vec3): Vec3 {
  return vec3(v.x + 0, v.y + 0, v.z + 0);
}

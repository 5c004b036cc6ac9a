/**
 * The rotation exercises' checker: pure, no DOM. The right answer and the answer of each
 * common mistake are computed with src/math (complex.ts, quat.ts) — never re-derived here —
 * and a typed answer is matched against them. Answers are lists of components: (re, im) for
 * a complex number, (w, x, y, z) for a quaternion (w first, as on the slides), (x, y, z) for
 * a vector. A problem comes already written in the active convention's axes (problemIn); a
 * quaternion typed in its component order is read into (w, x, y, z) (exercise-convention.ts),
 * so only the order mistake depends on the order.
 */
import type { Complex } from "../../math/complex";
import { add, complex, expi, mul as cmul } from "../../math/complex";
import type { TypedNumber } from "../../math/answer";
import {
  CEILING,
  NEEDED_DECIMALS,
  agrees,
  compare,
  readComplex,
  readVec3,
  roundsFrom,
  trigInDegrees,
  values,
} from "../../math/answer";
import { errorSpan } from "../../math/parse";
import type { ComponentOrder } from "../../math/convention";
import type { Quat } from "../../math/quat";
import type { CommonVerdict } from "../exercise-kit";
import { conj, fromAxisAngle, mul, pure, quat, rotate, vectorPart } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { cross, length } from "../../math/vec3";
import type { AxisAngleProblem, ComplexRotate, Compose, Cross, Problem, Turn } from "./problems";
import { RAD_PER_DEG } from "../kit/format";
import { AXES } from "./problems";
import { listedIn, misordered, readQuatIn } from "../exercise-convention";

/*
 * Whether a typed answer is a value is src/math/answer.ts's to say, as for every checked
 * exercise: to the precision typed, never looser than CEILING (three decimals).
 */
/** How far apart the right answer and every mistake's answer must be, so that no hint is ambiguous: 20 times CEILING. */
export const DISTINCT = 20 * CEILING;

export type Mistake =
  /* lesson 1 */
  | "wrong-way"
  | "wrong-unit"
  | "added"
  | "swapped-parts"
  /* lesson 3 */
  | "full-angle"
  | "unnormalized"
  | "xyzw"
  | "conjugate"
  /* lesson 4 */
  | "order"
  | "no-inverse"
  | "angle-sign"
  /* lesson 3, read from the typed text: cos(45) for cos(45°) */
  | "radians"
  /* lesson 2's review of the cross product */
  | "reversed"
  | "middle-sign"
  | "componentwise";

/**
 * Mistakes recognised only where their answer is told apart from the right one and from
 * every other mistake's: the problems drawn (`distinct`) do not depend on them, so a
 * variant's numbers are the same with them as without.
 */
export const OPTIONAL_MISTAKES: Readonly<Partial<Record<Problem["kind"], readonly Mistake[]>>> = {
  "axis-angle": ["wrong-unit"],
};

/** The mistakes each kind recognises, in the order they are tried. */
export const MISTAKES: Readonly<Record<Problem["kind"], readonly Mistake[]>> = {
  "complex-rotate": ["wrong-way", "wrong-unit", "added", "swapped-parts"],
  "axis-angle": ["full-angle", "unnormalized", "xyzw", "conjugate"],
  compose: ["order", "no-inverse", "angle-sign"],
  cross: ["reversed", "middle-sign", "componentwise"],
};

export type Answer = readonly number[];

export interface Candidate {
  readonly mistake: Mistake;
  readonly value: Answer;
}

const ofComplex = (z: Complex): Answer => [z.re, z.im];
const ofQuat = (q: Quat): Answer => [q.w, q.x, q.y, q.z];
const ofVec = (v: Vec3): Answer => [v.x, v.y, v.z];

export function turnQuat(t: Turn): Quat {
  return fromAxisAngle(AXES[t.axis], t.degrees * RAD_PER_DEG);
}

/** The rotation the problem is about: e^{iθ} as a complex number, or the quaternion q (q2q1 for compose). */
export function rotationOf(p: AxisAngleProblem | Compose): Quat {
  return p.kind === "axis-angle"
    ? fromAxisAngle(p.axis, p.degrees * RAD_PER_DEG)
    : mul(turnQuat(p.q2), turnQuat(p.q1));
}

export function rightAnswer(p: Problem): Answer {
  switch (p.kind) {
    case "complex-rotate":
      return ofComplex(cmul(complex(p.re, p.im), expi(p.degrees * RAD_PER_DEG)));
    case "axis-angle":
      return ofQuat(rotationOf(p));
    case "compose":
      return ofVec(rotate(rotationOf(p), p.p));
    case "cross":
      return ofVec(cross(p.a, p.b));
  }
}

function crossMistakes(p: Cross): Candidate[] {
  const c = cross(p.a, p.b);
  return [
    // b × a: the factors swapped, or the left hand used.
    { mistake: "reversed", value: ofVec(cross(p.b, p.a)) },
    // a1b3 − a3b1 for the y component: the pattern of x and z carried over, out of the cycle.
    { mistake: "middle-sign", value: [c.x, -c.y, c.z] },
    // The dot product's pairs, not summed: (a1b1, a2b2, a3b3).
    { mistake: "componentwise", value: [p.a.x * p.b.x, p.a.y * p.b.y, p.a.z * p.b.z] },
  ];
}

function complexMistakes(p: ComplexRotate): Candidate[] {
  const z = complex(p.re, p.im);
  const right = cmul(z, expi(p.degrees * RAD_PER_DEG));
  return [
    { mistake: "wrong-way", value: ofComplex(cmul(z, expi(-p.degrees * RAD_PER_DEG))) },
    // The degrees fed to cos and sin as if they were radians: a calculator in the wrong mode.
    { mistake: "wrong-unit", value: ofComplex(cmul(z, expi(p.degrees))) },
    { mistake: "added", value: ofComplex(add(z, expi(p.degrees * RAD_PER_DEG))) },
    { mistake: "swapped-parts", value: [right.im, right.re] },
  ];
}

function axisAngleMistakes(p: AxisAngleProblem, order: ComponentOrder): Candidate[] {
  const q = rotationOf(p);
  const r = length(p.axis);
  return [
    // fromAxisAngle halves its angle: twice θ gives (cos θ, sin θ · r̂), the full angle.
    { mistake: "full-angle", value: ofQuat(fromAxisAngle(p.axis, 2 * p.degrees * RAD_PER_DEG)) },
    { mistake: "unnormalized", value: [q.w, q.x * r, q.y * r, q.z * r] },
    // The other component order typed: (x, y, z, w) where (w, x, y, z) is read, or w first where w comes last.
    { mistake: "xyzw", value: misordered(ofQuat(q), order) },
    { mistake: "conjugate", value: ofQuat(conj(q)) },
    // cos(θ/2) and sin(θ/2) on a calculator left in radians: θ/2 degrees read as radians.
    { mistake: "wrong-unit", value: ofQuat(fromAxisAngle(p.axis, p.degrees)) },
  ];
}

function composeMistakes(p: Compose): Candidate[] {
  const q1 = turnQuat(p.q1);
  const q2 = turnQuat(p.q2);
  const q = mul(q2, q1);
  return [
    { mistake: "order", value: ofVec(rotate(mul(q1, q2), p.p)) },
    // q p alone, its vector part taken as the answer.
    { mistake: "no-inverse", value: ofVec(vectorPart(mul(q, pure(p.p)))) },
    { mistake: "angle-sign", value: ofVec(rotate(mul(conj(q2), conj(q1)), p.p)) },
    { mistake: "angle-sign", value: ofVec(rotate(mul(conj(q2), q1), p.p)) },
    { mistake: "angle-sign", value: ofVec(rotate(mul(q2, conj(q1)), p.p)) },
  ];
}

function maxDiff(a: Answer, b: Answer): number {
  return Math.max(...a.map((v, n) => Math.abs(v - (b[n] ?? 0))));
}

function negated(a: Answer): Answer {
  return a.map((v) => -v);
}

/** A quaternion answer is a rotation up to sign: q and −q are matched alike. */
function upToSign(p: Problem): boolean {
  return p.kind === "axis-angle";
}

function apart(p: Problem, a: Answer, b: Answer, by: number): boolean {
  return maxDiff(a, b) >= by && (!upToSign(p) || maxDiff(a, negated(b)) >= by);
}

/**
 * The mistakes that give a wrong answer for this problem: a mistake that happens to give
 * the right answer (the unnormalized axis when it has length 1, the sign of a half turn) is
 * no mistake here and has no hint. `order` is the component order the answer is read in.
 */
export function candidates(p: Problem, order: ComponentOrder = "wxyz"): Candidate[] {
  const all =
    p.kind === "complex-rotate"
      ? complexMistakes(p)
      : p.kind === "axis-angle"
        ? axisAngleMistakes(p, order)
        : p.kind === "compose"
          ? composeMistakes(p)
          : crossMistakes(p);
  const right = rightAnswer(p);
  const kept = all.filter((c) => apart(p, c.value, right, DISTINCT));
  const optional = OPTIONAL_MISTAKES[p.kind] ?? [];
  return kept.filter(
    (c) =>
      !optional.includes(c.mistake) || kept.every((o) => o === c || apart(p, c.value, o.value, DISTINCT)),
  );
}

/** Whether a positive multiple of `right` (other than 1) is what `a` is: the scaled answer of a non-unit q. */
function scaleOf(a: Answer, right: Answer): number | undefined {
  const rr = right.reduce((s, v) => s + v * v, 0);
  if (rr === 0) return undefined;
  const k = a.reduce((s, v, n) => s + v * (right[n] ?? 0), 0) / rr;
  if (!(k > 0)) return undefined;
  return maxDiff(
    a,
    right.map((v) => k * v),
  ) < CEILING
    ? k
    : undefined;
}

/**
 * Whether every mistake this kind recognises can be told apart in problem `p`: the right
 * answer and each mistake's answer are DISTINCT apart (the same mistake in two ways, such
 * as the sign of either angle, may coincide), none of them is a scaled right answer, and
 * only the mistakes that cannot apply (see `candidates`) are missing. The order mistake is
 * another list in each component order: a problem is drawn distinct in both (a test sweeps
 * the seeds and finds the same draws as with w first alone).
 */
export function distinct(p: Problem): boolean {
  return distinctIn(p, "wxyz") && (p.kind !== "axis-angle" || distinctIn(p, "xyzw"));
}

function distinctIn(p: Problem, order: ComponentOrder): boolean {
  const right = rightAnswer(p);
  const list = candidates(p, order);
  const present = new Set(list.map((c) => c.mistake));
  const optional: readonly Mistake[] =
    p.kind === "axis-angle" && length(p.axis) === 1 ? ["unnormalized"] : [];
  const needed = MISTAKES[p.kind].filter((m) => !optional.includes(m));
  if (!needed.every((m) => present.has(m))) return false;
  if (p.kind === "compose" && list.some((c) => scaleOf(c.value, right) !== undefined)) return false;
  return list.every((a, n) =>
    list.every((b, m) => m <= n || a.mistake === b.mistake || apart(p, a.value, b.value, DISTINCT)),
  );
}

/** "coarse" includes −q: right to the decimals typed, but too few of them. */
export type Verdict =
  | CommonVerdict
  /** −q: the same rotation as q, so right, with a note (lesson 3, "q and −q"). */
  | { readonly kind: "negated" }
  | { readonly kind: "mistake"; readonly mistake: Mistake }
  /** compose: the right direction, the wrong length — q p q* with a non-unit q scales by |q|². */
  | { readonly kind: "scaled"; readonly factor: number }
  /** The length is wrong (|z| for a point, 1 for a rotation quaternion, |p| for a vector): a rotation keeps it. */
  | { readonly kind: "length"; readonly length: number; readonly expected: number }
  /** Something else: the first wrong component. */
  | { readonly kind: "wrong"; readonly component: number };

/** Right answers score 1 of 1; −q is right (the same rotation). There is no partial credit: see the widget's report. */
export const MAX_SCORE = 1;

export interface Check {
  readonly verdict: Verdict;
  readonly score: number;
  readonly value?: Answer;
}

/**
 * The typed text as an answer of the problem's kind, with its precision, a quaternion as
 * (w, x, y, z) whatever `order` it was listed in; throws parse.ts's errors, with their positions.
 */
export function readAnswer(p: Problem, text: string, order: ComponentOrder = "wxyz"): TypedNumber[] {
  return READERS[p.kind](text, order);
}

const READERS: Readonly<Record<Problem["kind"], (text: string, order: ComponentOrder) => TypedNumber[]>> = {
  "complex-rotate": readComplex,
  "axis-angle": readQuatIn,
  compose: readVec3,
  cross: readVec3,
};

/** The typed text as an answer of the problem's kind; throws parse.ts's errors, with their positions. */
export function parseAnswer(p: Problem, text: string, order: ComponentOrder = "wxyz"): Answer {
  return values(readAnswer(p, text, order));
}

/** Whether the typed answer is `a` (or, for a quaternion, −a), to the precision typed. */
function matches(p: Problem, typed: readonly TypedNumber[], a: Answer): boolean {
  return agrees(typed, a) || (upToSign(p) && agrees(typed, negated(a)));
}

function norm(a: Answer): number {
  return Math.hypot(...a);
}

/** The length a right answer has: |z|, 1 or |p|. */
function expectedLength(p: Problem): number {
  return norm(rightAnswer(p));
}

/** Below this relative change a length counts as kept: rounding to 3 places changes it by less. */
const SAME_LENGTH = 2 * CEILING;

/**
 * How much the rounding typed can change a length: each of the n components by half a unit
 * in the coarsest last digit typed, √n times that at most. (0.50, 0.61, 0.00, 0.61) has
 * length 0.997 as a unit quaternion rounded to 2 decimals may. A whole number is held as
 * 0.000 would be, an exact form is not rounded at all.
 */
function roundingOfLength(typed: readonly TypedNumber[]): number {
  const decimals = typed
    .map((t) => (t.decimals === 0 ? NEEDED_DECIMALS : t.decimals))
    .filter((d): d is number => d !== undefined);
  if (decimals.length === 0) return 0;
  return Math.sqrt(typed.length) * 0.5 * 10 ** -Math.min(...decimals);
}

/** Judges `text` as the answer to `p` (in the convention's axes), a quaternion read in `order`. */
export function check(p: Problem, text: string, order: ComponentOrder = "wxyz"): Check {
  if (text.trim() === "") return { verdict: { kind: "empty" }, score: 0 };
  let typed: TypedNumber[];
  try {
    typed = readAnswer(p, text, order);
  } catch (e) {
    const span = errorSpan(e) ?? { start: 0, end: text.length };
    const message = e instanceof Error ? e.message : "this is not a number I can read";
    return { verdict: { kind: "syntax", message, start: span.start, end: span.end }, score: 0 };
  }
  const value = values(typed);
  const result = (verdict: Verdict): Check => ({
    verdict,
    score: verdict.kind === "correct" || verdict.kind === "negated" ? MAX_SCORE : 0,
    value,
  });
  const right = rightAnswer(p);
  const plus = compare(typed, right);
  const minus = upToSign(p) ? compare(typed, negated(right)) : plus;
  if (plus.kind === "right") return result({ kind: "correct" });
  if (upToSign(p) && minus.kind === "right") return result({ kind: "negated" });
  // cos(45) for cos(45°), read off what was typed: the most telling hint, so it comes before
  // the mistakes' values (the calculator's radians typed as numbers gives the same ones).
  if (p.kind === "axis-angle" || p.kind === "complex-rotate") {
    const found = trigInDegrees(text, p.kind === "axis-angle" ? "quaternion" : "complex");
    const inDegrees = found && (p.kind === "axis-angle" ? listedIn(found, text, order) : found);
    if (
      inDegrees &&
      matches(
        p,
        typed.map((t, n) => ({ ...t, value: inDegrees[n] ?? 0 })),
        right,
      )
    ) {
      return result({ kind: "mistake", mistake: p.kind === "axis-angle" ? "radians" : "wrong-unit" });
    }
  }
  // The right answer rounded to the decimals typed is no mistake, whatever else it rounds to.
  const rounding = roundsFrom(typed, right) || (upToSign(p) && roundsFrom(typed, negated(right)));
  for (const c of rounding ? [] : candidates(p, order)) {
    if (matches(p, typed, c.value)) return result({ kind: "mistake", mistake: c.mistake });
  }
  // Before any judgement of the length or a component: a right answer typed too roughly is
  // said to be so, never blamed on the axis or a sign.
  const coarse = plus.kind === "coarse" ? plus : minus.kind === "coarse" ? minus : undefined;
  if (coarse) {
    const { decimals, typed: typedDecimals, cutOff } = coarse;
    return result({ kind: "coarse", decimals, typed: typedDecimals, cutOff });
  }
  if (p.kind === "compose") {
    const k = scaleOf(value, right);
    if (k !== undefined) return result({ kind: "scaled", factor: k });
  }
  const expected = expectedLength(p);
  const got = norm(value);
  if (Math.abs(got - expected) > SAME_LENGTH * expected + roundingOfLength(typed))
    return result({ kind: "length", length: got, expected });
  // With q and −q alike, the component to point at is the one wrong for the nearer of the two.
  const target =
    upToSign(p) && maxDiff(value, negated(right)) < maxDiff(value, right) ? negated(right) : right;
  const off = compare(typed, target);
  return result({ kind: "wrong", component: off.kind === "right" ? 0 : off.component });
}

/** A quaternion of an answer list, for display. */
export function asQuat(a: Answer): Quat {
  return quat(a[0] ?? 0, a[1] ?? 0, a[2] ?? 0, a[3] ?? 0);
}

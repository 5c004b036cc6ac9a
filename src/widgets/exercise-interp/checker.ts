/**
 * The checker of <exercise-interp>: pure, no DOM. It reads what the student typed, compares
 * it with the answer from src/math (problems.ts) and, when it is wrong, names the common
 * mistake it matches, so that each mistake gets its own hint (feedback.ts).
 */
import type { Agreement, ExactTolerance, TypedNumber } from "../../math/answer";
import {
  CEILING,
  EXACT_TOLERANCE,
  FLOOR,
  agrees,
  compare,
  readNumber,
  precisionOf,
  roundsFrom,
  trigInDegrees,
  values,
} from "../../math/answer";
import type { ComponentOrder } from "../../math/convention";
import type { Expr } from "../../math/parse";
import { errorSpan, evaluate, parseList } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { dot, neg, norm, quat } from "../../math/quat";
import type { GimbalProblem, Problem, QuatMistake } from "./problems";
import { listedIn, readQuatIn } from "../exercise-convention";
import { alignedMean, candidates, gimbalAnswer, proportional, shortWayAnswer, unitPair } from "./problems";

export type GimbalMistake =
  /** It is locked (pitch ±90°), and the answer says it is not. */
  | "missed-lock"
  /** 89° (or 88°) called locked: the lock is exactly ±90°. */
  | "near-lock"
  /** Called locked far from ±90°. */
  | "not-near-lock"
  /** yaw + roll at +90° or yaw − roll at −90°. */
  | "combination"
  /** The right size, the wrong sign. */
  | "sign"
  /** 90 + |pitch| or |pitch| − 90: the distance to the lock with the sign of pitch mixed up. */
  | "distance-sign";

export type Verdict =
  | { readonly kind: "empty" }
  | { readonly kind: "syntax"; readonly message: string; readonly start: number; readonly end: number }
  /**
   * Right. `note` says why a different-looking answer counts: −q is the same rotation
   * ("negated"); the slides' "take −p" keeps q and negates the whole path ("minus-p").
   */
  | { readonly kind: "right"; readonly note?: "negated" | "minus-p" }
  /** Right (or −q) to the decimals typed, but too few of them: "right to 2 decimals: give 3". */
  | {
      readonly kind: "coarse";
      readonly decimals: number;
      readonly typed: number;
      readonly cutOff: boolean;
    }
  /** "radians": cos(45) typed for cos(45°), read off the text, as in the rotation exercises. */
  | { readonly kind: "mistake"; readonly id: Exclude<QuatMistake, "right"> | GimbalMistake | "radians" }
  /** The right direction in 4D, but not a unit quaternion. */
  | { readonly kind: "not-normalized"; readonly norm: number }
  /** Readable, wrong, and no mistake we know. */
  | { readonly kind: "wrong"; readonly norm?: number };

export interface Result {
  /** One verdict per answer field, by the field's attribute name. */
  readonly fields: Readonly<Record<string, Verdict>>;
  readonly score: number;
  readonly max: number;
  /** Every field could be read (nothing empty or unreadable): only then is a score recorded. */
  readonly readable: boolean;
}

/**
 * A typed quaternion: its components with their precision (src/math/answer.ts), their
 * values, and how an exact form in it is held: short-way's and average's quaternions are
 * shown rounded to four decimals, so (√3/2, 0, 0, −1/2) is only within FLOOR of the answer
 * computed from them; shortest-arc's whole-number vectors are exact.
 */
interface Typed {
  readonly typed: readonly TypedNumber[];
  readonly value: Quat;
  readonly exact: ExactTolerance;
}

function exactFor(p: Exclude<Problem, GimbalProblem>): ExactTolerance {
  return p.kind === "shortest-arc" ? EXACT_TOLERANCE : FLOOR;
}

function read(text: string, exact: ExactTolerance, order: ComponentOrder): Typed | { verdict: Verdict } {
  if (text.trim() === "") return { verdict: { kind: "empty" } };
  try {
    const typed = readQuatIn(text, order);
    const [w, x, y, z] = values(typed) as [number, number, number, number];
    return { typed, value: quat(w, x, y, z), exact };
  } catch (e) {
    const span = errorSpan(e) ?? { start: 0, end: text.length };
    const message = e instanceof Error ? e.message : "this is not a quaternion";
    return { verdict: { kind: "syntax", message, start: span.start, end: span.end } };
  }
}

/** The number under one degree sign around it, "−20°" as −20: the field is in degrees already. */
function withoutUnit(e: Expr): Expr {
  if (e.type === "deg") return e.arg;
  return e.type === "neg" ? { ...e, arg: withoutUnit(e.arg) } : e;
}

/** A typed angle in degrees: "20", "20°", "20º", "-20 deg", "20 degrees", "20,5". */
export function readDegrees(text: string): { value: number; typed: TypedNumber } | { verdict: Verdict } {
  if (text.trim() === "") return { verdict: { kind: "empty" } };
  // The word at the end, as the parser's "deg": only there can it be the unit alone.
  const source = text.replace(/deg(?:ree)?s?(\s*)$/iu, "deg$1");
  try {
    // Refuses what is no number, and "20°°" (a unit twice), with its position.
    readNumber(source);
    // parseNumber reads "°" as a conversion to radians; here the number is degrees already,
    // so one unit around the whole number is dropped, and its precision is the number's.
    const e = parseList(source, { single: true })[0]!;
    const inner = withoutUnit(e);
    const value = evaluate(inner).w;
    const decimals = precisionOf(inner);
    const typed: TypedNumber = decimals === undefined ? { value } : { value, decimals };
    return { value, typed };
  } catch (e) {
    const span = errorSpan(e) ?? { start: 0, end: text.length };
    const message = e instanceof Error ? e.message : "this is not a number";
    return { verdict: { kind: "syntax", message, start: span.start, end: span.end } };
  }
}

function four(q: Quat): number[] {
  return [q.w, q.x, q.y, q.z];
}

/** Whether the typed answer is q, to the precision typed. */
function is(t: Typed, q: Quat): boolean {
  return agrees(t.typed, four(q), t.exact);
}

/** Whether it is q or −q, the same rotation. */
function isSignFree(t: Typed, q: Quat): boolean {
  return is(t, q) || is(t, neg(q));
}

function coarse(a: Agreement): Verdict | undefined {
  return a.kind === "coarse"
    ? { kind: "coarse", decimals: a.decimals, typed: a.typed, cutOff: a.cutOff }
    : undefined;
}

/**
 * One typed quaternion against the candidates: right (±), roughly right, a known mistake
 * (±), unnormalized, or wrong. `also` are other forms of the right answer (the mean by hand).
 */
function judge(t: Typed, list: ReturnType<typeof candidates>, also: readonly Quat[] = []): Verdict {
  const [right, ...mistakes] = list;
  if (!right) return { kind: "wrong" };
  if (is(t, right.value) || also.some((q) => is(t, q))) return { kind: "right" };
  if (is(t, neg(right.value)) || also.some((q) => is(t, neg(q)))) return { kind: "right", note: "negated" };
  // The right answer rounded to the decimals typed is no mistake, whatever else it rounds to.
  const rounding =
    roundsFrom(t.typed, four(right.value), t.exact) || roundsFrom(t.typed, four(neg(right.value)), t.exact);
  for (const m of rounding ? [] : mistakes) {
    if (isSignFree(t, m.value)) return { kind: "mistake", id: m.id as Exclude<QuatMistake, "right"> };
  }
  // Before any judgement of the length: a right answer typed too roughly is said to be so.
  const rough =
    coarse(compare(t.typed, four(right.value), t.exact)) ??
    coarse(compare(t.typed, four(neg(right.value)), t.exact));
  if (rough) return rough;
  const n = norm(t.value);
  // "Divide by the norm" only for a length that is not 1 to the three decimals asked for.
  if (proportional(t.value, right.value) && Math.abs(n - 1) >= CEILING)
    return { kind: "not-normalized", norm: n };
  return Math.abs(n - 1) >= CEILING ? { kind: "wrong", norm: n } : { kind: "wrong" };
}

/**
 * A wrong answer that is right with every cos(45) read as cos(45°): a calculator, or the
 * text, in radians where the angle is in degrees. Anything else keeps its verdict.
 */
function radians(
  t: Typed,
  text: string,
  verdict: Verdict,
  p: Exclude<Problem, GimbalProblem>,
  order: ComponentOrder,
): Verdict {
  if (verdict.kind !== "wrong" && verdict.kind !== "not-normalized") return verdict;
  const found = trigInDegrees(text, "quaternion");
  if (!found) return verdict;
  const inDegrees = listedIn(found, text, order);
  const [w, x, y, z] = inDegrees as [number, number, number, number];
  const right = candidates(p)[0]!.value;
  const asDegrees: Typed = {
    ...t,
    typed: t.typed.map((c, n) => ({ ...c, value: inDegrees[n] ?? 0 })),
    value: quat(w, x, y, z),
  };
  return isSignFree(asDegrees, right) ? { kind: "mistake", id: "radians" } : verdict;
}

/**
 * The typed answers of a quaternion kind: `a1` (and `a2` for short-way), listed in `order`
 * (a sum as written); `p` is posed in the convention's axes (problemIn).
 */
export function checkQuatAnswers(
  p: Exclude<Problem, GimbalProblem>,
  texts: { a1: string; a2?: string },
  order: ComponentOrder = "wxyz",
): Result {
  if (p.kind !== "short-way") {
    const one = read(texts.a1, exactFor(p), order);
    const also = p.kind === "average" ? [alignedMean(p)] : [];
    const verdict =
      "verdict" in one ? one.verdict : radians(one, texts.a1, judge(one, candidates(p), also), p, order);
    return {
      fields: { a1: verdict },
      score: verdict.kind === "right" ? 1 : 0,
      max: 1,
      readable: !("verdict" in one),
    };
  }
  const end = read(texts.a1, exactFor(p), order);
  const at = read(texts.a2 ?? "", exactFor(p), order);
  const atVerdict = "verdict" in at ? at.verdict : judge(at, candidates(p, "at"));
  let endVerdict: Verdict;
  if ("verdict" in end) endVerdict = end.verdict;
  else {
    // The end is a direction to head for: its sign is the whole question, so −end is no
    // "same rotation" here; it is the long way (or a needless negation).
    const answer = shortWayAnswer(p);
    const { p: from, q } = unitPair(p);
    if (is(end, answer.end)) endVerdict = { kind: "right" };
    else if (is(end, neg(answer.end))) {
      // q kept while p·q < 0, with the point at t the negative of slerp's: the slides'
      // "take −p", the same rotations along the same path.
      const minusP =
        dot(from, q) < 0 && !("verdict" in at) && atVerdict.kind === "right" && is(at, neg(answer.at));
      endVerdict = minusP
        ? { kind: "right", note: "minus-p" }
        : { kind: "mistake", id: dot(from, q) < 0 ? "long-way" : "needless-negation" };
    } else endVerdict = judge(end, [{ id: "right", value: answer.end }]);
    if (endVerdict.kind === "right" && endVerdict.note === "negated") endVerdict = { kind: "wrong" };
  }
  const score = [endVerdict, atVerdict].filter((v) => v.kind === "right").length;
  return {
    fields: { a1: endVerdict, a2: atVerdict },
    score,
    max: 2,
    readable: !("verdict" in end) && !("verdict" in at),
  };
}

export interface GimbalAnswers {
  /** "" while the toggle is not set. */
  readonly locked: "" | "yes" | "no";
  /** Only asked when the answer says locked. */
  readonly combination: "" | "difference" | "sum";
  readonly value: string;
}

/** How close to ±90° a pitch is "near the lock" for the hint about 89°: within 2.5°. */
const NEAR_LOCK = 2.5;

/**
 * Two points: locked or not (the toggle), then the typed angle: the combination and its
 * value when locked, the pitch's distance to the lock when not. The angle is checked only
 * when the toggle is right, since it answers a different question otherwise.
 */
export function checkGimbal(p: GimbalProblem, answers: GimbalAnswers): Result {
  const answer = gimbalAnswer(p);
  const read = readDegrees(answers.value);
  const locked: Verdict =
    answers.locked === ""
      ? { kind: "empty" }
      : (answers.locked === "yes") === answer.locked
        ? { kind: "right" }
        : answer.locked
          ? { kind: "mistake", id: "missed-lock" }
          : {
              kind: "mistake",
              id: 90 - Math.abs(p.pitch) <= NEAR_LOCK ? "near-lock" : "not-near-lock",
            };
  let value: Verdict;
  if ("verdict" in read) value = read.verdict;
  else if (locked.kind !== "right") value = { kind: "wrong" };
  else {
    const typed = read.typed;
    // An angle is the same a turn later: 380 for 20 is right, compared as the 20 it means.
    const around = (a: number): number => (answer.locked ? a + 360 * Math.round((typed.value - a) / 360) : a);
    const agreement = (a: number): Agreement => compare([typed], [around(a)]);
    const isAngle = (a: number): boolean => agreement(a).kind === "right";
    const right = agreement(answer.value);
    if (answer.locked && answers.combination === "") value = { kind: "empty" };
    else if (answer.locked && answers.combination !== answer.combination)
      value = { kind: "mistake", id: "combination" };
    else if (right.kind === "right") value = { kind: "right" };
    else if (right.kind === "coarse") value = coarse(right) ?? { kind: "wrong" };
    else if (answer.locked) {
      const other = answer.combination === "difference" ? p.yaw + p.roll : p.yaw - p.roll;
      if (isAngle(other)) value = { kind: "mistake", id: "combination" };
      else if (isAngle(-answer.value)) value = { kind: "mistake", id: "sign" };
      else value = { kind: "wrong" };
    } else if (isAngle(90 + Math.abs(p.pitch)) || isAngle(Math.abs(p.pitch) - 90)) {
      value = { kind: "mistake", id: "distance-sign" };
    } else value = { kind: "wrong" };
  }
  const readable =
    answers.locked !== "" &&
    !("verdict" in read) &&
    !(answers.locked === "yes" && answers.combination === "");
  return {
    fields: { locked, deg: value },
    score: [locked, value].filter((v) => v.kind === "right").length,
    max: 2,
    readable,
  };
}

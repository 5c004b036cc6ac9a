/**
 * What Exercise 1 says to the student, as text and TeX: the given quaternions, the feedback
 * on an answer, the hints one step at a time and the worked solution. Pure. Values are exact
 * (src/math/exact.ts) whenever the factors are, so √2/2 · √2/2 shows as 1/2; otherwise they
 * are floating point, shown as the calculator shows them.
 */
import type { Exact, ExactQuat } from "../../math/exact";
import {
  E0,
  eAdd,
  eEquals,
  eMul,
  eNeg,
  eQuat,
  eSub,
  eToNumber,
  eToTex,
  eToText,
  rational,
  sqrtOf,
} from "../../math/exact";
import { eqToTex, eqToText } from "../../math/exact";
import type { Quat } from "../../math/quat";
import { quat } from "../../math/quat";
import type { Shown } from "../kit/format";
import { inOrder, showQuatSum, showSurd } from "../kit/format";
import type { Which } from "./checker";
import { components } from "./checker";
import type { Problem } from "./variants";

/* ---------------------------------------------------------------- numbers */

/** How close a double must be to one of the exercise's exact values to be taken as it: rounding noise of parsing is ~1e-16. */
const EXACT_MATCH = 1e-12;

const HALF = rational(1, 2);
const KNOWN: readonly Exact[] = [E0, HALF, eMul(sqrtOf(2), HALF), eMul(sqrtOf(3), HALF), rational(1)].flatMap(
  (e) => (e.terms.length === 0 ? [e] : [e, eNeg(e)]),
);

function exactOf(v: number): Exact | undefined {
  return KNOWN.find((e) => Math.abs(eToNumber(e) - v) < EXACT_MATCH);
}

/** The exact quaternion a double quaternion stands for, when each component is 0, ±1/2, ±√2/2, ±√3/2 or ±1. */
export function exactQuatOf(q: Quat): ExactQuat | undefined {
  const [w, x, y, z] = components(q).map(exactOf);
  return w && x && y && z ? eQuat(w, x, y, z) : undefined;
}

/** The arithmetic the steps are computed in: exact when the factors are, else doubles. */
interface Field<T> {
  readonly zero: T;
  add(a: T, b: T): T;
  sub(a: T, b: T): T;
  mul(a: T, b: T): T;
  neg(a: T): T;
  show(a: T): Shown;
  isZero(a: T): boolean;
  toNumber(a: T): number;
}

const EXACT: Field<Exact> = {
  zero: E0,
  add: eAdd,
  sub: eSub,
  mul: eMul,
  neg: eNeg,
  show: (a) => ({ text: eToText(a), tex: eToTex(a) }),
  isZero: (a) => eEquals(a, E0),
  toNumber: eToNumber,
};

/** Below this a double is shown as 0, as in the calculator: rounding noise, not a value. */
const SHOW_AS_ZERO = 5e-13;

const FLOAT: Field<number> = {
  zero: 0,
  add: (a, b) => a + b,
  sub: (a, b) => a - b,
  mul: (a, b) => a * b,
  neg: (a) => -a,
  show: showSurd,
  isZero: (a) => Math.abs(a) < SHOW_AS_ZERO,
  toNumber: (a) => a,
};

type Four<T> = readonly [T, T, T, T];

export function fourOf<T>(q: { readonly w: T; readonly x: T; readonly y: T; readonly z: T }): Four<T> {
  return [q.w, q.x, q.y, q.z];
}

/* ---------------------------------------------------------------- shown quaternions */

function tupleOf<T>(f: Field<T>, c: readonly T[]): Shown {
  const shown = c.map((v) => f.show(v));
  return {
    text: `(${shown.map((s) => s.text).join(", ")})`,
    tex: `\\left(${shown.map((s) => s.tex).join(",\\ ")}\\right)`,
  };
}

/**
 * Four components (w, x, y, z) as a tuple in the active component order: this is algebra, so
 * of a convention only the order applies; the scalar–vector pairs (w, v) are named and stay.
 */
function quadOf<T>(f: Field<T>, c: Four<T>): Shown {
  return tupleOf(f, inOrder({ w: c[0], x: c[1], y: c[2], z: c[3] }));
}

/** A quaternion as (w, x, y, z), or (x, y, z, w) where w comes last, exact where possible: "(√2/2, 0, 0, √2/2)". */
export function showTuple(q: Quat, exact?: ExactQuat): Shown {
  return exact ? quadOf(EXACT, fourOf(exact)) : quadOf(FLOAT, fourOf(q));
}

/** A quaternion as w + xi + yj + zk, exact where possible. */
export function showAlgebraic(q: Quat, exact?: ExactQuat): Shown {
  return exact ? { text: eqToText(exact), tex: eqToTex(exact) } : showQuatSum(q);
}

/* ---------------------------------------------------------------- steps */

export interface Step {
  readonly title: string;
  readonly text: string;
  readonly tex: string;
}

/** The names of the two factors of an answer: q1q2 has q1 on the left. */
export function factorNames(which: Which): [string, string] {
  return which === "pq" ? ["1", "2"] : ["2", "1"];
}

export function productName(which: Which): { text: string; tex: string } {
  return which === "pq" ? { text: "q1q2", tex: "q_1 q_2" } : { text: "q2q1", tex: "q_2 q_1" };
}

function dot<T>(f: Field<T>, a: readonly T[], b: readonly T[]): T {
  return a.reduce((sum, v, n) => f.add(sum, f.mul(v, b[n] ?? f.zero)), f.zero);
}

function cross<T>(f: Field<T>, a: readonly T[], b: readonly T[]): [T, T, T] {
  const [ax, ay, az] = a as [T, T, T];
  const [bx, by, bz] = b as [T, T, T];
  return [
    f.sub(f.mul(ay, bz), f.mul(az, by)),
    f.sub(f.mul(az, bx), f.mul(ax, bz)),
    f.sub(f.mul(ax, by), f.mul(ay, bx)),
  ];
}

interface Parts<T> {
  readonly w1: T;
  readonly w2: T;
  readonly v1: readonly T[];
  readonly v2: readonly T[];
  readonly scalar: T;
  readonly mixed: readonly T[];
  readonly crossed: readonly T[];
  readonly pq: Four<T>;
  readonly qp: Four<T>;
}

/** The scalar–vector form of the product, (w1w2 − v1·v2, w1v2 + w2v1 ± v1×v2), part by part. */
function parts<T>(f: Field<T>, a: Four<T>, b: Four<T>): Parts<T> {
  const [w1, ...v1] = a;
  const [w2, ...v2] = b;
  const scalar = f.sub(f.mul(w1, w2), dot(f, v1, v2));
  const mixed = v1.map((x, n) => f.add(f.mul(w1, v2[n] ?? f.zero), f.mul(w2, x)));
  const crossed = cross(f, v1, v2);
  const pq = [scalar, ...mixed.map((m, n) => f.add(m, crossed[n] ?? f.zero))] as unknown as Four<T>;
  const qp = [scalar, ...mixed.map((m, n) => f.sub(m, crossed[n] ?? f.zero))] as unknown as Four<T>;
  return { w1, w2, v1, v2, scalar, mixed, crossed, pq, qp };
}

function vec<T>(f: Field<T>, v: readonly T[]): Shown {
  return tupleOf(f, v);
}

function steps<T>(f: Field<T>, a: Four<T>, b: Four<T>): { steps: Step[]; pq: Four<T>; qp: Four<T> } {
  const s = parts(f, a, b);
  const w1 = f.show(s.w1);
  const w2 = f.show(s.w2);
  const v1 = vec(f, s.v1);
  const v2 = vec(f, s.v2);
  const dotShown = f.show(dot(f, s.v1, s.v2));
  const w1w2 = f.show(f.mul(s.w1, s.w2));
  const scalar = f.show(s.scalar);
  const mixed = vec(f, s.mixed);
  const crossed = vec(f, s.crossed);
  const minusCrossed = vec(
    f,
    s.crossed.map((c) => f.neg(c)),
  );
  const pq = quadOf(f, s.pq);
  const qp = quadOf(f, s.qp);
  return {
    pq: s.pq,
    qp: s.qp,
    steps: [
      {
        title: "Scalar–vector form",
        text: `Write q1 = (w1, v1) with w1 = ${w1.text}, v1 = ${v1.text}, and q2 = (w2, v2) with w2 = ${w2.text}, v2 = ${v2.text}. Then q1q2 = (w1w2 − v1·v2, w1v2 + w2v1 + v1 × v2); in q2q1 only the cross product changes sign.`,
        tex: `\\begin{aligned} q_1 &= (w_1, \\vec v_1) = \\left(${w1.tex},\\ ${v1.tex}\\right) \\\\ q_2 &= (w_2, \\vec v_2) = \\left(${w2.tex},\\ ${v2.tex}\\right) \\\\ q_1 q_2 &= \\left(w_1 w_2 - \\vec v_1 \\cdot \\vec v_2,\\; w_1 \\vec v_2 + w_2 \\vec v_1 + \\vec v_1 \\times \\vec v_2\\right) \\end{aligned}`,
      },
      {
        title: "The scalar part (the same in both products)",
        text: `w1w2 − v1·v2 = ${w1w2.text} − ${dotShown.text} = ${scalar.text}.`,
        tex: `w_1 w_2 - \\vec v_1 \\cdot \\vec v_2 = ${w1w2.tex} - \\left(${dotShown.tex}\\right) = ${scalar.tex}`,
      },
      {
        title: "The vector part without the cross product (the same in both)",
        text: `w1v2 + w2v1 = ${mixed.text}.`,
        tex: `w_1 \\vec v_2 + w_2 \\vec v_1 = ${mixed.tex}`,
      },
      {
        title: "The cross product (where the two products differ)",
        text: `v1 × v2 = ${crossed.text}, and v2 × v1 = −(v1 × v2) = ${minusCrossed.text}.`,
        tex: `\\vec v_1 \\times \\vec v_2 = ${crossed.tex}, \\qquad \\vec v_2 \\times \\vec v_1 = ${minusCrossed.tex}`,
      },
      {
        title: "Worked solution",
        text: `q1q2 = (${scalar.text}, ${mixed.text} + ${crossed.text}) = ${pq.text}; q2q1 = (${scalar.text}, ${mixed.text} − ${crossed.text}) = ${qp.text}.`,
        tex: `\\begin{aligned} q_1 q_2 &= \\left(${scalar.tex},\\ ${mixed.tex} + ${crossed.tex}\\right) = ${pq.tex} \\\\ q_2 q_1 &= \\left(${scalar.tex},\\ ${mixed.tex} - ${crossed.tex}\\right) = ${qp.tex} \\end{aligned}`,
      },
    ],
  };
}

export interface Solution {
  readonly steps: readonly Step[];
  /** The products as the worked solution computes them (a test checks them against mul). */
  readonly pq: Quat;
  readonly qp: Quat;
  /** The products as tuples in the active order, for the feedback on a right answer. */
  readonly shownPq: Shown;
  readonly shownQp: Shown;
}

function toQuat<T>(f: Field<T>, c: Four<T>): Quat {
  return quat(f.toNumber(c[0]), f.toNumber(c[1]), f.toNumber(c[2]), f.toNumber(c[3]));
}

export function solve(problem: Problem): Solution {
  const exact = problem.exact ?? exactPair(problem);
  return exact
    ? solveIn(EXACT, fourOf(exact.q1), fourOf(exact.q2))
    : solveIn(FLOAT, fourOf(problem.q1), fourOf(problem.q2));
}

function solveIn<T>(f: Field<T>, q1: Four<T>, q2: Four<T>): Solution {
  const r = steps(f, q1, q2);
  return {
    steps: r.steps,
    pq: toQuat(f, r.pq),
    qp: toQuat(f, r.qp),
    shownPq: quadOf(f, r.pq),
    shownQp: quadOf(f, r.qp),
  };
}

function exactPair(problem: Problem): { q1: ExactQuat; q2: ExactQuat } | undefined {
  const q1 = exactQuatOf(problem.q1);
  const q2 = exactQuatOf(problem.q2);
  return q1 && q2 ? { q1, q2 } : undefined;
}

/** The problem with exact values filled in when its doubles are the exercise's kind of numbers. */
export function withExact(problem: Problem): Problem {
  if (problem.exact) return problem;
  const exact = exactPair(problem);
  return exact ? { ...problem, exact } : problem;
}

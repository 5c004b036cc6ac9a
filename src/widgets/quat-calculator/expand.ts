/**
 * The product pq written out as on the slides: the sixteen products of a component of p
 * and a component of q, each unit product replaced by Hamilton's rules (i² = −1, ij = k, …),
 * then the terms collected into w + xi + yj + zk. Pure and generic over the numbers, so that
 * the same steps serve doubles (4-decimal display) and ../../math/exact (exact display).
 */
import type { Exact, ExactQuat } from "../../math/exact";
import { E0, eAdd, eIsNegative, eIsZero, eMul, eNeg, eQuat, eqToTex, eToTex } from "../../math/exact";
import type { Quat } from "../../math/quat";
import { mul, quat } from "../../math/quat";
import { showQuatSum, showSurd } from "../kit/format";

export const UNITS = ["1", "i", "j", "k"] as const;
export type Unit = (typeof UNITS)[number];

const AS_QUAT: Readonly<Record<Unit, Quat>> = {
  "1": quat(1, 0, 0, 0),
  i: quat(0, 1, 0, 0),
  j: quat(0, 0, 1, 0),
  k: quat(0, 0, 0, 1),
};

export interface Rule {
  readonly sign: 1 | -1;
  readonly unit: Unit;
}

/** e_a e_b = ±e_c, read off ../../math/quat's product of the units rather than re-derived. */
export function unitProduct(a: Unit, b: Unit): Rule {
  const r = mul(AS_QUAT[a], AS_QUAT[b]);
  const n = [r.w, r.x, r.y, r.z].findIndex((c) => c !== 0);
  const c = [r.w, r.x, r.y, r.z][n] ?? 1;
  return { sign: c < 0 ? -1 : 1, unit: UNITS[n] ?? "1" };
}

/** What the expansion needs of a kind of number. */
export interface Numbers<T> {
  readonly zero: T;
  add(a: T, b: T): T;
  mul(a: T, b: T): T;
  neg(a: T): T;
  isZero(a: T): boolean;
  /** Written with a minus in front (a sum of roots keeps its own signs: false). */
  isNegative(a: T): boolean;
  /** A sum of several terms, which needs brackets as a factor. */
  isSum(a: T): boolean;
  tex(a: T): string;
}

export const DOUBLES: Numbers<number> = {
  zero: 0,
  add: (a, b) => a + b,
  mul: (a, b) => a * b,
  neg: (a) => -a,
  // The display's own zero: rounding noise such as 1e-17 is not a term worth writing.
  isZero: (a) => showSurd(a).text === "0",
  isNegative: (a) => a < 0,
  isSum: () => false,
  tex: (a) => showSurd(a).tex,
};

export const EXACT: Numbers<Exact> = {
  zero: E0,
  add: eAdd,
  mul: eMul,
  neg: eNeg,
  isZero: eIsZero,
  isNegative: (a) => a.terms.length === 1 && eIsNegative(a),
  isSum: (a) => a.terms.length > 1,
  tex: eToTex,
};

export interface Term<T> {
  /** The unit of p's component and of q's: the term is (a e_left)(b e_right). */
  readonly left: Unit;
  readonly right: Unit;
  readonly a: T;
  readonly b: T;
  /** a·b */
  readonly product: T;
  /** e_left e_right by Hamilton's rules. */
  readonly rule: Rule;
  /** rule.sign · a · b, the coefficient of rule.unit. */
  readonly value: T;
}

export interface Expansion<T> {
  /** All sixteen, p's component by p's component (1, i, j, k), then q's. */
  readonly terms: readonly Term<T>[];
  /** The sum of the terms landing on each unit, in the order of `terms`. */
  readonly collected: readonly [T, T, T, T];
}

export function expand<T>(n: Numbers<T>, p: readonly [T, T, T, T], q: readonly [T, T, T, T]): Expansion<T> {
  const terms: Term<T>[] = [];
  const sums: [T | undefined, T | undefined, T | undefined, T | undefined] = [
    undefined,
    undefined,
    undefined,
    undefined,
  ];
  UNITS.forEach((left, i) => {
    UNITS.forEach((right, j) => {
      const a = p[i]!;
      const b = q[j]!;
      const product = n.mul(a, b);
      const rule = unitProduct(left, right);
      const value = rule.sign < 0 ? n.neg(product) : product;
      terms.push({ left, right, a, b, product, rule, value });
      const at = UNITS.indexOf(rule.unit);
      const sum = sums[at];
      // The first term starts the sum (rather than 0 + it), so doubles round as mul's own sum does.
      sums[at] = sum === undefined ? value : n.add(sum, value);
    });
  });
  return { terms, collected: sums.map((s) => s ?? n.zero) as [T, T, T, T] };
}

export function components(q: Quat): [number, number, number, number] {
  return [q.w, q.x, q.y, q.z];
}

export function exactComponents(q: ExactQuat): [Exact, Exact, Exact, Exact] {
  return [q.w, q.x, q.y, q.z];
}

/* ---------------------------------------------------------------- TeX */

function unitTex(u: Unit): string {
  return u === "1" ? "" : u;
}

/** The unit pair of a term as written before the rules: "", "j", "kj", "i^2". */
function pairTex(a: Unit, b: Unit): string {
  if (a === "1") return unitTex(b);
  if (b === "1") return a;
  return a === b ? `${a}^2` : `${a}${b}`;
}

function factor<T>(n: Numbers<T>, v: T): string {
  const tex = n.tex(v);
  return n.isNegative(v) || n.isSum(v) ? `\\left(${tex}\\right)` : tex;
}

/** One signed term of a sum: first gets its sign alone, later ones " + " or " - ". */
function signed(first: boolean, negative: boolean, body: string): string {
  if (first) return negative ? `-${body}` : body;
  return negative ? ` - ${body}` : ` + ${body}`;
}

/** A coefficient times a unit, for a sum: "\tfrac{1}{2}\,j", "j" for 1, "\left(1 + \sqrt{2}\right) k". */
function coefficientTimes<T>(n: Numbers<T>, v: T, unit: Unit, first: boolean): string {
  const negative = n.isNegative(v);
  const magnitude = negative ? n.neg(v) : v;
  let tex = n.tex(magnitude);
  if (n.isSum(magnitude) && unit !== "1") tex = `\\left(${tex}\\right)`;
  if (unit !== "1") tex = tex === "1" ? unit : `${tex}\\,${unit}`;
  return signed(first, negative, tex);
}

const WRITTEN: Readonly<Record<Unit, string>> = { "1": "1", i: "i", j: "j", k: "k" };

function ruleTex(a: Unit, b: Unit, r: Rule): string {
  return `${pairTex(a, b)} = ${r.sign < 0 ? "-" : ""}${WRITTEN[r.unit]}`;
}

/**
 * The steps as one `aligned` block of display TeX: the product of the operands, its non-zero
 * terms among the sixteen (a line for each component of p), Hamilton's rules applied, the
 * terms collected by unit, and the result. `pTex` and `qTex` are the operands as displayed.
 */
export function expansionTex<T>(
  n: Numbers<T>,
  e: Expansion<T>,
  pTex: string,
  qTex: string,
  resultTex: string,
): string {
  const live = e.terms.filter((t) => !n.isZero(t.a) && !n.isZero(t.b) && !n.isZero(t.product));
  const lines: string[] = [`pq &= \\left(${pTex}\\right)\\left(${qTex}\\right)`];
  if (live.length === 0) {
    lines.push("&= 0 \\quad \\text{(each of the sixteen terms has a factor 0)}");
    return `\\begin{aligned}${lines.join(" \\\\ ")}\\end{aligned}`;
  }
  // The sixteen terms, one line per component of p; a term with a zero factor is left out.
  const rows = UNITS.map((u) => live.filter((t) => t.left === u)).filter((r) => r.length > 0);
  rows.forEach((row, r) => {
    const body = row
      .map((t, m) => {
        const first = r === 0 && m === 0;
        const unit = pairTex(t.left, t.right);
        const tex = `${factor(n, t.a)} \\cdot ${factor(n, t.b)}${unit === "" ? "" : `\\,${unit}`}`;
        return first ? tex : ` + ${tex}`;
      })
      .join("");
    lines.push(`${r === 0 ? "&=" : "&\\phantom{=}"} ${body}`);
  });
  const omitted = 16 - live.length;
  if (omitted > 0) {
    // Said as a part of sixteen, so that the four or so lines above add up to the sixteen terms.
    lines.push(`&\\phantom{=} \\text{(the other ${omitted} of the 16 terms are 0)}`);
  }
  // Hamilton's rules: each product of units becomes ±1, ±i, ±j or ±k. Each line names the
  // rules used on it, so "by kj = −i" stands beside the term it turned into −i.
  rows.forEach((row, r) => {
    const body = row.map((t, m) => coefficientTimes(n, t.value, t.rule.unit, r === 0 && m === 0)).join("");
    const used = row.filter((t) => t.left !== "1" && t.right !== "1");
    const rules = [
      ...new Map(used.map((t) => [`${t.left}${t.right}`, ruleTex(t.left, t.right, t.rule)])).values(),
    ];
    const note = rules.length > 0 ? `\\qquad \\text{by } ${rules.join(",\\ ")}` : "";
    lines.push(`${r === 0 ? "&=" : "&\\phantom{=}"} ${body}${note}`);
  });
  // Collected by unit: each coefficient is the sum of the terms that landed on it.
  const groups = UNITS.map((u) => ({
    unit: u,
    parts: live.filter((t) => t.rule.unit === u && !n.isZero(t.value)),
  })).filter((g) => g.parts.length > 0);
  const collected = groups
    .map((g, m) => {
      const inner = g.parts
        .map((t, k) => signed(k === 0, n.isNegative(t.value), factorless(n, t.value)))
        .join("");
      const body =
        g.parts.length === 1 ? null : `\\left(${inner}\\right)${g.unit === "1" ? "" : `\\,${g.unit}`}`;
      return body === null
        ? coefficientTimes(n, g.parts[0]!.value, g.unit, m === 0)
        : m === 0
          ? body
          : ` + ${body}`;
    })
    .join("");
  const collectedLine = `&= ${collected}`;
  if (groups.some((g) => g.parts.length > 1)) lines.push(collectedLine);
  lines.push(`&= ${resultTex}`);
  return `\\begin{aligned}${lines.join(" \\\\ ")}\\end{aligned}`;
}

/** A value's magnitude, bracketed when it is a sum: the sign is written by `signed`. */
function factorless<T>(n: Numbers<T>, v: T): string {
  const m = n.isNegative(v) ? n.neg(v) : v;
  return n.isSum(m) ? `\\left(${n.tex(m)}\\right)` : n.tex(m);
}

/** The step-by-step TeX of pq, exact when both operands are, in doubles otherwise. */
export function productSteps(p: Quat, q: Quat, exact?: { p: ExactQuat; q: ExactQuat }): string {
  if (exact) {
    const e = expand(EXACT, exactComponents(exact.p), exactComponents(exact.q));
    const [w, x, y, z] = e.collected;
    return expansionTex(EXACT, e, eqToTex(exact.p), eqToTex(exact.q), eqToTex(eQuat(w, x, y, z)));
  }
  const e = expand(DOUBLES, components(p), components(q));
  const [w, x, y, z] = e.collected;
  return expansionTex(DOUBLES, e, showQuatSum(p).tex, showQuatSum(q).tex, showQuatSum(quat(w, x, y, z)).tex);
}

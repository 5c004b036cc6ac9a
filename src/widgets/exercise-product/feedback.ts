/**
 * What Exercise 1 says of an answer, in words: what is right, or which mistake it looks
 * like and where, down to the term and the unit product that carries its sign. Pure; the
 * values are exact when the factors are (solution.ts).
 */
import { coarseText } from "../../math/answer";
import { eMul, eNeg, eToText } from "../../math/exact";
import { showSurd } from "../kit/format";
import type { Component, Term, Verdict, Which } from "./checker";
import { COMPONENT_NAMES, components } from "./checker";
import { factorNames, fourOf, productName, solve, withExact } from "./solution";
import type { Problem } from "./variants";

const LETTERS = ["w", "x", "y", "z"] as const;
const UNIT_INDEX = { "1": 0, i: 1, j: 2, k: 3 } as const;
const SUBSCRIPT: Readonly<Record<string, string>> = { "1": "₁", "2": "₂" };

/** "z₁y₂": the two components a term multiplies. */
function termFactors(term: Term, which: Which): string {
  const [left, right] = factorNames(which);
  return `${LETTERS[UNIT_INDEX[term.left]]}${SUBSCRIPT[left] ?? left}${LETTERS[UNIT_INDEX[term.right]]}${SUBSCRIPT[right] ?? right}`;
}

/** The unit product a term carries, and why it has its sign, in the words of the slides. */
function unitRule(term: Term): string {
  const { left, right, sign } = term;
  const result = ["1", "i", "j", "k"][term.component] ?? "1";
  const value = `${sign < 0 ? "−" : ""}${result}`;
  if (left === "1" && right === "1") return "1·1 = 1";
  if (left === "1" || right === "1") return `${left}·${right} = ${value} (1 is the identity)`;
  if (left === right) return `${left}² = −1`;
  const cycle = "ijk";
  const forward = cycle[(cycle.indexOf(left) + 1) % 3] === right;
  return `${left}${right} = ${value} (${forward ? "with" : "against"} the cycle i → j → k → i)`;
}

/** Where a term comes from, named with the factors of the product checked: v2 × v1 for q2q1. */
function originWords(origin: Term["origin"], which: Which): string {
  const [l, r] = factorNames(which);
  switch (origin) {
    case "scalars":
      return "the product of the scalar parts";
    case "dot":
      return `the dot product −v${l}·v${r}`;
    case "scalar-vector":
      return `the terms w${l}v${r} + w${r}v${l}`;
    case "cross":
      return `the cross product v${l} × v${r}`;
  }
}

function componentName(c: Component): string {
  return COMPONENT_NAMES[c];
}

/**
 * The feedback on one answer, in words: what is right, or which mistake it looks like and
 * where. `shown` is the right product, said only when the answer is right.
 */
export function feedback(verdict: Verdict, which: Which, problem: Problem): string {
  const name = productName(which).text;
  const otherName = productName(which === "pq" ? "qp" : "pq").text;
  const [l, r] = factorNames(which);
  switch (verdict.kind) {
    case "empty":
      return `Type ${name} first.`;
    case "syntax":
      return `I cannot read this: ${verdict.message}.`;
    case "correct": {
      const s = solve(problem);
      return `Right: ${name} = ${(which === "pq" ? s.shownPq : s.shownQp).text}.`;
    }
    case "coarse":
      return coarseText(verdict);
    case "swapped":
      return `This is ${otherName}, not ${name}: the factors are in the wrong order. In ${name}, q${l} is on the left; swapping the factors flips the sign of the cross product v${l} × v${r}.`;
    case "negated":
      return `Every component has the wrong sign: this is −(${name}), a different quaternion. Check the signs from the start: the real part is w${l}w${r} − v${l}·v${r}.`;
    case "no-cross":
      return `The ${componentName(verdict.component)} is wrong: the cross product v${l} × v${r} is missing. The scalar part and w${l}v${r} + w${r}v${l} are right, but the product also adds v${l} × v${r}, the part that makes q1q2 differ from q2q1.`;
    case "term": {
      const t = verdict.term;
      const where = `The ${componentName(verdict.component)} is wrong`;
      const what = `the term ${termFactors(t, which)} from ${originWords(t.origin, which)}`;
      const value = termValue(t, which, problem);
      return verdict.error === "sign"
        ? `${where}: ${what} has the wrong sign. It carries ${unitRule(t)}, so it adds ${value}.`
        : `${where}: ${what} seems to be missing. It carries ${unitRule(t)} and adds ${value}.`;
    }
    case "component": {
      // The factors' values and the unit rule are said apart: "w₁w₂ = √2/2 · √2/2 = 1/2,
      // with the unit product 1·1 = 1", so the rule is not read as the term's value.
      const terms = verdict.terms.map((t) => termWorking(t, which, problem));
      const list =
        terms.length === 0
          ? "all of its terms are 0 here, so it is 0"
          : terms.length === 1
            ? `its only non-zero term is ${terms[0] ?? ""}: check it`
            : `its non-zero terms are ${terms.join("; ")}: check each of them`;
      return `The ${componentName(verdict.component)} is wrong: ${list}.`;
    }
  }
}

/** A term's two factors and their product, exact when the factors are: ["1/2", "√2/2", "√2/4"]. */
function termParts(term: Term, which: Which, problem: Problem): [string, string, string] {
  const exact = withExact(problem).exact;
  const [li, ri] = [UNIT_INDEX[term.left], UNIT_INDEX[term.right]];
  if (!exact) {
    const [p, q] = which === "pq" ? [problem.q1, problem.q2] : [problem.q2, problem.q1];
    const a = components(p)[li];
    const b = components(q)[ri];
    return [showSurd(a).text, showSurd(b).text, showSurd(a * b).text];
  }
  const [p, q] = which === "pq" ? [exact.q1, exact.q2] : [exact.q2, exact.q1];
  const a = fourOf(p)[li];
  const b = fourOf(q)[ri];
  return [eToText(a), eToText(b), eToText(eMul(a, b))];
}

/** "z₁z₂ = 1/2 · 1/2 = 1/4, with the unit product k² = −1, so it adds −1/4". */
function termWorking(term: Term, which: Which, problem: Problem): string {
  const [a, b, product] = termParts(term, which, problem);
  const rule = `with the unit product ${unitRule(term)}`;
  const adds = term.sign < 0 ? `, so it adds ${termValue(term, which, problem)}` : "";
  return `${termFactors(term, which)} = ${a} · ${b} = ${product}, ${rule}${adds}`;
}

/** A term's value, exact when the factors are: "−1/2" rather than "−0.5". */
function termValue(term: Term, which: Which, problem: Problem): string {
  const exact = withExact(problem).exact;
  if (!exact) return showSurd(term.value).text;
  const [p, q] = which === "pq" ? [exact.q1, exact.q2] : [exact.q2, exact.q1];
  const product = eMul(fourOf(p)[UNIT_INDEX[term.left]], fourOf(q)[UNIT_INDEX[term.right]]);
  return eToText(term.sign < 0 ? eNeg(product) : product);
}

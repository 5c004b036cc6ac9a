/**
 * Exercise 1's checker: pure, no DOM. Given q1 and q2 (w first, as on the slides) and the
 * two answers the student typed, it says whether each is q1q2 and q2q1, and, when it is not,
 * which common mistake it is (the products swapped, −(q1q2), the cross product forgotten or
 * one of its terms with the wrong sign) or else the first wrong component and the terms it
 * is made of. The products come from src/math/quat.ts; the sixteen-term expansion below is
 * only a way of naming the terms, and a test checks that it sums to `mul`. An answer is typed
 * in the active component order (`order`: four listed numbers x, y, z, w where w comes last, a
 * sum as written) and judged as (w, x, y, z): the algebra has no axes to convert.
 */
import type { TypedNumber } from "../../math/answer";
import { CEILING, compare, roundsFrom, values } from "../../math/answer";
import type { ComponentOrder } from "../../math/convention";
import { readQuatIn } from "../exercise-convention";
import { errorSpan } from "../../math/parse";
import type { Quat } from "../../math/quat";
import type { CommonVerdict } from "../exercise-kit";
import { mul, neg, quat, sub } from "../../math/quat";

/*
 * Whether a typed component is right is src/math/answer.ts's to say, as for every checked
 * exercise. The components of these exercises are sums of quarters of 1, √2, √3 and √6, so
 * two different values are at least 0.01 apart, ten times CEILING: nothing wrong passes.
 */

/** Below this a term is too small for a typed answer to show, so it is worth no hint. */
const NEGLIGIBLE = CEILING;

/** Component order, w first: the index into the four components. */
export type Component = 0 | 1 | 2 | 3;
export const COMPONENTS: readonly Component[] = [0, 1, 2, 3];
/** How the components are named to a student: w is the real part, then the i, j, k parts. */
export const COMPONENT_NAMES = [
  "real part (w)",
  "i component (x)",
  "j component (y)",
  "k component (z)",
] as const;

type Unit = "1" | "i" | "j" | "k";
const UNITS: readonly Unit[] = ["1", "i", "j", "k"];
const AS_QUAT: Record<Unit, Quat> = {
  "1": quat(1, 0, 0, 0),
  i: quat(0, 1, 0, 0),
  j: quat(0, 0, 1, 0),
  k: quat(0, 0, 0, 1),
};

export function components(q: Quat): [number, number, number, number] {
  return [q.w, q.x, q.y, q.z];
}

/** Where a term of the product comes from, in the scalar–vector form (p0q0 − p·q, p0q + q0p + p×q). */
export type Origin = "scalars" | "dot" | "scalar-vector" | "cross";

/** One of the sixteen terms of pq: p's component `a` times q's component `b`, times the unit product. */
export interface Term {
  /** The component of pq the term lands in. */
  readonly component: Component;
  /** The units of the two factors, e.g. "k" and "j" for the term of k·j. */
  readonly left: Unit;
  readonly right: Unit;
  /** The sign Hamilton's rules give the unit product: kj = −i, so −1. */
  readonly sign: 1 | -1;
  readonly origin: Origin;
  /** The term's value: sign · p_left · q_right. */
  readonly value: number;
}

function originOf(left: Unit, right: Unit): Origin {
  if (left === "1" && right === "1") return "scalars";
  if (left === "1" || right === "1") return "scalar-vector";
  return left === right ? "dot" : "cross";
}

/** The sixteen terms of pq, the unit products signed by Hamilton's rules (from `mul` itself). */
export function expansion(p: Quat, q: Quat): Term[] {
  const pc = components(p);
  const qc = components(q);
  const terms: Term[] = [];
  UNITS.forEach((left, a) => {
    UNITS.forEach((right, b) => {
      const unitProduct = components(mul(AS_QUAT[left], AS_QUAT[right]));
      const component = unitProduct.findIndex((c) => c !== 0) as Component;
      const sign = unitProduct[component] < 0 ? -1 : 1;
      terms.push({
        component,
        left,
        right,
        sign,
        origin: originOf(left, right),
        value: sign * (pc[a] ?? 0) * (qc[b] ?? 0),
      });
    });
  });
  return terms;
}

/** The quaternion a list of terms sums to. */
export function sumTerms(terms: readonly Term[]): Quat {
  const c = [0, 0, 0, 0];
  for (const t of terms) c[t.component] = (c[t.component] ?? 0) + t.value;
  return quat(c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, c[3] ?? 0);
}

/**
 * Whether two quaternions are one answer: closer than any typed answer could tell apart
 * (twice CEILING, the loosest an answer is ever read). For comparing the products and the
 * mistakes with each other; a typed answer is compared with `agrees`.
 */
export function close(a: Quat, b: Quat): boolean {
  return COMPONENTS.every((n) => Math.abs(components(a)[n] - components(b)[n]) < 2 * CEILING);
}

/**
 * Whether the typed answer is `q`, to the precision it was typed with: right, or `q`
 * rounded to fewer decimals. For a mistake that says which one it is, as "(0.61, 0.35, 0.61,
 * −0.35)" is the swapped product: checkOne has already said "coarse" to every answer that
 * the right one rounds to, so what matches here is told apart from it by its own digits.
 */
function is(answer: readonly TypedNumber[], q: Quat): boolean {
  return roundsFrom(answer, components(q));
}

function firstWrong(answer: readonly TypedNumber[], expected: Quat): Component | undefined {
  const c = compare(answer, components(expected));
  return c.kind === "right" ? undefined : (c.component as Component);
}

/** Which answer: "pq" is q1q2, "qp" is q2q1. */
export type Which = "pq" | "qp";

export type Verdict =
  | CommonVerdict
  /** The other product: the order of the factors was reversed. */
  | { readonly kind: "swapped" }
  /** Every component has the wrong sign. */
  | { readonly kind: "negated" }
  /** p0q0 − p·q and p0q + q0p are right, p × q was left out. */
  | { readonly kind: "no-cross"; readonly component: Component }
  /** One term of the expansion has the wrong sign ("sign") or is missing ("missing"). */
  | {
      readonly kind: "term";
      readonly error: "sign" | "missing";
      readonly term: Term;
      readonly component: Component;
    }
  /** Something else: the first wrong component, and the terms it is the sum of. */
  | { readonly kind: "component"; readonly component: Component; readonly terms: readonly Term[] };

export interface Check {
  readonly verdict: Verdict;
  /** The parsed answer, when it parsed. */
  readonly value?: Quat;
}

/** The factors of the product an answer should be: q1q2 = (q1, q2), q2q1 = (q2, q1). */
export function factors(which: Which, q1: Quat, q2: Quat): [Quat, Quat] {
  return which === "pq" ? [q1, q2] : [q2, q1];
}

/** Which single-term mistake explains `answer`, preferring cross-product terms (the usual culprit). */
function termMistake(
  answer: readonly TypedNumber[],
  terms: readonly Term[],
  expected: Quat,
): Verdict | undefined {
  const order: Origin[] = ["cross", "dot", "scalar-vector", "scalars"];
  for (const origin of order) {
    for (const term of terms) {
      if (term.origin !== origin || Math.abs(term.value) < NEGLIGIBLE) continue;
      const c = components(expected);
      for (const error of ["sign", "missing"] as const) {
        const shifted = [...c];
        shifted[term.component] = (shifted[term.component] ?? 0) - (error === "sign" ? 2 : 1) * term.value;
        const candidate = quat(shifted[0] ?? 0, shifted[1] ?? 0, shifted[2] ?? 0, shifted[3] ?? 0);
        if (is(answer, candidate)) return { kind: "term", error, term, component: term.component };
      }
    }
  }
  return undefined;
}

/**
 * The verdict on one answer. `other` is the student's other answer, parsed (or undefined):
 * an answer equal to the other product is the swap mistake, unless the other answer is that
 * same product, typed right — then both cannot be "the other one", and the single term that
 * differs is the better hint.
 */
export function checkOne(
  which: Which,
  text: string,
  q1: Quat,
  q2: Quat,
  other?: readonly TypedNumber[],
  order: ComponentOrder = "wxyz",
): Check {
  if (text.trim() === "") return { verdict: { kind: "empty" } };
  let typed: TypedNumber[];
  try {
    typed = readQuatIn(text, order);
  } catch (e) {
    const span = errorSpan(e) ?? { start: 0, end: text.length };
    return {
      verdict: {
        kind: "syntax",
        message: e instanceof Error ? e.message : "this is not a quaternion",
        start: span.start,
        end: span.end,
      },
    };
  }
  const [p, q] = factors(which, q1, q2);
  const expected = mul(p, q);
  const reversed = mul(q, p);
  const terms = expansion(p, q);
  const [w, x, y, z] = values(typed) as [number, number, number, number];
  const value = quat(w, x, y, z);
  const result = (verdict: Verdict): Check => ({ verdict, value });
  const agreement = compare(typed, components(expected));
  if (agreement.kind === "right") return result({ kind: "correct" });
  // The right answer rounded to the decimals typed is no mistake, whatever else it rounds to.
  if (roundsFrom(typed, components(expected)) && agreement.kind === "coarse") {
    const { decimals, typed: typedDecimals, cutOff } = agreement;
    return result({ kind: "coarse", decimals, typed: typedDecimals, cutOff });
  }
  if (is(typed, reversed)) {
    const otherIsReversedToo = other !== undefined && is(other, reversed);
    const single = otherIsReversedToo ? termMistake(typed, terms, expected) : undefined;
    return result(single ?? { kind: "swapped" });
  }
  if (is(typed, neg(expected))) return result({ kind: "negated" });
  const cross = terms.filter((t) => t.origin === "cross");
  const withoutCross = sub(expected, sumTerms(cross));
  if (is(typed, withoutCross)) {
    return result({ kind: "no-cross", component: firstWrong(typed, expected) ?? 1 });
  }
  const single = termMistake(typed, terms, expected);
  if (single) return result(single);
  // A mistake's answer is matched to the precision typed, as the right one is; what matches
  // none of them but is the right answer, roughly, is rounding, never a wrong component.
  if (agreement.kind === "coarse") {
    const { decimals, typed: typedDecimals, cutOff } = agreement;
    return result({ kind: "coarse", decimals, typed: typedDecimals, cutOff });
  }
  const component = firstWrong(typed, expected) ?? 0;
  return result({
    kind: "component",
    component,
    terms: terms.filter((t) => t.component === component && Math.abs(t.value) >= NEGLIGIBLE),
  });
}

export interface ExerciseCheck {
  readonly pq: Check;
  readonly qp: Check;
  /** How many of the two answers are right. */
  readonly score: number;
  readonly max: 2;
}

/** Both answers at once: the swap is a mistake of the pair as much as of either answer. */
export function checkExercise(
  q1: Quat,
  q2: Quat,
  pqText: string,
  qpText: string,
  order: ComponentOrder = "wxyz",
): ExerciseCheck {
  const parsed = (text: string): TypedNumber[] | undefined => {
    try {
      return text.trim() === "" ? undefined : readQuatIn(text, order);
    } catch {
      return undefined;
    }
  };
  const pq = checkOne("pq", pqText, q1, q2, parsed(qpText), order);
  const qp = checkOne("qp", qpText, q1, q2, parsed(pqText), order);
  const score = [pq, qp].filter((c) => c.verdict.kind === "correct").length;
  return { pq, qp, score, max: 2 };
}

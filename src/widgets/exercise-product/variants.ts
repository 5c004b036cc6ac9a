/**
 * "Try another": new pairs of unit quaternions for Exercise 1, with exact components built
 * from 0, ±1/2, ±√2/2 and ±√3/2, drawn from a seed so that a variant in the URL
 * (`exercise-1-check.variant=17`) is the same pair on every machine. Variant 0 is the
 * lesson's own pair, from the widget's q1 and q2 attributes.
 */
import type { Exact, ExactQuat } from "../../math/exact";
import { E0, eMul, eNeg, eQuat, eqMul, eqToQuat, rational, sqrtOf } from "../../math/exact";
import type { Quat } from "../../math/quat";
import { quat } from "../../math/quat";
import { CEILING } from "../../math/answer";
import { close, expansion, sumTerms } from "./checker";
import { mulberry32 as random } from "../../math/random";

/** The largest seed "try another" draws and the URL accepts: four digits are easy to read out. */
export const MAX_VARIANT = 9999;

const HALF = rational(1, 2);
/** |component|, by its square in quarters: 0, 1/4, 2/4, 3/4 → 0, 1/2, √2/2, √3/2. */
const BY_QUARTERS: readonly Exact[] = [E0, HALF, eMul(sqrtOf(2), HALF), eMul(sqrtOf(3), HALF)];

/**
 * The squares of the four components, in quarters, summing to 4 (a unit quaternion) with
 * each from {0, 1, 2, 3}: every way, up to order.
 */
const PATTERNS: readonly (readonly number[])[] = [
  [1, 1, 1, 1],
  [2, 1, 1, 0],
  [2, 2, 0, 0],
  [3, 1, 0, 0],
];

function pick<T>(next: () => number, items: readonly T[]): T {
  return items[Math.floor(next() * items.length)] ?? (items[0] as T);
}

function shuffle<T>(next: () => number, items: readonly T[]): T[] {
  const out = [...items];
  for (let n = out.length - 1; n > 0; n--) {
    const m = Math.floor(next() * (n + 1));
    [out[n], out[m]] = [out[m] as T, out[n] as T];
  }
  return out;
}

function drawUnit(next: () => number): ExactQuat {
  const quarters = shuffle(next, pick(next, PATTERNS));
  const [w, x, y, z] = quarters.map((n) => {
    const magnitude = BY_QUARTERS[n] ?? E0;
    return next() < 0.5 ? eNeg(magnitude) : magnitude;
  }) as [Exact, Exact, Exact, Exact];
  return eQuat(w, x, y, z);
}

export interface Problem {
  readonly q1: Quat;
  readonly q2: Quat;
  /** The exact values, when known: always for a drawn variant. */
  readonly exact?: { readonly q1: ExactQuat; readonly q2: ExactQuat };
}

/**
 * Whether each common mistake gives an answer of its own, so that every hint can be told
 * apart: q1q2, q2q1, −q1q2, q1q2 without its cross product and q1q2 with one cross term's
 * sign flipped all differ, and the cross product has at least two non-zero terms (so a sign
 * error in one of them is not just the swap).
 */
export function distinctMistakes(q1: Quat, q2: Quat): boolean {
  const pq = expansion(q1, q2);
  const right = sumTerms(pq);
  const cross = pq.filter((t) => t.origin === "cross");
  const withoutCross = sumTerms(pq.filter((t) => t.origin !== "cross"));
  const candidates: Quat[] = [
    right,
    sumTerms(expansion(q2, q1)),
    quat(-right.w, -right.x, -right.y, -right.z),
    withoutCross,
  ];
  const apart = candidates.every((a, n) => candidates.every((b, m) => m <= n || !close(a, b)));
  const crossTerms = cross.filter((t) => Math.abs(t.value) >= CEILING);
  // A flipped cross term must not look like another mistake: e.g. when the cross product is
  // twice one term, flipping that term is the same as leaving the cross product out.
  const flipsApart = crossTerms.every((wrong) => {
    const flipped = sumTerms(pq.map((t) => (t === wrong ? { ...t, value: -t.value } : t)));
    return candidates.every((c) => !close(flipped, c));
  });
  return apart && flipsApart && crossTerms.length >= 2;
}

/** Draws of a pair are retried until its mistakes are distinct; this many always suffice in practice. */
const MAX_DRAWS = 200;

/** The pair of variant `seed` (1…MAX_VARIANT). The same seed gives the same pair, always. */
export function variant(seed: number): Problem {
  const next = random(seed * 2_654_435_761);
  let q1 = drawUnit(next);
  let q2 = drawUnit(next);
  for (let n = 0; n < MAX_DRAWS && !distinctMistakes(eqToQuat(q1), eqToQuat(q2)); n++) {
    q1 = drawUnit(next);
    q2 = drawUnit(next);
  }
  return { q1: eqToQuat(q1), q2: eqToQuat(q2), exact: { q1, q2 } };
}

/** A seed other than `current`, for the next "try another". */
export function nextSeed(current: number, next: () => number = Math.random): number {
  let seed = current;
  while (seed === current) seed = 1 + Math.floor(next() * MAX_VARIANT);
  return seed;
}

/** The exact products of a problem, when its factors are exact. */
export function exactProducts(p: Problem): { pq: ExactQuat; qp: ExactQuat } | undefined {
  if (!p.exact) return undefined;
  return { pq: eqMul(p.exact.q1, p.exact.q2), qp: eqMul(p.exact.q2, p.exact.q1) };
}

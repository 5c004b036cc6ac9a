import fc from "fast-check";
import { describe, expect, test } from "vitest";
import type { Exact, ExactQuat } from "../../src/math/exact";
import {
  E0,
  E1,
  eAdd,
  eDiv,
  eEquals,
  eIsZero,
  eMul,
  eNeg,
  eQuat,
  eqAdd,
  eqConj,
  eqEquals,
  eqInverse,
  eqMul,
  eqNeg,
  eqNormSq,
  eqToQuat,
  eqToTex,
  eqToText,
  eSub,
  eToNumber,
  eToTex,
  eToText,
  MAX_TERMS,
  rational,
  sqrtOf,
} from "../../src/math/exact";
import { mul } from "../../src/math/quat";
import { CHAIN, expectClose, RUNS } from "./support";

/**
 * The bound for exact against floating point: a random expression is a few dozen
 * roundings deep, each of relative size ε = 2.2e-16, on values of moderate size; compared
 * relative to the value's size (at least 1), since a product of sums can reach hundreds.
 */
const AGREES = 1e-12;

const half = rational(1, 2);
const r2 = sqrtOf(2);
const r3 = sqrtOf(3);
const r2half = eMul(r2, half);
const r3half = eMul(r3, half);

/** A random expression, as the exact value and the same steps in doubles. */
interface Pair {
  readonly exact: Exact;
  readonly float: number;
}

const leaf: fc.Arbitrary<Pair> = fc.oneof(
  fc
    .tuple(fc.integer({ min: -12, max: 12 }), fc.integer({ min: 1, max: 12 }))
    .map(([n, d]) => ({ exact: rational(n, d), float: n / d })),
  // Roots of 2^a·3^b·5^c over small denominators: at most 8 radicands (the subsets of {2, 3, 5})
  // however deep the expression, as on the slides; the term bound has its own test.
  fc
    .tuple(
      fc.integer({ min: 0, max: 2 }),
      fc.integer({ min: 0, max: 2 }),
      fc.integer({ min: 0, max: 1 }),
      fc.integer({ min: 1, max: 6 }),
    )
    .map(([a, b, c, d]) => {
      const n = 2 ** a * 3 ** b * 5 ** c;
      return { exact: sqrtOf(rational(n, d)), float: Math.sqrt(n / d) };
    }),
);

const expression: fc.Arbitrary<Pair> = fc.letrec<{ e: Pair }>((tie) => ({
  e: fc.oneof(
    { depthSize: "small", withCrossShrink: true },
    leaf,
    fc
      .tuple(tie("e"), tie("e"))
      .map(([a, b]) => ({ exact: eAdd(a.exact, b.exact), float: a.float + b.float })),
    fc
      .tuple(tie("e"), tie("e"))
      .map(([a, b]) => ({ exact: eSub(a.exact, b.exact), float: a.float - b.float })),
    fc
      .tuple(tie("e"), tie("e"))
      .map(([a, b]) => ({ exact: eMul(a.exact, b.exact), float: a.float * b.float })),
    // Dividing by a leaf: a single term, which eDiv always can (when it is not zero).
    fc
      .tuple(tie("e"), leaf)
      .filter(([, b]) => !eIsZero(b.exact))
      .map(([a, b]) => ({ exact: eDiv(a.exact, b.exact)!, float: a.float / b.float })),
  ),
})).e;

const exact: fc.Arbitrary<Exact> = expression.map((p) => p.exact);

const exactQuat: fc.Arbitrary<ExactQuat> = fc
  .tuple(exact, exact, exact, exact)
  .map(([w, x, y, z]) => eQuat(w, x, y, z));

function agrees(a: number, b: number): boolean {
  return Math.abs(a - b) <= AGREES * Math.max(1, Math.abs(b));
}

describe("exact numbers", () => {
  test("agree with floating point to 1e-12 on random expressions", () => {
    fc.assert(
      fc.property(expression, ({ exact: e, float }) => {
        expect(agrees(eToNumber(e), float), `${eToText(e)} = ${eToNumber(e)}, doubles say ${float}`).toBe(
          true,
        );
      }),
      { numRuns: RUNS },
    );
  });

  test("form a commutative ring: associativity, commutativity, distributivity, 0 and 1", () => {
    fc.assert(
      fc.property(exact, exact, exact, (a, b, c) => {
        expect(eEquals(eAdd(eAdd(a, b), c), eAdd(a, eAdd(b, c)))).toBe(true);
        expect(eEquals(eMul(eMul(a, b), c), eMul(a, eMul(b, c)))).toBe(true);
        expect(eEquals(eAdd(a, b), eAdd(b, a))).toBe(true);
        expect(eEquals(eMul(a, b), eMul(b, a))).toBe(true);
        expect(eEquals(eMul(a, eAdd(b, c)), eAdd(eMul(a, b), eMul(a, c)))).toBe(true);
        expect(eEquals(eAdd(a, E0), a)).toBe(true);
        expect(eEquals(eMul(a, E1), a)).toBe(true);
        expect(eIsZero(eAdd(a, eNeg(a)))).toBe(true);
      }),
      { numRuns: RUNS / 4 },
    );
  });

  test("dividing by a single term undoes multiplying by it", () => {
    fc.assert(
      fc.property(exact, leaf, (a, { exact: b }) => {
        fc.pre(!eIsZero(b));
        expect(eEquals(eMul(eDiv(a, b)!, b), a)).toBe(true);
      }),
      { numRuns: RUNS / 4 },
    );
  });

  test("√2/2 · √2/2 is exactly 1/2", () => {
    expect(eEquals(eMul(r2half, r2half), half)).toBe(true);
    expect(eToText(eMul(r2half, r2half))).toBe("1/2");
  });

  test("√8 = 2√2, √12 = 2√3, √(1/2) = √2/2, √(9/4) = 3/2, √0 = 0", () => {
    expect(eEquals(sqrtOf(8), eMul(rational(2), r2))).toBe(true);
    expect(eToText(sqrtOf(12))).toBe("2√3");
    expect(eEquals(sqrtOf(rational(1, 2)), r2half)).toBe(true);
    expect(eEquals(sqrtOf(rational(9, 4)), rational(3, 2))).toBe(true);
    expect(eIsZero(sqrtOf(0))).toBe(true);
  });

  test("√2·√3 = √6 and √6·√3 = 3√2: products of roots stay square-free", () => {
    expect(eToText(eMul(r2, r3))).toBe("√6");
    expect(eToText(eMul(sqrtOf(6), r3))).toBe("3√2");
  });

  test("square roots of large radicands are reduced: √(2·10007²) = 10007√2", () => {
    expect(eToText(sqrtOf(2n * 10007n * 10007n))).toBe("10007√2");
    // 1000003 is prime and above the trial-division bound: recognised by its integer root.
    expect(eToText(sqrtOf(3n * 1000003n * 1000003n))).toBe("1000003√3");
  });

  test("refuses a negative radicand, an irrational one, and division by zero, with RangeError", () => {
    expect(() => sqrtOf(-1)).toThrow(RangeError);
    expect(() => sqrtOf(r2)).toThrow(RangeError);
    expect(() => eDiv(E1, E0)).toThrow(RangeError);
    expect(() => rational(1, 0)).toThrow(RangeError);
    expect(() => rational(0.5)).toThrow(RangeError);
  });

  test("eDiv returns undefined for a divisor of two or more terms", () => {
    expect(eDiv(E1, eAdd(E1, r2))).toBeUndefined();
  });

  test(`a value with more than ${MAX_TERMS} terms is refused rather than grown without bound`, () => {
    const primes = [2, 3, 5, 7, 11, 13];
    const product = primes.reduce<Exact>((acc, p) => eMul(acc, eAdd(E1, sqrtOf(p))), E1);
    expect(product.terms.length).toBe(2 ** primes.length);
    expect(() => eMul(product, eAdd(E1, sqrtOf(17)))).toThrow(RangeError);
  });

  test("formats as text and TeX, the minus sign as U+2212 in text", () => {
    expect(eToText(r2half)).toBe("√2/2");
    expect(eToTex(r2half)).toBe("\\tfrac{\\sqrt{2}}{2}");
    expect(eToText(eNeg(half))).toBe("\u22121/2");
    expect(eToTex(eNeg(half))).toBe("-\\tfrac{1}{2}");
    expect(eToText(eAdd(half, r3half))).toBe("1/2 + √3/2");
    expect(eToTex(eSub(half, r3half))).toBe("\\tfrac{1}{2} - \\tfrac{\\sqrt{3}}{2}");
    expect(eToText(eMul(rational(3, 4), r2))).toBe("3√2/4");
    expect(eToTex(eMul(rational(3, 4), r2))).toBe("\\tfrac{3\\sqrt{2}}{4}");
    expect(eToText(E0)).toBe("0");
    expect(eToText(rational(-7))).toBe("\u22127");
  });

  test("two equal values have one representation, however they were built", () => {
    // (1 + √2)² = 3 + 2√2
    const a = eMul(eAdd(E1, r2), eAdd(E1, r2));
    const b = eAdd(rational(3), eMul(rational(2), r2));
    expect(eEquals(a, b)).toBe(true);
    expect(a).toEqual(b);
  });
});

describe("exact quaternions", () => {
  const q1 = eQuat(r2half, E0, E0, r2half);
  const q2 = eQuat(r2half, E0, r2half, E0);
  const nh = eNeg(half);

  test("Exercise 1: q1q2 = (1/2, −1/2, 1/2, 1/2) and q2q1 = (1/2, 1/2, 1/2, 1/2), exactly", () => {
    expect(eqEquals(eqMul(q1, q2), eQuat(half, nh, half, half))).toBe(true);
    expect(eqEquals(eqMul(q2, q1), eQuat(half, half, half, half))).toBe(true);
    expect(eqToText(eqMul(q1, q2))).toBe("1/2 \u2212 (1/2)i + (1/2)j + (1/2)k");
    expect(eqToTex(eqMul(q1, q2))).toBe(
      "\\tfrac{1}{2} - \\tfrac{1}{2} i + \\tfrac{1}{2} j + \\tfrac{1}{2} k",
    );
  });

  test("the Hamilton product agrees with ./quat's mul to 1e-12", () => {
    fc.assert(
      fc.property(exactQuat, exactQuat, (p, q) => {
        const scale = Math.max(1, ...Object.values(eqToQuat(p)).map(Math.abs)) ** 2;
        expectClose(eqToQuat(eqMul(p, q)), mul(eqToQuat(p), eqToQuat(q)), CHAIN * scale * 16);
      }),
      { numRuns: RUNS / 4 },
    );
  });

  test("(pq)* = q*p*, exactly", () => {
    fc.assert(
      fc.property(exactQuat, exactQuat, (p, q) => {
        expect(eqEquals(eqConj(eqMul(p, q)), eqMul(eqConj(q), eqConj(p)))).toBe(true);
      }),
      { numRuns: RUNS / 4 },
    );
  });

  test("the product is associative and distributes over the sum, exactly", () => {
    fc.assert(
      fc.property(exactQuat, exactQuat, exactQuat, (p, q, r) => {
        expect(eqEquals(eqMul(eqMul(p, q), r), eqMul(p, eqMul(q, r)))).toBe(true);
        expect(eqEquals(eqMul(p, eqAdd(q, r)), eqAdd(eqMul(p, q), eqMul(p, r)))).toBe(true);
      }),
      { numRuns: RUNS / 10 },
    );
  });

  test("|pq|² = |p|²|q|², exactly", () => {
    fc.assert(
      fc.property(exactQuat, exactQuat, (p, q) => {
        expect(eEquals(eqNormSq(eqMul(p, q)), eMul(eqNormSq(p), eqNormSq(q)))).toBe(true);
      }),
      { numRuns: RUNS / 10 },
    );
  });

  test("q q⁻¹ = 1 whenever |q|² is rational, as for the lesson's q = (1, 2, 0, −2): q⁻¹ = (1, −2, 0, 2)/9", () => {
    const q = eQuat(E1, rational(2), E0, rational(-2));
    const inv = eqInverse(q)!;
    expect(eqEquals(inv, eQuat(rational(1, 9), rational(-2, 9), E0, rational(2, 9)))).toBe(true);
    expect(eqEquals(eqMul(q, inv), eQuat(E1, E0, E0, E0))).toBe(true);
    fc.assert(
      fc.property(exactQuat, (p) => {
        fc.pre(eqNormSq(p).terms.length === 1);
        const pInv = eqInverse(p)!;
        expect(eqEquals(eqMul(p, pInv), eQuat(E1, E0, E0, E0))).toBe(true);
      }),
      { numRuns: RUNS / 10 },
    );
  });

  test("q⁻¹ is undefined when |q|² is irrational, and 0 has none", () => {
    expect(eqInverse(eQuat(eAdd(E1, r2), E1, E0, E0))).toBeUndefined();
    expect(() => eqInverse(eQuat(E0, E0, E0, E0))).toThrow(RangeError);
  });

  test("−q and q* differ: −q flips every component, q* only the vector part", () => {
    expect(eqToText(eqNeg(q1))).toBe("\u2212√2/2 \u2212 (√2/2)k");
    expect(eqToText(eqConj(q1))).toBe("√2/2 \u2212 (√2/2)k");
  });

  test("formats leave out zero terms and a coefficient 1, and bracket sums", () => {
    expect(eqToText(eQuat(E0, E0, E0, E0))).toBe("0");
    expect(eqToText(eQuat(E0, E1, E0, rational(-1)))).toBe("i \u2212 k");
    expect(eqToTex(eQuat(E0, E1, E0, rational(-1)))).toBe("i - k");
    expect(eqToText(eQuat(half, eSub(E1, r2), E0, E0))).toBe("1/2 + (1 \u2212 √2)i");
    expect(eqToTex(eQuat(half, eSub(E1, r2), E0, E0))).toBe("\\tfrac{1}{2} + \\left(1 - \\sqrt{2}\\right) i");
    expect(eqToText(eQuat(rational(2), rational(3), E0, E0))).toBe("2 + 3i");
  });

  test("to floating point: Exercise 1's q1 is (√½, 0, 0, √½) to the last bit", () => {
    expect(eqToQuat(q1)).toEqual({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
  });

  test("values are immutable", () => {
    expect(Object.isFrozen(q1)).toBe(true);
    expect(Object.isFrozen(r2half.terms)).toBe(true);
  });
});

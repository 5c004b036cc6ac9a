import fc from "fast-check";
import { describe, expect, test } from "vitest";
import type { ExactQuat } from "../../../src/math/exact";
import { E0, eMul, eQuat, eqEquals, eqMul, eqToQuat, rational, sqrtOf } from "../../../src/math/exact";
import type { Quat } from "../../../src/math/quat";
import { mul, quat } from "../../../src/math/quat";
import {
  DOUBLES,
  EXACT,
  components,
  exactComponents,
  expand,
  productSteps,
  unitProduct,
  UNITS,
} from "../../../src/widgets/quat-calculator/expand";
import { anyQuat, RUNS } from "../../math/support";

const half = rational(1, 2);
const r2half = eMul(sqrtOf(2), half);
/** Exercise 1's q1 and q2. */
const q1 = eQuat(r2half, E0, E0, r2half);
const q2 = eQuat(r2half, E0, r2half, E0);

/** Components built from 0, ±1/2, ±√2/2, ±√3/2, ±1 and 2: the slides' numbers and a few more. */
const SLIDE_NUMBERS = [E0, half, r2half, eMul(sqrtOf(3), half), rational(1), rational(2)].flatMap((v) => [
  v,
  eMul(v, rational(-1)),
]);
const slideQuat: fc.Arbitrary<ExactQuat> = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.constantFrom(...SLIDE_NUMBERS)))
  .map(([w, x, y, z]) => eQuat(w!, x!, y!, z!));

function collectedQuat(c: readonly [number, number, number, number]): Quat {
  return quat(...c);
}

describe("the step-by-step product", () => {
  test("Hamilton's rules: i² = j² = k² = −1, ij = k = −ji, jk = i = −kj, ki = j = −ik, 1 the identity", () => {
    expect(unitProduct("i", "i")).toEqual({ sign: -1, unit: "1" });
    expect(unitProduct("j", "j")).toEqual({ sign: -1, unit: "1" });
    expect(unitProduct("k", "k")).toEqual({ sign: -1, unit: "1" });
    expect(unitProduct("i", "j")).toEqual({ sign: 1, unit: "k" });
    expect(unitProduct("j", "i")).toEqual({ sign: -1, unit: "k" });
    expect(unitProduct("j", "k")).toEqual({ sign: 1, unit: "i" });
    expect(unitProduct("k", "j")).toEqual({ sign: -1, unit: "i" });
    expect(unitProduct("k", "i")).toEqual({ sign: 1, unit: "j" });
    expect(unitProduct("i", "k")).toEqual({ sign: -1, unit: "j" });
    for (const u of UNITS) {
      expect(unitProduct("1", u)).toEqual({ sign: 1, unit: u });
      expect(unitProduct(u, "1")).toEqual({ sign: 1, unit: u });
    }
  });

  test("has sixteen terms, one for each pair of components, each landing on one unit", () => {
    const e = expand(DOUBLES, [1, 2, 3, 4], [5, 6, 7, 8]);
    expect(e.terms).toHaveLength(16);
    expect(new Set(e.terms.map((t) => `${t.left}${t.right}`)).size).toBe(16);
    // Each unit collects exactly four of them, as in the four rows of the slides' formula.
    for (const u of UNITS) expect(e.terms.filter((t) => t.rule.unit === u)).toHaveLength(4);
  });

  test("collected, equals mul to the last bit on random quaternions (the same sums in the same order)", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const got = collectedQuat(expand(DOUBLES, components(p), components(q)).collected);
        const want = mul(p, q);
        for (const c of ["w", "x", "y", "z"] as const) expect(got[c] - want[c], c).toBe(0);
      }),
      { numRuns: RUNS },
    );
  });

  test("collected, equals eqMul exactly on quaternions built from the slides' numbers", () => {
    fc.assert(
      fc.property(slideQuat, slideQuat, (p, q) => {
        const [w, x, y, z] = expand(EXACT, exactComponents(p), exactComponents(q)).collected;
        expect(eqEquals(eQuat(w, x, y, z), eqMul(p, q))).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  test("Exercise 1's q1q2 has four non-zero terms, uses kj = −i, and collects to 1/2 − 1/2 i + 1/2 j + 1/2 k", () => {
    const e = expand(EXACT, exactComponents(q1), exactComponents(q2));
    const live = e.terms.filter((t) => t.product.terms.length > 0);
    expect(live.map((t) => `${t.left}${t.right}`)).toEqual(["11", "1j", "k1", "kj"]);
    const kj = live.find((t) => t.left === "k" && t.right === "j")!;
    expect(kj.rule).toEqual({ sign: -1, unit: "i" });
    const tex = productSteps(eqToQuat(q1), eqToQuat(q2), { p: q1, q: q2 });
    expect(tex).toContain("kj = -i");
    expect(tex).toContain("\\tfrac{\\sqrt{2}}{2} \\cdot \\tfrac{\\sqrt{2}}{2}\\,kj");
    expect(tex).toContain("(the other 12 of the 16 terms are 0)");
    expect(
      tex.endsWith("&= \\tfrac{1}{2} - \\tfrac{1}{2} i + \\tfrac{1}{2} j + \\tfrac{1}{2} k\\end{aligned}"),
    ).toBe(true);
    // Exact: no 0.5000000000000001 anywhere in the steps.
    expect(tex).not.toMatch(/\d\.\d/u);
  });

  test("each rule is noted on the line where it is applied: kj = −i beside the −½i, not on the line before", () => {
    const tex = productSteps(eqToQuat(q1), eqToQuat(q2), { p: q1, q: q2 });
    const lines = tex.replace(/^\\begin\{aligned\}|\\end\{aligned\}$/gu, "").split(" \\\\ ");
    const noted = lines.filter((l) => l.includes("\\text{by }"));
    expect(noted).toHaveLength(1);
    // The k row of p after the rules: √2/2·√2/2 k and −(√2/2·√2/2) i.
    expect(noted[0]).toMatch(/- \\tfrac\{1\}\{2\}\\,i\\qquad \\text\{by \} kj = -i$/u);
  });

  test("i·i is written i^2 before the rule and −1 after it, with the terms collected by unit", () => {
    const i = eQuat(E0, rational(1), E0, E0);
    const p = eQuat(rational(1), rational(1), E0, E0);
    const tex = productSteps(eqToQuat(p), eqToQuat(i), { p, q: i });
    expect(tex).toContain("\\,i^2");
    expect(tex).toContain("i^2 = -1");
    expect(tex.endsWith("&= -1 + i\\end{aligned}")).toBe(true);
  });

  test("terms landing on the same unit are collected in brackets before the result", () => {
    // (1 + i)(1 + i) = 1 + 2i + i² = 2i: two terms on i, two on 1 that cancel.
    const p = eQuat(rational(1), rational(1), E0, E0);
    const tex = productSteps(eqToQuat(p), eqToQuat(p), { p, q: p });
    expect(tex).toContain("\\left(1 - 1\\right)");
    expect(tex).toContain("\\left(1 + 1\\right)\\,i");
    expect(tex.endsWith("&= 2 i\\end{aligned}")).toBe(true);
  });

  test("a zero operand says every term has a factor 0", () => {
    const zero = eQuat(E0, E0, E0, E0);
    expect(productSteps(quat(0, 0, 0, 0), eqToQuat(q1), { p: zero, q: q1 })).toContain(
      "each of the sixteen terms has a factor 0",
    );
  });

  test("without exact operands the steps are in doubles, rounded to 4 decimals", () => {
    const p = quat(Math.cos(Math.PI / 6), Math.sin(Math.PI / 6), 0, 0);
    const tex = productSteps(p, quat(0, 0, 1, 0));
    expect(tex).toContain("0.5");
    expect(tex).toContain("ij = k");
    expect(tex.endsWith("&= \\tfrac{\\sqrt{3}}{2} j + 0.5 k\\end{aligned}")).toBe(true);
  });
});

/**
 * Exercise 1's checker, hints and variants: every correct form is accepted, each common
 * mistake gets its own hint, the worked solution is `mul`, and every variant is a pair of
 * unit quaternions with exact components from 0, ±1/2, ±√2/2, ±√3/2.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { eToNumber, eqToQuat } from "../../../src/math/exact";
import { mul, norm, quat } from "../../../src/math/quat";
import type { Quat } from "../../../src/math/quat";
import { CEILING, FLOOR } from "../../../src/math/answer";
import { checkExercise, checkOne, expansion, sumTerms } from "../../../src/widgets/exercise-product/checker";
import { feedback } from "../../../src/widgets/exercise-product/feedback";
import { solve, withExact } from "../../../src/widgets/exercise-product/solution";
import {
  MAX_VARIANT,
  distinctMistakes,
  nextSeed,
  variant,
} from "../../../src/widgets/exercise-product/variants";
import { mulberry32 as random } from "../../../src/math/random";

/** Products of doubles built from √2/2 and √3/2 agree with the exact values to rounding: a few ulps. */
const ROUNDING = 1e-12;

const s = Math.SQRT1_2;
const Q1 = quat(s, 0, 0, s);
const Q2 = quat(s, 0, s, 0);
const LESSON = withExact({ q1: Q1, q2: Q2 });

function near(a: Quat, b: Quat, tolerance = ROUNDING): boolean {
  return [a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z].every((d) => Math.abs(d) < tolerance);
}

describe("Exercise 1's own pair", () => {
  it("q1q2 = (1/2, −1/2, 1/2, 1/2) and q2q1 = (1/2, 1/2, 1/2, 1/2), as the lesson's solution says", () => {
    expect(near(mul(Q1, Q2), quat(0.5, -0.5, 0.5, 0.5))).toBe(true);
    expect(near(mul(Q2, Q1), quat(0.5, 0.5, 0.5, 0.5))).toBe(true);
  });

  const rightPq = [
    "(1/2, -1/2, 1/2, 1/2)",
    "1/2, −1/2, 1/2, 1/2",
    "0.5 -0.5 0.5 0.5",
    "0.5 - 0.5i + 0.5j + 0.5k",
    "1/2 − (1/2)i + (1/2)j + (1/2)k",
    "(√2/2)^2 - (√2/2)^2 i + (sqrt(2)/2)*(sqrt(2)/2) j + √2/2·√2/2 k",
    "(1 - i + j + k)/2",
    "0.50000 - 0.5i + .5j + 0.5k",
  ];
  for (const text of rightPq) {
    it(`accepts q1q2 written as ${text}`, () => {
      expect(checkOne("pq", text, Q1, Q2).verdict.kind).toBe("correct");
    });
  }

  for (const text of ["(1/2, 1/2, 1/2, 1/2)", "0.5 + 0.5i + 0.5j + 0.5k", "(1 + i + j + k)/2"]) {
    it(`accepts q2q1 written as ${text}`, () => {
      expect(checkOne("qp", text, Q1, Q2).verdict.kind).toBe("correct");
    });
  }

  it("accepts decimals to four places of √2/2 and √3/2, rounded or cut off, but not a value 0.001 off", () => {
    const p = quat(Math.sqrt(3) / 2, 0.5, 0, 0);
    const q = quat(1, 0, 0, 0);
    // pq = p: the answer is p itself.
    expect(checkOne("pq", "0.8660, 0.5, 0, 0", p, q).verdict.kind).toBe("correct");
    expect(checkOne("pq", "0.8661, 0.5, 0, 0", p, q).verdict.kind).toBe("correct");
    expect(checkOne("pq", "0.866, 0.5, 0, 0", p, q).verdict.kind).toBe("correct");
    expect(checkOne("pq", "0.867, 0.5, 0, 0", p, q).verdict.kind).not.toBe("correct");
    // No answer is held to more than four decimals: FLOOR lets them be cut off too.
    expect(FLOOR).toBeLessThanOrEqual(1e-4);
  });

  it("both products swapped are each called the swap", () => {
    const r = checkExercise(Q1, Q2, "(1/2, 1/2, 1/2, 1/2)", "(1/2, -1/2, 1/2, 1/2)");
    expect(r.pq.verdict.kind).toBe("swapped");
    expect(r.qp.verdict.kind).toBe("swapped");
    expect(r.score).toBe(0);
    expect(feedback(r.pq.verdict, "pq", LESSON)).toMatch(
      /This is q2q1, not q1q2: the factors are in the wrong order/u,
    );
  });

  it("q2q1 typed for both: the first is the sign of the cross term kj, not a swap", () => {
    const r = checkExercise(Q1, Q2, "(1/2, 1/2, 1/2, 1/2)", "(1/2, 1/2, 1/2, 1/2)");
    expect(r.qp.verdict.kind).toBe("correct");
    const v = r.pq.verdict;
    expect(v.kind).toBe("term");
    if (v.kind !== "term") return;
    expect(v).toMatchObject({ error: "sign", component: 1 });
    expect(v.term).toMatchObject({ left: "k", right: "j", origin: "cross", sign: -1 });
    expect(feedback(v, "pq", LESSON)).toBe(
      "The i component (x) is wrong: the term z₁y₂ from the cross product v1 × v2 has the wrong sign. It carries kj = −i (against the cycle i → j → k → i), so it adds −1/2.",
    );
    expect(r.score).toBe(1);
  });

  it("−(q1q2) gets the negation hint", () => {
    const v = checkOne("pq", "-1/2 + 1/2i - 1/2j - 1/2k", Q1, Q2).verdict;
    expect(v.kind).toBe("negated");
    expect(feedback(v, "pq", LESSON)).toMatch(/^Every component has the wrong sign: this is −\(q1q2\)/u);
  });

  it("forgetting the cross product, (1/2, 0, 1/2, 1/2), is named (the lesson's notes warn of it)", () => {
    const v = checkOne("pq", "(1/2, 0, 1/2, 1/2)", Q1, Q2).verdict;
    expect(v).toEqual({ kind: "no-cross", component: 1 });
    expect(feedback(v, "pq", LESSON)).toMatch(/the cross product v1 × v2 is missing/u);
  });

  it("another wrong answer points at its first wrong component and that component's terms", () => {
    const v = checkOne("pq", "(1/2, -1/2, 0.3, 1/2)", Q1, Q2).verdict;
    expect(v.kind).toBe("component");
    if (v.kind !== "component") return;
    expect(v.component).toBe(2);
    // The j component of q1q2 is w1y2 (1·j) here; every other term is 0.
    expect(v.terms.map((t) => `${t.left}${t.right}`)).toEqual(["1j"]);
    expect(feedback(v, "pq", LESSON)).toBe(
      "The j component (y) is wrong: its only non-zero term is w₁y₂ = √2/2 · √2/2 = 1/2, with the unit product 1·j = j (1 is the identity): check it.",
    );
  });

  it("a wrong real part says the term's value apart from the unit rule: w₁w₂ is 1/2, not 1", () => {
    const v = checkOne("pq", "(0.3, -1/2, 1/2, 1/2)", Q1, Q2).verdict;
    expect(v.kind).toBe("component");
    if (v.kind !== "component") return;
    expect(v.component).toBe(0);
    // w1w2 = 1/2 and z1z2 = 0 (q2 has no k part), so w1w2 is the only non-zero term.
    expect(feedback(v, "pq", LESSON)).toBe(
      "The real part (w) is wrong: its only non-zero term is w₁w₂ = √2/2 · √2/2 = 1/2, with the unit product 1·1 = 1: check it.",
    );
  });

  it("several non-zero terms are each worked out, a negative unit product with what the term adds", () => {
    const both = withExact({ q1: quat(0.5, 0.5, 0.5, 0.5), q2: quat(0.5, 0.5, 0.5, 0.5) });
    const v = checkOne("pq", "(0.3, 1/2, 1/2, 1/2)", both.q1, both.q2).verdict;
    expect(v.kind).toBe("component");
    if (v.kind !== "component") return;
    const text = feedback(v, "pq", both);
    expect(text).toMatch(
      /^The real part \(w\) is wrong: its non-zero terms are w₁w₂ = 1\/2 · 1\/2 = 1\/4, with the unit product 1·1 = 1; /u,
    );
    expect(text).toMatch(/x₁x₂ = 1\/2 · 1\/2 = 1\/4, with the unit product i² = −1, so it adds −1\/4; /u);
    expect(text).toMatch(/: check each of them\.$/u);
  });

  it("feedback on q2q1 names q2q1's own parts: the cross product v2 × v1, not v1 × v2", () => {
    // q1q2 typed for q2q1: the cross term z₂y₁… of q2q1 has the other sign.
    const r = checkExercise(Q1, Q2, "(1/2, -1/2, 1/2, 1/2)", "(1/2, -1/2, 1/2, 1/2)");
    const v = r.qp.verdict;
    expect(v.kind).toBe("term");
    if (v.kind !== "term") return;
    expect(v.term.origin).toBe("cross");
    const text = feedback(v, "qp", LESSON);
    expect(text).toMatch(/from the cross product v2 × v1 has the wrong sign/u);
    expect(text).not.toMatch(/v1 × v2/u);
  });

  it("bad input is a syntax verdict with the place of the error, and nothing is scored", () => {
    const text = "1/2 - 1/2i + 1/2q + 1/2k";
    const r = checkExercise(Q1, Q2, text, "");
    const v = r.pq.verdict;
    expect(v.kind).toBe("syntax");
    if (v.kind !== "syntax") return;
    expect(text.slice(v.start, v.end)).toBe("q");
    expect(v.message).toMatch(/at character 17/u);
    expect(r.qp.verdict.kind).toBe("empty");
    expect(r.score).toBe(0);
  });
});

describe("a sign error in one cross-product term of a variant", () => {
  it("is told apart from the swap, and names the term, in every variant", () => {
    for (let seed = 1; seed <= 200; seed++) {
      const p = variant(seed);
      const terms = expansion(p.q1, p.q2);
      const cross = terms.filter((t) => t.origin === "cross" && Math.abs(t.value) > CEILING);
      for (const wrong of cross) {
        const flipped = sumTerms(terms.map((t) => (t === wrong ? { ...t, value: -t.value } : t)));
        const text = [flipped.w, flipped.x, flipped.y, flipped.z].map((c) => c.toFixed(6)).join(", ");
        const v = checkOne("pq", text, p.q1, p.q2).verdict;
        expect(v.kind, `variant ${seed}, ${text}`).toBe("term");
        if (v.kind !== "term") continue;
        expect(v.error).toBe("sign");
        expect(v.term.origin).toBe("cross");
        expect(v.component).toBe(wrong.component);
        // Two cross terms of equal value in the same component cannot be told apart; either is right to name.
        expect(Math.abs(v.term.value - wrong.value)).toBeLessThan(ROUNDING);
      }
    }
  });
});

describe("the sixteen-term expansion and the worked solution", () => {
  const unitQuat = fc
    .tuple(
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
    )
    .map(([w, x, y, z]) => quat(w, x, y, z));

  it("the terms sum to mul(p, q) for any p and q", () => {
    fc.assert(fc.property(unitQuat, unitQuat, (p, q) => near(sumTerms(expansion(p, q)), mul(p, q))));
  });

  it("the worked solution's products equal mul, in floating point for any pair", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (q1, q2) => {
        const sol = solve({ q1, q2 });
        return near(sol.pq, mul(q1, q2)) && near(sol.qp, mul(q2, q1));
      }),
    );
  });

  it("the worked solution's products equal mul, exactly computed, for the lesson's pair and 300 variants", () => {
    for (const p of [LESSON, ...Array.from({ length: 300 }, (_, n) => variant(n + 1))]) {
      const sol = solve(p);
      expect(near(sol.pq, mul(p.q1, p.q2))).toBe(true);
      expect(near(sol.qp, mul(p.q2, p.q1))).toBe(true);
    }
  });

  it("the lesson's worked solution is written exactly: 1/2, not 0.5000000000000001", () => {
    const sol = solve(LESSON);
    expect(sol.shownPq.text).toBe("(1/2, −1/2, 1/2, 1/2)");
    expect(sol.shownQp.text).toBe("(1/2, 1/2, 1/2, 1/2)");
    expect(sol.steps.map((st) => st.title)).toEqual([
      "Scalar–vector form",
      "The scalar part (the same in both products)",
      "The vector part without the cross product (the same in both)",
      "The cross product (where the two products differ)",
      "Worked solution",
    ]);
    expect(sol.steps[3]?.text).toBe("v1 × v2 = (−1/2, 0, 0), and v2 × v1 = −(v1 × v2) = (1/2, 0, 0).");
    expect(sol.steps[4]?.tex).toContain("\\tfrac{1}{2}");
  });
});

describe("variants (try another)", () => {
  const allowed = [0, 0.5, Math.SQRT1_2, Math.sqrt(3) / 2];

  it("every seed gives a pair of unit quaternions with components from 0, ±1/2, ±√2/2, ±√3/2", () => {
    for (let seed = 1; seed <= MAX_VARIANT; seed += 7) {
      const { q1, q2, exact } = variant(seed);
      for (const q of [q1, q2]) {
        expect(Math.abs(norm(q) - 1)).toBeLessThan(ROUNDING);
        for (const c of [q.w, q.x, q.y, q.z]) {
          expect(
            allowed.some((a) => Math.abs(Math.abs(c) - a) < ROUNDING),
            `variant ${seed}: ${c}`,
          ).toBe(true);
        }
      }
      expect(exact).toBeDefined();
      if (!exact) continue;
      // The exact values are the doubles' own, and each component has one term at most.
      expect(near(eqToQuat(exact.q1), q1)).toBe(true);
      for (const c of [exact.q1.w, exact.q1.x, exact.q2.y, exact.q2.z]) {
        expect(c.terms.length).toBeLessThanOrEqual(1);
        expect(Math.abs(eToNumber(c))).toBeLessThanOrEqual(1);
      }
    }
  });

  it("the same seed gives the same pair, and the pair's mistakes are all distinct", () => {
    for (const seed of [1, 2, 17, 4242, MAX_VARIANT]) {
      expect(variant(seed)).toEqual(variant(seed));
      const { q1, q2 } = variant(seed);
      expect(distinctMistakes(q1, q2)).toBe(true);
    }
    expect(variant(1)).not.toEqual(variant(2));
  });

  it("the next seed differs from the current one and is in range", () => {
    const next = random(7);
    for (let n = 0; n < 100; n++) {
      const seed = nextSeed(n % 3, next);
      expect(seed).not.toBe(n % 3);
      expect(seed).toBeGreaterThanOrEqual(1);
      expect(seed).toBeLessThanOrEqual(MAX_VARIANT);
    }
  });
});

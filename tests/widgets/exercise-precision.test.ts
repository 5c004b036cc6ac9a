/**
 * Every checked exercise under the one answer model (src/math/answer.ts): for every variant,
 * the right answer rounded to 3 and to 4 decimals is accepted, with decimal points or with
 * decimal commas, and each known mistake, rounded the same way, still gets its own verdict.
 * A right answer rounded to 2 decimals is "coarse", never a mistake.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { dot, mul, neg, normalize, quat } from "../../src/math/quat";
import type { Quat } from "../../src/math/quat";
import { checkExercise, checkOne, expansion, sumTerms } from "../../src/widgets/exercise-product/checker";
import { MAX_VARIANT as PRODUCT_VARIANTS, variant } from "../../src/widgets/exercise-product/variants";
import { candidates, check, rightAnswer, distinct } from "../../src/widgets/exercise-rotation/checker";
import type { Problem as RotationProblem } from "../../src/widgets/exercise-rotation/problems";
import {
  KINDS as ROTATION_KINDS,
  MAX_VARIANT as ROTATION_VARIANTS,
  variant as rotationVariant,
} from "../../src/widgets/exercise-rotation/problems";
import { checkGimbal, checkQuatAnswers } from "../../src/widgets/exercise-interp/checker";
import type { Problem as InterpProblem } from "../../src/widgets/exercise-interp/problems";
import {
  MAX_VARIANT as INTERP_VARIANTS,
  candidates as interpCandidates,
  gimbalAnswer,
  gimbalValues,
  problemFor,
  shortWayAnswer,
} from "../../src/widgets/exercise-interp/problems";

/** Variants per property: each check is a few µs. */
const RUNS = 400;
const DECIMALS = [3, 4] as const;

/** v rounded to d decimals as a student writes it: "0.612", "−0.354", "0" never "−0.000". */
function rounded(v: number, d: number, comma: boolean): string {
  const t = (Math.abs(v) < 0.5 * 10 ** -d ? 0 : v).toFixed(d);
  return comma ? t.replace(".", ",") : t;
}

/** A tuple typed to d decimals: "(0.612, 0.354, …)", or with decimal commas "(0,612; 0,354; …)". */
function tuple(c: readonly number[], d: number, comma = false): string {
  return `(${c.map((v) => rounded(v, d, comma)).join(comma ? "; " : ", ")})`;
}

const four = (q: Quat): number[] => [q.w, q.x, q.y, q.z];

describe("Exercise 1 (exercise-product)", () => {
  const seeds = fc.integer({ min: 1, max: PRODUCT_VARIANTS });

  test("the issue's pair: (0.612, 0.354, 0.612, 0.354) and its decimal-comma form are right", () => {
    const q1 = { w: Math.sqrt(3) / 2, x: 0.5, y: 0, z: 0 };
    const q2 = { w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 };
    const r = checkExercise(q1, q2, "(0.612, 0.354, 0.612, 0.354)", "(0,612; 0,354; 0,612; -0,354)");
    expect([r.pq.verdict.kind, r.qp.verdict.kind]).toEqual(["correct", "correct"]);
    expect(checkOne("pq", "(0.61, 0.35, 0.61, 0.35)", q1, q2).verdict).toMatchObject({
      kind: "coarse",
      decimals: 2,
    });
  });

  for (const d of DECIMALS) {
    for (const comma of [false, true]) {
      test(`every variant's products, rounded to ${d} decimals${comma ? " with decimal commas" : ""}, are right`, () => {
        fc.assert(
          fc.property(seeds, (seed) => {
            const { q1, q2 } = variant(seed);
            const r = checkExercise(
              q1,
              q2,
              tuple(four(mul(q1, q2)), d, comma),
              tuple(four(mul(q2, q1)), d, comma),
            );
            expect(r.score).toBe(2);
          }),
          { numRuns: RUNS },
        );
      });
    }

    test(`every variant's known mistakes, rounded to ${d} decimals, are each told apart`, () => {
      fc.assert(
        fc.property(seeds, (seed) => {
          const { q1, q2 } = variant(seed);
          const pq = mul(q1, q2);
          const typed = (q: Quat): string => tuple(four(q), d);
          expect(checkOne("pq", typed(mul(q2, q1)), q1, q2).verdict.kind).toBe("swapped");
          expect(checkOne("pq", typed(neg(pq)), q1, q2).verdict.kind).toBe("negated");
          const terms = expansion(q1, q2);
          const withoutCross = sumTerms(terms.filter((t) => t.origin !== "cross"));
          expect(checkOne("pq", typed(withoutCross), q1, q2).verdict.kind).toBe("no-cross");
          for (const wrong of terms.filter((t) => t.origin === "cross" && Math.abs(t.value) > 0.1)) {
            const flipped = sumTerms(terms.map((t) => (t === wrong ? { ...t, value: -t.value } : t)));
            const v = checkOne("pq", typed(flipped), q1, q2).verdict;
            expect(v).toMatchObject({ kind: "term", error: "sign", term: { component: wrong.component } });
          }
        }),
        { numRuns: RUNS },
      );
    });
  }

  test("a right answer rounded to 2 decimals is coarse, never a mistake", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const { q1, q2 } = variant(seed);
        const v = checkOne("pq", tuple(four(mul(q1, q2)), 2), q1, q2).verdict;
        expect(["correct", "coarse"]).toContain(v.kind);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("the rotation exercises (exercise-rotation)", () => {
  const seeds = fc.integer({ min: 1, max: ROTATION_VARIANTS });
  const kinds = fc.constantFrom(...ROTATION_KINDS);
  const draw = (kind: RotationProblem["kind"], seed: number): RotationProblem =>
    rotationVariant(kind, seed, distinct);

  /** The answer typed as the field asks: a + bi for a complex number, a tuple otherwise. */
  function typed(p: RotationProblem, a: readonly number[], d: number, comma = false): string {
    if (p.kind !== "complex-rotate") return tuple(a, d, comma);
    const [re, im] = a as [number, number];
    return `${rounded(re, d, comma)} + ${rounded(im, d, comma)}i`;
  }

  for (const d of DECIMALS) {
    test(`every variant's answer, rounded to ${d} decimals (points or commas), is right`, () => {
      fc.assert(
        fc.property(kinds, seeds, fc.boolean(), (kind, seed, comma) => {
          const p = draw(kind, seed);
          expect(check(p, typed(p, rightAnswer(p), d, comma)).score).toBe(1);
        }),
        { numRuns: RUNS },
      );
    });

    test(`every variant's known mistakes, rounded to ${d} decimals, are each told apart`, () => {
      fc.assert(
        fc.property(kinds, seeds, (kind, seed) => {
          const p = draw(kind, seed);
          for (const c of candidates(p)) {
            expect(check(p, typed(p, c.value, d)).verdict).toEqual({ kind: "mistake", mistake: c.mistake });
          }
        }),
        { numRuns: RUNS },
      );
    });
  }

  test("a right answer rounded to 2 decimals is coarse, never the axis or a length", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = draw(kind, seed);
        expect(["correct", "negated", "coarse"]).toContain(
          check(p, typed(p, rightAnswer(p), 2)).verdict.kind,
        );
      }),
      { numRuns: RUNS },
    );
  });
});

describe("the exercises of lessons 5 to 8 (exercise-interp)", () => {
  const seeds = fc.integer({ min: 1, max: INTERP_VARIANTS });
  const quatKinds = fc.constantFrom("shortest-arc", "short-way", "average" as const);
  type QuatProblem = Exclude<InterpProblem, { kind: "gimbal" }>;

  function rightTexts(p: QuatProblem, d: number, comma = false): { a1: string; a2?: string } {
    if (p.kind === "short-way") {
      const a = shortWayAnswer(p);
      return { a1: tuple(four(a.end), d, comma), a2: tuple(four(a.at), d, comma) };
    }
    return { a1: tuple(four(interpCandidates(p)[0]!.value), d, comma) };
  }

  for (const d of DECIMALS) {
    test(`every variant's answers, rounded to ${d} decimals (points or commas), are right`, () => {
      fc.assert(
        fc.property(quatKinds, seeds, fc.boolean(), (kind, seed, comma) => {
          const p = problemFor(kind, seed) as QuatProblem;
          const r = checkQuatAnswers(p, rightTexts(p, d, comma));
          expect(r.score).toBe(r.max);
        }),
        { numRuns: RUNS },
      );
    });

    test(`every variant's known mistakes, rounded to ${d} decimals, are each told apart`, () => {
      fc.assert(
        fc.property(quatKinds, seeds, (kind, seed) => {
          const p = problemFor(kind, seed) as QuatProblem;
          const [, ...mistakes] = interpCandidates(p, "at");
          for (const m of mistakes) {
            const texts =
              p.kind === "short-way"
                ? { a1: tuple(four(shortWayAnswer(p).end), d), a2: tuple(four(m.value), d) }
                : { a1: tuple(four(m.value), d) };
            const v = checkQuatAnswers(p, texts).fields[p.kind === "short-way" ? "a2" : "a1"];
            expect(v).toEqual({ kind: "mistake", id: m.id });
          }
        }),
        { numRuns: RUNS },
      );
    });

    test(`average: the mean by hand (signs aligned with q1, summed, normalized), to ${d} decimals, is right too`, () => {
      fc.assert(
        fc.property(seeds, (seed) => {
          const p = problemFor("average", seed) as Extract<InterpProblem, { kind: "average" }>;
          const q1 = p.qs[0];
          const sum = p.qs.reduce(
            (acc, q) => {
              const r = dot(q, q1) < 0 ? neg(q) : q;
              return quat(acc.w + r.w, acc.x + r.x, acc.y + r.y, acc.z + r.z);
            },
            quat(0, 0, 0, 0),
          );
          expect(checkQuatAnswers(p, { a1: tuple(four(normalize(sum)), d) }).score).toBe(1);
        }),
        { numRuns: RUNS },
      );
    });

    test(`gimbal: the angle typed to ${d} decimals is right, its mistakes told apart`, () => {
      fc.assert(
        fc.property(seeds, fc.boolean(), (seed, comma) => {
          const p = problemFor("gimbal", seed) as Extract<InterpProblem, { kind: "gimbal" }>;
          const a = gimbalAnswer(p);
          const base = { locked: a.locked ? "yes" : "no", combination: a.combination ?? "" } as const;
          const [right, ...wrong] = gimbalValues(p);
          expect(checkGimbal(p, { ...base, value: rounded(right!, d, comma) }).score).toBe(2);
          for (const w of wrong) {
            const v = checkGimbal(p, { ...base, value: rounded(w, d, comma) }).fields.deg;
            expect(v?.kind).toBe("mistake");
          }
        }),
        { numRuns: RUNS },
      );
    });
  }
});

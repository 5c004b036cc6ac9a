import fc from "fast-check";
import { CEILING } from "../../../src/math/answer";
import { describe, expect, test } from "vitest";
import { eToNumber } from "../../../src/math/exact";
import { eqToQuat } from "../../../src/math/exact";
import { parseComplex, parseQuat, parseVec3 } from "../../../src/math/parse";
import type { Candidate } from "../../../src/widgets/exercise-rotation/checker";
import {
  MAX_SCORE,
  MISTAKES,
  candidates,
  check,
  distinct,
  rightAnswer,
} from "../../../src/widgets/exercise-rotation/checker";
import type { Kind, Problem } from "../../../src/widgets/exercise-rotation/problems";
import {
  KINDS,
  LESSON_PROBLEMS,
  MAX_VARIANT,
  nextSeed,
  variant,
} from "../../../src/widgets/exercise-rotation/problems";
import {
  exactAxisAngle,
  exactComplexAnswer,
  exactComposite,
} from "../../../src/widgets/exercise-rotation/exact";
import { answerText, feedback, steps } from "../../../src/widgets/exercise-rotation/solution";
import { rotationOf } from "../../../src/widgets/exercise-rotation/checker";

/** Exact values and the math's doubles differ by rounding only: a few ulps of cos, sin and products. */
const ROUNDING = 1e-12;

const drawn = (kind: Kind, seed: number): Problem => variant(kind, seed, distinct);

/** A candidate's answer as a student would type it, to four decimals, in the kind's own syntax. */
function typed(p: Problem, value: readonly number[]): string {
  const d = value.map((v) => v.toFixed(4));
  switch (p.kind) {
    case "complex-rotate":
      return `${d[0]} + ${d[1]}i`.replace("+ -", "- ");
    case "axis-angle":
    case "compose":
    case "cross":
      return `(${d.join(", ")})`;
  }
}

const seeds = fc.integer({ min: 1, max: MAX_VARIANT });
const kinds = fc.constantFrom(...KINDS);

describe("the lessons' own problems", () => {
  test("lesson 1: 1 + 2i turned by 60° is (1/2 − √3) + (1 + √3/2)i", () => {
    const p = LESSON_PROBLEMS["complex-rotate"];
    const [re, im] = rightAnswer(p);
    expect(Math.abs((re ?? 0) - (0.5 - Math.sqrt(3)))).toBeLessThan(ROUNDING);
    expect(Math.abs((im ?? 0) - (1 + Math.sqrt(3) / 2))).toBeLessThan(ROUNDING);
    expect(answerText(p)).toBe("1/2 − √3 + (1 + √3/2)i");
  });

  test("lesson 3: 90° about (1, 1, 0) is (√2/2, 1/2, 1/2, 0)", () => {
    expect(answerText(LESSON_PROBLEMS["axis-angle"])).toBe("(√2/2, 1/2, 1/2, 0)");
  });

  test("lesson 4: 90° about z, then 90° about x, sends (1, 0, 0) to (0, 0, 1)", () => {
    const p = LESSON_PROBLEMS.compose;
    expect(answerText(p)).toBe("(0, 0, 1)");
    expect(check(p, "(0, 1, 0)").verdict).toEqual({ kind: "mistake", mistake: "order" });
    expect(check(p, "(1/2, 1/2, 1/2)").verdict).toEqual({ kind: "mistake", mistake: "no-inverse" });
    expect(check(p, "(0, 0, -1)").verdict).toEqual({ kind: "mistake", mistake: "angle-sign" });
    // q1 = 1 + k and q2 = 1 + i, without the √2/2: each has |q|² = 2, so the result is 4 times as long.
    expect(check(p, "(0, 0, 4)").verdict).toEqual({ kind: "scaled", factor: 4 });
  });

  test("lesson 2's review: (1, 2, 0) × (0, 1, 3) = (6, −3, 1); b × a, the y sign, the pairwise products each have their hint", () => {
    const p = LESSON_PROBLEMS.cross;
    expect(answerText(p)).toBe("(6, −3, 1)");
    expect(check(p, "(6, -3, 1)").verdict).toEqual({ kind: "correct" });
    expect(check(p, "(6; −3; 1)").verdict).toEqual({ kind: "correct" });
    expect(check(p, "(-6, 3, -1)").verdict).toEqual({ kind: "mistake", mistake: "reversed" });
    expect(check(p, "(6, 3, 1)").verdict).toEqual({ kind: "mistake", mistake: "middle-sign" });
    expect(check(p, "(0, 2, 0)").verdict).toEqual({ kind: "mistake", mistake: "componentwise" });
    // |a × b|² = |a|²|b|² − (a·b)² = 5·10 − 4 = 46: a wrong length is said so.
    const v = check(p, "(6, 3, 3)").verdict;
    expect(v.kind).toBe("length");
    if (v.kind === "length") expect(v.expected).toBeCloseTo(Math.sqrt(46), 12);
    const texts = steps(p).map((s) => s.text);
    expect(texts[1]).toContain("= 46");
    expect(texts[2]).toContain("= (6, −3, 1)");
  });

  test("every lesson problem tells all of its mistakes apart", () => {
    for (const kind of KINDS) expect(distinct(LESSON_PROBLEMS[kind])).toBe(true);
  });
});

describe("variants", () => {
  test("the same seed gives the same problem (a link is the same exercise everywhere)", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        expect(drawn(kind, seed)).toEqual(drawn(kind, seed));
      }),
    );
  });

  test("every seed of every kind tells all of its mistakes apart (all 4 × 9999 variants)", () => {
    for (const kind of KINDS) {
      for (let seed = 1; seed <= MAX_VARIANT; seed++) {
        const p = drawn(kind, seed);
        if (!distinct(p)) throw new Error(`${kind} variant ${seed} has mistakes that cannot be told apart`);
      }
    }
  });

  test("nextSeed never returns the current seed and stays in 1…9999", () => {
    fc.assert(
      fc.property(seeds, fc.double({ min: 0, max: 0.9999999, noNaN: true }), (seed, r) => {
        let calls = 0;
        const next = nextSeed(seed, () => (calls++ === 0 ? r : 0.5));
        expect(next).not.toBe(seed);
        expect(next).toBeGreaterThanOrEqual(1);
        expect(next).toBeLessThanOrEqual(MAX_VARIANT);
      }),
    );
  });
});

describe("the checker, over every kind and random variants", () => {
  test("the exact answer of the worked solution is the math's answer", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        const right = rightAnswer(p);
        let exact: number[];
        if (p.kind === "complex-rotate") {
          const { re, im } = exactComplexAnswer(p);
          exact = [eToNumber(re), eToNumber(im)];
        } else if (p.kind === "axis-angle") {
          const q = eqToQuat(exactAxisAngle(p));
          exact = [q.w, q.x, q.y, q.z];
        } else if (p.kind === "cross") {
          // Integer vectors: the math's cross product is exact.
          exact = [
            p.a.y * p.b.z - p.a.z * p.b.y,
            p.a.z * p.b.x - p.a.x * p.b.z,
            p.a.x * p.b.y - p.a.y * p.b.x,
          ];
        } else {
          const q = eqToQuat(exactComposite(p));
          const r = rotationOf(p);
          exact = [q.w - r.w, q.x - r.x, q.y - r.y, q.z - r.z].map((d) => d);
          for (const d of exact) expect(Math.abs(d)).toBeLessThan(ROUNDING);
          return;
        }
        exact.forEach((v, n) => {
          expect(Math.abs(v - (right[n] ?? 0))).toBeLessThan(ROUNDING);
        });
      }),
    );
  });

  test("the solution's answer text, typed back, is right and scores 1 of 1", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        const c = check(p, answerText(p));
        expect(c.verdict).toEqual({ kind: "correct" });
        expect(c.score).toBe(MAX_SCORE);
      }),
    );
  });

  test("the right answer to four decimals is right: the tolerance lets rounding pass", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        expect(check(p, typed(p, rightAnswer(p))).verdict.kind).toBe("correct");
      }),
    );
  });

  test("each recognised mistake gets its own verdict and its own hint, different from every other's", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        const list: Candidate[] = candidates(p);
        const hints = new Map<string, string>();
        for (const c of list) {
          const result = check(p, typed(p, c.value));
          expect(result.verdict).toEqual({ kind: "mistake", mistake: c.mistake });
          expect(result.score).toBe(0);
          hints.set(c.mistake, feedback(p, result.verdict));
        }
        // Every mistake the kind knows is among them (the unnormalized axis only when |r| ≠ 1).
        for (const m of MISTAKES[kind]) {
          if (m === "unnormalized" && p.kind === "axis-angle") {
            const r = Math.hypot(p.axis.x, p.axis.y, p.axis.z);
            if (r === 1) continue;
          }
          expect(hints.has(m)).toBe(true);
        }
        expect(new Set(hints.values()).size).toBe(hints.size);
      }),
    );
  });

  test("−q is the same rotation: right, with the note, scoring 1 of 1", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = drawn("axis-angle", seed);
        const c = check(
          p,
          typed(
            p,
            rightAnswer(p).map((v) => -v),
          ),
        );
        expect(c.verdict).toEqual({ kind: "negated" });
        expect(c.score).toBe(MAX_SCORE);
        expect(feedback(p, c.verdict)).toMatch(/same rotation/u);
      }),
    );
  });

  test("a mistake typed as −(its answer) is still that mistake for a quaternion (q and −q alike)", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = drawn("axis-angle", seed);
        for (const c of candidates(p)) {
          expect(
            check(
              p,
              typed(
                p,
                c.value.map((v) => -v),
              ),
            ).verdict,
          ).toEqual({ kind: "mistake", mistake: c.mistake });
        }
      }),
    );
  });

  test("a nudge of twice the tolerance in one component is wrong, never right", () => {
    fc.assert(
      fc.property(kinds, seeds, fc.nat(3), fc.boolean(), (kind, seed, at, up) => {
        const p = drawn(kind, seed);
        const right = [...rightAnswer(p)];
        const n = at % right.length;
        right[n] = (right[n] ?? 0) + (up ? 2 : -2) * CEILING;
        expect(check(p, typed(p, right)).score).toBe(0);
      }),
    );
  });

  test("unreadable text is a syntax verdict with a position inside the text, and scores nothing", () => {
    for (const kind of KINDS) {
      const p = LESSON_PROBLEMS[kind];
      const c = check(p, "1 + 2q");
      expect(c.verdict.kind).toBe("syntax");
      expect(c.score).toBe(0);
      if (c.verdict.kind === "syntax") {
        expect(c.verdict.start).toBe(5);
        expect(c.verdict.end).toBe(6);
      }
    }
    expect(check(LESSON_PROBLEMS["complex-rotate"], "1 + 2j").verdict.kind).toBe("syntax");
    expect(check(LESSON_PROBLEMS.compose, "(0, 0, 0, 1)").verdict.kind).toBe("syntax");
    expect(check(LESSON_PROBLEMS.compose, "  ").verdict.kind).toBe("empty");
  });

  test("the lengths: an answer of the wrong modulus or a non-unit q gets the length hint", () => {
    expect(check(LESSON_PROBLEMS["complex-rotate"], "5 + 5i").verdict.kind).toBe("length");
    expect(check(LESSON_PROBLEMS["axis-angle"], "(1, 1, 1, 1)").verdict.kind).toBe("length");
  });

  test("the hints end with a worked solution that contains the answer", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        const s = steps(p);
        expect(s.length).toBe(3);
        expect(s[s.length - 1]?.title).toBe("Worked solution");
        expect(s[s.length - 1]?.text).toContain(answerText(p).replace(/^\(|\)$/gu, ""));
      }),
    );
  });

  test("the answer texts parse with the math's own parsers", () => {
    fc.assert(
      fc.property(kinds, seeds, (kind, seed) => {
        const p = drawn(kind, seed);
        const text = answerText(p);
        expect(() =>
          kind === "complex-rotate"
            ? parseComplex(text)
            : kind === "axis-angle"
              ? parseQuat(text)
              : parseVec3(text),
        ).not.toThrow();
      }),
    );
  });
});

/**
 * The hints of the rotation exercises and of lessons 5–8 are typeset: each step's TeX form
 * is prose with $…$ math that KaTeX reads without error, for the lessons' problems and for
 * sampled variants, and says the same numbers as its plain-text form.
 */
import fc from "fast-check";
import katex from "katex";
import { describe, expect, test } from "vitest";
import { distinct } from "../../src/widgets/exercise-rotation/checker";
import {
  KINDS as ROTATION_KINDS,
  LESSON_PROBLEMS,
  variant,
} from "../../src/widgets/exercise-rotation/problems";
import { steps } from "../../src/widgets/exercise-rotation/solution";
import { hints } from "../../src/widgets/exercise-interp/feedback";
import { KINDS as INTERP_KINDS, problemFor } from "../../src/widgets/exercise-interp/problems";

/** Every $…$ of the prose, typeset strictly: a TeX error throws. */
function typesetAll(prose: string): number {
  const parts = prose.split("$");
  expect(parts.length % 2, `unbalanced $ in ${prose}`).toBe(1);
  let math = 0;
  parts.forEach((part, n) => {
    if (n % 2 === 0) return;
    katex.renderToString(part, { throwOnError: true, strict: "error" });
    math++;
  });
  return math;
}

/** The digits of the numbers in a text, in order: what both forms must agree on. */
function digits(text: string): string[] {
  return [...text.matchAll(/\d+(?:\.\d+)?/gu)].map((m) => m[0]);
}

/**
 * Hundreds of variants drawn and typeset take seconds on a loaded 2-core CI machine: past
 * the default 5 s limit, which would fail these for the machine's load, not for a hint.
 */
const HEAVY = 60_000;

describe("typeset hints", () => {
  test("the rotation exercises' steps, for the lessons' problems and variants", { timeout: HEAVY }, () => {
    fc.assert(
      fc.property(fc.constantFrom(...ROTATION_KINDS), fc.integer({ min: 0, max: 9999 }), (kind, seed) => {
        const p = seed === 0 ? LESSON_PROBLEMS[kind] : variant(kind, seed, distinct);
        for (const s of steps(p)) {
          expect(typesetAll(s.tex), s.tex).toBeGreaterThan(0);
          for (const d of digits(s.text)) expect(s.tex, s.text).toContain(d);
        }
      }),
      { numRuns: 300 },
    );
  });

  test(
    "the steps of lessons 5–8, for the lessons' cases and variants, with the same numbers as the text",
    { timeout: HEAVY },
    () => {
      fc.assert(
        fc.property(fc.constantFrom(...INTERP_KINDS), fc.integer({ min: 0, max: 9999 }), (kind, seed) => {
          for (const s of hints(problemFor(kind, seed))) {
            typesetAll(s.tex);
            // Every number the words give is in the typeset form too.
            for (const d of digits(s.text)) expect(s.tex, s.text).toContain(d);
          }
        }),
        { numRuns: 300 },
      );
    },
  );
});

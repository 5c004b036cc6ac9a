/**
 * Every formula of the lecture is in the lessons: extracted mechanically from the lecture
 * text (lecture-formulas.ts says how), then found verbatim (up to whitespace) in a lesson's
 * math or code, or accounted for by FORMULA_MAP — another spelling that the lesson really
 * uses, the erratum that corrects it, or the reason it is not a formula.
 */
import { existsSync } from "node:fs";
import katex from "katex";
import { describe, expect, test } from "vitest";
import { ERRATA } from "../../src/content/errata";
import type { FormulaMapping, LectureFormula } from "./lecture-formulas";
import {
  extractFormulas,
  FORMULA_MAP,
  lectureText,
  lessonCode,
  lessonMath,
  lessonSlugs,
  lessonText,
  normalize,
  SHARED_LECTURE_DIR,
} from "./lecture-formulas";

const slugs = lessonSlugs();
const mathOf = new Map(slugs.map((s) => [s, lessonMath(lessonText(s))]));
const codeOf = new Map(slugs.map((s) => [s, lessonCode(lessonText(s))]));

function inMath(slug: string, tex: string): boolean {
  const n = normalize(tex);
  return (mathOf.get(slug) ?? []).some((m) => m.includes(n));
}

function inCode(slug: string, code: string): boolean {
  const n = normalize(code);
  return (codeOf.get(slug) ?? []).some((c) => c.includes(n));
}

/** The lessons whose math (or, for a line of code, whose code) carries the formula verbatim. */
function verbatimIn(f: LectureFormula): string[] {
  return slugs.filter((s) =>
    f.kind === "code" ? inCode(s, f.text) : inMath(s, f.text) || (f.kind === "text" && inCode(s, f.text)),
  );
}

/** The formulas, once each: the slides repeat some (Exercise 1, the Melax slide). */
const formulas: LectureFormula[] = [];
{
  const seen = new Set<string>();
  for (const f of extractFormulas(lectureText())) {
    const n = normalize(f.text);
    if (!seen.has(n)) formulas.push(f);
    seen.add(n);
  }
}

const mapping = new Map<string, FormulaMapping>(FORMULA_MAP.map((m) => [normalize(m.lecture), m]));

type Outcome = "verbatim" | "mapped" | "erratum" | "not a formula" | "missing";

function outcomeOf(f: LectureFormula): Outcome {
  const m = mapping.get(normalize(f.text));
  if (m === undefined) return verbatimIn(f).length > 0 ? "verbatim" : "missing";
  if ("notFormula" in m) return "not a formula";
  if ("erratum" in m) return "erratum";
  return "mapped";
}

// Beside the project the lecture may be newer than the tests' copy: then the copy (and so
// this whole map) must be brought up to date first.
test.runIf(existsSync(SHARED_LECTURE_DIR))("the tests' copy of the lecture is the shared lecture", () => {
  expect(lectureText()).toBe(lectureText(SHARED_LECTURE_DIR));
});

describe("the lecture's formulas in the lessons", () => {
  test("the extraction finds the lecture's formulas of every kind", () => {
    // A guard on the extractor itself: if it silently found nothing, every check below would pass.
    const kinds = new Set(formulas.map((f) => f.kind));
    expect([...kinds].sort()).toEqual(["code", "display", "inline", "text"]);
    const texts = formulas.map((f) => normalize(f.text));
    for (const known of [
      "e^{i\\theta} = \\cos \\theta + i \\sin \\theta",
      "(1-t) p + t q",
      "t = t*(b*t + c) + d;",
    ]) {
      expect(texts).toContain(normalize(known));
    }
  });

  test("every formula of the lecture is in a lesson, or mapped, or listed as not a formula", () => {
    const missing = formulas
      .filter((f) => outcomeOf(f) === "missing")
      .map((f) => `line ${f.line} (${f.kind}): ${f.text}`);
    expect(missing, "add them to a lesson, or to FORMULA_MAP in tests/content/lecture-formulas.ts").toEqual(
      [],
    );
  });

  test("every mapping entry names TeX or code that really occurs in its lesson", () => {
    const bad: string[] = [];
    for (const m of FORMULA_MAP) {
      if ("notFormula" in m) {
        if (m.notFormula.trim() === "") bad.push(`${m.lecture}: a not-a-formula entry needs a reason`);
      } else if ("erratum" in m) {
        const e = ERRATA.find((x) => x.id === m.erratum);
        if (e === undefined) {
          bad.push(`${m.lecture}: no erratum ${m.erratum}`);
          continue;
        }
        if (!lessonText(e.lesson).includes(`:::erratum ${e.id}`))
          bad.push(`${m.lecture}: ${e.id} is not placed in ${e.lesson}`);
        if (m.tex !== undefined && !inMath(e.lesson, m.tex))
          bad.push(`${m.lecture}: no ${m.tex} in ${e.lesson}`);
        if (m.code !== undefined && !inCode(e.lesson, m.code))
          bad.push(`${m.lecture}: no ${m.code} in ${e.lesson}'s code`);
      } else if ("tex" in m) {
        if (!inMath(m.lesson, m.tex)) bad.push(`${m.lecture}: no ${m.tex} in ${m.lesson}`);
      } else if (!inCode(m.lesson, m.code)) {
        bad.push(`${m.lecture}: no ${m.code} in ${m.lesson}'s code`);
      }
    }
    expect(bad).toEqual([]);
  });

  test("every mapping entry is for a formula the lecture has, once", () => {
    const extracted = new Set(formulas.map((f) => normalize(f.text)));
    expect(FORMULA_MAP.filter((m) => !extracted.has(normalize(m.lecture))).map((m) => m.lecture)).toEqual([]);
    expect(mapping.size).toBe(FORMULA_MAP.length);
  });

  test("every formula in the lessons renders with KaTeX", () => {
    const failures: string[] = [];
    for (const slug of slugs) {
      const body = lessonText(slug)
        .replace(/^---\n[\s\S]*?\n---\n/u, "")
        .replace(/```[\s\S]*?```/gu, " ");
      const spans: [string, boolean][] = [];
      const rest = body.replace(/\$\$([\s\S]+?)\$\$/gu, (_m: string, tex: string) => {
        spans.push([tex, true]);
        return " ";
      });
      for (const m of rest.matchAll(/(?<!\\)\$([^$\n]+?)\$/gu)) spans.push([m[1]!, false]);
      for (const [tex, displayMode] of spans) {
        try {
          katex.renderToString(tex, { throwOnError: true, displayMode });
        } catch (e) {
          failures.push(`${slug}: ${tex.trim()} — ${(e as Error).message}`);
        }
      }
    }
    expect(failures).toEqual([]);
  });

  test("coverage: how many formulas, how many found, how many not formulas", () => {
    const count = (o: Outcome): number => formulas.filter((f) => outcomeOf(f) === o).length;
    const figures = {
      extracted: formulas.length,
      verbatim: count("verbatim"),
      mapped: count("mapped"),
      erratum: count("erratum"),
      notFormula: count("not a formula"),
    };
    console.info(
      `lecture formulas: ${figures.extracted} extracted; ${figures.verbatim + figures.mapped + figures.erratum} in the lessons ` +
        `(${figures.verbatim} verbatim, ${figures.mapped} mapped, ${figures.erratum} corrected by an erratum); ` +
        `${figures.notFormula} listed as not a formula`,
    );
    expect(figures.verbatim + figures.mapped + figures.erratum + figures.notFormula).toBe(figures.extracted);
  });
});

/**
 * The rotation exercises of lessons 1, 3 and 4 in Chromium, as a student uses them: each
 * recognised mistake typed gets its own hint, the right answer succeeds and lands in the
 * progress store, bad input gets a message and loses nothing, a variant and an answer
 * survive a reload from the URL, and the course map shows the scores. One browser context
 * (one localStorage) for the whole file, and one page load per lesson.
 */
import { mkdirSync } from "node:fs";
import { resolve } from "node:path";
import type { Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { candidates, distinct, rightAnswer } from "../../../src/widgets/exercise-rotation/checker";
import type { Kind, Problem } from "../../../src/widgets/exercise-rotation/problems";
import { LESSON_PROBLEMS, problemIn, variant } from "../../../src/widgets/exercise-rotation/problems";
import { answerText, feedback, question } from "../../../src/widgets/exercise-rotation/solution";
import { fromWxyz } from "../../../src/widgets/exercise-convention";
import { setComponentOrder } from "../../../src/widgets/kit/format";
import { gotoSettled, openContext, type Watched } from "../support/browser";
import { SCREENSHOTS as SHOTS, takingScreenshots } from "../support/screenshots";
import { requirePage, withQuery } from "../support/site";

const PROGRESS_KEY = "rotations.progress.v1";
/** The exercise is a 2D widget: the lessons' 3D widgets need not be woken for it (they cost seconds each). */
const NO_WAKE = { wake: false } as const;

interface Lesson {
  readonly kind: Kind;
  readonly path: string;
  readonly id: string;
  readonly section: string;
  /** Where the score is kept: the page, then the section. */
  readonly exercise: string;
  /** The answer attribute this kind writes to the URL. */
  readonly attr: "answer" | "vector";
}

const LESSONS: readonly Lesson[] = [
  {
    kind: "complex-rotate",
    path: "lessons/01-complex-numbers.html",
    id: "exercise-rotate-point",
    section: "conclusion",
    exercise: "01-complex-numbers/conclusion",
    attr: "answer",
  },
  {
    kind: "axis-angle",
    path: "lessons/03-rotation-quaternions.html",
    id: "exercise-axis-angle",
    section: "axis-angle",
    exercise: "03-rotation-quaternions/axis-angle",
    attr: "answer",
  },
  {
    kind: "compose",
    path: "lessons/04-rotating-vectors.html",
    id: "exercise-compose",
    section: "composition",
    exercise: "04-rotating-vectors/composition",
    attr: "vector",
  },
  {
    kind: "cross",
    path: "lessons/02-quaternion-algebra.html",
    id: "exercise-cross",
    section: "dot-cross",
    exercise: "02-quaternion-algebra/dot-cross",
    attr: "vector",
  },
];

/** An answer as a student types it: four decimals, in the kind's own syntax. */
function typed(p: Problem, value: readonly number[]): string {
  const d = value.map((v) => v.toFixed(4));
  return p.kind === "complex-rotate" ? `${d[0]} + ${d[1]}i`.replace("+ -", "- ") : `(${d.join(", ")})`;
}

let open: Watched;
beforeAll(async () => {
  open = await openContext();
});
afterAll(async () => {
  await open.close();
});

const widget = (page: Page, l: Lesson) => page.locator(`[id="${l.id}"]`);
const input = (page: Page, l: Lesson) => widget(page, l).locator("input.er-input");
const message = (page: Page, l: Lesson) => widget(page, l).locator(".er-message");

async function stored(page: Page): Promise<Record<string, { score: number; max: number; at: string }>> {
  const p = await page.evaluate(
    (k) => JSON.parse(localStorage.getItem(k) ?? "null") as unknown,
    PROGRESS_KEY,
  );
  return (
    (p as { exercises?: Record<string, { score: number; max: number; at: string }> } | null)?.exercises ?? {}
  );
}

async function answer(page: Page, l: Lesson, text: string): Promise<string> {
  await input(page, l).fill(text);
  await input(page, l).press("Enter");
  return (await message(page, l).textContent()) ?? "";
}

const param = (page: Page, key: string) =>
  page.evaluate((k) => new URLSearchParams(location.search).get(k), key);

describe("the rotation exercises of lessons 1, 3 and 4, and lesson 2's cross product", () => {
  for (const l of LESSONS) {
    it(`${l.path}: each mistake its hint, bad input kept, the right answer recorded, the URL restored`, async () => {
      const page = open.page;
      open.clear();
      await gotoSettled(page, `${l.path}#${l.section}`, NO_WAKE);
      await widget(page, l).scrollIntoViewIfNeeded();
      const p = LESSON_PROBLEMS[l.kind];
      expect(await widget(page, l).locator(".er-given").textContent()).toContain(
        l.kind === "compose"
          ? "p = (1,\u00a00,\u00a00)"
          : l.kind === "cross"
            ? "a = (1,\u00a02,\u00a00) and b = (0,\u00a01,\u00a03)"
            : l.kind === "axis-angle"
              ? "r = (1,\u00a01,\u00a00)"
              : "z = 1 + 2i",
      );

      // Every mistake this problem recognises, typed to four decimals: its own hint, 0 of 1.
      const mistakes = candidates(p);
      expect(mistakes.length).toBeGreaterThanOrEqual(3);
      const seen = new Set<string>();
      for (const c of mistakes) {
        const said = await answer(page, l, typed(p, c.value));
        expect(said).toBe(feedback(p, { kind: "mistake", mistake: c.mistake }));
        seen.add(said);
      }
      expect(seen.size).toBe(new Set(mistakes.map((c) => c.mistake)).size);
      expect((await stored(page))[l.exercise]).toMatchObject({ score: 0, max: 1 });

      if (l.kind === "axis-angle") {
        // −q: right, with the note that it is the same rotation.
        expect(
          await answer(
            page,
            l,
            typed(
              p,
              rightAnswer(p).map((v) => -v),
            ),
          ),
        ).toMatch(/^Right, with a note: this is −q/u);
        // Rounded too far: said so, not blamed on the axis; cos(45) in radians: said so.
        expect(await answer(page, l, "0.71, 0.5, 0.5, 0")).toBe("Right to 2 decimals: give 3.");
        expect(await answer(page, l, "0,707; 0,5; 0,5; 0")).toMatch(/^Right: q = /u);
        expect(await answer(page, l, "(cos(45), sin(45)/√2, sin(45)/√2, 0)")).toMatch(
          /^This reads cos and sin in radians/u,
        );
        expect(await answer(page, l, "(cos(45º), ½√2·sin(45º), ½√2·sin(45º), 0)")).toMatch(/^Right: q = /u);
      }

      // The right answer, in its exact form: success, 1 of 1 in the store, and in the URL.
      const right = answerText(p);
      expect(await answer(page, l, right)).toBe(feedback(p, { kind: "correct" }));
      expect(await message(page, l).getAttribute("class")).toContain("is-right");
      const best = (await stored(page))[l.exercise];
      expect(best).toMatchObject({ score: 1, max: 1 });
      expect(Number.isNaN(Date.parse(best?.at ?? ""))).toBe(false);
      await expect.poll(() => param(page, `${l.id}.${l.attr}`), { timeout: 5000 }).toBe(right);

      // Bad input: a message in words at the place of the fault; the text, the URL and the best score kept.
      const bad = l.attr === "vector" ? "(0, 0, 1q)" : "1 + 2q";
      expect(await answer(page, l, bad)).toMatch(/^I cannot read this: /u);
      expect(await input(page, l).inputValue()).toBe(bad);
      expect(await input(page, l).getAttribute("aria-invalid")).toBe("true");
      expect(await widget(page, l).locator(".er-echo mark").textContent()).toBe("q");
      expect(await param(page, `${l.id}.${l.attr}`)).toBe(right);
      expect((await stored(page))[l.exercise]).toMatchObject({ score: 1, max: 1 });

      // A wrong try after a right one does not undo the best score.
      await answer(page, l, typed(p, mistakes[0]?.value ?? []));
      expect((await stored(page))[l.exercise]).toMatchObject({ score: 1, max: 1 });

      // New numbers: a seeded variant in the URL, the field emptied; its right answer, then a reload.
      await widget(page, l).getByRole("button", { name: "New numbers" }).click();
      await expect.poll(() => param(page, `${l.id}.variant`), { timeout: 5000 }).not.toBeNull();
      const seed = Number(await param(page, `${l.id}.variant`));
      const v = variant(l.kind, seed, distinct);
      expect(await input(page, l).inputValue()).toBe("");
      expect(await widget(page, l).locator(".er-variant").textContent()).toBe(
        `Variant ${seed}: new numbers.`,
      );
      const vRight = typed(v, rightAnswer(v));
      expect(await answer(page, l, vRight)).toBe(feedback(v, { kind: "correct" }));
      await expect.poll(() => param(page, `${l.id}.${l.attr}`), { timeout: 5000 }).toBe(vRight);
      const given = await widget(page, l).locator(".er-given").textContent();

      const url = page.url();
      await gotoSettled(page, url.slice(url.indexOf(l.path)), NO_WAKE);
      expect(await widget(page, l).locator(".er-given").textContent()).toBe(given);
      expect(await input(page, l).inputValue()).toBe(vRight);
      // Restored answers are checked again, so the page shows what its sender saw.
      expect(await message(page, l).textContent()).toBe(feedback(v, { kind: "correct" }));

      // Unity's convention from the toolbar: the same problem posed in its axes and order, the
      // answer typed kept as the same value (and still right), an answer typed in Unity's
      // numbers right and in the URL, w first the order mistake; back to the course's, the
      // course's answer again. The complex plane and the cross product are the same in both.
      await page.selectOption("select[name=convention]", "unity");
      setComponentOrder("xyzw");
      try {
        const posed = problemIn(v, "unity");
        const rightThere = feedback(posed, { kind: "correct" }, true);
        expect(await widget(page, l).locator(".er-given").textContent()).toBe(question(posed));
        expect(await message(page, l).textContent()).toBe(rightThere);
        const there = rightAnswer(posed);
        const inUnity = typed(posed, l.kind === "axis-angle" ? fromWxyz(there, "xyzw") : there);
        expect(await answer(page, l, inUnity)).toBe(rightThere);
        await expect.poll(() => param(page, `${l.id}.${l.attr}`), { timeout: 5000 }).toBe(inUnity);
        expect(await param(page, "convention")).toBe("unity");
        if (l.kind === "axis-angle") {
          expect(await answer(page, l, typed(posed, there))).toBe(
            feedback(posed, { kind: "mistake", mistake: "xyzw" }, true),
          );
          expect(await answer(page, l, inUnity)).toBe(rightThere);
        }
      } finally {
        setComponentOrder("wxyz");
      }
      await page.selectOption("select[name=convention]", "course");
      expect(await widget(page, l).locator(".er-given").textContent()).toBe(given);
      expect(await message(page, l).textContent()).toBe(feedback(v, { kind: "correct" }));

      // Reset: the lesson's numbers, no answer, no keys of this widget in the URL.
      await widget(page, l).getByRole("button", { name: "Reset" }).click();
      expect(await widget(page, l).locator(".er-variant").textContent()).toBe("The lesson's numbers.");
      expect(await input(page, l).inputValue()).toBe("");
      await expect
        .poll(() => page.evaluate(() => location.search), { timeout: 5000 })
        .not.toContain(`${l.id}.`);
      expect(open.errors()).toEqual([]);
    });
  }

  it("the course map shows each lesson's exercise result", async () => {
    const page = open.page;
    open.clear();
    await gotoSettled(page, "index.html");
    const expected: Record<string, string> = {
      // By the exercise's title, not its section's id ("Axis angle").
      "01-complex-numbers": "Rotate a point by θ: 1 of 1.",
      "03-rotation-quaternions": "The quaternion of an axis and an angle: 1 of 1.",
      "04-rotating-vectors": "Where q2q1 sends p: 1 of 1.",
      "02-quaternion-algebra": "The cross product a × b: 1 of 1.",
    };
    for (const [slug, label] of Object.entries(expected)) {
      const text = (await page.locator(`[data-progress-for="${slug}"]`).textContent()) ?? "";
      // "Visited on …" or "Not visited yet" (a visit needs 10 s on the page), then the results.
      expect(text).toMatch(/^(Visited on |Not visited yet)/u);
      expect(text.endsWith(`. ${label}`)).toBe(true);
    }
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots in light, dark, projector, phone and presentation",
    async () => {
      mkdirSync(SHOTS, { recursive: true });
      mkdirSync("/tmp/exercises-a", { recursive: true });
      const l = LESSONS[1]!;
      const p = LESSON_PROBLEMS[l.kind];
      const page = open.page;
      open.clear();
      // One load: the theme is switched the way the shell's theme.ts sets it, on <html data-theme>.
      await gotoSettled(page, `${withQuery(requirePage(l.path), "theme=light")}#${l.section}`, NO_WAKE);
      await widget(page, l).scrollIntoViewIfNeeded();
      await answer(page, l, typed(p, candidates(p)[0]?.value ?? []));
      await widget(page, l)
        .getByRole("button", { name: /^Show a hint/u })
        .click();
      const shots = [
        { name: "light", theme: "light", viewport: { width: 1280, height: 800 } },
        { name: "dark", theme: "dark", viewport: { width: 1280, height: 800 } },
        { name: "projector", theme: "projector", viewport: { width: 1280, height: 800 } },
        { name: "phone", theme: "dark", viewport: { width: 390, height: 844 } },
      ];
      for (const s of shots) {
        await page.setViewportSize(s.viewport);
        await page.evaluate((t) => {
          document.documentElement.dataset.theme = t;
        }, s.theme);
        await widget(page, l).scrollIntoViewIfNeeded();
        await widget(page, l).screenshot({ path: resolve(SHOTS, `exercise-rotation-${s.name}.png`) });
        await widget(page, l).screenshot({ path: `/tmp/exercises-a/${s.name}.png` });
      }
      await page.setViewportSize({ width: 1280, height: 720 });
      const last = LESSONS[2]!;
      await gotoSettled(page, `${withQuery(requirePage(last.path), "present")}#${last.section}`, NO_WAKE);
      await widget(page, last).scrollIntoViewIfNeeded();
      await page.screenshot({ path: `/tmp/exercises-a/present-${last.kind}.png` });
      await page.setViewportSize({ width: 1280, height: 800 });
      expect(open.errors()).toEqual([]);
    },
  );
});

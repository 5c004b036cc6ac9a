/**
 * Exercise 1 in Chromium, as a student uses it: typing the products, checking, the swap
 * hint, the score in the progress store, a variant and answers restored from the URL; and
 * Hamilton's table, whose cycle diagram follows the chosen cell.
 */
import { mkdirSync } from "node:fs";
import { resolve } from "node:path";
import type { Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, it } from "vitest";
import { parseQuat } from "../../../src/math/parse";
import { mul } from "../../../src/math/quat";
import { variant } from "../../../src/widgets/exercise-product/variants";
import { gotoReady } from "../support/settle";
import { openContext, type Watched } from "../support/browser";
import { SCREENSHOTS } from "../support/screenshots";
import { ALGEBRA_LESSON, requirePage, withQuery } from "../support/site";
import { readTable, setTable } from "../support/widgets";

const ID = "exercise-1-check";
const TABLE = "rules-table";
const PROGRESS_KEY = "rotations.progress.v1";
const EXERCISE_ID = "02-quaternion-algebra/exercise-1";
/** What the widget writes in the URL is parsed back from text: a few ulps of rounding. */
const ROUNDING = 1e-9;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

const widget = (page: Page) => page.locator(`[id="${ID}"]`);
const answer = (page: Page, which: "q1q2" | "q2q1") =>
  widget(page).getByRole("textbox", { name: new RegExp(`^${which} =`) });
const message = (page: Page, which: "q1q2" | "q2q1") =>
  answer(page, which).evaluate((input) => {
    const id = (input.getAttribute("aria-describedby") ?? "").split(" ")[0] ?? "";
    return document.getElementById(id)?.textContent ?? "";
  });

async function progress(page: Page): Promise<unknown> {
  return page.evaluate((k) => JSON.parse(localStorage.getItem(k) ?? "null") as unknown, PROGRESS_KEY);
}

async function openLesson(query = ""): Promise<Page> {
  open = await openContext();
  const path = requirePage(ALGEBRA_LESSON);
  await gotoReady(open.page, query === "" ? `${path}#exercise-1` : `${withQuery(path, query)}#exercise-1`);
  return open.page;
}

describe(`Exercise 1 on ${ALGEBRA_LESSON}`, () => {
  it("accepts the right answers, in two different forms, and records 2 of 2", async () => {
    const page = await openLesson();
    await answer(page, "q1q2").fill("1/2 - 1/2i + 1/2j + 1/2k");
    await answer(page, "q2q1").fill("(0.5, 0.5, sqrt(2)/2*sqrt(2)/2, 0.5)");
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toBe("Right: q1q2 = (1/2, −1/2, 1/2, 1/2).");
    expect(await message(page, "q2q1")).toBe("Right: q2q1 = (1/2, 1/2, 1/2, 1/2).");
    await expect
      .poll(() => widget(page).locator(".ep-summary").textContent())
      .toBe("Both products are right.");
    const stored = (await progress(page)) as {
      exercises: Record<string, { score: number; max: number; at: string }>;
    };
    expect(stored.exercises[EXERCISE_ID]).toMatchObject({ score: 2, max: 2 });
    expect(Number.isNaN(Date.parse(stored.exercises[EXERCISE_ID]?.at ?? ""))).toBe(false);
    mkdirSync(SCREENSHOTS, { recursive: true });
    await widget(page).screenshot({
      path: resolve(SCREENSHOTS, "exercise-product-right.png"),
    });
    expect(open?.errors()).toEqual([]);
  });

  it("rejects the swapped order with the swap hint, and records 0 of 2", async () => {
    const page = await openLesson();
    await answer(page, "q1q2").fill("(1/2, 1/2, 1/2, 1/2)");
    await answer(page, "q2q1").fill("(1/2, -1/2, 1/2, 1/2)");
    await answer(page, "q2q1").press("Enter");
    expect(await message(page, "q1q2")).toMatch(
      /^This is q2q1, not q1q2: the factors are in the wrong order/u,
    );
    expect(await message(page, "q2q1")).toMatch(
      /^This is q1q2, not q2q1: the factors are in the wrong order/u,
    );
    const stored = (await progress(page)) as { exercises: Record<string, { score: number; max: number }> };
    expect(stored.exercises[EXERCISE_ID]).toMatchObject({ score: 0, max: 2 });
    expect(open?.errors()).toEqual([]);
  });

  it("bad input gets a message at the place of the error, and what was typed is kept", async () => {
    const page = await openLesson();
    const typed = "1/2 - 1/2i + 1/2q + 1/2k";
    await answer(page, "q1q2").fill(typed);
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toMatch(/^I cannot read this: .*character 17/u);
    expect(await answer(page, "q1q2").inputValue()).toBe(typed);
    expect(await answer(page, "q1q2").getAttribute("aria-invalid")).toBe("true");
    expect(await widget(page).locator(".ep-echo mark").first().textContent()).toBe("q");
    // Nothing readable, nothing scored. (The lesson itself may be marked visited by now: that
    // happens after 10 s on the page, src/shell/visit.ts, which a loaded machine can reach.)
    const stored = (await progress(page)) as { exercises: Record<string, unknown> } | null;
    expect(stored?.exercises ?? {}, "exercises scored").toEqual({});
    expect(open?.errors()).toEqual([]);
  });

  it("hints come one at a time, the last being the worked solution in KaTeX", async () => {
    const page = await openLesson();
    const hint = widget(page).locator("button.ep-hint");
    await hint.click();
    expect(await widget(page).locator(".ep-step").count()).toBe(1);
    for (let n = 0; n < 4; n++) await hint.click();
    expect(await widget(page).locator(".ep-step").count()).toBe(5);
    await expect.poll(() => widget(page).locator(".ep-solution .katex").count()).toBeGreaterThan(0);
    expect(await hint.getAttribute("aria-disabled")).toBe("true");
    await widget(page).screenshot({
      path: resolve(SCREENSHOTS, "exercise-product-solution.png"),
    });
    expect(open?.errors()).toEqual([]);
  });

  it("the lesson's hints were typeset by the build: showing them all fetches no KaTeX script", async () => {
    const page = await openLesson();
    const scripts: string[] = [];
    page.on("request", (r) => {
      if (r.resourceType() === "script") scripts.push(r.url());
    });
    const hint = widget(page).locator("button.ep-hint");
    for (let n = 0; n < 5; n++) await hint.click();
    expect(await widget(page).locator(".ep-step .katex").count()).toBe(5);
    expect(scripts.filter((u) => /katex/iu.test(u))).toEqual([]);
    // Another pair's hints are not the build's: KaTeX is fetched then, and sets them.
    await widget(page).getByRole("button", { name: "Try another" }).click();
    for (let n = 0; n < 5; n++) await hint.click();
    await expect.poll(() => widget(page).locator(".ep-step .katex").count()).toBe(5);
    expect(scripts.filter((u) => /katex/iu.test(u)).length).toBe(1);
    expect(open?.errors()).toEqual([]);
  });

  it("try another puts a seeded variant in the URL, and the URL restores it with the typed answers", async () => {
    const page = await openLesson();
    await widget(page).getByRole("button", { name: "Try another" }).click();
    await expect
      .poll(() => page.evaluate((k) => new URLSearchParams(location.search).get(k), `${ID}.variant`), {
        timeout: 5000,
      })
      .not.toBeNull();
    const seed = Number(
      await page.evaluate((k) => new URLSearchParams(location.search).get(k), `${ID}.variant`),
    );
    const { q1, q2 } = variant(seed);
    const given = (await widget(page).locator(".ep-given").textContent()) ?? "";
    expect(given).toMatch(/^Given q1 = \(.*\) and q2 = \(.*\), compute q1q2 and q2q1\.$/u);
    const [shownQ1, shownQ2] = [...given.matchAll(/\(([^)]*)\)/gu)].map((m) => parseQuat(m[0]));
    expect(
      Math.max(...[q1.w - shownQ1!.w, q1.x - shownQ1!.x, q1.y - shownQ1!.y, q1.z - shownQ1!.z].map(Math.abs)),
    ).toBeLessThan(ROUNDING);
    expect(
      Math.max(...[q2.w - shownQ2!.w, q2.x - shownQ2!.x, q2.y - shownQ2!.y, q2.z - shownQ2!.z].map(Math.abs)),
    ).toBeLessThan(ROUNDING);

    // The right q1q2 of the variant, as decimals to four places; a wrong q2q1.
    const pq = mul(q1, q2);
    const typed = [pq.w, pq.x, pq.y, pq.z].map((c) => c.toFixed(4)).join(", ");
    await answer(page, "q1q2").fill(typed);
    await answer(page, "q2q1").fill("1, 0, 0, 0");
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    await expect
      .poll(
        () =>
          page.evaluate(
            (id) => [`${id}.a1`, `${id}.a2`].map((k) => new URLSearchParams(location.search).get(k)),
            ID,
          ),
        { timeout: 5000 },
      )
      .toEqual([typed, "1, 0, 0, 0"]);

    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf(ALGEBRA_LESSON)));
    expect(await widget(page).locator(".ep-given").textContent()).toBe(given);
    expect(await answer(page, "q1q2").inputValue()).toBe(typed);
    expect(await answer(page, "q2q1").inputValue()).toBe("1, 0, 0, 0");
    // Restored answers are checked again, so the page shows what its sender saw.
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    expect(await message(page, "q2q1")).toMatch(/^The .* is wrong/u);

    // three.js's convention from the toolbar: only the order applies to the algebra. The pair
    // and the typed answers written w last, still judged the same; q1q2 typed w last is right
    // and goes in the URL so; back to the course's, the answers are w first again.
    await page.selectOption("select[name=convention]", "three");
    const wLast = (q: { w: number; x: number; y: number; z: number }): string =>
      [q.x, q.y, q.z, q.w].map((c) => c.toFixed(4)).join(",");
    expect(await widget(page).locator(".ep-given").textContent()).not.toBe(given);
    // The same numbers, w moved last (written as a link writes them: 0.6830 as 0.683).
    expect(parseQuat(await answer(page, "q1q2").inputValue())).toEqual(parseQuat(wLast(parseQuat(typed))));
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    expect(await message(page, "q2q1")).toMatch(/^The .* is wrong/u);
    const typedLast = [pq.x, pq.y, pq.z, pq.w].map((c) => c.toFixed(4)).join(", ");
    await answer(page, "q1q2").fill(typedLast);
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    await expect
      .poll(() => page.evaluate((k) => new URLSearchParams(location.search).get(k), `${ID}.a1`), {
        timeout: 5000,
      })
      .toBe(typedLast);
    await page.selectOption("select[name=convention]", "course");
    expect(await widget(page).locator(".ep-given").textContent()).toBe(given);
    expect(parseQuat(await answer(page, "q1q2").inputValue())).toEqual(parseQuat(typed));
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);

    await widget(page).getByRole("button", { name: "Reset" }).click();
    expect(await widget(page).locator(".ep-given").textContent()).toBe(
      "Given q1 = (√2/2, 0, 0, √2/2) and q2 = (√2/2, 0, √2/2, 0), compute q1q2 and q2q1.",
    );
    expect(await answer(page, "q1q2").inputValue()).toBe("");
    await expect.poll(() => page.evaluate(() => location.search), { timeout: 5000 }).not.toContain(`${ID}.`);
    expect(open?.errors()).toEqual([]);
  });
});

describe(`Exercise 1 with a pair set in the URL, on ${ALGEBRA_LESSON}`, () => {
  // q1 = (√3/2, 1/2, 0, 0), q2 = (√2/2, 0, √2/2, 0): q1q2 = (√6/4, √2/4, √6/4, √2/4), every
  // component irrational, and q2q1 the same with the k part negated.
  const PAIR = [
    `${ID}.q1=${encodeURIComponent("(√3/2, 1/2, 0, 0)")}`,
    `${ID}.q2=${encodeURIComponent("(√2/2, 0, √2/2, 0)")}`,
  ].join("&");

  it("accepts the products typed to 3 decimals, and with decimal commas", async () => {
    const page = await openLesson(PAIR);
    expect(await widget(page).locator(".ep-given").textContent()).toBe(
      "Given q1 = (√3/2, 1/2, 0, 0) and q2 = (√2/2, 0, √2/2, 0), compute q1q2 and q2q1.",
    );
    await answer(page, "q1q2").fill("(0.612, 0.354, 0.612, 0.354)");
    await answer(page, "q2q1").fill("(0,612; 0,354; 0,612; −0,354)");
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    expect(await message(page, "q2q1")).toMatch(/^Right: q2q1 = /u);
    await expect
      .poll(() => widget(page).locator(".ep-summary").textContent())
      .toBe("Both products are right.");

    // Both decimal-comma answers, and the other product with points.
    await answer(page, "q1q2").fill("(0,612; 0,354; 0,612; 0,354)");
    await answer(page, "q2q1").fill("(0.612, 0.354, 0.612, -0.354)");
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toMatch(/^Right: q1q2 = /u);
    expect(await message(page, "q2q1")).toMatch(/^Right: q2q1 = /u);
    const stored = (await progress(page)) as { exercises: Record<string, { score: number; max: number }> };
    expect(stored.exercises[EXERCISE_ID]).toMatchObject({ score: 2, max: 2 });
    mkdirSync(SCREENSHOTS, { recursive: true });
    await widget(page).screenshot({
      path: resolve(SCREENSHOTS, "exercise-product-decimal-comma.png"),
    });
    expect(open?.errors()).toEqual([]);
  });

  it("says an answer to 2 decimals is right but too rough, and a comma list without ; how to write it", async () => {
    const page = await openLesson(PAIR);
    await answer(page, "q1q2").fill("(0.61, 0.35, 0.61, 0.35)");
    await answer(page, "q2q1").fill("0,612, 0,354, 0,612, -0,354");
    await widget(page).getByRole("button", { name: "Check" }).click();
    expect(await message(page, "q1q2")).toBe("Right to 2 decimals: give 3.");
    expect(await message(page, "q2q1")).toMatch(/separate the components with ";"/u);
    // The heading says where the pair came from: not the lesson's, here.
    expect(await widget(page).locator(".ep-variant").textContent()).not.toMatch(/lesson/u);
    expect(open?.errors()).toEqual([]);
  });
});

describe(`Hamilton's table's cycle diagram on ${ALGEBRA_LESSON}`, () => {
  async function cycle(page: Page): Promise<{ kind: string; text: string; sign: string; on: string[] }> {
    return page.locator(`[id="${TABLE}"]`).evaluate((host) => ({
      kind: (host as HTMLElement).dataset.cycle ?? "",
      text: host.querySelector(".hamilton-cycle-text")?.textContent ?? "",
      sign: host.querySelector(".cycle-sign")?.textContent ?? "",
      on: [...host.querySelectorAll(".cycle-arrow.is-on, .cycle-against.is-on")].map((g) =>
        `${g.getAttribute("class")} ${g.getAttribute("data-from") ?? ""}`.trim(),
      ),
    }));
  }

  // Both tests on one load of the lesson; each begins with the table's Reset button, which
  // brings back the lesson's cell.
  let shared: Watched;
  let page: Page;
  beforeAll(async () => {
    shared = await openContext();
    page = shared.page;
    await gotoReady(page, `${requirePage(ALGEBRA_LESSON)}#exercise-1`);
  });
  afterAll(async () => {
    await shared.close();
  });
  beforeEach(async () => {
    await page.locator(`[id="${TABLE}"]`).getByRole("button", { name: "Reset", exact: true }).click();
    await expect.poll(() => page.evaluate(() => location.search), { timeout: 5000 }).toBe("");
  });

  it("follows the selected cell: against the cycle for j × i, with it for i × j, none for 1 and squares", async () => {
    // The lesson starts on j × i = −k, the cell its notes ask about.
    expect(await readTable(page, TABLE)).toEqual({ row: "j", col: "i" });
    expect(await cycle(page)).toEqual({
      kind: "against",
      text: "j then i goes against the arrows of the cycle i → j → k → i, so ji = −k: swap the factors and the sign flips, ij = +k.",
      sign: "−k",
      on: ["cycle-against is-on"],
    });
    await page.locator(`[id="${TABLE}"]`).scrollIntoViewIfNeeded();
    await page.locator(`[id="${TABLE}"]`).screenshot({ path: resolve(SCREENSHOTS, "hamilton-cycle-ji.png") });

    await setTable(page, TABLE, "i", "j");
    expect(await cycle(page)).toMatchObject({ kind: "with", sign: "+k", on: ["cycle-arrow is-on i"] });
    await page.locator(`[id="${TABLE}"]`).screenshot({ path: resolve(SCREENSHOTS, "hamilton-cycle-ij.png") });

    // The keyboard moves the cell, and the diagram with it: i × j → i × k (ik = −j).
    await page.keyboard.press("ArrowRight");
    expect(await readTable(page, TABLE)).toEqual({ row: "i", col: "k" });
    expect(await cycle(page)).toMatchObject({ kind: "against", sign: "−j" });

    await setTable(page, TABLE, "k", "k");
    expect(await cycle(page)).toMatchObject({ kind: "square", sign: "−1", on: [] });
    await setTable(page, TABLE, "1", "j");
    expect(await cycle(page)).toMatchObject({ kind: "identity", sign: "", on: [] });
    expect(shared.errors()).toEqual([]);
  });

  it("Ctrl+End goes to the last cell (k × k) and Ctrl+Home to the first (1 × 1), as in an ARIA grid", async () => {
    await setTable(page, TABLE, "i", "j");
    await page.keyboard.press("Control+End");
    expect(await readTable(page, TABLE)).toEqual({ row: "k", col: "k" });
    await page.keyboard.press("Control+Home");
    expect(await readTable(page, TABLE)).toEqual({ row: "1", col: "1" });
    // Plain End still stays in the row.
    await page.keyboard.press("End");
    expect(await readTable(page, TABLE)).toEqual({ row: "1", col: "k" });
    expect(shared.errors()).toEqual([]);
  });
});

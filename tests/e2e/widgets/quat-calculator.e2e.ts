/**
 * The quaternion calculator in Chromium, driven as a student does: typing p and q, reading
 * the results and the formula, opening the step-by-step product, and reloading the URL.
 * Expected values come from src/math (exact.ts and parse.ts), not from the widget's code.
 */
import { AxeBuilder } from "@axe-core/playwright";
import type { Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, it } from "vitest";
import { eqMul, eqToText } from "../../../src/math/exact";
import { parseQuatExact } from "../../../src/math/parse";
import { gotoReady } from "../support/settle";
import { openContext, type Watched } from "../support/browser";
import { ALGEBRA_LESSON, requirePage, withQuery } from "../support/site";
import { calculatorField, readCalculator, readCalculatorOp } from "../support/widgets";

const ID = "product-calculator";
const MINUS = "\u2212";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

/** The results list as the student reads it: label → value. */
function readResults(page: Page, id = ID): Promise<Record<string, string>> {
  return page
    .locator(`[id="${id}"] .qc-results`)
    .evaluate((dl) =>
      Object.fromEntries(
        [...dl.querySelectorAll(".qc-result")].map((row) => [
          row.querySelector("dt")?.textContent ?? "",
          row.querySelector("dd")?.textContent ?? "",
        ]),
      ),
    );
}

/** The TeX of the rendered readout formula, from KaTeX's MathML annotation. */
function readoutTex(page: Page, selector: string): Promise<string> {
  return page
    .locator(`[id="${ID}"] ${selector} annotation[encoding="application/x-tex"]`)
    .first()
    .textContent({ timeout: 10_000 })
    .then((t) => t ?? "");
}

function exactProduct(p: string, q: string): string {
  return eqToText(eqMul(parseQuatExact(p)!, parseQuatExact(q)!));
}

async function type(page: Page, name: "p" | "q", text: string): Promise<void> {
  const field = calculatorField(page, ID, name);
  await field.fill(text);
  await field.press("Enter");
}

describe(`the quaternion calculator on ${ALGEBRA_LESSON}`, () => {
  // The tests that start from the lesson's own state share one load of it; each begins with
  // the widget's Reset button, and checks that the calculator is back where the lesson put it.
  describe("from the lesson's state (one load, Reset before each test)", () => {
    let shared: Watched;
    let page: Page;
    let lesson: { p: string; q: string; op: string };

    beforeAll(async () => {
      shared = await openContext();
      page = shared.page;
      await gotoReady(page, requirePage(ALGEBRA_LESSON));
      lesson = {
        ...(await readCalculator(page, ID)),
        op: await readCalculatorOp(page, ID),
      };
    });
    afterAll(async () => {
      await shared.close();
    });

    beforeEach(async () => {
      await page.locator(`[id="${ID}"]`).getByRole("button", { name: "Reset", exact: true }).click();
      expect(
        {
          ...(await readCalculator(page, ID)),
          op: await readCalculatorOp(page, ID),
        },
        "after Reset",
      ).toEqual(lesson);
      for (const name of ["p", "q"] as const) {
        expect(
          await page.locator(`[id="${ID}-${name}-error"]`).textContent(),
          `${name}'s message after Reset`,
        ).toBe("");
        expect(await calculatorField(page, ID, name).getAttribute("aria-invalid")).toBeNull();
      }
      expect(await page.locator(`[id="${ID}"] .qc-stale`).isVisible(), "stale note after Reset").toBe(false);
      await expect
        .poll(() => page.evaluate(() => location.search), { timeout: 5000 })
        .not.toContain(`${ID}.`);
    });

    it("shows Exercise 1's products exactly: 1/2, not 0.5000000000000001", async () => {
      await type(page, "p", "(√2/2, 0, 0, √2/2)");
      await type(page, "q", "sqrt(2)/2 0 sqrt(2)/2 0");
      await expect
        .poll(() => readResults(page))
        .toMatchObject({
          pq: `1/2 ${MINUS} (1/2)i + (1/2)j + (1/2)k`,
          qp: "1/2 + (1/2)i + (1/2)j + (1/2)k",
        });
      // Typeset exactly, whether by the build or in the page (the TeX is in the MathML).
      expect(await readoutTex(page, ".qc-tex")).toContain("pq = \\tfrac{1}{2} - \\tfrac{1}{2} i");
      expect(shared.errors()).toEqual([]);
    });

    it("shows typed fractions as exact products, as src/math/exact computes them", async () => {
      const p = "1/2 + 1/2i - 1/2j + 1/2k";
      const q = "1/2, 1/2, 1/2, 1/2";
      await type(page, "p", p);
      await type(page, "q", q);
      await expect
        .poll(() => readResults(page))
        .toMatchObject({ pq: exactProduct(p, q), qp: exactProduct(q, p) });
      // ½(1 + i − j + k) · ½(1 + i + j + k): every other component cancels exactly.
      expect(exactProduct(p, q)).toBe("k");
      // The readout changed, so KaTeX's script was fetched and typeset the new, exact formula.
      await expect.poll(() => readoutTex(page, ".qc-tex")).toBe("pq = k,\\quad qp = i");
      expect(shared.errors()).toEqual([]);
    });

    it("shows typed decimals as decimals: 0.7071 is rounded, not 7071/10000", async () => {
      await type(page, "p", "(0.7071, 0, 0, 0.7071)");
      await type(page, "q", "1");
      await expect.poll(async () => (await readResults(page))["p + q"]).toBe("1.7071 + 0.7071k");
      expect((await readResults(page))["|p|"]).toBe("1");
      expect(shared.errors()).toEqual([]);
    });

    it("falls back to 4 decimals when an operand has no exact form (degrees, cos)", async () => {
      await type(page, "q", "(√2/2, 0, √2/2, 0)");
      await type(page, "p", "cos(45°) + sin(45°)k");
      await expect.poll(async () => (await readResults(page)).pq).toBe(`0.5 ${MINUS} 0.5i + 0.5j + 0.5k`);
      expect(shared.errors()).toEqual([]);
    });

    it("says what is wrong at the place of the error, and keeps the last result", async () => {
      const before = await readResults(page);
      const field = calculatorField(page, ID, "p");
      await field.fill("(1, 2");
      const error = page.locator(`[id="${ID}-p-error"]`);
      await expect.poll(() => error.textContent()).toMatch(/^p: the "\(" at character 1 is never closed/u);
      expect(await error.locator("mark").textContent()).toBe("(");
      expect(await field.getAttribute("aria-invalid")).toBe("true");
      // The message is tied to the field for a screen reader.
      expect(await field.getAttribute("aria-describedby")).toBe(`${ID}-p-error`);
      expect(await readResults(page)).toEqual(before);
      const stale = page.locator(`[id="${ID}"] .qc-stale`);
      expect(await stale.isVisible()).toBe(true);
      expect(await stale.textContent()).toBe("Showing results for the last valid p = √2/2 + (√2/2)k.");
      // Another fault, at the end of the input: the marked place is after the operator.
      await field.fill("1 + 2i +");
      await expect.poll(() => error.textContent()).toMatch(/ends too early/u);
      expect(await error.locator("mark").textContent()).toBe("+");
      // Fixing the input clears the message and the stale marking.
      await field.fill("i");
      await expect.poll(() => error.textContent()).toBe("");
      expect(await stale.isVisible()).toBe(false);
      expect((await readResults(page)).pq).toBe(exactProduct("i", "(0, 1, 0, 0)"));
      expect(shared.errors()).toEqual([]);
    });

    it("expands pq step by step on request: the terms, Hamilton's rules, then collected", async () => {
      // Exercise 1's pair, which the lesson's calculator does not start with (it would give the
      // exercise away).
      await type(page, "q", "(√2/2, 0, √2/2, 0)");
      const summary = page.locator(`[id="${ID}"] summary`, {
        hasText: "Show the product pq step by step",
      });
      expect(await summary.isVisible()).toBe(true);
      // Closed, nothing is typeset: KaTeX's work waits for a student who asks.
      expect(await page.locator(`[id="${ID}"] .qc-steps-formula .katex`).count()).toBe(0);
      await summary.focus();
      await page.keyboard.press("Enter");
      const tex = await readoutTex(page, ".qc-steps-formula");
      expect(tex).toContain("\\tfrac{\\sqrt{2}}{2} \\cdot \\tfrac{\\sqrt{2}}{2}\\,kj");
      expect(tex).toContain("kj = -i");
      expect(tex).toContain("&= \\tfrac{1}{2} - \\tfrac{1}{2} i + \\tfrac{1}{2} j + \\tfrac{1}{2} k");
      // The steps follow the input while open.
      await type(page, "q", "1 + i");
      await expect.poll(() => readoutTex(page, ".qc-steps-formula")).toContain("ki = j");
      const steps = page.locator(`[id="${ID}"] .qc-steps-formula`);
      expect(await steps.evaluate((el) => el.getBoundingClientRect().height)).toBeGreaterThan(60);
      expect(shared.errors()).toEqual([]);
    });
  });

  it("restores p, q and the operation from the URL, with exact results", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(ALGEBRA_LESSON);
    const query = `${ID}.p=${encodeURIComponent("1/2,1/2,1/2,1/2")}&${ID}.q=${encodeURIComponent("√3/2 + k/2")}&${ID}.op=inverse`;
    await gotoReady(page, withQuery(path, query));
    expect(await readCalculator(page, ID)).toEqual({
      p: "1/2,1/2,1/2,1/2",
      q: "√3/2 + k/2",
    });
    expect(await readCalculatorOp(page, ID)).toBe("inverse");
    const results = await readResults(page);
    expect(results.pq).toBe(exactProduct("1/2,1/2,1/2,1/2", "√3/2 + k/2"));
    expect(results["p⁻¹"]).toBe(`1/2 ${MINUS} (1/2)i ${MINUS} (1/2)j ${MINUS} (1/2)k`);
    expect(results["|p|"]).toBe("1");
    // Typing writes the URL again once the student stops, and a reload shows it.
    await type(page, "q", "√2/2 + (√2/2)i");
    await expect
      .poll(() => page.evaluate((k) => new URLSearchParams(location.search).get(k), `${ID}.q`), {
        timeout: 5000,
      })
      .toBe("√2/2 + (√2/2)i");
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf(ALGEBRA_LESSON)));
    expect((await readCalculator(page, ID)).q).toBe("√2/2 + (√2/2)i");
    expect((await readResults(page)).pq).toBe(exactProduct("1/2,1/2,1/2,1/2", "√2/2 + (√2/2)i"));
    expect(open.errors()).toEqual([]);
  });

  // a11y-lessons-1.e2e.ts audits the page as it loads; the error excerpt and the open steps appear only
  // once a student acts, so they are audited here, in each theme.
  it.each(["light", "dark", "projector"])(
    "has no axe violation (WCAG 2.2 AA) with an error shown and the steps open, in the %s theme",
    async (theme) => {
      open = await openContext({
        colorScheme: theme === "light" ? "light" : "dark",
      });
      const { page } = open;
      await gotoReady(page, withQuery(requirePage(ALGEBRA_LESSON), `theme=${theme}`));
      await page.locator(`[id="${ID}"] summary`).click();
      await readoutTex(page, ".qc-steps-formula");
      await calculatorField(page, ID, "p").fill("(1, 2 +");
      await expect.poll(() => page.locator(`[id="${ID}-p-error"] mark`).count()).toBe(1);
      const results = await new AxeBuilder({ page })
        .include(`[id="${ID}"]`)
        .withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"])
        .analyze();
      expect(
        results.violations.map(
          (v) => `${v.id}: ${v.help} — ${v.nodes.map((n) => n.target.join(" ")).join(" | ")}`,
        ),
      ).toEqual([]);
    },
  );
});

/**
 * axe-core on the deck (presentation mode) of a lesson with 3D widgets, in the projector
 * theme a lecture hall reads: the title slide, a slide with a 3D widget in its slide layout,
 * the overview dialog, and the presenter view.
 */
import { AxeBuilder } from "@axe-core/playwright";
import type { Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { requirePage, withQuery } from "./support/site";

const TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"];
const LESSON = "lessons/07-interpolation.html";

async function violations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).withTags(TAGS).analyze();
  return results.violations.map(
    (v) =>
      `${v.id} (${v.impact ?? "?"}): ${v.help} — ${v.nodes.map((n) => n.target.map(String).join(" ")).join(" | ")}`,
  );
}

describe(`the deck of ${LESSON} in the projector theme`, () => {
  let open: Watched;
  beforeAll(async () => {
    open = await openContext({ viewport: { width: 1280, height: 720 } });
  });
  afterAll(async () => {
    await open.close();
  });

  it("the title slide, a 3D widget's slide and the overview have no axe violation (WCAG 2.2 AA)", async () => {
    const { page } = open;
    const path = withQuery(requirePage(LESSON), "present&theme=projector");
    await gotoReady(page, path);
    expect(await violations(page), "title slide").toEqual([]);
    const slide = await page.evaluate(
      () => document.getElementById("slerp-quarter")?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
    );
    await gotoReady(page, `${path}#${slide}`);
    expect(
      await page.locator(".slide.is-current slerp-sphere.widget-ready").count(),
      "the widget is shown",
    ).toBe(1);
    expect(await violations(page), `slide ${slide}`).toEqual([]);
    await page.keyboard.press("o");
    await page.waitForSelector("#deck-overview[open]");
    expect(await violations(page), "overview").toEqual([]);
  });

  it("the presenter view has no axe violation", async () => {
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), "presenter&theme=projector"));
    expect(await violations(page)).toEqual([]);
  });
});

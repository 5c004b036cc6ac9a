/**
 * Screenshots of every page and of presentation mode, kept in test-results/screenshots/ for
 * a human to look at. What a test can check is that each shows something: a blank frame
 * is the commonest way a page breaks in a browser and nowhere else.
 */
import { mkdirSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { afterEach, describe, expect, inject, it } from "vitest";
import { gotoSettled, openContext, type Watched } from "./support/browser";
import { decodePng, distinctColours } from "./support/png";
import { lessonPages, withQuery } from "./support/site";

// Vitest runs from the project root, where .gitignore already leaves test-results/ out.
const OUT = resolve("test-results", "screenshots");
mkdirSync(OUT, { recursive: true });

const fileName = (path: string, suffix: string) =>
  `${path.replace(/\.html$/u, "").replace(/[^\w-]+/gu, "_")}-${suffix}.png`;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

function save(png: Buffer, name: string): number {
  writeFileSync(join(OUT, name), png);
  return distinctColours(decodePng(png), 16);
}

describe("screenshots in test-results/screenshots/", () => {
  it.each(inject("pages"))("%s at 1280×800 shows something", async (path) => {
    open = await openContext({ viewport: { width: 1280, height: 800 } });
    await gotoSettled(open.page, path);
    const colours = save(await open.page.screenshot(), fileName(path, "1280x800"));
    expect(colours, "distinct colours").toBeGreaterThan(2);
  });

  const sizes = [
    { width: 1280, height: 720 },
    { width: 1920, height: 1080 },
  ];
  describe.each(sizes)("presentation mode at $width×$height", (viewport) => {
    it.each(lessonPages())("%s: the first slide and the first slide with a widget", async (path) => {
      open = await openContext({ viewport });
      const { page } = open;
      await gotoSettled(page, withQuery(path, "present"));
      const size = `${viewport.width}x${viewport.height}`;
      expect(save(await page.screenshot(), fileName(path, `present-first-${size}`))).toBeGreaterThan(2);
      const widgetSection = await page.evaluate(
        () =>
          [...document.querySelectorAll("section.lesson-section")].find((s) =>
            [...s.querySelectorAll("*")].some((e) => e.localName.includes("-")),
          )?.id,
      );
      if (widgetSection === undefined) return;
      // Away first: the same URL with another hash would not reload, and a fresh load of
      // ?present#id is what a lecturer's bookmark does.
      await page.goto("about:blank");
      await gotoSettled(page, withQuery(path, "present") + `#${widgetSection}`);
      expect(await page.evaluate(() => location.hash), "the slide shown").toBe(`#${widgetSection}`);
      expect(save(await page.screenshot(), fileName(path, `present-widget-${size}`))).toBeGreaterThan(2);
    });
  });
});

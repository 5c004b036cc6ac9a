/**
 * Screenshots of presentation mode, kept in test-results/screenshots/ for a human to look at
 * (every page at 1280×800 is shot by pages.e2e.ts, on the load it shares). What a test can
 * check is that each shows something: a blank frame
 * is the commonest way a page breaks in a browser and nowhere else.
 */
import { afterEach, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./support/browser";
import { saveScreenshot as save, screenshotName as fileName } from "./support/screenshots";
import { lessonPages, withQuery } from "./support/site";
import { gotoReady } from "./support/settle";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

describe("screenshots in test-results/screenshots/", () => {
  // Every page at 1280×800 is shot in pages.e2e.ts, on the load its other checks share.

  const sizes = [
    { width: 1280, height: 720 },
    { width: 1920, height: 1080 },
  ];
  describe.each(sizes)("presentation mode at $width×$height", (viewport) => {
    it.each(lessonPages())("%s: the first slide and the first slide with a widget", async (path) => {
      open = await openContext({ viewport });
      const { page } = open;
      await gotoReady(page, withQuery(path, "present"));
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
      await gotoReady(page, withQuery(path, "present") + `#${widgetSection}`);
      expect(await page.evaluate(() => location.hash), "the slide shown").toBe(`#${widgetSection}`);
      expect(save(await page.screenshot(), fileName(path, `present-widget-${size}`))).toBeGreaterThan(2);
    });
  });
});

/**
 * Embed mode: how a lesson or a single widget sits inside an LMS's iframe, and the height
 * message that lets Canvas size that iframe.
 */
import { readFileSync } from "node:fs";
import { createServer } from "node:http";
import type { AddressInfo } from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { WIDGETS } from "../../src/core/schema";
import { guideHeights } from "../content/guide-heights";
import { gotoSettled, openContext, site, undefinedElements, type Watched } from "./support/browser";
import { ALGEBRA_LESSON, isBuilt, NOT_BUILT, requirePage, withQuery } from "./support/site";

let open: Watched | undefined;
let lmsClose: (() => Promise<void>) | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
  await lmsClose?.();
  lmsClose = undefined;
});

const CHROME = ["header.site-header", "nav.toc", "nav.pager", "footer.site-footer", ".skip-link"];

describe("embed mode", () => {
  it("?embed hides the header, table of contents, pager and footer, and keeps the lesson", async () => {
    open = await openContext();
    const { page } = open;
    await gotoSettled(page, withQuery(requirePage(ALGEBRA_LESSON), "embed"));
    expect(await page.evaluate(() => document.documentElement.classList.contains("embedded"))).toBe(true);
    const shown = await page.evaluate(
      (selectors) =>
        selectors.filter((s) =>
          [...document.querySelectorAll(s)].some((e) => e.checkVisibility({ visibilityProperty: true })),
        ),
      CHROME.filter((s) => s !== ".skip-link"),
    );
    expect(shown, "site chrome still visible").toEqual([]);
    expect(await page.locator("section.lesson-section").first().isVisible()).toBe(true);
    expect(open.errors()).toEqual([]);
  });

  it("posts lti.frameResize with its height to the parent page, and again when it changes", async () => {
    open = await openContext();
    const { page } = open;
    const lesson = site(withQuery(requirePage(ALGEBRA_LESSON), "embed"));
    const html = `<!doctype html><title>LMS</title>
<iframe id="f" title="lesson" src="${lesson}" style="width:900px;height:300px;border:0"></iframe>
<script>
  window.messages = [];
  addEventListener("message", (e) => { window.messages.push({ origin: e.origin, data: e.data }); });
</script>`;
    // The parent on an origin of its own, as an LMS is. A real server on the loopback
    // interface, not a routed fake: Chromium's Local Network Access checks refuse a frame on
    // 127.0.0.1 inside a page whose address it does not know.
    const lms = createServer((_req, res) => {
      res.writeHead(200, { "content-type": "text/html; charset=utf-8" });
      res.end(html);
    });
    await new Promise<void>((resolve) => lms.listen(0, "127.0.0.1", resolve));
    const parent = `http://127.0.0.1:${(lms.address() as AddressInfo).port}/courses/1/pages/rotations`;
    lmsClose = () =>
      new Promise<void>((resolve) =>
        lms.close(() => {
          resolve();
        }),
      );
    await page.route(parent, (route) => route.continue());
    await page.goto(parent);
    const frame = page.frameLocator("#f");
    await frame.locator("section.lesson-section").first().waitFor();

    type Message = { origin: string; data: unknown };
    const heights = async (): Promise<number[]> =>
      (await page.evaluate(() => (window as unknown as { messages: Message[] }).messages)).flatMap((m) => {
        if (typeof m.data !== "string") return [];
        try {
          const parsed = JSON.parse(m.data) as { subject?: unknown; height?: unknown };
          return parsed.subject === "lti.frameResize" && typeof parsed.height === "number"
            ? [parsed.height]
            : [];
        } catch {
          return [];
        }
      });
    const contentHeight = () =>
      frame
        .locator("html")
        .evaluate(() => Math.max(document.documentElement.scrollHeight, document.body.scrollHeight));

    await expect.poll(heights, { timeout: 10_000 }).not.toEqual([]);
    const wide = await contentHeight();
    const first = (await heights()).at(-1)!;
    expect(first, `height posted vs the page's ${wide}px`).toBeGreaterThan(wide * 0.9);
    expect(first).toBeLessThan(wide * 1.1 + 50);

    // Narrower: the text wraps onto more lines, the page grows, and the LMS must hear of it.
    await page.locator("#f").evaluate((f) => {
      (f as HTMLIFrameElement).style.width = "420px";
    });
    await expect.poll(async () => (await heights()).at(-1), { timeout: 10_000 }).not.toBe(first);
    const narrow = await contentHeight();
    const last = (await heights()).at(-1)!;
    expect(last, `height posted vs the page's ${narrow}px`).toBeGreaterThan(narrow * 0.9);
    expect(last).toBeLessThan(narrow * 1.1 + 50);
    expect(open.errors()).toEqual([]);
  });
});

describe("embed.html?widget=NAME", () => {
  it.each(Object.keys(WIDGETS))(
    "shows the %s widget alone, without the site chrome, defined or saying it is not built yet",
    async (name) => {
      open = await openContext();
      const { page } = open;
      await gotoSettled(page, `${requirePage("embed.html")}?widget=${name}`);
      const facts = await page.evaluate(
        ({ name, chrome, widgets }) => ({
          count: document.querySelectorAll(name).length,
          others: widgets.filter((w) => w !== name && document.querySelector(w)),
          sections: document.querySelectorAll("section.lesson-section").length,
          chrome: chrome.filter((s) => [...document.querySelectorAll(s)].some((e) => e.checkVisibility())),
          visible: document.querySelector(name)?.checkVisibility() ?? false,
        }),
        { name, chrome: CHROME.filter((s) => s !== ".skip-link"), widgets: Object.keys(WIDGETS) },
      );
      expect(facts).toEqual({ count: 1, others: [], sections: 0, chrome: [], visible: true });
      if (isBuilt(name)) {
        expect(await undefinedElements(page), "widget modules not loaded").toEqual([]);
      } else {
        expect(await page.locator(name).innerText(), "an unbuilt widget says so").toMatch(NOT_BUILT);
      }
      expect(open.errors()).toEqual([]);
    },
  );
});

describe("embed.html?widget=NAME in a frame of the embed guide's height", () => {
  const guide = readFileSync(new URL("../../src/content/pages/embed-guide.md", import.meta.url), "utf8");
  const heights = guideHeights(guide);

  it.each([...heights].filter(([name]) => isBuilt(name)))(
    "%s fits a frame 800 px wide and %i px tall: nothing scrolls inside, and the wheel moves the LMS page",
    async (name, height) => {
      open = await openContext();
      const { page } = open;
      const src = site(`${requirePage("embed.html")}?widget=${name}`);
      // An LMS page much taller than the window, the frame at its top.
      const html = `<!doctype html><title>LMS</title><body style="margin:0">
<iframe id="f" title="widget" src="${src}" style="display:block;width:800px;height:${height}px;border:0"></iframe>
<div style="height:4000px"></div></body>`;
      const lms = createServer((_req, res) => {
        res.writeHead(200, { "content-type": "text/html; charset=utf-8" });
        res.end(html);
      });
      await new Promise<void>((resolve) => lms.listen(0, "127.0.0.1", resolve));
      const parent = `http://127.0.0.1:${(lms.address() as AddressInfo).port}/course/view`;
      lmsClose = () =>
        new Promise<void>((resolve) =>
          lms.close(() => {
            resolve();
          }),
        );
      await page.setViewportSize({ width: 1000, height: 700 });
      await page.route(parent, (route) => route.continue());
      await page.goto(parent);
      const frame = page.frameLocator("#f");
      await frame.locator(name).waitFor();
      await expect
        .poll(() => frame.locator(name).evaluate((e) => e.matches(":defined")), { timeout: 15_000 })
        .toBe(true);
      // Settled: the same height twice, half a second apart (a 3D view sizes itself once loaded).
      const measure = (): Promise<number> =>
        frame
          .locator("html")
          .evaluate(() => Math.max(document.documentElement.scrollHeight, document.body.scrollHeight));
      let before = -1;
      await expect
        .poll(
          async () => {
            const now = await measure();
            const same = now === before;
            before = now;
            return same;
          },
          { timeout: 15_000, interval: 500 },
        )
        .toBe(true);
      expect(before, `${name} needs ${before}px`).toBeLessThanOrEqual(height);
      // The wheel over the frame, away from any 3D view's canvas, goes to the LMS page.
      await page.mouse.move(790, 10);
      await page.mouse.wheel(0, 300);
      await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(0);
      expect(await frame.locator("html").evaluate(() => window.scrollY)).toBe(0);
      expect(open.errors()).toEqual([]);
    },
  );
});

/**
 * 3D views that always come back (issue 17). Chromium keeps about 16 live WebGL contexts and
 * evicts the oldest beyond that, for good: an evicted context never gets
 * webglcontextrestored. Other tabs, a second lesson or another page's canvases all count.
 * So a view must make a new context when it is next on screen, and a page must not hold more
 * contexts than the views near the reader need.
 *
 * Cheap on purpose: one page for the eviction, and one context with a tab per lesson.
 */
import type { Page } from "playwright-core";
import { afterAll, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { decodePng, distinctColours } from "./support/png";
import { lessonPages, requirePage } from "./support/site";

/** The lesson with the most views: two rotate-vector, compose-order (two views), axis-angle. */
const LESSON = "lessons/04-rotating-vectors.html";
/** How long a view may take to draw once scrolled to: a new context and three.js's programs. */
const DRAW_WITHIN_MS = 15_000;

/**
 * Scrolls to the view of index `i` (in page order, by the stage that holds it) and waits until
 * its canvas shows a picture: more than one colour. False when it never does.
 */
async function drawsWhenShown(page: Page, i: number): Promise<boolean> {
  const stage = page.locator(":is(.scene-canvas, .scene-notice) >> xpath=..").nth(i);
  await stage.scrollIntoViewIfNeeded();
  const deadline = Date.now() + DRAW_WITHIN_MS;
  while (Date.now() < deadline) {
    // Drawing means no notice in its place and a canvas not hidden (a lost view keeps its
    // canvas element, and may keep its last picture in it).
    const canvas = stage.locator(".scene-canvas:not([hidden])").first();
    const noticeShown = await stage.locator(".scene-notice:not([hidden])").count();
    if (noticeShown === 0 && (await canvas.count()) > 0 && (await canvas.isVisible())) {
      const png = await canvas.screenshot({ animations: "disabled" }).catch(() => undefined);
      if (png && distinctColours(decodePng(png), 2) > 1) return true;
    }
    await page.waitForTimeout(250);
  }
  return false;
}

async function stagesOf(page: Page): Promise<number> {
  return page.locator(":is(.scene-canvas, .scene-notice) >> xpath=..").count();
}

describe("3D views whose WebGL context is taken", () => {
  let open: Watched | undefined;
  afterAll(async () => {
    await open?.close();
  });

  it("draw again after 16 other contexts evicted theirs, once those are freed and the reader scrolls back", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const total = await stagesOf(page);
    expect(total, "3D views on the lesson").toBeGreaterThanOrEqual(4);
    for (let i = 0; i < total; i++)
      expect(await drawsWhenShown(page, i), `view ${i + 1} draws at first`).toBe(true);

    // 16 contexts of another page's canvases, each drawn into: the browser evicts the oldest.
    const evicted = await page.evaluate(async () => {
      const ours = [...document.querySelectorAll<HTMLCanvasElement>(".scene-canvas")];
      const extra: (WebGL2RenderingContext | undefined)[] = [];
      for (let i = 0; i < 16; i++) {
        const gl = document.createElement("canvas").getContext("webgl2");
        if (!gl) break;
        gl.clearColor(1, 0, 0, 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.finish();
        extra.push(gl);
      }
      await new Promise((r) => setTimeout(r, 200));
      const made = extra.length;
      // Freed with WEBGL_lose_context, as a page that is done with a canvas frees it.
      for (const gl of extra) gl?.getExtension("WEBGL_lose_context")?.loseContext();
      extra.length = 0;
      return { made, ours: ours.length };
    });
    expect(evicted.made).toBe(16);
    await page.waitForTimeout(500);

    let drewAgain = 0;
    const failed: number[] = [];
    for (let i = total - 1; i >= 0; i--) {
      if (await drawsWhenShown(page, i)) drewAgain++;
      else failed.push(i + 1);
    }
    console.log(`contexts: after eviction, ${drewAgain} of ${total} views drew again`);
    expect(failed, "views that never drew again").toEqual([]);
    expect(await page.locator(".scene-notice:visible").count(), "lost-context notices still shown").toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it("every lesson open in its own tab of one browser: each view draws when shown", async () => {
    await open?.close();
    open = await openContext();
    const { context } = open;
    const lessons = lessonPages();
    const tabs: Page[] = [open.page];
    for (let i = 1; i < lessons.length; i++) tabs.push(await context.newPage());
    // All tabs loaded, and every widget of each woken, before any is looked at again.
    for (const [i, path] of lessons.entries()) await gotoReady(tabs[i]!, path);
    const failed: string[] = [];
    let views = 0;
    for (const [i, path] of lessons.entries()) {
      const page = tabs[i]!;
      await page.bringToFront();
      const total = await stagesOf(page);
      views += total;
      for (let v = 0; v < total; v++)
        if (!(await drawsWhenShown(page, v))) failed.push(`${path}: view ${v + 1}`);
    }
    console.log(`contexts: ${views - failed.length} of ${views} views drew in ${lessons.length} tabs`);
    expect(views, "3D views in all lessons").toBeGreaterThan(16);
    expect(failed).toEqual([]);
    expect(open.errors()).toEqual([]);
  });
});

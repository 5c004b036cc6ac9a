/**
 * The course on a phone (390 × 844, touch, coarse pointer), each lesson loaded once:
 * - a one-finger vertical swipe that starts on the middle of any 3D view scrolls the page (the
 *   view rests until tapped, as an embedded map does), and after a tap the same swipe turns
 *   the view instead;
 * - every touch target of the widgets and of the page chrome is at least 44 × 44 CSS px;
 * - no widget is taller than about two screens (1700 px): secondary panels are folded.
 * The figures are printed, for the issue's closing note.
 */
import type { CDPSession, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { openContext, scrollSettled, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { lessonPages } from "./support/site";

const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true } as const;
/** WCAG 2.5.5 (AAA) and Apple's and Google's guides: a fingertip's worth of CSS px. */
const TARGET = 44;
/** About two phone screens. */
const MAX_HEIGHT = 1700;
const SWIPE = 400;
/** The finger's slop is taken off a swipe before the page moves; 300 of 400 px leaves room for it. */
const MIN_SCROLL = 300;
/** Where the tap is tried: slerp-sphere, whose drag turns the view. */
const TAP_LESSON = "lessons/07-interpolation.html";

let open: Watched | undefined;
let cdp: CDPSession | undefined;
const figures: string[] = [];

beforeAll(async () => {
  open = await openContext(PHONE);
  cdp = await open.context.newCDPSession(open.page);
});

afterAll(async () => {
  console.log(figures.join("\n"));
  await open?.close();
});

function session(): { page: Page; cdp: CDPSession; watched: Watched } {
  if (!open || !cdp) throw new Error("no browser");
  return { page: open.page, cdp, watched: open };
}

interface View {
  readonly name: string;
  readonly x: number;
  readonly y: number;
}

/** Brings the `index`th visible 3D view to the middle of the screen; its centre in viewport px. */
function centreView(page: Page, index: number): Promise<View & { room: number }> {
  return page.evaluate((i) => {
    const canvases = [...document.querySelectorAll<HTMLCanvasElement>("canvas.scene-canvas")].filter(
      (c) => c.getClientRects().length > 0,
    );
    const canvas = canvases[i];
    if (!canvas) throw new Error(`no view ${i}`);
    const stage = canvas.parentElement ?? canvas;
    stage.scrollIntoView({ block: "center", behavior: "instant" });
    const r = stage.getBoundingClientRect();
    const host = stage.closest(".widget");
    const scroller = document.scrollingElement ?? document.documentElement;
    return {
      name: `${host?.id ?? "?"} .${stage.classList[0] ?? "?"}`,
      x: r.left + r.width / 2,
      y: r.top + r.height / 2,
      room: scroller.scrollHeight - innerHeight - scrollY,
    };
  }, index);
}

function countViews(page: Page): Promise<number> {
  return page.evaluate(
    () =>
      [...document.querySelectorAll("canvas.scene-canvas")].filter((c) => c.getClientRects().length > 0)
        .length,
  );
}

/**
 * A one-finger swipe of `dy` px from `at`, as raw touch events: the browser's own gesture
 * code turns them into a scroll, honouring touch-action, as it does a finger's. (CDP's
 * Input.synthesizeScrollGesture with gestureSourceType "touch" would say the same in fewer
 * lines, but this headless Chromium 156 scrolls 0 px for it even on a plain long page, while
 * its "mouse" kind scrolls 400: it cannot tell a trapped view from a free one.) The finger
 * rests at the end before it lifts, so that no fling adds to the distance.
 */
async function swipe(page: Page, c: CDPSession, at: { x: number; y: number }, dy: number): Promise<number> {
  const before = await page.evaluate(() => scrollY);
  const touch = (
    type: "touchStart" | "touchMove" | "touchEnd",
    points: { x: number; y: number }[],
  ): Promise<unknown> => c.send("Input.dispatchTouchEvent", { type, touchPoints: points });
  const x = Math.round(at.x);
  const y = Math.round(at.y);
  await touch("touchStart", [{ x, y }]);
  const steps = 16;
  for (let n = 1; n <= steps; n++) await touch("touchMove", [{ x, y: Math.round(y + (dy * n) / steps) }]);
  for (let n = 0; n < 3; n++) {
    await touch("touchMove", [{ x, y: y + dy }]);
    await page.waitForTimeout(40);
  }
  await touch("touchEnd", []);
  await scrollSettled(page);
  return (await page.evaluate(() => scrollY)) - before;
}

interface Small {
  readonly what: string;
  readonly width: number;
  readonly height: number;
}

/**
 * Every visible, enabled touch target of the widgets and the page chrome smaller than TARGET
 * in either direction. A checkbox or radio is measured with its label (see below). Links inside paragraphs and list items of the lesson's own
 * prose are left out: WCAG 2.5.8 excepts a target in a sentence, whose size the line of text
 * sets.
 */
function smallTargets(page: Page, target: number): Promise<{ small: Small[]; count: number; least: Small }> {
  return page.evaluate((min) => {
    const selector =
      'button, a[href], input:not([type="hidden"]), select, textarea, summary, [role="button"], [tabindex]:not([tabindex="-1"])';
    const small: Small[] = [];
    let least: Small = { what: "none", width: Infinity, height: Infinity };
    let count = 0;
    const describe = (el: Element): string => {
      const host = el.closest(".widget");
      const text = (el.textContent || el.getAttribute("aria-label") || el.getAttribute("name") || "")
        .replace(/\s+/gu, " ")
        .trim()
        .slice(0, 30);
      const cls = typeof el.className === "string" && el.className ? `.${el.className.split(" ")[0]}` : "";
      return `${host ? `#${host.id} ` : ""}${el.localName}${cls}${el instanceof HTMLInputElement ? `[${el.type}]` : ""} "${text}"`;
    };
    for (const el of document.querySelectorAll<HTMLElement>(selector)) {
      if (el.getClientRects().length === 0) continue;
      if (el.closest("[inert], [aria-hidden='true']")) continue;
      if ((el as HTMLButtonElement).disabled) continue;
      const style = getComputedStyle(el);
      if (style.visibility === "hidden") continue;
      const inWidget = el.closest(".widget") !== null;
      if (
        el.localName === "a" &&
        !inWidget &&
        el.closest("main p, main li, main td, main figcaption, main blockquote")
      )
        continue;
      // A checkbox or radio is hit through its label too: the target is the box that holds
      // both (the label that wraps it, or the row the two sit in).
      let box: Element = el;
      if (el instanceof HTMLInputElement && (el.type === "checkbox" || el.type === "radio")) {
        const labels = [...(el.labels ?? [])];
        let holder: Element | null = el;
        while (holder && !labels.every((l) => holder?.contains(l))) holder = holder.parentElement;
        if (holder && labels.length > 0) box = holder;
      }
      const r = box.getBoundingClientRect();
      // A skip link waits off screen until it has the focus; a 1-px visually hidden input is its label's.
      if (r.right <= 0 || r.bottom <= -scrollY || r.width <= 1 || r.height <= 1) continue;
      count++;
      const found = {
        what: describe(el),
        width: Math.round(r.width * 10) / 10,
        height: Math.round(r.height * 10) / 10,
      };
      if (Math.min(r.width, r.height) < Math.min(least.width, least.height)) least = found;
      if (r.width < min - 0.01 || r.height < min - 0.01) small.push(found);
    }
    return { small, count, least };
  }, target);
}

function widgetHeights(page: Page): Promise<{ id: string; height: number }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>(".widget")]
      .filter((w) => w.parentElement?.closest(".widget") === null)
      .map((w) => ({ id: `${w.localName}#${w.id}`, height: Math.round(w.getBoundingClientRect().height) })),
  );
}

/**
 * After a tap, the same swipe over the first view turns it and leaves the page where it
 * was; a tap beside it puts it back to rest, and the page scrolls over it again.
 */
async function tapThenSwipe(page: Page, c: CDPSession): Promise<void> {
  const view = await centreView(page, 0);
  const stage = page.locator("canvas.scene-canvas").first().locator("xpath=..");
  const hint = stage.locator(".scene-hint");
  expect(await hint.isVisible(), "the resting view's hint").toBe(true);
  expect(await hint.textContent()).toBe("Tap to turn");
  await page.touchscreen.tap(view.x, view.y);
  expect(await hint.isVisible(), "the hint once tapped").toBe(false);
  const before = await stage.screenshot();
  const moved = await swipe(page, c, view, view.room > SWIPE + 50 ? -SWIPE : SWIPE);
  figures.push(`after a tap, ${view.name} swipe scroll px: ${moved}`);
  expect(Math.abs(moved), "the page does not scroll under an active view").toBeLessThan(2);
  const after = await stage.screenshot();
  expect(after.equals(before), "the picture turned").toBe(false);
  // A tap beside the stage, in the page's margin, puts it back to rest.
  await page.touchscreen.tap(4, view.y);
  expect(await hint.isVisible(), "the hint back after a tap elsewhere").toBe(true);
  const again = await centreView(page, 0);
  expect(
    Math.abs(await swipe(page, c, again, again.room > SWIPE + 50 ? -SWIPE : SWIPE)),
  ).toBeGreaterThanOrEqual(MIN_SCROLL);
}

/**
 * Two fingers on a resting view (the second one): the view is meant at once, as on an
 * embedded map. The page stays where it was and the picture turns.
 */
async function twoFingers(page: Page, c: CDPSession): Promise<void> {
  const view = await centreView(page, 1);
  const stage = page.locator("canvas.scene-canvas").nth(1).locator("xpath=..");
  expect(await stage.getAttribute("data-touch")).toBe("resting");
  const before = await stage.screenshot();
  const scrolled = await page.evaluate(() => scrollY);
  const touch = (type: "touchStart" | "touchMove" | "touchEnd", dy: number): Promise<unknown> =>
    c.send("Input.dispatchTouchEvent", {
      type,
      touchPoints:
        type === "touchEnd"
          ? []
          : [
              { x: Math.round(view.x - 45), y: Math.round(view.y + dy), id: 0 },
              { x: Math.round(view.x + 45), y: Math.round(view.y + dy), id: 1 },
            ],
    });
  await touch("touchStart", 0);
  for (let n = 1; n <= 12; n++) await touch("touchMove", -12 * n);
  await touch("touchEnd", 0);
  await scrollSettled(page);
  const moved = (await page.evaluate(() => scrollY)) - scrolled;
  figures.push(`two fingers on ${view.name}: scroll px ${moved}`);
  expect(Math.abs(moved), "two fingers do not scroll the page").toBeLessThan(2);
  expect(await stage.getAttribute("data-touch")).toBe("active");
  expect((await stage.screenshot()).equals(before), "two fingers turned the picture").toBe(false);
}

describe("on a phone, 390 × 844, touch", () => {
  for (const lesson of lessonPages()) {
    const tapped = lesson === TAP_LESSON ? " (and after a tap or with two fingers, turn the view)" : "";
    it(`${lesson}: swipes over the 3D views scroll${tapped}, targets are 44 px, widgets fit two screens`, async () => {
      const { page, cdp: c, watched } = session();
      watched.clear();
      await gotoReady(page, lesson);
      expect(await page.evaluate(() => matchMedia("(pointer: coarse)").matches), "a coarse pointer").toBe(
        true,
      );

      const heights = await widgetHeights(page);
      const tall = heights.filter((h) => h.height > MAX_HEIGHT);
      const tallest = heights.reduce((a, b) => (b.height > a.height ? b : a), { id: "none", height: 0 });
      figures.push(`${lesson} tallest widget: ${tallest.id} ${tallest.height} px`);

      const targets = await smallTargets(page, TARGET);
      figures.push(
        `${lesson} targets: ${targets.count}, smallest ${targets.least.what} ${targets.least.width}×${targets.least.height}`,
        ...targets.small.map((t) => `  small: ${t.what} ${t.width}×${t.height}`),
      );

      const views = await countViews(page);
      const scrolls: string[] = [];
      const stuck: string[] = [];
      for (let i = 0; i < views; i++) {
        const view = await centreView(page, i);
        // Near the end of the page there may be no room left below: swipe the other way.
        const dy = view.room > SWIPE + 50 ? -SWIPE : SWIPE;
        const moved = Math.abs(await swipe(page, c, view, dy));
        scrolls.push(`${view.name} ${moved}`);
        if (moved < MIN_SCROLL) stuck.push(`${view.name}: ${moved} px`);
      }
      figures.push(`${lesson} swipe scroll px per view: ${scrolls.join(", ") || "no 3D view"}`);
      // On one widget, on the page already loaded: a tapped view takes the finger.
      if (lesson === TAP_LESSON) {
        await tapThenSwipe(page, c);
        await twoFingers(page, c);
      }

      expect(tall, `widgets taller than ${MAX_HEIGHT} px`).toEqual([]);
      expect(targets.small, `targets under ${TARGET}×${TARGET} px`).toEqual([]);
      expect(stuck, "3D views a swipe did not scroll the page over").toEqual([]);
      expect(watched.errors()).toEqual([]);
    });
  }
});

/**
 * Screenshots kept in test-results/screenshots/ for a human to look at, and the one fact a
 * test can check of each: that it shows something (a blank frame is the commonest way a page
 * breaks in a browser and nowhere else).
 */
import { mkdirSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import type { Page } from "playwright-core";
import { expect } from "vitest";
import { nextFrames, openContext } from "./browser";
import { decodePng, distinctColours } from "./png";
import { gotoReady } from "./settle";
import { requirePage, withQuery } from "./site";

// Vitest runs from the project root, where .gitignore already leaves test-results/ out.
export const SCREENSHOTS = resolve("test-results", "screenshots");

/** "lessons/02-quaternion-algebra.html", "present-first-1280x720" → "lessons_02-quaternion-algebra-present-first-1280x720.png". */
export function screenshotName(path: string, suffix: string): string {
  return `${path.replace(/\.html$/u, "").replace(/[^\w-]+/gu, "_")}-${suffix}.png`;
}

/** Saves a screenshot under test-results/screenshots/ and returns how many colours it shows (at most 16 counted). */
export function saveScreenshot(png: Buffer, name: string): number {
  mkdirSync(SCREENSHOTS, { recursive: true });
  writeFileSync(join(SCREENSHOTS, name), png);
  return distinctColours(decodePng(png), 16);
}

/**
 * True under `npm run screenshots`. The tests that only take pictures for a human to look at
 * (each widget's "looks right", assert nothing a test could check) run there and are skipped
 * by `npm test`, where they spent minutes of every CI run proving nothing.
 */
export const takingScreenshots = process.env.E2E_SCREENSHOTS === "1";

export interface Viewport {
  readonly width: number;
  readonly height: number;
}

const DESK: Viewport = { width: 1280, height: 800 };
const PHONE: Viewport = { width: 390, height: 844 };

/** One picture of a widget: on `lesson` with `query`, at `viewport` (1280×800 if not given). */
export interface WidgetShot {
  readonly name: string;
  readonly lesson: string;
  readonly id: string;
  readonly query: string;
  readonly viewport?: Viewport;
  /** After the load, before the picture: wait for what the widget draws, or bring it to a state. */
  readonly prepare?: (page: Page) => Promise<void>;
}

/** The widget in the light, dark and projector themes and on a phone, named with `prefix`. */
export function themeShots(lesson: string, id: string, prefix = ""): WidgetShot[] {
  return [
    { name: `${prefix}light`, lesson, id, query: "theme=light" },
    { name: `${prefix}dark`, lesson, id, query: "theme=dark" },
    { name: `${prefix}projector`, lesson, id, query: "theme=projector" },
    { name: `${prefix}phone`, lesson, id, query: "theme=light", viewport: PHONE },
  ];
}

/** Each shot on a page of its own, the widget alone, into `dir/<name>.png`: each must show something. */
export async function shootWidgets(dir: string, shots: readonly WidgetShot[]): Promise<void> {
  mkdirSync(dir, { recursive: true });
  for (const s of shots) {
    const open = await openContext({ viewport: s.viewport ?? DESK });
    try {
      await gotoReady(open.page, withQuery(requirePage(s.lesson), s.query));
      await s.prepare?.(open.page);
      const w = open.page.locator(`[id="${s.id}"]`);
      await w.scrollIntoViewIfNeeded();
      await nextFrames(open.page, 3);
      const png = await w.screenshot();
      writeFileSync(join(dir, `${s.name}.png`), png);
      expect(distinctColours(decodePng(png), 16), `colours in ${s.name}`).toBeGreaterThan(2);
    } finally {
      await open.close();
    }
  }
}

/**
 * Presentation mode at 1280×720 opened on `hash`: the slide as it first shows, in
 * `dir/<name>-section.png`, then with the widget `id` scrolled to, in `dir/<name>.png`.
 */
export async function shootPresenting(
  dir: string,
  name: string,
  lesson: string,
  hash: string,
  id: string,
  prepare?: (page: Page) => Promise<void>,
): Promise<void> {
  mkdirSync(dir, { recursive: true });
  const open = await openContext({ viewport: { width: 1280, height: 720 } });
  try {
    const { page } = open;
    await gotoReady(page, `${withQuery(requirePage(lesson), "present")}#${hash}`);
    // The slide's own scroll to its section is smooth: let it end.
    await page.waitForTimeout(800);
    writeFileSync(join(dir, `${name}-section.png`), await page.screenshot());
    await prepare?.(page);
    await page.locator(`[id="${id}"]`).scrollIntoViewIfNeeded();
    await nextFrames(page, 3);
    const png = await page.screenshot();
    writeFileSync(join(dir, `${name}.png`), png);
    expect(distinctColours(decodePng(png), 16), `colours in ${name}`).toBeGreaterThan(2);
    expect(open.errors()).toEqual([]);
  } finally {
    await open.close();
  }
}

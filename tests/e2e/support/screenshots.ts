/**
 * Screenshots kept in test-results/screenshots/ for a human to look at, and the one fact a
 * test can check of each: that it shows something (a blank frame is the commonest way a page
 * breaks in a browser and nowhere else).
 */
import { mkdirSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { decodePng, distinctColours } from "./png";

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

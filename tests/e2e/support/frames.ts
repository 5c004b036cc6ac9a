/**
 * The page's frame log (src/scene/frame-log.ts, `window.rotationsFrames`) as the tests read
 * it: which frames a view drew, and what they cost. Costs are printed, never asserted: a
 * loaded machine is slower, and a test must not fail for that (issue 13).
 */
import type { Page } from "playwright-core";

/** The JS time of each frame `frame:<view>` drew, oldest first. */
export function frameEntries(page: Page, view: string): Promise<number[]> {
  return page.evaluate(
    (n) => (window.rotationsFrames?.entries(`frame:${n}`) ?? []).map((e) => e.duration),
    view,
  );
}

/** The frames of `frame:<view>` with when each started and ended, oldest first. */
export function frameSpans(page: Page, view: string): Promise<{ start: number; end: number }[]> {
  return page.evaluate(
    (n) =>
      (window.rotationsFrames?.entries(`frame:${n}`) ?? []).map((e) => ({
        start: e.startTime,
        end: e.startTime + e.duration,
      })),
    view,
  );
}

/**
 * How many frames the views of a widget have drawn: every `frame:<name>` and
 * `frame:<name>-…` (gimbal-lock's comparison is `frame:gimbal-lock-compare`).
 */
export function widgetFrameCount(page: Page, name: string): Promise<number> {
  return page.evaluate(
    (n) =>
      (window.rotationsFrames?.entries() ?? []).filter(
        (e) => e.name === `frame:${n}` || e.name.startsWith(`frame:${n}-`),
      ).length,
    name,
  );
}

/** Forgets the frames of `frame:<view>`, so that what follows counts from zero. */
export async function clearFrames(page: Page, view: string): Promise<void> {
  await page.evaluate((n) => {
    window.rotationsFrames?.clear(`frame:${n}`);
  }, view);
}

export interface FrameStats {
  readonly mean: number;
  readonly p95: number;
  readonly max: number;
}

export function frameStats(durations: readonly number[]): FrameStats {
  const sorted = [...durations].sort((a, b) => a - b);
  return {
    mean: durations.reduce((a, b) => a + b, 0) / durations.length,
    p95: sorted[Math.floor(sorted.length * 0.95)] ?? NaN,
    max: Math.max(...durations),
  };
}

/** One line for the log: "40 frames, mean 1.23 ms, p95 2.34 ms, max 3.45 ms". */
export function describeFrames(durations: readonly number[]): string {
  const s = frameStats(durations);
  return `${durations.length} frames, mean ${s.mean.toFixed(2)} ms, p95 ${s.p95.toFixed(2)} ms, max ${s.max.toFixed(2)} ms`;
}

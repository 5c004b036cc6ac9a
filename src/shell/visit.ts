/**
 * When a lesson counts as visited: once the student has spent real time on it, not when a
 * tab merely opened it. The page must have been visible for VISIT_AFTER_MS in total (a
 * hidden tab does not count), or the student has scrolled (themselves: not a link to the
 * last section) to the lesson's last section.
 * Then `visit(slug)` of progress.ts records it, once per page load.
 */
import { visit } from "../core/progress";
import { onUserScroll } from "../core/user-scroll";
import { isAtBottom } from "./follow";

export const VISIT_AFTER_MS = 10_000;

/** Time visible, summed over the periods the page was shown. Pure: the clock is passed in. */
export class VisibleClock {
  private total = 0;
  private since: number | undefined;

  constructor(visible: boolean, now: number) {
    if (visible) this.since = now;
  }

  setVisible(visible: boolean, now: number): void {
    if (visible && this.since === undefined) this.since = now;
    if (!visible && this.since !== undefined) {
      this.total += Math.max(0, now - this.since);
      this.since = undefined;
    }
  }

  elapsed(now: number): number {
    return this.total + (this.since === undefined ? 0 : Math.max(0, now - this.since));
  }

  get visible(): boolean {
    return this.since !== undefined;
  }
}

export function visitDue(visibleMs: number, reachedEnd: boolean): boolean {
  return reachedEnd || visibleMs >= VISIT_AFTER_MS;
}

export function setupVisit(slug: string, sections: readonly HTMLElement[]): void {
  if (slug === "") return;
  const shown = (): boolean => document.visibilityState === "visible";
  const clock = new VisibleClock(shown(), performance.now());
  let done = false;
  let timer: ReturnType<typeof setTimeout> | undefined;

  const finish = (): void => {
    if (done) return;
    done = true;
    if (timer !== undefined) clearTimeout(timer);
    document.removeEventListener("visibilitychange", onVisibility);
    visit(slug);
  };
  const arm = (): void => {
    if (timer !== undefined) clearTimeout(timer);
    timer = undefined;
    if (done || !clock.visible) return;
    const spent = clock.elapsed(performance.now());
    if (visitDue(spent, false)) finish();
    else timer = setTimeout(arm, VISIT_AFTER_MS - spent);
  };
  const onVisibility = (): void => {
    clock.setVisible(shown(), performance.now());
    arm();
  };
  const last = sections.at(-1);
  const onScroll = (): void => {
    const root = document.documentElement;
    // The last section's heading on screen after scrolling through, or the end of the page.
    const top = last?.getBoundingClientRect().top ?? Infinity;
    const reached =
      top < window.innerHeight * 0.75 || isAtBottom(window.scrollY, window.innerHeight, root.scrollHeight);
    if (visitDue(clock.elapsed(performance.now()), reached)) finish();
  };
  document.addEventListener("visibilitychange", onVisibility);
  onUserScroll(() => {
    if (!done) onScroll();
  });
  arm();
}

import { describe, expect, it } from "vitest";
import { VISIT_AFTER_MS, VisibleClock, visitDue } from "../../src/shell/visit";

describe("when a lesson counts as visited", () => {
  it("after ten seconds visible, or on reaching the end", () => {
    expect(VISIT_AFTER_MS).toBe(10_000);
    expect(visitDue(800, false)).toBe(false);
    expect(visitDue(10_000, false)).toBe(true);
    expect(visitDue(0, true)).toBe(true);
  });

  it("sums only the time the page was visible", () => {
    const clock = new VisibleClock(true, 0);
    clock.setVisible(false, 4000);
    expect(clock.elapsed(60_000)).toBe(4000);
    clock.setVisible(true, 60_000);
    expect(clock.elapsed(63_000)).toBe(7000);
    // Repeated events change nothing.
    clock.setVisible(true, 64_000);
    expect(clock.elapsed(66_000)).toBe(10_000);
  });

  it("starts at zero for a tab opened in the background", () => {
    const clock = new VisibleClock(false, 0);
    expect(clock.visible).toBe(false);
    expect(clock.elapsed(50_000)).toBe(0);
    clock.setVisible(true, 50_000);
    expect(clock.elapsed(51_000)).toBe(1000);
  });
});

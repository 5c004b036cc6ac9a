// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { LiveStatus } from "../../../src/widgets/kit/live";

/** Records every text the live region is given, with the fake clock's time. */
function watch(live: LiveStatus): { at: number; text: string }[] {
  const said: { at: number; text: string }[] = [];
  const element = live.element;
  const own = Object.getOwnPropertyDescriptor(Node.prototype, "textContent")!;
  Object.defineProperty(element, "textContent", {
    get: () => own.get!.call(element) as string,
    set: (text: string) => {
      said.push({ at: Date.now(), text });
      own.set!.call(element, text);
    },
  });
  return said;
}

describe("kit/live: what a screen reader hears", () => {
  beforeEach(() => {
    vi.useFakeTimers({ now: 0 });
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  it("during Play (a change every frame for 6 s) says at most one message every 2 s", () => {
    let t = 0;
    const live = new LiveStatus(() => [
      `The nose points ${t < 3000 ? "up" : "down"}.`,
      `t is ${Math.floor(t / 1000)}.`,
    ]);
    const said = watch(live);
    for (t = 0; t <= 6000; t += 16) {
      live.changed();
      vi.advanceTimersByTime(16);
    }
    vi.advanceTimersByTime(3000);
    expect(said.length).toBeGreaterThan(0);
    expect(said.length).toBeLessThanOrEqual(4);
    for (let i = 1; i < said.length; i++) expect(said[i]!.at - said[i - 1]!.at).toBeGreaterThanOrEqual(2000);
  });

  it("says only the sentences that changed, once the change settles", () => {
    let angle = "a quarter turn";
    const live = new LiveStatus(() => ["The axis is vertical.", `The turn is ${angle}.`]);
    const said = watch(live);
    live.changed();
    vi.advanceTimersByTime(800);
    expect(said.map((s) => s.text)).toEqual(["The axis is vertical. The turn is a quarter turn."]);
    angle = "a half turn";
    live.changed();
    vi.advanceTimersByTime(100);
    // Not yet: a drag goes on, and an announcement waits for it to settle (and 2 s after the last).
    expect(said).toHaveLength(1);
    vi.advanceTimersByTime(2500);
    expect(said.map((s) => s.text)).toEqual([
      "The axis is vertical. The turn is a quarter turn.",
      "The turn is a half turn.",
    ]);
    // A change that leaves every sentence as it was says nothing.
    live.changed();
    vi.advanceTimersByTime(5000);
    expect(said).toHaveLength(2);
  });

  it("says a settled change soon after the pointer or key is released", () => {
    let n = 0;
    const live = new LiveStatus(() => [`Step ${n}.`]);
    const said = watch(live);
    n = 1;
    live.changed();
    vi.advanceTimersByTime(50);
    live.released();
    vi.advanceTimersByTime(200);
    expect(said.map((s) => s.text)).toEqual(["Step 1."]);
  });

  it("says an answer at once, and does not repeat the state it leaves", () => {
    const live = new LiveStatus(() => ["Solved."]);
    const said = watch(live);
    live.changed();
    live.announce("2 of 2 right.");
    vi.advanceTimersByTime(5000);
    expect(said.map((s) => s.text)).toEqual(["2 of 2 right."]);
  });
});

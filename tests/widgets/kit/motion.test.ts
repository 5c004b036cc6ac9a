// @vitest-environment happy-dom
import { afterEach, describe, expect, it, vi } from "vitest";
import { Motion, playButton } from "../../../src/widgets/kit/motion";

function reduce(on: boolean): void {
  vi.stubGlobal("matchMedia", (query: string) => ({
    matches: on && query.includes("prefers-reduced-motion: reduce"),
    media: query,
    addEventListener: () => undefined,
    removeEventListener: () => undefined,
  }));
}

/** A turn from 0 to 720 that Motion drives, as <axis-angle sweep> does. */
function sweep() {
  const log: string[] = [];
  let angle = 0;
  const motion = new Motion({
    advance: (dt) => {
      angle = Math.min(720, angle + (720 * dt) / 12_000);
      return angle < 720;
    },
    jump: () => {
      if (angle >= 720) return false;
      angle += 90;
      return true;
    },
    jumpMs: 900,
    start: () => {
      if (angle >= 720) angle = 0;
    },
    changed: (playing) => log.push(playing ? "playing" : "stopped"),
  });
  return { motion, log, angle: () => angle };
}

describe("Motion", () => {
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it("with reduced motion, jumps between the stops at its interval and stops after the last", () => {
    vi.useFakeTimers();
    reduce(true);
    const s = sweep();
    s.motion.play();
    expect(s.log).toEqual(["playing"]);
    vi.advanceTimersByTime(900);
    expect(s.angle()).toBe(90);
    vi.advanceTimersByTime(900 * 7);
    expect(s.angle()).toBe(720);
    expect(s.motion.playing).toBe(true);
    vi.advanceTimersByTime(900);
    expect(s.motion.playing).toBe(false);
    expect(s.log).toEqual(["playing", "stopped"]);
  });

  it("with motion, advances by the frame time, capped so a stalled frame is no jump to the end", () => {
    reduce(false);
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal("requestAnimationFrame", (cb: FrameRequestCallback) => frames.push(cb));
    vi.stubGlobal("cancelAnimationFrame", () => undefined);
    const now = vi.spyOn(performance, "now").mockReturnValue(0);
    const s = sweep();
    s.motion.play();
    frames.shift()?.(1000);
    // A 1000 ms stall counts as 100 ms: 720 · 100 / 12000 = 6°.
    expect(s.angle()).toBeCloseTo(6, 9);
    frames.shift()?.(1050);
    expect(s.angle()).toBeCloseTo(9, 9);
    now.mockRestore();
  });

  it("pauses once, starts again from the beginning at the end, and a button says what a press does", () => {
    vi.useFakeTimers();
    reduce(true);
    const s = sweep();
    const play = playButton(s.motion, {
      className: "aa-cover-play",
      play: "Turn",
      playReduced: "Turn in steps",
    });
    play.refresh();
    expect(play.button.textContent).toBe("Turn in steps");
    play.button.click();
    play.refresh();
    expect(play.button.textContent).toBe("Pause");
    play.button.click();
    s.motion.pause();
    expect(s.log).toEqual(["playing", "stopped"]);
    vi.advanceTimersByTime(900 * 10);
    expect(s.angle()).toBe(0);
  });
});

/**
 * Play and pause for a widget's animation. With smooth motion it advances every frame by
 * the time since the last one (capped, so a tab coming back from the background does not
 * jump to the end); with prefers-reduced-motion it jumps between the same stops a clicker's
 * steps take, at a fixed interval: no sweeping motion, the same lesson.
 */
import { button } from "./dom";
import { PAUSE } from "./strings";

/** A frame longer than this (a background tab, a stall) counts as this long. */
const MAX_FRAME_MS = 100;

export function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

export interface MotionOptions {
  /** Smooth motion: advance by `dt` ms. False when the end is reached (the motion stops). */
  readonly advance: (dt: number) => boolean;
  /** Reduced motion: one jump to the next stop. False when there was none left. */
  readonly jump: () => boolean;
  /** The time between two jumps. */
  readonly jumpMs: number;
  /** Runs before the first frame: e.g. back to the start when at the end. */
  readonly start?: () => void;
  /** Runs once playing has started, and once it has stopped: relabel, round the value. */
  readonly changed: (playing: boolean) => void;
}

export class Motion {
  private frame: number | undefined;
  private timer: ReturnType<typeof setInterval> | undefined;
  private on = false;

  constructor(private readonly o: MotionOptions) {}

  get playing(): boolean {
    return this.on;
  }

  toggle(): void {
    if (this.on) this.pause();
    else this.play();
  }

  play(): void {
    if (this.on) return;
    this.on = true;
    this.o.start?.();
    if (reducedMotion()) {
      this.timer = setInterval(() => {
        if (!this.o.jump()) this.pause();
      }, this.o.jumpMs);
    } else {
      let last = performance.now();
      const tick = (now: number): void => {
        if (!this.on) return;
        const dt = Math.min(MAX_FRAME_MS, now - last);
        last = now;
        if (this.o.advance(dt)) this.frame = requestAnimationFrame(tick);
        else this.pause();
      };
      this.frame = requestAnimationFrame(tick);
    }
    this.o.changed(true);
  }

  pause(): void {
    if (!this.on) return;
    this.on = false;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    if (this.timer !== undefined) clearInterval(this.timer);
    this.frame = undefined;
    this.timer = undefined;
    this.o.changed(false);
  }
}

export interface PlayButtonOptions {
  readonly className: string;
  /** The label while stopped. */
  readonly play: string;
  /** The label while stopped under reduced motion, when the jumps deserve saying ("in 90° steps"). */
  readonly playReduced?: string;
}

export interface PlayButton {
  readonly button: HTMLButtonElement;
  /** Relabels the button for the motion's state: call from the widget's update. */
  refresh(): void;
}

/** The button that plays and pauses `motion`, labelled for what a press will do. */
export function playButton(motion: Motion, o: PlayButtonOptions): PlayButton {
  const b = button(o.play, o.className, () => {
    motion.toggle();
  });
  return {
    button: b,
    refresh() {
      b.textContent = motion.playing ? PAUSE : reducedMotion() ? (o.playReduced ?? o.play) : o.play;
    },
  };
}

/**
 * The cost of the 3D views' frames, kept in a fixed ring: the last FRAME_LOG_SIZE frames of
 * the page, whatever has been drawn before. It replaces one `performance.measure` per frame,
 * which the browser keeps for the page's lifetime: over a lecture with an animation running
 * that buffer grew by tens of MB an hour, outside the JS heap (issue 17).
 *
 * Recording a frame allocates nothing (the names are the widgets' constant strings); reading
 * makes objects only for the reader. The log hangs on `window.rotationsFrames`, for the
 * browser tests and `npm run bench:frames`, and for anyone curious in the console.
 */

/**
 * About a minute at 60 Hz, 96 kB allocated once: more than any drag, benchmark run or browser
 * test reads, so that a count taken from the log is never capped by it in practice.
 */
export const FRAME_LOG_SIZE = 4096;

export interface FrameRecord {
  readonly name: string;
  /** performance.now() at the start of the frame's JS. */
  readonly startTime: number;
  /** The frame's JS time in ms: the widget's own work and three.js's draw calls. */
  readonly duration: number;
}

export class FrameLog {
  private readonly names: string[] = new Array<string>(FRAME_LOG_SIZE).fill("");
  private readonly starts = new Float64Array(FRAME_LOG_SIZE);
  private readonly durations = new Float64Array(FRAME_LOG_SIZE);
  private next = 0;
  private size = 0;

  record(name: string, startTime: number, endTime: number): void {
    this.names[this.next] = name;
    this.starts[this.next] = startTime;
    this.durations[this.next] = endTime - startTime;
    this.next = (this.next + 1) % FRAME_LOG_SIZE;
    this.size = Math.min(this.size + 1, FRAME_LOG_SIZE);
  }

  /** The frames still in the ring, oldest first; of one view's `name` only, when given. */
  entries(name?: string): FrameRecord[] {
    const out: FrameRecord[] = [];
    for (let k = 0; k < this.size; k++) {
      const i = (this.next - this.size + k + FRAME_LOG_SIZE) % FRAME_LOG_SIZE;
      const n = this.names[i] ?? "";
      if (name === undefined || n === name)
        out.push({ name: n, startTime: this.starts[i] ?? 0, duration: this.durations[i] ?? 0 });
    }
    return out;
  }

  /** Forgets every frame, or those of `name`. */
  clear(name?: string): void {
    if (name === undefined) {
      this.size = 0;
      return;
    }
    const kept = this.entries().filter((e) => e.name !== name);
    this.size = 0;
    this.next = 0;
    for (const e of kept) this.record(e.name, e.startTime, e.startTime + e.duration);
  }
}

declare global {
  interface Window {
    /** The page's frame log (src/scene/frame-log.ts). */
    rotationsFrames?: FrameLog;
  }
}

/** The page's one log, shared by every view (two views in one frame are two records). */
export function frameLog(): FrameLog {
  window.rotationsFrames ??= new FrameLog();
  return window.rotationsFrames;
}

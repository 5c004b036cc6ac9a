/**
 * "Measure it yourself": a button that times the batch kernels of src/math over a million
 * seeded random pairs (bench-run.ts) in a worker, with progress and Cancel, and shows ns per
 * interpolation, the speed against slerp and the largest angle error of each. Where a worker
 * cannot start, the same steps run on the main thread in slices of at most SLICE_MS, so the
 * page never stops answering for long.
 *
 *   parent.append(benchPanel());
 */
import "./analysis.css";
import type { Method } from "../../math/interp-series";
import { METHODS } from "../../math/interp-series";
import type { BenchOptions, BenchProgress, BenchResult, FromWorker, ToWorker } from "./bench-run";
import { benchSteps, benchVerdict, showNs } from "./bench-run";
import { METHOD_LABELS } from "./palette";
import { button, el } from "../kit/dom";
import { showDegrees, showNumber } from "../kit/format";

/** A slice of main-thread work before the page gets a turn: a step or two. */
const SLICE_MS = 6;

/**
 * The next turn of the event loop, without setTimeout's 4 ms clamp on nested timers (which
 * would leave the page idle 40% of a fallback run): a MessageChannel message is a task of its
 * own, so input and rendering still come between two slices.
 */
function nextTask(run: () => void): void {
  const channel = new MessageChannel();
  channel.port1.onmessage = () => {
    channel.port1.close();
    run();
  };
  channel.port2.postMessage(null);
}
/**
 * On the main thread, pairs are made and timed 4 096 at a time rather than 65 536, so that a
 * step (slerp's timed block: 4 096 × 8 passes × ~80 ns) stays near 3 ms instead of 40.
 */
const MAIN_THREAD_CHUNK = 2 ** 12;

let panels = 0;

export interface BenchPanelOptions {
  readonly headingLevel?: 2 | 3 | 4 | 5 | 6;
  /** Sizes of the run (tests use smaller ones); defaults in bench-run.ts. */
  readonly bench?: Omit<BenchOptions, "now">;
  /** Skip the worker (to test the fallback). */
  readonly mainThread?: boolean;
}

type State = "idle" | "running" | "done" | "cancelled" | "failed";

export class BenchPanel {
  readonly element: HTMLElement;
  private readonly runButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  private readonly bar: HTMLProgressElement;
  private readonly status: HTMLParagraphElement;
  private readonly verdict: HTMLParagraphElement;
  private readonly rows: Record<Method, HTMLTableRowElement>;
  private readonly options: BenchPanelOptions;
  private worker: Worker | null = null;
  private cancelled = false;
  private finish: ((r: BenchResult | null) => void) | null = null;

  constructor(options: BenchPanelOptions = {}) {
    this.options = options;
    const id = `ssa-bench-${++panels}`;
    const h = el(`h${options.headingLevel ?? 3}`, { id: `${id}-h`, text: "Measure it yourself" });
    const intro = el("p", {
      text:
        "The slide says fast slerp is “near to lerp speed, close to slerp precision”. " +
        "This runs the course's own batch kernels over a million random pairs (the same seeded pairs each time), " +
        "three times, in your browser, and measures each one's worst angle error against slerp on those pairs.",
    });

    this.runButton = button("Measure it yourself", "", () => {
      void this.run();
    });
    this.cancelButton = button("Cancel", "", () => {
      this.cancel();
    });
    this.cancelButton.disabled = true;
    this.bar = el("progress", {
      className: "ssa-bench-progress",
      id: `${id}-p`,
      attrs: { "aria-label": "Benchmark progress" },
    });
    this.bar.max = 1;
    this.bar.value = 0;
    const controls = el(
      "div",
      { className: "ssa-bench-controls" },
      this.runButton,
      this.cancelButton,
      this.bar,
    );

    this.status = el("p", { className: "ssa-bench-status", attrs: { role: "status" } });

    const table = el(
      "table",
      { className: "ssa-bench-table" },
      el("caption", {
        className: "visually-hidden",
        text: "Time per interpolation in nanoseconds, speed as a multiple of slerp's, and worst angle error against slerp, of each method",
      }),
    );
    const head = table.createTHead().insertRow();
    for (const words of ["method", "time, ns", "speed vs slerp", "worst error"]) {
      const th = el("th", { text: words });
      th.scope = "col";
      head.append(th);
    }
    const body = table.createTBody();
    const rows = {} as Record<Method, HTMLTableRowElement>;
    for (const m of METHODS) {
      const tr = body.insertRow();
      tr.dataset.method = m;
      const th = el("th", { text: METHOD_LABELS[m] });
      th.scope = "row";
      tr.append(th);
      for (let i = 0; i < 3; i++) tr.insertCell().textContent = "–";
      rows[m] = tr;
    }
    this.rows = rows;
    this.verdict = el("p", { className: "ssa-bench-verdict" });
    this.element = el(
      "section",
      { className: "ssa-panel ssa-bench", attrs: { "aria-labelledby": `${id}-h`, "data-state": "idle" } },
      h,
      intro,
      controls,
      this.status,
      el("div", { className: "ssa-table-wrap" }, table),
      this.verdict,
    );
  }

  private setState(s: State): void {
    this.element.dataset.state = s;
    const running = s === "running";
    this.runButton.disabled = running;
    this.cancelButton.disabled = !running;
  }

  /** Starts a run; settles with the result, or null if cancelled or failed. */
  run(): Promise<BenchResult | null> {
    if (this.element.dataset.state === "running") return Promise.resolve(null);
    this.cancelled = false;
    this.setState("running");
    this.bar.value = 0;
    this.bar.removeAttribute("aria-valuetext");
    this.say("Measuring… the page stays usable meanwhile.");
    return new Promise((resolve) => {
      this.finish = resolve;
      if (this.options.mainThread === true || !this.startWorker()) this.runHere();
    });
  }

  /** Stops a run; the figures of the last finished run stay. */
  cancel(): void {
    if (this.element.dataset.state !== "running") return;
    this.cancelled = true;
    this.worker?.terminate();
    this.worker = null;
    this.setState("cancelled");
    this.say("Cancelled: the figures shown (if any) are from the last finished run.");
    this.settle(null);
  }

  private settle(r: BenchResult | null): void {
    const f = this.finish;
    this.finish = null;
    f?.(r);
  }

  private startWorker(): boolean {
    if (typeof Worker !== "function") return false;
    let worker: Worker;
    try {
      worker = new Worker(new URL("./bench.worker.ts", import.meta.url), { type: "module" });
    } catch {
      return false;
    }
    this.worker = worker;
    let heard = false;
    worker.onmessage = (e: MessageEvent<FromWorker>) => {
      heard = true;
      const msg = e.data;
      if (msg.type === "progress") this.progress(msg.progress);
      else if (msg.type === "result") {
        this.stopWorker();
        this.done(msg.result, "worker");
      } else this.fail(msg.message);
    };
    worker.onerror = (e) => {
      e.preventDefault();
      this.stopWorker();
      // A worker that could not even load (an old browser, a stricter policy): the main thread.
      if (!heard && !this.cancelled) this.runHere();
      else this.fail("the worker stopped");
    };
    const message: ToWorker = { type: "run", options: this.options.bench ?? {} };
    worker.postMessage(message);
    this.element.dataset.where = "worker";
    return true;
  }

  private stopWorker(): void {
    this.worker?.terminate();
    this.worker = null;
  }

  private runHere(): void {
    this.element.dataset.where = "main";
    const steps = benchSteps({ chunk: MAIN_THREAD_CHUNK, ...this.options.bench });
    const slice = (): void => {
      if (this.cancelled) return;
      const end = performance.now() + SLICE_MS;
      try {
        for (;;) {
          const s = steps.next();
          if (s.done === true) {
            this.done(s.value, "main");
            return;
          }
          this.progress(s.value);
          if (performance.now() >= end) break;
        }
      } catch (err) {
        this.fail(err instanceof Error ? err.message : String(err));
        return;
      }
      nextTask(slice);
    };
    nextTask(slice);
  }

  private progress(p: BenchProgress): void {
    if (this.cancelled) return;
    // Only the bar moves while measuring: a changed line of text makes the browser lay out
    // the whole lesson again, which on a busy machine (the worker has one core) took 70–190 ms.
    // The bar's value and aria-valuetext tell a screen reader the progress when it asks.
    this.bar.value = p.done / p.total;
    const pct = Math.round((100 * p.done) / p.total);
    this.bar.setAttribute("aria-valuetext", `${pct}%, repeat ${p.repeat} of ${p.repeats}`);
  }

  private say(words: string): void {
    this.status.textContent = words;
  }

  private done(r: BenchResult, where: "worker" | "main"): void {
    if (this.cancelled) return;
    for (const m of METHODS) {
      const cells = this.rows[m].cells;
      cells[1]!.textContent = showNs(r.ns[m]);
      cells[2]!.textContent = m === "slerp" ? "1.00×" : `${showNumber(r.speedVsSlerp[m], 2)}×`;
      cells[3]!.textContent =
        m === "slerp"
          ? "0° (the reference)"
          : `${showDegrees(r.maxErrorDeg[m])}${m === "lerp" ? " (as nlerp)" : ""}`;
      this.rows[m].dataset.ns = String(r.ns[m]);
      this.rows[m].dataset.error = String(r.maxErrorDeg[m]);
    }
    this.verdict.textContent = benchVerdict(r);
    this.bar.value = 1;
    this.setState("done");
    const count = r.pairs.toLocaleString("en");
    this.say(
      `Done: ${count} pairs, best of ${r.repeats} runs, ${where === "worker" ? "in a worker" : "on the main thread in slices"}. ` +
        `Fast slerp ${showNumber(r.speedVsSlerp.fast, 2)} times as fast as slerp.`,
    );
    this.settle(r);
  }

  private fail(why: string): void {
    this.stopWorker();
    this.setState("failed");
    this.status.textContent = `The measurement stopped: ${why}. The figures shown (if any) are from the last finished run.`;
    this.status.classList.add("ssa-bench-error");
    this.settle(null);
  }
}

/** The panel alone. */
export function benchPanel(options?: BenchPanelOptions): HTMLElement {
  return new BenchPanel(options).element;
}

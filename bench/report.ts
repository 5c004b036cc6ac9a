/**
 * Turns Vitest's per-iteration figures into nanoseconds per operation, and checks the
 * performance targets.
 *
 * Vitest reports iterations per second, and every iteration here runs many operations, so
 * its own table says nothing about the cost of one operation. The report is computed
 * in-process from the task results, in a file-level afterAll: that needs no reporter in
 * vitest.config.ts, no extra script in package.json, and no JSON file to keep in sync with
 * the run that produced it.
 */
import { bench } from "vitest";
import type { BenchOptions, RunnerTask } from "vitest";

const opsPerIteration = new Map<string, number>();

/** bench(), recording how many operations one call of `fn` performs. */
export function benchOps(name: string, ops: number, fn: () => void, options: BenchOptions): void {
  // The report finds results by name, so a duplicate would silently report the wrong one.
  if (opsPerIteration.has(name)) throw new Error(`duplicate benchmark name: ${name}`);
  opsPerIteration.set(name, ops);
  bench(name, fn, options);
}

export interface Row {
  readonly group: string;
  readonly name: string;
  /** From the mean iteration time: GC pauses and other outliers are part of the cost. */
  readonly nsPerOp: number;
  /** From the median: what a typical iteration costs, outliers aside. */
  readonly medianNsPerOp: number;
  /** Relative margin of error of the mean, in percent (99% confidence, per tinybench). */
  readonly rme: number;
  readonly samples: number;
}

/** Every benchmark under `task` that ran, in the order they ran. */
export function collectRows(task: RunnerTask, group = ""): Row[] {
  if (task.type === "suite") {
    // The file is a suite too, but has no parent: its name (the path) is not a group.
    const inner = task.suite ? task.name : group;
    return task.tasks.flatMap((t) => collectRows(t, inner));
  }
  const result = task.result?.benchmark;
  const ops = opsPerIteration.get(task.name);
  if (!task.meta.benchmark || !result || ops === undefined || result.sampleCount === 0) return [];
  return [
    {
      group,
      name: task.name,
      nsPerOp: (result.mean * 1e6) / ops,
      medianNsPerOp: (result.median * 1e6) / ops,
      rme: result.rme,
      samples: result.sampleCount,
    },
  ];
}

export function formatTable(rows: readonly Row[]): string {
  const groupW = Math.max(5, ...rows.map((r) => r.group.length));
  const nameW = Math.max(9, ...rows.map((r) => r.name.length));
  const header =
    "group".padEnd(groupW) +
    "  " +
    "benchmark".padEnd(nameW) +
    "  " +
    "ns/op".padStart(9) +
    "  " +
    "median".padStart(9) +
    "  " +
    "±rme".padStart(7) +
    "  " +
    "samples".padStart(8);
  const lines = rows.map(
    (r) =>
      r.group.padEnd(groupW) +
      "  " +
      r.name.padEnd(nameW) +
      "  " +
      r.nsPerOp.toFixed(2).padStart(9) +
      "  " +
      r.medianNsPerOp.toFixed(2).padStart(9) +
      "  " +
      `${r.rme.toFixed(2)}%`.padStart(7) +
      "  " +
      String(r.samples).padStart(8),
  );
  return [header, "-".repeat(header.length), ...lines].join("\n");
}

export interface RatioSpec {
  readonly label: string;
  readonly numerator: string;
  readonly denominator: string;
  /**
   * numerator ns/op ÷ denominator ns/op must be at most, or at least, `target`; "info" ratios
   * have no target and are printed for context.
   */
  readonly kind: "atMost" | "atLeast" | "info";
  readonly target?: number;
}

export function formatRatios(rows: readonly Row[], specs: readonly RatioSpec[]): string {
  const byName = new Map(rows.map((r) => [r.name, r]));
  const labelW = Math.max(5, ...specs.map((s) => s.label.length));
  const header =
    "ratio".padEnd(labelW) + "  " + "measured".padStart(14) + "  " + "target".padStart(8) + "  verdict";
  const lines = specs.map((s) => {
    const num = byName.get(s.numerator);
    const den = byName.get(s.denominator);
    if (!num || !den) return `${s.label.padEnd(labelW)}  (not run)`;
    const ratio = num.nsPerOp / den.nsPerOp;
    // The sampling error of one run only; run-to-run (JIT, CPU frequency) spread is larger.
    const err = ratio * Math.hypot(num.rme, den.rme) * 0.01;
    const measured = `${ratio.toFixed(2)} ± ${err.toFixed(2)}`;
    if (s.kind === "info" || s.target === undefined) {
      return `${s.label.padEnd(labelW)}  ${measured.padStart(14)}  ${"-".padStart(8)}  (info)`;
    }
    const met = s.kind === "atMost" ? ratio <= s.target : ratio >= s.target;
    const close = Math.abs(ratio - s.target) <= err;
    const verdict = (met ? "met" : "MISSED") + (close ? " (within noise)" : "");
    const target = (s.kind === "atMost" ? "≤ " : "≥ ") + s.target.toFixed(2);
    return `${s.label.padEnd(labelW)}  ${measured.padStart(14)}  ${target.padStart(8)}  ${verdict}`;
  });
  return [header, "-".repeat(header.length), ...lines].join("\n");
}

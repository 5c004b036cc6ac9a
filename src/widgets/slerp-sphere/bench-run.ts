/**
 * "Measure it yourself": the batch kernels of src/math (lerpFlat, nlerpFlat, slerpFlat,
 * fastSlerpFlat) timed over about a million seeded random pairs, with the largest angle error
 * of each against slerp over the same pairs. Pure (no DOM): a generator whose every step is a
 * few milliseconds of work, so that a worker can run it straight through and the main thread,
 * where there is no worker, in slices.
 *
 * How it times. The pairs are made 65 536 at a time (so ~7 MB is live, not 100 MB). Each
 * kernel runs over them in pieces of 4 096 pairs (~400 kB, inside a core's L2), `passes`
 * times over each piece: like the repository's bench/, this measures the arithmetic, not the
 * memory bus, which at 100 bytes a pair would otherwise make all four kernels look alike. A
 * timed block is one kernel over all 65 536 pairs, milliseconds long, because performance.now()
 * is coarsened to 0.1 ms in a page that is not cross-origin isolated. The kernels take turns
 * in a different order in each block of pairs, so that none always follows another. A repeat
 * is one pass over the million pairs; the figure shown is the best of the repeats (the one
 * least disturbed by the rest of the machine).
 */
import type { Method } from "../../math/interp-series";
import { METHODS } from "../../math/interp-series";
import type { TArray } from "../../math/interpolate";
import { fastSlerpFlat, lerpFlat, nlerpFlat, slerpFlat } from "../../math/interpolate";
import { angleBetween, normalize, quat } from "../../math/quat";
import { mulberry32 } from "../../math/random";
import { DEG_PER_RAD, showDegrees, showNumber } from "../kit/format";

type Kernel = (out: Float64Array, p: Float64Array, q: Float64Array, t: TArray) => Float64Array;

export const KERNELS: Readonly<Record<Method, Kernel>> = {
  lerp: lerpFlat,
  nlerp: nlerpFlat,
  slerp: slerpFlat,
  fast: fastSlerpFlat,
};

export interface BenchOptions {
  /** Pairs per repeat; default 2²⁰ = 1 048 576. */
  readonly pairs?: number;
  /** Pairs made at a time; default 2¹⁶. */
  readonly chunk?: number;
  /** Pairs a kernel runs over at a time, `passes` times; default 2¹². */
  readonly piece?: number;
  readonly passes?: number;
  readonly repeats?: number;
  readonly seed?: number;
  /** The clock (performance.now in a page or worker). */
  readonly now?: () => number;
}

export interface BenchProgress {
  /** Steps done of the total, for a progress bar. */
  readonly done: number;
  readonly total: number;
  /** 1-based. */
  readonly repeat: number;
  readonly repeats: number;
}

export interface BenchResult {
  readonly pairs: number;
  readonly repeats: number;
  /** Best of the repeats, nanoseconds per interpolation. */
  readonly ns: Readonly<Record<Method, number>>;
  /** Every repeat's figure, ns per interpolation. */
  readonly nsRepeats: Readonly<Record<Method, readonly number[]>>;
  /** How many times as fast as slerp (slerp's ns ÷ this method's). */
  readonly speedVsSlerp: Readonly<Record<Method, number>>;
  /**
   * The largest rotation-angle error against slerp over the same pairs (short way, t uniform
   * in [0, 1]), degrees. lerp's point stands for the rotation of its normalization, so its
   * error is nlerp's; slerp's is 0 by definition.
   */
  readonly maxErrorDeg: Readonly<Record<Method, number>>;
  /** The smallest |lerp| met: how far inside the sphere lerp's points fall. */
  readonly lerpMinNorm: number;
}

/** Uniform on the 3-sphere (Shoemake, "Uniform random rotations", Graphics Gems III), w, x, y, z. */
export function fillUnitQuats(out: Float64Array, rand: () => number): void {
  for (let j = 0; j < out.length; j += 4) {
    const u1 = rand();
    const a = 2 * Math.PI * rand();
    const b = 2 * Math.PI * rand();
    const r1 = Math.sqrt(1 - u1);
    const r2 = Math.sqrt(u1);
    out[j] = r1 * Math.sin(a);
    out[j + 1] = r1 * Math.cos(a);
    out[j + 2] = r2 * Math.sin(b);
    out[j + 3] = r2 * Math.cos(b);
  }
}

const quatAt = (a: Float64Array, j: number): ReturnType<typeof quat> =>
  quat(a[j]!, a[j + 1]!, a[j + 2]!, a[j + 3]!);

/** The benchmark, one step (a timed block or an error check, a few ms) at a time. */
export function* benchSteps({
  pairs = 2 ** 20,
  chunk = 2 ** 16,
  piece = 2 ** 12,
  passes = 8,
  repeats = 3,
  seed = 0x51e7,
  now = () => performance.now(),
}: BenchOptions = {}): Generator<BenchProgress, BenchResult, void> {
  const size = Math.min(chunk, pairs);
  const chunks = Math.ceil(pairs / size);
  const P = new Float64Array(4 * size);
  const Q = new Float64Array(4 * size);
  const T = new Float64Array(size);
  const out: Record<Method, Float64Array> = {
    lerp: new Float64Array(4 * size),
    nlerp: new Float64Array(4 * size),
    slerp: new Float64Array(4 * size),
    fast: new Float64Array(4 * size),
  };
  const elapsed: Record<Method, number[]> = { lerp: [], nlerp: [], slerp: [], fast: [] };
  const counted: Record<Method, number[]> = { lerp: [], nlerp: [], slerp: [], fast: [] };
  const maxError: Record<Method, number> = { lerp: 0, nlerp: 0, slerp: 0, fast: 0 };
  let lerpMinNorm = Infinity;
  // Steps: a warm-up per kernel; per chunk a timed block per kernel; in the first repeat,
  // per chunk, one step for the outputs and one per error checked (lerp, nlerp, fast).
  const total = METHODS.length + repeats * chunks * METHODS.length + chunks * 4;
  let done = 0;
  const progress = (repeat: number): BenchProgress => ({ done, total, repeat, repeats });

  const fill = (rand: () => number, n: number): void => {
    fillUnitQuats(P.subarray(0, 4 * n), rand);
    fillUnitQuats(Q.subarray(0, 4 * n), rand);
    for (let i = 0; i < n; i++) T[i] = rand();
  };

  /** One kernel over the first n pairs, piece by piece, `times` times over each piece. */
  const runKernel = (m: Method, n: number, times: number): void => {
    const k = KERNELS[m];
    for (let a = 0; a < n; a += piece) {
      const b = Math.min(n, a + piece);
      const o = out[m].subarray(4 * a, 4 * b);
      const p = P.subarray(4 * a, 4 * b);
      const q = Q.subarray(4 * a, 4 * b);
      const t = T.subarray(a, b);
      for (let i = 0; i < times; i++) k(o, p, q, t);
    }
  };

  // Warm-up: every kernel run (and so optimized: its loop is hot at once) before anything is
  // timed, in a step no longer than a timed one.
  fill(mulberry32(seed), Math.min(size, piece));
  for (const m of METHODS) {
    runKernel(m, Math.min(size, piece), passes);
    done++;
    yield progress(1);
  }

  for (let r = 0; r < repeats; r++) {
    const rand = mulberry32(seed);
    for (const m of METHODS) {
      elapsed[m].push(0);
      counted[m].push(0);
    }
    for (let c = 0; c < chunks; c++) {
      const n = Math.min(size, pairs - c * size);
      fill(rand, n);
      for (let k = 0; k < METHODS.length; k++) {
        const m = METHODS[(k + c + r) % METHODS.length]!;
        const start = now();
        runKernel(m, n, passes);
        elapsed[m][r]! += now() - start;
        counted[m][r]! += n * passes;
        done++;
        yield progress(r + 1);
      }
      if (r > 0) continue;
      // The errors, once (the pairs are the same every repeat), from one more pass of every
      // kernel over the whole chunk, untimed. angleBetween takes the nearer of ±b and is
      // stable near 0 (src/math/quat).
      for (const m of METHODS) runKernel(m, n, 1);
      done++;
      yield progress(1);
      for (const m of ["lerp", "nlerp", "fast"] as const) {
        const a = out[m];
        const s = out.slerp;
        let worst = maxError[m];
        for (let j = 0; j < 4 * n; j += 4) {
          let x = quatAt(a, j);
          if (m === "lerp") {
            const len = Math.hypot(x.w, x.x, x.y, x.z);
            if (len < lerpMinNorm) lerpMinNorm = len;
            // The short way never brings lerp near 0 (|lerp| ≥ cos 45° there).
            x = normalize(x);
          }
          const e = angleBetween(x, quatAt(s, j));
          if (e > worst) worst = e;
        }
        maxError[m] = worst;
        done++;
        yield progress(1);
      }
    }
  }

  const ns = {} as Record<Method, number>;
  const nsRepeats = {} as Record<Method, number[]>;
  for (const m of METHODS) {
    nsRepeats[m] = elapsed[m].map((ms, r) => (ms * 1e6) / counted[m][r]!);
    ns[m] = Math.min(...nsRepeats[m]);
  }
  const speedVsSlerp = {} as Record<Method, number>;
  for (const m of METHODS) speedVsSlerp[m] = ns.slerp / ns[m];
  const maxErrorDeg = {} as Record<Method, number>;
  for (const m of METHODS) maxErrorDeg[m] = maxError[m] * DEG_PER_RAD;
  return { pairs, repeats, ns, nsRepeats, speedVsSlerp, maxErrorDeg, lerpMinNorm };
}

/** Runs the whole benchmark at once (in a worker, or in tests with small sizes). */
export function runBench(options?: BenchOptions, onProgress?: (p: BenchProgress) => void): BenchResult {
  const steps = benchSteps(options);
  for (;;) {
    const s = steps.next();
    if (s.done === true) return s.value;
    onProgress?.(s.value);
  }
}

/** Messages between the panel and the worker. */
export type ToWorker = { readonly type: "run"; readonly options: Omit<BenchOptions, "now"> };
export type FromWorker =
  | { readonly type: "progress"; readonly progress: BenchProgress }
  | { readonly type: "result"; readonly result: BenchResult }
  | { readonly type: "error"; readonly message: string };

/** ns with 2 decimals below 10, 1 above. */
export function showNs(ns: number): string {
  return showNumber(ns, ns < 10 ? 2 : 1);
}

/** The slide's claim, "near to lerp speed, close to slerp precision", against the figures. */
export function benchVerdict(r: BenchResult): string {
  const ofLerp = r.ns.fast / r.ns.lerp;
  return (
    `Fast slerp took ${showNs(r.ns.fast)} ns per interpolation: ${showNumber(r.speedVsSlerp.fast, 2)} times as fast as slerp ` +
    `(${showNs(r.ns.slerp)} ns) and ${showNumber(ofLerp, 2)} times lerp's time (${showNs(r.ns.lerp)} ns). ` +
    `Its worst error against slerp over the same pairs, ${showDegrees(r.maxErrorDeg.fast)}, is ` +
    `${showNumber(r.maxErrorDeg.nlerp / r.maxErrorDeg.fast, 1)} times smaller than nlerp's ${showDegrees(r.maxErrorDeg.nlerp)}.`
  );
}

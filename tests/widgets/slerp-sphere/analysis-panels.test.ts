import { describe, expect, it } from "vitest";
import { float32Sweep, sweepFindings, FLOAT32_GUARD_ALPHA } from "../../../src/math/float32-slerp";
import * as P from "../../../src/widgets/slerp-sphere/float32-plot";
import {
  benchSteps,
  benchVerdict,
  fillUnitQuats,
  runBench,
} from "../../../src/widgets/slerp-sphere/bench-run";
import { mulberry32 } from "../../../src/math/random";
import { maxErrorOverHemisphere } from "../../../src/math/interp-series";

describe("the float32 panel's plot", () => {
  it("puts α on a log scale from 10⁻⁸ to 10⁻¹ rad and the error from 10⁻⁷° to 1°, clamped to the box", () => {
    expect(P.xOfAlpha(1e-8)).toBe(P.F32_PLOT_LEFT);
    expect(P.xOfAlpha(1e-1)).toBe(P.F32_PLOT_RIGHT);
    expect(P.xOfAlpha(1e-20)).toBe(P.F32_PLOT_LEFT);
    expect(P.yOfError(1)).toBe(P.F32_PLOT_TOP);
    expect(P.yOfError(0)).toBe(P.F32_PLOT_BOTTOM);
    // One decade is the same distance everywhere.
    const d1 = P.xOfAlpha(1e-6) - P.xOfAlpha(1e-7);
    const d2 = P.xOfAlpha(1e-2) - P.xOfAlpha(1e-3);
    expect(d1).toBeCloseTo(d2, 9);
  });

  it("draws a failure bar wherever the textbook formula gave NaN, as tall as the share that failed", () => {
    const points = float32Sweep();
    const bars = P.failBars(points);
    expect(bars.length).toBe(points.filter((p) => p.plainFailures > 0).length);
    const full = P.FAIL_BAND.bottom - P.FAIL_BAND.top;
    for (const b of bars) {
      expect(b.height).toBeCloseTo(b.share * full, 9);
      expect(b.y + b.height).toBeCloseTo(P.FAIL_BAND.bottom, 9);
    }
    // The textbook line is broken only where every pair failed; the guarded one never.
    expect(P.f32Path(points, "guardedDeg").match(/M/g)).toHaveLength(1);
  });

  it("writes small numbers as 2.05 × 10⁻⁵ with the Unicode minus", () => {
    expect(P.showSci(2.0536e-5)).toBe("2.05 × 10⁻⁵");
    expect(P.showSci(9.999e-3)).toBe("1.00 × 10⁻²");
    expect(P.showSci(-3.2e-4, 2)).toBe("\u22123.2 × 10⁻⁴");
    expect(P.showSci(1.5)).toBe("1.50");
    expect(P.decadeLabel(-8)).toBe("10⁻⁸");
  });

  it("says what the sweep measured: the cliff below 3.5 × 10⁻⁴ rad, the share of NaN, and the guard that never fails", () => {
    const w = P.f32Words(sweepFindings(float32Sweep()));
    expect(w.plain).toMatch(/from α = 3\.2 × 10⁻⁴ rad down/);
    expect(w.plain).toMatch(/α < 3\.5 × 10⁻⁴/);
    expect(w.plain).toMatch(/returns NaN for 8\d% of the pairs/);
    expect(w.guard).toContain(`α < ${P.showSci(FLOAT32_GUARD_ALPHA)} rad`);
    expect(w.guard).toMatch(/It never fails: worst error \d\.\d\d × 10⁻⁵°/);
    expect(w.method).toMatch(/rounded after every operation/);
  });
});

describe("the benchmark's steps", () => {
  it("makes unit quaternions uniform on the sphere: mean 0, each component's mean square ¼", () => {
    const a = new Float64Array(4 * 20000);
    fillUnitQuats(a, mulberry32(1));
    const mean = [0, 0, 0, 0];
    const sq = [0, 0, 0, 0];
    let worstNorm = 0;
    for (let j = 0; j < a.length; j += 4) {
      worstNorm = Math.max(worstNorm, Math.abs(Math.hypot(a[j]!, a[j + 1]!, a[j + 2]!, a[j + 3]!) - 1));
      for (let k = 0; k < 4; k++) {
        mean[k]! += a[j + k]! / 20000;
        sq[k]! += a[j + k]! ** 2 / 20000;
      }
    }
    expect(worstNorm).toBeLessThan(1e-15);
    // 20 000 samples: the standard error of a mean is ~0.5/√20000 = 0.0035.
    for (const m of mean) expect(Math.abs(m)).toBeLessThan(0.015);
    for (const s of sq) expect(Math.abs(s - 0.25)).toBeLessThan(0.015);
  });

  it("counts every step it yields and times each kernel over pairs × passes interpolations per repeat", () => {
    let clock = 0;
    const steps = benchSteps({
      pairs: 5000,
      chunk: 2048,
      piece: 512,
      passes: 2,
      repeats: 2,
      now: () => (clock += 1),
    });
    let last = { done: 0, total: 0 };
    let n = 0;
    for (;;) {
      const s = steps.next();
      if (s.done === true) {
        // Every timed block reads the fake clock twice, one unit apart: 1 ms per block, and
        // 3 blocks (chunks of 2048, 2048, 904) of 5000 × 2 interpolations per repeat.
        for (const ns of Object.values(s.value.nsRepeats))
          for (const v of ns) expect(v).toBeCloseTo((3 * 1e6) / 10000, 9);
        break;
      }
      n++;
      expect(s.value.done).toBe(n);
      last = s.value;
    }
    expect(last.done).toBe(last.total);
  });

  it("finds nlerp's and fast slerp's worst errors over random pairs just under the hemisphere's 8.149° and 1.055°", () => {
    const r = runBench({ pairs: 2 ** 15, chunk: 2 ** 13, passes: 1, repeats: 1 });
    const nl = maxErrorOverHemisphere("nlerp").deg;
    const fs = maxErrorOverHemisphere("fast").deg;
    expect(r.maxErrorDeg.slerp).toBe(0);
    expect(r.maxErrorDeg.lerp).toBeCloseTo(r.maxErrorDeg.nlerp, 9);
    expect(r.maxErrorDeg.nlerp).toBeLessThanOrEqual(nl + 1e-9);
    expect(r.maxErrorDeg.nlerp).toBeGreaterThan(0.9 * nl);
    expect(r.maxErrorDeg.fast).toBeLessThanOrEqual(fs + 1e-9);
    expect(r.maxErrorDeg.fast).toBeGreaterThan(0.9 * fs);
    // The short way: the chord never comes closer to 0 than cos 45°.
    expect(r.lerpMinNorm).toBeGreaterThanOrEqual(Math.SQRT1_2 - 1e-12);
    for (const m of ["lerp", "nlerp", "slerp", "fast"] as const) {
      expect(r.ns[m]).toBeGreaterThan(0);
      expect(r.speedVsSlerp[m]).toBeCloseTo(r.ns.slerp / r.ns[m], 12);
    }
    expect(benchVerdict(r)).toMatch(
      /^Fast slerp took [\d.]+ ns per interpolation: [\d.]+ times as fast as slerp/,
    );
  });
});

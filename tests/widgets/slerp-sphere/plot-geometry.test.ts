import { describe, expect, it } from "vitest";
import fc from "fast-check";
import * as Q from "../../../src/math/quat";
import { sampleSeries, maxErrorOverHemisphere } from "../../../src/math/interp-series";
import * as G from "../../../src/widgets/slerp-sphere/plot-geometry";
import { DEG_PER_RAD, showDegrees, showNumber } from "../../../src/widgets/kit/format";
import {
  METHOD_COLOURS,
  METHOD_DASH,
  METHOD_LABELS,
  METHOD_MARKERS,
} from "../../../src/widgets/slerp-sphere/palette";

/** WCAG 2.x relative luminance and contrast ratio. */
function luminance(hex: string): number {
  const c = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const [r, g, b] = c.map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)) as [
    number,
    number,
    number,
  ];
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}
function contrast(a: string, b: string): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (hi + 0.05) / (lo + 0.05);
}
/** The page backgrounds of src/shell/base.css: light, dark, projector. */
const BACKGROUNDS = ["#fdfdfb", "#15161a", "#ffffff"];
/** WCAG 1.4.11: graphics needed to understand the content, 3:1 against what is next to them. */
const NON_TEXT_CONTRAST = 3;

describe("palette", () => {
  it("gives every method a colour with 3:1 contrast on the light, dark and projector backgrounds", () => {
    for (const c of Object.values(METHOD_COLOURS)) {
      for (const bg of BACKGROUNDS) expect(contrast(c, bg)).toBeGreaterThanOrEqual(NON_TEXT_CONTRAST);
    }
  });

  it("never relies on colour alone: four different dashes, four different markers, four labels", () => {
    const dashes = new Set(Object.values(METHOD_DASH).map((d) => d.join(",")));
    expect(dashes.size).toBe(4);
    expect(new Set(Object.values(METHOD_MARKERS)).size).toBe(4);
    expect(new Set(Object.values(METHOD_LABELS)).size).toBe(4);
    expect(new Set(Object.values(METHOD_COLOURS)).size).toBe(4);
  });
});

describe("scales and ticks", () => {
  it("a nice scale covers its range with ticks 1, 2 or 5 × 10ⁿ apart, ending on ticks", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1e3, noNaN: true }),
        fc.double({ min: 1e-6, max: 1e3, noNaN: true }),
        (lo, span) => {
          const s = G.niceScale(lo, lo + span);
          expect(s.lo).toBeLessThanOrEqual(lo + 1e-9 * span);
          expect(s.hi).toBeGreaterThanOrEqual(lo + span - 1e-9 * span);
          const step = s.ticks[1]! - s.ticks[0]!;
          const mant = step / 10 ** Math.floor(Math.log10(step) + 1e-12);
          expect([1, 2, 5, 10].some((m) => Math.abs(mant - m) < 1e-6)).toBe(true);
          expect(s.ticks.length).toBeGreaterThanOrEqual(2);
          expect(s.ticks.length).toBeLessThanOrEqual(7);
          expect(s.ticks[0]).toBe(s.lo);
          expect(s.ticks.at(-1)).toBe(s.hi);
        },
      ),
    );
  });

  it("gives a flat range (p = q: nothing turns) a unit scale instead of dividing by zero", () => {
    const s = G.niceScale(0, 0);
    expect(s.hi - s.lo).toBeGreaterThan(0);
    expect(Number.isFinite(G.yOf(0, s))).toBe(true);
  });

  it("keeps every point inside the plot box, even outside its scale", () => {
    const s = G.niceScale(0, 1);
    expect(G.yOf(-5, s)).toBe(G.PLOT_BOTTOM);
    expect(G.yOf(5, s)).toBe(G.PLOT_TOP);
    expect(G.xOfT(0)).toBe(G.PLOT_LEFT);
    expect(G.xOfT(1)).toBe(G.PLOT_RIGHT);
  });

  it("breaks a path where a value is not finite", () => {
    const d = G.seriesPath([0, 0.5, 1], [0, Number.NaN, 1], G.niceScale(0, 1));
    expect(d.match(/M/g)).toHaveLength(2);
    expect(d).not.toContain("L");
  });

  it("the speed scale starts near slerp's speed, not at 0, and shows nlerp's 17% bulge at a 90° turn", () => {
    const s = sampleSeries(Q.IDENTITY, Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0));
    const scale = G.speedScale(s);
    // nlerp from 2 sin 45° rad = 81.03° to 2 sin 45°/cos² 22.5° rad = 94.93° per unit t; slerp 90°.
    expect(scale.lo).toBeGreaterThan(70);
    expect(scale.lo).toBeLessThanOrEqual(81.03);
    expect(scale.hi).toBeGreaterThanOrEqual(94.93);
    expect(scale.hi).toBeLessThan(105);
  });

  it("the speed scale of nearby p, q is at least 2% of their speed tall: rounding is not shown as a bulge", () => {
    const a = 1e-4;
    const s = sampleSeries(Q.IDENTITY, Q.quat(Math.cos(a), Math.sin(a), 0, 0));
    const scale = G.speedScale(s);
    expect((scale.hi - scale.lo) / (2 * a * DEG_PER_RAD)).toBeGreaterThan(0.02);
  });

  it("the |lerp| scale reaches 1 and goes below cos(α/2), never below 0", () => {
    for (const q of [
      Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0),
      Q.quat(0, 1, 0, 0),
      Q.quat(-Math.SQRT1_2, Math.SQRT1_2, 0, 0),
    ]) {
      for (const shortest of [true, false]) {
        const s = sampleSeries(Q.IDENTITY, q, { shortest });
        const scale = G.normScale(s);
        expect(scale.hi).toBe(1);
        expect(scale.lo).toBeLessThanOrEqual(s.normMin.value);
        expect(scale.lo).toBeGreaterThanOrEqual(0);
      }
    }
  });

  it("samples a series linearly between its points, exactly at them", () => {
    const ys = [0, 10, 20, 40];
    expect(G.sampleAt(ys, 0)).toBe(0);
    expect(G.sampleAt(ys, 1)).toBe(40);
    expect(G.sampleAt(ys, 0.5)).toBe(15);
    expect(G.sampleAt(ys, 2)).toBe(40);
  });
});

describe("numbers and words", () => {
  it("writes negative numbers with the Unicode minus, and −0 as 0", () => {
    expect(showNumber(-1.5, 2)).toBe("\u22121.50");
    expect(showNumber(-0.00001, 2)).toBe("0.00");
    expect(showDegrees(8.149137)).toBe("8.1491°");
    expect(G.tickLabel(0.25, 0.25)).toBe("0.25");
    expect(G.tickLabel(50, 50)).toBe("50");
  });

  it("prints the maxima of a 180° turn as 8.1491° at t = 0.2386 and 1.0554° at t = 0.3139", () => {
    const s = sampleSeries(Q.IDENTITY, Q.quat(0, 0, 0, 1));
    expect(G.maxLabel(s.maxErrorDeg.nlerp)).toBe("max 8.1491° at t = 0.2386");
    expect(G.maxLabel(s.maxErrorDeg.fast)).toBe("max 1.0554° at t = 0.3139");
  });

  it("says the lesson's worked example in words: slerp at a constant 90°, |lerp| down to 0.9239 at t = 0.5", () => {
    const s = sampleSeries(Q.IDENTITY, Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0));
    const worst = { nlerp: maxErrorOverHemisphere("nlerp"), fast: maxErrorOverHemisphere("fast") };
    const said = G.summaries(s, worst);
    expect(said.speed).toContain("slerp a constant 90.0000°");
    expect(said.speed).toContain("45.0000° between p and q on the sphere");
    // 2 sin 45° rad = 81.0285° and 2 sin 45° / cos² 22.5° rad = 94.9308° per unit t.
    expect(said.speed).toContain("81.0285° to 94.9308°");
    expect(said.norm).toContain("0.9239 = cos(α/2) at t = 0.50");
    expect(said.error).toContain("nlerp's largest is 0.9188° at t = 0.2175");
    expect(said.error).toContain("the worst are 8.1491° and 1.0554°, at a 180° turn");
  });

  it("says when nothing moves (p = q) instead of printing zeros as a finding", () => {
    const s = sampleSeries(Q.IDENTITY, Q.IDENTITY);
    expect(G.speedSummary(s)).toMatch(/nothing turns/);
    expect(G.errorSummary(s)).toMatch(/follow slerp exactly/);
    expect(G.normSummary(s)).toMatch(/same rotation/);
  });
});

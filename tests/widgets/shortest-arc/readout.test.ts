/**
 * What <shortest-arc> says and draws, without the DOM: the readout is fromTo's q and the
 * lesson's formulas with their numbers, the collinearity check in words, and the plot's
 * geometry and summary measured from its series.
 */
import fc from "fast-check";
import katex from "katex";
import { describe, expect, it } from "vitest";
import { fromTo, norm, rotate } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { PRERENDER } from "../../../src/widgets/prerender";
import { sweep } from "../../../src/widgets/shortest-arc/float32";
import {
  ERROR_MAX_EXP,
  ERROR_MIN_EXP,
  FAIL_Y,
  PANEL,
  findings,
  pairMark,
  seriesPath,
  summary,
  tableRows,
  xOf,
  yOf,
} from "../../../src/widgets/shortest-arc/plot";
import {
  caseSentence,
  readoutLines,
  readoutTex,
  showDot,
  showSci,
  showTheta,
  stateOf,
} from "../../../src/widgets/shortest-arc/readout";

const DEG = Math.PI / 180;
/** fromTo keeps rotate(q, â) within a few float64 ulps of b̂ (src/math/quat.ts). */
const ULPS = 16 * Number.EPSILON;

function line(s: ReturnType<typeof stateOf>, name: string): string {
  return readoutLines(s).find((l) => l.name === name)?.text ?? "";
}

const direction = fc
  .tuple(
    fc.double({ min: -5, max: 5, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
  )
  .map(([x, y, z]) => V.vec3(x, y, z))
  .filter((v) => V.length(v) > 1e-3);

describe("the readout", () => {
  it("shows the lesson's worked example: (1, 0, 0) onto (0, 2, 0) is the quarter turn (0.7071, 0, 0, 0.7071)", () => {
    const s = stateOf(V.vec3(1, 0, 0), V.vec3(0, 2, 0));
    expect(line(s, "q")).toBe("q = (0.7071, 0.0000, 0.0000, 0.7071)");
    expect(line(s, "theta")).toBe("θ = 90.0000°");
    expect(line(s, "axis")).toBe("axis r̂ = (0.0000, 0.0000, 1.0000)");
    expect(s.case).toBe("general");
    expect(caseSentence(s)).toBe("");
  });

  it("is fromTo's q for every pair, a unit quaternion that turns â onto b̂", () => {
    fc.assert(
      fc.property(direction, direction, (a, b) => {
        const s = stateOf(a, b);
        expect(s.q).toEqual(fromTo(a, b));
        expect(Math.abs(s.norm - 1)).toBeLessThan(ULPS);
        expect(s.residual).toBeLessThan(ULPS);
        expect(s.residual).toBe(V.length(V.sub(rotate(s.q, V.normalize(a)), V.normalize(b))));
      }),
    );
  });

  it("shows Melax's (s/2, r/s) with |·|² = s²/4 + |r|²/s² = 1, and the slide's (2s, r/s) with its norm √8.5", () => {
    const tex = readoutTex(stateOf(V.vec3(1, 0, 0), V.vec3(0, 1, 0)));
    expect(tex).toContain("= 1.4142"); // s = √2
    expect(tex).toContain("= 0.5 + 0.5 = 1");
    expect(tex).toContain(`= ${Math.sqrt(8.5).toFixed(4)} \\ne 1`);
  });

  it("writes the slide's norm as 1 + a difference near antiparallel, where four decimals would say 1 ≠ 1", () => {
    const delta = 5e-6;
    const s = stateOf(V.vec3(1, 0, 0), V.vec3(-Math.cos(delta), Math.sin(delta), 0));
    const slide = Math.sqrt(4 * s.s * s.s + (s.rLength * s.rLength) / (s.s * s.s));
    expect(Math.abs(slide - 1)).toBeLessThan(1e-4);
    expect(slide).not.toBe(1);
    expect(readoutTex(s)).toMatch(/\\right\| &= 1 [+-] \d\.\d \\times 10\^\{-\d+\} \\ne 1/u);
    expect(readoutTex(s)).not.toMatch(/&= 1 \\ne 1/u);
  });

  it("says when a and b are exactly antiparallel which half-turn fromTo chose: about +Y for z onto −z, q = (0, 0, 1, 0)", () => {
    const s = stateOf(V.vec3(0, 0, 1), V.vec3(0, 0, -1));
    expect(s.case).toBe("antiparallel");
    expect(line(s, "q")).toBe("q = (0.0000, 0.0000, 1.0000, 0.0000)");
    const said = caseSentence(s);
    expect(said).toMatch(/exactly antiparallel/u);
    expect(said).toMatch(/collinearity check/u);
    expect(said).toContain("u = (0.0000, 1.0000, 0.0000)");
    expect(said).toMatch(/nearest world up \(\+Y\)/u);
    expect(line(s, "case")).toBe(said);
  });

  it("says fromTo turns about the perpendicular nearest +X when â lies near the Y axis", () => {
    const s = stateOf(V.vec3(0, 1, 0), V.vec3(0, -3, 0));
    expect(s.case).toBe("antiparallel");
    expect(caseSentence(s)).toMatch(/nearest \+X, because â is within about 25° of the Y axis/u);
    expect(caseSentence(s)).toContain("u = (1.0000, 0.0000, 0.0000)");
    expect(s.q).toEqual(fromTo(V.vec3(0, 1, 0), V.vec3(0, -3, 0)));
  });

  it("names the half-turn's axis as the one fromTo returns, for antiparallel pairs in every direction", () => {
    fc.assert(
      fc.property(direction, fc.double({ min: 0.1, max: 10, noNaN: true }), (a, k) => {
        const s = stateOf(a, V.scale(a, -k));
        fc.pre(s.case === "antiparallel");
        const u = V.vec3(s.q.x, s.q.y, s.q.z);
        expect(s.q.w).toBe(0);
        expect(Math.abs(V.dot(u, s.ah))).toBeLessThan(ULPS);
        expect(caseSentence(s)).toContain(
          `u = (${[u.x, u.y, u.z].map((n) => (Math.abs(n) < 5e-5 ? "0.0000" : n.toFixed(4).replace("-", "\u2212"))).join(", ")})`,
        );
      }),
    );
  });

  it("says an exactly parallel pair is the identity, and that Melax's s = 2 handles it", () => {
    const s = stateOf(V.vec3(1, 2, 3), V.vec3(2, 4, 6));
    expect(s.case).toBe("parallel");
    expect(line(s, "axis")).toBe("axis r̂: none, q is the identity");
    expect(caseSentence(s)).toMatch(/s = 2/u);
  });

  it("warns near antiparallel that the axis swings, and writes 180° − θ when four decimals would hide it", () => {
    const s = stateOf(V.vec3(0, 0, 1), V.vec3(0, 0.05, -1));
    expect(caseSentence(s)).toMatch(/^Nearly antiparallel \(180° − θ = 2\.8624°\)/u);
    expect(showTheta(Math.PI - 1e-7)).toBe(`θ = 180.0000° (180° \u2212 θ = ${showSci(1e-7 / DEG, 3)}°)`);
    expect(showDot(Math.cos(1e-4))).toBe(`1 \u2212 ${showSci(1 - Math.cos(1e-4), 3)}`);
    expect(showDot(-Math.cos(1e-4))).toBe(`\u22121 + ${showSci(1 - Math.cos(1e-4), 3)}`);
  });

  it("writes errors as powers of ten, with a true minus and ∞ for no answer", () => {
    expect(showSci(3.4e-8)).toBe("3.4 × 10\u207b\u2078");
    expect(showSci(0)).toBe("0");
    expect(showSci(Infinity)).toBe("\u221e");
    expect(showSci(-2.5e-3)).toBe("\u22122.5 × 10\u207b\u00b3");
  });

  it("reports the float32 comparison for the pair: near antiparallel by 0.005°, Melax's trick fails and says why", () => {
    const a = V.vec3(0, 0, 1);
    const b = V.vec3(0, Math.sin(0.005 * DEG), -Math.cos(0.005 * DEG));
    const s = stateOf(a, b);
    expect(s.melax32.error).toBe(Infinity);
    expect(line(s, "melax32")).toMatch(/fails: s rounded to 0, so r\/s is infinite/u);
    expect(Number.isFinite(s.arccos32.error)).toBe(true);
  });

  it("typesets with KaTeX, throwOnError, for every kind of pair the presets make", () => {
    const a = V.vec3(0.3, -0.5, 0.8);
    const ah = V.normalize(a);
    const u = V.perpendicular(ah);
    const at = (deg: number) => V.add(V.scale(ah, Math.cos(deg * DEG)), V.scale(u, Math.sin(deg * DEG)));
    for (const b of [u, at(0.005), at(1e-6), V.neg(a), at(180 - 0.005), at(180 - 1e-6), a, at(37)]) {
      const tex = readoutTex(stateOf(a, b));
      expect(() => katex.renderToString(tex, { displayMode: true, throwOnError: true }), tex).not.toThrow();
    }
  });

  it("is what the build typesets for the lesson's two widgets", () => {
    for (const [a, b] of [
      ["1,0,0", "0,1,0"],
      ["0,0,1", "0,0.05,-1"],
    ] as const) {
      const built = PRERENDER["shortest-arc"]?.(
        new Map([
          ["a", a],
          ["b", b],
        ]),
      );
      const [ax = 0, ay = 0, az = 0] = a.split(",").map(Number);
      const [bx = 0, by = 0, bz = 0] = b.split(",").map(Number);
      expect(built).toBe(readoutTex(stateOf(V.vec3(ax, ay, az), V.vec3(bx, by, bz))));
    }
  });
});

describe("the plot", () => {
  const parallel = sweep("parallel");
  const antiparallel = sweep("antiparallel");

  it("puts 10⁻⁵° at the left edge and 90° at the right, 10⁻⁹ at the bottom and 10 at the top", () => {
    expect(xOf(1e-5).x).toBeCloseTo(PANEL.left, 9);
    expect(xOf(90).x).toBeCloseTo(PANEL.width - PANEL.right, 9);
    expect(yOf(10 ** ERROR_MIN_EXP).y).toBeCloseTo(PANEL.height - PANEL.bottom, 9);
    expect(yOf(10 ** ERROR_MAX_EXP).y).toBeCloseTo(PANEL.top, 9);
  });

  it("clamps what lies outside to the edges, and says so; a failure goes in the band above", () => {
    expect(xOf(0)).toEqual({ x: PANEL.left, clamped: true });
    expect(yOf(0).clamped).toBe(true);
    expect(yOf(1e3)).toEqual({ y: PANEL.top, fail: false, clamped: true });
    expect(yOf(Infinity)).toEqual({ y: FAIL_Y, fail: true, clamped: false });
    expect(yOf(NaN).fail).toBe(true);
  });

  it("breaks Melax's line near antiparallel where it fails: one piece, starting beyond the failures", () => {
    const d = seriesPath(antiparallel, "melax");
    expect(d.match(/M/gu)).toHaveLength(1);
    const firstFinite = antiparallel.find((p) => Number.isFinite(p.melax));
    expect(d.startsWith(`M${(Math.round(xOf(firstFinite!.fromEndDeg).x * 10) / 10).toString()} `)).toBe(true);
    expect(seriesPath(parallel, "arccos").match(/L/gu)).toHaveLength(parallel.length - 1);
  });

  it("marks the current pair in the panel of its end, at its angle from that end", () => {
    const m = pairMark(stateOf(V.vec3(1, 0, 0), V.vec3(0, 1, 0)));
    expect(m.end).toBe("parallel");
    expect(m.fromEndDeg).toBeCloseTo(90, 12);
    const anti = pairMark(stateOf(V.vec3(0, 0, 1), V.vec3(0, 0, -1)));
    expect(anti.end).toBe("antiparallel");
    expect(anti.fromEndDeg).toBe(0);
    expect(anti.clampedX).toBe(true);
  });

  it("has a table row per decade of the angle and one at 90°, for a reader who cannot see the plot", () => {
    const rows = tableRows(parallel);
    expect(rows.map((r) => Number(r.fromEndDeg.toPrecision(1)))).toEqual([
      1e-5, 1e-4, 1e-3, 1e-2, 0.1, 1, 10, 90,
    ]);
  });

  it("says what the series show, with the numbers measured from them", () => {
    const f = findings(parallel, antiparallel);
    expect(f.melaxWins).toBe(f.anglesBelow10);
    expect(f.melaxFailsNearParallel).toBe(0);
    expect(f.arccosFailsNearAnti).toBe(0);
    expect(f.worstRatio).toBeGreaterThan(1e3);
    // Where float32 rounds â·b̂ to ±1: below about √(2 · 2⁻²⁴) rad = 0.02°, at both ends.
    const edge = Math.sqrt(2 * 2 ** -24) / DEG;
    expect(f.identityBelowDeg).toBeGreaterThan(edge / 2);
    expect(f.identityBelowDeg).toBeLessThan(edge * 2);
    expect(f.melaxFailsBelowDeg).toBeGreaterThan(edge / 2);
    expect(f.melaxFailsBelowDeg).toBeLessThan(edge * 2);
    const said = summary(f);
    expect(said.parallel).toContain(`worse at all ${f.anglesBelow10} angles below 10°`);
    expect(said.parallel).toContain(showSci(f.melaxMaxNearParallel));
    // acos(1 − 2⁻²⁴) ≈ √(2 · 2⁻²⁴): the arccos way's worst pair at the tiniest angles.
    expect(f.arccosWorstTiny / Math.sqrt(2 * 2 ** -24)).toBeCloseTo(1, 1);
    expect(said.parallel).toContain(`${showSci(f.arccosWorstTiny)} rad however small the angle`);
    expect(said.antiparallel).toMatch(/the trick fails/u);
    expect(said.antiparallel).toMatch(/collinearity check on \|r\| does not catch it/u);
  });
});

describe("the presets' small angle", () => {
  it("0.005° is inside the band where float32 rounds â·b̂ to ±1, at both ends", () => {
    const a = V.vec3(1, 0, 0);
    const near = V.vec3(Math.cos(0.005 * DEG), Math.sin(0.005 * DEG), 0);
    expect(stateOf(a, near).arccos32.theta).toBe(0);
    expect(norm(stateOf(a, near).melax32.q)).toBeCloseTo(1, 7);
    expect(stateOf(a, V.neg(near)).melax32.s).toBe(0);
  });
});

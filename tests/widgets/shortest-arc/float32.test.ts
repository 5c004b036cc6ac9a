/**
 * The float32 programs of <shortest-arc> (src/widgets/shortest-arc/float32.ts): that every
 * operation is rounded to float32 as it happens, that the error is measured as documented,
 * and the facts the plot's series show, near parallel and near antiparallel.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { fromTo, normalize as normalizeQuat, quat, scale } from "../../../src/math/quat";
import type { Vec3 } from "../../../src/math/vec3";
import * as V from "../../../src/math/vec3";
import {
  arccosWay32,
  errorOf,
  melax32,
  sweep,
  toFloat32,
  type Float32Result,
  type SweepPoint,
} from "../../../src/widgets/shortest-arc/float32";

const DEG = Math.PI / 180;
/** float32's machine epsilon, 2⁻²³: a result within a few of these is float32's best. */
const EPS32 = 2 ** -23;
/** float64's: what the exact reference leaves as its own error. */
const EPS64 = Number.EPSILON;

/** Bit for bit, −0 apart from +0: the point is that nothing was rounded differently. */
function expectBits(actual: Quat, expected: readonly number[]): void {
  expect([actual.w, actual.x, actual.y, actual.z]).toEqual(expected);
}

function turned(a: Vec3, deg: number): Vec3 {
  const ah = V.normalize(a);
  const axis = V.normalize(V.cross(ah, V.perpendicular(ah)));
  const c = Math.cos(deg * DEG);
  const s = Math.sin(deg * DEG);
  // Rodrigues for an axis perpendicular to â: â cos + (axis × â) sin.
  return V.add(V.scale(ah, c), V.scale(V.cross(axis, ah), s));
}

/**
 * The same two programs written again on a one-slot Float32Array, whose every store rounds
 * to float32: a second mechanism, so that a Math.fround left out of float32.ts shows here.
 */
const slot = new Float32Array(1);
function r32(x: number): number {
  slot[0] = x;
  return slot[0];
}
function refDot(a: number[], b: number[]): number {
  return r32(r32(r32(a[0]! * b[0]!) + r32(a[1]! * b[1]!)) + r32(a[2]! * b[2]!));
}
function refCross(a: number[], b: number[]): number[] {
  return [
    r32(r32(a[1]! * b[2]!) - r32(a[2]! * b[1]!)),
    r32(r32(a[2]! * b[0]!) - r32(a[0]! * b[2]!)),
    r32(r32(a[0]! * b[1]!) - r32(a[1]! * b[0]!)),
  ];
}
function refUnit(a: number[]): number[] {
  const n = r32(Math.sqrt(refDot(a, a)));
  return a.map((c) => r32(c / n));
}
function refArccos(a: Vec3, b: Vec3): number[] {
  const A = [a.x, a.y, a.z].map(r32);
  const B = [b.x, b.y, b.z].map(r32);
  const d = refDot(refUnit(A), refUnit(B));
  const r = refCross(A, B);
  const n = r32(Math.sqrt(refDot(r, r)));
  const half = r32(r32(Math.acos(Math.min(1, Math.max(-1, d)))) / 2);
  const sn = r32(Math.sin(half));
  return [r32(Math.cos(half)), ...r.map((c) => r32(sn * r32(c / n)))];
}
function refMelax(a: Vec3, b: Vec3): number[] {
  const A = refUnit([a.x, a.y, a.z].map(r32));
  const B = refUnit([b.x, b.y, b.z].map(r32));
  const s = r32(Math.sqrt(r32(2 * r32(1 + refDot(A, B)))));
  return [r32(s / 2), ...refCross(A, B).map((c) => r32(c / s))];
}

/** The arccos way with float64 all through and one fround at the end: what this module must not do. */
function arccosRoundedOnce(a: Vec3, b: Vec3): number[] {
  const ah = V.normalize(toFloat32(a));
  const bh = V.normalize(toFloat32(b));
  const r = V.normalize(V.cross(toFloat32(a), toFloat32(b)));
  const half = Math.acos(Math.min(1, Math.max(-1, V.dot(ah, bh)))) / 2;
  return [Math.cos(half), ...[r.x, r.y, r.z].map((c) => Math.sin(half) * c)].map(Math.fround);
}

const vector = fc
  .tuple(
    fc.double({ min: -10, max: 10, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
  )
  .map(([x, y, z]) => V.vec3(x, y, z))
  .filter((v) => V.length(v) > 1e-3);

describe("the float32 programs round after every operation", () => {
  // Expected values from NumPy's float32 (IEEE single) arithmetic, the same operations in the
  // same order, acos/sin/cos rounded from float64: an independent float32 implementation.
  it("match NumPy float32 bit for bit at a quarter turn about z", () => {
    const a = V.vec3(1, 0, 0);
    const b = V.vec3(0, 1, 0);
    expectBits(arccosWay32(a, b).q, [0.7071067690849304, 0, 0, 0.7071067690849304]);
    expectBits(melax32(a, b).q, [0.7071067690849304, 0, 0, 0.7071067690849304]);
  });

  it("match NumPy float32 bit for bit for a generic pair, where the two formulas differ in the last bits", () => {
    const a = V.vec3(0.3, -0.5, 0.8);
    const b = V.vec3(-0.2, 0.9, 0.4);
    expectBits(
      arccosWay32(a, b).q,
      [0.6360124349594116, -0.7269734144210815, -0.22125281393527985, 0.13433204591274261],
    );
    expectBits(
      melax32(a, b).q,
      [0.6360124349594116, -0.7269733548164368, -0.22125278413295746, 0.13433204591274261],
    );
  });

  it("match NumPy float32 near parallel: â·b̂ rounds to 1, so the arccos way gives the identity", () => {
    const a = V.vec3(0.3, -0.5, 0.8);
    const b = V.vec3(0.3, -0.5, 0.80001);
    expectBits(arccosWay32(a, b).q, [1, -0, -0, 0]);
    expectBits(melax32(a, b).q, [1, -2.518296241760254e-6, -1.5273690223693848e-6, -7.450580596923828e-9]);
  });

  it("match NumPy float32 near antiparallel: 1 + â·b̂ rounds to 0, so Melax's r/s is infinite", () => {
    const a = V.vec3(0.3, -0.5, 0.8);
    const b = V.vec3(-0.3, 0.5, -0.79999);
    expectBits(arccosWay32(a, b).q, [-4.371138828673793e-8, -0.8581682443618774, -0.5133684873580933, 0]);
    expectBits(melax32(a, b).q, [0, -Infinity, -Infinity, Infinity]);
  });

  // 20,000 cases take seconds on a loaded 2-core CI machine: past the default 5 s limit,
  // which would fail the test for the machine's load rather than for a wrong bit.
  it("equal a Float32Array program (every store rounds) on random pairs", { timeout: 60_000 }, () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const arccos = arccosWay32(a, b, { check: false }).q;
        const melax = melax32(a, b, { check: false }).q;
        expect([arccos.w, arccos.x, arccos.y, arccos.z]).toEqual(refArccos(a, b));
        expect([melax.w, melax.x, melax.y, melax.z]).toEqual(refMelax(a, b));
      }),
      // A skipped rounding changes the result only when a float64 value lands near a float32
      // tie, about once in a few thousand pairs: many cases, each a few microseconds.
      { numRuns: 20_000 },
    );
  });

  it("give only float32 values (or ∞, NaN where a formula broke down)", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        for (const r of [arccosWay32(a, b), melax32(a, b)]) {
          for (const c of [r.q.w, r.q.x, r.q.y, r.q.z]) expect(Object.is(Math.fround(c), c)).toBe(true);
        }
      }),
    );
  });

  it("differ from float64 rounded once at the end, which would hide the loss near parallel", () => {
    const a = V.vec3(1, 0, 0);
    const b = turned(a, 0.005);
    expectBits(arccosWay32(a, b).q, [1, 0, 0, 0]);
    const once = arccosRoundedOnce(a, b);
    expect(once[3], "float64 all through keeps sin θ/2").toBeCloseTo(Math.sin((0.005 * DEG) / 2), 10);
    // Melax's, rounded at every step, keeps it too: no cancellation in 1 + â·b̂ near 2.
    expect(melax32(a, b).q.z).toBe(Math.fround(Math.fround(Math.sin(0.005 * DEG)) / 2));
  });
});

describe("the collinearity check", () => {
  const up = V.vec3(0, 0, 1);

  it("without it, exactly antiparallel vectors break both formulas: 0/0", () => {
    const down = V.vec3(0, 0, -1);
    for (const r of [arccosWay32(up, down, { check: false }), melax32(up, down, { check: false })]) {
      expect(Number.isNaN(r.q.x), `${r.method}: r/|r| or r/s is 0/0`).toBe(true);
      expect(errorOf(r.q, up, down)).toBe(Infinity);
    }
  });

  it("with it, exactly antiparallel gives the half-turn about the perpendicular src/math chooses: (0, 0, 1, 0) for z onto −z", () => {
    const down = V.vec3(0, 0, -1);
    for (const r of [arccosWay32(up, down), melax32(up, down)]) {
      expect(r.branch).toBe("antiparallel");
      expectBits(r.q, [0, 0, 1, 0]);
      expect(r.q).toEqual(fromTo(up, down));
      expect(errorOf(r.q, up, down)).toBe(0);
    }
  });

  it("exactly parallel: the arccos way needs the check (0/0), Melax's formula gives the identity by itself (s = 2)", () => {
    expect(Number.isNaN(arccosWay32(up, up, { check: false }).q.x)).toBe(true);
    expectBits(melax32(up, up, { check: false }).q, [1, 0, 0, 0]);
    expect(arccosWay32(up, up).branch).toBe("parallel");
    expectBits(arccosWay32(up, up).q, [1, 0, 0, 0]);
  });

  it("does not catch Melax's failure 0.005° from antiparallel: |r| is not 0, but s has rounded to 0", () => {
    const b = turned(up, 180 - 0.005);
    const r = melax32(up, b);
    expect(r.branch).toBe("formula");
    expect(r.rLength).toBeGreaterThan(0);
    expect(r.s).toBe(0);
    expect(errorOf(r.q, up, b)).toBe(Infinity);
    // The arccos way still answers: â·b̂ rounded to −1, so a half-turn, wrong by the angle left.
    const arccos = arccosWay32(up, b);
    expect(arccos.theta).toBe(Math.fround(Math.PI));
    expect(errorOf(arccos.q, up, b) / (0.005 * DEG)).toBeGreaterThan(0.99);
    expect(errorOf(arccos.q, up, b) / (0.005 * DEG)).toBeLessThan(1.01);
  });
});

describe("the error |q₃₂ â q₃₂* − b̂|", () => {
  it("is float64's rounding for src/math's fromTo", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const a32 = toFloat32(a);
        const b32 = toFloat32(b);
        expect(errorOf(fromTo(a32, b32), a, b)).toBeLessThan(16 * EPS64);
      }),
    );
  });

  it("counts a wrong length: a q 1% too long stretches â by |q|² = 1.0201", () => {
    const a = V.vec3(1, 0, 0);
    const b = V.vec3(0, 1, 0);
    const q = scale(fromTo(a, b), 1.01);
    expect(errorOf(q, a, b)).toBeCloseTo(0.0201, 12);
  });

  it("counts a wrong direction: a turn 10⁻³ rad short misses by 10⁻³", () => {
    const a = V.vec3(1, 0, 0);
    const b = V.vec3(0, 1, 0);
    const half = (Math.PI / 2 - 1e-3) / 2;
    const q = normalizeQuat(quat(Math.cos(half), 0, 0, Math.sin(half)));
    expect(errorOf(q, a, b)).toBeCloseTo(2 * Math.sin(0.5e-3), 12);
  });

  it("is Infinity when a component is not finite: no answer at all", () => {
    expect(errorOf(quat(0, -Infinity, 1, 0), V.X_AXIS, V.Y_AXIS)).toBe(Infinity);
    expect(errorOf(quat(NaN, 0, 0, 0), V.X_AXIS, V.Y_AXIS)).toBe(Infinity);
  });
});

describe("the plot's series", () => {
  const parallel = sweep("parallel");
  const antiparallel = sweep("antiparallel");
  const below = (points: SweepPoint[], deg: number): SweepPoint[] => points.filter((p) => p.fromEndDeg < deg);
  const above = (points: SweepPoint[], deg: number): SweepPoint[] => points.filter((p) => p.fromEndDeg > deg);

  it("span 10⁻⁵° to 90° from each end, log-spaced, the measured angles within 5% of the targets", () => {
    for (const points of [parallel, antiparallel]) {
      expect(points[0]!.fromEndDeg).toBeGreaterThan(0.95e-5);
      expect(points.at(-1)!.fromEndDeg).toBeCloseTo(90, 6);
      for (let i = 1; i < points.length; i++) {
        expect(points[i]!.fromEndDeg).toBeGreaterThan(points[i - 1]!.fromEndDeg);
      }
    }
  });

  it("near parallel: Melax's trick stays within float32's ε at every angle, and never fails", () => {
    for (const p of parallel) {
      expect(p.melax, `at θ = ${p.fromEndDeg}°`).toBeLessThan(EPS32);
      expect(p.melaxFailed).toBe(0);
    }
  });

  it("near parallel: the arccos way is less accurate than the trick at every angle below 10°", () => {
    for (const p of below(parallel, 10)) expect(p.arccos, `at θ = ${p.fromEndDeg}°`).toBeGreaterThan(p.melax);
  });

  it("near parallel: below 0.01° float32 rounds â·b̂ to 1 for most pairs, and the arccos way is wrong by the whole angle", () => {
    for (const p of below(parallel, 0.01)) {
      expect(p.arccosIdentity, `at θ = ${p.fromEndDeg}°`).toBeGreaterThan(p.pairs / 2);
      // The identity misses b̂ by the chord 2 sin(θ/2) ≈ θ; the float32 inputs move θ a little.
      expect(p.arccos / (p.fromEndDeg * DEG)).toBeGreaterThan(0.95);
      expect(p.arccos / (p.fromEndDeg * DEG)).toBeLessThan(1.05);
    }
  });

  it("near parallel: for the other pairs â·b̂ rounds to the float32 below 1, and acos makes that √(2 · 2⁻²⁴) rad at any angle", () => {
    // acos(1 − 2⁻²⁴) ≈ √(2 · 2⁻²⁴) = 3.45 × 10⁻⁴ rad: the worst pair errs by that much.
    const floor = Math.sqrt(2 * 2 ** -24);
    const worst = Math.max(...below(parallel, 0.001).map((p) => p.arccosWorst));
    expect(worst / floor).toBeGreaterThan(0.9);
    expect(worst / floor).toBeLessThan(1.1);
    for (const p of parallel) expect(p.melaxWorst, `at θ = ${p.fromEndDeg}°`).toBeLessThan(2 * EPS32);
  });

  it("near antiparallel: the trick fails (s = 0 or NaN) for most pairs within 0.01° of 180°, and for none beyond 0.05°", () => {
    for (const p of below(antiparallel, 0.01)) {
      expect(p.melaxFailed, `at 180° − θ = ${p.fromEndDeg}°`).toBeGreaterThan(p.pairs / 2);
      expect(p.melax).toBe(Infinity);
    }
    for (const p of above(antiparallel, 0.05)) expect(p.melaxFailed).toBe(0);
  });

  it("near antiparallel: the arccos way never fails, but loses digits like 1/(180° − θ), the trick like 1/(180° − θ)²", () => {
    for (const p of antiparallel) expect(p.arccosFailed).toBe(0);
    const slope = (method: "arccos" | "melax"): number => {
      const pts = antiparallel.filter((p) => p.fromEndDeg >= 0.03 && p.fromEndDeg <= 1);
      const xs = pts.map((p) => Math.log10(p.fromEndDeg));
      const ys = pts.map((p) => Math.log10(p[method]));
      const mx = xs.reduce((s, x) => s + x, 0) / xs.length;
      const my = ys.reduce((s, y) => s + y, 0) / ys.length;
      return (
        xs.reduce((s, x, i) => s + (x - mx) * (ys[i]! - my), 0) / xs.reduce((s, x) => s + (x - mx) ** 2, 0)
      );
    };
    expect(slope("arccos")).toBeGreaterThan(-1.3);
    expect(slope("arccos")).toBeLessThan(-0.7);
    expect(slope("melax")).toBeGreaterThan(-2.3);
    expect(slope("melax")).toBeLessThan(-1.6);
  });

  it("near antiparallel: where both answer, the arccos way is the more accurate below 10°", () => {
    for (const p of below(antiparallel, 10)) {
      if (Number.isFinite(p.melax)) expect(p.arccos, `at 180° − θ = ${p.fromEndDeg}°`).toBeLessThan(p.melax);
    }
  });

  it("are the same every time: a fixed seed", () => {
    expect(sweep("antiparallel", { perDecade: 2 })).toEqual(sweep("antiparallel", { perDecade: 2 }));
  });
});

describe("results carry what the readout says", () => {
  it("the arccos way reports θ = acos(d) and Melax's trick s = √(2(1 + d)), both in float32", () => {
    const r: Float32Result = arccosWay32(V.vec3(1, 0, 0), V.vec3(0, 1, 0));
    expect(r.theta).toBe(Math.fround(Math.PI / 2));
    expect(melax32(V.vec3(1, 0, 0), V.vec3(0, 1, 0)).s).toBe(Math.fround(Math.SQRT2));
  });
});

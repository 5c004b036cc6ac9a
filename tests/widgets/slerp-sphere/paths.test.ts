/**
 * The 3D paths of <slerp-sphere>: the tip of a vector turned by each method's quaternion,
 * by q v q⁻¹ and by the slides' q v q*.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Method } from "../../../src/math/interp-series";
import { METHODS, interpolateBy } from "../../../src/math/interp-series";
import * as Q from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import {
  PATH_STEPS,
  TICK_EVERY,
  sampleTips,
  tickFrames,
  tipOf,
} from "../../../src/widgets/slerp-sphere/paths";
import { CHAIN, RUNS, expectClose, tUnit, unitQuat, vector } from "../../math/support";

/** The tips are unit-sized vectors a few products deep: a batch kernel, a sandwich product. */
const TIP = 1e-12;

function tipAt(points: Float64Array, i: number): V.Vec3 {
  return V.vec3(points[3 * i]!, points[3 * i + 1]!, points[3 * i + 2]!);
}

const unitVector = vector.map((v) => V.normalize(v));
const method = fc.constantFrom<Method>(...METHODS);

describe("the tip sampler", () => {
  it("puts sample i at the tip of v turned by the method's quaternion at t = i/n, by either rule", () => {
    const out = new Float64Array(3 * (PATH_STEPS + 1));
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, method, fc.boolean(), (p, q, v, m, conjugate) => {
        const rule = conjugate ? "conjugate" : "inverse";
        sampleTips(out, m, p, q, v, rule);
        for (const i of [0, 7, 40, 63, PATH_STEPS]) {
          const r = interpolateBy(m, p, q, i / PATH_STEPS, { shortest: false });
          expectClose(tipAt(out, i), conjugate ? Q.rotateByConjugate(r, v) : Q.rotate(r, v), TIP);
        }
      }),
      { numRuns: 500 },
    );
  });

  it("starts at p's tip and ends at the end's tip, whichever of ±q the end is: both are one rotation", () => {
    const out = new Float64Array(3 * (PATH_STEPS + 1));
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, method, (p, q, v, m) => {
        for (const end of [q, Q.neg(q)]) {
          sampleTips(out, m, p, end, v, "inverse");
          expectClose(tipAt(out, 0), Q.rotate(p, v), TIP);
          expectClose(tipAt(out, PATH_STEPS), Q.rotate(q, v), TIP);
        }
      }),
      { numRuns: 500 },
    );
  });
});

describe("q v q⁻¹ and q v q*", () => {
  it("with q v q⁻¹, lerp and nlerp turn v to the same point at every t: their paths coincide", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, tUnit, fc.boolean(), (p, q, v, t, shortest) => {
        const l = interpolateBy("lerp", p, q, t, { shortest });
        fc.pre(Q.norm(l) > 1e-6);
        const n = interpolateBy("nlerp", p, q, t, { shortest });
        expectClose(tipOf(l, v, "inverse")!, tipOf(n, v, "inverse")!, CHAIN / Q.normSq(l));
      }),
      { numRuns: RUNS },
    );
  });

  it("with q v q*, raw lerp's tip shrinks to |lerp|² of the sphere's radius, along nlerp's direction", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, tUnit, fc.boolean(), (p, q, v, t, shortest) => {
        const l = interpolateBy("lerp", p, q, t, { shortest });
        const n = interpolateBy("nlerp", p, q, t, { shortest });
        const tip = tipOf(l, v, "conjugate")!;
        expect(Math.abs(V.length(tip) - Q.normSq(l))).toBeLessThan(CHAIN);
        fc.pre(Q.norm(l) > 1e-6);
        expectClose(V.scale(tip, 1 / Q.normSq(l)), tipOf(n, v, "inverse")!, CHAIN / Q.normSq(l));
      }),
      { numRuns: RUNS },
    );
  });

  it("shrinks lerp's tip to cos²(α/2) at t = ½ in the lesson's example: cos² 22.5° ≈ 0.854", () => {
    const q = Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0);
    const tip = tipOf(interpolateBy("lerp", Q.IDENTITY, q, 0.5), V.Z_AXIS, "conjugate")!;
    expect(V.length(tip)).toBeCloseTo(Math.cos(Math.PI / 8) ** 2, 14);
    // Half of the quarter turn about x: +Z turned by 45° towards −Y.
    expectClose(V.normalize(tip), V.vec3(0, -Math.SQRT1_2, Math.SQRT1_2), CHAIN);
  });

  it("with q v q*, nlerp, slerp and fast slerp stay on the unit sphere: their quaternions have length 1", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, tUnit, fc.boolean(), (p, q, v, t, shortest) => {
        for (const m of ["nlerp", "slerp", "fast"] as const) {
          const tip = tipOf(interpolateBy(m, p, q, t, { shortest }), v, "conjugate")!;
          expect(Math.abs(V.length(tip) - 1)).toBeLessThan(CHAIN);
        }
      }),
      { numRuns: RUNS },
    );
  });

  it("gives lerp through 0 (q = −p on the long way, t = ½) no tip under q v q⁻¹, and the centre under q v q*", () => {
    const p = Q.normalize(Q.quat(0.3, -0.5, 0.7, 0.1));
    const zero = interpolateBy("lerp", p, Q.neg(p), 0.5, { shortest: false });
    expect(Q.normSq(zero)).toBe(0);
    expect(tipOf(zero, V.X_AXIS, "inverse")).toBeNull();
    expectClose(tipOf(zero, V.X_AXIS, "conjugate")!, V.ZERO, 0);
    const out = new Float64Array(3 * (PATH_STEPS + 1));
    sampleTips(out, "lerp", p, Q.neg(p), V.X_AXIS, "inverse");
    expect(Number.isNaN(out[3 * (PATH_STEPS / 2)])).toBe(true);
    expect(tickFrames(out)[5]).toBeNull();
  });
});

describe("the ticks", () => {
  it("fall at t = 0, 0.1, …, 1, each bar across the path and tangent to the sphere", () => {
    const out = new Float64Array(3 * (PATH_STEPS + 1));
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, method, (p, q, v, m) => {
        fc.pre(Q.angleBetween(p, q) > 1e-3);
        sampleTips(out, m, p, q, v, "inverse");
        const frames = tickFrames(out);
        expect(frames).toHaveLength(PATH_STEPS / TICK_EVERY + 1);
        frames.forEach((f, k) => {
          expect(f).not.toBeNull();
          const r = interpolateBy(m, p, q, k / 10, { shortest: false });
          expectClose(f!.at, Q.rotate(r, v), TIP);
          expect(Math.abs(V.dot(f!.across, f!.along))).toBeLessThan(1e-9);
          expect(Math.abs(V.dot(f!.across, V.normalize(f!.at)))).toBeLessThan(1e-9);
        });
      }),
      { numRuns: 300 },
    );
  });

  it("are evenly spaced for slerp and bunched at the ends for nlerp: uneven speed shows as uneven spacing", () => {
    // A half turn about y (α = 90°, where nlerp strays most); +Z runs round the equator.
    const q = Q.quat(0, 0, 1, 0);
    const out = new Float64Array(3 * (PATH_STEPS + 1));
    const gaps = (m: Method): number[] => {
      sampleTips(out, m, Q.IDENTITY, q, V.Z_AXIS, "inverse");
      const at = tickFrames(out).map((f) => f!.at);
      return at.slice(1).map((a, k) => V.angleBetween(at[k]!, a));
    };
    const slerp = gaps("slerp");
    for (const g of slerp) expect(g).toBeCloseTo(Math.PI / 10, 12);
    const nlerp = gaps("nlerp");
    // Shorter than slerp's 18° at the ends, longer in the middle.
    expect(nlerp[0]!).toBeLessThan(slerp[0]! * 0.8);
    expect(nlerp[4]!).toBeGreaterThan(slerp[4]! * 1.2);
    const fast = gaps("fast");
    // Blow's corrected t evens them out: its worst gap is far nearer slerp's than nlerp's is.
    const worst = (gs: number[]): number => Math.max(...gs.map((g, k) => Math.abs(g - slerp[k]!)));
    expect(worst(fast)).toBeLessThan(worst(nlerp) / 4);
  });
});

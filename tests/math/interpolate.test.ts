import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { Quaternion } from "three";
import * as Q from "../../src/math/quat";
import * as I from "../../src/math/interpolate";
import { CHAIN, expectClose, prng, ROUNDING, RUNS, tUnit, unitQuat } from "./support";

const { slerp, nlerp, lerp, fastSlerp } = I;

/** The figures: max rotation-angle error against slerp over the short hemisphere. */
const NLERP_MAX_ERROR = 0.142; // rad, 8.15°, at a 180° turn (α = 90° on the sphere), t ≈ 0.24
const FAST_SLERP_MAX_ERROR = 1.84e-2; // rad, 1.06°, at a 180° turn, t ≈ 0.69
/** The bound: fast slerp stays under 2e-2 rad everywhere in the short hemisphere. */
const FAST_SLERP_BOUND = 2e-2;

/** A unit quaternion at sphere angle `alpha` from p, in a random direction. */
function partner(p: Q.Quat, alpha: number, rand: () => number): Q.Quat {
  const r = Q.quat(rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5);
  const u = Q.normalize(Q.sub(r, Q.scale(p, Q.dot(r, p))));
  return Q.add(Q.scale(p, Math.cos(alpha)), Q.scale(u, Math.sin(alpha)));
}

function randomUnit(rand: () => number): Q.Quat {
  return Q.normalize(Q.quat(rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5));
}

/** Max over t of the rotation-angle error of `f` against slerp for pairs at sphere angle alpha. */
function maxError(f: typeof slerp, p: Q.Quat, q: Q.Quat): number {
  let worst = 0;
  for (let n = 0; n <= 200; n++) {
    const t = n / 200;
    worst = Math.max(worst, Q.angleBetween(f(p, q, t), slerp(p, q, t)));
  }
  return worst;
}

describe("slerp", () => {
  it("keeps unit length and hits both endpoints", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        expect(Q.norm(slerp(p, q, t))).toBeCloseTo(1, 14);
        expectClose(slerp(p, q, 0), p, ROUNDING);
        const end = slerp(p, q, 1);
        expectClose(end, Q.dot(p, q) < 0 ? Q.neg(q) : q, ROUNDING);
      }),
      { numRuns: RUNS },
    );
  });

  it("moves at constant angular speed: the angle from p at t is t times the whole angle", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        const whole = Q.angleBetween(p, q);
        expect(Q.angleBetween(p, slerp(p, q, t))).toBeCloseTo(t * whole, 10);
      }),
      { numRuns: RUNS },
    );
  });

  it("agrees with three.js's Quaternion.slerp", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        // Above |p·q| = 0.9995 (arcs under 1.8°) three.js switches to nlerp, which is off
        // true slerp by up to ~1e-6 there: a comparison would measure three's shortcut.
        fc.pre(Math.abs(Q.dot(p, q)) < 0.9995);
        const a = new Quaternion(p.x, p.y, p.z, p.w);
        a.slerp(new Quaternion(q.x, q.y, q.z, q.w), t);
        expect(Q.sameRotation(slerp(p, q, t), Q.quat(a.w, a.x, a.y, a.z), 1e-7)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("gives no NaN for identical, nearly identical or antipodal inputs, either way round", () => {
    const rand = prng(3);
    for (let n = 0; n < 500; n++) {
      const p = randomUnit(rand);
      const close = partner(p, 10 ** (-20 + 19 * rand()), rand);
      for (const q of [p, close, Q.neg(p), Q.neg(close)]) {
        for (const shortest of [true, false]) {
          for (const t of [0, 0.25, 0.5, 1, rand()]) {
            const r = slerp(p, q, t, { shortest });
            expect(Q.isFiniteQuat(r)).toBe(true);
            expect(Q.norm(r)).toBeCloseTo(1, 12);
          }
        }
      }
    }
  });

  it("goes the short way by negating q when p·q < 0, and the long way when asked", () => {
    const p = Q.IDENTITY;
    const q = Q.neg(Q.fromAxisAngle({ x: 0, y: 0, z: 1 }, 1)); // p·q < 0, a 1 rad turn
    expect(Q.dot(p, q)).toBeLessThan(0);
    expect(Q.angleBetween(p, slerp(p, q, 0.5))).toBeCloseTo(0.5, 14);
    // The long way turns by 2π − 1 about −z: halfway it is (2π − 1)/2 about −z.
    const half = Q.toAxisAngle(slerp(p, q, 0.5, { shortest: false }));
    expect(half.angle).toBeCloseTo((2 * Math.PI - 1) / 2, 12);
    expectClose(half.axis, { x: 0, y: 0, z: -1 }, ROUNDING);
    expectClose(slerp(p, q, 1, { shortest: false }), q, ROUNDING);
  });

  it("from p to −p on the long way turns a full circle about p's own x axis: p (cos πt + i sin πt)", () => {
    fc.assert(
      fc.property(unitQuat, tUnit, (p, t) => {
        const r = slerp(p, Q.neg(p), t, { shortest: false });
        expectClose(r, Q.mul(p, Q.quat(Math.cos(Math.PI * t), Math.sin(Math.PI * t), 0, 0)), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("lerp and nlerp", () => {
  it("lerp is the raw (1 − t)p + tq, with |q(t)| = √(1 − 2t(1−t)(1 − cos α))", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        const cosA = Math.abs(Q.dot(p, q));
        expect(Q.norm(lerp(p, q, t))).toBeCloseTo(Math.sqrt(1 - 2 * t * (1 - t) * (1 - cosA)), 13);
      }),
      { numRuns: RUNS },
    );
  });

  it("lerp's norm dips to cos(α/2) at t = ½: its results are not unit quaternions", () => {
    const q = Q.fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI); // α = 90° on the sphere
    expect(Q.norm(lerp(Q.IDENTITY, q, 0.5))).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it("nlerp follows slerp's path but not its speed: it runs fast in the middle", () => {
    const q = Q.fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI);
    const step = (f: typeof slerp, t: number) =>
      Q.angleBetween(f(Q.IDENTITY, q, t), f(Q.IDENTITY, q, t + 0.01));
    expect(step(nlerp, 0.495)).toBeGreaterThan(1.5 * step(nlerp, 0));
    expect(step(slerp, 0.495)).toBeCloseTo(step(slerp, 0), 12);
    // Same path: at every t the nlerp rotation lies on slerp's great circle.
    for (const t of [0.1, 0.3, 0.7]) {
      const r = nlerp(Q.IDENTITY, q, t);
      expect(Math.abs(r.x) + Math.abs(r.z)).toBeLessThan(1e-15);
    }
  });

  it("nlerp's largest angle error against slerp is about 0.142 rad (8.15°), at a 180° turn", () => {
    const rand = prng(5);
    let worst = 0;
    for (let n = 0; n < 200; n++) {
      const p = randomUnit(rand);
      worst = Math.max(worst, maxError(nlerp, p, partner(p, (Math.PI / 2) * rand(), rand)));
    }
    const at180 = maxError(nlerp, Q.IDENTITY, Q.fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI));
    expect(at180).toBeCloseTo(NLERP_MAX_ERROR, 3);
    expect(worst).toBeLessThanOrEqual(at180 + 1e-12);
  });
});

describe("fast slerp (Blow, Game Developer, March 2002)", () => {
  it("its corrected t fixes 0, ½ and 1, and the slide's last line does not (it gives 1 + k at t = 0)", () => {
    for (const c of [0, 0.3, 0.9, 1]) {
      expect(I.fastSlerpT(0, c)).toBe(0);
      expect(I.fastSlerpT(0.5, c)).toBeCloseTo(0.5, 15);
      expect(I.fastSlerpT(1, c)).toBeCloseTo(1, 15);
      const k = I.FAST_SLERP_K * (1 - I.FAST_SLERP_ATTENUATION * c) ** 2;
      expect(I.fastSlerpTAsOnSlide(0, c)).toBeCloseTo(1 + k, 15);
    }
  });

  it("stays under 2e-2 rad of slerp everywhere in the short hemisphere, with a maximum of about 1.84e-2 rad at a 180° turn", () => {
    const rand = prng(9);
    let worst = 0;
    for (let n = 0; n < 300; n++) {
      const p = randomUnit(rand);
      worst = Math.max(worst, maxError(fastSlerp, p, partner(p, (Math.PI / 2) * rand(), rand)));
    }
    const at180 = maxError(fastSlerp, Q.IDENTITY, Q.fromAxisAngle({ x: 1, y: 1, z: 0 }, Math.PI));
    expect(worst).toBeLessThan(FAST_SLERP_BOUND);
    expect(at180).toBeCloseTo(FAST_SLERP_MAX_ERROR, 3);
    // Eight times better than nlerp, for one multiply-add chain more.
    expect(at180).toBeLessThan(NLERP_MAX_ERROR / 7);
  });

  it("takes cos α after the short-way flip: fastSlerp(p, q) = fastSlerp(p, −q)", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        // At p·q = 0 both ways are 90° long and the short way is not unique: q and −q then
        // rightly lead to different paths (p·q rounds to ±0 within a few ulps of that).
        fc.pre(Math.abs(Q.dot(p, q)) > 1e-12);
        expectClose(fastSlerp(p, Q.neg(q), t), fastSlerp(p, q, t), ROUNDING);
      }),
      { numRuns: RUNS },
    );
  });

  it("is a unit quaternion that hits both endpoints", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        expect(Q.norm(fastSlerp(p, q, t))).toBeCloseTo(1, 14);
        expectClose(fastSlerp(p, q, 0), p, ROUNDING);
        expect(Q.sameRotation(fastSlerp(p, q, 1), q, ROUNDING)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("nlerp and fast slerp give no NaN between antipodal quaternions on the long way", () => {
    const p = Q.normalize(Q.quat(1, 2, 3, 4));
    for (const f of [nlerp, fastSlerp]) {
      for (const t of [0, 0.25, 0.5, 0.75, 1]) {
        const r = f(p, Q.neg(p), t, { shortest: false });
        expect(Q.isFiniteQuat(r)).toBe(true);
        expect(Q.norm(r)).toBeCloseTo(1, 14);
      }
    }
    expectClose(nlerp(p, Q.neg(p), 0.5, { shortest: false }), Q.mul(p, Q.quat(0, 1, 0, 0)), ROUNDING);
  });
});

describe("the batch kernels", () => {
  const n = 257;
  const rand = prng(21);
  const p = new Float64Array(4 * n);
  const q = new Float64Array(4 * n);
  const t = new Float64Array(n);
  for (let m = 0; m < n; m++) {
    const a = randomUnit(rand);
    const b = m % 7 === 0 ? Q.neg(a) : m % 5 === 0 ? a : randomUnit(rand);
    p.set([a.w, a.x, a.y, a.z], 4 * m);
    q.set([b.w, b.x, b.y, b.z], 4 * m);
    t[m] = rand();
  }
  const at = (arr: Float64Array, m: number) =>
    Q.quat(arr[4 * m]!, arr[4 * m + 1]!, arr[4 * m + 2]!, arr[4 * m + 3]!);
  const kernels = [
    ["slerpFlat", I.slerpFlat, slerp],
    ["nlerpFlat", I.nlerpFlat, nlerp],
    ["fastSlerpFlat", I.fastSlerpFlat, fastSlerp],
    ["lerpFlat", I.lerpFlat, lerp],
  ] as const;

  for (const [name, kernel, value] of kernels) {
    for (const shortest of [true, false]) {
      it(`${name} gives what the value API gives, element by element (shortest: ${shortest})`, () => {
        const out = kernel(new Float64Array(4 * n), p, q, t, { shortest });
        for (let m = 0; m < n; m++) {
          expectClose(at(out, m), value(at(p, m), at(q, m), t[m]!, { shortest }), 1e-15);
        }
      });
    }

    it(`${name} may write into its own input (out = p)`, () => {
      const expected = kernel(new Float64Array(4 * n), p, q, t);
      const inPlace = kernel(p.slice(), p.slice(), q, t);
      const aliased = p.slice();
      kernel(aliased, aliased, q, t);
      expect(aliased).toEqual(expected);
      expect(inPlace).toEqual(expected);
    });

    it(`${name} takes one t for every element`, () => {
      const out = kernel(new Float64Array(4 * n), p, q, 0.3);
      for (let m = 0; m < n; m += 17) expectClose(at(out, m), value(at(p, m), at(q, m), 0.3), 1e-15);
    });
  }

  it("refuses arrays too short for the output", () => {
    expect(() => I.slerpFlat(new Float64Array(8), new Float64Array(4), new Float64Array(8), 0.5)).toThrow(
      RangeError,
    );
    expect(() => I.nlerpFlat(new Float64Array(8), p, q, new Float64Array(1))).toThrow(RangeError);
  });
});

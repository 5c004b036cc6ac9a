import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Complex } from "../../../src/math/complex";
import { abs, arg, complex, expi, mul } from "../../../src/math/complex";
import { RAD_PER_DEG as DEG } from "../../../src/widgets/kit/format";
import {
  GRID,
  MAX_MODULUS,
  SHAPE,
  SNAP_ANGLE,
  UNIT_SNAP,
  VIEW,
  arcPath,
  argumentArcs,
  fitExtent,
  fromView,
  keyStep,
  matrixOf,
  pick,
  place,
  snapPoint,
  stepTheta,
  THETA_STOPS,
  thetaStepPosition,
  toView,
  transformShape,
} from "../../../src/widgets/complex-plane/plane";

/** Double rounding of a few products and an atan2: far below anything shown (4 decimals). */
const TOLERANCE = 1e-9;

const coord = fc.double({ min: -MAX_MODULUS, max: MAX_MODULUS, noNaN: true, noDefaultInfinity: true });
const point = fc.record({ re: coord, im: coord }).map(({ re, im }) => complex(re, im));
const nonZero = point.filter((c) => abs(c) > 1e-3);

/** The angle a − b folded into (−180°, 180°]. */
function angleGap(a: number, b: number): number {
  const d = ((((a - b) % 360) + 540) % 360) - 180;
  return d === -180 ? 180 : d;
}

describe("snapping", () => {
  it("puts the argument of every non-zero point on a multiple of 15°", () => {
    fc.assert(
      fc.property(nonZero, (c) => {
        const k = arg(snapPoint(c)) / DEG / SNAP_ANGLE;
        expect(Math.abs(k - Math.round(k))).toBeLessThan(TOLERANCE);
      }),
    );
  });

  it("pulls a modulus within 0.2 of 1 onto the unit circle, and leaves the others alone", () => {
    fc.assert(
      fc.property(nonZero, (c) => {
        const r = abs(snapPoint(c));
        if (Math.abs(abs(c) - 1) < UNIT_SNAP) expect(Math.abs(r - 1)).toBeLessThan(TOLERANCE);
        else expect(Math.abs(r - abs(c))).toBeLessThan(TOLERANCE);
      }),
    );
  });

  it("turns a point by at most 7.5°, half the snapping angle", () => {
    fc.assert(
      fc.property(nonZero, (c) => {
        const turned = angleGap(arg(snapPoint(c)) / DEG, arg(c) / DEG);
        expect(Math.abs(turned)).toBeLessThanOrEqual(SNAP_ANGLE / 2 + TOLERANCE);
      }),
    );
  });

  it("is idempotent: a snapped point snaps to itself", () => {
    fc.assert(
      fc.property(nonZero, (c) => {
        const once = snapPoint(c);
        const twice = snapPoint(once);
        expect(abs(complex(once.re - twice.re, once.im - twice.im))).toBeLessThan(TOLERANCE);
      }),
    );
  });

  it("leaves 0 at 0, and puts 1 + i on the unit circle at 45°", () => {
    expect(snapPoint(complex(0, 0))).toEqual(complex(0, 0));
    const s = snapPoint(complex(0.75, 0.7));
    expect(Math.abs(s.re - Math.SQRT1_2)).toBeLessThan(TOLERANCE);
    expect(Math.abs(s.im - Math.SQRT1_2)).toBeLessThan(TOLERANCE);
  });

  it("without snapping, places a point on the 0.01 grid within the allowed disc", () => {
    fc.assert(
      fc.property(point, (c) => {
        const p = place(c, false);
        for (const v of [p.re, p.im]) expect(Math.abs(v / GRID - Math.round(v / GRID))).toBeLessThan(1e-6);
        // Rounding to the grid may step half a grid cell outside the disc's edge, no more.
        expect(abs(p)).toBeLessThanOrEqual(MAX_MODULUS + GRID);
      }),
    );
  });
});

describe("the arrow keys", () => {
  it("move by 0.1 and by 0.5 with Shift, landing exactly on the grid", () => {
    expect(keyStep(complex(1, 2), "ArrowRight", false, false)).toEqual(complex(1.1, 2));
    expect(keyStep(complex(1, 2), "ArrowDown", true, false)).toEqual(complex(1, 1.5));
    expect(keyStep(complex(0.2, 0.1), "ArrowLeft", false, false)).toEqual(complex(0.1, 0.1));
  });

  it("with snapping, turn by 15° (Shift: 45°) and keep the modulus", () => {
    const start = snapPoint(complex(1, 0));
    const turned = keyStep(start, "ArrowRight", false, true)!;
    expect(Math.abs(arg(turned) / DEG - 15)).toBeLessThan(TOLERANCE);
    expect(Math.abs(abs(turned) - 1)).toBeLessThan(TOLERANCE);
    const back = keyStep(turned, "ArrowLeft", true, true)!;
    expect(Math.abs(arg(back) / DEG + 30)).toBeLessThan(TOLERANCE);
    const longer = keyStep(turned, "ArrowUp", false, true)!;
    expect(Math.abs(abs(longer) - 1.25)).toBeLessThan(TOLERANCE);
  });

  it("ignore every other key", () => {
    expect(keyStep(complex(1, 2), "a", false, false)).toBeUndefined();
    expect(keyStep(complex(1, 2), "Enter", true, true)).toBeUndefined();
  });
});

describe("the view", () => {
  it("maps the plane to the view and back", () => {
    fc.assert(
      fc.property(point, fc.constantFrom(1.5, 2, 6, 20), (c, extent) => {
        const back = fromView(toView(c, extent), extent);
        expect(Math.abs(back.re - c.re) + Math.abs(back.im - c.im)).toBeLessThan(TOLERANCE);
      }),
    );
  });

  it("draws the imaginary axis upwards: i is above the origin", () => {
    expect(toView(complex(0, 1), 2).y).toBeLessThan(toView(complex(0, 0), 2).y);
    expect(toView(complex(0, 0), 2)).toEqual({ x: VIEW / 2, y: VIEW / 2 });
  });

  it("fits every point inside the view", () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 1, maxLength: 5 }), (points) => {
        const e = fitExtent(points);
        for (const p of points) {
          const v = toView(p, e);
          expect(v.x).toBeGreaterThanOrEqual(0);
          expect(v.x).toBeLessThanOrEqual(VIEW);
          expect(v.y).toBeGreaterThanOrEqual(0);
          expect(v.y).toBeLessThanOrEqual(VIEW);
        }
      }),
    );
  });

  it("shows the product of the two largest allowed points", () => {
    const big = fromPolar4();
    const e = fitExtent([mul(big, big)]);
    const v = toView(mul(big, big), e);
    expect(v.x).toBeLessThanOrEqual(VIEW);
    expect(v.y).toBeGreaterThanOrEqual(0);
  });

  it("picks the nearest handle within reach, and none beyond it", () => {
    const handles = [
      { name: "z", at: { x: 100, y: 100 } },
      { name: "w", at: { x: 120, y: 100 } },
    ] as const;
    expect(pick({ x: 104, y: 100 }, handles)).toBe("z");
    expect(pick({ x: 115, y: 100 }, handles)).toBe("w");
    expect(pick({ x: 300, y: 300 }, handles)).toBeUndefined();
  });
});

function fromPolar4(): Complex {
  return mul(complex(MAX_MODULUS, 0), expi(45 * DEG));
}

describe("the arcs of the arguments", () => {
  it("add up: arg z + arg w = arg zw modulo 360°", () => {
    fc.assert(
      fc.property(nonZero, nonZero, (z, w) => {
        const a = argumentArcs(z, w);
        const sum = (a.z.sweep + a.w.sweep) / DEG;
        expect(Math.abs(angleGap(sum, a.zw.sweep / DEG))).toBeLessThan(1e-7);
      }),
    );
  });

  it("w's arc starts where z's ends", () => {
    fc.assert(
      fc.property(nonZero, nonZero, (z, w) => {
        const a = argumentArcs(z, w);
        // ===, not Object.is: an arc starting at −0 starts where one ending at +0 ends.
        expect(a.w.from === a.z.from + a.z.sweep, `${a.w.from} vs ${a.z.from + a.z.sweep}`).toBe(true);
      }),
    );
  });

  it("become SVG arcs with the large-arc flag only past half a turn", () => {
    expect(arcPath({ from: 0, sweep: 90 * DEG }, 10)).toBe("M 210 200 A 10 10 0 0 0 200 190");
    expect(arcPath({ from: 0, sweep: -90 * DEG }, 10)).toBe("M 210 200 A 10 10 0 0 1 200 210");
    expect(arcPath({ from: 0, sweep: 0 }, 10)).toBe("");
  });
});

describe("the shape", () => {
  it("multiplied by e^{iθ} is a rotation: an orthogonal matrix with det = +1, never a reflection", () => {
    fc.assert(
      fc.property(fc.double({ min: -360, max: 360, noNaN: true }), (deg) => {
        const [[a, b], [c, d]] = matrixOf(expi(deg * DEG));
        expect(a * d - b * c).toBeCloseTo(1, 12);
        expect(a * b + c * d).toBeCloseTo(0, 12);
        expect(a * a + c * c).toBeCloseTo(1, 12);
      }),
    );
  });

  it("multiplied by e^{iθ} keeps every point's distance from 0 and turns it by θ", () => {
    fc.assert(
      fc.property(fc.integer({ min: -360, max: 360 }), (deg) => {
        const moved = transformShape(SHAPE, expi(deg * DEG));
        moved.forEach((p, n) => {
          const q = SHAPE[n]!;
          expect(abs(p)).toBeCloseTo(abs(q), 12);
          expect(Math.abs(angleGap(arg(p) / DEG, arg(q) / DEG + deg))).toBeLessThan(1e-9);
        });
      }),
    );
  });

  it("multiplied by z scales by |z| (det = |z|² > 0): rotation and scaling, still no reflection", () => {
    fc.assert(
      fc.property(nonZero, (z) => {
        const [[a, b], [c, d]] = matrixOf(z);
        expect(a * d - b * c).toBeGreaterThan(0);
        expect(a * d - b * c).toBeCloseTo(abs(z) ** 2, 9);
        const moved = transformShape(SHAPE, z);
        moved.forEach((p, n) => {
          expect(abs(p)).toBeCloseTo(abs(SHAPE[n]!) * abs(z), 9);
        });
      }),
    );
  });

  it("is asymmetric: no reflection of the plane maps the F onto itself as a set of corners", () => {
    // A reflection has det −1; the F's corners under the mirror in the real axis differ from any rotation of it.
    const mirrored = SHAPE.map((p) => complex(p.re, -p.im));
    const key = (ps: readonly Complex[]) =>
      ps
        .map((p) => abs(p).toFixed(6))
        .sort()
        .join();
    // Same distances from 0 (so a rotation would be the only candidate)…
    expect(key(mirrored)).toBe(key(SHAPE));
    // …but the order of the corners runs the other way round: the signed area flips.
    const area = (ps: readonly Complex[]) =>
      ps.reduce((s, p, n) => {
        const q = ps[(n + 1) % ps.length]!;
        return s + p.re * q.im - q.re * p.im;
      }, 0);
    expect(Math.sign(area(mirrored))).toBe(-Math.sign(area(SHAPE)));
    expect(Math.sign(area(transformShape(SHAPE, expi(1))))).toBe(Math.sign(area(SHAPE)));
  });
});

describe("the presentation steps", () => {
  it("run θ through one turn in 30° steps, then give the slide back", () => {
    const seen: number[] = [];
    let theta = 0;
    for (let next = stepTheta(theta, 1); next !== undefined; next = stepTheta(theta, 1)) {
      seen.push(next);
      theta = next;
    }
    expect(seen).toEqual([30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330, 360]);
    expect(stepTheta(0, -1)).toBeUndefined();
  });

  it("go on to the next multiple of 30° from a θ between them, and back one step from the last one passed", () => {
    expect(stepTheta(45, 1)).toBe(60);
    // 45° has passed the 30° stop, one step taken: one step back is 0°, as the counter says.
    expect(stepTheta(45, -1)).toBe(0);
    expect(stepTheta(15, -1)).toBeUndefined();
    expect(stepTheta(350, 1)).toBe(360);
    // −20° is where 340° is, on the slider and as a rotation.
    expect(stepTheta(-20, 1)).toBe(360);
    expect(stepTheta(-20, -1)).toBe(300);
  });

  it("are counted as the deck shows them: 12 steps, θ's position the stops it has reached", () => {
    expect(THETA_STOPS).toHaveLength(13);
    expect(thetaStepPosition(0)).toEqual({ at: 0, of: 12 });
    expect(thetaStepPosition(30)).toEqual({ at: 1, of: 12 });
    expect(thetaStepPosition(59.99999999999)).toEqual({ at: 2, of: 12 });
    expect(thetaStepPosition(359)).toEqual({ at: 11, of: 12 });
    expect(thetaStepPosition(360)).toEqual({ at: 12, of: 12 });
    expect(thetaStepPosition(-90)).toEqual({ at: 9, of: 12 });
    expect(thetaStepPosition(-360)).toEqual({ at: 0, of: 12 });
  });

  it("agree with the position from any θ: forward iff at < of, to at + 1; back iff at > 0, to at − 1", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -360, max: 360, noNaN: true }),
        fc.constantFrom<1 | -1>(1, -1),
        (theta, d) => {
          const p = thetaStepPosition(theta);
          if (!p) return false;
          const next = stepTheta(theta, d);
          const can = d > 0 ? p.at < p.of : p.at > 0;
          if (next === undefined) return !can;
          return can && thetaStepPosition(next)?.at === p.at + d;
        },
      ),
    );
  });
});

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { IDENTITY, fromAxisAngle, mul, quat, rotate, toAxisAngle } from "../../../src/math/quat";
import { slerp } from "../../../src/math/interpolate";
import { vec3 } from "../../../src/math/vec3";
import type { Frame } from "../../../src/widgets/compose-order/compose";
import {
  axisLines,
  composeAt,
  firstFactor,
  nextStop,
  partial,
  previousStop,
  sStepPosition,
  products,
  stageAt,
} from "../../../src/widgets/compose-order/compose";
import { CHAIN, ROUNDING, expectClose, tUnit, unitQuat, vector } from "../../math/support";

const H = Math.SQRT1_2;
/** Exercise 1's pair: q1 a quarter turn about z, q2 a quarter turn about y. */
const Q1 = quat(H, 0, 0, H);
const Q2 = quat(H, 0, H, 0);
const FRAMES: readonly Frame[] = ["world", "body"];
/**
 * slerp takes the angle from acos(w), which near w = ±1 keeps only about half of its
 * digits (an error of ε/sin α in α); toAxisAngle's atan2 keeps them all.
 */
const ACOS_DIGITS = 1e-9;
/** Vectors up to 10 long through three rotations: CHAIN scaled by their length. */
const LONG_VECTOR = 10 * CHAIN;
const sIn = (lo: number, hi: number): fc.Arbitrary<number> => fc.double({ min: lo, max: hi, noNaN: true });

/** The first fraction t of q's turn, built from its axis and angle: the definition, independent of slerp. */
function turnFraction(q: Quat, t: number): Quat {
  const { axis, angle } = toAxisAngle(q);
  return fromAxisAngle(axis, t * angle);
}

describe("compose-order: the partial product q(s)", () => {
  it("is the identity at s = 0, the first factor at s = 1 and src/math's product left·right at s = 2, in both readings", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const p = { left: a, right: b };
        for (const frame of FRAMES) {
          expectClose(composeAt(p, frame, 0), IDENTITY, ROUNDING);
          expectClose(composeAt(p, frame, 1), firstFactor(p, frame), ROUNDING);
          expectClose(composeAt(p, frame, 2), mul(a, b), ROUNDING);
        }
        // About the world axes the right factor turns first; about the body's, the left one.
        expectClose(composeAt(p, "world", 1), b, ROUNDING);
        expectClose(composeAt(p, "body", 1), a, ROUNDING);
      }),
    );
  });

  it("q^t, the partial turn, is slerp(1, q; t) taken the long way when q turns past 180° (w < 0)", () => {
    fc.assert(
      // Away from q = −1, where the axis of a full turn is not defined and slerp picks +x.
      fc.property(
        unitQuat.filter((q) => Math.hypot(q.x, q.y, q.z) > 1e-6),
        tUnit,
        (q, t) => {
          expectClose(partial(q, t), slerp(IDENTITY, q, t, { shortest: false }), ACOS_DIGITS);
        },
      ),
    );
    // 270° about z turns through 135° at t = 1/2, not back through −45°.
    const long = fromAxisAngle(vec3(0, 0, 1), (3 * Math.PI) / 2);
    expectClose(partial(long, 0.5), fromAxisAngle(vec3(0, 0, 1), (3 * Math.PI) / 4), ROUNDING);
    expectClose(partial(long, 1), long, ROUNDING);
  });

  it("about the world axes: the right factor turns a vector first, then part of the left factor, both about fixed axes", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, vector, sIn(0, 2), (a, b, v, s) => {
        const expected =
          s <= 1 ? rotate(turnFraction(b, s), v) : rotate(turnFraction(a, s - 1), rotate(b, v));
        expectClose(rotate(composeAt({ left: a, right: b }, "world", s), v), expected, LONG_VECTOR);
      }),
    );
  });

  it("about the body axes: after the left factor, the right one turns about the plane's own axis, carried by the left", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, sIn(1, 2), (a, b, s) => {
        const { axis, angle } = toAxisAngle(b);
        // A turn about the body's axis is the same turn about that axis where the body has carried it.
        const carried = rotate(a, axis);
        const expected = mul(fromAxisAngle(carried, (s - 1) * angle), a);
        expectClose(composeAt({ left: a, right: b }, "body", s), expected, CHAIN);
      }),
    );
  });

  it("gives q2 q1 = (½, ½, ½, ½) on the left and q1 q2 = (½, −½, ½, ½) on the right for Exercise 1", () => {
    const { left, right } = products(Q1, Q2);
    for (const frame of FRAMES) {
      expectClose(composeAt(left, frame, 2), quat(0.5, 0.5, 0.5, 0.5), ROUNDING);
      expectClose(composeAt(right, frame, 2), quat(0.5, -0.5, 0.5, 0.5), ROUNDING);
    }
    expectClose(composeAt(left, "world", 2), mul(Q2, Q1), ROUNDING);
    expectClose(composeAt(right, "world", 2), mul(Q1, Q2), ROUNDING);
  });

  it("halfway through Exercise 1's q2 q1 the plane has done q1 and half of q2 (world), or q2 and half of q1 (body)", () => {
    const { left } = products(Q1, Q2);
    const eighthY = fromAxisAngle(vec3(0, 1, 0), Math.PI / 4);
    const eighthZ = fromAxisAngle(vec3(0, 0, 1), Math.PI / 4);
    expectClose(composeAt(left, "world", 1.5), mul(eighthY, Q1), ROUNDING);
    expectClose(composeAt(left, "body", 1.5), mul(Q2, eighthZ), ROUNDING);
  });

  it("clamps s to [0, 2] and treats a non-finite s as 0", () => {
    const p = { left: Q2, right: Q1 };
    expectClose(composeAt(p, "world", -1), IDENTITY, 0);
    expectClose(composeAt(p, "world", 7), composeAt(p, "world", 2), 0);
    expectClose(composeAt(p, "body", Number.NaN), IDENTITY, 0);
  });
});

describe("compose-order: stages and the clicker's stops", () => {
  it("names which factor turns, about which axes: world reads right to left, body left to right", () => {
    expect(stageAt("world", 0.25)).toEqual({ index: 1, factor: "right", about: "world", t: 0.25 });
    expect(stageAt("world", 1.5)).toEqual({ index: 2, factor: "left", about: "world", t: 0.5 });
    expect(stageAt("body", 0.25)).toEqual({ index: 1, factor: "left", about: "world", t: 0.25 });
    expect(stageAt("body", 1.5)).toEqual({ index: 2, factor: "right", about: "body", t: 0.5 });
    // At s = 1 the first turn is complete and the second has not begun.
    expect(stageAt("world", 1)).toEqual({ index: 1, factor: "right", about: "world", t: 1 });
  });

  it("steps forward 0 → 1 → 2 and back 2 → 1 → 0, then hands the key on", () => {
    expect(nextStop(0)).toBe(1);
    expect(nextStop(0.4)).toBe(1);
    expect(nextStop(1)).toBe(2);
    expect(nextStop(1.999)).toBeUndefined();
    expect(nextStop(2)).toBeUndefined();
    expect(previousStop(2)).toBe(1);
    // 1.5 has passed the stop at 1, one step taken: one step back is 0, as the counter says.
    expect(previousStop(1.5)).toBe(0);
    expect(previousStop(0.5)).toBeUndefined();
    expect(previousStop(1)).toBe(0);
    expect(previousStop(0)).toBeUndefined();
  });

  it("counts 2 steps, s's position the stage boundaries it has reached", () => {
    expect(sStepPosition(0)).toEqual({ at: 0, of: 2 });
    expect(sStepPosition(0.5)).toEqual({ at: 0, of: 2 });
    expect(sStepPosition(0.999)).toEqual({ at: 1, of: 2 });
    expect(sStepPosition(1.5)).toEqual({ at: 1, of: 2 });
    expect(sStepPosition(2)).toEqual({ at: 2, of: 2 });
    // Out of range is read as the scrubber reads it, clamped.
    expect(sStepPosition(5)).toEqual({ at: 2, of: 2 });
    for (let s = 0; s <= 2; s += 0.125) {
      const p = sStepPosition(s);
      const next = nextStop(s);
      const back = previousStop(s);
      expect(next !== undefined).toBe(p !== undefined && p.at < p.of);
      expect(back !== undefined).toBe(p !== undefined && p.at > 0);
      if (next !== undefined && p) expect(sStepPosition(next)).toEqual({ at: p.at + 1, of: p.of });
      if (back !== undefined && p) expect(sStepPosition(back)).toEqual({ at: p.at - 1, of: p.of });
    }
  });
});

describe("compose-order: the axes drawn", () => {
  it("keeps both axes fixed in the world when read about the world axes", () => {
    const { left } = products(Q1, Q2);
    for (const s of [0, 0.5, 1, 1.5, 2]) {
      const [a, b] = axisLines(left, "world", s);
      expectClose(a.direction!, vec3(0, 1, 0), ROUNDING);
      expectClose(b.direction!, vec3(0, 0, 1), ROUNDING);
      expect(a.attached || b.attached).toBe(false);
      expect(b.active).toBe(s <= 1);
    }
  });

  it("carries the second axis with the plane when read about the body axes: rotate(q(s), axis)", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, sIn(0, 2), (a, b, s) => {
        const p = { left: a, right: b };
        const [first, own] = axisLines(p, "body", s);
        expect(own.attached).toBe(true);
        expectClose(first.direction!, toAxisAngle(a).axis, ROUNDING);
        expectClose(own.direction!, rotate(composeAt(p, "body", s), toAxisAngle(b).axis), CHAIN);
      }),
    );
    // During its own turn the body axis stays where the first turn put it.
    const { left } = products(Q1, Q2);
    const carried = rotate(Q2, vec3(0, 0, 1));
    for (const s of [1, 1.3, 2]) expectClose(axisLines(left, "body", s)[1].direction!, carried, ROUNDING);
  });

  it("draws no axis for the identity, and says how much of each turn is done", () => {
    const [none, z] = axisLines({ left: IDENTITY, right: Q1 }, "world", 1.5);
    expect(none.direction).toBeUndefined();
    expect(z.done).toBeCloseTo(Math.PI / 2, 12);
    const [y, half] = axisLines({ left: Q2, right: Q1 }, "world", 0.5);
    expect(y.done).toBe(0);
    expect(half.done).toBeCloseTo(Math.PI / 4, 12);
  });
});

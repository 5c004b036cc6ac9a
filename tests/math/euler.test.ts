import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { Euler as ThreeEuler, Quaternion } from "three";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { fromEuler, LOCK_TOLERANCE, toEuler } from "../../src/math/euler";
import { CHAIN, expectClose, RUNS, unitQuat } from "./support";

const deg = Math.PI / 180;
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** The split forced at the lock moves the round trip by at most tolerance × |roll|. */
const AT_LOCK = CHAIN + 2 * LOCK_TOLERANCE * Math.PI;

describe("yaw–pitch–roll (intrinsic Y, X, Z)", () => {
  it("fromEuler = qYaw · qPitch · qRoll", () => {
    const q = fromEuler({ yaw: 0.3, pitch: -0.7, roll: 1.1 });
    const e = Q.mul(
      Q.mul(Q.fromAxisAngle(V.Y_AXIS, 0.3), Q.fromAxisAngle(V.X_AXIS, -0.7)),
      Q.fromAxisAngle(V.Z_AXIS, 1.1),
    );
    expectClose(q, e, 1e-15);
  });

  it("matches three.js's order 'YXZ'", () => {
    fc.assert(
      fc.property(angle, angle, angle, (yaw, pitch, roll) => {
        const t = new Quaternion().setFromEuler(new ThreeEuler(pitch, yaw, roll, "YXZ"));
        expectClose(fromEuler({ yaw, pitch, roll }), Q.quat(t.w, t.x, t.y, t.z), 1e-15);
      }),
      { numRuns: RUNS },
    );
  });

  it("turns about a pilot's axes for a nose along +Z, wings along X and up along Y, right-handed", () => {
    // Yaw turns the nose to the left (towards +X when seen from above, right-handed about up).
    expectClose(Q.rotate(fromEuler({ yaw: 90 * deg, pitch: 0, roll: 0 }), V.Z_AXIS), V.X_AXIS, 1e-15);
    // Pitch about X turns the nose from +Z towards −Y: a positive pitch is nose down.
    expectClose(Q.rotate(fromEuler({ yaw: 0, pitch: 90 * deg, roll: 0 }), V.Z_AXIS), V.neg(V.Y_AXIS), 1e-15);
    // Roll leaves the nose where it is, and a positive roll lifts the left wing (+X) up: right wing down.
    expectClose(Q.rotate(fromEuler({ yaw: 0, pitch: 0, roll: 1 }), V.Z_AXIS), V.Z_AXIS, 1e-15);
    expectClose(Q.rotate(fromEuler({ yaw: 0, pitch: 0, roll: 90 * deg }), V.X_AXIS), V.Y_AXIS, 1e-15);
  });

  it("fromEuler(toEuler(q)) = ±q for random rotations", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const e = toEuler(q);
        expect(Q.sameRotation(fromEuler(e), q, e.locked ? AT_LOCK : CHAIN)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("fromEuler(toEuler(q)) = ±q just outside the lock, where yaw alone is ill-conditioned", () => {
    fc.assert(
      fc.property(
        angle,
        angle,
        fc.double({ min: -12, max: -8, noNaN: true }),
        fc.constantFrom(1, -1),
        (yaw, roll, e, s) => {
          const q = fromEuler({ yaw, pitch: s * (Math.PI / 2 - 10 ** e), roll });
          const r = toEuler(q);
          expect(Q.sameRotation(fromEuler(r), q, r.locked ? AT_LOCK : CHAIN)).toBe(true);
        },
      ),
      { numRuns: RUNS },
    );
  });

  it("toEuler(fromEuler(e)) = e away from the lock, with pitch in (−90°, 90°)", () => {
    fc.assert(
      fc.property(angle, fc.double({ min: -1.5, max: 1.5, noNaN: true }), angle, (yaw, pitch, roll) => {
        const e = toEuler(fromEuler({ yaw, pitch, roll }));
        expect(e.pitch).toBeCloseTo(pitch, 12);
        // ±π are one angle.
        expect(Math.cos(e.yaw - yaw)).toBeCloseTo(1, 12);
        expect(Math.cos(e.roll - roll)).toBeCloseTo(1, 12);
      }),
      { numRuns: RUNS },
    );
  });

  it("at pitch +90° only yaw − roll is determined, at −90° only yaw + roll; roll is returned as 0", () => {
    fc.assert(
      fc.property(angle, angle, fc.constantFrom(1, -1), (yaw, roll, sign) => {
        const q = fromEuler({ yaw, pitch: sign * 90 * deg, roll });
        const e = toEuler(q);
        expect(e.locked).toBe(true);
        expect(e.roll).toBe(0);
        expect(e.pitch).toBeCloseTo(sign * 90 * deg, 14);
        const combined = sign > 0 ? yaw - roll : yaw + roll;
        expect(Math.cos(e.yaw - combined)).toBeCloseTo(1, 12);
        expect(Q.sameRotation(fromEuler(e), q, AT_LOCK)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("at the lock, turning yaw and turning roll the other way give one and the same orientation", () => {
    const a = fromEuler({ yaw: 0.4, pitch: 90 * deg, roll: 0 });
    const b = fromEuler({ yaw: 0.9, pitch: 90 * deg, roll: 0.5 });
    expect(Q.sameRotation(a, b, 1e-15)).toBe(true);
  });

  it("is locked within the tolerance of ±90° and not one slider step (0.1°) away", () => {
    expect(toEuler(fromEuler({ yaw: 0, pitch: Math.PI / 2 - LOCK_TOLERANCE / 2, roll: 0.3 })).locked).toBe(
      true,
    );
    expect(toEuler(fromEuler({ yaw: 0, pitch: 89.9 * deg, roll: 0.3 })).locked).toBe(false);
    expect(toEuler(fromEuler({ yaw: 0, pitch: -89.9 * deg, roll: 0.3 })).locked).toBe(false);
    expect(toEuler(fromEuler({ yaw: 0, pitch: Math.PI / 2 - 1e-6, roll: 0.3 })).locked).toBe(false);
  });
});

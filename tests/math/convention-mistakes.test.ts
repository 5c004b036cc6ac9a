import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { Euler as ThreeEuler, Quaternion } from "three";
import { PRESETS, eulerToConvention, quatToConvention } from "../../src/math/convention";
import {
  offBy,
  unconvertedInUnity,
  wLastReadAsWFirst,
  wrongEulerOrder,
} from "../../src/math/convention-mistakes";
import { fromEuler } from "../../src/math/euler";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { CHAIN, RUNS, expectClose, unitQuat, vector } from "./support";

const DEG = Math.PI / 180;
/** The lesson's rotation (lessons/08-conclusions.md, <convention-table>'s defaults). */
const LESSON = { yaw: 60 * DEG, pitch: 30 * DEG, roll: 45 * DEG };

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** Pitch away from the lock, where an Euler reading is one triple, not a family. */
const pitch = fc.double({ min: -1.5, max: 1.5, noNaN: true });
const mirror = (v: V.Vec3): V.Vec3 => V.vec3(v.x, v.y, -v.z);

describe("mistake 1: x, y, z, w read as w, x, y, z", () => {
  it("moves every number one place: three.js's x becomes w, y becomes x, z becomes y, w becomes z", () => {
    const q = fromEuler(LESSON);
    const [x, y, z, w] = quatToConvention(q, PRESETS.three);
    expectClose(wLastReadAsWFirst(q), Q.quat(x, y, z, w), 0);
    expectClose(wLastReadAsWFirst(q), Q.quat(0.3919, 0.3604, 0.2006, 0.8224), 5e-5);
  });

  it("still gives a unit quaternion, so nothing complains", () => {
    fc.assert(
      fc.property(unitQuat, (q) => Math.abs(Q.norm(wLastReadAsWFirst(q)) - 1) < CHAIN),
      { numRuns: RUNS },
    );
  });

  it("turns the lesson's pose 91.02° away", () => {
    const q = fromEuler(LESSON);
    expect(offBy(q, wLastReadAsWFirst(q)) / DEG).toBeCloseTo(91.02, 2);
  });

  it("makes the identity, three.js's (0, 0, 0, 1), a half turn about z", () => {
    const got = wLastReadAsWFirst(Q.IDENTITY);
    expectClose(got, Q.quat(0, 0, 0, 1), 0);
    expect(offBy(Q.IDENTITY, got)).toBeCloseTo(Math.PI, 12);
  });
});

describe("mistake 2: a right-handed quaternion used in Unity unconverted", () => {
  it("gives the mirror image: it turns the mirrored vector to the mirror of the image", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        const got = Q.rotate(unconvertedInUnity(q), mirror(v));
        const want = mirror(Q.rotate(q, v));
        return V.length(V.sub(got, want)) < CHAIN * 10;
      }),
      { numRuns: RUNS },
    );
  });

  it("turns yaw and pitch the other way and roll the same way", () => {
    fc.assert(
      fc.property(angle, angle, angle, (yaw, p, roll) => {
        const got = unconvertedInUnity(fromEuler({ yaw, pitch: p, roll }));
        return Q.sameRotation(got, fromEuler({ yaw: -yaw, pitch: -p, roll }), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("does no harm to a pure roll, and turns the lesson's pose 128.68° away", () => {
    const roll = fromEuler({ yaw: 0, pitch: 0, roll: 0.7 });
    expect(offBy(roll, unconvertedInUnity(roll))).toBeLessThan(1e-15);
    const q = fromEuler(LESSON);
    expect(offBy(q, unconvertedInUnity(q)) / DEG).toBeCloseTo(128.68, 2);
  });

  it("is what the lesson's conversion avoids: Unity's own numbers are (−x, −y, z, w) and Quaternion.Euler(−pitch, −yaw, roll)", () => {
    fc.assert(
      fc.property(angle, pitch, angle, (yaw, p, roll) => {
        const q = fromEuler({ yaw, pitch: p, roll });
        const [ux, uy, uz, uw] = quatToConvention(q, PRESETS.unity);
        const numbers = Math.max(
          Math.abs(ux + q.x),
          Math.abs(uy + q.y),
          Math.abs(uz - q.z),
          Math.abs(uw - q.w),
        );
        const { angles } = eulerToConvention(q, PRESETS.unity);
        const e = Math.max(Math.abs(angles.x + p), Math.abs(angles.y + yaw), Math.abs(angles.z - roll));
        // Yaw and roll at ±180° read as ∓180°: compare the angles only away from the wrap.
        const wraps = Math.PI - Math.abs(yaw) < 1e-6 || Math.PI - Math.abs(roll) < 1e-6;
        return numbers === 0 && (wraps || e < 1e-9);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("mistake 3: the course's yaw, pitch and roll fed to three.js's default 'XYZ'", () => {
  it("is what three.js itself makes of new Euler(pitch, yaw, roll)", () => {
    fc.assert(
      fc.property(angle, angle, angle, (yaw, p, roll) => {
        const t = new Quaternion().setFromEuler(new ThreeEuler(p, yaw, roll));
        const got = wrongEulerOrder({ yaw, pitch: p, roll });
        return Q.sameRotation(got, Q.quat(t.w, t.x, t.y, t.z), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("is put right by saying the order: new Euler(pitch, yaw, roll, 'YXZ') is the course's rotation", () => {
    fc.assert(
      fc.property(angle, angle, angle, (yaw, p, roll) => {
        const t = new Quaternion().setFromEuler(new ThreeEuler(p, yaw, roll, "YXZ"));
        return Q.sameRotation(fromEuler({ yaw, pitch: p, roll }), Q.quat(t.w, t.x, t.y, t.z), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("turns the lesson's pose 29.74° away, and one turn alone not at all", () => {
    expect(offBy(fromEuler(LESSON), wrongEulerOrder(LESSON)) / DEG).toBeCloseTo(29.74, 2);
    const yawOnly = { yaw: 1.1, pitch: 0, roll: 0 };
    expect(offBy(fromEuler(yawOnly), wrongEulerOrder(yawOnly))).toBeLessThan(1e-15);
  });
});

describe("offBy", () => {
  it("is the angle of the turn between the two poses, blind to the sign of either", () => {
    fc.assert(
      fc.property(unitQuat, vector, angle, (q, axis, a) => {
        const turned = Q.mul(Q.fromAxisAngle(axis, a), q);
        return (
          Math.abs(offBy(q, Q.neg(turned)) - Math.abs(a)) < 1e-9 &&
          Math.abs(offBy(turned, q) - Math.abs(a)) < 1e-9
        );
      }),
      { numRuns: RUNS },
    );
  });
});

import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { Euler as ThreeEuler, Quaternion, Vector3 } from "three";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { fromEuler, LOCK_TOLERANCE, toEuler } from "../../src/math/euler";
import type { AxisAngles, Convention, EulerOrder } from "../../src/math/convention";
import {
  AXES,
  axisFromAxes,
  axisToAxes,
  COMPONENT_ORDERS,
  COURSE,
  EULER_ORDERS,
  eulerFromConvention,
  eulerToConvention,
  formatConvention,
  fromComponents,
  fromEulerOrder,
  parseConvention,
  PRESET_IDS,
  PRESETS,
  quatFromAxes,
  quatFromConvention,
  quatToAxes,
  quatToConvention,
  toComponents,
  toEulerOrder,
  vecFromAxes,
  vecToAxes,
} from "../../src/math/convention";
import { CHAIN, expectClose, RUNS, unitQuat, vector } from "./support";

const deg = Math.PI / 180;
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const middle = fc.double({ min: -Math.PI / 2, max: Math.PI / 2, noNaN: true });
const conventions: Convention[] = COMPONENT_ORDERS.flatMap((order) =>
  AXES.flatMap((axes) => EULER_ORDERS.map((euler) => ({ order, axes, euler }))),
);
const convention = fc.constantFrom(...conventions);
const eulerOrder = fc.constantFrom(...EULER_ORDERS);
/** The split forced near the lock moves the round trip by at most tolerance × |last angle|. */
const AT_LOCK = CHAIN + 2 * LOCK_TOLERANCE * Math.PI;

function sameRotation(p: Q.Quat, q: Q.Quat, tolerance = AT_LOCK): void {
  expect(Q.sameRotation(p, q, tolerance), `${JSON.stringify(p)} vs ${JSON.stringify(q)}`).toBe(true);
}

describe("axes", () => {
  it("a vector converted to other axes and back is the same vector", () => {
    fc.assert(
      fc.property(vector, fc.constantFrom(...AXES), (v, axes) => {
        expectClose(vecFromAxes(vecToAxes(v, axes), axes), v, 0);
      }),
      { numRuns: RUNS },
    );
  });

  it("the converted quaternion turns the converted vector to the converted image", () => {
    fc.assert(
      fc.property(unitQuat, vector, fc.constantFrom(...AXES), (q, v, axes) => {
        const image = vecToAxes(Q.rotate(q, v), axes);
        expectClose(Q.rotate(quatToAxes(q, axes), vecToAxes(v, axes)), image, CHAIN * 10);
        expectClose(quatFromAxes(quatToAxes(q, axes), axes), q, 0);
      }),
      { numRuns: RUNS },
    );
  });

  it("an axis converts as the vector part of its quaternion, so the same angle about it is the same turn", () => {
    fc.assert(
      fc.property(
        vector,
        fc.double({ min: -6, max: 6, noNaN: true }),
        fc.constantFrom(...AXES),
        (v, a, axes) => {
          const u = V.normalize(v);
          expectClose(
            Q.fromAxisAngle(axisToAxes(u, axes), a),
            quatToAxes(Q.fromAxisAngle(u, a), axes),
            1e-15,
          );
          expectClose(axisFromAxes(axisToAxes(v, axes), axes), v, 0);
        },
      ),
      { numRuns: RUNS },
    );
  });

  it("Unity is left-handed and looks along +z: the course's 'toward you' is Unity's −z, and a turn keeps its axis's x and y but flips the sense", () => {
    expectClose(vecToAxes(V.Z_AXIS, "unity"), V.vec3(0, 0, -1), 0);
    // A quarter turn about up: the course's nose (+z, toward you) goes to +x.
    const q = Q.fromAxisAngle(V.Y_AXIS, 90 * deg);
    expectClose(Q.rotate(q, V.Z_AXIS), V.X_AXIS, 1e-15);
    // In Unity the nose starts at −z and must end at +x: a turn of −90° about y, (w, −x, −y, z).
    const u = quatToAxes(q, "unity");
    expectClose(u, Q.quat(Math.SQRT1_2, 0, -Math.SQRT1_2, 0), 1e-15);
    expectClose(Q.rotate(u, V.vec3(0, 0, -1)), V.X_AXIS, 1e-15);
  });

  it("z up is right-handed, up along +z, and the viewer on −y (Blender's front view)", () => {
    expectClose(vecToAxes(V.Y_AXIS, "zup"), V.Z_AXIS, 0);
    expectClose(vecToAxes(V.Z_AXIS, "zup"), V.vec3(0, -1, 0), 0);
    // A turn of the frame, not a mirror: cross products are kept.
    const a = V.vec3(1, 2, 3);
    const b = V.vec3(-2, 0.5, 1);
    expectClose(V.cross(vecToAxes(a, "zup"), vecToAxes(b, "zup")), vecToAxes(V.cross(a, b), "zup"), 1e-14);
    // Unity's mirror reverses them: that is what left-handed means.
    expectClose(
      V.cross(vecToAxes(a, "unity"), vecToAxes(b, "unity")),
      V.neg(vecToAxes(V.cross(a, b), "unity")),
      1e-14,
    );
  });
});

describe("component order", () => {
  it("w first or w last, and back", () => {
    const q = Q.quat(0.1, 0.2, 0.3, 0.4);
    expect(toComponents(q, "wxyz")).toEqual([0.1, 0.2, 0.3, 0.4]);
    expect(toComponents(q, "xyzw")).toEqual([0.2, 0.3, 0.4, 0.1]);
    for (const order of COMPONENT_ORDERS) expect(fromComponents(toComponents(q, order), order)).toEqual(q);
  });

  it("a rotation converted to any convention and back is the same rotation", () => {
    fc.assert(
      fc.property(unitQuat, convention, (q, c) => {
        expectClose(quatFromConvention(quatToConvention(q, c), c), q, 0);
      }),
      { numRuns: RUNS },
    );
  });

  it("three.js's x, y, z, w is the course's quaternion with w moved last", () => {
    const q = Q.normalize(Q.quat(0.5, -0.1, 0.7, 0.2));
    const [x, y, z, w] = quatToConvention(q, PRESETS.three);
    const v = new Vector3(0.3, -1, 2).applyQuaternion(new Quaternion(x, y, z, w));
    expectClose(V.vec3(v.x, v.y, v.z), Q.rotate(q, V.vec3(0.3, -1, 2)), 1e-14);
  });
});

describe("Euler orders", () => {
  it("YXZ is the course's yaw, pitch, roll", () => {
    fc.assert(
      fc.property(angle, middle, angle, (yaw, pitch, roll) => {
        const q = fromEulerOrder({ x: pitch, y: yaw, z: roll }, "YXZ");
        expectClose(q, fromEuler({ yaw, pitch, roll }), 1e-15);
        const r = toEulerOrder(q, "YXZ");
        const e = toEuler(q);
        expect(r.locked).toBe(e.locked);
        expectClose(V.vec3(r.angles.x, r.angles.y, r.angles.z), V.vec3(e.pitch, e.yaw, e.roll), 0);
      }),
      { numRuns: RUNS },
    );
  });

  it.each(["XYZ", "YXZ", "ZYX"] as const)(
    "%s matches three.js's Euler of the same name, both ways",
    (order) => {
      fc.assert(
        fc.property(angle, angle, angle, (x, y, z) => {
          const t = new Quaternion().setFromEuler(new ThreeEuler(x, y, z, order));
          const q = fromEulerOrder({ x, y, z }, order);
          expectClose(q, Q.quat(t.w, t.x, t.y, t.z), 1e-15);
          const back = toEulerOrder(q, order);
          const e = new ThreeEuler().setFromQuaternion(t, order);
          const mid = back.angles[order === "YXZ" ? "x" : "y"];
          // three.js reads the middle angle with asin, which loses half its digits near ±90°, and
          // may give −π for π: compare the angles modulo 2π, away from the lock.
          if (Math.cos(mid) > 1e-3) {
            for (const axis of ["x", "y", "z"] as const) {
              const d = back.angles[axis] - e[axis];
              expect(Math.abs(d - 2 * Math.PI * Math.round(d / (2 * Math.PI)))).toBeLessThan(1e-9);
            }
          }
        }),
        { numRuns: RUNS },
      );
    },
  );

  it("Unity's extrinsic z, x, y is intrinsic y, x, z: Quaternion.Euler(90, 90, 0) = (0.5, 0.5, −0.5, 0.5)", () => {
    // Unity's manual (ScriptReference/Quaternion.Euler): "Returns a rotation that rotates z degrees
    // around the z axis, x degrees around the x axis, and y degrees around the y axis; applied in
    // that order", about the world's axes. Turning about the world's z, x, y in that order is the
    // product qY qX qZ, as for the course's YXZ.
    const q = fromEulerOrder({ x: 90 * deg, y: 90 * deg, z: 0 }, "unity");
    expectClose(q, Q.quat(0.5, 0.5, 0.5, -0.5), 1e-15);
    const zThenXThenY = Q.mul(
      Q.fromAxisAngle(V.Y_AXIS, 0.3),
      Q.mul(Q.fromAxisAngle(V.X_AXIS, -0.4), Q.fromAxisAngle(V.Z_AXIS, 1.2)),
    );
    expectClose(fromEulerOrder({ x: -0.4, y: 0.3, z: 1.2 }, "unity"), zThenXThenY, 1e-15);
  });

  it("the angles of any rotation, in any order, give the rotation back", () => {
    fc.assert(
      fc.property(unitQuat, eulerOrder, (q, order) => {
        const r = toEulerOrder(q, order);
        sameRotation(fromEulerOrder(r.angles, order), q);
        for (const a of [r.angles.x, r.angles.y, r.angles.z]) {
          expect(a).toBeGreaterThan(-Math.PI);
          expect(a).toBeLessThanOrEqual(Math.PI);
        }
      }),
      { numRuns: RUNS },
    );
  });

  const middleOf: Record<EulerOrder, keyof AxisAngles> = { YXZ: "x", unity: "x", XYZ: "y", ZYX: "y" };
  const ends: Record<EulerOrder, readonly [keyof AxisAngles, keyof AxisAngles]> = {
    YXZ: ["y", "z"],
    unity: ["y", "z"],
    XYZ: ["x", "z"],
    ZYX: ["z", "x"],
  };

  it.each(EULER_ORDERS)(
    "%s locks when its middle angle is ±90°, and its first and last angle then merge",
    (order) => {
      fc.assert(
        fc.property(angle, angle, fc.constantFrom(-1, 1), (a, c, sign) => {
          const [first, last] = ends[order];
          const at = (p: number, r: number): AxisAngles => ({
            x: 0,
            y: 0,
            z: 0,
            [first]: p,
            [last]: r,
            [middleOf[order]]: (sign * Math.PI) / 2,
          });
          const q = fromEulerOrder(at(a, c), order);
          const r = toEulerOrder(q, order);
          expect(r.locked).toBe(true);
          expect(r.angles[last]).toBe(0);
          sameRotation(fromEulerOrder(r.angles, order), q);
          // Only a + c or a − c matters: moving both by the same amount one of the two ways changes nothing.
          const plus = fromEulerOrder(at(a + 0.4, c + 0.4), order);
          const minus = fromEulerOrder(at(a + 0.4, c - 0.4), order);
          expect(Q.sameRotation(plus, q, CHAIN) || Q.sameRotation(minus, q, CHAIN)).toBe(true);
        }),
        { numRuns: 500 },
      );
    },
  );

  it("Euler angles in a convention are read in its axes and give the course's rotation back", () => {
    fc.assert(
      fc.property(unitQuat, convention, (q, c) => {
        sameRotation(eulerFromConvention(eulerToConvention(q, c).angles, c), q);
      }),
      { numRuns: RUNS },
    );
  });

  it("the course's pitch of 30° (nose down) is Unity's x of −30°: the aeroplane faces Unity's camera, whose +x turn raises a nose on −z", () => {
    const q = fromEuler({ yaw: 0, pitch: 30 * deg, roll: 0 });
    const u = eulerToConvention(q, PRESETS.unity);
    expect(u.angles.x / deg).toBeCloseTo(-30, 12);
    expect(Math.abs(u.angles.y)).toBe(0);
    expect(Math.abs(u.angles.z)).toBe(0);
    sameRotation(eulerFromConvention(u.angles, PRESETS.unity), q);
    expect(eulerToConvention(q, COURSE).angles.x / deg).toBeCloseTo(30, 12);
  });
});

describe("as text", () => {
  it("presets by name and any other choice as three words, and back", () => {
    for (const id of PRESET_IDS) expect(parseConvention(id)).toEqual(PRESETS[id]);
    for (const c of conventions) expect(parseConvention(formatConvention(c))).toEqual(c);
    expect(formatConvention(COURSE)).toBe("course");
    expect(formatConvention({ order: "xyzw", axes: "zup", euler: "YXZ" })).toBe("xyzw,zup,YXZ");
  });

  it.each(["", "Unity", "xyzw,unity", "xyzw,unity,YXZ,", "toString", "__proto__", "wxyz,left,YXZ"])(
    "%j is not a convention",
    (text) => {
      expect(parseConvention(text)).toBeUndefined();
    },
  );
});

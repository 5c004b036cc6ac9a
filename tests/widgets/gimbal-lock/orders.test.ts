/**
 * The gimbal in every Euler order of src/math/convention.ts (issue 16): the rings nest in the
 * order's intrinsic axes and compose to the convention's rotation, the lock comes when the
 * middle angle is ±90° and there the first and the last angle merge (only their sum or their
 * difference matters), and every name follows the order.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Convention, EulerOrder } from "../../../src/math/convention";
import {
  AXES,
  COURSE,
  EULER_ORDERS,
  PRESETS,
  eulerFromConvention,
  eulerToConvention,
  intrinsicAxes,
  vecFromAxes,
} from "../../../src/math/convention";
import { fromEuler } from "../../../src/math/euler";
import { rotate, sameRotation } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import type { Angles } from "../../../src/widgets/gimbal-lock/gimbal";
import {
  anglesOf,
  describeState,
  lockReading,
  orientation,
  parseTypedAngle,
  readoutLines,
  ringAxes,
  ringFrames,
  ringLocalAxes,
  stateOf,
  wordsOf,
} from "../../../src/widgets/gimbal-lock/gimbal";
import {
  compareLines,
  compareSentence,
  presetIn,
  PRESETS as PATHS,
  slerpAt,
  summarize,
} from "../../../src/widgets/gimbal-lock/interp";
import { RAD_PER_DEG } from "../../../src/widgets/kit/format";

/** A few products of unit quaternions: rounding only. */
const ROUNDING = 1e-12;
/** The readout's four decimals, as anglesOf rounds. */
const SHOWN = 0.5e-4 + 1e-12;

/** Every Euler order in every frame of axes (the component order names no angle). */
const GIMBALS: readonly Convention[] = EULER_ORDERS.flatMap((euler) =>
  AXES.map((axes) => ({ order: "xyzw" as const, axes, euler })),
);
const named = GIMBALS.map((c) => [`${c.euler} in ${c.axes} axes`, c] as const);

const firstOrLast = fc.double({ min: -179, max: 179, noNaN: true });
const middle = fc.double({ min: -89, max: 89, noNaN: true });
const anglesArb = fc.record({ yaw: firstOrLast, pitch: middle, roll: firstOrLast });

/** The angles by axis, radians, as src/math/convention.ts writes them. */
function byAxis(a: Angles, euler: EulerOrder): { x: number; y: number; z: number } {
  const r = (d: number): number => d * RAD_PER_DEG;
  switch (euler) {
    case "YXZ":
    case "unity":
      return { y: r(a.yaw), x: r(a.pitch), z: r(a.roll) };
    case "XYZ":
      return { x: r(a.yaw), y: r(a.pitch), z: r(a.roll) };
    case "ZYX":
      return { z: r(a.yaw), y: r(a.pitch), x: r(a.roll) };
  }
}

describe("the gimbal's rings in every Euler order", () => {
  it.each(named)("%s: nested outer ⊃ middle ⊃ inner, they compose to eulerFromConvention", (_, c) => {
    fc.assert(
      fc.property(anglesArb, (a) => {
        const q = eulerFromConvention(byAxis(a, c.euler), c);
        expect(sameRotation(orientation(a, c), q, ROUNDING)).toBe(true);
        expect(sameRotation(ringFrames(a, c).roll, q, ROUNDING)).toBe(true);
      }),
    );
  });

  it("in the course's order they are src/math's fromEuler, to the last bit", () => {
    const a = { yaw: 30, pitch: 20, roll: 10 };
    const rad = { yaw: 30 * RAD_PER_DEG, pitch: 20 * RAD_PER_DEG, roll: 10 * RAD_PER_DEG };
    expect(orientation(a, COURSE)).toEqual(fromEuler(rad));
    expect(orientation(a, PRESETS.course)).toEqual(orientation(a));
  });

  it("turn the outer ring about the order's first axis as it lies in the scene, the inner about the last", () => {
    // three.js's XYZ: x outermost; Unity: y outermost, its z the scene's −z; ROS's ZYX, z up: z is the scene's y.
    const along = (a: V.Vec3, b: V.Vec3): boolean => V.length(V.sub(a, b)) < 1e-15;
    const three = ringLocalAxes(PRESETS.three);
    expect([along(three.yaw, V.X_AXIS), along(three.pitch, V.Y_AXIS), along(three.roll, V.Z_AXIS)]).toEqual([
      true,
      true,
      true,
    ]);
    const unity = ringLocalAxes(PRESETS.unity);
    expect([
      along(unity.yaw, V.Y_AXIS),
      along(unity.pitch, V.X_AXIS),
      along(unity.roll, V.vec3(0, 0, -1)),
    ]).toEqual([true, true, true]);
    expect(along(ringLocalAxes(PRESETS.ros).yaw, V.Y_AXIS)).toBe(true);
    expect(along(ringLocalAxes(PRESETS.blender).roll, vecFromAxes(V.Z_AXIS, "zup"))).toBe(true);
    for (const [, c] of named) {
      const axes = ringAxes({ yaw: 40, pitch: 25, roll: -70 }, c);
      // The outer ring's axis is fixed in the world, whatever the angles.
      expect(V.angleBetween(axes.yaw, ringLocalAxes(c).yaw)).toBeLessThan(1e-12);
    }
  });

  it.each(named)("%s: the inner axis lines up with the outer one at middle ±90°, and only there", (_, c) => {
    // The outer axis is the order's first, as src/math/convention.ts maps it into the scene.
    const first = intrinsicAxes(c.euler)[0];
    const outer = vecFromAxes(V.vec3(first === 0 ? 1 : 0, first === 1 ? 1 : 0, first === 2 ? 1 : 0), c.axes);
    for (const pitch of [90, -90]) {
      const axes = ringAxes({ yaw: 35, pitch, roll: -50 }, c);
      expect(V.length(V.sub(axes.yaw, outer))).toBeLessThan(1e-12);
      expect(V.length(V.cross(axes.yaw, axes.roll))).toBeLessThan(1e-12);
    }
    const apart = ringAxes({ yaw: 35, pitch: 89, roll: -50 }, c);
    // Parallel or antiparallel (XYZ's inner axis comes onto +x, YXZ's onto −y): 1° from the line.
    const off = V.angleBetween(apart.yaw, apart.roll) / RAD_PER_DEG;
    expect(Math.min(off, 180 - off)).toBeCloseTo(1, 9);
    // Away from the lock the three axes span space: the middle one is never parallel to either.
    const free = ringAxes({ yaw: 35, pitch: 20, roll: -50 }, c);
    expect(Math.abs(V.dot(free.yaw, V.cross(free.pitch, free.roll)))).toBeCloseTo(
      Math.cos(20 * RAD_PER_DEG),
      12,
    );
  });
});

describe("the lock in every Euler order", () => {
  it.each(named)("%s: at middle ±90° only the combination it names matters", (_, c) => {
    for (const pitch of [90, -90]) {
      const a = { yaw: 50, pitch, roll: 20 };
      expect(sameRotation(orientation(a, c), eulerFromConvention(byAxis(a, c.euler), c), ROUNDING)).toBe(
        true,
      );
      const lock = lockReading(a, c);
      if (!lock) throw new Error("no lock reading at ±90°");
      const sum = lock.combination.includes("+");
      // Move the first angle by 25° and the last so that the combination stays: the same rotation.
      const b = { yaw: 75, pitch, roll: sum ? -5 : 45 };
      expect(sameRotation(orientation(a, c), orientation(b, c), ROUNDING)).toBe(true);
      // And the other combination is not what is left: the rotation changes.
      const other = { yaw: 75, pitch, roll: sum ? 45 : -5 };
      expect(sameRotation(orientation(a, c), orientation(other, c), 1e-3)).toBe(false);
      expect(lock.value).toBe(sum ? 70 : 30);
    }
    expect(lockReading({ yaw: 50, pitch: 89.9999, roll: 20 }, c)).toBeUndefined();
  });

  it("names the merged pair as each order's letters: ψ − φ, x + z, y − z, z − x at +90°", () => {
    const at = (c: Convention, pitch: number): string =>
      lockReading({ yaw: 30, pitch, roll: 10 }, c)?.combination ?? "";
    expect([at(COURSE, 90), at(COURSE, -90)]).toEqual(["ψ − φ", "ψ + φ"]);
    expect([at(PRESETS.three, 90), at(PRESETS.three, -90)]).toEqual(["x + z", "x − z"]);
    expect([at(PRESETS.unity, 90), at(PRESETS.unity, -90)]).toEqual(["y − z", "y + z"]);
    expect([at(PRESETS.ros, 90), at(PRESETS.ros, -90)]).toEqual(["z − x", "z + x"]);
  });

  it.each(named)(
    "%s: the reading of q in the order rebuilds q, and says split exactly at the lock",
    (_, c) => {
      fc.assert(
        fc.property(anglesArb, (a) => {
          const q = eulerFromConvention(byAxis(a, c.euler), c);
          const r = anglesOf(q, c);
          expect(r.split).toBe(false);
          for (const n of ["yaw", "pitch", "roll"] as const)
            expect(Math.abs(r[n] - a[n])).toBeLessThanOrEqual(SHOWN);
          expect(eulerToConvention(q, c).locked).toBe(false);
        }),
      );
      const locked = anglesOf(orientation({ yaw: 30, pitch: 90, roll: 10 }, c), c);
      expect(locked.split).toBe(true);
      expect(locked.pitch).toBe(90);
      expect(locked.roll).toBe(0);
    },
  );
});

describe("the names in every Euler order", () => {
  it("keeps yaw, pitch and roll for the course's YXZ, and the letters with the ring's place elsewhere", () => {
    expect(wordsOf(COURSE).label).toEqual({ yaw: "yaw ψ", pitch: "pitch ϑ", roll: "roll φ" });
    expect(wordsOf(PRESETS.three).label).toEqual({
      yaw: "x (outer)",
      pitch: "y (middle)",
      roll: "z (inner)",
    });
    expect(wordsOf(PRESETS.unity).label).toEqual({
      yaw: "y (outer)",
      pitch: "x (middle)",
      roll: "z (inner)",
    });
    expect(wordsOf(PRESETS.ros).label).toEqual({ yaw: "z (outer)", pitch: "y (middle)", roll: "x (inner)" });
  });

  it("reads out each order's angles, q in its components, and the lock of its middle angle", () => {
    const lines = (a: Angles, c: Convention): string[] =>
      readoutLines(stateOf(a, "euler", undefined, c)).map((l) => l.text);
    expect(lines({ yaw: 30, pitch: 90, roll: 10 }, PRESETS.three)).toEqual([
      "x (outer) = 30.0000°",
      "y (middle) = 90.0000°",
      "z (inner) = 10.0000°",
      "q (x, y, z, w) = (0.2418, 0.6645, 0.2418, 0.6645)",
      "locked: yes: at y (middle) +90°, only x + z = 40.0000° matters; x and z turn the plane about the same X axis",
    ]);
    expect(lines({ yaw: 30, pitch: -90, roll: 10 }, PRESETS.unity).at(-1)).toBe(
      "locked: yes: at x (middle) −90°, only y + z = 40.0000° matters; y and z turn the plane about the same vertical axis",
    );
    expect(lines({ yaw: 30, pitch: 20, roll: 10 }, PRESETS.ros).at(-1)).toBe(
      "locked: no: y (middle) is 70.0000° from ±90°, where z and x would merge",
    );
    // In the course's order the readout is lesson 6's.
    expect(lines({ yaw: 30, pitch: 90, roll: 0 }, COURSE).at(-1)).toBe(
      "locked: yes: at pitch +90°, only ψ − φ = 30.0000° matters; yaw and roll turn the plane about the same vertical axis",
    );
  });

  it("the q line is the convention's, the exact value the course's w, x, y, z", () => {
    const a = { yaw: 30, pitch: 20, roll: 10 };
    const q = orientation(a, PRESETS.unity);
    const line = readoutLines(stateOf(a, "euler", q, PRESETS.unity)).find((l) => l.name === "q");
    expect(line?.exact).toBe([q.w, q.x, q.y, q.z].map(String).join(","));
    expect(line?.text).toMatch(/^q \(x, y, z, w\) = \(/u);
  });

  it("says the state and refuses a typed angle in the order's names", () => {
    expect(describeState(stateOf({ yaw: 30, pitch: 90, roll: 10 }, "euler", undefined, PRESETS.three))).toBe(
      "x (outer) 30°, y (middle) 90°, z (inner) 10°. Gimbal lock: only x + z = 40° matters.",
    );
    expect(() => parseTypedAngle("pitch", "95", wordsOf(PRESETS.three))).toThrow(
      "y (middle) goes from −90° to 90°; past ±90° the same orientation is y 180° − y with x and z turned by 180°",
    );
    expect(() => parseTypedAngle("pitch", "95")).toThrow(/^Pitch goes from −90° to 90°/u);
  });

  it("compares the two ways in the order's own angles, round that order's pole", () => {
    const c = PRESETS.three;
    // In a cyclic order the last angle turns the other way, or first and last would cancel near the lock.
    const p = presetIn(PATHS.pole, c);
    expect(p.label).toBe("Round the pole: (0°, −75°, 0°) to (180°, −75°, −180°)");
    expect(presetIn(PATHS.pole, PRESETS.unity)).toBe(PATHS.pole);
    const s = summarize(p, 60, c);
    // The Euler path round the pole is long in every order: near its own lock.
    expect(s.eulerTurn).toBeGreaterThan(5 * s.slerpTurn);
    const lines = compareLines(p, 0.5, s, c);
    expect(lines.find((l) => l.name === "euler")?.text).toMatch(
      /^Euler angles, each lerped: x = 90\.0000°, y = −75\.0000°, z = −90\.0000°; q = \(/u,
    );
    expect(compareSentence(p, 0, c)).toMatch(
      /^t = 0\.00\. Through the Euler angles: x \(outer\) 0°, y \(middle\) −75°, z \(inner\) 0°\./u,
    );
    expect(sameRotation(slerpAt(p, 1, c), orientation(p.b, c), ROUNDING)).toBe(true);
    expect(rotate(slerpAt(p, 0, c), V.Z_AXIS)).toEqual(rotate(orientation(p.a, c), V.Z_AXIS));
  });
});

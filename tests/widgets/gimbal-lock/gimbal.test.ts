import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { fromEuler, toEuler } from "../../../src/math/euler";
import type { Quat } from "../../../src/math/quat";
import { angleBetween, fromAxisAngle, mul, rotate, sameRotation } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import type { Angles } from "../../../src/widgets/gimbal-lock/gimbal";
import {
  anglesOf,
  canonical,
  describeState,
  isLocked,
  isNearLock,
  lockReading,
  orientation,
  parseTypedAngle,
  rateFactor,
  readoutLines,
  ringAxes,
  ringFrames,
  ringJump,
  ringTurns,
  stateOf,
  pitchStepPosition,
  stepPitch,
  turnSeenThrough,
  worldTurn,
  wrap180,
} from "../../../src/widgets/gimbal-lock/gimbal";
import { START_VIEW } from "../../../src/widgets/gimbal-lock/layout";
import { RAD_PER_DEG, showQuat } from "../../../src/widgets/kit/format";

/** A few products of unit quaternions: rounding only. */
const ROUNDING = 1e-14;
/** The readout's four decimals: a shown value is within half a unit of the last digit. */
const SHOWN = 0.5e-4 + 1e-12;

const yawOrRoll = fc.double({ min: -180, max: 180, noNaN: true });
const pitch = fc.double({ min: -90, max: 90, noNaN: true });
const anglesArb = fc.record({ yaw: yawOrRoll, pitch, roll: yawOrRoll });

function expectSameRotation(p: Quat, q: Quat, tolerance: number): void {
  expect(sameRotation(p, q, tolerance), `${JSON.stringify(p)} vs ${JSON.stringify(q)}`).toBe(true);
}

describe("the gimbal's rings", () => {
  it("compose, nested yaw ⊃ pitch ⊃ roll, to src/math's fromEuler", () => {
    fc.assert(
      fc.property(anglesArb, (a) => {
        const t = ringTurns(a);
        const nested = mul(mul(t.yaw, t.pitch), t.roll);
        const q = fromEuler({
          yaw: a.yaw * RAD_PER_DEG,
          pitch: a.pitch * RAD_PER_DEG,
          roll: a.roll * RAD_PER_DEG,
        });
        for (const k of ["w", "x", "y", "z"] as const)
          expect(Math.abs(nested[k] - q[k])).toBeLessThan(ROUNDING);
        expect(ringFrames(a).roll).toEqual(nested);
        expect(orientation(a)).toEqual(q);
      }),
    );
  });

  it("turn yaw about the fixed Y, pitch about the yawed X, roll about the nose", () => {
    fc.assert(
      fc.property(anglesArb, (a) => {
        const axes = ringAxes(a);
        const q = orientation(a);
        expect(axes.yaw).toEqual(V.Y_AXIS);
        // The pitch axis is the plane's wing axis before roll, and stays horizontal.
        expect(Math.abs(axes.pitch.y)).toBeLessThan(ROUNDING);
        expect(
          V.maxAbsDiff(
            axes.pitch,
            rotate(fromEuler({ yaw: a.yaw * RAD_PER_DEG, pitch: 0, roll: 0 }), V.X_AXIS),
          ),
        ).toBeLessThan(ROUNDING);
        // The roll axis is the nose, wherever the plane points.
        expect(V.maxAbsDiff(axes.roll, rotate(q, V.Z_AXIS))).toBeLessThan(ROUNDING);
      }),
    );
  });

  it("line the roll axis up with the yaw axis at pitch ±90°, and only there", () => {
    for (const p of [90, -90]) {
      const axes = ringAxes({ yaw: 30, pitch: p, roll: 10 });
      expect(V.length(V.cross(axes.yaw, axes.roll))).toBeLessThan(ROUNDING);
    }
    // At pitch +90° the nose points down (−Y): a positive pitch is nose down.
    expect(V.maxAbsDiff(ringAxes({ yaw: 0, pitch: 90, roll: 0 }).roll, V.neg(V.Y_AXIS))).toBeLessThan(
      ROUNDING,
    );
    const away = ringAxes({ yaw: 30, pitch: 89.9, roll: 10 });
    expect(V.angleBetween(away.yaw, V.neg(away.roll)) / RAD_PER_DEG).toBeCloseTo(0.1, 9);
  });
});

describe("the lock", () => {
  it("is reported at pitch ±90° and not elsewhere, not even at 89.9° or 89.9999°", () => {
    expect(isLocked(90)).toBe(true);
    expect(isLocked(-90)).toBe(true);
    for (const p of [0, 45, 80, 89, 89.9, 89.9999, -89, -89.9, -89.9999, -45]) {
      expect(isLocked(p), `pitch ${p}`).toBe(false);
    }
    fc.assert(
      fc.property(fc.double({ min: -89.9999, max: 89.9999, noNaN: true }), (p) => {
        expect(isLocked(p)).toBe(false);
      }),
    );
  });

  it("is reported exactly when the readout shows pitch ±90.0000°", () => {
    for (const p of [89.99994, 89.99995, 89.99996, 90, -89.99996, -89.99994, 89.9999]) {
      const shown = readoutLines(stateOf({ yaw: 0, pitch: p, roll: 0 })).find(
        (l) => l.name === "pitch",
      )?.text;
      expect(isLocked(p), `pitch ${p} shown as ${shown}`).toBe(/[=] −?90\.0000°/u.test(shown ?? ""));
    }
  });

  it("warns within 10° of ±90° (but not at the lock itself, which says more)", () => {
    expect(isNearLock(79.9)).toBe(false);
    expect(isNearLock(80)).toBe(true);
    expect(isNearLock(-85)).toBe(true);
    expect(isNearLock(89.9999)).toBe(true);
    expect(isNearLock(90)).toBe(false);
    expect(isNearLock(20)).toBe(false);
  });

  it("leaves only ψ − φ at +90° and ψ + φ at −90°, as lesson 6 derives", () => {
    fc.assert(
      fc.property(yawOrRoll, yawOrRoll, (yaw, roll) => {
        const up = lockReading({ yaw, pitch: 90, roll });
        const down = lockReading({ yaw, pitch: -90, roll });
        expect(up?.combination).toBe("ψ − φ");
        expect(down?.combination).toBe("ψ + φ");
        // The orientation depends on that combination alone: roll 0 with all of it in yaw.
        expectSameRotation(
          orientation({ yaw, pitch: 90, roll }),
          orientation({ yaw: up?.value ?? NaN, pitch: 90, roll: 0 }),
          1e-5,
        );
        expectSameRotation(
          orientation({ yaw, pitch: -90, roll }),
          orientation({ yaw: down?.value ?? NaN, pitch: -90, roll: 0 }),
          1e-5,
        );
      }),
    );
    // The lesson's worked example: (30°, 90°, 0°) and (60°, 90°, 30°) are one orientation.
    expectSameRotation(
      orientation({ yaw: 30, pitch: 90, roll: 0 }),
      orientation({ yaw: 60, pitch: 90, roll: 30 }),
      ROUNDING,
    );
    expect(lockReading({ yaw: 30, pitch: 90, roll: 0 })?.value).toBe(30);
    expect(lockReading({ yaw: 30, pitch: 89.9, roll: 0 })).toBeUndefined();
  });

  it("makes the yaw and the roll slider turn the plane about the same world axis at pitch ±90°", () => {
    const step = 7;
    for (const p of [90, -90]) {
      const a: Angles = { yaw: 30, pitch: p, roll: 10 };
      const q = orientation(a);
      const byYaw = worldTurn(q, orientation({ ...a, yaw: a.yaw + step }));
      const byRoll = worldTurn(q, orientation({ ...a, roll: a.roll + step }));
      // Both are turns by 7° about the vertical: yaw about +Y, roll about ∓Y.
      expect(byYaw.angle / RAD_PER_DEG).toBeCloseTo(step, 9);
      expect(byRoll.angle / RAD_PER_DEG).toBeCloseTo(step, 9);
      expect(V.length(V.cross(byYaw.axis, byRoll.axis))).toBeLessThan(1e-9);
      expect(V.maxAbsDiff(byYaw.axis, V.Y_AXIS)).toBeLessThan(1e-9);
      expect(V.dot(byRoll.axis, V.Y_AXIS)).toBeCloseTo(p > 0 ? -1 : 1, 9);
    }
  });

  it("keeps the yaw and the roll slider's axes apart away from the lock (at 89° by 1°)", () => {
    const a: Angles = { yaw: 30, pitch: 89, roll: 10 };
    const q = orientation(a);
    const byYaw = worldTurn(q, orientation({ ...a, yaw: a.yaw + 1 }));
    const byRoll = worldTurn(q, orientation({ ...a, roll: a.roll + 1 }));
    const between = V.angleBetween(byYaw.axis, V.neg(byRoll.axis)) / RAD_PER_DEG;
    expect(between).toBeCloseTo(1, 6);
  });

  it("moves yaw by δ / cos ϑ for a small turn δ of the plane about the worst axis", () => {
    for (const p of [0, 30, 60, 80, 85]) {
      const a: Angles = { yaw: 20, pitch: p, roll: -15 };
      const axes = ringAxes(a);
      // The worst axis for yaw is pitch-axis × roll-axis (a unit vector, the two are perpendicular).
      const worst = V.cross(axes.pitch, axes.roll);
      const delta = 1e-4 * RAD_PER_DEG;
      const turned = mul(fromAxisAngle(worst, delta), orientation(a));
      const e = toEuler(turned);
      const dYaw = wrap180(e.yaw / RAD_PER_DEG - a.yaw);
      expect(Math.abs(dYaw) / (delta / RAD_PER_DEG)).toBeCloseTo(rateFactor(p), 3);
    }
    expect(rateFactor(90)).toBe(Infinity);
  });
});

describe("quaternion mode", () => {
  it("reads the angles back with toEuler, rounded as shown, and they rebuild q", () => {
    fc.assert(
      fc.property(anglesArb, (a) => {
        const q = orientation(a);
        const r = anglesOf(q);
        const e = toEuler(q);
        expect(Math.abs(r.pitch - e.pitch / RAD_PER_DEG)).toBeLessThanOrEqual(SHOWN);
        // Four decimals of degrees are 9e-7 rad: the rebuilt orientation is that close.
        expect(angleBetween(orientation(r), q)).toBeLessThan(4e-6);
      }),
    );
  });

  it("turns q by a screen turn seen through the view: the arcball's turn in world terms", () => {
    const q = orientation({ yaw: 30, pitch: 20, roll: 10 });
    const turn = fromAxisAngle(V.Y_AXIS, 10 * RAD_PER_DEG);
    const after = turnSeenThrough(START_VIEW, turn, q);
    // On the screen (through the view) the plane turned by exactly the turn.
    expectSameRotation(mul(START_VIEW, after), mul(turn, mul(START_VIEW, q)), ROUNDING);
    // A turn about the screen's vertical moves the nose on screen about that vertical.
    expect(angleBetween(q, after) / RAD_PER_DEG).toBeCloseTo(10, 9);
  });

  it("flags a jump of the rings when yaw and roll leap while the plane barely turns", () => {
    const before = orientation({ yaw: 10, pitch: 89.5, roll: 0 });
    // Turning the plane by 1° about the wing's horizontal axis near the lock: over the pole.
    const after = mul(fromAxisAngle(V.X_AXIS, 1 * RAD_PER_DEG), before);
    const a = anglesOf(before);
    const b = anglesOf(after);
    const jump = ringJump(a, b, before, after);
    expect(jump, `${JSON.stringify(a)} → ${JSON.stringify(b)}`).toBeDefined();
    expect(jump?.turned).toBeCloseTo(1, 9);
    // Far from the lock the same turn moves the angles by about as much as the plane.
    const calm = orientation({ yaw: 10, pitch: 20, roll: 0 });
    const calmAfter = mul(fromAxisAngle(V.X_AXIS, 1 * RAD_PER_DEG), calm);
    expect(ringJump(anglesOf(calm), anglesOf(calmAfter), calm, calmAfter)).toBeUndefined();
  });
});

describe("typing, the readout and the clicker", () => {
  it("takes degrees, with or without °, and a true minus", () => {
    expect(parseTypedAngle("yaw", "30")).toBe(30);
    expect(parseTypedAngle("pitch", "−45°")).toBe(-45);
    expect(parseTypedAngle("roll", " 12.5 ")).toBe(12.5);
    expect(parseTypedAngle("pitch", "90")).toBe(90);
  });

  it("says in words what is wrong with a bad angle", () => {
    expect(() => parseTypedAngle("pitch", "100")).toThrow(/Pitch goes from −90° to 90°/u);
    expect(() => parseTypedAngle("yaw", "400")).toThrow(/Yaw goes from −180° to 180°/u);
    expect(() => parseTypedAngle("yaw", "")).toThrow(/number of degrees/u);
    expect(() => parseTypedAngle("yaw", "π/2")).toThrow(/not radians/u);
    expect(() => parseTypedAngle("roll", "abc")).toThrow();
    expect(() => parseTypedAngle("roll", "1, 2")).toThrow();
  });

  it("reads a decimal comma and the º of Spanish keyboards, as a phone's number pad gives them", () => {
    expect(parseTypedAngle("roll", "1,2")).toBe(1.2);
    expect(parseTypedAngle("yaw", "20,0")).toBe(20);
    expect(parseTypedAngle("pitch", "45º")).toBe(45);
  });

  it("reads out yaw, pitch, roll, q (w first) and the lock, four decimals and a true minus", () => {
    const lines = readoutLines(stateOf({ yaw: 30, pitch: 90, roll: 0 }));
    expect(lines.map((l) => l.name)).toEqual(["yaw", "pitch", "roll", "q", "locked"]);
    expect(lines[1]?.text).toBe("pitch ϑ = 90.0000°");
    const q = orientation({ yaw: 30, pitch: 90, roll: 0 });
    expect(lines[3]?.text).toBe(`q = ${showQuat(q)}`);
    expect(lines[4]?.text).toMatch(/^locked: yes: at pitch \+90°, only ψ − φ = 30\.0000° matters/u);
    expect(readoutLines(stateOf({ yaw: 30, pitch: -90, roll: 10 }))[4]?.text).toMatch(
      /only ψ \+ φ = 40\.0000° matters/u,
    );
    expect(readoutLines(stateOf({ yaw: 30, pitch: 20, roll: 10 }))[4]?.text).toBe(
      "locked: no: pitch is 70.0000° from ±90°",
    );
    expect(readoutLines(stateOf({ yaw: -30, pitch: 0, roll: 0 }))[0]?.text).toBe("yaw ψ = −30.0000°");
    expect(describeState(stateOf({ yaw: 30, pitch: 90, roll: 0 }))).toBe(
      "Yaw 30°, pitch 90°, roll 0°. Gimbal lock: only ψ − φ = 30° matters.",
    );
  });

  it("reads an out-of-range attribute as the orientation it builds", () => {
    expect(canonical({ yaw: 30, pitch: 20, roll: 10 })).toEqual({ yaw: 30, pitch: 20, roll: 10 });
    const c = canonical({ yaw: 270, pitch: 100, roll: 0 });
    expect(c.pitch).toBeGreaterThanOrEqual(-90);
    expect(c.pitch).toBeLessThanOrEqual(90);
    expectSameRotation(orientation(c), orientation({ yaw: 270, pitch: 100, roll: 0 }), 1e-5);
  });

  it("walks the pitch into the lock, click by click, and back to where the lesson began", () => {
    const walk: number[] = [];
    for (let p: number | undefined = 20; p !== undefined; p = stepPitch(p, 1, 20)) walk.push(p);
    expect(walk).toEqual([20, 30, 60, 80, 89, 90]);
    expect(stepPitch(90, 1, 20)).toBeUndefined();
    const back: number[] = [];
    for (let p: number | undefined = 90; p !== undefined; p = stepPitch(p, -1, 20)) back.push(p);
    expect(back).toEqual([90, 89, 80, 60, 30, 20]);
    // The locked widget starts at 90°: ← leaves its slide at once.
    expect(stepPitch(90, -1, 90)).toBeUndefined();
    expect(stepPitch(0, -1, 0)).toBeUndefined();
  });

  it("counts the walk from the lesson's pitch: 5 steps from 20° or 0°, none from the lock", () => {
    expect(pitchStepPosition(20, 20)).toEqual({ at: 0, of: 5 });
    expect(pitchStepPosition(0, 0)).toEqual({ at: 0, of: 5 });
    expect(pitchStepPosition(-45, -45)).toEqual({ at: 0, of: 6 });
    expect(pitchStepPosition(90, 90)).toBeUndefined();
    expect(pitchStepPosition(89.99999, 20)).toEqual({ at: 5, of: 5 });
    // Moved between stops, or below where the lesson began (a slider, a link).
    expect(pitchStepPosition(45, 20)).toEqual({ at: 1, of: 5 });
    expect(pitchStepPosition(-30, 20)).toEqual({ at: 0, of: 5 });
    expect(stepPitch(45, -1, 20)).toBe(20);
    expect(stepPitch(-30, 1, 20)).toBe(30);
    expect(stepPitch(-30, -1, 20)).toBeUndefined();
  });

  it("steps as its position says, from any pitch and any lesson pitch", () => {
    const deg = fc.double({ min: -90, max: 90, noNaN: true });
    fc.assert(
      fc.property(deg, deg, fc.constantFrom<1 | -1>(1, -1), (pitch, start, d) => {
        const p = pitchStepPosition(pitch, start);
        const next = stepPitch(pitch, d, start);
        if (!p) return next === undefined;
        const can = d > 0 ? p.at < p.of : p.at > 0;
        if (next === undefined) return !can;
        const q = pitchStepPosition(next, start);
        return can && q?.at === p.at + d && q.of === p.of;
      }),
    );
  });
});

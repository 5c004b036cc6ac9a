import { describe, expect, it } from "vitest";
import type { Convention } from "../../../../src/math/convention";
import { PRESETS as CONVENTIONS } from "../../../../src/math/convention";
import { IDENTITY, angleBetween } from "../../../../src/math/quat";
import type { Angles } from "../../../../src/widgets/gimbal-lock/gimbal";
import { isLocked, isNearLock, lockReading, orientation } from "../../../../src/widgets/gimbal-lock/gimbal";
import { PRESETS, eulerLerp, slerpAt } from "../../../../src/widgets/gimbal-lock/interp";
import {
  gimbalLockKeys,
  gimbalWords,
  summarizeGimbalLock,
} from "../../../../src/widgets/kit/summaries/gimbal-lock";

function said(
  a: Angles,
  mode: "euler" | "quaternion" = "euler",
  compare?: { t: number; apart: number },
): string[] {
  return summarizeGimbalLock({
    q: orientation(a),
    pitch: a.pitch,
    locked: isLocked(a.pitch),
    near: isNearLock(a.pitch),
    mode,
    lock: lockReading(a),
    compare,
    view: IDENTITY,
  });
}

describe("summarizeGimbalLock", () => {
  it("at the reference orientation: nose toward you, top up, no lock", () => {
    expect(said({ yaw: 0, pitch: 0, roll: 0 })).toEqual([
      "The nose points straight toward you; the top (tail fin) points straight up.",
      "No gimbal lock: pitch is 0°, far from ±90°, and the three rings turn about three different axes.",
    ]);
  });

  it("at pitch 90°: yaw and roll turn about the same vertical axis, and what is left of them", () => {
    expect(said({ yaw: 60, pitch: 90, roll: 10 })).toEqual([
      "The nose points straight down; the top (tail fin) points to the right and toward you.",
      "Yaw and roll now turn about the same vertical axis: gimbal lock. Only ψ − φ = 50° matters.",
    ]);
    // Only the difference counts: the same yaw − roll, the same orientation, the same words.
    expect(said({ yaw: 80, pitch: 90, roll: 30 })).toEqual(said({ yaw: 60, pitch: 90, roll: 10 }));
  });

  it("at pitch −90° the sum is what is left", () => {
    expect(said({ yaw: 30, pitch: -90, roll: 10 })[1]).toBe(
      "Yaw and roll now turn about the same vertical axis: gimbal lock. Only ψ + φ = 40° matters.",
    );
  });

  it("near the lock: how far, to a tenth of a degree", () => {
    expect(said({ yaw: 0, pitch: 80, roll: 0 })[1]).toBe(
      "Near gimbal lock: pitch is 10° from 90°, so the yaw and roll axes are only 10° apart.",
    );
    expect(said({ yaw: 0, pitch: -89.9, roll: 0 })[1]).toBe(
      "Near gimbal lock: pitch is 0.1° from −90°, so the yaw and roll axes are only 0.1° apart.",
    );
  });

  it("in quaternion mode the lock is the Euler reading's singularity", () => {
    expect(said({ yaw: 20, pitch: 90, roll: 0 }, "quaternion").slice(1)).toEqual([
      "Yaw and roll now turn about the same vertical axis: gimbal lock.",
      "The Euler reading is singular here: it says roll 0 and puts the whole turn in yaw.",
    ]);
  });

  it("a yaw of 90° turns the nose to the right", () => {
    expect(said({ yaw: 90, pitch: 30, roll: 0 })).toEqual([
      "The nose points to the right and down; the top (tail fin) points up and slightly to the right.",
      "No gimbal lock: pitch is 30°, far from ±90°, and the three rings turn about three different axes.",
    ]);
  });

  it("with the comparison open: how far apart the two paths are at t", () => {
    const p = PRESETS.pole;
    const apart = (t: number): number =>
      (angleBetween(orientation(eulerLerp(p.a, p.b, t)), slerpAt(p, t)) * 180) / Math.PI;
    const mid = said({ yaw: 0, pitch: 0, roll: 0 }, "euler", { t: 0.5, apart: apart(0.5) }).at(-1);
    expect(mid).toMatch(/^At t = 0\.50 the Euler-angle path and slerp are \d+° apart\.$/u);
    expect(Number(/(\d+)°/u.exec(mid ?? "")?.[1])).toBeGreaterThan(30);
    expect(said({ yaw: 0, pitch: 0, roll: 0 }, "euler", { t: 0, apart: apart(0) }).at(-1)).toBe(
      "At t = 0.00 the Euler-angle path and slerp agree.",
    );
  });

  it("the keys follow the mode", () => {
    expect(gimbalLockKeys("euler")[0]?.does).toMatch(/Turn the view/u);
    expect(gimbalLockKeys("quaternion")[0]?.does).toMatch(/Turn the plane/u);
    expect(gimbalLockKeys("euler").map((k) => k.keys)).toEqual(["Arrow keys", "Shift+arrow keys", "N"]);
  });
});

/** The summary of angles in a convention's order, as the widget builds it. */
function saidIn(c: Convention, a: Angles, mode: "euler" | "quaternion" = "euler"): string[] {
  return summarizeGimbalLock({
    q: orientation(a, c),
    pitch: a.pitch,
    locked: isLocked(a.pitch),
    near: isNearLock(a.pitch),
    mode,
    lock: lockReading(a, c),
    view: IDENTITY,
    words: gimbalWords(c),
  }).slice(1);
}

describe("summarizeGimbalLock in every Euler order", () => {
  it("three.js's XYZ: the lock at y ±90°, where x and z merge (their sum at +90°)", () => {
    const c = CONVENTIONS.three;
    expect(saidIn(c, { yaw: 30, pitch: 20, roll: 10 })).toEqual([
      "No gimbal lock: the middle angle, y, is 20°, far from ±90°, where x and z would merge, and the three rings turn about three different axes.",
    ]);
    expect(saidIn(c, { yaw: 30, pitch: 90, roll: 10 })).toEqual([
      "The x (outer) and z (inner) rings now turn about the same X axis: gimbal lock. Only x + z = 40° matters.",
    ]);
    expect(saidIn(c, { yaw: 30, pitch: -90, roll: 10 })[0]).toMatch(/Only x − z = 20° matters\.$/u);
    expect(saidIn(c, { yaw: 0, pitch: 85, roll: 0 })).toEqual([
      "Near gimbal lock: the middle angle, y, is 5° from 90°, so the x and z axes are only 5° apart.",
    ]);
  });

  it("aerospace ZYX in ROS's z-up axes: z and x merge about the vertical, their difference at +90°", () => {
    expect(saidIn(CONVENTIONS.ros, { yaw: 30, pitch: 90, roll: 10 })).toEqual([
      "The z (outer) and x (inner) rings now turn about the same vertical axis: gimbal lock. Only z − x = 20° matters.",
    ]);
  });

  it("Unity: y outermost, x in the middle; in quaternion mode the reading puts it all in y", () => {
    expect(saidIn(CONVENTIONS.unity, { yaw: 30, pitch: -90, roll: 10 }, "quaternion")).toEqual([
      "The y (outer) and z (inner) rings now turn about the same vertical axis: gimbal lock.",
      "The Euler reading is singular here: it says z 0 and puts the whole turn in y.",
    ]);
  });

  it("the course's words without the order, and with it", () => {
    const a = { yaw: 60, pitch: 90, roll: 10 };
    expect(saidIn(CONVENTIONS.course, a)).toEqual(said(a).slice(1));
  });
});

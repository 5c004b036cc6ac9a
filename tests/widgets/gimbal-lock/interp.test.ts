import { describe, expect, it } from "vitest";
import { toEuler } from "../../../src/math/euler";
import { angleBetween, sameRotation } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { orientation } from "../../../src/widgets/gimbal-lock/gimbal";
import {
  PRESETS,
  PRESET_IDS,
  SAMPLES,
  compareLines,
  compareSentence,
  eulerAt,
  eulerLerp,
  nose,
  sample,
  slerpAt,
  summarize,
  turnLength,
} from "../../../src/widgets/gimbal-lock/interp";
import { RAD_PER_DEG } from "../../../src/widgets/kit/format";

/** A few products and a slerp: rounding only. */
const ROUNDING = 1e-12;
/** What SAMPLES promises: the sampled lengths within 0.1° of the true ones. */
const SAMPLED = 0.1;

describe("interpolating from A to B", () => {
  it.each(PRESET_IDS)("%s: both ways start at A and end at B", (id) => {
    const p = PRESETS[id];
    for (const at of [eulerAt, slerpAt]) {
      expect(sameRotation(at(p, 0), orientation(p.a), ROUNDING)).toBe(true);
      expect(sameRotation(at(p, 1), orientation(p.b), ROUNDING)).toBe(true);
    }
  });

  it("lerps each Euler angle on its own", () => {
    expect(eulerLerp({ yaw: 0, pitch: -75, roll: 0 }, { yaw: 180, pitch: -75, roll: 180 }, 0.25)).toEqual({
      yaw: 45,
      pitch: -75,
      roll: 45,
    });
  });

  it.each(PRESET_IDS)("%s: slerp turns the plane through the angle from A to B, the shortest way", (id) => {
    const p = PRESETS[id];
    const s = summarize(p);
    const direct = angleBetween(orientation(p.a), orientation(p.b)) / RAD_PER_DEG;
    expect(s.slerpTurn).toBeCloseTo(direct, 9);
    expect(s.eulerTurn).toBeGreaterThanOrEqual(direct - 1e-9);
  });

  it.each(PRESET_IDS)("%s: the sampled lengths are within 0.1° of a ten times finer sampling", (id) => {
    const p = PRESETS[id];
    const fine = summarize(p, 10 * SAMPLES);
    const s = summarize(p);
    expect(Math.abs(s.eulerTurn - fine.eulerTurn)).toBeLessThan(SAMPLED);
    expect(Math.abs(s.eulerNose - fine.eulerNose)).toBeLessThan(SAMPLED);
  });

  it("round the pole, near the lock, the Euler path turns the plane through 356° where slerp needs 30°", () => {
    const p = PRESETS.pole;
    // A and B are 30° apart: B = (180°, −75°, 180°) is (0°, −105°, 0°), a pitch of 30° over the top.
    expect(angleBetween(orientation(p.a), orientation(p.b)) / RAD_PER_DEG).toBeCloseTo(30, 9);
    const s = summarize(p);
    // Yaw and roll both run at 180° per unit of t, about Y and about the nose, which are 15°
    // from parallel: the plane turns at 180° · |Y + nose| = 180° · √(2 + 2 sin 75°).
    expect(s.eulerTurn).toBeCloseTo(180 * Math.sqrt(2 + 2 * Math.sin(75 * RAD_PER_DEG)), 1);
    expect(s.eulerTurn).toBeGreaterThan(355);
    // Its nose circles the pole at 15° from it, half way round: 180° · sin 15° of arc.
    expect(s.eulerNose).toBeCloseTo(180 * Math.sin(15 * RAD_PER_DEG), 1);
    expect(s.slerpNose).toBeCloseTo(30, 6);
    // Half way, the two are far apart, though A and B are close.
    expect(angleBetween(eulerAt(p, 0.5), slerpAt(p, 0.5)) / RAD_PER_DEG).toBeGreaterThan(90);
  });

  it("over the top, slerp passes the nose straight up through pitch −90° (the lock) at t = ½", () => {
    const p = PRESETS.over;
    const mid = toEuler(slerpAt(p, 0.5));
    expect(mid.pitch / RAD_PER_DEG).toBeCloseTo(-90, 6);
    expect(V.maxAbsDiff(nose(slerpAt(p, 0.5)), V.Y_AXIS)).toBeLessThan(1e-9);
    // The Euler path keeps pitch −60° all the way and swings round the side instead.
    for (const q of sample((t) => eulerAt(p, t), 20)) {
      expect(toEuler(q).pitch / RAD_PER_DEG).toBeCloseTo(-60, 9);
    }
    const s = summarize(p);
    expect(s.slerpNose).toBeCloseTo(60, 6);
    // Half a circle of latitude at 30° from the pole: 180° · sin 30° = 90° of arc.
    expect(s.eulerNose).toBeCloseTo(90, 1);
  });

  it("far from the lock, the two ways nearly agree (within 6° all the way)", () => {
    const p = PRESETS.far;
    const worst = Math.max(
      ...sample((t) => eulerAt(p, t), 50).map((q, i) => angleBetween(q, slerpAt(p, i / 50)) / RAD_PER_DEG),
    );
    expect(worst).toBeLessThan(6);
    const s = summarize(p);
    expect(s.eulerTurn / s.slerpTurn).toBeLessThan(1.02);
  });

  it("turnLength of a path that goes and comes back counts both ways", () => {
    const a = orientation({ yaw: 0, pitch: 0, roll: 0 });
    const b = orientation({ yaw: 40, pitch: 0, roll: 0 });
    expect(turnLength([a, b, a])).toBeCloseTo(80, 9);
  });

  it("reads out both ways at t, how far apart they are, and the paths' lengths", () => {
    const p = PRESETS.over;
    const lines = compareLines(p, 0.5, summarize(p));
    expect(lines.map((l) => l.name)).toEqual(["t", "euler", "slerp", "apart", "lengths"]);
    expect(lines[0]?.text).toBe("t = 0.50");
    expect(lines[1]?.text).toMatch(
      /^Euler angles, each lerped: ψ = 0\.0000°, ϑ = −60\.0000°, φ = 90\.0000°/u,
    );
    expect(lines[2]?.text).toMatch(/ϑ = −90\.0000°.*at the lock/u);
    expect(lines[4]?.text).toMatch(
      /turns through 347\.\d° in all along the Euler path and 60\.0° along slerp's/u,
    );
  });

  it("says the comparison in one sentence for the screen reader", () => {
    expect(compareSentence(PRESETS.over, 0.5)).toBe(
      "t = 0.50. Through the Euler angles: yaw 0°, pitch −60°, roll 90°. By slerp: yaw −90°, pitch −90°, roll 0°. " +
        `${(Math.round((angleBetween(eulerAt(PRESETS.over, 0.5), slerpAt(PRESETS.over, 0.5)) / RAD_PER_DEG) * 10) / 10).toFixed(1)}° apart.`,
    );
  });
});

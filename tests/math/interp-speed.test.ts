import { describe, expect, it } from "vitest";
import { speedRatio } from "../../src/math/interp-speed";
import { fromAxisAngle } from "../../src/math/quat";
import { vec3 } from "../../src/math/vec3";

const p = fromAxisAngle(vec3(0, 1, 0), 0);
const DEG = Math.PI / 180;

/** nlerp's angle from p: atan2(t sin α, (1 − t) + t cos α), so its speed is sin α / |(1 − t) p + t q|². */
function nlerpRatio(alpha: number, t: number): number {
  const lenSq = (1 - t) ** 2 + 2 * t * (1 - t) * Math.cos(alpha) + t ** 2;
  return Math.sin(alpha) / lenSq / alpha;
}

describe("speedRatio: how fast each method turns against slerp", () => {
  it("slerp holds one speed the whole way", () => {
    const q = fromAxisAngle(vec3(1, 0, 0), 150 * DEG);
    for (const t of [0, 0.1, 0.3, 0.5, 0.8, 1]) expect(speedRatio("slerp", p, q, t)).toBeCloseTo(1, 6);
  });

  it("nlerp and lerp speed up in the middle and slow at the ends, as the closed form says", () => {
    const q = fromAxisAngle(vec3(0, 1, 0), 160 * DEG);
    const alpha = 80 * DEG;
    for (const t of [0.05, 0.25, 0.5, 0.75, 0.95]) {
      expect(speedRatio("nlerp", p, q, t)).toBeCloseTo(nlerpRatio(alpha, t), 5);
      expect(speedRatio("lerp", p, q, t)).toBeCloseTo(nlerpRatio(alpha, t), 5);
    }
    expect(speedRatio("nlerp", p, q, 0.5)).toBeGreaterThan(1.2);
    expect(speedRatio("nlerp", p, q, 0.02)).toBeLessThan(0.9);
  });

  it("fast slerp stays within a few parts in a thousand of slerp's speed", () => {
    const q = fromAxisAngle(vec3(0, 0, 1), 120 * DEG);
    for (const t of [0.1, 0.3, 0.5, 0.7, 0.9])
      expect(Math.abs(speedRatio("fast", p, q, t) - 1)).toBeLessThan(5e-3);
  });

  it("is 1 when there is nothing to turn", () => {
    expect(speedRatio("nlerp", p, p, 0.5)).toBe(1);
  });
});

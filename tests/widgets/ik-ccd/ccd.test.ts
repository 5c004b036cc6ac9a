import { describe, expect, it } from "vitest";
import { isFiniteQuat, rotate } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { ARM_OFFSETS } from "../../../src/scene/arm-layout";
import { REACH, START, TOLERANCE, ccdStep, jointOf, solve } from "../../../src/widgets/ik-ccd/ccd";
import { status } from "../../../src/widgets/ik-ccd/readout";

/** Fifteen passes of three joints: CCD on this arm gets within 1e-3 of a reachable target in fewer. */
const ENOUGH = 45;

describe("CCD on a three-link arm", () => {
  it("turns the last joint first, then the middle, then the base, and round again", () => {
    expect([0, 1, 2, 3, 4, 5].map((i) => jointOf(i))).toEqual([2, 1, 0, 2, 1, 0]);
  });

  it("one iteration points the end effector from the turned joint straight at the target", () => {
    const target = V.vec3(1, 1.5, -0.5);
    const { locals } = ccdStep(START, target, 2);
    const after = solve(target, 1);
    expect(after.locals).toEqual(locals);
    const joint = after.poses[2]?.start ?? V.ZERO;
    expect(V.angleBetween(V.sub(after.end, joint), V.sub(target, joint))).toBeLessThan(1e-9);
    expect(locals.every(isFiniteQuat)).toBe(true);
  });

  it("converges on reachable targets, in every direction, within the tolerance", () => {
    for (const target of [
      V.vec3(1.2, 1.6, 0.8),
      V.vec3(-1, 0.5, 1),
      V.vec3(0.3, -2, -1),
      V.vec3(2.5, 0.2, 0.1),
    ]) {
      const s = solve(target, ENOUGH);
      expect(s.distance, `target ${JSON.stringify(target)}`).toBeLessThanOrEqual(TOLERANCE);
      expect(s.reached).toBe(true);
      expect(s.outOfReach).toBe(false);
    }
  });

  it("never gets farther from the target: each iteration is a turn towards it", () => {
    const target = V.vec3(-1.5, 1, 1);
    let last = Infinity;
    for (let i = 0; i <= 30; i++) {
      const d = solve(target, i).distance;
      expect(d).toBeLessThanOrEqual(last + 1e-12);
      last = d;
    }
  });

  it("stretches straight towards an unreachable target, without NaN (slowly: 100 passes)", () => {
    const target = V.vec3(5, 1, -2);
    const s = solve(target, 300);
    expect(s.outOfReach).toBe(true);
    expect(s.reached).toBe(false);
    const dir = V.normalize(target);
    for (const p of s.poses) {
      expect(V.isFiniteVec3(p.end)).toBe(true);
      // Every link lies along the line from the base to the target.
      expect(V.angleBetween(V.sub(p.end, p.start), dir)).toBeLessThan(1e-9);
    }
    expect(Math.abs(s.distance - (V.length(target) - REACH))).toBeLessThan(1e-9);
    expect(status(s, target)).toMatch(/Out of reach/u);
  });

  it("a target at the base (the zero vector) skips the base joint, never throws, and says so", () => {
    const target = V.ZERO;
    expect(ccdStep(START, target, 0).turned).toBe(false);
    const s = solve(target, 90);
    expect(s.atBase).toBe(true);
    expect(s.poses.every((p) => V.isFiniteVec3(p.end))).toBe(true);
    expect(status(s, target)).toMatch(/at the base/u);
  });

  it("a target exactly behind a joint (antiparallel) is still a half-turn, not NaN", () => {
    // Straight arm up, target straight down: the vectors to end and target are opposite.
    const straight = START.map(() => ({ w: 1, x: 0, y: 0, z: 0 }));
    const { locals, turned } = ccdStep(straight, V.vec3(0, -1, 0), 0);
    expect(turned).toBe(true);
    expect(locals.every(isFiniteQuat)).toBe(true);
    expect(rotate(locals[0] ?? straight[0]!, ARM_OFFSETS[0] ?? V.ZERO).y).toBeCloseTo(-1.2, 12);
  });
});

import { describe, expect, it } from "vitest";
import * as V from "../../../src/math/vec3";
import { ARM_OFFSETS } from "../../../src/scene/arm-layout";
import { solve } from "../../../src/widgets/ik-ccd/ccd";
import { MAX_STEPS, STALLED, iterationPosition, iterationsNeeded } from "../../../src/widgets/ik-ccd/stops";

/** The rule, by solve() from the start for every count: reached, or a pass that gained less than STALLED. */
function finishedBySolve(target: V.Vec3, n: number): boolean {
  const now = solve(target, n);
  if (now.reached || n >= MAX_STEPS) return true;
  const pass = ARM_OFFSETS.length;
  return n >= pass && solve(target, n - pass).distance - now.distance < STALLED;
}

describe("ik-ccd's clicker steps", () => {
  const targets = [
    V.vec3(1.2, 1.6, 0.8),
    V.vec3(0.5, 1, 0.2),
    V.vec3(-1, 0.3, 1.1),
    V.vec3(4, 4, 4),
    V.vec3(0, 0, 0),
  ];

  it("end at the first count CCD has nothing more to show, as solve() from the start finds it", () => {
    for (const t of targets) {
      const n = iterationsNeeded(t);
      expect(finishedBySolve(t, n)).toBe(true);
      for (let k = 0; k < n; k++) expect(finishedBySolve(t, k)).toBe(false);
    }
  });

  it("are none for a target the arm already touches", () => {
    const end = solve(V.vec3(1, 1, 1), 0).end;
    expect(iterationsNeeded(end)).toBe(0);
    expect(iterationPosition(0, 0)).toBeUndefined();
  });

  it("count iterations past the end as at the end", () => {
    expect(iterationPosition(24, 0)).toEqual({ at: 0, of: 24 });
    expect(iterationPosition(24, 10)).toEqual({ at: 10, of: 24 });
    expect(iterationPosition(24, 40)).toEqual({ at: 24, of: 24 });
  });
});

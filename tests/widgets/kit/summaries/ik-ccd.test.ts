import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY } from "../../../../src/math/quat";
import type { Vec3 } from "../../../../src/math/vec3";
import { vec3 } from "../../../../src/math/vec3";
import { START_VIEW } from "../../../../src/scene/arm-layout";
import { REACH, solve } from "../../../../src/widgets/ik-ccd/ccd";
import { iterationsNeeded } from "../../../../src/widgets/ik-ccd/stops";
import { summarizeIkCcd } from "../../../../src/widgets/kit/summaries/ik-ccd";

/** The facts as the widget gathers them. */
function said(target: Vec3, steps: number, view: Quat = IDENTITY): string[] {
  const s = solve(target, steps);
  return summarizeIkCcd({
    target,
    view,
    steps,
    needed: iterationsNeeded(target),
    distance: s.distance,
    reached: s.reached,
    outOfReach: s.outOfReach,
    atBase: s.atBase,
    nextJoint: s.nextJoint,
    reach: REACH,
  });
}

const LESSON = vec3(1.2, 1.6, 0.8);

describe("summarizeIkCcd", () => {
  it("says where the lesson's target is and that CCD has not started", () => {
    const first = said(LESSON, 0, START_VIEW);
    expect(first).toEqual([
      "From the base, the red target is up and to the right, 2.15 away.",
      "No iteration yet: the tip is 3.19 from the target. Step or Play runs CCD, one joint at a time.",
    ]);
    // Seen square-on, the target's 0.8 toward the viewer shows.
    expect(said(LESSON, 0)[0]).toBe(
      "From the base, the red target is up, to the right and slightly toward you, 2.15 away.",
    );
    expect(said(vec3(0, 2, 0), 0)[0]).toBe("From the base, the red target is straight up, 2 away.");
  });

  it("says the joint the next iteration turns, last joint first", () => {
    expect(said(LESSON, 1)[1]).toBe(
      "After 1 iteration the tip is 1.62 from the target; the next one turns joint 2.",
    );
    expect(said(LESSON, 2)[1]).toBe(
      "After 2 iterations the tip is 1.13 from the target; the next one turns joint 1.",
    );
  });

  it("says the target is reached once CCD gets there", () => {
    const n = iterationsNeeded(LESSON);
    expect(said(LESSON, n)[1]).toBe(`Reached after ${n} iterations: the tip is on the target.`);
  });

  it("says a target beyond the arm's reach is out of reach, and when CCD stops gaining", () => {
    const far = vec3(0, 4, 0);
    const n = iterationsNeeded(far);
    expect(said(far, n)).toEqual([
      "From the base, the red target is straight up, 4 away.",
      "The target is out of reach: the arm is only 3 long, so CCD stretches it straight toward the target.",
      `After ${n} iterations CCD has stopped gaining: the tip stays 1 from the target.`,
    ]);
  });

  it("says a target at the base has no direction from joint 1", () => {
    expect(said(vec3(0, 0, 0), 0)).toEqual([
      "The target is at the base.",
      "From joint 1 it has no direction, so CCD leaves that joint and the others fold the arm back toward the base.",
      "0 iterations run; the tip is 2.65 from the target.",
    ]);
  });
});

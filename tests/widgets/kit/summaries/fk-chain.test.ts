import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, fromAxisAngle } from "../../../../src/math/quat";
import { Y_AXIS } from "../../../../src/math/vec3";
import { START_VIEW } from "../../../../src/scene/arm-layout";
import { fkState } from "../../../../src/widgets/fk-chain/joints";
import { summarizeFkChain } from "../../../../src/widgets/kit/summaries/fk-chain";

const said = (angles: number[], view: Quat = IDENTITY): string[] => {
  const s = fkState(angles);
  return summarizeFkChain({ angles, position: s.position, orientation: s.orientation, reach: 3, view });
};

describe("summarizeFkChain", () => {
  it("says the lesson's arm as the starting view shows it", () => {
    expect(said([30, 40, -60], START_VIEW)).toEqual([
      "Joint 1 turns the arm by 30° about the vertical; joint 2 bends it by 40° and joint 3 by −60°.",
      "From the base, the tip is up and slightly toward you, 2.7 away.",
      "The last link points up and slightly to the left.",
    ]);
  });

  it("says an arm with every joint at 0 stands straight up at its full reach", () => {
    expect(said([0, 0, 0], START_VIEW)).toEqual([
      "Every joint is at 0°: the arm stands straight up.",
      "From the base, the tip is straight up, 3 away, the arm's full reach.",
      "The last link points straight up.",
    ]);
  });

  it("says two quarter bends fold the last link straight down", () => {
    expect(said([0, 90, 90]).slice(1)).toEqual([
      "From the base, the tip is straight toward you, 1.1 away.",
      "The last link points straight down.",
    ]);
  });

  it("says directions as the turned view shows them", () => {
    // Seen from the right (the world turned a quarter about the vertical), toward you is to the left.
    const fromRight = fromAxisAngle(Y_AXIS, -Math.PI / 2);
    expect(said([0, 90, 90], fromRight)[1]).toBe("From the base, the tip is straight to the left, 1.1 away.");
  });
});

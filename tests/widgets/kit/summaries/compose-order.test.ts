import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, quat } from "../../../../src/math/quat";
import type { Frame } from "../../../../src/widgets/compose-order/compose";
import { composeState } from "../../../../src/widgets/compose-order/readout";
import {
  COMPOSE_ORDER_KEYS,
  summarizeComposeOrder,
} from "../../../../src/widgets/kit/summaries/compose-order";

const H = Math.SQRT1_2;
/** The lesson's pair: q1 a quarter turn about z, q2 a quarter turn about y. */
const Q1 = quat(H, 0, 0, H);
const Q2 = quat(H, 0, H, 0);

function said(s: number, frame: Frame = "world", q1: Quat = Q1, q2: Quat = Q2): string[] {
  const st = composeState(q1, q2, frame, s);
  return summarizeComposeOrder({
    frame: st.frame,
    s: st.s,
    leftNow: st.left.now,
    rightNow: st.right.now,
    left: st.left.result.q,
    right: st.right.result.q,
    view: IDENTITY,
  });
}

describe("summarizeComposeOrder", () => {
  it("at s = 0 nothing has turned: both planes at the start, the orders 120° apart at the end", () => {
    expect(said(0)).toEqual([
      "Read as turns about the world axes: nothing has turned yet.",
      "Both planes: nose straight toward you, top straight up.",
      "The two orders end 120° apart.",
    ]);
  });

  it("at s = 2 both turns are done, and the two planes differ", () => {
    expect(said(2)).toEqual([
      "Read as turns about the world axes: both turns are done.",
      "Left (q₂ q₁): nose straight to the right, top straight toward you.",
      "Right (q₁ q₂): nose straight up, top straight to the left.",
      "The two orders end 120° apart.",
    ]);
  });

  it("just past s = 1 the second turn has just begun", () => {
    expect(said(1.01)[0]).toBe(
      "Read as turns about the world axes: the first turn is done and the second has just begun.",
    );
    expect(said(1)[0]).toBe("Read as turns about the world axes: the first turn is done.");
    expect(said(0.42)[0]).toBe("Read as turns about the world axes: the first turn is about 40% done.");
    expect(said(1.996)[0]).toBe(
      "Read as turns about the world axes: the first turn is done and the second is nearly done.",
    );
  });

  it("about the plane's own axes, the first turn at s = 1 is the other factor", () => {
    const world = said(1, "world");
    const body = said(1, "body");
    expect(body[0]).toBe("Read as turns about the plane's own axes: the first turn is done.");
    expect(body[1]).not.toBe(world[1]);
  });

  it("two turns about one axis commute", () => {
    expect(said(2, "world", Q1, quat(0.5, 0, 0, Math.sqrt(3) / 2)).at(-1)).toBe(
      "The two orders end the same: these q₁ and q₂ commute.",
    );
  });

  it("lists its keys with N", () => {
    expect(COMPOSE_ORDER_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Shift+arrow keys", "N"]);
  });
});

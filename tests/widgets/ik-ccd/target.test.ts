import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { fromAxisAngle, rotate } from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { LIFT, START_VIEW } from "../../../src/scene/arm-layout";
import { KEY_MOVE, fromCamera, keyMoved, round2, toCamera } from "../../../src/widgets/ik-ccd/target";
import { CHAIN, expectClose, unitQuat } from "../../math/support";

const coordinate = fc.double({ min: -4, max: 4, noNaN: true });

describe("where <ik-ccd>'s target is on the screen", () => {
  it("the camera sees a world point turned by the view and lowered by LIFT, and fromCamera undoes it", () => {
    expectClose(toCamera(START_VIEW, V.ZERO), V.vec3(0, -LIFT, 0), CHAIN);
    fc.assert(
      fc.property(unitQuat, coordinate, coordinate, coordinate, (view, x, y, z) => {
        const p = V.vec3(x, y, z);
        expectClose(toCamera(view, p), V.add(rotate(view, p), V.vec3(0, -LIFT, 0)), CHAIN);
        expectClose(fromCamera(view, toCamera(view, p)), p, CHAIN);
        return true;
      }),
    );
  });

  it("an arrow key moves the target a tenth of a unit on the screen, its depth kept", () => {
    // A view that maps the screen onto world axes: the move survives the rounding to two decimals.
    const view = fromAxisAngle(V.Y_AXIS, Math.PI / 2);
    const target = V.vec3(1, 1.5, 0.5);
    const before = toCamera(view, target);
    const right = toCamera(view, keyMoved(view, target, "ArrowRight"));
    expect(right.x - before.x).toBeCloseTo(KEY_MOVE, 12);
    expect(right.y).toBeCloseTo(before.y, 12);
    expect(right.z).toBeCloseTo(before.z, 12);
    const down = toCamera(view, keyMoved(view, target, "ArrowDown"));
    expect(down.y - before.y).toBeCloseTo(-KEY_MOVE, 12);
    expect(down.x).toBeCloseTo(before.x, 12);
  });

  it("a moved target is kept to two decimals, never −0", () => {
    expect(round2(V.vec3(1.23456, -0.004, 2.006))).toEqual(V.vec3(1.23, 0, 2.01));
    expect(Object.is(round2(V.vec3(-0.001, 0, 0)).x, 0)).toBe(true);
  });
});

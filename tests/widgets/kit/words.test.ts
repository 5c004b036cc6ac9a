import { describe, expect, it } from "vitest";
import { aheadWords, directionWords, turnWords, viewpointWords } from "../../../src/widgets/kit/words";
import { IDENTITY, fromAxisAngle } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";

const DEG = Math.PI / 180;

describe("kit/words: directions, viewpoints and turns in plain words", () => {
  it("names a direction by its large components, the largest first", () => {
    expect(directionWords(vec3(0, 1, 0))).toBe("straight up");
    expect(directionWords(vec3(0, 0, -3))).toBe("straight away from you");
    expect(directionWords(vec3(-1, 1, 0))).toBe("to the left and up");
    expect(directionWords(vec3(0, -0.454, 0.891))).toBe("toward you and slightly down");
    expect(directionWords(vec3(0.6, 0.6, 0.53))).toBe("to the right, up and toward you");
  });

  it("says the screen's direction when the view is turned", () => {
    // A quarter turn of the view about y brings the world's +x toward the viewer's −z.
    const view = fromAxisAngle(vec3(0, 1, 0), 90 * DEG);
    expect(directionWords(vec3(1, 0, 0), view)).toBe("straight away from you");
  });

  it("says a zero or broken vector points nowhere", () => {
    expect(directionWords(vec3(0, 0, 0))).toMatch(/^nowhere/u);
    expect(directionWords(vec3(Number.NaN, 0, 0))).toMatch(/^nowhere/u);
  });

  it("says where the viewer stands", () => {
    expect(viewpointWords(IDENTITY)).toBe("Seen from the front.");
    // The world turned down by 90° about x: the camera now looks down from above.
    expect(viewpointWords(fromAxisAngle(vec3(1, 0, 0), 90 * DEG))).toBe("Seen from above.");
    expect(viewpointWords(fromAxisAngle(vec3(1, 0, 0), 25 * DEG))).toBe(
      "Seen from the front, slightly from above.",
    );
    // Turned about the vertical: the camera's side, and its corner.
    expect(viewpointWords(fromAxisAngle(vec3(0, 1, 0), 45 * DEG))).toBe("Seen from the front left.");
    expect(viewpointWords(fromAxisAngle(vec3(0, 1, 0), 180 * DEG))).toBe("Seen from the back.");
    expect(viewpointWords(fromAxisAngle(vec3(1, 0, 0), 50 * DEG))).toBe("Seen from the front, from above.");
  });

  it("names the turns a person names", () => {
    expect(turnWords(90)).toBe("90° (a quarter turn)");
    expect(turnWords(-180)).toBe("180° (a half turn)");
    expect(turnWords(37.4)).toBe("37°");
    expect(turnWords(0.2)).toBe("no turn at all");
    expect(aheadWords(3.2, "slerp")).toBe("3° ahead of slerp");
    expect(aheadWords(-2.6, "slerp")).toBe("3° behind slerp");
    expect(aheadWords(0.3, "slerp")).toBe("level with slerp");
  });
});

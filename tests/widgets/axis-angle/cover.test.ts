import { describe, expect, it } from "vitest";
import { fromAxisAngle } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import { COVER_MAX, coverPlot, coverSentence, coverStep } from "../../../src/widgets/axis-angle/cover";

const DEG = Math.PI / 180;

describe("the double-cover demo of <axis-angle sweep>", () => {
  it("plots w of fromAxisAngle: the marker is at w = −1 at 360° and back at 1 at 720°", () => {
    const plot = coverPlot(0);
    for (const deg of [0, 90, 180, 270, 360, 450, 540, 630, 720]) {
      const w = fromAxisAngle(vec3(0, 0, 1), deg * DEG).w;
      const m = coverPlot(deg).marker;
      expect(m?.y).toBeCloseTo(plot.y(w), 9);
      expect(m?.x).toBeCloseTo(plot.x(deg), 9);
    }
    expect(coverPlot(360).marker?.y).toBeCloseTo(plot.y(-1), 9);
    expect(coverPlot(720).marker?.y).toBeCloseTo(plot.y(1), 9);
    // Outside the plotted turn there is no marker to misplace.
    expect(coverPlot(-90).marker).toBeUndefined();
    expect(coverPlot(COVER_MAX + 1).marker).toBeUndefined();
  });

  it("steps by quarter turns within 0…720°, from any angle, and stops at the ends", () => {
    expect(coverStep(0, 1)).toBe(90);
    expect(coverStep(45, 1)).toBe(90);
    expect(coverStep(90, 1)).toBe(180);
    expect(coverStep(90, -1)).toBe(0);
    expect(coverStep(100, -1)).toBe(90);
    expect(coverStep(720, 1)).toBeUndefined();
    expect(coverStep(0, -1)).toBeUndefined();
    const stops: number[] = [];
    for (let a: number | undefined = 0; a !== undefined; a = coverStep(a, 1)) stops.push(a);
    expect(stops).toEqual([0, 90, 180, 270, 360, 450, 540, 630, 720]);
  });

  it("says at 360° that the plane is back but q is −1, and at 720° that q is 1 again", () => {
    expect(coverSentence(360)).toMatch(/back at its start, but q = −1/u);
    expect(coverSentence(720)).toMatch(/q is back at 1/u);
    expect(coverSentence(180)).toMatch(/w = 0/u);
    expect(coverSentence(400)).toMatch(/Second turn/u);
  });
});

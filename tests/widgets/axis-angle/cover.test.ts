import { describe, expect, it } from "vitest";
import { fromAxisAngle } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import {
  COVER_MAX,
  COVER_STOPS,
  coverPlot,
  coverSentence,
  coverStep,
  coverStepPosition,
} from "../../../src/widgets/axis-angle/cover";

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
    // 100° has passed the 90° stop, one step taken: one step back is 0°, as the counter says.
    expect(coverStep(100, -1)).toBe(0);
    expect(coverStep(45, -1)).toBeUndefined();
    // −90° is the q of 630°: a quarter turn on is 720°.
    expect(coverStep(-90, 1)).toBe(720);
    expect(coverStep(720, 1)).toBeUndefined();
    expect(coverStep(0, -1)).toBeUndefined();
    const stops: number[] = [];
    for (let a: number | undefined = 0; a !== undefined; a = coverStep(a, 1)) stops.push(a);
    expect(stops).toEqual([0, 90, 180, 270, 360, 450, 540, 630, 720]);
  });

  it("counts 8 steps, θ's position the quarter turns it has reached", () => {
    expect(COVER_STOPS).toHaveLength(9);
    expect(coverStepPosition(0)).toEqual({ at: 0, of: 8 });
    expect(coverStepPosition(100)).toEqual({ at: 1, of: 8 });
    expect(coverStepPosition(359.9999999999)).toEqual({ at: 4, of: 8 });
    expect(coverStepPosition(720)).toEqual({ at: 8, of: 8 });
    expect(coverStepPosition(-90)).toEqual({ at: 7, of: 8 });
    for (const a of [-720, -500, -90, 0, 45, 90, 100, 400, 719, 720])
      for (const d of [1, -1] as const) {
        const p = coverStepPosition(a);
        const next = coverStep(a, d);
        const can = p !== undefined && (d > 0 ? p.at < p.of : p.at > 0);
        expect(next !== undefined).toBe(can);
        if (next !== undefined && p) expect(coverStepPosition(next)).toEqual({ at: p.at + d, of: p.of });
      }
  });

  it("says at 360° that the plane is back but q is −1, and at 720° that q is 1 again", () => {
    expect(coverSentence(360)).toMatch(/back at its start, but q = −1/u);
    expect(coverSentence(720)).toMatch(/q is back at 1/u);
    expect(coverSentence(180)).toMatch(/w = 0/u);
    expect(coverSentence(400)).toMatch(/Second turn/u);
  });
});

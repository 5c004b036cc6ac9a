import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { toMat3 } from "../../../src/math/mat3";
import { fromAxisAngle } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import { PRERENDER } from "../../../src/widgets/prerender";
import {
  describeState,
  readoutLines,
  readoutTex,
  roundAxis,
  stateOf,
} from "../../../src/widgets/axis-angle/readout";
import { showNumber } from "../../../src/widgets/kit/format";

const DEG = Math.PI / 180;

describe("the axis-angle readout", () => {
  it("shows the slides' example: 90° about z is q = (0.7071, 0, 0, 0.7071)", () => {
    const lines = readoutLines(stateOf(vec3(0, 0, 1), 90));
    expect(lines.find((l) => l.name === "q")?.text).toBe("q = (0.7071, 0.0000, 0.0000, 0.7071)");
    expect(lines.find((l) => l.name === "matrix")?.text).toBe(
      "matrix rows: (0.0000, \u22121.0000, 0.0000), (1.0000, 0.0000, 0.0000), (0.0000, 0.0000, 1.0000)",
    );
  });

  it("is fromAxisAngle and toMat3 of the normalized axis, in radians", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.integer({ min: -720, max: 720 }),
        (x, y, z, angle) => {
          const s = stateOf(vec3(x, y, z), angle);
          expect(s.q).toEqual(fromAxisAngle(vec3(x, y, z), angle * DEG));
          expect(s.m).toEqual(toMat3(s.q));
        },
      ),
    );
  });

  it("gives the same rotation as yaw, pitch, roll: 90° about z is a roll of 90°", () => {
    const line = (axis: [number, number, number], angle: number): string | undefined =>
      readoutLines(stateOf(vec3(...axis), angle)).find((l) => l.name === "euler")?.text;
    expect(line([0, 0, 1], 90)).toBe("yaw 0°, pitch 0°, roll 90°");
    expect(line([0, 1, 0], -30)).toBe("yaw \u221230°, pitch 0°, roll 0°");
    // 90° about x is the lock: the reading says so, and puts the free angle in yaw.
    expect(line([1, 0, 0], 90)).toBe(
      "yaw 0°, pitch 90°, roll 0° (gimbal lock: only yaw minus or plus roll is defined; roll shown as 0)",
    );
    expect(readoutTex(stateOf(vec3(0, 0, 1), 90))).toContain(
      "(\\psi, \\vartheta, \\varphi) &= (0^\\circ, 0^\\circ, 90^\\circ)",
    );
  });

  it("writes a negative number with a true minus, and never −0.0000", () => {
    expect(showNumber(-0.5)).toBe("\u22120.5000");
    expect(showNumber(-1e-9)).toBe("0.0000");
  });

  it("says 360° about z is q = (−1, 0, 0, 0): the plane is back, q is not", () => {
    expect(describeState(stateOf(vec3(0, 0, 1), 360))).toContain(
      "q = (\u22121.0000, 0.0000, 0.0000, 0.0000)",
    );
  });

  it("typesets without trailing zeros, and the build's prerender is the widget's TeX", () => {
    const tex = readoutTex(stateOf(vec3(0, 0, 1), 90));
    expect(tex).toContain("(0.7071, 0, 0, 0.7071)");
    expect(
      PRERENDER["axis-angle"]?.(
        new Map([
          ["axis", "0,0,1"],
          ["angle", "90"],
        ]),
      ),
    ).toBe(tex);
  });

  it("rounds an axis for the URL to four decimals, keeping it non-zero", () => {
    expect(roundAxis(vec3(0.123456, -0.987661, 0))).toEqual(vec3(0.1235, -0.9877, 0));
  });
});

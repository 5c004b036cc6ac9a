import { describe, expect, it } from "vitest";
import {
  DEG_PER_RAD,
  RAD_PER_DEG,
  showAngle,
  showDegrees,
  showNumber,
  showQuat,
  showQuatSum,
  showRounded,
  showSurd,
  showVec,
  spacedList,
  texNumber,
} from "../../../src/widgets/kit/format";

describe("format", () => {
  it("names its two degree constants for the way they convert", () => {
    expect(90 * RAD_PER_DEG).toBeCloseTo(Math.PI / 2, 15);
    expect(Math.PI * DEG_PER_RAD).toBeCloseTo(180, 12);
    expect(RAD_PER_DEG * DEG_PER_RAD).toBeCloseTo(1, 15);
  });

  it("writes four decimals with a true minus, and never a negative zero", () => {
    expect(showNumber(Math.SQRT1_2)).toBe("0.7071");
    expect(showNumber(-0.5)).toBe("\u22120.5000");
    expect(showNumber(-0.00001)).toBe("0.0000");
    expect(showNumber(-0)).toBe("0.0000");
    expect(showNumber(1.23456, 2)).toBe("1.23");
  });

  it("drops trailing zeros where a line must fit a phone, with an ASCII minus in TeX", () => {
    expect(showRounded(-0.5)).toEqual({ text: "\u22120.5", tex: "-0.5" });
    expect(showRounded(2)).toEqual({ text: "2", tex: "2" });
    expect(showRounded(-0.00001)).toEqual({ text: "0", tex: "0" });
    expect(texNumber(0.70710678)).toBe("0.7071");
  });

  it("writes vectors and quaternions w first, as the slides do", () => {
    expect(showVec({ x: 1, y: -2, z: 0 })).toBe("(1.0000, \u22122.0000, 0.0000)");
    expect(showQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 })).toBe(
      "(0.7071, 0.0000, 0.0000, 0.7071)",
    );
  });

  it("writes slider angles whole or to a tenth, computed ones to four decimals", () => {
    expect(showAngle(90)).toBe("90°");
    expect(showAngle(-12.25)).toBe("\u221212.3°");
    expect(showDegrees(Math.acos(-1 / 3) * DEG_PER_RAD)).toBe("109.4712°");
  });

  it("writes √2/2 and √3/2 as the slides do, and a quaternion as a sum", () => {
    expect(showSurd(Math.SQRT1_2)).toEqual({ text: "√2/2", tex: "\\tfrac{\\sqrt{2}}{2}" });
    expect(showSurd(-Math.sqrt(3) / 2).text).toBe("−√3/2");
    expect(showSurd(1e-14).text).toBe("0");
    expect(showQuatSum({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }).text).toBe("√2/2 + (√2/2)k");
    expect(showQuatSum({ w: 0, x: -1, y: 0, z: 0 }).text).toBe("−i");
    expect(showQuatSum({ w: 0, x: 0, y: 0, z: 0 })).toEqual({ text: "0", tex: "0" });
  });

  it("spaces a typed list once, and leaves a list with decimal commas as typed", () => {
    expect(spacedList("1,0,0")).toBe("1, 0, 0");
    // Typed back with its spaces, it must not gain a second one (the scene-widget suite found that).
    expect(spacedList("1, 0, 0")).toBe("1, 0, 0");
    expect(spacedList("0,5; 1; 0")).toBe("0,5; 1; 0");
  });
});

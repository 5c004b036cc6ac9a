import { describe, expect, it } from "vitest";
import { fkState } from "../../../src/widgets/fk-chain/joints";
import { describeFk, readoutLines } from "../../../src/widgets/fk-chain/readout";

describe("what <fk-chain> says", () => {
  it("the readout shows the end effector's position and orientation to four decimals", () => {
    const lines = readoutLines(fkState([0, 90, 0]));
    expect(lines.find((l) => l.name === "position")?.text).toBe(
      "End effector position = (0.0000, 1.2000, 1.8000)",
    );
    expect(lines.find((l) => l.name === "orientation")?.text).toBe(
      "End effector orientation q1 q2 q3 = (0.7071, 0.7071, 0.0000, 0.0000)",
    );
  });

  it("names each joint's angle, axis and quaternion, with a true minus sign", () => {
    const lines = readoutLines(fkState([-90, 0, 0]));
    expect(lines.find((l) => l.name === "q1")?.text).toBe(
      "Joint 1, \u221290° about its Y axis: q1 = (0.7071, 0.0000, \u22120.7071, 0.0000)",
    );
    expect(describeFk(fkState([0, 0, 0]))).toBe(
      "Joints 0°, 0°, 0°. The end effector is at (0.0000, 3.0000, 0.0000), turned by (1.0000, 0.0000, 0.0000, 0.0000).",
    );
  });
});

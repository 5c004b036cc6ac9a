import { describe, expect, it } from "vitest";
import { quat } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import { PRERENDER } from "../../../src/widgets/prerender";
import {
  axisExact,
  composeState,
  describeState,
  exactUnit,
  partialTex,
  readQuatInput,
  readoutLines,
  readoutTex,
  stateFromTexts,
} from "../../../src/widgets/compose-order/readout";
import { showNumber } from "../../../src/widgets/kit/format";

const H = Math.SQRT1_2;
const Q1_TEXT = "(√2/2, 0, 0, √2/2)";
const Q2_TEXT = "(√2/2, 0, √2/2, 0)";

function line(st: ReturnType<typeof composeState>, name: string): string {
  return readoutLines(st).find((l) => l.name === name)?.text ?? "";
}

describe("the compose-order readout", () => {
  it("reads Exercise 1's products as rotations: q2 q1 is 120° about (1, 1, 1)/√3, q1 q2 is 120° about (−1, 1, 1)/√3", () => {
    const st = stateFromTexts(Q1_TEXT, Q2_TEXT, "world", 2);
    expect(line(st, "left")).toBe(
      "Left, q₂ q₁ = (0.5000, 0.5000, 0.5000, 0.5000): 120° about (0.5774, 0.5774, 0.5774) = (1, 1, 1)/√3",
    );
    expect(line(st, "right")).toBe(
      "Right, q₁ q₂ = (0.5000, \u22120.5000, 0.5000, 0.5000): 120° about (\u22120.5774, 0.5774, 0.5774) = (\u22121, 1, 1)/√3",
    );
    expect(line(st, "q1")).toBe(
      "q₁ = (0.7071, 0.0000, 0.0000, 0.7071): 90° about (0.0000, 0.0000, 1.0000) = (0, 0, 1)",
    );
  });

  it("typesets the factors and products exactly when typed exactly: ½ and 1/√3, not 0.5 and 0.5774", () => {
    const tex = readoutTex(stateFromTexts(Q1_TEXT, Q2_TEXT, "world", 2));
    expect(tex).toContain(
      "q_2 q_1 &= (\\tfrac{1}{2}, \\tfrac{1}{2}, \\tfrac{1}{2}, \\tfrac{1}{2}) = 120^\\circ \\text{ about } \\tfrac{1}{\\sqrt{3}}(1, 1, 1)",
    );
    expect(tex).toContain("q_1 q_2 &= (\\tfrac{1}{2}, -\\tfrac{1}{2}, \\tfrac{1}{2}, \\tfrac{1}{2})");
    expect(tex).toContain(
      "q_1 &= (\\tfrac{\\sqrt{2}}{2}, 0, 0, \\tfrac{\\sqrt{2}}{2}) = 90^\\circ \\text{ about } (0, 0, 1)",
    );
    // Decimals are rounded values: shown as decimals, trailing zeros dropped.
    const decimal = readoutTex(stateFromTexts("0.7071, 0, 0, 0.7071", Q2_TEXT, "world", 2));
    expect(decimal).toContain("q_1 &= (0.7071, 0, 0, 0.7071)");
  });

  it("writes the partial product as powers q^t, in the order each reading applies them", () => {
    const at = (frame: "world" | "body", s: number) =>
      composeState(quat(H, 0, 0, H), quat(H, 0, H, 0), frame, s);
    expect(partialTex(at("world", 0).left)).toBe("1");
    expect(partialTex(at("world", 0.5).left)).toBe("q_1^{0.5}");
    expect(partialTex(at("world", 1).left)).toBe("q_1");
    expect(partialTex(at("world", 1.25).left)).toBe("q_2^{0.25}\\,q_1");
    expect(partialTex(at("world", 2).left)).toBe("q_2\\,q_1");
    expect(partialTex(at("world", 1.25).right)).toBe("q_1^{0.25}\\,q_2");
    expect(partialTex(at("body", 0.5).left)).toBe("q_2^{0.5}");
    expect(partialTex(at("body", 1.75).left)).toBe("q_2\\,q_1^{0.75}");
  });

  it("says what turns now, about the world's axis or the plane's own", () => {
    const world = composeState(quat(H, 0, 0, H), quat(H, 0, H, 0), "world", 1.5);
    expect(line(world, "left-step")).toBe("Left, turning: q₂ about the world y axis, 45° of 90°");
    expect(line(world, "right-step")).toBe("Right, turning: q₁ about the world z axis, 45° of 90°");
    const body = composeState(quat(H, 0, 0, H), quat(H, 0, H, 0), "body", 1.5);
    // q2 first (90° about y) carries the plane's z axis onto the world's x axis.
    expect(line(body, "left-step")).toBe(
      "Left, turning: q₁ about the plane's own z axis, in the world now (1.0000, 0.0000, 0.0000), 45° of 90°",
    );
    expect(line(body, "frame")).toContain("on the left q₂ first, then q₁ about the plane's own axes");
    expect(line(world, "frame")).toContain("on the left q₁ first, then q₂, both about the world axes");
    expect(describeState(world)).toContain("s = 1.50, the first turn done, the second 50% done");
  });

  it("accepts a non-unit quaternion, normalized, and says so; refuses zero and typos in words", () => {
    const scaled = readQuatInput("q₁", "1, 0, 0, 1");
    expect(scaled.ok).toBe(true);
    expect(scaled.ok && scaled.note).toBe(
      "|q₁| = 1.4142, not 1: using q₁/|q₁| = (0.7071, 0.0000, 0.0000, 0.7071), the same rotation (q p q⁻¹ cancels the scale).",
    );
    const typed = readQuatInput("q₁", "0.7071, 0, 0, 0.7071");
    expect(typed.ok && typed.note).toBe("");
    const zero = readQuatInput("q₂", "0, 0, 0, 0");
    expect(zero.ok).toBe(false);
    expect(!zero.ok && zero.message).toMatch(/q₂ = 0 is no rotation/u);
    const typo = readQuatInput("q₂", "1, 2, x");
    expect(typo.ok).toBe(false);
    expect(!typo.ok && typo.message).toMatch(/^q₂ is not a quaternion: /u);
  });

  it("keeps an exact form only for exact unit input", () => {
    expect(exactUnit(Q1_TEXT)).toBeDefined();
    expect(exactUnit("1/2, 1/2, 1/2, 1/2")).toBeDefined();
    expect(exactUnit("1, 0, 0, 1")).toBeUndefined();
    expect(exactUnit("0.5, 0.5, 0.5, 0.5")).toBeUndefined();
    expect(exactUnit("1, 2, x")).toBeUndefined();
  });

  it("writes an axis as a small integer direction over its length when it is one", () => {
    expect(axisExact(vec3(0, 0, 1))?.text).toBe("(0, 0, 1)");
    expect(axisExact(vec3(-H, H, 0))?.text).toBe("(\u22121, 1, 0)/√2");
    expect(axisExact(vec3(-H, H, 0))?.tex).toBe("\\tfrac{1}{\\sqrt{2}}(-1, 1, 0)");
    expect(axisExact(vec3(1 / 3, 2 / 3, 2 / 3))?.tex).toBe("\\tfrac{1}{3}(1, 2, 2)");
    expect(axisExact(vec3(0.6, 0.8, 0))?.text).toBe("(3, 4, 0)/5");
    expect(axisExact(vec3(0.1, 0.2, Math.sqrt(0.95)))).toBeUndefined();
  });

  it("writes a negative number with a true minus, and never −0.0000", () => {
    expect(showNumber(-0.5)).toBe("\u22120.5000");
    expect(showNumber(-1e-9)).toBe("0.0000");
  });

  it("is what the build prerenders for the lesson's attributes", () => {
    const attrs = new Map([
      ["q1", Q1_TEXT],
      ["q2", Q2_TEXT],
      ["s", "0"],
    ]);
    expect(PRERENDER["compose-order"]?.(attrs)).toBe(
      readoutTex(stateFromTexts(Q1_TEXT, Q2_TEXT, "world", 0)),
    );
    expect(PRERENDER["compose-order"]?.(new Map())).toBe(
      readoutTex(stateFromTexts(Q1_TEXT, Q2_TEXT, "world", 2)),
    );
  });
});

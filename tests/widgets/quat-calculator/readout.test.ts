import { describe, expect, test } from "vitest";
import { parseQuat } from "../../../src/math/parse";
import { exactOperands, readout, results } from "../../../src/widgets/quat-calculator/readout";

function shown(p: string, q: string): Record<string, string> {
  const r = results(parseQuat(p), parseQuat(q), exactOperands(p, q));
  return Object.fromEntries(r.map((x) => [x.key, x.value.text]));
}

describe("the calculator's results, exact where the input was", () => {
  test("Exercise 1: pq = 1/2 − (1/2)i + (1/2)j + (1/2)k and qp = 1/2 + (1/2)i + (1/2)j + (1/2)k, not 0.5000000000000001", () => {
    const r = shown("(√2/2, 0, 0, √2/2)", "(√2/2, 0, √2/2, 0)");
    expect(r.pq).toBe("1/2 \u2212 (1/2)i + (1/2)j + (1/2)k");
    expect(r.qp).toBe("1/2 + (1/2)i + (1/2)j + (1/2)k");
    expect(r.sum).toBe("√2 + (√2/2)j + (√2/2)k");
    expect(r.conj).toBe("√2/2 \u2212 (√2/2)k");
    expect(r.norm).toBe("1");
    expect(r.inverse).toBe("√2/2 \u2212 (√2/2)k");
  });

  test("the lesson's worked example q = (1, 2, 0, −2): |q| = 3 and q⁻¹ = (1, −2, 0, 2)/9", () => {
    const r = shown("1,2,0,-2", "1,0,0,0");
    expect(r.norm).toBe("3");
    expect(r.inverse).toBe("1/9 \u2212 (2/9)i + (2/9)k");
  });

  test("the same product typed in every notation the issue lists gives the same exact text", () => {
    const forms = ["(√2/2, 0, 0, √2/2)", "sqrt(2)/2 0 0 sqrt(2)/2", "√2/2 + √2/2 k"];
    const texts = forms.map((p) => shown(p, "1/2, 1/2, 1/2, 1/2").pq);
    expect(new Set(texts).size).toBe(1);
  });

  test("decimal input is taken as rounded and shown in decimals, not as 7071/10000", () => {
    const p = "(0.7071, 0, 0, 0.7071)";
    const q = "1, 0, 0, 0";
    expect(exactOperands(p, q)).toBeUndefined();
    expect(exactOperands("1", ".5")).toBeUndefined();
    const r = shown(p, q);
    // Exactly these were 17071/10000 + (7071/10000)k and 7071√2/10000.
    expect(r.sum).toBe("1.7071 + 0.7071k");
    expect(r.norm).toBe("1");
    expect(Object.values(r).join(" ")).not.toMatch(/\d\/\d|7071√/u);
    expect(shown("0.5 + 0.5i - 0.5j + 0.5k", "1").pq).toBe("0.5 + 0.5i \u2212 0.5j + 0.5k");
  });

  test("integers, fractions and roots stay exact", () => {
    expect(exactOperands("1, 2, 0, -2", "1/2 + √3/2 k")).toBeDefined();
  });

  test("|p| with an irrational |p|² falls back to 4 decimals, the rest stays exact", () => {
    const r = shown("1 + √2, 1, 0, 0", "i");
    expect(r.norm).toBe("2.6131");
    expect(r.pq).toBe("\u22121 + (1 + √2)i");
  });

  test("an operand with π or degrees makes every result fall back to 4 decimals", () => {
    expect(exactOperands("cos(45°) + sin(45°)k", "1")).toBeUndefined();
    const r = shown("cos(30°) + sin(30°)k", "(√2/2, 0, 0, √2/2)");
    expect(r.pq).toBe("0.2588 + 0.9659k");
  });

  test("0 has no inverse, exactly as in doubles", () => {
    expect(shown("0", "1").inverse).toBe("none: 0 has no inverse");
    expect(shown("0, 0, 0, 0", "cos(1)").inverse).toBe("none: 0 has no inverse");
  });

  test("text that does not parse has no exact form, and no exception", () => {
    expect(exactOperands("(1, 2", "1")).toBeUndefined();
  });

  test("the readout's TeX is exact too: \\tfrac{1}{2}, never 0.5", () => {
    const p = "(√2/2, 0, 0, √2/2)";
    const q = "(√2/2, 0, √2/2, 0)";
    const { tex } = readout(parseQuat(p), parseQuat(q), "mul", exactOperands(p, q));
    expect(tex).toBe(
      "pq = \\tfrac{1}{2} - \\tfrac{1}{2} i + \\tfrac{1}{2} j + \\tfrac{1}{2} k,\\quad qp = \\tfrac{1}{2} + \\tfrac{1}{2} i + \\tfrac{1}{2} j + \\tfrac{1}{2} k",
    );
  });
});

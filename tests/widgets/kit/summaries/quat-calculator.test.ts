import { describe, expect, it } from "vitest";
import { parseQuat } from "../../../../src/math/parse";
import type { Op } from "../../../../src/widgets/quat-calculator/readout";
import { exactOperands, results } from "../../../../src/widgets/quat-calculator/readout";
import { summarizeQuatCalculator } from "../../../../src/widgets/kit/summaries/quat-calculator";

/** The facts as the widget gathers them, from p and q as typed. */
function said(pText: string, qText: string, op: Op, stale: { name: string; shown: string }[] = []): string[] {
  const p = parseQuat(pText);
  const q = parseQuat(qText);
  const v = (key: string): string =>
    results(p, q, exactOperands(pText, qText)).find((r) => r.key === key)?.value.text ?? "";
  return summarizeQuatCalculator({
    op,
    p,
    q,
    shown: {
      sum: v("sum"),
      pq: v("pq"),
      qp: v("qp"),
      conj: v("conj"),
      norm: v("norm"),
      inverse: v("inverse"),
    },
    stale,
  });
}

describe("summarizeQuatCalculator", () => {
  it("says ij = k and ji = −k differ: the order matters", () => {
    expect(said("i", "j", "mul")).toEqual([
      "pq = k and qp = −k.",
      "pq and qp differ: the order matters, because the cross product of the vector parts changes sign.",
    ]);
  });

  it("says two quaternions with parallel vector parts commute", () => {
    expect(said("1 + 2i", "3 - i", "mul")[1]).toBe(
      "pq and qp are equal: p and q commute, as their vector parts are parallel (or one is zero).",
    );
  });

  it("says the sum, the conjugate and a unit norm", () => {
    expect(said("1 + i", "j", "add")).toEqual(["p + q = 1 + i + j, added part by part."]);
    expect(said("1 + i", "j", "conj")).toEqual(["The conjugate p* = 1 − i: p with its vector part negated."]);
    expect(said("(√2/2, 0, 0, √2/2)", "1", "norm")).toEqual([
      "The norm |p| = 1: p is a unit quaternion, so it is a rotation.",
    ]);
    expect(said("1 + i", "1", "norm")).toEqual(["The norm |p| = √2."]);
  });

  it("says a unit quaternion's inverse is its conjugate, and that 0 has none", () => {
    expect(said("(√2/2, 0, 0, √2/2)", "1", "inverse")).toEqual([
      "The inverse p⁻¹ = √2/2 − (√2/2)k, which is the conjugate p*, since p is a unit quaternion.",
    ]);
    expect(said("2", "1", "inverse")).toEqual(["The inverse p⁻¹ = 1/2: the conjugate p* divided by |p|²."]);
    expect(said("0", "1", "inverse")).toEqual(["p is 0, which has no inverse."]);
  });

  it("says which values the results are still for while a field cannot be read", () => {
    expect(said("i", "j", "add", [{ name: "q", shown: "j" }])).toEqual([
      "p + q = i + j, added part by part.",
      "The q typed cannot be read: the results are still for q = j.",
    ]);
  });
});

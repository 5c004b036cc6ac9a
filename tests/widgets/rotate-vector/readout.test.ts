import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import {
  conj,
  inverse,
  mul,
  normSq,
  pure,
  quat,
  rotate,
  rotateByConjugate,
  scale as qScale,
  vectorPart,
} from "../../../src/math/quat";
import { length, maxAbsDiff, scale, vec3 } from "../../../src/math/vec3";
import { PRERENDER } from "../../../src/widgets/prerender";
import { FIT, MAX_ZOOM_OUT, extentOf, sceneScale } from "../../../src/widgets/rotate-vector/layout";
import {
  compareText,
  describeState,
  isZeroW,
  nextStep,
  stepShownPosition,
  quatProblem,
  readoutLines,
  readoutTex,
  rotated,
  rotatedByConjugate,
  roundVec,
  showScale,
  stateOf,
  stepNote,
  vectorProblem,
} from "../../../src/widgets/rotate-vector/readout";

const C = Math.SQRT1_2;
const QUARTER_Z = quat(C, 0, 0, C);
/**
 * Two products of doubles of size up to 3 differ from the exact value by a few ulps of
 * |q|²|p| ≤ 4·9·√27: 1e-12 absolute is far above that rounding and far below any real error.
 */
const PRODUCT_TOLERANCE = 1e-12;

const component = fc.double({ min: -3, max: 3, noNaN: true });
const anyQ = fc
  .tuple(component, component, component, component)
  .map(([w, x, y, z]) => quat(w, x, y, z))
  // Near 0 the inverse grows like 1/|q|: the products still agree, but in relative terms.
  .filter((q) => normSq(q) > 1e-2);
const anyP = fc.tuple(component, component, component).map(([x, y, z]) => vec3(x, y, z));

function text(lines: ReturnType<typeof readoutLines>, name: string): string {
  return lines.find((l) => l.name === name)?.text ?? `no line ${name}`;
}

describe("the rotate-vector readout", () => {
  it("works the lesson's example: (1, 0, 0) by the quarter turn about z is (0, 1, 0), via q p = (0, c, c, 0)", () => {
    const s = stateOf(QUARTER_Z, vec3(1, 0, 0));
    expect(Math.abs(s.qp.w)).toBe(0);
    expect(maxAbsDiff(vectorPart(s.qp), vec3(C, C, 0))).toBeLessThan(PRODUCT_TOLERANCE);
    expect(maxAbsDiff(rotated(s), vec3(0, 1, 0))).toBeLessThan(PRODUCT_TOLERANCE);
    const lines = readoutLines(s);
    expect(text(lines, "qp")).toBe("first product q p = (0.0000, 0.7071, 0.7071, 0.0000)");
    expect(text(lines, "result")).toBe("p′ = (0.0000, 1.0000, 0.0000)");
    expect(text(lines, "axis")).toBe("q turns by 90° about (0.0000, 0.0000, 1.0000)");
    expect(text(lines, "w-middle")).toMatch(/^w of q p = 0\.0000: p is perpendicular to the axis/u);
    expect(text(lines, "w-result")).toMatch(/^w of \(q p\) q⁻¹ = 0\.0000/u);
  });

  it("is src/math's products exactly: q (0, p), then times q⁻¹, and times q*", () => {
    fc.assert(
      fc.property(anyQ, anyP, (q, p) => {
        const s = stateOf(q, p);
        expect(s.qp).toEqual(mul(q, pure(p)));
        expect(s.qInverse).toEqual(inverse(q));
        expect(s.result).toEqual(mul(mul(q, pure(p)), inverse(q)));
        expect(s.resultConj).toEqual(mul(mul(q, pure(p)), conj(q)));
        expect(s.normSq).toBe(normSq(q));
      }),
    );
  });

  it("gives rotate(q, p) for every non-zero q, with w of (q p) q⁻¹ zero up to rounding", () => {
    fc.assert(
      fc.property(anyQ, anyP, (q, p) => {
        const s = stateOf(q, p);
        const bound = PRODUCT_TOLERANCE * Math.max(1, 1 / normSq(q));
        expect(maxAbsDiff(rotated(s), rotate(q, p))).toBeLessThan(bound);
        expect(Math.abs(s.result.w)).toBeLessThan(bound);
        expect(isZeroW(s, s.result.w)).toBe(true);
        expect(text(readoutLines(s), "w-result")).toMatch(/^w of \(q p\) q⁻¹ = 0\.0000/u);
      }),
    );
  });

  it("q p q⁻¹ keeps the length of p; q p q* is |q|² times it, as rotateByConjugate says", () => {
    fc.assert(
      fc.property(anyQ, anyP, (q, p) => {
        const s = stateOf(q, p);
        const n = normSq(q);
        expect(Math.abs(length(rotated(s)) - length(p))).toBeLessThan(PRODUCT_TOLERANCE * Math.max(1, 1 / n));
        expect(maxAbsDiff(rotatedByConjugate(s), rotateByConjugate(q, p))).toBeLessThan(
          PRODUCT_TOLERANCE * 10,
        );
        expect(maxAbsDiff(rotatedByConjugate(s), scale(rotated(s), n))).toBeLessThan(PRODUCT_TOLERANCE * 10);
      }),
    );
  });

  it("any scale of q cancels in q p q⁻¹: 2q turns (1, 0, 0) onto (0, 1, 0), and 2q p (2q)* is (0, 4, 0)", () => {
    const s = stateOf(qScale(QUARTER_Z, 2), vec3(1, 0, 0));
    expect(s.unit).toBe(false);
    expect(Math.abs(s.normSq - 4)).toBeLessThan(PRODUCT_TOLERANCE);
    expect(maxAbsDiff(rotated(s), vec3(0, 1, 0))).toBeLessThan(PRODUCT_TOLERANCE);
    expect(maxAbsDiff(rotatedByConjugate(s), vec3(0, 4, 0))).toBeLessThan(PRODUCT_TOLERANCE);
    expect(compareText(s)).toBe(
      "|q|² = 4: q p q⁻¹ = (0, 1, 0) keeps the length of p (1), while the slides' q p q* = (0, 4, 0) is that vector scaled by |q|² = 4 (length 4).",
    );
    expect(text(readoutLines(s), "conjugate")).toBe("q p q* = (0.0000, 4.0000, 0.0000)");
    // The lesson writes the same q as (√2, 0, 0, √2).
    expect(readoutTex(stateOf(quat(Math.SQRT2, 0, 0, Math.SQRT2), vec3(1, 0, 0)), 2)).toContain(
      "&= 4\\,(q\\,\\mathbf p)\\,q^{-1}",
    );
  });

  it("says that q p q* and q p q⁻¹ agree for a unit q, and draws no q p q* line for it", () => {
    const s = stateOf(QUARTER_Z, vec3(1, 0, 0));
    expect(s.unit).toBe(true);
    expect(compareText(s)).toMatch(/^q is a unit quaternion \(\|q\|² = 1\), so q⁻¹ = q\*/u);
    expect(readoutTex(s, 2)).not.toContain("q^{*}");
  });

  it("calls 0.7071 typed by hand what it is: |q|² = 0.99998…, not quite a unit quaternion", () => {
    const s = stateOf(quat(0.7071, 0, 0, 0.7071), vec3(1, 0, 0));
    expect(s.unit).toBe(false);
    expect(showScale(s.normSq)).toBe("0.999981");
    expect(compareText(s)).toMatch(/^\|q\|² = 0\.999981:/u);
    expect(showScale(normSq(QUARTER_Z))).toBe("1");
    expect(showScale(4)).toBe("4");
    expect(showScale(2.25)).toBe("2.25");
    expect(showScale(1e-7)).toBe("1e\u22127");
  });

  it("w of q p is −(vector part of q)·p: zero for p perpendicular to the axis, −c for p = (1, 0, 1)", () => {
    const flat = stateOf(QUARTER_Z, vec3(1, 0, 0));
    expect(isZeroW(flat, flat.qp.w)).toBe(true);
    expect(stepNote(flat, 1)).toMatch(/w = 0: p is perpendicular to the axis of q.*try p = \(1, 0, 1\)/u);
    expect(readoutTex(flat, 1)).toContain("\\underbrace{0}_{w\\,=\\,0}");

    const tilted = stateOf(QUARTER_Z, vec3(1, 0, 1));
    expect(Math.abs(tilted.qp.w + C)).toBeLessThan(PRODUCT_TOLERANCE);
    expect(isZeroW(tilted, tilted.qp.w)).toBe(false);
    expect(text(readoutLines(tilted), "w-middle")).toBe(
      "w of q p = \u22120.7071, not zero: q p is a full quaternion, out in the fourth dimension",
    );
    expect(stepNote(tilted, 1)).toBe(
      "q p has w = \u22120.7071, not 0: the first product turns p halfway and out into the fourth dimension. Step 2 brings it back.",
    );
    expect(readoutTex(tilted, 1)).toContain("\\underbrace{-0.7071}_{w\\,\\ne\\,0}");
    // And the second product brings it back to w = 0.
    expect(isZeroW(tilted, tilted.result.w)).toBe(true);
    expect(readoutTex(tilted, 2)).toMatch(/q\^\{-1\} &= \(\\underbrace\{0\}_\{w\\,=\\,0\},\\ 0, 1, 1\)/u);
  });

  it("shows each step's lines in turn: (0, p), then q p, then q⁻¹ and (q p) q⁻¹", () => {
    const s = stateOf(QUARTER_Z, vec3(1, 0, 1));
    const step0 = readoutTex(s, 0);
    const step1 = readoutTex(s, 1);
    const step2 = readoutTex(s, 2);
    expect(step0).toContain("(0, \\mathbf p) &= (0,\\ 1, 0, 1)");
    expect(step0).not.toContain("q\\,\\mathbf p &=");
    expect(step1).toContain("q\\,\\mathbf p &=");
    expect(step1).not.toContain("q^{-1} &=");
    expect(step2).toContain("q^{-1} &= (0.7071, 0, 0, -0.7071)");
    expect(step2.startsWith(step1.replace(" \\end{aligned}", ""))).toBe(true);
    expect(describeState(s, 1)).toContain(
      "Step 1: q p = (\u22120.7071, 0.7071, 0.7071, 0.7071), w of q p = \u22120.7071",
    );
  });

  it("steps 0 → 1 → 2 and back, and gives the step away past either end", () => {
    expect(nextStep(0, 1)).toBe(1);
    expect(nextStep(1, 1)).toBe(2);
    expect(nextStep(2, 1)).toBeUndefined();
    expect(nextStep(2, -1)).toBe(1);
    expect(nextStep(1, -1)).toBe(0);
    expect(nextStep(0, -1)).toBeUndefined();
  });

  it("counts 2 steps, the shown step's position its number", () => {
    expect(stepShownPosition(0)).toEqual({ at: 0, of: 2 });
    expect(stepShownPosition(2)).toEqual({ at: 2, of: 2 });
    for (const step of [0, 1, 2] as const) {
      expect(nextStep(step, 1) !== undefined).toBe(stepShownPosition(step).at < 2);
      expect(nextStep(step, -1) !== undefined).toBe(stepShownPosition(step).at > 0);
    }
  });

  it("refuses a q without an inverse and components too large to draw, in words", () => {
    expect(quatProblem(quat(0, 0, 0, 0))).toMatch(/q = 0 has no inverse/u);
    expect(quatProblem(quat(2e6, 0, 0, 0))).toMatch(/within ±1,000,000/u);
    expect(quatProblem(quat(Number.NaN, 0, 0, 0))).toMatch(/finite/u);
    expect(quatProblem(QUARTER_Z)).toBeUndefined();
    expect(vectorProblem(vec3(0, 0, 0))).toBeUndefined();
    expect(vectorProblem(vec3(0, -3e6, 0))).toMatch(/within ±1,000,000/u);
  });

  it("has no axis to show for a q without a vector part", () => {
    const s = stateOf(quat(2, 0, 0, 0), vec3(1, 2, 3));
    expect(s.axis).toBeUndefined();
    expect(text(readoutLines(s), "axis")).toBe("q turns by 0°: it has no vector part, so no axis");
    expect(maxAbsDiff(rotated(s), vec3(1, 2, 3))).toBe(0);
  });

  it("zooms the view out to fit q p q*, at most MAX_ZOOM_OUT times the sphere of p", () => {
    // |vector part of q p| = |(c, c, 0)| is 1 + 2e-16 in doubles.
    expect(sceneScale(stateOf(QUARTER_Z, vec3(1, 0, 0)))).toBeCloseTo(FIT, 12);
    expect(extentOf(stateOf(qScale(QUARTER_Z, 2), vec3(1, 0, 0)))).toBeCloseTo(4, 12);
    expect(extentOf(stateOf(qScale(QUARTER_Z, 100), vec3(1, 0, 0)))).toBe(MAX_ZOOM_OUT);
    expect(extentOf(stateOf(QUARTER_Z, vec3(0, 0, 0)))).toBe(1);
    expect(extentOf(stateOf(QUARTER_Z, vec3(0, 3, 4)))).toBeCloseTo(5, 12);
  });

  it("rounds p for the URL to four decimals, as the readout shows it, without −0", () => {
    expect(roundVec(vec3(0.123456, -0.987661, -1e-9))).toEqual(vec3(0.1235, -0.9877, 0));
    expect(Object.is(roundVec(vec3(-1e-9, 0, 0)).x, 0)).toBe(true);
  });

  it("typesets the starting state at build time exactly as the widget does at step 0", () => {
    const attrs = new Map([
      ["q", "(√2, 0, 0, √2)"],
      ["p", "1,0,0"],
    ]);
    const q: Quat = quat(Math.SQRT2, 0, 0, Math.SQRT2);
    expect(PRERENDER["rotate-vector"]?.(attrs)).toBe(readoutTex(stateOf(q, vec3(1, 0, 0)), 0));
  });

  it("fails the build, saying why, for a lesson that writes q = 0", () => {
    expect(() =>
      PRERENDER["rotate-vector"]?.(
        new Map([
          ["q", "0"],
          ["p", "1,0,0"],
        ]),
      ),
    ).toThrow(/<rotate-vector>: q = 0 has no inverse/u);
  });
});

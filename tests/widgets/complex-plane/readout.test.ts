import fc from "fast-check";
import { describe, expect, it } from "vitest";
import type { Complex } from "../../../src/math/complex";
import { complex, mul } from "../../../src/math/complex";
import { readoutLines, readoutTex, showCartesian } from "../../../src/widgets/complex-plane/readout";

describe("the readouts", () => {
  it("write a + bi as the lesson does", () => {
    expect(showCartesian(complex(1, 2)).text).toBe("1 + 2i");
    expect(showCartesian(complex(3, -1)).text).toBe("3 − i");
    expect(showCartesian(complex(0, -2.5)).text).toBe("−2.5i");
    expect(showCartesian(complex(-0.5, 0)).tex).toBe("-0.5");
    expect(showCartesian(complex(1e-17, 0)).text).toBe("0");
  });

  it("show the lesson's worked example: (1 + 2i)(3 − i) = 5 + 5i, |zw| = √5 · √10", () => {
    const lines = readoutLines({
      z: complex(1, 2),
      w: complex(3, -1),
      theta: 30,
      snap: false,
      mode: "product",
    });
    const byName = new Map(lines.map((l) => [l.name, l.text]));
    expect(byName.get("zw")).toBe("zw = 5 + 5i; modulus 7.071; argument 45°");
    expect(byName.get("sum")).toBe("z + w = 4 + i");
    expect(byName.get("conjugate")).toBe("z* = 1 − 2i");
    expect(byName.get("moduli")).toBe("|z| |w| = 2.236 × 3.162 = 7.071 = |zw|");
    expect(byName.get("arguments")).toBe("arg z + arg w = 63.43° + (−18.43°) = 45° = arg zw");
  });

  it("say when the arguments add up only modulo a whole turn", () => {
    const lines = readoutLines({
      z: complex(-1, 1),
      w: complex(-1, 1),
      theta: 0,
      snap: false,
      mode: "product",
    });
    expect(lines.find((l) => l.name === "arguments")?.text).toBe(
      "arg z + arg w = 135° + 135° = 270°, which is −90° = arg zw up to a whole turn",
    );
  });

  it("show products on the 0.01 grid exactly (4 decimals)", () => {
    const grid = fc.integer({ min: -400, max: 400 }).map((n) => n / 100);
    fc.assert(
      fc.property(grid, grid, grid, grid, (a, b, c, d) => {
        const zw = mul(complex(a, b), complex(c, d));
        const text = showCartesian(zw).text;
        // "+ 0" turns −0 (0 · −0.01) into 0: the readout shows no sign on zero, rightly.
        const exact = {
          re: Math.round((a * c - b * d) * 1e4) + 0,
          im: Math.round((a * d + b * c) * 1e4) + 0,
        };
        const parsed = parseCartesian(text);
        expect(Math.round(parsed.re * 1e4) + 0).toBe(exact.re);
        expect(Math.round(parsed.im * 1e4) + 0).toBe(exact.im);
      }),
    );
  });

  it("make one aligned display formula for KaTeX in every mode", () => {
    for (const mode of ["product", "euler", "rotate", "scale"] as const) {
      const tex = readoutTex({ z: complex(1, 2), w: complex(3, -1), theta: 30, snap: false, mode });
      expect(tex.startsWith("\\begin{aligned}")).toBe(true);
      expect(tex).toContain("&");
    }
    expect(
      readoutTex({ z: complex(1, 0), w: complex(1, 0), theta: 90, snap: false, mode: "euler" }),
    ).toContain("= i");
  });
});

/** "5 − 2.5i", "−i", "3" back into numbers: the inverse of showCartesian, for the test above. */
function parseCartesian(text: string): Complex {
  const t = text.replace(/−/gu, "-").replace(/\s+/gu, "");
  if (!t.endsWith("i")) return complex(Number(t), 0);
  const m = /^(.*?)([+-]?[\d.]*)i$/u.exec(t);
  if (!m) throw new Error(`not a + bi: ${text}`);
  const coefficient = m[2] ?? "";
  const im = coefficient === "" || coefficient === "+" ? 1 : coefficient === "-" ? -1 : Number(coefficient);
  return complex(m[1] === "" ? 0 : Number(m[1]), im);
}

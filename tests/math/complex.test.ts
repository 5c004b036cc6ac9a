import { describe, expect, it } from "vitest";
import fc from "fast-check";
import * as C from "../../src/math/complex";

const num = fc.double({ min: -10, max: 10, noNaN: true });
const z = fc.tuple(num, num).map(([a, b]) => C.complex(a, b));

describe("complex numbers as rotations of the plane", () => {
  it("i² = −1", () => {
    expect(C.mul(C.I, C.I)).toEqual(C.complex(-1, 0));
  });

  it("(a + bi)(c + di) = (ac − bd) + (ad + bc)i", () => {
    expect(C.mul(C.complex(1, 2), C.complex(3, 4))).toEqual(C.complex(-5, 10));
  });

  it("moduli multiply and arguments add: A e^{iθ} · B e^{iφ} = AB e^{i(θ+φ)}", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (A, B, theta, phi) => {
          const p = C.mul(C.fromPolar(A, theta), C.fromPolar(B, phi));
          const e = C.fromPolar(A * B, theta + phi);
          expect(p.re).toBeCloseTo(e.re, 12);
          expect(p.im).toBeCloseTo(e.im, 12);
          expect(C.abs(p)).toBeCloseTo(A * B, 12);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it("multiplying by a unit complex number keeps |z|: it is a rotation", () => {
    fc.assert(
      fc.property(z, fc.double({ min: -10, max: 10, noNaN: true }), (w, theta) => {
        expect(C.abs(C.mul(C.expi(theta), w))).toBeCloseTo(C.abs(w), 12);
      }),
      { numRuns: 2000 },
    );
  });

  it("Euler's identity worked forward: e^{iπ} = cos π + i sin π = −1, so e^{iπ} + 1 = 0", () => {
    const e = C.add(C.expi(Math.PI), C.ONE);
    expect(e.re).toBe(0);
    expect(Math.abs(e.im)).toBeLessThan(2e-16); // sin π in floating point is 1.22e-16
  });

  it("the conjugate reflects: (a + bi)* = a − bi, and z z* = |z|²", () => {
    fc.assert(
      fc.property(z, (w) => {
        const p = C.mul(w, C.conj(w));
        expect(p.im).toBeCloseTo(0, 12);
        expect(p.re).toBeCloseTo(C.abs(w) ** 2, 11);
      }),
      { numRuns: 2000 },
    );
  });

  it("arg lies in (−π, π], even for a −0 imaginary part: conj(−1) has arg π", () => {
    expect(C.arg(C.conj(C.complex(-1, 0)))).toBe(Math.PI);
    expect(C.arg(C.complex(-1, -0))).toBe(Math.PI);
    expect(C.arg(C.complex(-1, -1e-300))).toBe(Math.PI); // atan2 rounds it to −π
    expect(C.arg(C.complex(0, 0))).toBe(0);
    expect(C.arg(C.I)).toBe(Math.PI / 2);
    fc.assert(
      fc.property(z, (w) => {
        const a = C.arg(w);
        expect(a).toBeGreaterThan(-Math.PI);
        expect(a).toBeLessThanOrEqual(Math.PI);
      }),
      { numRuns: 2000 },
    );
  });

  it("division undoes multiplication and refuses 0", () => {
    const q = C.div(C.mul(C.complex(1, 2), C.complex(3, -1)), C.complex(3, -1));
    expect(q.re).toBeCloseTo(1, 14);
    expect(q.im).toBeCloseTo(2, 14);
    expect(() => C.div(C.ONE, C.complex(0, 0))).toThrow(RangeError);
  });
});

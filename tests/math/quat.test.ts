import { describe, expect, it } from "vitest";
import fc from "fast-check";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { anyQuat, expectClose, CHAIN, ROUNDING, RUNS, unitQuat, vector } from "./support";

const { quat, mul } = Q;
const h = Math.SQRT1_2; // √2/2
const one = quat(1, 0, 0, 0);
const i = quat(0, 1, 0, 0);
const j = quat(0, 0, 1, 0);
const k = quat(0, 0, 0, 1);
const minus = Q.neg;

describe("Hamilton's rules", () => {
  it("i² = j² = k² = ijk = −1", () => {
    // Exact, with no tolerance (expectClose also counts −0 and +0 as equal).
    expectClose(mul(i, i), minus(one), 0);
    expectClose(mul(j, j), minus(one), 0);
    expectClose(mul(k, k), minus(one), 0);
    expectClose(mul(mul(i, j), k), minus(one), 0);
  });

  it("ij = −ji = k, jk = −kj = i, ki = −ik = j", () => {
    expectClose(mul(i, j), k, 0);
    expectClose(mul(j, i), minus(k), 0);
    expectClose(mul(j, k), i, 0);
    expectClose(mul(k, j), minus(i), 0);
    expectClose(mul(k, i), j, 0);
    expectClose(mul(i, k), minus(j), 0);
  });

  it("1 is the identity of the product on both sides", () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        expectClose(mul(Q.IDENTITY, q), q, 0);
        expectClose(mul(q, Q.IDENTITY), q, 0);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("Exercise 1 of the slides", () => {
  const q1 = quat(h, 0, 0, h);
  const q2 = quat(h, 0, h, 0);

  it("q1 q2 = (1/2, −1/2, 1/2, 1/2)", () => {
    expectClose(mul(q1, q2), quat(0.5, -0.5, 0.5, 0.5), ROUNDING);
  });

  it("q2 q1 = (1/2, 1/2, 1/2, 1/2)", () => {
    expectClose(mul(q2, q1), quat(0.5, 0.5, 0.5, 0.5), ROUNDING);
  });

  it("q1 q2 is a 120° turn about (−1, 1, 1)/√3 and q2 q1 one about (1, 1, 1)/√3", () => {
    const a = Q.toAxisAngle(mul(q1, q2));
    const b = Q.toAxisAngle(mul(q2, q1));
    const s = 1 / Math.sqrt(3);
    expect(a.angle).toBeCloseTo((2 * Math.PI) / 3, 14);
    expect(b.angle).toBeCloseTo((2 * Math.PI) / 3, 14);
    expectClose(a.axis, V.vec3(-s, s, s), ROUNDING);
    expectClose(b.axis, V.vec3(s, s, s), ROUNDING);
  });

  it("the R session's mis.angle 2.094395 and axis 0.5773503 agree with ours to its 7 digits", () => {
    const b = Q.toAxisAngle(mul(q2, q1));
    expect(b.angle).toBeCloseTo(2.094395, 6);
    expect(b.axis.x).toBeCloseTo(0.5773503, 7);
    expect(Q.norm(mul(q1, q2))).toBeCloseTo(1, 15);
  });
});

describe("the 90°-about-z example", () => {
  it("fromAxisAngle(z, 90°) = (√2/2, 0, 0, √2/2)", () => {
    expectClose(Q.fromAxisAngle(V.Z_AXIS, Math.PI / 2), quat(h, 0, 0, h), ROUNDING);
  });

  it("turns x into y", () => {
    expectClose(Q.rotate(quat(h, 0, 0, h), V.X_AXIS), V.Y_AXIS, ROUNDING);
  });
});

describe("the algebra of the product", () => {
  it("|pq| = |p||q|", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        expect(Q.norm(mul(p, q))).toBeCloseTo(Q.norm(p) * Q.norm(q), 12);
      }),
      { numRuns: RUNS },
    );
  });

  it("(pq)* = q* p*", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        expectClose(Q.conj(mul(p, q)), mul(Q.conj(q), Q.conj(p)), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("the product is associative: (pq)r = p(qr)", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (p, q, r) => {
        expectClose(mul(mul(p, q), r), mul(p, mul(q, r)), 1e-11);
      }),
      { numRuns: RUNS },
    );
  });

  it("the product is not commutative: pq − qp = 2 (0, p⃗ × q⃗)", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const c = V.cross(Q.vectorPart(p), Q.vectorPart(q));
        expectClose(Q.sub(mul(p, q), mul(q, p)), quat(0, 2 * c.x, 2 * c.y, 2 * c.z), CHAIN);
      }),
      { numRuns: RUNS },
    );
    expect(mul(i, j)).not.toEqual(mul(j, i));
  });

  it("the product in scalar/vector form is (p0 q0 − p⃗·q⃗, p0 q⃗ + q0 p⃗ + p⃗ × q⃗)", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const pv = Q.vectorPart(p);
        const qv = Q.vectorPart(q);
        const v = V.add(V.add(V.scale(qv, p.w), V.scale(pv, q.w)), V.cross(pv, qv));
        expectClose(mul(p, q), quat(p.w * q.w - V.dot(pv, qv), v.x, v.y, v.z), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("|q| = √(q* q)", () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const qq = mul(Q.conj(q), q);
        expect(qq.x).toBe(0);
        expect(Math.sqrt(qq.w)).toBeCloseTo(Q.norm(q), 12);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("normalize and inverse", () => {
  it("normalize gives a unit quaternion in the same direction", () => {
    fc.assert(
      fc.property(
        anyQuat.filter((q) => Q.norm(q) > 1e-6),
        (q) => {
          const u = Q.normalize(q);
          expect(Math.abs(Q.norm(u) - 1)).toBeLessThan(ROUNDING);
          expectClose(Q.scale(u, Q.norm(q)), q, CHAIN);
        },
      ),
      { numRuns: RUNS },
    );
  });

  it("normalize neither overflows for components near 1e300 nor underflows near 1e-300", () => {
    for (const s of [1e300, 1.7e308, 1e-300, 5e-324]) {
      const u = Q.normalize(quat(s, -s, s, s));
      expectClose(u, quat(0.5, -0.5, 0.5, 0.5), ROUNDING);
      expect(Q.norm(quat(s, 0, 0, 0)) / s).toBeCloseTo(1, 15);
    }
  });

  it("normalize throws a RangeError for zero and for non-finite input", () => {
    expect(() => Q.normalize(quat(0, 0, 0, 0))).toThrow(RangeError);
    expect(() => Q.normalize(quat(NaN, 0, 0, 1))).toThrow(RangeError);
    expect(() => Q.normalize(quat(Infinity, 0, 0, 1))).toThrow(RangeError);
  });

  it("q q⁻¹ = q⁻¹ q = 1, for non-unit q too", () => {
    fc.assert(
      fc.property(
        anyQuat.filter((q) => Q.norm(q) > 1e-3),
        (q) => {
          expectClose(mul(q, Q.inverse(q)), Q.IDENTITY, CHAIN);
          expectClose(mul(Q.inverse(q), q), Q.IDENTITY, CHAIN);
        },
      ),
      { numRuns: RUNS },
    );
  });

  it("for a unit q the inverse is the conjugate, with the same axis and the opposite angle", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expectClose(Q.inverse(q), Q.conj(q), ROUNDING);
        const a = Q.toAxisAngle(q);
        const b = Q.toAxisAngle(Q.fromAxisAngle(a.axis, -a.angle));
        expect(Q.sameRotation(Q.inverse(q), Q.fromAxisAngle(b.axis, b.angle), CHAIN)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("inverse works at the edges of the floating-point range and refuses zero", () => {
    expectClose(Q.scale(Q.inverse(quat(1e300, 0, 0, 0)), 1e300), Q.IDENTITY, ROUNDING);
    expectClose(Q.scale(Q.inverse(quat(0, 1e-300, 0, 0)), 1e-300), quat(0, -1, 0, 0), ROUNDING);
    expect(() => Q.inverse(quat(0, 0, 0, 0))).toThrow(RangeError);
  });

  it("−q is not q*: they agree only on the vector part's sign", () => {
    const q = quat(0.5, 0.5, 0.5, 0.5);
    expect(Q.neg(q)).toEqual(quat(-0.5, -0.5, -0.5, -0.5));
    expect(Q.conj(q)).toEqual(quat(0.5, -0.5, -0.5, -0.5));
  });
});

describe("axis and angle", () => {
  it("toAxisAngle(fromAxisAngle(r, θ)) = (r̂, θ) for θ in [0, 2π)", () => {
    fc.assert(
      fc.property(vector, fc.double({ min: 1e-6, max: 2 * Math.PI - 1e-6, noNaN: true }), (r, theta) => {
        const { axis, angle } = Q.toAxisAngle(Q.fromAxisAngle(r, theta));
        expect(angle).toBeCloseTo(theta, 12);
        expectClose(axis, V.normalize(r), 1e-9);
      }),
      { numRuns: RUNS },
    );
  });

  it("(−1, 0, 0, 0) has angle 2π, and the identity angle 0, each with a unit axis", () => {
    expect(Q.toAxisAngle(quat(-1, 0, 0, 0)).angle).toBe(2 * Math.PI);
    expect(Q.toAxisAngle(Q.IDENTITY)).toEqual({ axis: V.X_AXIS, angle: 0 });
    expect(V.length(Q.toAxisAngle(quat(-2, 0, 0, 0)).axis)).toBe(1);
  });

  it("stays precise for tiny angles, where 2·acos(w) would return 0", () => {
    const q = Q.fromAxisAngle(V.Y_AXIS, 1e-10);
    expect(Q.toAxisAngle(q).angle).toBeCloseTo(1e-10, 24);
    expectClose(Q.toAxisAngle(q).axis, V.Y_AXIS, 0);
    expect(2 * Math.acos(q.w)).toBe(0);
  });

  it("q and −q read as (θ, r) and (2π − θ, −r)", () => {
    const q = Q.fromAxisAngle(V.vec3(1, 2, 3), 1);
    const a = Q.toAxisAngle(Q.neg(q));
    expect(a.angle).toBeCloseTo(2 * Math.PI - 1, 14);
    expectClose(a.axis, V.neg(V.normalize(V.vec3(1, 2, 3))), ROUNDING);
  });

  it("fromAxisAngle normalizes the axis and refuses a zero axis or a non-finite angle", () => {
    expectClose(Q.fromAxisAngle(V.vec3(0, 0, 5), Math.PI / 2), quat(h, 0, 0, h), ROUNDING);
    expect(() => Q.fromAxisAngle(V.ZERO, 1)).toThrow(RangeError);
    expect(() => Q.fromAxisAngle(V.X_AXIS, NaN)).toThrow(RangeError);
    expect(() => Q.toAxisAngle(quat(0, 0, 0, 0))).toThrow(RangeError);
  });
});

describe("rotating vectors, p' = q p q⁻¹", () => {
  it("preserves length", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        expect(V.length(Q.rotate(q, v))).toBeCloseTo(V.length(v), 12);
      }),
      { numRuns: RUNS },
    );
  });

  it("preserves angles: a'·b' = a·b", () => {
    fc.assert(
      fc.property(unitQuat, vector, vector, (q, a, b) => {
        expect(V.dot(Q.rotate(q, a), Q.rotate(q, b))).toBeCloseTo(V.dot(a, b), 11);
      }),
      { numRuns: RUNS },
    );
  });

  it("equals the vector part of the product q (0, v) q⁻¹", () => {
    fc.assert(
      fc.property(
        anyQuat.filter((q) => Q.norm(q) > 1e-3),
        vector,
        (q, v) => {
          const r = mul(mul(q, Q.pure(v)), Q.inverse(q));
          expect(Math.abs(r.w)).toBeLessThan(1e-11);
          expectClose(Q.rotate(q, v), Q.vectorPart(r), 1e-11);
        },
      ),
      { numRuns: RUNS },
    );
  });

  it("rotate by q equals rotate by −q", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        expectClose(Q.rotate(q, v), Q.rotate(Q.neg(q), v), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("composition applies right to left: rotate(q2 q1, v) = rotate(q2, rotate(q1, v))", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, vector, (q1, q2, v) => {
        expectClose(Q.rotate(mul(q2, q1), v), Q.rotate(q2, Q.rotate(q1, v)), CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("a non-unit q rotates exactly like its normalized self, while the slides' q p q* also scales by |q|²", () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.1, max: 10, noNaN: true }), vector, (u, s, v) => {
        const q = Q.scale(u, s);
        expectClose(Q.rotate(q, v), Q.rotate(u, v), 1e-11);
        expectClose(Q.rotateByConjugate(q, v), V.scale(Q.rotate(u, v), s * s), 1e-9);
      }),
      { numRuns: RUNS },
    );
  });

  it("rotating by the zero quaternion is a RangeError, not NaN", () => {
    expect(() => Q.rotate(quat(0, 0, 0, 0), V.X_AXIS)).toThrow(RangeError);
  });
});

describe("the angle between two rotations", () => {
  it("is the angle of p⁻¹q, the same for q and −q", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        const expected = Q.toAxisAngle(mul(Q.conj(p), q)).angle;
        const folded = expected > Math.PI ? 2 * Math.PI - expected : expected;
        expect(Q.angleBetween(p, q)).toBeCloseTo(folded, 10);
        expect(Q.angleBetween(p, Q.neg(q))).toBeCloseTo(folded, 10);
      }),
      { numRuns: RUNS },
    );
  });
});

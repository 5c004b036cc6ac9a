import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { toMat3 } from "../../../src/math/mat3";
import type { Quat } from "../../../src/math/quat";
import {
  angleBetween,
  dot,
  fromAxisAngle,
  mul,
  neg,
  normalize,
  quat,
  sameRotation,
} from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import {
  CENTRE,
  countOtherSide,
  meansOf,
  memberOf,
  presetMembers,
  readoutLines,
} from "../../../src/widgets/rotation-average/cluster";
import { MEMBER_AT, memberAt } from "../../../src/widgets/rotation-average/layout";
import { DEG_PER_RAD, RAD_PER_DEG, showNumber } from "../../../src/widgets/kit/format";
import { CHAIN, unitQuat } from "../../math/support";

/** Degrees, from a Jacobi eigenvector: a few ulps of a unit vector, times 180/π and the acos-free angle. */
const ANGLE_DEG = 1e-9;

function frobeniusSq(p: Quat, q: Quat): number {
  const a = toMat3(p);
  const b = toMat3(q);
  return a.reduce((s, x, i) => s + (x - (b[i] ?? 0)) ** 2, 0);
}

describe("the presets of <rotation-average>", () => {
  it("the tight cluster's mean is exactly its centre: its ±8° turns cancel in pairs", () => {
    const m = meansOf(presetMembers("tight"));
    expect(sameRotation(m.markley, CENTRE, CHAIN)).toBe(true);
    expect(m.spread).toBeCloseTo(8, 9);
  });

  it("the straddling cluster stores members 2, 4, 6 as −q: Markley's mean is still the centre", () => {
    const members = presetMembers("straddle");
    expect(members.map((q) => q.w < 0)).toEqual([false, true, false, true, false, true]);
    const m = meansOf(members);
    expect(sameRotation(m.markley, CENTRE, CHAIN)).toBe(true);
    expect(countOtherSide(members, m.markley)).toBe(3);
  });

  it("the straddling cluster throws the naive mean far off: 180° from the true mean", () => {
    const m = meansOf(presetMembers("straddle"));
    // The three ±q pairs cancel the centre out of the sum; what is left is perpendicular to it.
    expect(m.naive).toBeDefined();
    expect(m.between).toBeGreaterThan(170);
  });

  it("on the tight and wide clusters (one hemisphere) the naive mean is close to Markley's", () => {
    expect(meansOf(presetMembers("tight")).between).toBeLessThan(ANGLE_DEG);
    const wide = meansOf(presetMembers("wide"));
    expect(wide.between).toBeLessThan(1);
    expect(wide.spread).toBeGreaterThan(30);
  });

  it("a zero stored member stands for the preset's own, any other is normalized", () => {
    expect(memberOf("wide", quat(0, 0, 0, 0), 2)).toEqual(presetMembers("wide")[2]);
    expect(memberOf("wide", quat(2, 0, 0, 0), 2)).toEqual(quat(1, 0, 0, 0));
  });
});

describe("Markley's mean against the naive one", () => {
  it("negating any members leaves Markley's mean's rotation unchanged, for any cluster within 40°", () => {
    const offset = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 40, noNaN: true }),
      )
      .map(([x, y, z, deg]) => fromAxisAngle(vec3(x, y, z), deg * RAD_PER_DEG));
    fc.assert(
      fc.property(
        unitQuat,
        fc.array(fc.tuple(offset, fc.boolean()), { minLength: 4, maxLength: 6 }),
        (centre, rest) => {
          const members = rest.map(([o]) => mul(centre, o));
          const flipped = rest.map(([o, flip], i) => (flip ? neg(members[i] ?? o) : (members[i] ?? o)));
          // Within 40° of one orientation the top eigenvalue stands well apart: the mean is unique.
          return sameRotation(meansOf(members).markley, meansOf(flipped).markley, 1e-9);
        },
      ),
    );
    const members = presetMembers("wide");
    const flipped = members.map((q, i) => (i === 1 || i === 4 ? neg(q) : q));
    const before = meansOf(members);
    const after = meansOf(flipped);
    expect(angleBetween(before.markley, after.markley) * DEG_PER_RAD).toBeLessThan(ANGLE_DEG);
    expect(after.between, "the naive mean moved").toBeGreaterThan(10);
  });

  it("is the projected mean: no nearby rotation has a smaller sum of squared matrix distances", () => {
    const members = presetMembers("wide");
    const mean = meansOf(members).markley;
    const cost = (q: Quat): number => members.reduce((s, m) => s + frobeniusSq(q, m), 0);
    const best = cost(mean);
    for (let i = 0; i < 60; i++) {
      const axis = vec3(Math.sin(i * 1.7), Math.cos(i * 2.3), Math.sin(i * 0.9 + 1));
      expect(cost(mul(fromAxisAngle(axis, 0.5 * RAD_PER_DEG), mean))).toBeGreaterThan(best);
    }
  });

  it("‖R(p) − R(q)‖²_F = 8 (1 − (p·q)²): the matrix and quaternion chordal distances agree", () => {
    fc.assert(
      fc.property(
        unitQuat,
        unitQuat,
        (p, q) => Math.abs(frobeniusSq(p, q) - 8 * (1 - dot(p, q) ** 2)) < CHAIN,
      ),
    );
  });
});

describe("the readout of <rotation-average>", () => {
  it("says which members are stored as −q, with four decimals and a true minus", () => {
    const members = presetMembers("straddle");
    const lines = readoutLines(members, meansOf(members));
    const m2 = lines.find((l) => l.name === "m2")?.text ?? "";
    expect(m2).toMatch(/stored as −q/u);
    expect(m2).toContain(showNumber(members[1]?.w ?? 0));
    expect(m2).toMatch(/^Member 2: \(−0\.\d{4}, /u);
    expect(lines.find((l) => l.name === "m1")?.text).toMatch(/on the mean's side/u);
  });

  it("says when the naive mean does not exist: q and −q cancel", () => {
    const q = normalize(quat(1, 2, 3, 4));
    const lines = readoutLines([q, neg(q)], meansOf([q, neg(q)]));
    expect(lines.find((l) => l.name === "naive")?.text).toMatch(/cancel/u);
  });
});

describe("the layout of <rotation-average>", () => {
  it("grabs the member under the pointer, and nothing in the middle", () => {
    MEMBER_AT.forEach((p, i) => {
      expect(memberAt(p)).toBe(i);
    });
    expect(memberAt({ x: 0, y: 0 })).toBeUndefined();
  });
});

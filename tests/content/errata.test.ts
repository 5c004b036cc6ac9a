/**
 * One test per erratum of src/content/errata.ts, named as in its `test` field: each pins the
 * correction numerically with the math module, and where it can, shows that the slide's
 * version fails. Then the bookkeeping: every erratum names a test that exists, sits in its
 * lesson, and points at a slide that exists.
 */
import { readFileSync } from "node:fs";
import { describe, expect, test } from "vitest";
import { ERRATA } from "../../src/content/errata";
import * as C from "../../src/math/complex";
import {
  fastSlerp,
  fastSlerpT,
  fastSlerpTAsOnSlide,
  FAST_SLERP_ATTENUATION,
  FAST_SLERP_K,
} from "../../src/math/interpolate";
import { nlerp, slerp } from "../../src/math/interpolate";
import * as Q from "../../src/math/quat";
import * as V from "../../src/math/vec3";
import { CHAIN, expectClose, prng, ROUNDING } from "../math/support";
import { lectureText, lessonSlugs, lessonText, REPO_ROOT } from "./lecture-formulas";

const DEG = Math.PI / 180;
const HALF_SQRT2 = Math.SQRT2 / 2;
/** Exercise 1's factors: a quarter turn about z and one about y. */
const Q1 = Q.quat(HALF_SQRT2, 0, 0, HALF_SQRT2);
const Q2 = Q.quat(HALF_SQRT2, 0, HALF_SQRT2, 0);
/** The R session prints 7 significant digits (2.094395, 0.5773503). */
const R_PRINTED = 5e-7;
/** A quaternion whose norm is off by more than this is visibly not a rotation. */
const NOT_UNIT = 0.1;

function randomUnitVector(rand: () => number): V.Vec3 {
  for (;;) {
    const v = V.vec3(2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1);
    if (V.lengthSq(v) > 0.01 && V.lengthSq(v) < 1) return V.normalize(v);
  }
}

function randomUnitQuat(rand: () => number): Q.Quat {
  return Q.fromAxisAngle(randomUnitVector(rand), 2 * Math.PI * rand());
}

/** The rotation angle between two unit quaternions, the largest error over t. */
function worstAngleAgainstSlerp(interp: typeof nlerp, p: Q.Quat, q: Q.Quat): number {
  let worst = 0;
  for (let n = 0; n <= 2000; n++) {
    const t = n / 2000;
    worst = Math.max(worst, Q.angleBetween(interp(p, q, t), slerp(p, q, t)));
  }
  return worst;
}

test("Euler's identity follows forward from e^{iπ} = cos π + i sin π = −1", () => {
  const e = C.expi(Math.PI);
  // Each step of the forward chain: Euler's formula, then cos π = −1 and sin π = 0.
  expect(e.re).toBe(Math.cos(Math.PI));
  expect(e.im).toBe(Math.sin(Math.PI));
  expect(Math.abs(e.re + 1)).toBeLessThanOrEqual(ROUNDING);
  expect(Math.abs(e.im)).toBeLessThanOrEqual(ROUNDING);
  expect(C.abs(C.add(e, C.ONE))).toBeLessThanOrEqual(ROUNDING);
});

test("R's Q1 + Q2 is the product q2 q1: 120° about (1, 1, 1)", () => {
  // Exercise 1's answers.
  expectClose(Q.mul(Q1, Q2), Q.quat(0.5, -0.5, 0.5, 0.5), ROUNDING);
  expectClose(Q.mul(Q2, Q1), Q.quat(0.5, 0.5, 0.5, 0.5), ROUNDING);
  const inv3 = 1 / Math.sqrt(3);
  // The session's mis.angle(Q3), mis.axis(Q3) and mis.axis(Q4).
  const q3 = Q.toAxisAngle(Q.mul(Q2, Q1));
  const q4 = Q.toAxisAngle(Q.mul(Q1, Q2));
  expect(Math.abs(q3.angle - 2.094395)).toBeLessThan(R_PRINTED);
  expect(Math.abs(q4.angle - 2.094395)).toBeLessThan(R_PRINTED);
  expectClose(q3.axis, V.vec3(inv3, inv3, inv3), R_PRINTED);
  expectClose(q4.axis, V.vec3(-inv3, inv3, inv3), R_PRINTED);
  // Read as q1 q2, "Q3 = Q1 + Q2" would have had the axis of Q4.
  expect(V.maxAbsDiff(q4.axis, q3.axis)).toBeGreaterThan(1);
});

test("q and −q rotate every vector to exactly the same place", () => {
  const rand = prng(11);
  for (let n = 0; n < 500; n++) {
    const q = randomUnitQuat(rand);
    const v = V.scale(randomUnitVector(rand), 10 * rand());
    // Bit for bit: negating every factor of the sandwich changes no rounding.
    expect(Q.rotate(Q.neg(q), v)).toEqual(Q.rotate(q, v));
    expect(Q.sameRotation(q, Q.neg(q), 0)).toBe(true);
  }
  // The trap next to it on the slide: q* is the inverse rotation, not −q.
  const quarter = Q.fromAxisAngle(V.Z_AXIS, 90 * DEG);
  expectClose(Q.rotate(Q.conj(quarter), V.X_AXIS), V.vec3(0, -1, 0), ROUNDING);
  expectClose(Q.rotate(Q.neg(quarter), V.X_AXIS), V.vec3(0, 1, 0), ROUNDING);
});

test("q p q* scales by |q|² for a non-unit q, q p q⁻¹ does not", () => {
  const twice = Q.scale(Q1, 2);
  expectClose(Q.rotateByConjugate(twice, V.X_AXIS), V.vec3(0, 4, 0), ROUNDING);
  expectClose(Q.rotate(twice, V.X_AXIS), V.vec3(0, 1, 0), ROUNDING);
  const rand = prng(12);
  for (let n = 0; n < 500; n++) {
    const q = Q.scale(randomUnitQuat(rand), 0.2 + 3 * rand());
    const v = randomUnitVector(rand);
    const sandwich = Q.vectorPart(Q.mul(Q.mul(q, Q.pure(v)), Q.inverse(q)));
    expect(Math.abs(V.length(sandwich) - 1)).toBeLessThan(CHAIN);
    expectClose(Q.rotateByConjugate(q, v), V.scale(Q.rotate(q, v), Q.normSq(q)), CHAIN);
  }
});

test("x′ = q x q* turns x by the full angle θ", () => {
  const theta = 60 * DEG;
  const q = Q.fromAxisAngle(V.Z_AXIS, theta);
  const x = Q.pure(V.X_AXIS);
  const turned = Q.mul(Q.mul(q, x), Q.conj(q));
  expectClose(turned, Q.quat(0, Math.cos(theta), Math.sin(theta), 0), ROUNDING);
  // Half of θ from each side: q alone turns x only halfway (and out of the pure quaternions).
  const half = Q.mul(q, x);
  expect(Math.abs(Math.atan2(half.y, half.x) - theta / 2)).toBeLessThan(ROUNDING);
  // The slide's q × q*, read as a cross product of the vector parts, is zero whatever x is.
  expect(V.length(V.cross(Q.vectorPart(q), Q.vectorPart(Q.conj(q))))).toBe(0);
});

test("the arccos version needs the normalized axis r / |r|", () => {
  const v1 = V.vec3(1, 0, 0);
  const v2 = V.vec3(0, 2, 0);
  const theta = Math.acos(V.dot(V.normalize(v1), V.normalize(v2)));
  const r = V.cross(v1, v2);
  const asOnSlide = Q.quat(Math.cos(theta / 2), ...spread(V.scale(r, Math.sin(theta / 2))));
  expect(Math.abs(Q.norm(asOnSlide) - Math.sqrt(5 / 2))).toBeLessThan(ROUNDING);
  const rHat = V.normalize(r);
  const corrected = Q.quat(Math.cos(theta / 2), ...spread(V.scale(rHat, Math.sin(theta / 2))));
  expect(Math.abs(Q.norm(corrected) - 1)).toBeLessThan(ROUNDING);
  expectClose(Q.rotate(corrected, V.normalize(v1)), V.normalize(v2), ROUNDING);
  expect(Q.sameRotation(corrected, Q.fromTo(v1, v2), ROUNDING)).toBe(true);
});

function spread(v: V.Vec3): [number, number, number] {
  return [v.x, v.y, v.z];
}

test("Melax's trick gives a unit quaternion", () => {
  const rand = prng(13);
  for (let n = 0; n < 1000; n++) {
    const a = randomUnitVector(rand);
    const b = randomUnitVector(rand);
    const d = V.dot(a, b);
    // Near antiparallel s → 0 and r / s loses its digits (lesson 5, collinear vectors).
    if (d < -0.9) continue;
    const r = V.cross(a, b);
    const s = Math.sqrt(2 * (1 + d));
    const melax = Q.quat(s / 2, r.x / s, r.y / s, r.z / s);
    expect(Math.abs(Q.norm(melax) - 1)).toBeLessThan(CHAIN);
    expectClose(Q.rotate(melax, a), b, CHAIN);
    expectClose(Q.rotateByConjugate(melax, a), b, CHAIN);
    expect(Q.sameRotation(melax, Q.fromTo(a, b), CHAIN)).toBe(true);
    const asOnSlide = Q.quat(2 * s, r.x / s, r.y / s, r.z / s);
    expect(Math.abs(Q.norm(asOnSlide) - 1)).toBeGreaterThan(NOT_UNIT);
  }
  // The lesson's example: a quarter turn about z, where the slide's gives norm √8.5.
  const s = Math.SQRT2;
  expectClose(Q.quat(s / 2, 0, 0, 1 / s), Q1, ROUNDING);
  expect(Math.abs(Q.norm(Q.quat(2 * s, 0, 0, 1 / s)) - Math.sqrt(8.5))).toBeLessThan(ROUNDING);
  expect(V.maxAbsDiff(Q.rotateByConjugate(Q.quat(2 * s, 0, 0, 1 / s), V.X_AXIS), V.Y_AXIS)).toBeGreaterThan(
    1,
  );
});

test("slerp towards q and towards −q ends at the same rotation by different paths", () => {
  const p = Q.IDENTITY;
  const q = Q.quat(-HALF_SQRT2, HALF_SQRT2, 0, 0); // 270° about x
  const longWay = { shortest: false };
  expect(Q.sameRotation(slerp(p, q, 1, longWay), slerp(p, Q.neg(q), 1, longWay), ROUNDING)).toBe(true);
  expectClose(Q.rotate(slerp(p, q, 1, longWay), V.Y_AXIS), V.vec3(0, 0, -1), ROUNDING);
  expectClose(Q.rotate(slerp(p, Q.neg(q), 1, longWay), V.Y_AXIS), V.vec3(0, 0, -1), ROUNDING);
  // Halfway, one path has turned 135°, the other 45°.
  expect(Math.abs(Q.angleBetween(p, slerp(p, q, 0.5, longWay)) - 135 * DEG)).toBeLessThan(CHAIN);
  expect(Math.abs(Q.angleBetween(p, slerp(p, Q.neg(q), 0.5, longWay)) - 45 * DEG)).toBeLessThan(CHAIN);
});

test("Blow's corrected t fixes 0, ½ and 1, the slide's line does not", () => {
  for (const cosAlpha of [0, 0.3, Math.SQRT1_2, 0.9, 1]) {
    const f = 1 - FAST_SLERP_ATTENUATION * cosAlpha;
    const k = FAST_SLERP_K * f * f;
    expect(fastSlerpT(0, cosAlpha)).toBe(0);
    expect(Math.abs(fastSlerpT(0.5, cosAlpha) - 0.5)).toBeLessThan(ROUNDING);
    expect(Math.abs(fastSlerpT(1, cosAlpha) - 1)).toBeLessThan(ROUNDING);
    // The cubic of the lesson, 2k t³ − 3k t² + (1 + k) t, in Horner's form t(t(bt + c) + d).
    for (const t of [0.1, 0.25, 0.8]) {
      expect(Math.abs(fastSlerpT(t, cosAlpha) - t * (t * (2 * k * t - 3 * k) + 1 + k))).toBeLessThan(
        ROUNDING,
      );
    }
    expect(Math.abs(fastSlerpTAsOnSlide(0, cosAlpha) - (1 + k))).toBeLessThan(ROUNDING);
  }
});

test("fast slerp's worst error at a 180° turn is 1.84e-2 rad, nlerp's 0.142 rad", () => {
  // The figures quoted in lesson 7, to the digits it quotes.
  const p = Q.IDENTITY;
  const q = Q.fromAxisAngle(V.Y_AXIS, Math.PI);
  expect(worstAngleAgainstSlerp(fastSlerp, p, q)).toBeCloseTo(1.84e-2, 4);
  expect(worstAngleAgainstSlerp(nlerp, p, q)).toBeCloseTo(0.142, 3);
});

test("a negative dot product means α > 90°, a turn of more than 180°", () => {
  const p = Q.IDENTITY;
  for (let deg = 0; deg <= 360; deg += 5) {
    const q = Q.fromAxisAngle(V.vec3(1, 2, 3), deg * DEG);
    const alpha = Math.acos(Math.min(1, Q.dot(p, q))) / DEG;
    expect(alpha).toBeLessThanOrEqual(180);
    if (deg === 180) continue; // dot = cos 90°, rounding decides the sign
    expect(Q.dot(p, q) < 0).toBe(alpha > 90);
    expect(Q.dot(p, q) < 0).toBe(deg > 180);
    // Negating q (the same rotation) turns the other way round: 360° − deg.
    if (deg > 180) {
      expect(Math.abs(Q.toAxisAngle(Q.neg(q)).angle / DEG - (360 - deg))).toBeLessThan(1e-9);
    }
  }
});

test("collinear means |â·b̂| = 1 and a zero cross product, not a zero dot product", () => {
  const a = V.X_AXIS;
  // Perpendicular: dot 0, and the longest possible cross product, safe to normalize.
  expect(V.dot(a, V.Y_AXIS)).toBe(0);
  expect(V.length(V.normalize(V.cross(a, V.Y_AXIS)))).toBe(1);
  for (const b of [V.vec3(2, 0, 0), V.vec3(-3, 0, 0)]) {
    const bh = V.normalize(b);
    expect(Math.abs(V.dot(a, bh))).toBe(1);
    expect(V.length(V.cross(a, bh))).toBe(0);
    // Not infinite: zero, and it is normalizing it that fails.
    expect(() => V.normalize(V.cross(a, bh))).toThrow(RangeError);
    const q = Q.fromTo(a, b);
    expect(Math.abs(Q.norm(q) - 1)).toBeLessThan(ROUNDING);
    expectClose(Q.rotate(q, a), bh, ROUNDING);
  }
});

describe("the errata list", () => {
  test("every erratum names a test that exists, by file and exact name", () => {
    for (const e of ERRATA) {
      const [file, name, ...rest] = e.test.split(" › ");
      expect(rest, e.id).toEqual([]);
      expect(file, e.id).toBeDefined();
      expect(name, e.id).toBeDefined();
      const text = readFileSync(new URL(file!, REPO_ROOT), "utf8");
      const declared = ["test", "it"].some((fn) =>
        ['"', "'", "`"].some((qt) => text.includes(`${fn}(${qt}${name!}${qt}`)),
      );
      expect(declared, `${e.id}: no test named "${name!}" in ${file!}`).toBe(true);
    }
  });

  test("every erratum is placed in its lesson with :::erratum ID, and every placement is an erratum of that lesson", () => {
    for (const e of ERRATA) {
      const lines = lessonText(e.lesson)
        .split("\n")
        .map((l) => l.trim());
      expect(lines, `${e.id} in ${e.lesson}`).toContain(`:::erratum ${e.id}`);
    }
    for (const lesson of lessonSlugs()) {
      for (const m of lessonText(lesson).matchAll(/^:::erratum\s+(\S+)/gmu)) {
        expect(ERRATA.find((e) => e.id === m[1])?.lesson, `:::erratum ${m[1]!} in ${lesson}`).toBe(lesson);
      }
    }
  });

  test("every erratum points at a slide title of the lecture, and ids are unique", () => {
    const lines = new Set(
      lectureText()
        .split("\n")
        .map((l) => l.trim()),
    );
    for (const e of ERRATA) expect(lines.has(e.slide), `${e.id}: slide "${e.slide}"`).toBe(true);
    expect(new Set(ERRATA.map((e) => e.id)).size).toBe(ERRATA.length);
  });
});

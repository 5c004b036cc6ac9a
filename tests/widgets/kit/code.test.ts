/**
 * "Copy as code" (src/widgets/kit/code.ts): the snippets are run, not read. The three.js and
 * gl-matrix ones are evaluated against the real packages; the Unity, SciPy and R ones are
 * parsed, and their numbers put through each tool's documented convention, written here
 * from the manuals (cited at each) with src/math, and pinned by the manuals' own examples.
 */
import fc from "fast-check";
import { glMatrix, quat as glQuat } from "gl-matrix";
import * as THREE from "three";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { slerp } from "../../../src/math/interpolate";
import type { Quat } from "../../../src/math/quat";
import { dot, fromAxisAngle, mul, quat, rotate, toAxisAngle } from "../../../src/math/quat";
import type { Vec3 } from "../../../src/math/vec3";
import { X_AXIS, Y_AXIS, Z_AXIS, vec3 } from "../../../src/math/vec3";
import type { CodeRotation } from "../../../src/widgets/kit/code";
import { CODE_TARGETS, codeFor, codeNumber } from "../../../src/widgets/kit/code";
import { tUnit, unitQuat, vector } from "../../math/support";

/** The bound: a snippet gives the same rotation to 1e-12. */
const SAME = 1e-12;
/** The manuals print 7 or 8 digits. */
const MANUAL_DIGITS = 7;
const RUNS = 300;
const RAD = Math.PI / 180;

/** The larger of the distances to b and to −b: q and −q are one rotation. */
function rotationGap(a: Quat, b: Quat): number {
  const plus = Math.max(Math.abs(a.w - b.w), Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
  const minus = Math.max(Math.abs(a.w + b.w), Math.abs(a.x + b.x), Math.abs(a.y + b.y), Math.abs(a.z + b.z));
  return Math.min(plus, minus);
}

function expectSameRotation(actual: Quat, expected: Quat, tolerance = SAME, where = ""): void {
  const gap = rotationGap(actual, expected);
  if (!(gap <= tolerance)) {
    throw new Error(
      `not the same rotation: ${JSON.stringify(actual)} vs ${JSON.stringify(expected)} (gap ${gap}) ${where}`,
    );
  }
}

/**
 * At p·q = 0 both ways round are the short way, and which one a tool takes hangs on the sign
 * of a dot product of rounding noise; the pairs tested keep clear of it.
 */
const clearOfHalfTurn = (p: Quat, q: Quat): boolean => Math.abs(dot(p, q)) > 1e-9;

/** A pair, its product both ways and the slerp between them: what compose-order and slerp-sphere export. */
function scene(p: Quat, q: Quat, t: number): CodeRotation[] {
  return [
    { name: "p", q: p },
    { name: "q", q },
    { name: "pq", q: p, product: { by: q } },
    { name: "qp", q, product: { by: p } },
    { name: "s", q: p, slerp: { to: q, t } },
  ];
}

function expected(p: Quat, q: Quat, t: number): Record<string, Quat> {
  return { p, q, pq: mul(p, q), qp: mul(q, p), s: slerp(p, q, t) };
}

/** The snippet as a function body: the import line is the module handed in. */
function run(
  code: string,
  names: readonly string[],
  param: string,
  module: unknown,
): Record<string, unknown> {
  const body = code
    .split("\n")
    .filter((l) => !l.startsWith("import "))
    .join("\n");
  // eslint-disable-next-line @typescript-eslint/no-implied-eval -- running the snippet is the point
  const f = new Function(param, `${body}\nreturn { ${names.join(", ")} };`) as (
    m: unknown,
  ) => Record<string, unknown>;
  return f(module);
}

/** Every number in a call's argument list, C#'s f suffix dropped: `Quaternion.Euler(0f, 90f, 0f)` → [0, 90, 0]. */
function numbersOf(line: string, call: string): number[] {
  const at = line.indexOf(call);
  if (at < 0) throw new Error(`no ${call} in ${line}`);
  const args = /^[^)\]]*/u.exec(line.slice(at + call.length))?.[0] ?? "";
  return args.split(",").map((a) => {
    const n = Number(a.trim().replace(/f$/u, ""));
    if (!Number.isFinite(n)) throw new Error(`not a number: ${a}`);
    return n;
  });
}

function lineOf(code: string, start: string): string {
  const line = code.split("\n").find((l) => l.startsWith(start));
  if (line === undefined) throw new Error(`no line starting ${start} in\n${code}`);
  return line;
}

describe("numbers in a snippet", () => {
  it("read back within 1e-12 of the double (and with C#'s f suffix stripped), never as -0", () => {
    fc.assert(
      fc.property(fc.double({ min: -1e3, max: 1e3, noNaN: true }), (n) => {
        const text = codeNumber(n);
        expect(text).not.toBe("-0");
        expect(Math.abs(Number(`${text}f`.replace(/f$/u, "")) - n)).toBeLessThanOrEqual(
          SAME * Math.max(1, Math.abs(n)),
        );
      }),
      { numRuns: 2000 },
    );
    expect(codeNumber(-0)).toBe("0");
    expect(codeNumber(-1e-17)).toBe("0");
    expect(codeNumber(Math.SQRT1_2)).toBe("0.707106781186548");
  });
});

describe("the three.js snippet, run with the real three", () => {
  it("gives each rotation, product and slerp, and the same rotation again from its Euler 'YXZ' line", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        fc.pre(clearOfHalfTurn(p, q));
        const names = ["p", "q", "pq", "qp", "s"];
        const got = run(
          codeFor("three", scene(p, q, t)),
          [...names, ...names.map((n) => `${n}Euler`)],
          "THREE",
          THREE,
        );
        const want = expected(p, q, t);
        for (const n of names) {
          const v = got[n] as THREE.Quaternion;
          expectSameRotation(quat(v.w, v.x, v.y, v.z), want[n]!);
          const e = new THREE.Quaternion().setFromEuler(got[`${n}Euler`] as THREE.Euler);
          expectSameRotation(quat(e.w, e.x, e.y, e.z), want[n]!);
        }
      }),
      { numRuns: RUNS },
    );
  });
});

describe("the gl-matrix snippet, run with the real gl-matrix", () => {
  // gl-matrix stores Float32Array by default (7 digits), as the snippet's comment says;
  // with plain arrays its arithmetic is in doubles and can be held to 1e-12.
  beforeAll(() => {
    glMatrix.setMatrixArrayType(Array);
  });
  afterAll(() => {
    glMatrix.setMatrixArrayType(Float32Array);
  });

  it("gives each rotation, product and slerp, and the same rotation from quat.fromEuler(…, 'yxz') in degrees", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        fc.pre(clearOfHalfTurn(p, q));
        const names = ["p", "q", "pq", "qp", "s"];
        const code = codeFor("gl-matrix", scene(p, q, t));
        const got = run(code, [...names, ...names.map((n) => `${n}Euler`)], "quat", glQuat);
        const want = expected(p, q, t);
        for (const n of names) {
          for (const key of [n, `${n}Euler`]) {
            const v = got[key] as number[];
            expectSameRotation(quat(v[3]!, v[0]!, v[1]!, v[2]!), want[n]!, SAME, `${key} in\n${code}`);
          }
        }
      }),
      { numRuns: RUNS },
    );
  });
});

/* ---------------------------------------------------------------- Unity */

/**
 * Unity's conventions, from its manual:
 * - "Unity uses a left-handed coordinate system: the positive x-axis points to the right,
 *   the positive y-axis points up, and the positive z-axis points forward" (Manual, Rotation
 *   and orientation). The course's viewer looks along −z, so Unity's (x, y, z) is ours (x, y, −z).
 * - Quaternion.Euler(x, y, z) "Returns a rotation that rotates z degrees around the z axis,
 *   x degrees around the x axis, and y degrees around the y axis; applied in that order"
 *   (https://docs.unity3d.com/2020.1/Documentation/ScriptReference/Quaternion.Euler.html),
 *   about the world's axes: Ry · Rx · Rz, the last applied first.
 * - A quaternion turns a vector as q v q⁻¹ in Unity's own components (x, y, z, w).
 */
const toUnity = (v: Vec3): Vec3 => vec3(v.x, v.y, -v.z);

function unityEuler(x: number, y: number, z: number): Quat {
  return mul(
    mul(fromAxisAngle(Y_AXIS, y * RAD), fromAxisAngle(X_AXIS, x * RAD)),
    fromAxisAngle(Z_AXIS, z * RAD),
  );
}

function unityQuat(line: string): Quat {
  const [x, y, z, w] = numbersOf(line, "new Quaternion(");
  return quat(w!, x!, y!, z!);
}

describe("the Unity snippet, with Unity's documented convention", () => {
  it("pins Quaternion.Euler by the manual: Euler(0, 90, 0) = (0, 0.7071068, 0, 0.7071068); z, then x, then y", () => {
    const q = unityEuler(0, 90, 0);
    expect([q.x, q.y, q.z, q.w].map((n) => Number(n.toFixed(MANUAL_DIGITS)))).toEqual([
      0, 0.7071068, 0, 0.7071068,
    ]);
    // "z degrees around the z axis, x … around the x axis, and y … around the y axis; applied in
    // that order": with x = y = 90, x is the world's, so it turns the z-turned frame.
    expectSameRotation(
      unityEuler(90, 90, 90),
      mul(
        fromAxisAngle(Y_AXIS, Math.PI / 2),
        mul(fromAxisAngle(X_AXIS, Math.PI / 2), fromAxisAngle(Z_AXIS, Math.PI / 2)),
      ),
    );
  });

  it("turns Unity's image of every vector to Unity's image of the course's result, and its Euler line is the same rotation", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        const code = codeFor("unity", [{ name: "q", q }]);
        const uq = unityQuat(lineOf(code, "Quaternion q ="));
        const image = rotate(uq, toUnity(v));
        const want = toUnity(rotate(q, v));
        expect(
          Math.max(Math.abs(image.x - want.x), Math.abs(image.y - want.y), Math.abs(image.z - want.z)),
        ).toBeLessThanOrEqual(SAME * 10);
        const [x, y, z] = numbersOf(lineOf(code, "Quaternion qEuler ="), "Quaternion.Euler(");
        expectSameRotation(unityEuler(x!, y!, z!), uq);
      }),
      { numRuns: RUNS },
    );
  });

  it("writes Slerp and the product with Unity's calls, in float literals", () => {
    const h = Math.SQRT1_2;
    const code = codeFor("unity", scene(quat(h, 0, 0, h), quat(h, 0, h, 0), 0.5));
    expect(code).toContain("Quaternion pq = p * q;");
    expect(code).toContain("Quaternion s = Quaternion.Slerp(p, q, 0.5f);");
    expect(lineOf(code, "Quaternion q =")).toBe(
      "Quaternion q = new Quaternion(0f, -0.707106781186548f, 0f, 0.707106781186548f);",
    );
  });
});

/* ---------------------------------------------------------------- SciPy */

/**
 * SciPy's conventions, from scipy.spatial.transform.Rotation's reference
 * (https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.html):
 * - from_quat takes "scalar-last (x, y, z, w) format" by default;
 * - from_euler: "{'X', 'Y', 'Z'} for intrinsic rotations", a body-centred frame that "moves
 *   with the object": each next turn multiplies on the right;
 * - the worked example: Rotation.from_euler('z', 90, degrees=True).as_quat() is
 *   array([0, 0, 0.70710678, 0.70710678]).
 */
function scipyFromEuler(seq: string, degrees: readonly number[]): Quat {
  const axis: Record<string, Vec3> = { X: X_AXIS, Y: Y_AXIS, Z: Z_AXIS, x: X_AXIS, y: Y_AXIS, z: Z_AXIS };
  const turns = Array.from({ length: seq.length }, (_, i) =>
    fromAxisAngle(axis[seq.charAt(i)]!, degrees[i]! * RAD),
  );
  const intrinsic = seq === seq.toUpperCase();
  return turns.reduce((acc, t) => (intrinsic ? mul(acc, t) : mul(t, acc)), quat(1, 0, 0, 0));
}

function scipyQuat(line: string): Quat {
  const [x, y, z, w] = numbersOf(line, "from_quat([");
  return quat(w!, x!, y!, z!);
}

describe("the SciPy snippet, with SciPy's documented convention", () => {
  it("pins from_euler by the manual: 'z', 90° as_quat = [0, 0, 0.70710678, 0.70710678] (scalar last)", () => {
    const q = scipyFromEuler("z", [90]);
    expect([q.x, q.y, q.z, q.w].map((n) => Number(n.toFixed(8)))).toEqual([0, 0, 0.70710678, 0.70710678]);
  });

  it("from_quat is the course's rotation, and from_euler('YXZ', …, degrees=True) the same one", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const code = codeFor("scipy", [{ name: "q", q }]);
        expectSameRotation(scipyQuat(lineOf(code, "q = ")), q);
        const line = lineOf(code, "q_euler = ");
        expect(line).toContain("from_euler('YXZ', [");
        expect(line).toContain("degrees=True");
        expectSameRotation(scipyFromEuler("YXZ", numbersOf(line, "from_euler('YXZ', [")), q);
      }),
      { numRuns: RUNS },
    );
  });

  it("writes r1 * r2 for the product (r2 first) and Slerp for the slerp", () => {
    const h = Math.SQRT1_2;
    const code = codeFor("scipy", scene(quat(h, 0, 0, h), quat(h, 0, h, 0), 0.25));
    expect(code).toContain("pq = p * q");
    expect(code).toContain("s = Slerp([0, 1], Rotation.concatenate([p, q]))(0.25)");
  });
});

/* ---------------------------------------------------------------- R */

describe("the R snippet reproduces the slides' R session", () => {
  const h = Math.SQRT1_2;
  const q1 = quat(h, 0, 0, h);
  const q2 = quat(h, 0, h, 0);
  // The session: Q3 = Q1 + Q2 (Q1 first: the product q2 q1), Q4 = Q2 + Q1.
  const code = codeFor("r", [
    { name: "Q1", q: q1 },
    { name: "Q2", q: q2 },
    { name: "Q3", q: q2, product: { by: q1 } },
    { name: "Q4", q: q1, product: { by: q2 } },
  ]);

  it("writes the slides' lines: as.Q4(c(w, x, y, z)), Q3 <- Q1 + Q2 and Q4 <- Q2 + Q1", () => {
    expect(code).toContain("library(rotations)");
    expect(lineOf(code, "Q1 <- ")).toBe("Q1 <- as.Q4(c(0.707106781186548, 0, 0, 0.707106781186548))");
    expect(lineOf(code, "Q2 <- ")).toBe("Q2 <- as.Q4(c(0.707106781186548, 0, 0.707106781186548, 0))");
    expect(lineOf(code, "Q3 <- ")).toMatch(/^Q3 <- Q1 \+ Q2\b/u);
    expect(lineOf(code, "Q4 <- ")).toMatch(/^Q4 <- Q2 \+ Q1\b/u);
  });

  it("its numbers give the session's mis.angle 2.094395 and mis.axis (±0.5773503, 0.5773503, 0.5773503)", () => {
    const [w1, x1, y1, z1] = numbersOf(lineOf(code, "Q1 <- "), "c(");
    const [w2, x2, y2, z2] = numbersOf(lineOf(code, "Q2 <- "), "c(");
    const Q1 = quat(w1!, x1!, y1!, z1!);
    const Q2 = quat(w2!, x2!, y2!, z2!);
    // A + B in `rotations` is "A, then B": B A.
    const Q3 = toAxisAngle(mul(Q2, Q1));
    const Q4 = toAxisAngle(mul(Q1, Q2));
    for (const r of [Q3, Q4]) expect(r.angle.toFixed(6)).toBe("2.094395");
    expect([Q3.axis.x, Q3.axis.y, Q3.axis.z].map((n) => n.toFixed(MANUAL_DIGITS))).toEqual([
      "0.5773503",
      "0.5773503",
      "0.5773503",
    ]);
    expect([Q4.axis.x, Q4.axis.y, Q4.axis.z].map((n) => n.toFixed(MANUAL_DIGITS))).toEqual([
      "-0.5773503",
      "0.5773503",
      "0.5773503",
    ]);
    // And the snippet's own comments print them.
    const said = (name: string): number[] =>
      lineOf(code, `mis.angle(${name})`)
        .split("#")[1]!
        .split(/[;,]/u)
        .map((s) => Number(s.trim()));
    expect(said("Q3").map((n) => n.toFixed(6))).toEqual(["2.094395", "0.577350", "0.577350", "0.577350"]);
    expect(said("Q4").map((n) => n.toFixed(6))).toEqual(["2.094395", "-0.577350", "0.577350", "0.577350"]);
  });

  it("writes a slerp's value, which the package cannot compute, to 1e-12", () => {
    const r = codeFor("r", [{ name: "s", q: q1, slerp: { to: q2, t: 0.3 } }]);
    const [w, x, y, z] = numbersOf(lineOf(r, "s <- "), "c(");
    expectSameRotation(quat(w!, x!, y!, z!), slerp(q1, q2, 0.3));
  });
});

describe("every snippet", () => {
  it("states its convention in its first line, and writes no -0", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        for (const target of CODE_TARGETS) {
          const code = codeFor(target, scene(p, q, t));
          expect(code.split("\n")[0]).toMatch(/^(\/\/|#) .*(w first|w last|scalar last)/u);
          expect(code).not.toMatch(/(^|[^\w.])-0(f|[,)\]\s]|$)/mu);
        }
      }),
      { numRuns: 100 },
    );
  });

  it("the default of rotate-vector, a quarter turn about z, in all five", () => {
    const h = Math.SQRT1_2;
    for (const target of CODE_TARGETS) {
      const code = codeFor(target, [{ name: "q", q: quat(h, 0, 0, h) }]);
      expect(code).toContain("0.707106781186548");
    }
  });
});

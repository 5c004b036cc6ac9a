/**
 * Timings of the math module against three.js and gl-matrix, in one process so that the
 * ratios compare like with like. Run with `npm run bench`; the ns/op table and the target
 * ratios are printed after Vitest's own tables.
 *
 * Every timed call runs N operations over inputs generated before timing starts, so the
 * harness's per-call overhead (a performance.now() pair, a closure call) is well under 1%
 * of the figure. N = 1024 keeps every input set within L2, so this measures arithmetic,
 * not memory bandwidth, for all three libraries alike.
 *
 * gl-matrix gets quaternions and vectors allocated as Float64Array(4) / Float64Array(3)
 * rather than through glMatrix.setMatrixArrayType(Float64Array): the functions timed here
 * never allocate, so the global setting would change nothing, and explicit allocation
 * makes it obvious that all three libraries compute in doubles.
 */
import { Quaternion, Vector3 } from "three";
import { afterAll, describe } from "vitest";
import type { BenchOptions } from "vitest";
import type { Quat } from "../src/math/quat";
import type { Vec3 } from "../src/math/vec3";
import { loadBundledGl, loadBundledMath } from "./bundle";
import { mulberry32, randomUniform, randomUnitQuats, toXyzw } from "./data";
import { benchOps, collectRows, formatRatios, formatTable } from "./report";
import type { RatioSpec } from "./report";

// The math module as the course ships it, and gl-matrix alike (see bundle.ts for why not
// plain imports).
const {
  IDENTITY,
  ZERO,
  fastSlerp,
  fastSlerpFlat,
  lerpFlat,
  mul,
  nlerp,
  nlerpFlat,
  quat,
  rotate,
  slerp,
  slerpFlat,
  vec3,
} = await loadBundledMath();
const { quat: glQuat, vec3: glVec3 } = await loadBundledGl();

const N = 1024;
const SEED = 0x9e3779b9;

// 1 s per benchmark (after warm-up) keeps the relative error of each mean well under 1%
// while the whole file, about 18 benchmarks, runs in well under a minute.
const OPTIONS: BenchOptions = { time: 1000, warmupTime: 250, warmupIterations: 100 };

// ---------------------------------------------------------------------------------------
// Inputs: one random data set, copied into each library's layout.

const rand = mulberry32(SEED);
const P = randomUnitQuats(rand, N); // w, x, y, z
const Q = randomUnitQuats(rand, N);
const T = randomUniform(rand, N, 0, 1);
const V = randomUniform(rand, 3 * N, -1, 1);

const indices = Array.from({ length: N }, (_, i) => i);
const quatAt = (a: Float64Array, i: number): Quat =>
  quat(a[4 * i]!, a[4 * i + 1]!, a[4 * i + 2]!, a[4 * i + 3]!);
const vecAt = (i: number): [number, number, number] => [V[3 * i]!, V[3 * i + 1]!, V[3 * i + 2]!];

const oursP = indices.map((i) => quatAt(P, i));
const oursQ = indices.map((i) => quatAt(Q, i));
const oursV = indices.map((i) => vec3(...vecAt(i)));

const threeP = oursP.map((q) => new Quaternion(q.x, q.y, q.z, q.w));
const threeQ = oursQ.map((q) => new Quaternion(q.x, q.y, q.z, q.w));
const threeV = indices.map((i) => new Vector3(...vecAt(i)));
const threePFlat = toXyzw(P);
const threeQFlat = toXyzw(Q);

const glP = oursP.map((q) => Float64Array.of(q.x, q.y, q.z, q.w));
const glQ = oursQ.map((q) => Float64Array.of(q.x, q.y, q.z, q.w));
const glV = indices.map((i) => Float64Array.from(vecAt(i)));

// ---------------------------------------------------------------------------------------
// Sinks. Every result is stored where the optimizer cannot prove it unused: our value API
// results go into arrays (so they escape and are really allocated, as in an application
// that keeps them), the others into preallocated objects or typed arrays. Filled with
// placeholders of the right shape so that the arrays stay packed and monomorphic.

const oursQuatOut: Quat[] = indices.map(() => IDENTITY);
const oursVecOut: Vec3[] = indices.map(() => ZERO);
const threeQuatOut = indices.map(() => new Quaternion());
const threeVecOut = indices.map(() => new Vector3());
const glQuatOut = indices.map(() => new Float64Array(4));
const glVecOut = indices.map(() => new Float64Array(3));
const oursFlatOut = new Float64Array(4 * N);
const threeFlatOut = new Float64Array(4 * N);

// @types/three declares number[] for slerpFlat, but three's own PropertyMixer (the
// animation system, slerpFlat's main caller) passes Float64Arrays: time it the same way.
const threeFlatOutArg = threeFlatOut as unknown as number[];
const threePFlatArg = threePFlat as unknown as number[];
const threeQFlatArg = threeQFlat as unknown as number[];

// Two ways to use a value result. "Consumed": read at once, as a lesson reads the rotated
// vector it is about to draw; the result dies young, or the JIT never allocates it at all.
// "Kept": stored in an array, so every result is allocated and survives until the next
// iteration overwrites it, paying the GC's copying and the old-to-new write barrier. The
// targets are judged on the first; the second is reported beside it.
let consumed = 0;
const sumQuat = (q: Quat): number => q.w + q.x + q.y + q.z;
const sumVec = (v: Vec3): number => v.x + v.y + v.z;

// ---------------------------------------------------------------------------------------
// The timed loops, named so that the correctness check below runs exactly the same code.

const run = {
  oursMul: () => {
    let acc = 0;
    for (let i = 0; i < N; i++) acc += sumQuat(mul(oursP[i]!, oursQ[i]!));
    consumed = acc;
  },
  oursMulKept: () => {
    for (let i = 0; i < N; i++) oursQuatOut[i] = mul(oursP[i]!, oursQ[i]!);
  },
  threeMul: () => {
    for (let i = 0; i < N; i++) threeQuatOut[i]!.multiplyQuaternions(threeP[i]!, threeQ[i]!);
  },
  glMul: () => {
    for (let i = 0; i < N; i++) glQuat.multiply(glQuatOut[i]!, glP[i]!, glQ[i]!);
  },
  oursRotate: () => {
    let acc = 0;
    for (let i = 0; i < N; i++) acc += sumVec(rotate(oursP[i]!, oursV[i]!));
    consumed = acc;
  },
  oursRotateKept: () => {
    for (let i = 0; i < N; i++) oursVecOut[i] = rotate(oursP[i]!, oursV[i]!);
  },
  // applyQuaternion rotates in place; copying first keeps the inputs fixed, as for the
  // others, at the cost of three stores that land in L1.
  threeRotate: () => {
    for (let i = 0; i < N; i++) threeVecOut[i]!.copy(threeV[i]!).applyQuaternion(threeP[i]!);
  },
  glRotate: () => {
    for (let i = 0; i < N; i++) glVec3.transformQuat(glVecOut[i]!, glV[i]!, glP[i]!);
  },
  oursSlerp: () => {
    let acc = 0;
    for (let i = 0; i < N; i++) acc += sumQuat(slerp(oursP[i]!, oursQ[i]!, T[i]!));
    consumed = acc;
  },
  oursSlerpKept: () => {
    for (let i = 0; i < N; i++) oursQuatOut[i] = slerp(oursP[i]!, oursQ[i]!, T[i]!);
  },
  threeSlerp: () => {
    for (let i = 0; i < N; i++) threeQuatOut[i]!.slerpQuaternions(threeP[i]!, threeQ[i]!, T[i]!);
  },
  glSlerp: () => {
    for (let i = 0; i < N; i++) glQuat.slerp(glQuatOut[i]!, glP[i]!, glQ[i]!, T[i]!);
  },
  oursNlerp: () => {
    let acc = 0;
    for (let i = 0; i < N; i++) acc += sumQuat(nlerp(oursP[i]!, oursQ[i]!, T[i]!));
    consumed = acc;
  },
  oursNlerpKept: () => {
    for (let i = 0; i < N; i++) oursQuatOut[i] = nlerp(oursP[i]!, oursQ[i]!, T[i]!);
  },
  oursFastSlerp: () => {
    let acc = 0;
    for (let i = 0; i < N; i++) acc += sumQuat(fastSlerp(oursP[i]!, oursQ[i]!, T[i]!));
    consumed = acc;
  },
  oursFastSlerpKept: () => {
    for (let i = 0; i < N; i++) oursQuatOut[i] = fastSlerp(oursP[i]!, oursQ[i]!, T[i]!);
  },
  oursSlerpFlat: () => {
    slerpFlat(oursFlatOut, P, Q, T);
  },
  threeSlerpFlat: () => {
    for (let i = 0, j = 0; i < N; i++, j += 4) {
      Quaternion.slerpFlat(threeFlatOutArg, j, threePFlatArg, j, threeQFlatArg, j, T[i]!);
    }
  },
  oursFastSlerpFlat: () => {
    fastSlerpFlat(oursFlatOut, P, Q, T);
  },
  oursNlerpFlat: () => {
    nlerpFlat(oursFlatOut, P, Q, T);
  },
  oursLerpFlat: () => {
    lerpFlat(oursFlatOut, P, Q, T);
  },
};

// ---------------------------------------------------------------------------------------
// Before timing anything: do the competitors compute the same thing on these inputs? A
// ratio between two loops that do different work would be meaningless. The tolerance
// allows for acos against atan2 and different operation orders, nothing more; the inputs
// contain no pair close enough for three's or gl-matrix's small-angle shortcut to differ.

const TOLERANCE = 1e-12;

function check(what: string, diff: number): void {
  if (!(diff <= TOLERANCE)) throw new Error(`${what}: results differ by ${diff}, more than ${TOLERANCE}`);
}

function maxDiffQuat(
  ours: readonly Quat[],
  other: readonly { readonly x: number; readonly y: number; readonly z: number; readonly w: number }[],
): number {
  return Math.max(
    ...indices.map((i) => {
      const a = ours[i]!;
      const b = other[i]!;
      return Math.max(Math.abs(a.w - b.w), Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
    }),
  );
}

function maxDiffVec(
  ours: readonly Vec3[],
  other: readonly { readonly x: number; y: number; z: number }[],
): number {
  return Math.max(
    ...indices.map((i) => {
      const a = ours[i]!;
      const b = other[i]!;
      return Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
    }),
  );
}

/** The consumed loop must have read exactly the results that the kept loop stored. */
function checkConsumed(what: string, loop: () => void, kept: readonly (Quat | Vec3)[]): void {
  loop();
  const expected = kept.reduce((acc, r) => acc + ("w" in r ? sumQuat(r) : sumVec(r)), 0);
  check(`${what}, consumed vs kept`, Math.abs(consumed - expected));
}

const glAsQuat = () => glQuatOut.map((g) => ({ x: g[0]!, y: g[1]!, z: g[2]!, w: g[3]! }));
const flatAsQuat = (a: Float64Array, xyzw: boolean) =>
  indices.map((i) => (xyzw ? quat(a[4 * i + 3]!, a[4 * i]!, a[4 * i + 1]!, a[4 * i + 2]!) : quatAt(a, i)));

run.oursMulKept();
checkConsumed("Mul", run.oursMul, oursQuatOut);
run.threeMul();
run.glMul();
check("mul vs three.js", maxDiffQuat(oursQuatOut, threeQuatOut));
check("mul vs gl-matrix", maxDiffQuat(oursQuatOut, glAsQuat()));

run.oursRotateKept();
checkConsumed("Rotate", run.oursRotate, oursVecOut);
run.threeRotate();
run.glRotate();
check("rotate vs three.js", maxDiffVec(oursVecOut, threeVecOut));
check(
  "rotate vs gl-matrix",
  maxDiffVec(
    oursVecOut,
    glVecOut.map((g) => ({ x: g[0]!, y: g[1]!, z: g[2]! })),
  ),
);

run.oursSlerpKept();
checkConsumed("Slerp", run.oursSlerp, oursQuatOut);
run.threeSlerp();
run.glSlerp();
check("slerp vs three.js", maxDiffQuat(oursQuatOut, threeQuatOut));
check("slerp vs gl-matrix", maxDiffQuat(oursQuatOut, glAsQuat()));
run.oursSlerpFlat();
run.threeSlerpFlat();
check("slerpFlat vs slerp", maxDiffQuat(flatAsQuat(oursFlatOut, false), oursQuatOut));
check(
  "slerpFlat vs three.js slerpFlat",
  maxDiffQuat(flatAsQuat(oursFlatOut, false), flatAsQuat(threeFlatOut, true)),
);

run.oursFastSlerpKept();
checkConsumed("FastSlerp", run.oursFastSlerp, oursQuatOut);
run.oursFastSlerpFlat();
check("fastSlerpFlat vs fastSlerp", maxDiffQuat(flatAsQuat(oursFlatOut, false), oursQuatOut));
run.oursNlerpKept();
checkConsumed("Nlerp", run.oursNlerp, oursQuatOut);
run.oursNlerpFlat();
check("nlerpFlat vs nlerp", maxDiffQuat(flatAsQuat(oursFlatOut, false), oursQuatOut));

// ---------------------------------------------------------------------------------------
// Benchmarks. Within each group, Vitest's own summary compares ops/s; the report below
// compares across groups too.

describe("mul", () => {
  benchOps("ours mul", N, run.oursMul, OPTIONS);
  benchOps("ours mul, kept", N, run.oursMulKept, OPTIONS);
  benchOps("three multiplyQuaternions", N, run.threeMul, OPTIONS);
  benchOps("gl-matrix quat.multiply", N, run.glMul, OPTIONS);
});

describe("rotate", () => {
  benchOps("ours rotate", N, run.oursRotate, OPTIONS);
  benchOps("ours rotate, kept", N, run.oursRotateKept, OPTIONS);
  benchOps("three copy().applyQuaternion", N, run.threeRotate, OPTIONS);
  benchOps("gl-matrix vec3.transformQuat", N, run.glRotate, OPTIONS);
});

describe("value interpolation", () => {
  benchOps("ours slerp", N, run.oursSlerp, OPTIONS);
  benchOps("ours slerp, kept", N, run.oursSlerpKept, OPTIONS);
  benchOps("three slerpQuaternions", N, run.threeSlerp, OPTIONS);
  benchOps("gl-matrix quat.slerp", N, run.glSlerp, OPTIONS);
  benchOps("ours nlerp", N, run.oursNlerp, OPTIONS);
  benchOps("ours fastSlerp", N, run.oursFastSlerp, OPTIONS);
});

describe("batch interpolation", () => {
  benchOps("ours slerpFlat", N, run.oursSlerpFlat, OPTIONS);
  benchOps("three Quaternion.slerpFlat loop", N, run.threeSlerpFlat, OPTIONS);
  benchOps("ours fastSlerpFlat", N, run.oursFastSlerpFlat, OPTIONS);
  benchOps("ours nlerpFlat", N, run.oursNlerpFlat, OPTIONS);
  benchOps("ours lerpFlat", N, run.oursLerpFlat, OPTIONS);
});

const RATIOS: readonly RatioSpec[] = [
  {
    label: "batch: ours slerpFlat / three slerpFlat (time)",
    numerator: "ours slerpFlat",
    denominator: "three Quaternion.slerpFlat loop",
    kind: "atMost",
    target: 1,
  },
  {
    label: "batch: ours slerpFlat / ours fastSlerpFlat (speed-up)",
    numerator: "ours slerpFlat",
    denominator: "ours fastSlerpFlat",
    kind: "atLeast",
    target: 2,
  },
  {
    label: "value: ours mul / three multiplyQuaternions (time)",
    numerator: "ours mul",
    denominator: "three multiplyQuaternions",
    kind: "atMost",
    target: 1.5,
  },
  {
    label: "value: ours rotate / three applyQuaternion (time)",
    numerator: "ours rotate",
    denominator: "three copy().applyQuaternion",
    kind: "atMost",
    target: 1.5,
  },
  {
    label: "value: ours slerp / three slerpQuaternions (time)",
    numerator: "ours slerp",
    denominator: "three slerpQuaternions",
    kind: "atMost",
    target: 1.5,
  },
  {
    label: "value, kept: ours mul / three multiplyQuaternions",
    numerator: "ours mul, kept",
    denominator: "three multiplyQuaternions",
    kind: "info",
  },
  {
    label: "value, kept: ours rotate / three applyQuaternion",
    numerator: "ours rotate, kept",
    denominator: "three copy().applyQuaternion",
    kind: "info",
  },
  {
    label: "value, kept: ours slerp / three slerpQuaternions",
    numerator: "ours slerp, kept",
    denominator: "three slerpQuaternions",
    kind: "info",
  },
  {
    label: "value: ours mul / gl-matrix quat.multiply (time)",
    numerator: "ours mul",
    denominator: "gl-matrix quat.multiply",
    kind: "info",
  },
  {
    label: "value: ours rotate / gl-matrix transformQuat (time)",
    numerator: "ours rotate",
    denominator: "gl-matrix vec3.transformQuat",
    kind: "info",
  },
  {
    label: "value: ours slerp / gl-matrix quat.slerp (time)",
    numerator: "ours slerp",
    denominator: "gl-matrix quat.slerp",
    kind: "info",
  },
  {
    label: "value: ours slerp / ours fastSlerp (speed-up)",
    numerator: "ours slerp",
    denominator: "ours fastSlerp",
    kind: "info",
  },
  {
    label: "value vs batch: ours slerp / ours slerpFlat",
    numerator: "ours slerp",
    denominator: "ours slerpFlat",
    kind: "info",
  },
];

// Vitest parses the hook's source for fixtures and insists that the first parameter (the
// context) be destructured; the suite, which holds the results, is the second.
// eslint-disable-next-line no-empty-pattern
afterAll(({}, file) => {
  const rows = collectRows(file);
  // Reading every output keeps the stores above observable to the very end.
  let checksum = consumed;
  for (let i = 0; i < N; i++) {
    checksum += oursQuatOut[i]!.w + oursVecOut[i]!.x + threeQuatOut[i]!.w + threeVecOut[i]!.x;
    checksum += glQuatOut[i]![3]! + glVecOut[i]![0]! + oursFlatOut[4 * i]! + threeFlatOut[4 * i + 3]!;
  }
  console.log(
    [
      "",
      `ns per operation (${N} operations per timed iteration, seed ${SEED}; ns/op from the mean, median alongside)`,
      "",
      formatTable(rows),
      "",
      "Ratios (same run; ± is this run's sampling error only)",
      "",
      formatRatios(rows, RATIOS),
      "",
      `(checksum ${checksum.toFixed(6)})`,
      "",
    ].join("\n"),
  );
});

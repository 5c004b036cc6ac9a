/**
 * "Copy as code": a widget's rotations as code for the tools the students meet next. Pure
 * (no DOM): one module writes every snippet from rotation values held in the course's own
 * convention (w first, right-handed, y up), converting at the edge with src/math/convention,
 * so the five snippets cannot disagree about what the rotation is.
 *
 * Each snippet says its convention in a comment, gives every rotation as the tool's
 * quaternion and then again as the tool's Euler angles (R's package has no Euler order to trust:
 * it gets the axis and angle its mis.axis/mis.angle print instead), and writes a slerp or a
 * product with the tool's own call, naming the rotations already written when it can.
 * tests/widgets/kit/code.test.ts runs the three.js and gl-matrix snippets against the real
 * packages and checks the others against their manuals' worked examples.
 */
import type { Quat } from "../../math/quat";
import { mul, toAxisAngle } from "../../math/quat";
import { slerp } from "../../math/interpolate";
import type { AxisAngles } from "../../math/convention";
import { PRESETS, quatToAxes, toEulerOrder } from "../../math/convention";
import { CODE } from "./strings";

export type CodeTarget = "three" | "unity" | "r" | "gl-matrix" | "scipy";
export const CODE_TARGETS: readonly CodeTarget[] = ["three", "unity", "r", "gl-matrix", "scipy"];

export interface CodeRotation {
  /** The variable's name in the snippet, e.g. "q": letters, digits and _ only. */
  readonly name: string;
  /**
   * The rotation, in the course's convention. With `slerp` or `product` it is the first
   * operand, and the variable holds the result.
   */
  readonly q: Quat;
  /** The variable is slerp(q, to; t), the short way round as every one of the five tools goes. */
  readonly slerp?: { readonly to: Quat; readonly t: number };
  /** The variable is the Hamilton product q · by (by acts first). */
  readonly product?: { readonly by: Quat };
}

/**
 * 15 significant digits: every double then differs from its text by under 1e-15 relative,
 * well inside the 1e-12 the tests ask; 17 would print rounding noise (0.7071067811865476).
 * A |value| below 1e-15 is rounding noise of a zero and written 0, and never "-0".
 */
export function codeNumber(n: number): string {
  if (!Number.isFinite(n)) throw new RangeError(`not a finite number: ${String(n)}`);
  const r = Math.abs(n) < 1e-15 ? 0 : Number(n.toPrecision(15));
  return r === 0 ? "0" : String(r);
}

const DEG = 180 / Math.PI;

function degrees(a: number): string {
  return codeNumber(a * DEG);
}

function sameQuat(a: Quat, b: Quat): boolean {
  return a.w === b.w && a.x === b.x && a.y === b.y && a.z === b.z;
}

/**
 * Tolerance 0: the angles must rebuild the rotation exactly; a widget's lock tolerance would
 * set the last angle to 0 up to 1e-9 from the lock, and move the rotation by as much.
 */
function eulerOf(q: Quat, axes: "course" | "unity"): AxisAngles {
  const order = axes === "unity" ? PRESETS.unity.euler : "YXZ";
  return toEulerOrder(quatToAxes(q, axes), order, 0).angles;
}

/** How one tool writes each kind of line. */
interface Writer {
  readonly header: readonly string[];
  /** A rotation given by its quaternion, already in the tool's axes. */
  quat(name: string, q: Quat): string;
  /** The line after every rotation: the same one as Euler angles (R: its axis and angle). */
  extra(name: string, q: Quat): string;
  /** Said once, before the Euler lines: the order and the units. */
  readonly extraNote: string;
  slerp(name: string, from: string, to: string, t: number): string;
  product(name: string, left: string, right: string): string;
  /** An operand not written before, inline. */
  literal(q: Quat): string;
  readonly axes: "course" | "unity";
}

const n4 = (...v: number[]): string => v.map(codeNumber).join(", ");
const f4 = (...v: number[]): string => v.map((x) => `${codeNumber(x)}f`).join(", ");

const THREE: Writer = {
  axes: "course",
  header: [`// ${CODE.convention.three}`, 'import * as THREE from "three";'],
  quat: (name, q) => `const ${name} = ${THREE.literal(q)};`,
  extraNote: `// ${CODE.eulerThree}`,
  extra: (name, q) => {
    const e = eulerOf(q, "course");
    return `const ${name}Euler = new THREE.Euler(${n4(e.x, e.y, e.z)}, 'YXZ');`;
  },
  slerp: (name, from, to, t) =>
    `const ${name} = new THREE.Quaternion().slerpQuaternions(${from}, ${to}, ${codeNumber(t)});`,
  product: (name, l, r) => `const ${name} = new THREE.Quaternion().multiplyQuaternions(${l}, ${r});`,
  literal: (q) => `new THREE.Quaternion(${n4(q.x, q.y, q.z, q.w)})`,
};

const UNITY: Writer = {
  axes: "unity",
  header: [`// ${CODE.convention.unity}`, "using UnityEngine;"],
  quat: (name, q) => `Quaternion ${name} = ${UNITY.literal(q)};`,
  extraNote: `// ${CODE.eulerUnity}`,
  extra: (name, q) => {
    const e = eulerOf(q, "unity");
    return `Quaternion ${name}Euler = Quaternion.Euler(${[e.x, e.y, e.z].map((a) => `${degrees(a)}f`).join(", ")});`;
  },
  slerp: (name, from, to, t) => `Quaternion ${name} = Quaternion.Slerp(${from}, ${to}, ${codeNumber(t)}f);`,
  product: (name, l, r) => `Quaternion ${name} = ${l} * ${r};`,
  literal: (q) => `new Quaternion(${f4(q.x, q.y, q.z, q.w)})`,
};

/** The angle and axis of q as mis.angle and mis.axis print them: the angle in [0, π]. */
function misOf(q: Quat): { angle: number; axis: string } {
  const a = toAxisAngle(q.w < 0 ? { w: -q.w, x: -q.x, y: -q.y, z: -q.z } : q);
  return { angle: a.angle, axis: n4(a.axis.x, a.axis.y, a.axis.z) };
}

const R: Writer = {
  axes: "course",
  header: [`# ${CODE.convention.r}`, "library(rotations)"],
  quat: (name, q) => `${name} <- ${R.literal(q)}`,
  extraNote: `# ${CODE.misR}`,
  extra: (name, q) => {
    const m = misOf(q);
    return `mis.angle(${name}); mis.axis(${name})   # ${codeNumber(m.angle)}; ${m.axis}`;
  },
  // The package has no slerp: the value at t is written out, computed here.
  slerp: () => "",
  // In `rotations`, A + B is "A, then B": the Hamilton product B A (the slides' erratum).
  product: (name, l, r) => `${name} <- ${r} + ${l}   # ${CODE.productR(l, r)}`,
  literal: (q) => `as.Q4(c(${n4(q.w, q.x, q.y, q.z)}))`,
};

const GL_MATRIX: Writer = {
  axes: "course",
  header: [`// ${CODE.convention.glMatrix}`, `// ${CODE.float32}`, 'import { quat } from "gl-matrix";'],
  quat: (name, q) => `const ${name} = ${GL_MATRIX.literal(q)};`,
  extraNote: `// ${CODE.eulerGlMatrix}`,
  extra: (name, q) => {
    const e = eulerOf(q, "course");
    return `const ${name}Euler = quat.fromEuler(quat.create(), ${[e.x, e.y, e.z].map(degrees).join(", ")}, "yxz");`;
  },
  slerp: (name, from, to, t) =>
    `const ${name} = quat.slerp(quat.create(), ${from}, ${to}, ${codeNumber(t)});`,
  product: (name, l, r) => `const ${name} = quat.multiply(quat.create(), ${l}, ${r});`,
  literal: (q) => `quat.fromValues(${n4(q.x, q.y, q.z, q.w)})`,
};

const SCIPY: Writer = {
  axes: "course",
  header: [`# ${CODE.convention.scipy}`, "from scipy.spatial.transform import Rotation, Slerp"],
  quat: (name, q) => `${name} = ${SCIPY.literal(q)}`,
  extraNote: `# ${CODE.eulerScipy}`,
  extra: (name, q) => {
    const e = eulerOf(q, "course");
    return `${name}_euler = Rotation.from_euler('YXZ', [${[e.y, e.x, e.z].map(degrees).join(", ")}], degrees=True)`;
  },
  slerp: (name, from, to, t) =>
    `${name} = Slerp([0, 1], Rotation.concatenate([${from}, ${to}]))(${codeNumber(t)})`,
  // r1 * r2 applies r2 first: the Hamilton product q1 q2.
  product: (name, l, r) => `${name} = ${l} * ${r}`,
  literal: (q) => `Rotation.from_quat([${n4(q.x, q.y, q.z, q.w)}])`,
};

const WRITERS: Readonly<Record<CodeTarget, Writer>> = {
  three: THREE,
  unity: UNITY,
  r: R,
  "gl-matrix": GL_MATRIX,
  scipy: SCIPY,
};

/** The rotations as code for `target`, one statement (and its Euler line) per rotation. */
export function codeFor(target: CodeTarget, rotations: readonly CodeRotation[]): string {
  const w = WRITERS[target];
  const toAxes = (q: Quat): Quat => quatToAxes(q, w.axes);
  const written: { name: string; q: Quat }[] = [];
  const operand = (q: Quat): string => written.find((r) => sameQuat(r.q, q))?.name ?? w.literal(toAxes(q));
  const lines = [...w.header];
  // Every rotation's Euler line comes after all the quaternions, under one note.
  const extras: string[] = [];
  for (const r of rotations) {
    let value = r.q;
    if (r.slerp) {
      const { to, t } = r.slerp;
      value = slerp(r.q, to, t);
      const line = w.slerp(r.name, operand(r.q), operand(to), t);
      lines.push(line !== "" ? line : `${w.quat(r.name, toAxes(value))}   # ${CODE.slerpAt(codeNumber(t))}`);
    } else if (r.product) {
      value = mul(r.q, r.product.by);
      lines.push(w.product(r.name, operand(r.q), operand(r.product.by)));
    } else {
      lines.push(w.quat(r.name, toAxes(r.q)));
    }
    extras.push(w.extra(r.name, value));
    written.push({ name: r.name, q: value });
  }
  if (extras.length > 0) lines.push(w.extraNote, ...extras);
  return `${lines.join("\n")}\n`;
}

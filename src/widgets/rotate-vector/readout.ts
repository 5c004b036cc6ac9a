/**
 * What <rotate-vector> computes and says, without the DOM: p′ = q p q⁻¹ as its two
 * products, with p the pure quaternion (0, p), and beside them the slides' q p q*, which
 * for a non-unit q also scales by |q|². Pure, so that the build typesets the starting
 * readout and unit tests check it. Every number is src/math's; degrees appear only here,
 * at the edge the student sees.
 */
import type { StepPosition } from "../base";
import type { Quat } from "../../math/quat";
import { conj, inverse, isFiniteQuat, mul, normSq, pure, toAxisAngle, vectorPart } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { parseQuatIn, parseVecIn } from "../kit/convention";
import {
  inOrder,
  MINUS,
  RAD_PER_DEG,
  showAngle,
  showNumber,
  showQuat,
  showRounded,
  showVec,
  texNumber,
} from "../kit/format";

/**
 * |q|² this close to 1 counts as a unit quaternion: (√2/2, 0, 0, √2/2) typed exactly is
 * 1 + 4e-16 in doubles, while 0.7071 typed by hand is 1 − 2e-5 and should be called what it
 * is, a quaternion slightly short of unit.
 */
export const UNIT_TOLERANCE = 1e-12;
/**
 * A w smaller than this times |q||p| is the rounding of the products (a few ulps, ~1e-16
 * relative), not a value: it is said to be 0 "up to rounding".
 */
export const ROUNDING = 1e-12;
/**
 * Components beyond this are refused: |q|²|p| must stay a drawable, readable number, and
 * 1e6 still leaves the products far from overflow.
 */
export const MAX_COMPONENT = 1e6;

export type Step = 0 | 1 | 2;
export const STEPS: readonly { readonly step: Step; readonly label: string }[] = [
  { step: 0, label: "p as (0, p)" },
  { step: 1, label: "Step 1: q p" },
  { step: 2, label: "Step 2: (q p) q⁻¹" },
];

/** Where the shown step is in the clicker's steps: two of them, to q p and to (q p) q⁻¹. */
export function stepShownPosition(step: Step): StepPosition {
  return { at: step, of: STEPS.length - 1 };
}

/** The next step in `direction`, or undefined past either end (the presentation then moves on). */
export function nextStep(step: Step, direction: 1 | -1): Step | undefined {
  const n = step + direction;
  return n === 0 || n === 1 || n === 2 ? n : undefined;
}

export interface RotateVectorState {
  readonly q: Quat;
  readonly p: Vec3;
  /** (0, p): the vector as a pure quaternion. */
  readonly pQuat: Quat;
  /** The first product, in general a full quaternion (w ≠ 0). */
  readonly qp: Quat;
  readonly qInverse: Quat;
  /** The second product (q p) q⁻¹ = (0, p′), w zero up to rounding. */
  readonly result: Quat;
  readonly qConj: Quat;
  /** (q p) q*: for a non-unit q, |q|² times the rotated p. */
  readonly resultConj: Quat;
  readonly normSq: number;
  readonly unit: boolean;
  /** The unit axis of q; undefined when q has no vector part, and so no axis. */
  readonly axis: Vec3 | undefined;
  /** The rotation angle of q, radians in [0, 2π]. */
  readonly angle: number;
}

/** Why q cannot be used in q p q⁻¹, in words; undefined when it can. */
export function quatProblem(q: Quat): string | undefined {
  if (!isFiniteQuat(q)) return "every component must be a finite number";
  const big = Math.max(Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
  if (big > MAX_COMPONENT) return `keep each component within ±${MAX_COMPONENT.toLocaleString("en")}`;
  if (big === 0) return "q = 0 has no inverse, so q p q⁻¹ is not defined: give a non-zero q";
  return undefined;
}

/** Why p cannot be turned, in words; undefined when it can. */
export function vectorProblem(p: Vec3): string | undefined {
  if (!V.isFiniteVec3(p)) return "every component must be a finite number";
  const big = Math.max(Math.abs(p.x), Math.abs(p.y), Math.abs(p.z));
  if (big > MAX_COMPONENT) return `keep each component within ±${MAX_COMPONENT.toLocaleString("en")}`;
  return undefined;
}

/** q, or p, that passes its check: a quaternion or vector that cannot be used is refused in words. */
function usable<T>(parse: (text: string) => T, problem: (v: T) => string | undefined): (text: string) => T {
  return (text) => {
    const v = parse(text);
    const why = problem(v);
    if (why !== undefined) throw new RangeError(why);
    return v;
  };
}

/** A typed q: parsed, and refused with the reason when q p q⁻¹ cannot use it. */
export const parseUsableQuat = usable((text) => parseQuatIn(text), quatProblem);
/** A typed p: parsed, and refused with the reason when it cannot be turned. */
export const parseUsableVec = usable((text) => parseVecIn(text), vectorProblem);

/** The two products of q p q⁻¹ and the one of q p q*. q must pass quatProblem. */
export function stateOf(q: Quat, p: Vec3): RotateVectorState {
  const pQuat = pure(p);
  const qp = mul(q, pQuat);
  const qInverse = inverse(q);
  const qConj = conj(q);
  const n = normSq(q);
  const hasAxis = q.x !== 0 || q.y !== 0 || q.z !== 0;
  const { axis, angle } = toAxisAngle(q);
  return {
    q,
    p,
    pQuat,
    qp,
    qInverse,
    result: mul(qp, qInverse),
    qConj,
    resultConj: mul(qp, qConj),
    normSq: n,
    unit: Math.abs(n - 1) <= UNIT_TOLERANCE,
    axis: hasAxis ? axis : undefined,
    angle,
  };
}

/** p′ = q p q⁻¹, the vector part of the second product. */
export function rotated(s: RotateVectorState): Vec3 {
  return vectorPart(s.result);
}

/** The slides' q p q*, as a vector. */
export function rotatedByConjugate(s: RotateVectorState): Vec3 {
  return vectorPart(s.resultConj);
}

/** What counts as 0 for a w of these products: rounding, relative to |q|²|p|. */
function roundingBound(s: RotateVectorState): number {
  return ROUNDING * Math.max(1, s.normSq) * Math.max(1, V.length(s.p));
}

export function isZeroW(s: RotateVectorState, w: number): boolean {
  return Math.abs(w) <= roundingBound(s);
}

/* ------------------------------------------------------------ numbers */

/**
 * |q|² as a scale factor: four decimals, or as many digits as it takes to show that it is
 * not 1 (0.99998, not 1.0000) or not 0.
 */
export function showScale(n: number): string {
  const fixed = n
    .toFixed(4)
    .replace(/(\.\d*?)0+$/u, "$1")
    .replace(/\.$/u, "");
  const hides = (fixed === "1" && Math.abs(n - 1) > UNIT_TOLERANCE) || (fixed === "0" && n !== 0);
  const t = hides ? String(Number(n.toPrecision(6))) : fixed;
  return t.replace("-", MINUS);
}

/** In the formula, trailing zeros go (0.5, not 0.5000): the typeset lines must fit a phone. */
/** A quaternion of TeX parts w and v, in the order readouts write: "(0,\ 1, 0, 0)" or "(1, 0, 0,\ 0)". */
const partsTex = (w: string, v: Vec3): string => {
  const rest = [v.x, v.y, v.z].map((c) => texNumber(c)).join(", ");
  return inOrder({ w: "w", x: "x", y: "y", z: "z" })[0] === "w" ? `(${w},\\ ${rest})` : `(${rest},\\ ${w})`;
};
/** For the sentences a reader sees: "(0, 1, 0)", trimmed as in the formula, with a true minus. */
const shortNumber = (n: number): string => showRounded(n).text;
const vecShort = (v: Vec3): string => `(${[v.x, v.y, v.z].map(shortNumber).join(", ")})`;

/** A tiny double in words: "5.6e−17". */
function showTiny(n: number): string {
  return n.toExponential(1).replace("e+", "e").replaceAll("-", MINUS);
}

/* ------------------------------------------------------------ the readout */

export type LineName =
  | "q"
  | "norm"
  | "axis"
  | "p"
  | "p-quat"
  | "qp"
  | "w-middle"
  | "q-inverse"
  | "second"
  | "result"
  | "w-result"
  | "conjugate"
  | "scale";

export interface ReadoutLine {
  readonly name: LineName;
  readonly text: string;
}

function wResultText(s: RotateVectorState): string {
  const w = s.result.w;
  if (w === 0) return `w of (q p) q⁻¹ = ${showNumber(0)}, exactly: back in 3D`;
  if (isZeroW(s, w))
    return `w of (q p) q⁻¹ = ${showNumber(0)} up to rounding (the computed double is ${showTiny(w)}): back in 3D`;
  return `w of (q p) q⁻¹ = ${showNumber(w)}`;
}

function wMiddleText(s: RotateVectorState): string {
  const w = s.qp.w;
  if (isZeroW(s, w))
    return `w of q p = ${showNumber(0)}: p is perpendicular to the axis of q, so q p stays pure`;
  return `w of q p = ${showNumber(w)}, not zero: q p is a full quaternion, out in the fourth dimension`;
}

/** The rotation q stands for, in degrees: "90° about (0, 0, 1)". */
export function rotationText(s: RotateVectorState): string {
  if (!s.axis) return "q turns by 0°: it has no vector part, so no axis";
  return `q turns by ${showAngle(Number((s.angle / RAD_PER_DEG).toFixed(4)))} about ${showVec(s.axis)}`;
}

/** The comparison of q p q⁻¹ and q p q*, in one sentence. */
export function compareText(s: RotateVectorState): string {
  if (s.unit)
    return "q is a unit quaternion (|q|² = 1), so q⁻¹ = q* and q p q* gives the same p′ as q p q⁻¹.";
  const k = showScale(s.normSq);
  return (
    `|q|² = ${k}: q p q⁻¹ = ${vecShort(rotated(s))} keeps the length of p (${shortNumber(V.length(s.p))}), ` +
    `while the slides' q p q* = ${vecShort(rotatedByConjugate(s))} is that vector scaled by |q|² = ${k} ` +
    `(length ${shortNumber(V.length(rotatedByConjugate(s)))}).`
  );
}

export function readoutLines(s: RotateVectorState): ReadoutLine[] {
  return [
    { name: "q", text: `q = ${showQuat(s.q)}` },
    { name: "norm", text: `|q|² = ${showScale(s.normSq)}` },
    { name: "axis", text: rotationText(s) },
    { name: "p", text: `p = ${showVec(s.p)}` },
    { name: "p-quat", text: `p as a pure quaternion (0, p) = ${showQuat(s.pQuat)}` },
    { name: "qp", text: `first product q p = ${showQuat(s.qp)}` },
    { name: "w-middle", text: wMiddleText(s) },
    { name: "q-inverse", text: `q⁻¹ = ${showQuat(s.qInverse)}` },
    { name: "second", text: `second product (q p) q⁻¹ = ${showQuat(s.result)}` },
    { name: "result", text: `p′ = ${showVec(rotated(s))}` },
    { name: "w-result", text: wResultText(s) },
    { name: "conjugate", text: `q p q* = ${showVec(rotatedByConjugate(s))}` },
    { name: "scale", text: compareText(s) },
  ];
}

/** What the step shows, in one or two sentences under the formula. */
export function stepNote(s: RotateVectorState, step: Step): string {
  switch (step) {
    case 0:
      return "p becomes the pure quaternion (0, p): its w is 0. Step 1 multiplies it by q from the left.";
    case 1:
      return isZeroW(s, s.qp.w)
        ? "Here q p has w = 0: p is perpendicular to the axis of q, so the first product stays pure. Tilt p towards the axis (try p = (1, 0, 1)) and w leaves 0: that is the slides' excursion into the fourth dimension."
        : `q p has w = ${shortNumber(s.qp.w)}, not 0: the first product turns p halfway and out into the fourth dimension. Step 2 brings it back.`;
    case 2:
      return `(q p) q⁻¹ has w = 0${s.result.w === 0 ? "" : " (up to rounding)"}: the second product turns the rest of the way and back into 3D: p′ = ${vecShort(rotated(s))}.`;
  }
}

/** The numbers of the steps so far, typeset: each step adds its lines, w of each product marked. */
export function readoutTex(s: RotateVectorState, step: Step): string {
  const q = inOrder(s.q)
    .map((c) => texNumber(c))
    .join(", ");
  const lines = [`q &= (${q})`, `|q|^2 &= ${showScale(s.normSq).replace(MINUS, "-")}`];
  lines.push(`(0, \\mathbf p) &= ${partsTex("0", s.p)}`);
  const marked = (w: number, zero: boolean, rest: Vec3): string =>
    partsTex(`\\underbrace{${zero ? "0" : texNumber(w)}}_{w\\,${zero ? "=" : "\\ne"}\\,0}`, rest);
  if (step >= 1) {
    lines.push(`q\\,\\mathbf p &= ${marked(s.qp.w, isZeroW(s, s.qp.w), vectorPart(s.qp))}`);
  }
  if (step >= 2) {
    const inv = inOrder(s.qInverse)
      .map((c) => texNumber(c))
      .join(", ");
    lines.push(`q^{-1} &= (${inv})`);
    lines.push(`(q\\,\\mathbf p)\\,q^{-1} &= ${marked(s.result.w, isZeroW(s, s.result.w), rotated(s))}`);
    if (!s.unit) {
      const k = showScale(s.normSq).replace(MINUS, "-");
      lines.push(`(q\\,\\mathbf p)\\,q^{*} &= ${partsTex("0", rotatedByConjugate(s))}`);
      lines.push(`&= ${k}\\,(q\\,\\mathbf p)\\,q^{-1}`);
    }
  }
  return `\\begin{aligned} ${lines.join(" \\\\ ")} \\end{aligned}`;
}

/** The live readout of `step`: its formula typeset, and the same lines in words. */
export function stepReadout(s: RotateVectorState, step: Step): { tex: string; text: string } {
  const shown: readonly LineName[] =
    step === 0
      ? ["q", "p-quat"]
      : step === 1
        ? ["q", "p-quat", "qp"]
        : ["q", "p-quat", "qp", "q-inverse", "second"];
  return {
    tex: readoutTex(s, step),
    text: readoutLines(s)
      .filter((l) => shown.includes(l.name))
      .map((l) => l.text)
      .join("; "),
  };
}

/** The state in a sentence, for the live status. */
export function describeState(s: RotateVectorState, step: Step): string {
  const base = `p = ${showVec(s.p)} turned by q = ${showQuat(s.q)}: p′ = q p q⁻¹ = ${showVec(rotated(s))}.`;
  const shown =
    step === 0
      ? ""
      : step === 1
        ? ` Step 1: q p = ${showQuat(s.qp)}, ${wMiddleText(s)}.`
        : ` Step 2: (q p) q⁻¹ = ${showQuat(s.result)}, ${wResultText(s)}.`;
  const scale = s.unit
    ? ""
    : ` q p q* = ${showVec(rotatedByConjugate(s))}, scaled by |q|² = ${showScale(s.normSq)}.`;
  return `${base}${shown}${scale}`;
}

/** Rounds a vector for the URL: four decimals, as the readout shows it. */
export function roundVec(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 1e4) / 1e4 + 0;
  return V.vec3(r(v.x), r(v.y), r(v.z));
}

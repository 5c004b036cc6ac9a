/**
 * What <compose-order> says, without the DOM: the factors, the two products with their
 * axes and angles, and the orientation of each plane at s, as text (for screen readers
 * and the tests) and as TeX (for the eye). Pure, so that the build typesets the starting
 * readout. The math is src/math and ./compose; degrees appear only here, at the edge the
 * student sees.
 */
import type { ExactQuat } from "../../math/exact";
import { E1, eEquals, eqMul, eqNormSq, eToTex } from "../../math/exact";
import { parseQuat, parseQuatExact } from "../../math/parse";
import { parseQuatIn } from "../kit/convention";
import type { Quat } from "../../math/quat";
import { isFiniteQuat, mul, norm, normalize, toAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import {
  inOrder,
  MINUS,
  RAD_PER_DEG,
  showNumber,
  showQuat,
  showRounded,
  showVec,
  texNumber,
} from "../kit/format";
import type { AxisLine, Frame, Product, Stage } from "./compose";
import { axisLines, clampS, composeAt, products, stageAt } from "./compose";

/**
 * |q| this close to 1 counts as unit: a quaternion typed to four decimals, such as
 * (0.7071, 0, 0, 0.7071), is off by about 1e-5, and nobody should be told to normalize it.
 */
const UNIT_SLACK = 2e-4;

/** An angle in radians as degrees to at most four decimals, trailing zeros dropped: 120°, 109.4712°. */
function degreesText(radians: number): string {
  return `${showRounded(radians / RAD_PER_DEG).text}°`;
}

function texDegrees(radians: number): string {
  return `${texNumber(radians / RAD_PER_DEG)}^\\circ`;
}

/* ------------------------------------------------------------ typed input */

export type QuatInput =
  | { readonly ok: true; readonly q: Quat; readonly note: string }
  | { readonly ok: false; readonly message: string };

/**
 * A quaternion as the student typed it, judged as a rotation. A non-unit one is accepted
 * and used normalized, with a note saying so: q p q⁻¹ is the same rotation for every
 * non-zero multiple of q (the scale cancels against the inverse), so dividing by |q|
 * changes nothing the planes show, and refusing would only make the student do the
 * division by hand. Zero has no inverse and is no rotation: refused, as is a typo.
 */
export function readQuatInput(name: string, text: string): QuatInput {
  let q: Quat;
  try {
    q = parseQuatIn(text);
  } catch (e) {
    return {
      ok: false,
      message: `${name} is not a quaternion: ${e instanceof Error ? e.message : "give w, x, y, z"}.`,
    };
  }
  const judged = judge(name, q);
  return judged.unit ? { ok: true, q, note: judged.note } : { ok: false, message: judged.note };
}

/** The rotation a quaternion stands for: its unit multiple, and a note when that is not q itself. */
export function judge(name: string, q: Quat): { unit: Quat | undefined; note: string } {
  const n = isFiniteQuat(q) ? norm(q) : NaN;
  if (!(n > 0) || !Number.isFinite(n)) {
    return {
      unit: undefined,
      note: `${name} = 0 is no rotation (it has no inverse): give a non-zero quaternion.`,
    };
  }
  const unit = normalize(q);
  if (Math.abs(n - 1) <= UNIT_SLACK) return { unit, note: "" };
  return {
    unit,
    note: `|${name}| = ${showNumber(n)}, not 1: using ${name}/|${name}| = ${showQuat(unit)}, the same rotation (q p q⁻¹ cancels the scale).`,
  };
}

/**
 * The exact form of a unit quaternion as typed ("√2/2, 0, 0, √2/2"), for display without
 * rounding; undefined for decimals (0.7071 is a rounded value, not 7071/10000), for what
 * ../../math/exact cannot hold, and for a non-unit input, which is shown normalized.
 */
export function exactUnit(text: string): ExactQuat | undefined {
  if (/\d\.|\.\d/u.test(text)) return undefined;
  try {
    const e = parseQuatExact(text);
    return e && eEquals(eqNormSq(e), E1) ? e : undefined;
  } catch {
    // A text that does not parse has no exact form; the field says why.
    return undefined;
  }
}

/* ------------------------------------------------------------ the state */

export interface Rotation {
  readonly q: Quat;
  /** Unit axis; undefined for the identity. */
  readonly axis: Vec3 | undefined;
  /** Radians, in [0, 2π]. */
  readonly angle: number;
  readonly exact: ExactQuat | undefined;
}

function rotationOf(q: Quat, exact: ExactQuat | undefined): Rotation {
  const { axis, angle } = toAxisAngle(q);
  return { q, axis: angle === 0 ? undefined : axis, angle, exact };
}

export type Side = "left" | "right";

export interface ViewState {
  readonly side: Side;
  readonly product: Product;
  /** The factors' names in the order written: ["q_2", "q_1"] for q2 q1. */
  readonly names: readonly [string, string];
  readonly result: Rotation;
  readonly now: Quat;
  readonly stage: Stage;
  readonly axes: readonly [AxisLine, AxisLine];
}

export interface ComposeState {
  readonly q1: Rotation;
  readonly q2: Rotation;
  readonly frame: Frame;
  readonly s: number;
  readonly left: ViewState;
  readonly right: ViewState;
}

/**
 * Everything shown, from the unit factors and (when they have one) their exact forms.
 * The left view is q2 q1, the right q1 q2, in both readings.
 */
export function composeState(
  q1: Quat,
  q2: Quat,
  frame: Frame,
  s: number,
  exact: { readonly q1?: ExactQuat | undefined; readonly q2?: ExactQuat | undefined } = {},
): ComposeState {
  const c = clampS(s);
  const both = products(q1, q2);
  const e1 = exact.q1;
  const e2 = exact.q2;
  const view = (side: Side): ViewState => {
    const product = both[side];
    const names: readonly [string, string] = side === "left" ? ["q_2", "q_1"] : ["q_1", "q_2"];
    const ex = e1 && e2 ? (side === "left" ? eqMul(e2, e1) : eqMul(e1, e2)) : undefined;
    return {
      side,
      product,
      names,
      result: rotationOf(mul(product.left, product.right), ex),
      now: composeAt(product, frame, c),
      stage: stageAt(frame, c),
      axes: axisLines(product, frame, c),
    };
  };
  return {
    q1: rotationOf(q1, e1),
    q2: rotationOf(q2, e2),
    frame,
    s: c,
    left: view("left"),
    right: view("right"),
  };
}

/** Reads the state straight from attribute texts: what the build prerenders. */
export function stateFromTexts(q1Text: string, q2Text: string, frame: Frame, s: number): ComposeState {
  const unit = (name: string, text: string): Quat => judge(name, parseQuat(text)).unit ?? IDENTITY_Q;
  return composeState(unit("q₁", q1Text), unit("q₂", q2Text), frame, s, {
    q1: exactUnit(q1Text),
    q2: exactUnit(q2Text),
  });
}

const IDENTITY_Q: Quat = Object.freeze({ w: 1, x: 0, y: 0, z: 0 });

/* ------------------------------------------------------------ words */

const SUB: Readonly<Record<string, string>> = { q_1: "q₁", q_2: "q₂" };

function word(texName: string): string {
  return SUB[texName] ?? texName;
}

/** "z" for the z axis, "−y" for −y, undefined for any other direction. */
function coordinateName(v: Vec3): string | undefined {
  const names = [
    ["x", v.x],
    ["y", v.y],
    ["z", v.z],
  ] as const;
  // A readout rounded to four decimals shows exactly ±1 and two zeros: that is what is meant.
  const on = names.filter(([, c]) => Math.abs(Math.abs(c) - 1) < 5e-5);
  const off = names.filter(([, c]) => Math.abs(c) < 5e-5);
  if (on.length !== 1 || off.length !== 2) return undefined;
  const [name, c] = on[0]!;
  return c < 0 ? `${MINUS}${name}` : name;
}

function aboutWorld(axis: Vec3): string {
  const c = coordinateName(axis);
  return c === undefined ? `the world axis ${showVec(axis)}` : `the world ${c} axis`;
}

/** Which turn comes first, in words, for a view's product under a reading. */
export function orderWords(v: ViewState, frame: Frame): string {
  const [a, b] = v.names.map(word) as [string, string];
  return frame === "world"
    ? `${b} first, then ${a}, both about the world axes`
    : `${a} first, then ${b} about the plane's own axes`;
}

export interface ReadoutLine {
  readonly name:
    "q1" | "q2" | "left" | "right" | "frame" | "s" | "left-now" | "right-now" | "left-step" | "right-step";
  readonly text: string;
}

function rotationWords(r: Rotation): string {
  if (!r.axis) return "no turn (the identity)";
  const exact = axisExact(r.axis);
  return `${degreesText(r.angle)} about ${showVec(r.axis)}${exact ? ` = ${exact.text}` : ""}`;
}

function stepWords(v: ViewState): string {
  const line = v.axes.find((a) => a.active);
  const name = word(v.names[line?.factor === "left" ? 0 : 1]);
  if (!line?.direction) return `${name} is the identity: nothing turns`;
  const of = `${degreesText(line.done)} of ${degreesText(line.angle)}`;
  if (!line.attached) return `${name} about ${aboutWorld(line.direction)}, ${of}`;
  const own = v.product.right;
  const body = toAxisAngle(own).axis;
  const c = coordinateName(body);
  const ownName = c === undefined ? `own axis ${showVec(body)}` : `own ${c} axis`;
  return `${name} about the plane's ${ownName}, in the world now ${showVec(line.direction)}, ${of}`;
}

function stageWords(s: number): string {
  if (s === 0) return "nothing turned yet";
  if (s === 1) return "the first turn done";
  if (s === 2) return "both turns done";
  const pct = hundredths(s <= 1 ? s : s - 1);
  return s < 1 ? `the first turn, ${pct}% done` : `the first turn done, the second ${pct}% done`;
}

/**
 * s to hundredths, rounded down: while Play runs, "2.00" (and "100%") must mean done, not
 * 1.996. The 1e-6 keeps a scrubber value such as 0.29 (28.999… hundredths) at 0.29.
 */
function hundredths(x: number): number {
  return Math.floor(x * 100 + 1e-6);
}

export function showS(s: number): string {
  return (hundredths(s) / 100).toFixed(2);
}

export function frameWords(frame: Frame): string {
  return frame === "world" ? "turns about the world axes" : "turns about the plane's own axes";
}

export function readoutLines(st: ComposeState): ReadoutLine[] {
  return [
    { name: "q1", text: `q₁ = ${showQuat(st.q1.q)}: ${rotationWords(st.q1)}` },
    { name: "q2", text: `q₂ = ${showQuat(st.q2.q)}: ${rotationWords(st.q2)}` },
    { name: "left", text: `Left, q₂ q₁ = ${showQuat(st.left.result.q)}: ${rotationWords(st.left.result)}` },
    {
      name: "right",
      text: `Right, q₁ q₂ = ${showQuat(st.right.result.q)}: ${rotationWords(st.right.result)}`,
    },
    {
      name: "frame",
      text: `Read as ${frameWords(st.frame)}: on the left ${orderWords(st.left, st.frame)}; on the right ${orderWords(st.right, st.frame)}`,
    },
    { name: "s", text: `s = ${showS(st.s)}: ${stageWords(st.s)}` },
    { name: "left-now", text: `Left plane now = ${showQuat(st.left.now)}` },
    { name: "right-now", text: `Right plane now = ${showQuat(st.right.now)}` },
    { name: "left-step", text: `Left, turning: ${stepWords(st.left)}` },
    { name: "right-step", text: `Right, turning: ${stepWords(st.right)}` },
  ];
}

export function describeState(st: ComposeState): string {
  return (
    `s = ${showS(st.s)}, ${stageWords(st.s)}, read as ${frameWords(st.frame)}. ` +
    `Left, q₂ q₁: ${rotationWords(st.left.result)}; now ${showQuat(st.left.now)}. ` +
    `Right, q₁ q₂: ${rotationWords(st.right.result)}; now ${showQuat(st.right.now)}.`
  );
}

/* ------------------------------------------------------------ TeX */

/**
 * A unit axis as a small integer direction over its length when it is one, as the lesson
 * writes it: (1, 1, 1)/√3 for (0.5774, 0.5774, 0.5774). Undefined for other directions.
 */
export function axisExact(axis: Vec3): { text: string; tex: string } | undefined {
  const cs = [axis.x, axis.y, axis.z];
  const smallest = Math.min(...cs.map(Math.abs).filter((c) => c > AXIS_ZERO));
  const ratios = cs.map((c) => (Math.abs(c) > AXIS_ZERO ? c / smallest : 0));
  // The smallest component times 1…4 being a unit covers (1, 1, 1), (1, 2, 2), (3, 4, 0), …;
  // integers past 6 read worse than the decimals they replace.
  for (let k = 1; k <= 4; k++) {
    const ints = ratios.map((r) => r * k);
    if (!ints.every((n) => Math.abs(n - Math.round(n)) < AXIS_MATCH && Math.abs(n) <= 6)) continue;
    const r = ints.map((n) => Math.round(n) + 0);
    const n = r.reduce((sum, c) => sum + c * c, 0);
    const tex = r.join(", ");
    const text = r.map((c) => String(c).replace("-", MINUS)).join(", ");
    const root = Math.round(Math.sqrt(n));
    if (root * root !== n) return { text: `(${text})/√${n}`, tex: `\\tfrac{1}{\\sqrt{${n}}}(${tex})` };
    if (root === 1) return { text: `(${text})`, tex: `(${tex})` };
    return { text: `(${text})/${root}`, tex: `\\tfrac{1}{${root}}(${tex})` };
  }
  return undefined;
}

/** Components below this are zeros of the rounding, not of the direction. */
const AXIS_ZERO = 1e-9;
/** A ratio this close to an integer is one: doubles of the lecture's axes are within 1e-15. */
const AXIS_MATCH = 1e-9;

function quatTex(q: Quat, exact: ExactQuat | undefined): string {
  const parts = exact ? inOrder(exact).map(eToTex) : inOrder(q).map((c) => texNumber(c));
  return `(${parts.join(", ")})`;
}

function rotationTex(r: Rotation): string {
  if (!r.axis) return "\\text{no turn}";
  const exact = axisExact(r.axis);
  const axis = exact ? exact.tex : `(${[r.axis.x, r.axis.y, r.axis.z].map((c) => texNumber(c)).join(", ")})`;
  return `${texDegrees(r.angle)} \\text{ about } ${axis}`;
}

function power(name: string, t: number): string {
  const shown = hundredths(t) / 100;
  return shown >= 1 ? name : `${name}^{${texNumber(shown)}}`;
}

/** The partial product at s in the notation q^t = slerp(1, q; t): q_1^{0.5}, q_2^{0.5} q_1, … */
export function partialTex(v: ViewState): string {
  const [a, b] = v.names;
  const { index, factor, t } = v.stage;
  if (index === 1) {
    if (t === 0) return "1";
    return power(factor === "left" ? a : b, t);
  }
  return factor === "left" ? `${power(a, t)}\\,${b}` : `${a}\\,${power(b, t)}`;
}

export function readoutTex(st: ComposeState): string {
  const line = (name: string, r: Rotation): string =>
    `${name} &= ${quatTex(r.q, r.exact)} = ${rotationTex(r)}`;
  const now = (label: string, v: ViewState): string =>
    `\\text{${label}, now} &= ${partialTex(v)} = ${quatTex(v.now, undefined)}`;
  return (
    `\\begin{aligned} ${line("q_1", st.q1)} \\\\ ${line("q_2", st.q2)} \\\\ ` +
    `${line("q_2 q_1", st.left.result)} \\\\ ${line("q_1 q_2", st.right.result)} \\\\ ` +
    `${now("left", st.left)} \\\\ ${now("right", st.right)} \\end{aligned}`
  );
}

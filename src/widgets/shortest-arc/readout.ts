/**
 * What <shortest-arc> computes and says, without the DOM: the shortest-arc quaternion of
 * src/math's fromTo for the current a and b, the lesson's two formulas with their numbers,
 * the collinearity check's verdict in words, and the float32 comparison of the current
 * pair. Pure, so that the build typesets the starting readout and unit tests check it.
 * Degrees appear only here, at the edge the student sees.
 */
import type { Quat } from "../../math/quat";
import { fromTo, norm, rotate, toAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import type { Float32Result } from "./float32";
import { arccosWay32, errorOf, melax32 } from "./float32";
import {
  inOrder,
  MINUS,
  RAD_PER_DEG,
  showDegrees,
  showNumber,
  showQuat,
  showVec,
  texNumber,
} from "../kit/format";
/** Within this many degrees of 0° or 180°, θ = 180.0000° would hide the distance: it is said too. */
const CLOSE_TO_END_DEG = 0.01;
/** Below this, 1 − |â·b̂| is written out (1 − 3.8 × 10⁻⁹): four decimals would show 1.0000. */
const CLOSE_TO_ONE = 1e-4;
/** "Nearly" antiparallel, for the sentence about the swinging axis: within 5° of it. */
const NEARLY_DEG = 5;

export type Case = "general" | "parallel" | "antiparallel";

export interface Float32Row extends Float32Result {
  /** |q₃₂ â q₃₂* − b̂|, in float64 (float32.ts); Infinity when the method failed. */
  readonly error: number;
}

export interface ShortestArcState {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly ah: Vec3;
  readonly bh: Vec3;
  /** â·b̂ = cos θ. */
  readonly dot: number;
  /** The angle between a and b, radians, from atan2 (precise at both ends). */
  readonly theta: number;
  /** fromTo(a, b): the shortest arc, a unit quaternion. */
  readonly q: Quat;
  readonly norm: number;
  /** The unit axis of q; undefined when q is the identity (parallel: no axis). */
  readonly axis: Vec3 | undefined;
  /** The collinearity check's verdict, as fromTo makes it: â × b̂ exactly 0 or not. */
  readonly case: Case;
  /** |rotate(q, â) − b̂|: how far q misses, in float64. */
  readonly residual: number;
  /** Melax's s = √(2(1 + â·b̂)) = 2 cos θ/2, in float64. */
  readonly s: number;
  /** |â × b̂| = sin θ. */
  readonly rLength: number;
  readonly arccos32: Float32Row;
  readonly melax32: Float32Row;
}

export function stateOf(a: Vec3, b: Vec3): ShortestArcState {
  const ah = V.normalize(a);
  const bh = V.normalize(b);
  const q = fromTo(a, b);
  const r = V.cross(ah, bh);
  const rLength = V.length(r);
  const dot = V.dot(ah, bh);
  // The same test fromTo makes before it normalizes the cross product.
  const kind: Case = rLength !== 0 ? "general" : dot > 0 ? "parallel" : "antiparallel";
  const aa = toAxisAngle(q);
  const row = (res: Float32Result): Float32Row => ({ ...res, error: errorOf(res.q, a, b) });
  return {
    a,
    b,
    ah,
    bh,
    dot,
    theta: V.angleBetween(ah, bh),
    q,
    norm: norm(q),
    axis: aa.angle === 0 ? undefined : aa.axis,
    case: kind,
    residual: V.length(V.sub(rotate(q, ah), bh)),
    s: Math.sqrt(2 * (1 + dot)),
    rLength,
    arccos32: row(arccosWay32(a, b)),
    melax32: row(melax32(a, b)),
  };
}

/* ------------------------------------------------------------------ numbers */

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  "-": "\u207b",
  "0": "\u2070",
  "1": "\u00b9",
  "2": "\u00b2",
  "3": "\u00b3",
  "4": "\u2074",
  "5": "\u2075",
  "6": "\u2076",
  "7": "\u2077",
  "8": "\u2078",
  "9": "\u2079",
};

export function superscript(n: number): string {
  return String(n).replace(/[-0-9]/gu, (c) => SUPERSCRIPT[c] ?? c);
}

/** 1.2 × 10⁻⁸: an error spans many decades, and its size is what matters. */
export function showSci(n: number, digits = 2): string {
  if (Number.isNaN(n)) return "NaN";
  if (!Number.isFinite(n)) return n > 0 ? "\u221e" : `${MINUS}\u221e`;
  if (n === 0) return "0";
  const [m = "0", e = "0"] = n.toExponential(digits - 1).split("e");
  const exp = Number(e);
  const mant = m.replace("-", MINUS);
  return exp === 0 ? mant : `${mant} \u00d7 10${superscript(exp)}`;
}

/** The same in TeX: 1.2 \times 10^{-8}. */
export function texSci(n: number, digits = 2): string {
  if (Number.isNaN(n)) return "\\text{NaN}";
  if (!Number.isFinite(n)) return n > 0 ? "\\infty" : "-\\infty";
  if (n === 0) return "0";
  const [m = "0", e = "0"] = n.toExponential(digits - 1).split("e");
  const exp = Number(e);
  return exp === 0 ? m : `${m} \\times 10^{${exp}}`;
}

/** A float32 value with the digits float32 has (8 decimals), or ∞ / NaN where a formula broke. */
export function show32(n: number): string {
  if (Number.isNaN(n)) return "NaN";
  if (!Number.isFinite(n)) return n > 0 ? "\u221e" : `${MINUS}\u221e`;
  const t = n.toFixed(8);
  if (Number(t) === 0) return (0).toFixed(8);
  return t.replace("-", MINUS);
}

/** θ, and how far from 0° or 180° when four decimals would hide it. */
export function showTheta(theta: number): string {
  const deg = theta / RAD_PER_DEG;
  const fromEnd = Math.min(deg, 180 - deg);
  const main = `θ = ${showDegrees(deg)}`;
  if (fromEnd === 0 || fromEnd >= CLOSE_TO_END_DEG) return main;
  return deg < 90
    ? `${main} (θ = ${showSci(deg, 3)}°)`
    : `${main} (180° ${MINUS} θ = ${showSci(180 - deg, 3)}°)`;
}

/** â·b̂, with 1 − |â·b̂| written out near ±1. */
export function showDot(d: number): string {
  const gap = 1 - Math.abs(d);
  if (gap === 0 || gap >= CLOSE_TO_ONE) return showNumber(d);
  return d > 0 ? `1 ${MINUS} ${showSci(gap, 3)}` : `${MINUS}1 + ${showSci(gap, 3)}`;
}

function texDot(d: number): string {
  const gap = 1 - Math.abs(d);
  if (gap === 0 || gap >= CLOSE_TO_ONE) return texNumber(d);
  return d > 0 ? `1 - ${texSci(gap, 3)}` : `-1 + ${texSci(gap, 3)}`;
}

/** A float32 quaternion, each component with float32's digits. */
export function showQuat32(q: Quat): string {
  return `(${inOrder(q).map(show32).join(", ")})`;
}

/** A length that may be tiny near the ends (|r|, s): four decimals would show 0. */
function texSmall(n: number): string {
  return n !== 0 && Math.abs(n) < 1e-3 ? texSci(n) : texNumber(n);
}

/** A norm that should differ from 1: near 1, written as 1 ± the difference so that "≠ 1" shows. */
function texNotOne(n: number): string {
  const d = n - 1;
  if (d === 0) return "1";
  if (Math.abs(d) >= 1e-4) return `${texNumber(n)} \\ne 1`;
  return `1 ${d > 0 ? "+" : "-"} ${texSci(Math.abs(d))} \\ne 1`;
}

/** In the formula, trailing zeros go (0.5, not 0.5000): the typeset lines must fit a phone. */
function texVec(v: Vec3): string {
  return `(${[v.x, v.y, v.z].map((c) => texNumber(c)).join(", ")})`;
}

function texQuat(q: Quat): string {
  return `(${inOrder(q)
    .map((c) => texNumber(c))
    .join(", ")})`;
}

function texDegrees(deg: number): string {
  // In brackets: 10^{-3}^\\circ is a double superscript, and 10^{-3°} would misread.
  if (deg !== 0 && Math.abs(deg) < CLOSE_TO_END_DEG) return `(${texSci(deg, 3)})^\\circ`;
  return `${texNumber(deg)}^\\circ`;
}

/** θ near 180° as 180° − 1.00 × 10⁻⁵°: four decimals would round it to 180°. */
function texTheta(deg: number): string {
  const fromAnti = 180 - deg;
  if (fromAnti !== 0 && fromAnti < CLOSE_TO_END_DEG) return `180^\\circ - (${texSci(fromAnti, 3)})^\\circ`;
  return texDegrees(deg);
}

/* ---------------------------------------------------------------- sentences */

/**
 * The collinearity check in words: what fromTo did when â × b̂ is exactly 0, and which of
 * the infinitely many half-turns it chose; near antiparallel, why the axis swings. Empty
 * for an ordinary pair.
 */
export function caseSentence(s: ShortestArcState): string {
  if (s.case === "parallel") {
    return "â and b̂ are exactly parallel: â × b̂ = 0 and there is nothing to turn. The collinearity check (is |â × b̂| zero before we normalize it?) returns the identity q = (1, 0, 0, 0). Melax's formula gets it by itself (s = 2); the arccos way would divide 0 by 0 normalizing r.";
  }
  if (s.case === "antiparallel") {
    const u = s.axis ?? V.perpendicular(s.ah);
    // The perpendicular nearest +Y has u·Y = √(1 − â_y²) > 0; otherwise fromTo took +X's.
    const nearestUp = u.y > 0 && Math.abs(u.y - Math.sqrt(Math.max(0, 1 - s.ah.y * s.ah.y))) < 1e-9;
    const why = nearestUp
      ? "the direction perpendicular to â nearest world up (+Y), so that an aeroplane turning round does a level U-turn"
      : "the direction perpendicular to â nearest +X, because â is within about 25° of the Y axis, where what is left of +Y after removing its part along â would be short and imprecise";
    return `â and b̂ are exactly antiparallel: â × b̂ = 0, so there is no axis to normalize, and Melax's s = 0. The collinearity check (is |â × b̂| zero before we normalize it?) catches this. Every half-turn about an axis perpendicular to â is a shortest arc, so fromTo picks one: u = ${showVec(u)}, ${why}. q = (0, u) = ${showQuat(s.q)}.`;
  }
  const fromAnti = 180 - s.theta / RAD_PER_DEG;
  if (fromAnti < NEARLY_DEG) {
    return `Nearly antiparallel (180° ${MINUS} θ = ${fromAnti >= CLOSE_TO_END_DEG ? showDegrees(fromAnti) : `${showSci(fromAnti, 3)}°`}): â × b̂ is short but not zero, so fromTo still takes its direction as the axis, made exactly perpendicular to â. A tiny move of b swings this axis right round: no formula can be smooth here.`;
  }
  return "";
}

export interface ReadoutLine {
  readonly name:
    "a" | "b" | "dot" | "theta" | "axis" | "q" | "norm" | "residual" | "case" | "arccos32" | "melax32";
  readonly text: string;
}

function row32Text(label: string, r: Float32Row): string {
  const failed = !Number.isFinite(r.error);
  const extra =
    r.method === "melax" && r.branch === "formula"
      ? `, s = ${show32(r.s)}`
      : r.branch !== "formula"
        ? ", by the collinearity check"
        : "";
  const outcome = failed
    ? r.method === "melax" && r.s === 0
      ? "it fails: s rounded to 0, so r/s is infinite"
      : "it fails: the result is not a number"
    : `error ${showSci(r.error)}`;
  return `${label} in float32: q = ${showQuat32(r.q)}${extra}; ${outcome}`;
}

export function readoutLines(s: ShortestArcState): ReadoutLine[] {
  const lines: ReadoutLine[] = [
    { name: "a", text: `a = ${showVec(s.a)}` },
    { name: "b", text: `b = ${showVec(s.b)}` },
    { name: "dot", text: `â·b̂ = ${showDot(s.dot)}` },
    { name: "theta", text: showTheta(s.theta) },
    {
      name: "axis",
      text: s.axis ? `axis r̂ = ${showVec(s.axis)}` : "axis r̂: none, q is the identity",
    },
    { name: "q", text: `q = ${showQuat(s.q)}` },
    { name: "norm", text: `|q| = ${showNumber(s.norm)}` },
    {
      name: "residual",
      text: `check: q turns â onto b̂, |rotate(q, â) ${MINUS} b̂| = ${showSci(s.residual)}`,
    },
  ];
  const sentence = caseSentence(s);
  if (sentence !== "") lines.push({ name: "case", text: sentence });
  lines.push(
    { name: "arccos32", text: row32Text("The arccos way", s.arccos32) },
    { name: "melax32", text: row32Text("Melax's trick", s.melax32) },
  );
  return lines;
}

export function describeState(s: ShortestArcState): string {
  const axis = s.axis ? `about ${showVec(s.axis)}` : "(no turn)";
  const main = `${showTheta(s.theta)} ${axis}: q = ${showQuat(s.q)}.`;
  if (s.case === "antiparallel")
    return `Exactly antiparallel: the collinearity check chose a half-turn. ${main}`;
  if (s.case === "parallel") return `Exactly parallel: the identity. ${main}`;
  return main;
}

/**
 * The readout as TeX: θ and r̂, q both ways (cos θ/2, sin θ/2 · r̂) and Melax's (s/2, r/s),
 * why the latter is a unit quaternion (s²/4 + |r|²/s² = (1 + c)/2 + (1 − c)/2), and the
 * slide's (2s, r/s) with its norm.
 */
export function readoutTex(s: ShortestArcState): string {
  const deg = s.theta / RAD_PER_DEG;
  const lines: string[] = [
    `\\hat{\\mathbf a}\\cdot\\hat{\\mathbf b} &= ${texDot(s.dot)}`,
    `\\theta &= ${texTheta(deg)}`,
  ];
  if (s.case === "general") {
    const melax = melaxQuat(s);
    const r2 = s.rLength * s.rLength;
    const s2 = s.s * s.s;
    const r = "\\tfrac{\\mathbf r}{s}";
    lines.push(
      `\\mathbf r &= \\hat{\\mathbf a}\\times\\hat{\\mathbf b}`,
      `|\\mathbf r| &= \\sin\\theta = ${texSmall(s.rLength)}`,
      `\\hat{\\mathbf r} &= ${texVec(s.axis ?? V.X_AXIS)}`,
      `q &= (\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat{\\mathbf r})`,
      `&= ${texQuat(s.q)}`,
      // A value in powers of ten goes on its own line: the readout must fit beside the view.
      texSmall(s.s).includes("times")
        ? `s &= \\sqrt{2(1 + \\hat{\\mathbf a}\\cdot\\hat{\\mathbf b})} \\\\ &= ${texSmall(s.s)}`
        : `s &= \\sqrt{2(1 + \\hat{\\mathbf a}\\cdot\\hat{\\mathbf b})} = ${texSmall(s.s)}`,
      `\\left(\\tfrac{s}{2}, ${r}\\right) &= ${texQuat(melax)}`,
      `\\left|\\left(\\tfrac{s}{2}, ${r}\\right)\\right|^2 &= \\tfrac{s^2}{4} + \\tfrac{|\\mathbf r|^2}{s^2}`,
      `&= \\tfrac{1 + \\cos\\theta}{2} + \\tfrac{1 - \\cos\\theta}{2}`,
      `&= ${texNumber(s2 / 4)} + ${texNumber(r2 / s2)} = 1`,
      `\\text{slide: } \\left|(2s, ${r})\\right| &= ${texNotOne(Math.sqrt(4 * s2 + r2 / s2))}`,
    );
  } else if (s.case === "parallel") {
    lines.push(
      `\\hat{\\mathbf a}\\times\\hat{\\mathbf b} &= \\mathbf 0 \\ \\Rightarrow\\ q = (1, 0, 0, 0)`,
      `s &= 2,\\ \\left(\\tfrac{s}{2}, \\tfrac{\\mathbf r}{s}\\right) = (1, 0, 0, 0)`,
    );
  } else {
    lines.push(
      `\\hat{\\mathbf a}\\times\\hat{\\mathbf b} &= \\mathbf 0,\\ s = 0 \\ \\Rightarrow\\ \\tfrac{\\mathbf r}{s} = \\tfrac{\\mathbf 0}{0}`,
      `q &= (0, \\mathbf u),\\ \\mathbf u = ${texVec(s.axis ?? V.perpendicular(s.ah))} \\perp \\hat{\\mathbf a}`,
    );
  }
  return `\\begin{aligned} ${lines.join(" \\\\ ")} \\end{aligned}`;
}

/** Melax's (s/2, r/s) in float64: the lesson's formula with its numbers, beside fromTo's q. */
function melaxQuat(s: ShortestArcState): Quat {
  const r = V.cross(s.ah, s.bh);
  return { w: s.s / 2, x: r.x / s.s, y: r.y / s.s, z: r.z / s.s };
}

/** Rounds a dragged direction for the URL: four decimals keep it within 0.01°. */
export function roundDirection(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 1e4) / 1e4 + 0;
  return { x: r(v.x), y: r(v.y), z: r(v.z) };
}

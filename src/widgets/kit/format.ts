/**
 * How every widget writes numbers, vectors, quaternions and angles: one place, so that a
 * readout, a screen reader's sentence and an exercise's solution agree to the digit, and a
 * second language (a decimal comma) is one change.
 */
import type { Quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";

/** Degrees to radians: multiply an angle in degrees by this. */
export const RAD_PER_DEG = Math.PI / 180;
/** Radians to degrees: multiply an angle in radians by this. */
export const DEG_PER_RAD = 180 / Math.PI;

/** The true minus sign: "−0.5" reads (and is read aloud) as minus, "-0.5" as a hyphen. */
export const MINUS = "\u2212";

/** Four decimals: enough to see cos 45° = 0.7071, few enough to read aloud. */
export const DIGITS = 4;

/** A number and its TeX, for a readout that is typeset and also said in words. */
export interface Shown {
  readonly text: string;
  readonly tex: string;
}

/** `decimals` decimals (four by default), a true minus sign, never "−0.0000". */
export function showNumber(n: number, decimals = DIGITS): string {
  const t = n.toFixed(decimals);
  if (Number(t) === 0) return (0).toFixed(decimals);
  return t.replace("-", MINUS);
}

/** Rounded to `decimals` with the trailing zeros dropped (0.5, not 0.5000), as text and TeX. */
export function showRounded(n: number, decimals = DIGITS): Shown {
  const r = Number(n.toFixed(decimals));
  if (r === 0) return { text: "0", tex: "0" };
  const s = String(Math.abs(r));
  return r < 0 ? { text: `${MINUS}${s}`, tex: `-${s}` } : { text: s, tex: s };
}

/** For a formula: rounded to `decimals`, trailing zeros dropped, an ASCII minus for TeX. */
export function texNumber(n: number, decimals = DIGITS): string {
  return showRounded(n, decimals).tex;
}

/** (x, y, z), each to four decimals. */
export function showVec(v: Vec3, decimals = DIGITS): string {
  return `(${[v.x, v.y, v.z].map((c) => showNumber(c, decimals)).join(", ")})`;
}

/**
 * The order readouts write a quaternion's four numbers in: w first as on the slides, or w last
 * when the toolbar's convention says so (kit/convention.ts sets it). It lives here, not in each
 * readout, so that every tuple a widget writes follows the switch and none is missed.
 */
let componentOrder: "wxyz" | "xyzw" = "wxyz";

export function setComponentOrder(order: "wxyz" | "xyzw"): void {
  componentOrder = order;
}

/** q's components in the order readouts write them. */
export function inOrder<T>(q: { readonly w: T; readonly x: T; readonly y: T; readonly z: T }): [T, T, T, T] {
  return componentOrder === "wxyz" ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w];
}

/** The names of the components in that order, for a field's label: "(w, x, y, z)". */
export function orderWords(): string {
  return componentOrder === "wxyz" ? "(w, x, y, z)" : "(x, y, z, w)";
}

/** (w, x, y, z), w first as on the slides (or w last, see inOrder), each to four decimals. */
export function showQuat(q: Quat, decimals = DIGITS): string {
  return `(${inOrder(q)
    .map((c) => showNumber(c, decimals))
    .join(", ")})`;
}

/** An angle as set on a slider: whole degrees as they are, others to one decimal: "−45°", "12.5°". */
export function showAngle(deg: number): string {
  const t = Number.isInteger(deg) ? String(deg) : deg.toFixed(1);
  return `${t.replace("-", MINUS)}°`;
}

/** An angle that was computed, in degrees to `decimals` decimals: "109.4712°". */
export function showDegrees(deg: number, decimals = DIGITS): string {
  return `${showNumber(deg, decimals)}°`;
}

/** Below this a component is shown as 0: rounding noise of the products, not a value. */
const SHOW_AS_ZERO = 5e-13;
/** How close a value must be to √2/2 or √3/2 to be written that way (double rounding is ~1e-16). */
const EXACT_MATCH = 1e-12;

const NAMED: readonly { value: number; text: string; tex: string }[] = [
  { value: Math.SQRT2, text: "√2", tex: "\\sqrt{2}" },
  { value: Math.SQRT1_2, text: "√2/2", tex: "\\tfrac{\\sqrt{2}}{2}" },
  { value: Math.sqrt(3) / 2, text: "√3/2", tex: "\\tfrac{\\sqrt{3}}{2}" },
];

function magnitude(v: number): Shown {
  const named = NAMED.find((n) => Math.abs(v - n.value) < EXACT_MATCH);
  if (named) return { text: named.text, tex: named.tex };
  const s = String(Number(v.toFixed(DIGITS)));
  return { text: s, tex: s };
}

/** A real number as the slides write it, text and TeX: "−0.5", "√2/2", "√3/2". */
export function showSurd(v: number): Shown {
  if (Math.abs(v) < SHOW_AS_ZERO) return { text: "0", tex: "0" };
  const m = magnitude(Math.abs(v));
  return v < 0 ? { text: `−${m.text}`, tex: `-${m.tex}` } : m;
}

/** A quaternion as the sum w + xi + yj + zk, zero terms left out: "√2/2 + √2/2k". */
export function showQuatSum(q: Quat): Shown {
  const terms: { sign: 1 | -1; m: Shown; unit: string }[] = [];
  for (const [c, unit] of [
    [q.w, ""],
    [q.x, "i"],
    [q.y, "j"],
    [q.z, "k"],
  ] as const) {
    if (Math.abs(c) < SHOW_AS_ZERO) continue;
    const m = magnitude(Math.abs(c));
    // "1i" reads as a typo: a unit coefficient is left out.
    const bare = unit !== "" && m.text === "1";
    terms.push({ sign: c < 0 ? -1 : 1, m: bare ? { text: "", tex: "" } : m, unit });
  }
  if (terms.length === 0) return { text: "0", tex: "0" };
  let text = "";
  let tex = "";
  terms.forEach(({ sign, m, unit }, n) => {
    const op = n === 0 ? (sign < 0 ? "−" : "") : sign < 0 ? " − " : " + ";
    const texOp = n === 0 ? (sign < 0 ? "-" : "") : sign < 0 ? " - " : " + ";
    // "√2/2k" could be read as √2 over 2k, and "√2i" as √(2i): such a coefficient goes in brackets.
    const coefficient = unit !== "" && /[/√]/u.test(m.text) ? `(${m.text})` : m.text;
    text += `${op}${coefficient}${unit}`;
    tex += `${texOp}${m.tex}${unit === "" ? "" : ` ${unit}`}`;
  });
  return { text, tex };
}

/**
 * A list as typed ("1,0,0"), shown with a space after each comma ("1, 0, 0") and no double
 * space when it had one already. A list written with semicolons uses its commas as decimal
 * commas ("0,5; 1; 0", as a Catalan or Spanish keyboard types it) and is left as it is.
 */
export function spacedList(text: string): string {
  if (text.includes(";")) return text;
  return text.replace(/\s*,\s*/gu, ", ");
}

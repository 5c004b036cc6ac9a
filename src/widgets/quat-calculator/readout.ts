/**
 * What the quaternion calculator shows, as text and as TeX: pure, so that the build can
 * typeset the starting readout (and the page need not load KaTeX until it changes).
 *
 * When both operands were typed in numbers that ../../math/exact keeps exactly (integers,
 * fractions, square roots; not decimals, which are taken as rounded), the results are computed and shown exactly: √2/2 · √2/2 is 1/2,
 * not 0.5000000000000001. Otherwise they are doubles, shown to 4 decimals.
 */
import type { ExactQuat } from "../../math/exact";
import {
  eIsRational,
  eqAdd,
  eqConj,
  eqInverse,
  eqMul,
  eqNormSq,
  eqToTex,
  eqToText,
  eToTex,
  eToText,
  sqrtOf,
} from "../../math/exact";
import { parseQuatExact } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { add, conj, inverse, mul, norm } from "../../math/quat";

/** The operands in exact form, when both have one. */
export interface ExactOperands {
  readonly p: ExactQuat;
  readonly q: ExactQuat;
}

/** A number written with a decimal point: "0.7071", ".5", "2.". */
const DECIMAL = /\d\.|\.\d/u;

/**
 * The exact forms of p and q as typed; undefined when either has none (π, cos, …), does not
 * parse, or is written in decimals: 0.7071 is a rounded value, and 7071/10000 would show the
 * rounding as if it were meant, so decimal input gets the 4-decimal display.
 */
export function exactOperands(pText: string, qText: string): ExactOperands | undefined {
  if (DECIMAL.test(pText) || DECIMAL.test(qText)) return undefined;
  try {
    const p = parseQuatExact(pText);
    const q = parseQuatExact(qText);
    return p && q ? { p, q } : undefined;
  } catch {
    // A text that does not parse has no exact form; the widget says why beside its field.
    return undefined;
  }
}

export function showExactQuat(q: ExactQuat): Shown {
  return { text: eqToText(q), tex: eqToTex(q) };
}

/** Below this a component is shown as 0: rounding noise of the products, not a value. */
const SHOW_AS_ZERO = 5e-13;
/** How close a component must be to √2/2 or √3/2 to be written that way (double rounding is ~1e-16). */
const EXACT_MATCH = 1e-12;

export interface Shown {
  readonly text: string;
  readonly tex: string;
}

const NAMED: readonly { value: number; text: string; tex: string }[] = [
  { value: Math.SQRT2, text: "√2", tex: "\\sqrt{2}" },
  { value: Math.SQRT1_2, text: "√2/2", tex: "\\tfrac{\\sqrt{2}}{2}" },
  { value: Math.sqrt(3) / 2, text: "√3/2", tex: "\\tfrac{\\sqrt{3}}{2}" },
];

function magnitude(v: number): Shown {
  const named = NAMED.find((n) => Math.abs(v - n.value) < EXACT_MATCH);
  if (named) return { text: named.text, tex: named.tex };
  const s = String(Number(v.toFixed(4)));
  return { text: s, tex: s };
}

/** A real number as text and TeX: "−0.5", "√2/2". */
export function showNumber(v: number): Shown {
  if (Math.abs(v) < SHOW_AS_ZERO) return { text: "0", tex: "0" };
  const m = magnitude(Math.abs(v));
  return v < 0 ? { text: `−${m.text}`, tex: `-${m.tex}` } : m;
}

/** A quaternion as w + xi + yj + zk, zero terms left out: "√2/2 + √2/2k". */
export function showQuat(q: Quat): Shown {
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

export type Op = "add" | "mul" | "conj" | "norm" | "inverse";
export const OPS: readonly { value: Op; label: string }[] = [
  { value: "add", label: "p + q" },
  { value: "mul", label: "pq and qp" },
  { value: "conj", label: "p* (conjugate)" },
  { value: "norm", label: "|p| (norm)" },
  { value: "inverse", label: "p⁻¹ (inverse)" },
];

export interface Result {
  readonly key: string;
  readonly op: Op;
  readonly label: string;
  readonly tex: string;
  readonly value: Shown;
}

const NO_INVERSE: Shown = { text: "none: 0 has no inverse", tex: "\\text{none: } 0 \\text{ has no inverse}" };

function floatInverse(p: Quat): Shown {
  try {
    return showQuat(inverse(p));
  } catch {
    return NO_INVERSE;
  }
}

interface Values {
  readonly sum: Shown;
  readonly pq: Shown;
  readonly qp: Shown;
  readonly conj: Shown;
  readonly norm: Shown;
  readonly inverse: Shown;
}

function floatValues(p: Quat, q: Quat): Values {
  return {
    sum: showQuat(add(p, q)),
    pq: showQuat(mul(p, q)),
    qp: showQuat(mul(q, p)),
    conj: showQuat(conj(p)),
    norm: showNumber(norm(p)),
    inverse: floatInverse(p),
  };
}

/** Exact where the field allows: |p| needs |p|² rational, p⁻¹ a rational |p|²; else those two are doubles. */
function exactValues(p: Quat, { p: ep, q: eq }: ExactOperands): Values {
  const normSq = eqNormSq(ep);
  let inv: Shown;
  if (normSq.terms.length === 0) inv = NO_INVERSE;
  else {
    const e = eqInverse(ep);
    inv = e ? showExactQuat(e) : floatInverse(p);
  }
  const root = eIsRational(normSq) ? sqrtOf(normSq) : undefined;
  return {
    sum: showExactQuat(eqAdd(ep, eq)),
    pq: showExactQuat(eqMul(ep, eq)),
    qp: showExactQuat(eqMul(eq, ep)),
    conj: showExactQuat(eqConj(ep)),
    norm: root ? { text: eToText(root), tex: eToTex(root) } : showNumber(norm(p)),
    inverse: inv,
  };
}

/** Every result, exact when `exact` gives both operands exactly (see exactOperands). */
export function results(p: Quat, q: Quat, exact?: ExactOperands): Result[] {
  const v = exact ? exactValues(p, exact) : floatValues(p, q);
  return [
    { key: "sum", op: "add", label: "p + q", tex: "p + q", value: v.sum },
    { key: "pq", op: "mul", label: "pq", tex: "pq", value: v.pq },
    { key: "qp", op: "mul", label: "qp", tex: "qp", value: v.qp },
    { key: "conj", op: "conj", label: "p*", tex: "p^{*}", value: v.conj },
    { key: "norm", op: "norm", label: "|p|", tex: "\\lvert p \\rvert", value: v.norm },
    { key: "inverse", op: "inverse", label: "p⁻¹", tex: "p^{-1}", value: v.inverse },
  ];
}

export function isOp(v: string): v is Op {
  return OPS.some((o) => o.value === v);
}

/** The featured results of `op` as one display formula, and the same in words. */
export function readout(p: Quat, q: Quat, op: Op, exact?: ExactOperands): { tex: string; text: string } {
  const featured = results(p, q, exact).filter((r) => r.op === op);
  return {
    tex: featured.map((r) => `${r.tex} = ${r.value.tex}`).join(",\\quad "),
    text: featured.map((r) => `${r.label} = ${r.value.text}`).join(", "),
  };
}

/** What the stale marker says: which values the results on screen are for. */
export function staleText(invalid: readonly { name: string; shown: string }[]): string {
  if (invalid.length === 0) return "";
  const values = invalid.map(({ name, shown }) => `${name} = ${shown}`).join(" and ");
  return `Showing results for the last valid ${values}.`;
}

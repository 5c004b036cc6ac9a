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
import { parseQuatExactIn } from "../kit/convention";
import type { Quat } from "../../math/quat";
import { add, conj, inverse, mul, norm } from "../../math/quat";
import type { Shown } from "../kit/format";
import { showQuatSum, showSurd } from "../kit/format";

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
    const p = parseQuatExactIn(pText);
    const q = parseQuatExactIn(qText);
    return p && q ? { p, q } : undefined;
  } catch {
    // A text that does not parse has no exact form; the widget says why beside its field.
    return undefined;
  }
}

export function showExactQuat(q: ExactQuat): Shown {
  return { text: eqToText(q), tex: eqToTex(q) };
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
    return showQuatSum(inverse(p));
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
    sum: showQuatSum(add(p, q)),
    pq: showQuatSum(mul(p, q)),
    qp: showQuatSum(mul(q, p)),
    conj: showQuatSum(conj(p)),
    norm: showSurd(norm(p)),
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
    norm: root ? { text: eToText(root), tex: eToTex(root) } : showSurd(norm(p)),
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

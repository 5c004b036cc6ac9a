/**
 * <quat-calculator>'s state in words: the result of the operation chosen, and what it shows
 * about quaternions (the order of a product matters unless the vector parts are parallel; a
 * unit quaternion's inverse is its conjugate). The values are the readout's own text, exact
 * when typed exactly; when a field cannot be read, which values the results are still for.
 */
import type { Quat } from "../../../math/quat";
import { mul, norm, sub } from "../../../math/quat";
import type { KeyHelp } from "../../base";
import { KEY_HELP } from "../strings";

export type CalculatorOp = "add" | "mul" | "conj" | "norm" | "inverse";

export interface QuatCalculatorFacts {
  readonly op: CalculatorOp;
  readonly p: Quat;
  readonly q: Quat;
  /** Each result as the readout writes it. */
  readonly shown: {
    readonly sum: string;
    readonly pq: string;
    readonly qp: string;
    readonly conj: string;
    readonly norm: string;
    readonly inverse: string;
  };
  /** The fields that cannot be read now, with the last valid value the results are for. */
  readonly stale: readonly { readonly name: string; readonly shown: string }[];
}

/**
 * pq and qp closer than this are equal: far above the rounding of a product of doubles
 * (1e-16 of |p||q|), far below the readout's 4 decimals.
 */
const SAME = 1e-9;

export function summarizeQuatCalculator(f: QuatCalculatorFacts): string[] {
  const { shown } = f;
  const said: string[] = [];
  const np = norm(f.p);
  const unit = Math.abs(np - 1) < SAME;
  switch (f.op) {
    case "add":
      said.push(`p + q = ${shown.sum}, added part by part.`);
      break;
    case "mul": {
      const scale = Math.max(1, np * norm(f.q));
      const commute = norm(sub(mul(f.p, f.q), mul(f.q, f.p))) < SAME * scale;
      said.push(
        `pq = ${shown.pq} and qp = ${shown.qp}.`,
        commute
          ? "pq and qp are equal: p and q commute, as their vector parts are parallel (or one is zero)."
          : "pq and qp differ: the order matters, because the cross product of the vector parts changes sign.",
      );
      break;
    }
    case "conj":
      said.push(`The conjugate p* = ${shown.conj}: p with its vector part negated.`);
      break;
    case "norm":
      said.push(
        unit
          ? `The norm |p| = ${shown.norm}: p is a unit quaternion, so it is a rotation.`
          : `The norm |p| = ${shown.norm}.`,
      );
      break;
    case "inverse":
      said.push(
        np === 0
          ? "p is 0, which has no inverse."
          : unit
            ? `The inverse p⁻¹ = ${shown.inverse}, which is the conjugate p*, since p is a unit quaternion.`
            : `The inverse p⁻¹ = ${shown.inverse}: the conjugate p* divided by |p|².`,
      );
      break;
  }
  if (f.stale.length > 0) {
    const names = f.stale.map((s) => s.name).join(" and ");
    const values = f.stale.map((s) => `${s.name} = ${s.shown}`).join(" and ");
    said.push(`The ${names} typed cannot be read: the results are still for ${values}.`);
  }
  return said;
}

export const QUAT_CALCULATOR_KEYS: readonly KeyHelp[] = [
  { keys: "Enter", does: "In a field: take the value typed (it also goes in the page's link)." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

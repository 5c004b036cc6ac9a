/**
 * What the complex-plane widget says, without the DOM: each value as a line of text (for
 * screen readers and the tests) and a row of the TeX readout (for the eye). Pure, so that
 * the build typesets the starting readout. Degrees appear only here and in the θ of the
 * state, at the edge the student sees.
 */
import type { Complex } from "../../math/complex";
import { abs, arg, mul } from "../../math/complex";
import type { Shown } from "../kit/format";
import { MINUS, RAD_PER_DEG, showRounded } from "../kit/format";
import type { PlaneState } from "./plane";
import { stateOf } from "./plane";

/* ------------------------------------------------------------- formatting */

/** Cartesian parts to 4 decimals: a product of two points on the 0.01 grid is then shown exactly. */
export const CARTESIAN_DECIMALS = 4;
const MODULUS_DECIMALS = 3;
const ANGLE_DECIMALS = 2;

/** a + bi as the lesson writes it: "1 + 2i", "3 − i", "2i", "0". */
export function showCartesian(c: Complex, decimals = CARTESIAN_DECIMALS): Shown {
  const re = Number(c.re.toFixed(decimals)) || 0;
  const im = Number(c.im.toFixed(decimals)) || 0;
  const a = showRounded(re, decimals);
  const b = showRounded(Math.abs(im), decimals);
  const unit = b.text === "1" ? "i" : `${b.text}i`;
  if (im === 0) return a;
  if (re === 0) return im < 0 ? { text: `${MINUS}${unit}`, tex: `-${unit}` } : { text: unit, tex: unit };
  const sign = im < 0 ? MINUS : "+";
  return { text: `${a.text} ${sign} ${unit}`, tex: `${a.tex} ${im < 0 ? "-" : "+"} ${unit}` };
}

export function argDegrees(c: Complex): number {
  return arg(c) / RAD_PER_DEG;
}

export function showAngle(degrees: number): Shown {
  const n = showRounded(degrees, ANGLE_DECIMALS);
  return { text: `${n.text}°`, tex: `${n.tex}^\\circ` };
}

export function showModulus(c: Complex): Shown {
  return showRounded(abs(c), MODULUS_DECIMALS);
}

/** A e^{iφ}: "2.236 e^(i·63.43°)". */
export function showPolar(c: Complex): Shown {
  if (abs(c) === 0) return { text: "0", tex: "0" };
  const r = showModulus(c);
  const a = showAngle(argDegrees(c));
  return { text: `${r.text} e^(i·${a.text})`, tex: `${r.tex}\\,e^{i\\,${a.tex}}` };
}

/** The sum of two arguments as shown, with "≡ … (mod 360°)" when it leaves (−180°, 180°]. */
function argumentSum(z: Complex, w: Complex): Shown {
  const az = argDegrees(z);
  const aw = argDegrees(w);
  const azw = argDegrees(mul(z, w));
  const sum = az + aw;
  const second = showAngle(aw);
  const bracket = aw < 0 && Number(aw.toFixed(ANGLE_DECIMALS)) !== 0;
  const first = showAngle(az);
  const wText = bracket ? `(${second.text})` : second.text;
  const wTex = bracket ? `(${second.tex})` : second.tex;
  const total = showAngle(sum);
  const result = showAngle(azw);
  // A product of 0 has no direction; arg 0 = 0 by convention, and nothing adds up to say.
  const wrapped = abs(mul(z, w)) > 0 && Math.abs(sum - azw) > 180;
  return wrapped
    ? {
        text: `arg z + arg w = ${first.text} + ${wText} = ${total.text}, which is ${result.text} = arg zw up to a whole turn`,
        tex: `\\arg z + \\arg w = ${first.tex} + ${wTex} = ${total.tex} \\equiv ${result.tex} = \\arg zw`,
      }
    : {
        text: `arg z + arg w = ${first.text} + ${wText} = ${result.text} = arg zw`,
        tex: `\\arg z + \\arg w = ${first.tex} + ${wTex} = ${result.tex} = \\arg zw`,
      };
}

export interface ReadoutLine {
  /** Which value the line is about (for the tests and the text readout's data-value). */
  readonly name: string;
  readonly text: string;
  readonly tex: string;
}

/** Each value shown, as a line of text and a row of the TeX readout. */
export function readoutLines(state: PlaneState): ReadoutLine[] {
  const { z, w, theta } = state;
  const { zw, sum, conjugate, eitheta } = stateOf(state);
  const point = (name: string, texName: string, c: Complex): ReadoutLine => {
    const cart = showCartesian(c);
    const polar = showPolar(c);
    return {
      name,
      text: `${name} = ${cart.text}; modulus ${showModulus(c).text}; argument ${showAngle(argDegrees(c)).text}`,
      tex: `${texName} &= ${cart.tex} = ${polar.tex}`,
    };
  };
  const th = showAngle(theta);
  const e = showCartesian(eitheta);
  const euler: ReadoutLine = {
    name: "eitheta",
    text: `e^(i·${th.text}) = cos ${th.text} + i sin ${th.text} = ${e.text}`,
    // Two rows: on one, the value is cut off beside the plane in a presentation's half width.
    tex: `e^{i\\,${th.tex}} &= \\cos ${th.tex} + i \\sin ${th.tex} \\\\ &= ${e.tex}`,
  };
  switch (state.mode) {
    case "product": {
      const mz = showModulus(z);
      const mw = showModulus(w);
      const mzw = showModulus(zw);
      const args = argumentSum(z, w);
      return [
        point("z", "z", z),
        point("w", "w", w),
        point("zw", "zw", zw),
        {
          name: "sum",
          text: `z + w = ${showCartesian(sum).text}`,
          tex: `z + w &= ${showCartesian(sum).tex}`,
        },
        {
          name: "conjugate",
          text: `z* = ${showCartesian(conjugate).text}`,
          tex: `z^{*} &= ${showCartesian(conjugate).tex}`,
        },
        {
          name: "moduli",
          text: `|z| |w| = ${mz.text} × ${mw.text} = ${mzw.text} = |zw|`,
          tex: `\\lvert z \\rvert\\,\\lvert w \\rvert &= ${mz.tex} \\times ${mw.tex} = ${mzw.tex} = \\lvert zw \\rvert`,
        },
        { name: "arguments", text: args.text, tex: args.tex.replace(" = ", " &= ") },
      ];
    }
    case "euler":
      return [euler];
    case "rotate":
      return [
        euler,
        {
          name: "rotation",
          text: `|e^(i·${th.text})| = 1: every point of the shape turns by ${th.text} about 0, and keeps its distance from 0`,
          tex: `\\lvert e^{i\\,${th.tex}} \\rvert &= 1\\text{: a rotation by } ${th.tex}`,
        },
      ];
    case "scale": {
      const a = showAngle(argDegrees(z));
      const m = showModulus(z);
      return [
        point("z", "z", z),
        {
          name: "rotation",
          text: `multiplying by z turns the shape by ${a.text} and scales it by ${m.text}`,
          tex: `\\text{turn by } ${a.tex} &\\text{ and scale by } ${m.tex}`,
        },
      ];
    }
  }
}

/** The readout as one display formula, rows aligned at "=". */
export function readoutTex(state: PlaneState): string {
  return `\\begin{aligned}${readoutLines(state)
    .map((l) => l.tex)
    .join(" \\\\ ")}\\end{aligned}`;
}

/** The state in words, for the live status. */
export function describeState(state: PlaneState): string {
  const lines = readoutLines(state).map((l) => l.text);
  const snap = state.snap ? " Snapping is on." : "";
  return `${lines.join(". ")}.${snap}`;
}

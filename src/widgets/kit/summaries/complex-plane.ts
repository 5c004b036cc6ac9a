/**
 * <complex-plane>'s state in words: where each point is seen from the origin ("up and to
 * the left of the origin, at 135°"), and what the mode shows happening (the angles add,
 * e^{iθ} runs round the circle, the F turns). Angles to the degree and lengths to one
 * decimal, so that a sentence stays the same until what it says has visibly changed.
 */
import type { Complex } from "../../../math/complex";
import { abs, arg, expi, mul } from "../../../math/complex";
import { vec3 } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { MINUS } from "../format";
import { KEY_HELP } from "../strings";
import { directionWords, turnWords } from "../words";

export interface ComplexPlaneFacts {
  readonly mode: "product" | "euler" | "rotate" | "scale";
  readonly z: Complex;
  readonly w: Complex;
  /** θ in degrees, as the slider has it. */
  readonly theta: number;
  readonly snap: boolean;
}

/** Shorter than this, a point is said to be at the origin: the grid is 0.01 fine. */
const AT_ORIGIN = 0.005;

const degrees = (c: Complex): number => Math.round((arg(c) * 180) / Math.PI) + 0;

/** −18, with a true minus sign. */
function signed(n: number): string {
  return n < 0 ? `${MINUS}${Math.abs(n)}` : String(n);
}

/** One decimal, trailing zero dropped: "2.2", "3", "0.5". */
function length(n: number): string {
  return String(Math.round(n * 10) / 10);
}

/** "up and to the left, at 135° and 1.4 from the origin", or "at the origin". */
export function whereInPlane(c: Complex, withLength = true): string {
  const r = abs(c);
  if (!(r >= AT_ORIGIN)) return "at the origin";
  const where = `${directionWords(vec3(c.re, c.im, 0))}, at ${signed(degrees(c))}°`;
  return withLength ? `${where} and ${length(r)} from the origin` : where;
}

function productSentences(z: Complex, w: Complex): string[] {
  const zw = mul(z, w);
  const said = [`z is ${whereInPlane(z)}.`, `w is ${whereInPlane(w)}.`];
  if (abs(zw) < AT_ORIGIN) {
    said.push("zw is at the origin: a product with 0 is 0.");
    return said;
  }
  const sum = degrees(z) + degrees(w);
  const wraps = Math.abs(sum - degrees(zw)) > 180;
  said.push(
    `zw is ${whereInPlane(zw, false)}: the angles add${wraps ? " (less a whole turn)" : ""} and the lengths multiply, to ${length(abs(zw))}.`,
  );
  return said;
}

/** The state in a few sentences, for the widget's accessible description. */
export function summarizeComplexPlane(f: ComplexPlaneFacts): string[] {
  const said: string[] = [];
  switch (f.mode) {
    case "product":
      said.push(...productSentences(f.z, f.w));
      break;
    case "euler": {
      const e = expi((f.theta * Math.PI) / 180);
      said.push(
        `e^(iθ) is on the unit circle, ${whereInPlane(e, false)}: θ is ${Math.round(f.theta) === 0 ? "0°" : turnWords(f.theta)}.`,
        `The shadows of e^(iθ) are cos θ = ${signed(Math.round(e.re * 100) / 100)} on the real axis and sin θ = ${signed(Math.round(e.im * 100) / 100)} on the imaginary axis.`,
      );
      break;
    }
    case "rotate":
      said.push(
        f.theta % 360 === 0
          ? "The letter F is where it started: θ is a whole number of turns."
          : `The letter F is turned by ${turnWords(f.theta)} about the origin, ${f.theta > 0 ? "anticlockwise" : "clockwise"}, and keeps its size: |e^(iθ)| = 1.`,
      );
      break;
    case "scale": {
      said.push(`z is ${whereInPlane(f.z)}.`);
      said.push(
        abs(f.z) < AT_ORIGIN
          ? "Multiplying by z shrinks the letter F to the origin."
          : `Multiplying by z turns the letter F by ${signed(degrees(f.z))}° and scales it by ${length(abs(f.z))}.`,
      );
      break;
    }
  }
  if (f.snap) said.push("Snapping is on.");
  return said;
}

const NUMBERS: KeyHelp = { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers };

/** The keys of the keyboard help: the arrows move the focused point, or θ on its slider. */
export function complexPlaneKeys(mode: ComplexPlaneFacts["mode"], snap: boolean): readonly KeyHelp[] {
  if (mode === "euler" || mode === "rotate") {
    return [
      { keys: "Arrow keys", does: `On the θ slider: change θ by ${snap ? "15°" : "1°"}.` },
      { keys: "Home, End", does: "On the θ slider: set θ to 0° or 360°." },
      { keys: "Space", does: "On Play: run θ round the circle, or pause it." },
      NUMBERS,
    ];
  }
  const points = mode === "product" ? "the focused point (z or w)" : "z";
  return [
    {
      keys: "Arrow keys",
      does: `Move ${points} by 0.1; with snapping, ←/→ turn it by 15° and ↑/↓ change its length by ¼.`,
    },
    {
      keys: "Shift+arrow keys",
      does: "Move it by 0.5; with snapping, turn it by 45° or change its length by 1.",
    },
    NUMBERS,
  ];
}

/**
 * <gimbal-lock>'s state in words: where the aeroplane's nose and top point, whether the outer
 * and inner rings have come to turn about one axis (the lock), how near it is, and, with the
 * comparison open, how far apart Euler-angle interpolation and slerp are. Degrees are whole
 * (a tenth close to the lock), so a sentence stays put until what it says has changed.
 *
 * The words follow the Euler order of the page's convention (gimbalWords): the course's
 * yaw, pitch and roll in its own order YXZ, the axis letters with the ring's place in any
 * other ("x (outer)", "y (middle)", "z (inner)" in three.js's XYZ). In every order the lock
 * comes when the middle angle is ±90°, and then the first and the last angle merge.
 */
import type { AxisIndex, Convention, EulerOrder } from "../../../math/convention";
import { AXIS_LETTERS, COURSE, intrinsicAxes, vecFromAxes } from "../../../math/convention";
import type { Quat } from "../../../math/quat";
import { vec3 } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { MINUS } from "../format";
import { degreesWords, planeSentence } from "../rotation-words";
import { KEY_HELP } from "../strings";

/** The three rings, outermost first: the first, middle and last angle of the order. */
export type Ring = "yaw" | "pitch" | "roll";
const RINGS: readonly Ring[] = ["yaw", "pitch", "roll"];
const PLACE: Readonly<Record<Ring, string>> = { yaw: "outer", pitch: "middle", roll: "inner" };

/** How one Euler order names its three angles and its lock, for every text of the widget. */
export interface GimbalWords {
  readonly euler: EulerOrder;
  /** The course's own yaw, pitch and roll (order YXZ): the lesson's words and letters. */
  readonly course: boolean;
  /** In a sentence: "yaw"; or the axis letter, "x". */
  readonly name: Readonly<Record<Ring, string>>;
  /** A slider's or a readout's name: "yaw ψ"; "x (outer)". */
  readonly label: Readonly<Record<Ring, string>>;
  /** At the head of a label or a sentence: "Yaw ψ"; "x (outer)" (a letter keeps its case: X is an axis). */
  readonly title: Readonly<Record<Ring, string>>;
  /** The letter in a formula: ψ, ϑ, φ; or x, y, z. */
  readonly symbol: Readonly<Record<Ring, string>>;
  /** The axis each ring turns about, a capital letter of the convention's axes: Y, X, Z. */
  readonly axis: Readonly<Record<Ring, string>>;
  /** Where the outer and inner rings turn at the lock: "vertical axis", or "X axis". */
  readonly sharedAxis: string;
  /** The two angles that merge at the lock, for a sentence: "yaw and roll", "x and z". */
  readonly pair: string;
  /** At the lock only first ∓ last matters: −1 when the difference does at +90° (YXZ, ZYX). */
  readonly sign: 1 | -1;
}

function axisOf(i: AxisIndex): string {
  return AXIS_LETTERS[i].toUpperCase();
}

/**
 * The words of a convention's gimbal. Only the Euler order and the axes matter: the component
 * order of a quaternion names no angle.
 */
export function gimbalWords(c: Convention = COURSE): GimbalWords {
  const axes = intrinsicAxes(c.euler);
  const at = (r: Ring): AxisIndex => axes[RINGS.indexOf(r)] ?? 0;
  const course = c.euler === "YXZ";
  const letter = (r: Ring): string => AXIS_LETTERS[at(r)];
  const byRing = (f: (r: Ring) => string): Record<Ring, string> => ({
    yaw: f("yaw"),
    pitch: f("pitch"),
    roll: f("roll"),
  });
  const name = course ? { yaw: "yaw", pitch: "pitch", roll: "roll" } : byRing(letter);
  const symbol = course ? { yaw: "ψ", pitch: "ϑ", roll: "φ" } : byRing(letter);
  const label = course
    ? { yaw: "yaw ψ", pitch: "pitch ϑ", roll: "roll φ" }
    : byRing((r) => `${letter(r)} (${PLACE[r]})`);
  // The outer ring turns about a fixed axis of the convention; in the picture it is that axis
  // in the course's frame, vertical when it is the scene's y.
  const first = at("yaw");
  const unit = vec3(first === 0 ? 1 : 0, first === 1 ? 1 : 0, first === 2 ? 1 : 0);
  const up = Math.abs(vecFromAxes(unit, c.axes).y) === 1;
  // R_i(a) R_j(±90°) R_k(c) = R_i(a ± s c) R_j(±90°), s = +1 for a cyclic i, j, k (XYZ):
  // R_j(90°) takes e_k to e_j × e_k = s e_i.
  const [i, j] = axes;
  const sign = (j - i + 3) % 3 === 1 ? 1 : -1;
  return {
    euler: c.euler,
    course,
    name,
    label,
    title: course ? { yaw: "Yaw ψ", pitch: "Pitch ϑ", roll: "Roll φ" } : label,
    symbol,
    axis: byRing((r) => axisOf(at(r))),
    sharedAxis: up ? "vertical axis" : `${axisOf(first)} axis`,
    pair: `${name.yaw} and ${name.roll}`,
    sign,
  };
}

/** The first letter in capitals, for a sentence that starts with a name. */
function capital(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}

/** "Yaw and roll" in the course; "The x (outer) and z (inner) rings" in another order. */
export function pairSubject(w: GimbalWords): string {
  return w.course ? capital(w.pair) : `The ${w.label.yaw} and ${w.label.roll} rings`;
}

/** "pitch"; "the middle angle, y": the angle whose ±90° is the lock. */
export function middlePhrase(w: GimbalWords): string {
  return w.course ? "pitch" : `the middle angle, ${w.name.pitch},`;
}

export interface GimbalLockFacts {
  /** The orientation shown. */
  readonly q: Quat;
  /** The middle angle in degrees, in [−90°, 90°]: pitch in the course's order. */
  readonly pitch: number;
  /** |pitch| is 90° to the readout's precision (gimbal.ts isLocked). */
  readonly locked: boolean;
  /** Within the warning band of the lock, not at it. */
  readonly near: boolean;
  readonly mode: "euler" | "quaternion";
  /** At the lock: the combination left ("ψ − φ") and its value, degrees. */
  readonly lock?: { readonly combination: string; readonly value: number } | undefined;
  /** With the comparison open: its t and how far apart the two orientations are, degrees. */
  readonly compare?: { readonly t: number; readonly apart: number } | undefined;
  readonly view: Quat;
  /** The order's names (gimbalWords); the course's yaw, pitch and roll without them. */
  readonly words?: GimbalWords | undefined;
}

function lockLines(f: GimbalLockFacts): string[] {
  const w = f.words ?? gimbalWords();
  const n = w.name;
  if (f.locked) {
    const left = f.lock ? ` Only ${f.lock.combination} = ${degreesWords(f.lock.value)} matters.` : "";
    const head = `${pairSubject(w)} now turn about the same ${w.sharedAxis}: gimbal lock.`;
    return f.mode === "quaternion"
      ? [head, `The Euler reading is singular here: it says ${n.roll} 0 and puts the whole turn in ${n.yaw}.`]
      : [`${head}${left}`];
  }
  const away = degreesWords(90 - Math.abs(f.pitch));
  const side = f.pitch < 0 ? `${MINUS}90°` : "90°";
  const middle = middlePhrase(w);
  if (f.near) {
    return [
      f.mode === "quaternion"
        ? `Near gimbal lock: ${middle} is ${away} from ${side}, so a small turn of the plane can swing ${w.pair} far.`
        : `Near gimbal lock: ${middle} is ${away} from ${side}, so the ${w.pair} axes are only ${away} apart.`,
    ];
  }
  const merge = w.course ? "" : `, where ${w.pair} would merge`;
  return [
    `No gimbal lock: ${middle} is ${degreesWords(f.pitch)}, far from ±90°${merge}, and the three rings turn about three different axes.`,
  ];
}

export function summarizeGimbalLock(f: GimbalLockFacts): string[] {
  const lines = [planeSentence(f.q, f.view), ...lockLines(f)];
  if (f.compare) {
    const t = (Math.round(f.compare.t * 100) / 100).toFixed(2);
    const apart = Math.round(f.compare.apart);
    lines.push(
      apart === 0
        ? `At t = ${t} the Euler-angle path and slerp agree.`
        : `At t = ${t} the Euler-angle path and slerp are ${String(apart)}° apart.`,
    );
  }
  return lines;
}

/** The keys: in quaternion mode the arrows turn the plane, otherwise the view. */
export function gimbalLockKeys(mode: "euler" | "quaternion"): readonly KeyHelp[] {
  return [
    mode === "quaternion"
      ? { keys: KEY_HELP.arrows, does: "Turn the plane by 5° about the screen's axes (quaternion mode)." }
      : { keys: KEY_HELP.arrows, does: "Turn the view (the angles are set on the sliders)." },
    { keys: "Shift+arrow keys", does: "Turn the view." },
    { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
  ];
}

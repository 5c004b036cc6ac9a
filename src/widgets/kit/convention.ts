/**
 * The convention the page writes rotations in, for every widget: which one is active, the
 * news when it changes, and readouts and typed fields in it. The math is in
 * src/math/convention.ts; here it meets text. A widget keeps its state in the course's own
 * convention and converts only as it writes a number on screen or reads one typed in, so a
 * switch changes what is shown and never the rotation itself.
 */
import type { Convention } from "../../math/convention";
import type { AxisIndex } from "../../math/convention";
import {
  appliedAxes,
  AXIS_LETTERS,
  axisFromAxes,
  axisToAxes,
  COURSE,
  eulerToConvention,
  componentNames,
  presetOf,
  quatFromConvention,
  quatToConvention,
  sameConvention,
  vecFromAxes,
  vecToAxes,
} from "../../math/convention";
import type { AttrSpec, AttrValue } from "../../core/schema";
import { formatNumber } from "../../core/url-state";
import { parseQuat, parseQuatExact, parseQuatSyntax, parseVec3 } from "../../math/parse";
import type { ExactQuat } from "../../math/exact";
import { eQuat } from "../../math/exact";
import type { Quat } from "../../math/quat";
import { quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { vec3 } from "../../math/vec3";
import { DIGITS, orderWords, setComponentOrder, showNumber } from "./format";
import { CONVENTION } from "./strings";

/** Dispatched on window when the active convention changes; detail is the new Convention. */
export const CONVENTION_EVENT = "rotations:convention";

let active: Convention = COURSE;
let inUrl: Convention = COURSE;

/** The convention the page's URL was written in when it loaded (its ?convention=, or the course's). */
export function urlConvention(): Convention {
  return inUrl;
}

/** Set once by the shell, before any widget reads the URL. */
export function setUrlConvention(c: Convention): void {
  inUrl = c;
}

export function activeConvention(): Convention {
  return active;
}

/** Makes `c` the page's convention and tells every widget, if it differs from the active one. */
export function setActiveConvention(c: Convention): void {
  if (sameConvention(c, active)) return;
  active = c;
  setComponentOrder(c.order);
  window.dispatchEvent(new CustomEvent<Convention>(CONVENTION_EVENT, { detail: c }));
}

/** Calls `listener` after each change of convention; returns the unsubscribe. */
export function onConventionChange(listener: (c: Convention) => void): () => void {
  const handler = (e: Event): void => {
    listener((e as CustomEvent<Convention>).detail);
  };
  window.addEventListener(CONVENTION_EVENT, handler);
  return () => {
    window.removeEventListener(CONVENTION_EVENT, handler);
  };
}

/** The convention's name: a tool's ("Unity"), or its three choices. */
export function conventionName(c: Convention = active): string {
  const preset = presetOf(c);
  if (preset) return CONVENTION.presets[preset];
  return `${CONVENTION.order[c.order]}; ${CONVENTION.axes[c.axes]}; ${CONVENTION.euler[c.euler]}`;
}

/** What a readout says it is in: "(x, y, z, w), Unity". */
export function conventionTag(
  c: Convention = active,
  { axes = true }: { readonly axes?: boolean } = {},
): string {
  const order = `(${componentNames(c.order).join(", ")})`;
  return axes ? `${order}, ${conventionName(c)}` : order;
}

/**
 * A course rotation as the convention writes it, each component to `decimals`: "(0.0000,
 * 0.0000, 0.7071, 0.7071)" in three.js for a quarter turn about z. With `axes: false` only
 * the order changes: for a quaternion of the algebra, which lives in no frame.
 */
export function showQuatIn(
  q: Quat,
  c: Convention = active,
  { decimals = DIGITS, axes = true }: { readonly decimals?: number; readonly axes?: boolean } = {},
): string {
  const n = quatToConvention(q, axes ? c : { ...c, axes: "course" });
  return `(${n.map((v) => showNumber(v, decimals)).join(", ")})`;
}

/** A course vector in the convention's axes. */
export function showVecIn(v: Vec3, c: Convention = active, decimals = DIGITS): string {
  const w = vecToAxes(v, c.axes);
  return `(${[w.x, w.y, w.z].map((n) => showNumber(n, decimals)).join(", ")})`;
}

/** The components of a course rotation in the convention, for a field's text or a URL. */
export function quatComponentsIn(
  q: Quat,
  c: Convention = active,
  axes = true,
): [number, number, number, number] {
  return quatToConvention(q, axes ? c : { ...c, axes: "course" });
}

/**
 * What a student typed, in the convention, as a course rotation. Four numbers are read in the
 * convention's order; a sum such as "0.5 + 0.5i − 0.5j + 0.5k" says which part is which and is
 * read as written. Either is then taken from the convention's axes. Throws parseQuat's errors.
 */
export function parseQuatIn(text: string, c: Convention = active, axes = true): Quat {
  const q = parseQuat(text);
  const listed = c.order === "xyzw" && parseQuatSyntax(text).length === 4;
  // parseQuat read the four numbers a, b, c, d as w, x, y, z; in x, y, z, w order d is w.
  const inOrder = listed ? quat(q.z, q.w, q.x, q.y) : q;
  const n: [number, number, number, number] = [inOrder.w, inOrder.x, inOrder.y, inOrder.z];
  return quatFromConvention(n, { order: "wxyz", axes: axes ? c.axes : "course", euler: c.euler });
}

/** A rotation axis typed in the convention's axes, as a course axis. Throws parseVec3's errors. */
export function parseAxisIn(text: string, c: Convention = active): Vec3 {
  return axisFromAxes(parseVec3(text), c.axes);
}

/** A course axis in the convention's axes, for a readout. */
export function showAxisIn(v: Vec3, c: Convention = active, decimals = DIGITS): string {
  const w = axisToAxes(v, c.axes);
  return `(${[w.x, w.y, w.z].map((n) => showNumber(n, decimals)).join(", ")})`;
}

export interface EulerShown {
  /** "yaw 30°, pitch 0°, roll 0°" in the course; "x 0°, y 30°, z 0° (intrinsic XYZ)" in another order. */
  readonly text: string;
  /** The angles in TeX, named as in the text: (ψ, ϑ, φ) = (…) or (x, y, z) = (…). */
  readonly tex: string;
  readonly locked: boolean;
}

/**
 * A course rotation's Euler angles as the convention reads them: in its axes and its order,
 * listed in the order they are applied, each rounded by `show` (degrees in, text out).
 */
export function eulerIn(q: Quat, show: (deg: number) => string, c: Convention = active): EulerShown {
  const r = eulerToConvention(q, c);
  const deg = (i: AxisIndex): number => [r.angles.x, r.angles.y, r.angles.z][i]! * (180 / Math.PI);
  const axes = appliedAxes(c.euler);
  if (c.euler === "YXZ") {
    const [yaw, pitch, roll] = axes.map((i) => show(deg(i)));
    return {
      text: `yaw ${yaw}, pitch ${pitch}, roll ${roll}${r.locked ? ` (${CONVENTION.eulerLockedCourse})` : ""}`,
      tex: `(\\psi, \\vartheta, \\varphi) = (${axes.map((i) => texDegrees(show(deg(i)))).join(", ")})`,
      locked: r.locked,
    };
  }
  const letters = axes.map((i) => AXIS_LETTERS[i]);
  const text = axes.map((i) => `${AXIS_LETTERS[i]} ${show(deg(i))}`).join(", ");
  return {
    text: `${text} (${CONVENTION.euler[c.euler]})${r.locked ? `; ${CONVENTION.eulerLocked}` : ""}`,
    tex: `(${letters.map((l) => `\\theta_${l}`).join(", ")}) = (${axes.map((i) => texDegrees(show(deg(i)))).join(", ")})`,
    locked: r.locked,
  };
}

function texDegrees(shown: string): string {
  return shown.replace("\u2212", "-").replace("°", "^\\circ");
}

/**
 * A course axis named by its letter ("Y"), as the convention names the same turn's axis: "Z" in
 * a z-up frame, "−Y" in Unity's mirrored axes (the same angle about it turns the other way).
 */
export function axisNameIn(letter: string, c: Convention = active): string {
  const index = ["X", "Y", "Z"].indexOf(letter.toUpperCase());
  if (index < 0) return letter;
  const v = axisToAxes(vec3(index === 0 ? 1 : 0, index === 1 ? 1 : 0, index === 2 ? 1 : 0), c.axes);
  const parts: [number, string][] = [
    [v.x, "X"],
    [v.y, "Y"],
    [v.z, "Z"],
  ];
  const [value, name] = parts.find(([n]) => n !== 0) ?? [1, letter];
  return value < 0 ? `\u2212${name}` : name;
}

/**
 * The exact value of a quaternion of the algebra typed in the convention's component order
 * (parseQuatExact reads four numbers w first); undefined where it has none. Throws its errors.
 */
export function parseQuatExactIn(text: string, c: Convention = active): ExactQuat | undefined {
  const e = parseQuatExact(text);
  if (!e || c.order === "wxyz" || parseQuatSyntax(text).length !== 4) return e;
  return eQuat(e.z, e.w, e.x, e.y);
}

/** The course's axis direction named by its letter ("z"), as the convention names that direction: "−z" in Unity. */
export function pointAxisNameIn(letter: "x" | "y" | "z", c: Convention = active): string {
  const v = vecToAxes(vec3(letter === "x" ? 1 : 0, letter === "y" ? 1 : 0, letter === "z" ? 1 : 0), c.axes);
  const [value, name] = (
    [
      [v.x, "x"],
      [v.y, "y"],
      [v.z, "z"],
    ] as const
  ).find(([n]) => n !== 0) ?? [1, letter];
  return value < 0 ? `\u2212${name}` : name;
}

/** A vector typed in the convention's axes, as a course vector. Throws parseVec3's errors. */
export function parseVecIn(text: string, c: Convention = active): Vec3 {
  return vecFromAxes(parseVec3(text), c.axes);
}

/** The note in a widget's bar: which convention its numbers are in. */
export function conventionNoteText(c: Convention, space: Space): string {
  return space === "algebra"
    ? CONVENTION.noteAlgebra(conventionTag(c, { axes: false }))
    : CONVENTION.note(conventionTag(c));
}

/* ------------------------------------------------------------------ attributes and URLs */

/**
 * How much of a convention an attribute follows: a rotation or a vector of the 3D views all of
 * it ("full"), a quaternion of the algebra only its order, a point of the complex plane or any
 * other kind of value none. A widget may refine this for a value whose meaning depends on its
 * state (an exercise's answer is a complex number for one kind and a rotation for another).
 */
export type Space = "full" | "axial" | "algebra" | "none";

export function spaceOf(spec: AttrSpec): Space {
  if (spec.type === "quat") return spec.space === "algebra" ? "algebra" : "full";
  if (spec.type === "vec3")
    return spec.space === "plane" ? "none" : spec.space === "axial" ? "axial" : "full";
  return "none";
}

const EXACT = 1e-12;
const SURDS: readonly [number, string][] = [
  [Math.SQRT2, "√2"],
  [Math.SQRT1_2, "√2/2"],
  [Math.sqrt(3) / 2, "√3/2"],
];

/** A number for a field or a link: √2/2 and √3/2 by name (as the lessons write them), else 10 digits. */
function fieldNumber(n: number): string {
  for (const [value, name] of SURDS) {
    if (Math.abs(Math.abs(n) - value) < EXACT) return n < 0 ? `-${name}` : name;
  }
  return formatNumber(n);
}

/**
 * The text of a course value in convention `c`, as a field shows it and the URL carries it;
 * undefined when the value does not follow conventions (it keeps the text it had).
 */
export function attrTextIn(value: AttrValue, space: Space, c: Convention = active): string | undefined {
  if (space === "none" || typeof value !== "object") return undefined;
  if ("w" in value) {
    const n = quatToConvention(value, space === "full" ? c : { ...c, axes: "course" });
    return n.map(fieldNumber).join(",");
  }
  const v = space === "axial" ? axisToAxes(value, c.axes) : vecToAxes(value, c.axes);
  return [v.x, v.y, v.z].map(fieldNumber).join(",");
}

/** A URL's text, written in convention `c`, as a course value; throws the parser's errors. */
export function attrFromText(text: string, value: AttrValue, space: Space, c: Convention): AttrValue {
  if (space === "none" || typeof value !== "object") return value;
  if ("w" in value) return parseQuatIn(text, c, space === "full");
  return space === "axial" ? parseAxisIn(text, c) : parseVecIn(text, c);
}

const ORDER_WORDS = /\((?:w, x, y, z|x, y, z, w)\)/gu;
const HAS_ORDER_WORDS = /\((?:w, x, y, z|x, y, z, w)\)/u;

/**
 * Keeps the component order named in a label or placeholder ("Quaternion q (w, x, y, z)") the
 * active one, now and after each switch: a field says the order it reads.
 */
export function followOrderWords(target: HTMLElement, attr?: "placeholder"): void {
  const template = attr === undefined ? target.textContent : (target.getAttribute(attr) ?? "");
  if (!HAS_ORDER_WORDS.test(template)) return;
  const write = (): void => {
    const text = template.replace(ORDER_WORDS, orderWords());
    if (attr === undefined) target.textContent = text;
    else target.setAttribute(attr, text);
  };
  write();
  onConventionChange(write);
}

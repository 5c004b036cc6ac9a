/**
 * The convention the page writes rotations in, for every widget: which one is active, the
 * news when it changes, and readouts and typed fields in it. The math is in
 * src/math/convention.ts; here it meets text. A widget keeps its state in the course's own
 * convention and converts only as it writes a number on screen or reads one typed in, so a
 * switch changes what is shown and never the rotation itself.
 */
import type { Convention } from "../../math/convention";
import {
  COURSE,
  componentNames,
  presetOf,
  quatFromConvention,
  quatToConvention,
  sameConvention,
  vecFromAxes,
  vecToAxes,
} from "../../math/convention";
import { parseQuat, parseQuatSyntax, parseVec3 } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { DIGITS, showNumber } from "./format";
import { CONVENTION } from "./strings";

/** Dispatched on window when the active convention changes; detail is the new Convention. */
export const CONVENTION_EVENT = "rotations:convention";

let active: Convention = COURSE;

export function activeConvention(): Convention {
  return active;
}

/** Makes `c` the page's convention and tells every widget, if it differs from the active one. */
export function setActiveConvention(c: Convention): void {
  if (sameConvention(c, active)) return;
  active = c;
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

/** A vector typed in the convention's axes, as a course vector. Throws parseVec3's errors. */
export function parseVecIn(text: string, c: Convention = active): Vec3 {
  return vecFromAxes(parseVec3(text), c.axes);
}

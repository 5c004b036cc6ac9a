/**
 * Conventions: how other tools write the rotations of this course. A rotation here is always
 * held in the course's own convention (w first; right-handed, y up, the viewer on +z; Euler
 * angles intrinsic Y, X, Z); a convention only changes how it is written and read, so every
 * function below converts at the edge and back, and nothing else in `src/math` knows of them.
 *
 * Three independent choices make a convention:
 * - the component order of a quaternion's four numbers (w first, or w last as in three.js,
 *   Unity, gl-matrix, SciPy and ROS);
 * - the axes: the course's right-handed y-up frame, Unity's left-handed y-up frame with z
 *   pointing away from the viewer, or a right-handed z-up frame (Blender, ROS);
 * - the Euler order: which axes the three angles turn about, and in what order.
 */
import type { Quat } from "./quat";
import { conj, mul, quat } from "./quat";
import type { Vec3 } from "./vec3";
import { vec3 } from "./vec3";
import { toMat3 } from "./mat3";
// The course's own reading (yaw, pitch, roll) keeps its angles in the same ranges.
import { angle, LOCK_TOLERANCE, wrap } from "./euler";

export type ComponentOrder = "wxyz" | "xyzw";
export type Axes = "course" | "unity" | "zup";
/**
 * - `YXZ`: intrinsic Y, then X, then Z (yaw, pitch, roll), the course's and three.js's 'YXZ'.
 * - `unity`: Unity's `Quaternion.Euler(x, y, z)`, "z degrees around the z axis, x degrees
 *   around the x axis, and y degrees around the y axis", extrinsic Z, X, Y: the same rotations
 *   as intrinsic Y, X, Z, taken in Unity's own axes.
 * - `XYZ`: intrinsic X, then Y, then Z, three.js's default `Euler` order (and Blender's).
 * - `ZYX`: intrinsic Z, then Y, then X: aerospace yaw, pitch, roll (ROS's fixed-axis roll,
 *   pitch, yaw is the same rotation).
 */
export type EulerOrder = "YXZ" | "unity" | "XYZ" | "ZYX";

export interface Convention {
  readonly order: ComponentOrder;
  readonly axes: Axes;
  readonly euler: EulerOrder;
}

export const COMPONENT_ORDERS: readonly ComponentOrder[] = ["wxyz", "xyzw"];
export const AXES: readonly Axes[] = ["course", "unity", "zup"];
export const EULER_ORDERS: readonly EulerOrder[] = ["YXZ", "unity", "XYZ", "ZYX"];

/** The course's convention: what the slides write, and what every lesson's content is in. */
export const COURSE: Convention = Object.freeze({ order: "wxyz", axes: "course", euler: "YXZ" });

export type PresetId = "course" | "three" | "unity" | "blender" | "ros";

/** The tools the students meet, each as one convention. */
export const PRESETS: Readonly<Record<PresetId, Convention>> = Object.freeze({
  course: COURSE,
  three: Object.freeze({ order: "xyzw", axes: "course", euler: "XYZ" }),
  unity: Object.freeze({ order: "xyzw", axes: "unity", euler: "unity" }),
  blender: Object.freeze({ order: "wxyz", axes: "zup", euler: "XYZ" }),
  ros: Object.freeze({ order: "xyzw", axes: "zup", euler: "ZYX" }),
});

export const PRESET_IDS = Object.keys(PRESETS) as PresetId[];

export function sameConvention(a: Convention, b: Convention): boolean {
  return a.order === b.order && a.axes === b.axes && a.euler === b.euler;
}

/** The preset a convention is, if it is one. */
export function presetOf(c: Convention): PresetId | undefined {
  return PRESET_IDS.find((id) => sameConvention(PRESETS[id], c));
}

/* ------------------------------------------------------------------ axes */

/**
 * A vector in the course's axes, written in `axes`.
 * - Unity looks along +z with x to the right and y up, so the course's "toward you" (+z) is
 *   Unity's −z: a mirror, which is why Unity is left-handed.
 * - Blender's front view looks along +y with x to the right and z up: the course's +z
 *   (toward you) is −y and its +y (up) is +z. A turn, so the frame stays right-handed.
 */
export function vecToAxes(v: Vec3, axes: Axes): Vec3 {
  switch (axes) {
    case "course":
      return v;
    case "unity":
      return vec3(v.x, v.y, -v.z);
    case "zup":
      return vec3(v.x, -v.z, v.y);
  }
}

/** The inverse of vecToAxes: a vector written in `axes`, in the course's axes. */
export function vecFromAxes(v: Vec3, axes: Axes): Vec3 {
  switch (axes) {
    case "course":
      return v;
    case "unity":
      return vec3(v.x, v.y, -v.z);
    case "zup":
      return vec3(v.x, v.z, -v.y);
  }
}

/**
 * A rotation's axis, written in `axes`: an axial vector, which a mirror flips as well as maps,
 * so that the same angle about it is the same turn (the vector part of quatToAxes).
 */
export function axisToAxes(v: Vec3, axes: Axes): Vec3 {
  const w = vecToAxes(v, axes);
  return axes === "unity" ? vec3(-w.x, -w.y, -w.z) : w;
}

export function axisFromAxes(v: Vec3, axes: Axes): Vec3 {
  const w = vecFromAxes(v, axes);
  return axes === "unity" ? vec3(-w.x, -w.y, -w.z) : w;
}

/**
 * A rotation quaternion in the course's axes, written in `axes`: the one that turns the
 * converted vector to the converted image. A change of axes M maps the rotation R to M R Mᵀ;
 * its quaternion keeps w and maps the vector part as an axis, an axial vector, which a mirror
 * (det M = −1) also flips: in Unity (w, x, y, z) becomes (w, −x, −y, z).
 */
export function quatToAxes(q: Quat, axes: Axes): Quat {
  const v = vecToAxes(vec3(q.x, q.y, q.z), axes);
  const s = axes === "unity" ? -1 : 1;
  return quat(q.w, s * v.x, s * v.y, s * v.z);
}

export function quatFromAxes(q: Quat, axes: Axes): Quat {
  const v = vecFromAxes(vec3(q.x, q.y, q.z), axes);
  const s = axes === "unity" ? -1 : 1;
  return quat(q.w, s * v.x, s * v.y, s * v.z);
}

/* ------------------------------------------------------------------ components */

/** q's four numbers in the order of `order`. */
export function toComponents(q: Quat, order: ComponentOrder): [number, number, number, number] {
  return order === "wxyz" ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w];
}

export function fromComponents(c: readonly [number, number, number, number], order: ComponentOrder): Quat {
  return order === "wxyz" ? quat(c[0], c[1], c[2], c[3]) : quat(c[3], c[0], c[1], c[2]);
}

/** The names of the components in their order, for a readout's heading: "w, x, y, z". */
export function componentNames(order: ComponentOrder): readonly string[] {
  return order === "wxyz" ? ["w", "x", "y", "z"] : ["x", "y", "z", "w"];
}

/** A course quaternion as a convention writes it: its axes, then its order. */
export function quatToConvention(q: Quat, c: Convention): [number, number, number, number] {
  return toComponents(quatToAxes(q, c.axes), c.order);
}

export function quatFromConvention(n: readonly [number, number, number, number], c: Convention): Quat {
  return quatFromAxes(fromComponents(n, c.order), c.axes);
}

/* ------------------------------------------------------------------ Euler orders */

export type AxisIndex = 0 | 1 | 2;
export const AXIS_LETTERS = ["x", "y", "z"] as const;
export type AxisLetter = (typeof AXIS_LETTERS)[number];

/** Angles in radians, by the axis each one turns about. */
export interface AxisAngles {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface EulerOrderReading {
  readonly angles: AxisAngles;
  /** The middle angle is ±90° (within the tolerance): the first and the last axis coincide. */
  readonly locked: boolean;
}

/**
 * The axes of an order as intrinsic turns, outermost ring first: q = q₁(a₁) q₂(a₂) q₃(a₃).
 * Unity's extrinsic Z, X, Y is intrinsic Y, X, Z: turns about the world's axes in one order
 * are turns about the moving axes in the reverse order.
 */
export function intrinsicAxes(order: EulerOrder): readonly [AxisIndex, AxisIndex, AxisIndex] {
  switch (order) {
    case "YXZ":
    case "unity":
      return [1, 0, 2];
    case "XYZ":
      return [0, 1, 2];
    case "ZYX":
      return [2, 1, 0];
  }
}

/** The axes in the order the angles are applied to a body (Unity's: z, x, y). */
export function appliedAxes(order: EulerOrder): readonly [AxisIndex, AxisIndex, AxisIndex] {
  const [a, b, c] = intrinsicAxes(order);
  return order === "unity" ? [c, b, a] : [a, b, c];
}

/** Whether the order turns about the world's fixed axes (extrinsic), as Unity's does. */
export function isExtrinsic(order: EulerOrder): boolean {
  return order === "unity";
}

function angleOf(a: AxisAngles, i: AxisIndex): number {
  return i === 0 ? a.x : i === 1 ? a.y : a.z;
}

function component(q: Quat, i: AxisIndex): number {
  return i === 0 ? q.x : i === 1 ? q.y : q.z;
}

function axisTurn(i: AxisIndex, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return quat(Math.cos(angle / 2), i === 0 ? s : 0, i === 1 ? s : 0, i === 2 ? s : 0);
}

function byAxis(i: AxisIndex, a: number, j: AxisIndex, b: number, k: AxisIndex, c: number): AxisAngles {
  const out = [0, 0, 0];
  out[i] = a;
  out[j] = b;
  out[k] = c;
  return { x: out[0] ?? 0, y: out[1] ?? 0, z: out[2] ?? 0 };
}

/** The rotation of Euler angles in an order, in the axes the angles are measured in. */
export function fromEulerOrder(angles: AxisAngles, order: EulerOrder): Quat {
  const [i, j, k] = intrinsicAxes(order);
  return mul(
    mul(axisTurn(i, angleOf(angles, i)), axisTurn(j, angleOf(angles, j))),
    axisTurn(k, angleOf(angles, k)),
  );
}

/**
 * The Euler angles of q in an order: the first and last in (−π, π], the middle in [−π/2, π/2].
 *
 * With R = R_i(a) R_j(b) R_k(c) and s = +1 when (i, j, k) is a cyclic order (XYZ) and −1
 * otherwise (YXZ, ZYX): R[i][k] = s sin b, (R[j][k], R[k][k]) = cos b (−s sin a, cos a). As in
 * toEuler (the course's YXZ), b comes from atan2 with |(R[j][k], R[k][k])| rather than asin,
 * which loses half its digits near ±90°, and c from what is left of q once a and b are undone.
 *
 * At the lock (b = ±90°) the first and the last axis coincide and only their sum or
 * difference is determined: c = 0, and a is read from (R[k][j], R[j][j]) = (s sin, cos)(a ± c).
 */
export function toEulerOrder(
  q: Quat,
  order: EulerOrder,
  tolerance: number = LOCK_TOLERANCE,
): EulerOrderReading {
  const [i, j, k] = intrinsicAxes(order);
  const m = toMat3(q);
  const at = (r: AxisIndex, c: AxisIndex): number => m[3 * r + c] ?? 0;
  const s = (j - i + 3) % 3 === 1 ? 1 : -1;
  const b = Math.atan2(s * at(i, k), Math.hypot(at(j, k), at(k, k)));
  if (Math.PI / 2 - Math.abs(b) <= tolerance) {
    return { angles: byAxis(i, angle(s * at(k, j), at(j, j)), j, b, k, 0), locked: true };
  }
  const a = angle(-s * at(j, k), at(k, k));
  const rest = mul(conj(mul(axisTurn(i, a), axisTurn(j, b))), q);
  const c = wrap(2 * Math.atan2(component(rest, k), rest.w));
  return { angles: byAxis(i, a, j, b, k, c), locked: false };
}

/** The Euler angles of a course rotation in a convention: in its axes and its order. */
export function eulerToConvention(q: Quat, c: Convention, tolerance?: number): EulerOrderReading {
  return toEulerOrder(quatToAxes(q, c.axes), c.euler, tolerance);
}

/** The course rotation of Euler angles written in a convention. */
export function eulerFromConvention(angles: AxisAngles, c: Convention): Quat {
  return quatFromAxes(fromEulerOrder(angles, c.euler), c.axes);
}

/* ------------------------------------------------------------------ as text (URL, storage) */

/**
 * A convention as a URL or the progress store writes it: a preset's name ("unity"), or the
 * three choices ("xyzw,zup,YXZ"). Anything else is undefined, never an error.
 */
export function parseConvention(text: string): Convention | undefined {
  const t = text.trim();
  if (Object.hasOwn(PRESETS, t)) return PRESETS[t as PresetId];
  const parts = t.split(",");
  if (parts.length !== 3) return undefined;
  const [order, axes, euler] = parts as [string, string, string];
  if (!(COMPONENT_ORDERS as readonly string[]).includes(order)) return undefined;
  if (!(AXES as readonly string[]).includes(axes)) return undefined;
  if (!(EULER_ORDERS as readonly string[]).includes(euler)) return undefined;
  return { order: order as ComponentOrder, axes: axes as Axes, euler: euler as EulerOrder };
}

export function formatConvention(c: Convention): string {
  return presetOf(c) ?? `${c.order},${c.axes},${c.euler}`;
}

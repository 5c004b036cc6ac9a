/**
 * What <axis-angle> computes and says, without the DOM: q = (cos θ/2, sin θ/2 · r̂), and the
 * same rotation as yaw–pitch–roll (3 numbers) and as a matrix (9), so the lesson's "why four
 * values?" can be seen side by side; as text for the screen reader and as TeX for the eye. Pure, so that the build
 * typesets the starting readout and unit tests check it. The math is src/math; degrees
 * appear only here, at the edge the student sees.
 */
import type { EulerReading } from "../../math/euler";
import { toEuler } from "../../math/euler";
import type { Mat3 } from "../../math/mat3";
import { toMat3 } from "../../math/mat3";
import type { Quat } from "../../math/quat";
import { fromAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { normalize } from "../../math/vec3";
import type { Convention } from "../../math/convention";
import { axisToAxes, quatToAxes } from "../../math/convention";
import { activeConvention, eulerIn } from "../kit/convention";
import {
  DEG_PER_RAD,
  inOrder,
  MINUS,
  RAD_PER_DEG,
  showAngle,
  showNumber,
  showQuat,
  showVec,
  texNumber,
} from "../kit/format";

export interface AxisAngleState {
  /** The unit axis r̂. */
  readonly axis: Vec3;
  /** Degrees, as set. */
  readonly angle: number;
  readonly q: Quat;
  readonly m: Mat3;
  /** Yaw, pitch, roll of src/math/euler.ts, in radians. */
  readonly euler: EulerReading;
}

export function stateOf(axis: Vec3, angleDeg: number): AxisAngleState {
  const q = fromAxisAngle(axis, angleDeg * RAD_PER_DEG);
  return { axis: normalize(axis), angle: angleDeg, q, m: toMat3(q), euler: toEuler(q) };
}

export interface ReadoutLine {
  readonly name: "axis" | "angle" | "q" | "euler" | "matrix";
  readonly text: string;
}

/** An Euler angle, to a tenth of a degree: the readout compares representations, not digits. */
function eulerDegrees(rad: number): string {
  const t = (rad * DEG_PER_RAD).toFixed(1);
  return Number(t) === 0 ? "0.0" : t;
}

/**
 * The state as the active convention writes it: the axis, q and the matrix in its axes, the
 * Euler angles in its order. Converting q and the axis alike keeps q = (cos θ/2, sin θ/2 · r̂).
 */
export function shownIn(s: AxisAngleState, c: Convention = activeConvention()): AxisAngleState {
  if (c.axes === "course" && c.euler === "YXZ") return s;
  const q = quatToAxes(s.q, c.axes);
  return { ...s, axis: axisToAxes(s.axis, c.axes), q, m: toMat3(q) };
}

const eulerShown = (deg: number): string => showAngle(Number(eulerDegrees(deg * RAD_PER_DEG)));

export function readoutLines(s: AxisAngleState, course: Quat = s.q): ReadoutLine[] {
  const { q, m } = s;
  const row = (i: number): string =>
    [m[3 * i], m[3 * i + 1], m[3 * i + 2]].map((v) => showNumber(v ?? 0)).join(", ");
  return [
    { name: "axis", text: `axis r = ${showVec(s.axis)}` },
    { name: "angle", text: `angle θ = ${showAngle(s.angle)}` },
    { name: "q", text: `q = ${showQuat(q)}` },
    { name: "euler", text: eulerIn(course, eulerShown).text },
    { name: "matrix", text: `matrix rows: (${row(0)}), (${row(1)}), (${row(2)})` },
  ];
}

export function readoutTex(s: AxisAngleState, course: Quat = s.q): string {
  const { q, m } = s;
  const euler = eulerIn(course, (deg) =>
    showAngle(Number(eulerDegrees(deg * RAD_PER_DEG).replace(/\.0$/u, ""))),
  );
  const half = showAngle(s.angle / 2)
    .replace(MINUS, "-")
    .replace("°", "^\\circ");
  const r = [s.axis.x, s.axis.y, s.axis.z].map((c) => texNumber(c)).join(", ");
  const qs = inOrder(q)
    .map((c) => texNumber(c))
    .join(", ");
  const rows = [0, 1, 2]
    .map((i) => [0, 1, 2].map((j) => texNumber(m[3 * i + j] ?? 0)).join(" & "))
    .join(" \\\\ ");
  return (
    `\\begin{aligned} \\hat{\\mathbf r} &= (${r}) \\\\ ` +
    `q &= (\\cos ${half},\\ \\sin ${half}\\,\\hat{\\mathbf r}) \\\\ ` +
    `&= (${qs}) \\\\ ${euler.tex.replace(" = ", " &= ")} \\\\ ` +
    `R &= \\begin{pmatrix} ${rows} \\end{pmatrix} \\end{aligned}`
  );
}

export function describeState(s: AxisAngleState, course: Quat = s.q): string {
  const lines = readoutLines(s, course);
  return `${lines[1]?.text ?? ""} about ${lines[0]?.text ?? ""}: ${lines[2]?.text ?? ""}.`;
}

/** Rounds an axis for the URL: four decimals keep the direction within 0.01°. */
export function roundAxis(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 1e4) / 1e4 + 0;
  return { x: r(v.x), y: r(v.y), z: r(v.z) };
}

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

export function readoutLines(s: AxisAngleState): ReadoutLine[] {
  const { q, m, euler } = s;
  const [yaw, pitch, roll] = [euler.yaw, euler.pitch, euler.roll].map((a) =>
    showAngle(Number(eulerDegrees(a))),
  );
  const row = (i: number): string =>
    [m[3 * i], m[3 * i + 1], m[3 * i + 2]].map((v) => showNumber(v ?? 0)).join(", ");
  return [
    { name: "axis", text: `axis r = ${showVec(s.axis)}` },
    { name: "angle", text: `angle θ = ${showAngle(s.angle)}` },
    { name: "q", text: `q = ${showQuat(q)}` },
    {
      name: "euler",
      text:
        `yaw ${yaw ?? ""}, pitch ${pitch ?? ""}, roll ${roll ?? ""}` +
        (euler.locked ? " (gimbal lock: only yaw minus or plus roll is defined; roll shown as 0)" : ""),
    },
    { name: "matrix", text: `matrix rows: (${row(0)}), (${row(1)}), (${row(2)})` },
  ];
}

export function readoutTex(s: AxisAngleState): string {
  const { q, m, euler } = s;
  const ypr = [euler.yaw, euler.pitch, euler.roll]
    .map((a) => `${eulerDegrees(a).replace(/\.0$/u, "")}^\\circ`)
    .join(", ");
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
    `&= (${qs}) \\\\ (\\psi, \\vartheta, \\varphi) &= (${ypr}) \\\\ ` +
    `R &= \\begin{pmatrix} ${rows} \\end{pmatrix} \\end{aligned}`
  );
}

export function describeState(s: AxisAngleState): string {
  const lines = readoutLines(s);
  return `${lines[1]?.text ?? ""} about ${lines[0]?.text ?? ""}: ${lines[2]?.text ?? ""}.`;
}

/** Rounds an axis for the URL: four decimals keep the direction within 0.01°. */
export function roundAxis(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 1e4) / 1e4 + 0;
  return { x: r(v.x), y: r(v.y), z: r(v.z) };
}

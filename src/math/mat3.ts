/**
 * 3×3 rotation matrices, row-major: m[3·row + col]. The representation with 9 numbers for
 * 3 degrees of freedom, which the lesson compares with the quaternion's 4.
 */
import type { Quat } from "./quat";
import { normSq, normalize, quat } from "./quat";
import type { Vec3 } from "./vec3";
import { vec3 } from "./vec3";

export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];

/**
 * The matrix M with M v = rotate(q, v). Divides by |q|² so that a non-unit q gives the
 * same rotation as its normalized self, as q p q⁻¹ does. A zero q is a RangeError.
 */
export function toMat3(q: Quat): Mat3 {
  const n = normSq(q);
  if (!(n > 0 && Number.isFinite(n))) return toMat3(normalize(q));
  const s = 2 / n;
  const { w, x, y, z } = q;
  const xx = x * x * s;
  const yy = y * y * s;
  const zz = z * z * s;
  const xy = x * y * s;
  const xz = x * z * s;
  const yz = y * z * s;
  const wx = w * x * s;
  const wy = w * y * s;
  const wz = w * z * s;
  return [1 - yy - zz, xy - wz, xz + wy, xy + wz, 1 - xx - zz, yz - wx, xz - wy, yz + wx, 1 - xx - yy];
}

/**
 * The unit quaternion of a rotation matrix, by Shepperd's method (1978): of the four
 * combinations 1 + trace, 1 + 2m00 − trace, …, each equal to 4·(component)², it takes the
 * largest, so the square root and the division are always well conditioned, for every
 * rotation including half-turns, where the trace formula alone divides by ≈ 0. The
 * result is normalized (which also absorbs a slightly non-orthogonal matrix) and has
 * w ≥ 0. A matrix with a non-finite entry, or the wrong number of entries, is a RangeError.
 */
export function fromMat3(m: readonly number[]): Quat {
  if (m.length !== 9 || !m.every(Number.isFinite)) {
    throw new RangeError("a rotation matrix needs 9 finite entries");
  }
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m as Mat3;
  const trace = m00 + m11 + m22;
  let q;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + trace)); // s = 4w
    q = quat(s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s);
  } else if (m00 >= m11 && m00 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m00 - m11 - m22)); // s = 4x
    q = quat((m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s);
  } else if (m11 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m11 - m00 - m22)); // s = 4y
    q = quat((m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s);
  } else {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m22 - m00 - m11)); // s = 4z
    q = quat((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4);
  }
  const u = normalize(q);
  return u.w < 0 ? quat(-u.w, -u.x, -u.y, -u.z) : u;
}

/** M v for a row-major 3×3 matrix. */
export function mulVec(m: Mat3, v: Vec3): Vec3 {
  return vec3(
    m[0] * v.x + m[1] * v.y + m[2] * v.z,
    m[3] * v.x + m[4] * v.y + m[5] * v.z,
    m[6] * v.x + m[7] * v.y + m[8] * v.z,
  );
}

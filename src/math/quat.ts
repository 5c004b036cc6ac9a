/**
 * Quaternions, w FIRST, as on the slides: (w, x, y, z) = w + xi + yj + zk, the scalar
 * part w and the vector part v = (x, y, z). (three.js and gl-matrix store x, y, z, w; the
 * field names make the order impossible to confuse here.) The slides also write
 * q0 + q1 i + q2 j + q3 k: q0…q3 are w, x, y, z.
 *
 * Values are immutable plain objects. Every function returns a new one.
 */
import type { Vec3 } from "./vec3";
import * as V from "./vec3";

export interface Quat {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface AxisAngle {
  /** A unit vector. */
  readonly axis: Vec3;
  /** Radians, in [0, 2π]. */
  readonly angle: number;
}

export function quat(w: number, x: number, y: number, z: number): Quat {
  return { w, x, y, z };
}

/** (1, 0, 0, 0): applies no rotation, the reference orientation. */
export const IDENTITY: Quat = Object.freeze(quat(1, 0, 0, 0));

/** The pure quaternion (0, v) that stands for a vector in q p q⁻¹. */
export function pure(v: Vec3): Quat {
  return quat(0, v.x, v.y, v.z);
}

export function vectorPart(q: Quat): Vec3 {
  return V.vec3(q.x, q.y, q.z);
}

export function add(p: Quat, q: Quat): Quat {
  return quat(p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z);
}

export function sub(p: Quat, q: Quat): Quat {
  return quat(p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z);
}

export function scale(q: Quat, s: number): Quat {
  return quat(q.w * s, q.x * s, q.y * s, q.z * s);
}

/** −q: the same rotation as q, the other end of the same diameter of the unit sphere. */
export function neg(q: Quat): Quat {
  return quat(-q.w, -q.x, -q.y, -q.z);
}

/** q* = (w, −v). Not to be confused with −q. */
export function conj(q: Quat): Quat {
  return quat(q.w, -q.x, -q.y, -q.z);
}

/** The 4D dot product p·q = cos α for unit quaternions an angle α apart on the sphere. */
export function dot(p: Quat, q: Quat): number {
  return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
}

export function normSq(q: Quat): number {
  return dot(q, q);
}

export function isFiniteQuat(q: Quat): boolean {
  return Number.isFinite(q.w) && Number.isFinite(q.x) && Number.isFinite(q.y) && Number.isFinite(q.z);
}

function maxAbs(q: Quat): number {
  return Math.max(Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
}

/** q / m by division: for a subnormal m, 1/m overflows to Infinity, so no multiplication by it. */
function divide(q: Quat, m: number): Quat {
  return quat(q.w / m, q.x / m, q.y / m, q.z / m);
}

// normSq is safe to use directly inside this range; outside it the squares could have
// overflowed to Infinity or lost digits to subnormals, and we rescale first.
const SAFE_NORM_SQ_MIN = 1e-280;
const SAFE_NORM_SQ_MAX = 1e280;

/** |q| = √(q* q), without overflow or underflow for very large or tiny components. */
export function norm(q: Quat): number {
  const s = normSq(q);
  if (s > SAFE_NORM_SQ_MIN && s < SAFE_NORM_SQ_MAX) return Math.sqrt(s);
  const m = maxAbs(q);
  if (m === 0 || !Number.isFinite(m)) return m;
  return m * Math.sqrt(normSq(divide(q, m)));
}

/**
 * q / |q|. Throws a RangeError for zero (no direction) or non-finite input. Multiplying by
 * 1/√(w² + x² + y² + z²) as on the slides overflows for components near 1e155 and
 * underflows near 1e-155, so outside the safe range the components are rescaled first.
 */
export function normalize(q: Quat): Quat {
  const s = normSq(q);
  if (s > SAFE_NORM_SQ_MIN && s < SAFE_NORM_SQ_MAX) return scale(q, 1 / Math.sqrt(s));
  if (!isFiniteQuat(q)) throw new RangeError("cannot normalize a quaternion with a non-finite component");
  const m = maxAbs(q);
  if (m === 0) throw new RangeError("cannot normalize the zero quaternion: it is no rotation");
  const r = divide(q, m);
  return scale(r, 1 / Math.sqrt(normSq(r)));
}

/**
 * q⁻¹ = q* / (q q*). For a unit q this is just q*. Throws a RangeError for zero, which has
 * no inverse.
 */
export function inverse(q: Quat): Quat {
  const s = normSq(q);
  if (s > SAFE_NORM_SQ_MIN && s < SAFE_NORM_SQ_MAX) return scale(conj(q), 1 / s);
  if (!isFiniteQuat(q)) throw new RangeError("cannot invert a quaternion with a non-finite component");
  const m = maxAbs(q);
  if (m === 0) throw new RangeError("the zero quaternion has no inverse");
  // (q/m)⁻¹ = m q⁻¹, and q/m has norm between 1 and 2.
  const r = divide(q, m);
  return divide(scale(conj(r), 1 / normSq(r)), m);
}

/**
 * The Hamilton product pq: in scalar/vector form
 * (p0 q0 − p·q, p0 q + q0 p + p × q). The cross product is why pq ≠ qp.
 */
export function mul(p: Quat, q: Quat): Quat {
  return quat(
    p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
    p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
    p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
    p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
  );
}

/**
 * The rotation by `angle` radians about `axis` (right-handed): (cos θ/2, sin θ/2 · r̂). The
 * axis is normalized; a zero or non-finite axis, or a non-finite angle, is a RangeError.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  if (!Number.isFinite(angle)) throw new RangeError(`the angle must be a finite number, not ${angle}`);
  let r: Vec3;
  try {
    r = V.normalize(axis);
  } catch {
    throw new RangeError("a rotation axis must be a non-zero, finite vector");
  }
  const s = Math.sin(angle / 2);
  return quat(Math.cos(angle / 2), s * r.x, s * r.y, s * r.z);
}

/**
 * The axis and angle of q: angle = 2·atan2(|v|, w) in [0, 2π], so −1 gives 2π, and q, −q
 * give (θ, r) and (2π − θ, −r): the same rotation. atan2 keeps tiny angles precise where
 * 2·acos(w) would lose half their digits. When v = 0 there is no axis
 * to read, and +X is returned so that the axis is always a unit vector. Works for a
 * non-unit q (its scale cancels); a zero or non-finite q is a RangeError.
 */
export function toAxisAngle(q: Quat): AxisAngle {
  if (!isFiniteQuat(q)) throw new RangeError("a quaternion with a non-finite component has no axis or angle");
  const v = vectorPart(q);
  const s = V.length(v);
  if (s === 0) {
    if (q.w === 0) throw new RangeError("the zero quaternion is no rotation");
    return { axis: V.X_AXIS, angle: q.w > 0 ? 0 : 2 * Math.PI };
  }
  return { axis: V.normalize(v), angle: 2 * Math.atan2(s, q.w) };
}

/**
 * Rotates v by q: the vector part of q (0, v) q⁻¹. Because it divides by |q|², it is
 * right for a non-unit q too; q and −q give the same result. Expanded so that no
 * intermediate quaternion is allocated: with t = 2 (u × v),
 * q v q* = |q|² v + w t + u × t, and q v q⁻¹ is that divided by |q|².
 */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const n = normSq(q);
  if (!(n > SAFE_NORM_SQ_MIN && n < SAFE_NORM_SQ_MAX)) {
    // Zero, non-finite or out of range: normalize() rescales or says what is wrong.
    return rotate(normalize(q), v);
  }
  const { w, x, y, z } = q;
  const tx = 2 * (y * v.z - z * v.y);
  const ty = 2 * (z * v.x - x * v.z);
  const tz = 2 * (x * v.y - y * v.x);
  const inv = 1 / n;
  return V.vec3(
    v.x + (w * tx + y * tz - z * ty) * inv,
    v.y + (w * ty + z * tx - x * tz) * inv,
    v.z + (w * tz + x * ty - y * tx) * inv,
  );
}

/**
 * The slides' "practical formula" q p q*, kept so that the lessons can show what it does
 * for a non-unit q: it rotates AND scales by |q|². For a unit q it equals rotate(q, v).
 */
export function rotateByConjugate(q: Quat, v: Vec3): Vec3 {
  const n = normSq(q);
  const { w, x, y, z } = q;
  const tx = 2 * (y * v.z - z * v.y);
  const ty = 2 * (z * v.x - x * v.z);
  const tz = 2 * (x * v.y - y * v.x);
  return V.vec3(
    n * v.x + w * tx + y * tz - z * ty,
    n * v.y + w * ty + z * tx - x * tz,
    n * v.z + w * tz + x * ty - y * tx,
  );
}

/**
 * The shortest-arc unit quaternion that turns the direction of `a` into that of `b`.
 *
 * The axis is â × b̂, made exactly perpendicular to â (rounding in the cross product
 * leaves it tilted by up to ε/|â × b̂|, which near antiparallel would throw the result
 * off by that much), and the angle is atan2(|â × b̂|, â·b̂), precise at both ends. This
 * keeps rotate(q, â) within a few ulps of b̂ for every pair, including nearly parallel
 * and nearly antiparallel ones, where Melax's (1 + â·b̂, â × b̂) loses its digits to the
 * cancellation in 1 + â·b̂.
 *
 * Exactly antiparallel vectors have infinitely many shortest arcs (every half-turn about
 * an axis perpendicular to â); this one turns about `perpendicular(a)`: the axis
 * perpendicular to â nearest world up (+Y), or nearest +X when â is within about 25° of
 * the Y axis. So fromTo(+Z, −Z) is a half-turn about +Y (an aeroplane's U-turn).
 *
 * A zero or non-finite vector is a RangeError.
 */
export function fromTo(a: Vec3, b: Vec3): Quat {
  let ah: Vec3;
  let bh: Vec3;
  try {
    ah = V.normalize(a);
    bh = V.normalize(b);
  } catch {
    throw new RangeError("the rotation between two vectors needs two non-zero, finite vectors");
  }
  const d = V.dot(ah, bh);
  const c = V.cross(ah, bh);
  const s = V.length(c);
  if (s === 0) {
    if (d > 0) return IDENTITY;
    const r = V.perpendicular(ah);
    return quat(0, r.x, r.y, r.z);
  }
  const axis = V.normalize(V.sub(c, V.scale(ah, V.dot(c, ah))));
  const half = Math.atan2(s, d) / 2;
  const sh = Math.sin(half);
  return quat(Math.cos(half), sh * axis.x, sh * axis.y, sh * axis.z);
}

/**
 * The angle of the rotation that takes p to q, in [0, π]: 2·atan2(|p − q|, |p + q|) after
 * choosing the nearer of ±q, which stays precise for nearly equal rotations.
 */
export function angleBetween(p: Quat, q: Quat): number {
  const qq = dot(p, q) < 0 ? neg(q) : q;
  return 4 * Math.atan2(norm(sub(p, qq)), norm(add(p, qq)));
}

/** The largest difference of any component. */
export function maxAbsDiff(p: Quat, q: Quat): number {
  return Math.max(Math.abs(p.w - q.w), Math.abs(p.x - q.x), Math.abs(p.y - q.y), Math.abs(p.z - q.z));
}

/** The same rotation? (p = ±q within `tolerance` on every component) */
export function sameRotation(p: Quat, q: Quat, tolerance: number): boolean {
  return Math.min(maxAbsDiff(p, q), maxAbsDiff(p, neg(q))) <= tolerance;
}

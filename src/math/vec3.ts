/**
 * Vectors in R³, as immutable plain objects `{ x, y, z }`.
 *
 * The lecture reviews the dot and cross products because both appear inside the
 * quaternion product (lesson 2); the functions here are the ones the lessons name.
 */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export function vec3(x: number, y: number, z: number): Vec3 {
  return { x, y, z };
}

export const ZERO: Vec3 = Object.freeze(vec3(0, 0, 0));
export const X_AXIS: Vec3 = Object.freeze(vec3(1, 0, 0));
export const Y_AXIS: Vec3 = Object.freeze(vec3(0, 1, 0));
export const Z_AXIS: Vec3 = Object.freeze(vec3(0, 0, 1));

export function add(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x + b.x, a.y + b.y, a.z + b.z);
}

export function sub(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x - b.x, a.y - b.y, a.z - b.z);
}

export function scale(a: Vec3, s: number): Vec3 {
  return vec3(a.x * s, a.y * s, a.z * s);
}

export function neg(a: Vec3): Vec3 {
  return vec3(-a.x, -a.y, -a.z);
}

export function dot(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

export function lengthSq(a: Vec3): number {
  return dot(a, a);
}

/** |a|, without overflow or underflow: the squares are taken after scaling by the largest component. */
export function length(a: Vec3): number {
  const m = Math.max(Math.abs(a.x), Math.abs(a.y), Math.abs(a.z));
  if (m === 0 || !Number.isFinite(m)) return m;
  const x = a.x / m;
  const y = a.y / m;
  const z = a.z / m;
  return m * Math.sqrt(x * x + y * y + z * z);
}

export function isFiniteVec3(a: Vec3): boolean {
  return Number.isFinite(a.x) && Number.isFinite(a.y) && Number.isFinite(a.z);
}

/**
 * The unit vector along `a`. Throws a RangeError for a zero or non-finite vector, which
 * has no direction: the lessons turn that into a message for the student.
 */
export function normalize(a: Vec3): Vec3 {
  if (!isFiniteVec3(a)) throw new RangeError(`cannot normalize a non-finite vector (${fmt(a)})`);
  const m = Math.max(Math.abs(a.x), Math.abs(a.y), Math.abs(a.z));
  if (m === 0) throw new RangeError("cannot normalize the zero vector: it has no direction");
  // Dividing by the largest component first keeps the squares within range for
  // components as large as 1e300 or as small as 1e-300.
  const x = a.x / m;
  const y = a.y / m;
  const z = a.z / m;
  const inv = 1 / Math.sqrt(x * x + y * y + z * z);
  return vec3(x * inv, y * inv, z * inv);
}

export function distance(a: Vec3, b: Vec3): number {
  return length(sub(a, b));
}

/**
 * The angle between two vectors, in [0, π]. atan2(|a×b|, a·b) stays precise near 0 and π,
 * where arccos of the normalized dot product loses half its digits.
 */
export function angleBetween(a: Vec3, b: Vec3): number {
  return Math.atan2(length(cross(a, b)), dot(a, b));
}

export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return vec3((1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y, (1 - t) * a.z + t * b.z);
}

/** The largest difference of any component: the measure the tests' tolerances speak of. */
export function maxAbsDiff(a: Vec3, b: Vec3): number {
  return Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
}

/**
 * A unit vector perpendicular to `a`: of all of them, the one nearest world up (+Y), or
 * nearest +X when `a` lies within about 25° of the Y axis (there the projection of +Y
 * becomes short and loses precision, and along Y itself it vanishes).
 */
export function perpendicular(a: Vec3): Vec3 {
  const n = normalize(a);
  // 0.9 = cos 25.8°: the projection of the reference axis keeps a length of at least 0.43.
  const ref = Math.abs(n.y) < 0.9 ? Y_AXIS : X_AXIS;
  return normalize(sub(ref, scale(n, dot(ref, n))));
}

function fmt(a: Vec3): string {
  return `${a.x}, ${a.y}, ${a.z}`;
}

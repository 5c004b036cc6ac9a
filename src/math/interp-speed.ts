/**
 * How fast each interpolation turns at t, against slerp's constant speed: the number the
 * slerp widget's sound follows (pitch ∝ speed). slerp turns at the same rate the whole way,
 * ratio 1; lerp and nlerp (the same orientations: lerp's point only differs by its length)
 * are slow at the ends and fast in the middle; Blow's fast slerp stays within a few parts in
 * ten thousand of 1.
 */
import type { InterpolationOptions } from "./interpolate";
import { interpolateBy, sphereAngle, type Method } from "./interp-series";
import type { Quat } from "./quat";
import { normalize } from "./quat";

/** The half-width of the central difference in t: small next to any curvature of the path. */
const H = 1e-4;

/**
 * The method's angular speed on the 4D sphere at t, divided by slerp's (α per unit of t).
 * 1 when p and q are the same orientation (nothing turns; every method agrees).
 */
export function speedRatio(method: Method, p: Quat, q: Quat, t: number, opts?: InterpolationOptions): number {
  const alpha = sphereAngle(p, q, opts);
  if (!(alpha > 1e-9)) return 1;
  const a = Math.max(0, t - H);
  const b = Math.min(1, t + H);
  const u = normalize(interpolateBy(method, p, q, a, opts));
  const v = normalize(interpolateBy(method, p, q, b, opts));
  // 2·asin(half the chord), not acos of the dot: acos near 1 loses half the digits.
  const chord = Math.hypot(u.w - v.w, u.x - v.x, u.y - v.y, u.z - v.z);
  return (2 * Math.asin(Math.min(1, chord / 2))) / (b - a) / alpha;
}

/**
 * The part of the math module that the benchmark times, as one entry point for bundle.ts.
 */
export { IDENTITY, mul, quat, rotate } from "../src/math/quat";
export { ZERO, vec3 } from "../src/math/vec3";
export {
  fastSlerp,
  fastSlerpFlat,
  lerpFlat,
  nlerp,
  nlerpFlat,
  slerp,
  slerpFlat,
} from "../src/math/interpolate";

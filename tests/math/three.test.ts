/**
 * Cross-checks against three.js's Quaternion, which stores x, y, z, w: the renderer's
 * idea of a rotation must be ours, component for component, or the lessons would draw
 * something other than what they say.
 */
import { describe, it } from "vitest";
import fc from "fast-check";
import { Matrix4, Quaternion, Vector3 } from "three";
import * as Q from "../../src/math/quat";
import { fromMat3, toMat3 } from "../../src/math/mat3";
import { CHAIN, expectClose, ROUNDING, RUNS, unitQuat, vector } from "./support";

const toThree = (q: Q.Quat) => new Quaternion(q.x, q.y, q.z, q.w);
const fromThree = (t: Quaternion) => Q.quat(t.w, t.x, t.y, t.z);

describe("agreement with three.js", () => {
  it("mul(p, q) = multiplyQuaternions(p, q)", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        expectClose(
          Q.mul(p, q),
          fromThree(new Quaternion().multiplyQuaternions(toThree(p), toThree(q))),
          ROUNDING,
        );
      }),
      { numRuns: RUNS },
    );
  });

  it("rotate(q, v) = v.applyQuaternion(q)", () => {
    fc.assert(
      fc.property(unitQuat, vector, (q, v) => {
        const t = new Vector3(v.x, v.y, v.z).applyQuaternion(toThree(q));
        expectClose(Q.rotate(q, v), { x: t.x, y: t.y, z: t.z }, 1e-13);
      }),
      { numRuns: RUNS },
    );
  });

  it("fromAxisAngle(r, θ) = setFromAxisAngle(r̂, θ)", () => {
    fc.assert(
      fc.property(vector, fc.double({ min: -10, max: 10, noNaN: true }), (r, theta) => {
        const n = new Vector3(r.x, r.y, r.z).normalize();
        expectClose(
          Q.fromAxisAngle(r, theta),
          fromThree(new Quaternion().setFromAxisAngle(n, theta)),
          ROUNDING,
        );
      }),
      { numRuns: RUNS },
    );
  });

  it("toMat3(q) = makeRotationFromQuaternion(q), and fromMat3 = setFromRotationMatrix up to sign", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const e = new Matrix4().makeRotationFromQuaternion(toThree(q)).elements; // column-major 4×4
        const m = toMat3(q);
        const theirs = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]] as number[];
        const worst = Math.max(...m.map((v, n) => Math.abs(v - theirs[n]!)));
        if (worst > ROUNDING) throw new Error(`toMat3 differs from three.js by ${worst}`);
        const back = fromThree(
          new Quaternion().setFromRotationMatrix(new Matrix4().makeRotationFromQuaternion(toThree(q))),
        );
        if (!Q.sameRotation(fromMat3(m), back, CHAIN)) throw new Error("fromMat3 differs from three.js");
      }),
      { numRuns: RUNS },
    );
  });

  it("inverse(q) = q.clone().invert() for unit q", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expectClose(Q.inverse(q), fromThree(toThree(q).invert()), ROUNDING);
      }),
      { numRuns: RUNS },
    );
  });
});

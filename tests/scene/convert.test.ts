import fc from "fast-check";
import { Quaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { fromAxisAngle, rotate } from "../../src/math/quat";
import { vec3 } from "../../src/math/vec3";
import { fromThree, toThree } from "../../src/scene/convert";
import { ROUNDING, RUNS, unitQuat } from "../math/support";

describe("between our w-first Quat and three.js's (x, y, z, w)", () => {
  it("puts w last in three.js: 90° about z is (0, 0, √2/2, √2/2) there", () => {
    const q = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
    const t = toThree(q);
    expect([t.x, t.y, t.z, t.w]).toEqual([0, 0, q.z, q.w]);
    expect(Math.abs(t.z - Math.SQRT1_2)).toBeLessThan(ROUNDING);
    expect(Math.abs(t.w - Math.SQRT1_2)).toBeLessThan(ROUNDING);
  });

  it("round trips every quaternion exactly, both ways", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(fromThree(toThree(q))).toEqual(q);
        const t = new Quaternion(q.x, q.y, q.z, q.w);
        expect(toThree(fromThree(t)).equals(t)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  it("turns a vector as src/math's rotate does: the two libraries agree on the rotation", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const p = vec3(0.3, -1.2, 2);
        const ours = rotate(q, p);
        const theirs = new Vector3(p.x, p.y, p.z).applyQuaternion(toThree(q));
        expect(Math.abs(theirs.x - ours.x)).toBeLessThan(ROUNDING * 10);
        expect(Math.abs(theirs.y - ours.y)).toBeLessThan(ROUNDING * 10);
        expect(Math.abs(theirs.z - ours.z)).toBeLessThan(ROUNDING * 10);
      }),
      { numRuns: RUNS },
    );
  });

  it("writes into the Quaternion it is given, and returns it", () => {
    const out = new Quaternion();
    expect(toThree(fromAxisAngle(vec3(1, 0, 0), 1), out)).toBe(out);
  });
});

/** The tubes <slerp-sphere> draws its paths with, written in place. */
import { describe, expect, it } from "vitest";
import { MAX_STEP, fillTube, tubeIndices } from "../../../src/widgets/slerp-sphere/tube";

/** Float32 storage: about 7 digits of a unit-sized number. */
const F32 = 1e-6;

function ring(out: Float32Array, i: number, sides: number): [number, number, number][] {
  return Array.from({ length: sides }, (_, j) => {
    const o = 3 * (i * sides + j);
    return [out[o]!, out[o + 1]!, out[o + 2]!];
  });
}

describe("a tube around a path", () => {
  const sides = 8;
  // A quarter of the unit circle in the x–y plane.
  const count = 11;
  const points = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const a = (Math.PI / 2) * (i / (count - 1));
    points.set([Math.cos(a), Math.sin(a), 0], 3 * i);
  }

  it("puts every ring at the radius from its point, across the path, scaled with the point", () => {
    const out = new Float32Array(count * sides * 3);
    const index = tubeIndices(count, sides);
    for (const scale of [1, 1.2]) {
      fillTube(out, index, points, count, 0.02, sides, scale);
      expect(index).toEqual(tubeIndices(count, sides));
      for (let i = 0; i < count; i++) {
        const c = [points[3 * i]! * scale, points[3 * i + 1]! * scale, points[3 * i + 2]! * scale];
        // The tangent of the circle at angle a: (−sin a, cos a, 0).
        const a = (Math.PI / 2) * (i / (count - 1));
        const tangent = [-Math.sin(a), Math.cos(a), 0];
        for (const v of ring(out, i, sides)) {
          const d = v.map((x, k) => x - c[k]!);
          expect(Math.hypot(...d)).toBeCloseTo(0.02, 6);
          // Across the path: no part along the tangent (the end rings use a one-sided difference).
          const along = d.reduce((s, x, k) => s + x * tangent[k]!, 0);
          expect(Math.abs(along)).toBeLessThan(i === 0 || i === count - 1 ? 0.02 * 0.08 : F32);
        }
      }
    }
  });

  it("shrinks the ring to its point where the path stands still", () => {
    const still = new Float64Array(3 * count).fill(0.5);
    const out = new Float32Array(count * sides * 3);
    fillTube(out, tubeIndices(count, sides), still, count, 0.02, sides);
    expect([...out].every((x) => Math.abs(x - 0.5) < F32)).toBe(true);
  });

  /** The segments (i, i + 1) that the index draws: those with a triangle of three different corners. */
  function drawn(index: Uint16Array | Uint32Array): number[] {
    const out: number[] = [];
    for (let i = 0; i < count - 1; i++) {
      const seg = index.subarray(6 * sides * i, 6 * sides * (i + 1));
      if (seg[0] !== seg[1] || seg[1] !== seg[2]) out.push(i);
    }
    return out;
  }

  it("leaves a gap, not a spike, around a missing point and across a jump", () => {
    const out = new Float32Array(count * sides * 3);
    const index = tubeIndices(count, sides);
    const gap = Float64Array.from(points);
    gap.set([Number.NaN, Number.NaN, Number.NaN], 3 * 5);
    fillTube(out, index, gap, count, 0.02, sides);
    expect(drawn(index)).toEqual([0, 1, 2, 3, 6, 7, 8, 9]);
    expect([...out].every(Number.isFinite)).toBe(true);
    // A leap to the far side of the sphere and back, as nlerp makes between q = −p on the long way.
    const jump = Float64Array.from(points);
    jump.set([0, 0, -1], 3 * 5);
    fillTube(out, index, jump, count, 0.02, sides);
    expect(drawn(index)).toEqual([0, 1, 2, 3, 6, 7, 8, 9]);
    // Each step of the quarter circle (9°, a chord of 0.157) is far below the limit.
    expect(2 * Math.sin(Math.PI / 40)).toBeLessThan(MAX_STEP);
    fillTube(out, index, points, count, 0.02, sides);
    expect(drawn(index)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
  });

  it("indexes two triangles per side between each pair of rings, all within the buffer", () => {
    const index = tubeIndices(count, sides);
    expect(index.length).toBe((count - 1) * sides * 6);
    expect(Math.max(...index)).toBe(count * sides - 1);
    expect(Math.min(...index)).toBe(0);
  });
});

import { describe, expect, it } from "vitest";
import type { BufferAttribute } from "three";
import { ARC_POINTS, placeArc, pointLine, wireSphere } from "../../src/scene/parts";

function point(line: ReturnType<typeof pointLine>, i: number): [number, number, number] {
  const a = line.geometry.getAttribute("position") as BufferAttribute;
  return [a.getX(i), a.getY(i), a.getZ(i)];
}

describe("scene parts", () => {
  it("sweeps an arc from the start through the angle about the axis, shifted by the centre", () => {
    const line = pointLine(ARC_POINTS, 0xff0000);
    placeArc(line, { x: 0, y: 0, z: 1 }, Math.PI / 2, { x: 2, y: 0, z: 0 }, { x: 0, y: 0, z: 5 });
    const first = point(line, 0);
    const mid = point(line, (ARC_POINTS - 1) / 2);
    const last = point(line, ARC_POINTS - 1);
    [2, 0, 5].forEach((c, k) => {
      expect(first[k]).toBeCloseTo(c, 6);
    });
    [Math.SQRT2, Math.SQRT2, 5].forEach((c, k) => {
      expect(mid[k]).toBeCloseTo(c, 6);
    });
    [0, 2, 5].forEach((c, k) => {
      expect(last[k]).toBeCloseTo(c, 6);
    });
    // Culling reads the bounds: they must follow the new points, not the origin they began at.
    const bounds = line.geometry.boundingSphere;
    expect(bounds?.center.z).toBeCloseTo(5, 6);
    expect(line.material.color.getHex()).toBe(0xff0000);
  });

  it("puts every point at the start when there is no axis", () => {
    const line = pointLine(5);
    placeArc(line, undefined, 1, { x: 0.5, y: -1, z: 2 });
    for (let i = 0; i < 5; i++) expect(point(line, i)).toEqual([0.5, -1, 2]);
  });

  it("draws the wire sphere faint, at the radius asked", () => {
    const s = wireSphere(1.5, 0.22);
    s.geometry.computeBoundingSphere();
    expect(s.geometry.boundingSphere?.radius).toBeCloseTo(1.5, 6);
    expect(s.material).toMatchObject({ transparent: true, opacity: 0.22 });
  });
});

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { IDENTITY, fromAxisAngle, norm, rotate } from "../../src/math/quat";
import { length, vec3 } from "../../src/math/vec3";
import {
  arcballTurn,
  dragView,
  keyTurn,
  spherePoint,
  turnInView,
  worldDirectionAt,
} from "../../src/scene/arcball";
import { CHAIN, ROUNDING, RUNS, unitQuat } from "../math/support";

const coord = fc.double({ min: -3, max: 3, noNaN: true });
const point = fc.record({ x: coord, y: coord });

describe("the arcball", () => {
  it("lifts a point over the sphere onto its front half, and one beyond it onto the rim", () => {
    expect(spherePoint(0, 0, 2)).toEqual(vec3(0, 0, 2));
    expect(spherePoint(0.6, 0.8, 1).z).toBeCloseTo(0, 12);
    expect(spherePoint(3, 4, 1)).toEqual(vec3(0.6, 0.8, 0));
    fc.assert(
      fc.property(coord, coord, (x, y) => {
        const p = spherePoint(x, y, 1.5);
        expect(Math.abs(length(p) - 1.5)).toBeLessThan(ROUNDING);
        expect(p.z).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: RUNS },
    );
  });

  it("turns by a unit quaternion for every drag", () => {
    fc.assert(
      fc.property(point, point, (a, b) => {
        expect(Math.abs(norm(arcballTurn(a, b, 1.5)) - 1)).toBeLessThan(ROUNDING);
      }),
      { numRuns: RUNS },
    );
  });

  it("does not turn at all when the pointer has not moved", () => {
    fc.assert(
      fc.property(point, (a) => {
        expect(arcballTurn(a, a)).toEqual(IDENTITY);
      }),
      { numRuns: RUNS },
    );
  });

  it("carries the sphere point under the pointer to the sphere point under its new position", () => {
    fc.assert(
      fc.property(point, point, (a, b) => {
        const turned = rotate(arcballTurn(a, b), spherePoint(a.x, a.y));
        const target = spherePoint(b.x, b.y);
        expect(
          Math.abs(turned.x - target.x) + Math.abs(turned.y - target.y) + Math.abs(turned.z - target.z),
        ).toBeLessThan(CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("keeps the view a unit quaternion after a long drag", () => {
    let view = IDENTITY;
    for (let i = 0; i < 1000; i++) view = dragView(view, arcballTurn({ x: 0, y: 0 }, { x: 0.01, y: 0.02 }));
    expect(Math.abs(norm(view) - 1)).toBeLessThan(ROUNDING);
  });
});

describe("the axis from a point of the sphere", () => {
  it("is the direction seen at that point, through the view", () => {
    fc.assert(
      fc.property(unitQuat, point, (view, p) => {
        const d = worldDirectionAt(view, p.x, p.y, 1.5);
        expect(Math.abs(length(d) - 1)).toBeLessThan(ROUNDING);
        // Turned back into camera space, it points at the sphere point under the pointer.
        const seen = rotate(view, d);
        const s = spherePoint(p.x, p.y, 1.5);
        expect(
          Math.abs(seen.x * 1.5 - s.x) + Math.abs(seen.y * 1.5 - s.y) + Math.abs(seen.z * 1.5 - s.z),
        ).toBeLessThan(CHAIN);
      }),
      { numRuns: RUNS },
    );
  });

  it("is the view direction at the centre of an unturned view: +Z, towards the viewer", () => {
    expect(worldDirectionAt(IDENTITY, 0, 0)).toEqual(vec3(0, 0, 1));
  });
});

describe("the arrow keys", () => {
  it("move what faces the viewer the way the arrow points", () => {
    const front = vec3(0, 0, 1);
    expect(rotate(keyTurn("ArrowRight", 0.1), front).x).toBeGreaterThan(0);
    expect(rotate(keyTurn("ArrowLeft", 0.1), front).x).toBeLessThan(0);
    expect(rotate(keyTurn("ArrowUp", 0.1), front).y).toBeGreaterThan(0);
    expect(rotate(keyTurn("ArrowDown", 0.1), front).y).toBeLessThan(0);
  });

  it("turn about the screen's axes whatever the view: the screen-space turn conjugated by the view", () => {
    fc.assert(
      fc.property(unitQuat, (view) => {
        const v = vec3(0.2, 0.5, -0.8);
        const out = turnInView(view, keyTurn("ArrowRight", 0.3), v);
        const expected = rotate(view, v);
        const turned = rotate(fromAxisAngle(vec3(0, 1, 0), 0.3), expected);
        const seen = rotate(view, out);
        expect(
          Math.abs(seen.x - turned.x) + Math.abs(seen.y - turned.y) + Math.abs(seen.z - turned.z),
        ).toBeLessThan(CHAIN);
      }),
      { numRuns: RUNS },
    );
  });
});

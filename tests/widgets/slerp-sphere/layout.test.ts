/** Where <slerp-sphere> puts its four views, its presets and its clicker stops. */
import { describe, expect, it } from "vitest";
import { parseQuat } from "../../../src/math/parse";
import * as Q from "../../../src/math/quat";
import {
  PRESETS,
  SIDE_ORDER,
  cellAt,
  cellPixel,
  cellPoint,
  cells,
  nextStop,
  tStepPosition,
} from "../../../src/widgets/slerp-sphere/layout";

describe("the viewports", () => {
  it("tile the canvas in a 2 × 2 grid, in the lesson's order, without gap or overlap", () => {
    for (const [w, h] of [
      [400, 400],
      [391, 387],
      [1, 1],
    ] as const) {
      const list = cells("side", w, h);
      expect(list.map((c) => c.methods)).toEqual(SIDE_ORDER.map((m) => [m]));
      expect(list.reduce((s, c) => s + c.width * c.height, 0)).toBe(w * h);
      for (let y = 0; y < h; y += 17)
        for (let x = 0; x < w; x += 13) {
          const inside = list.filter((c) => x >= c.x && x < c.x + c.width && y >= c.y && y < c.y + c.height);
          expect(inside).toHaveLength(1);
        }
    }
    expect(cells("overlay", 300, 200)).toEqual([
      { methods: SIDE_ORDER, x: 0, y: 0, width: 300, height: 200 },
    ]);
  });

  it("find the view under a pointer, and the nearest one outside the canvas", () => {
    const list = cells("side", 400, 400);
    expect(SIDE_ORDER[cellAt(list, 10, 10)]).toBe("lerp");
    expect(SIDE_ORDER[cellAt(list, 390, 10)]).toBe("nlerp");
    expect(SIDE_ORDER[cellAt(list, 10, 390)]).toBe("slerp");
    expect(SIDE_ORDER[cellAt(list, 390, 390)]).toBe("fast");
    expect(SIDE_ORDER[cellAt(list, 500, 450)]).toBe("fast");
    expect(SIDE_ORDER[cellAt(list, -20, 100)]).toBe("lerp");
  });

  it("turn pixels into camera-plane points and back", () => {
    for (const mode of ["side", "overlay"] as const) {
      for (const cell of cells(mode, 420, 420)) {
        const p = cellPoint(cell, mode, cell.x + 17, cell.y + 40);
        const back = cellPixel(cell, mode, p);
        expect(back.x).toBeCloseTo(cell.x + 17, 9);
        expect(back.y).toBeCloseTo(cell.y + 40, 9);
        const centre = cellPoint(cell, mode, cell.x + cell.width / 2, cell.y + cell.height / 2);
        expect(Math.hypot(centre.x, centre.y)).toBeLessThan(1e-12);
      }
    }
  });
});

describe("the presets", () => {
  const pair = (id: string): [Q.Quat, Q.Quat] => {
    const pr = PRESETS.find((x) => x.id === id)!;
    return [parseQuat(pr.p), parseQuat(pr.q)];
  };

  it("are unit quaternions, as written", () => {
    for (const pr of PRESETS) {
      expect(Q.norm(parseQuat(pr.p))).toBeCloseTo(1, 14);
      expect(Q.norm(parseQuat(pr.q))).toBeCloseTo(1, 14);
    }
  });

  it("include a pair with p·q < 0, the half turn with p·q = 0, a near pair 20° apart and no turn", () => {
    expect(Q.dot(...pair("negative"))).toBeCloseTo(-Math.SQRT1_2, 14);
    expect(Q.dot(...pair("half"))).toBe(0);
    expect(Q.angleBetween(...pair("near"))).toBeCloseTo((20 * Math.PI) / 180, 14);
    expect(Q.angleBetween(...pair("quarter"))).toBeCloseTo(Math.PI / 2, 14);
    expect(Q.dot(...pair("identity"))).toBe(1);
  });
});

describe("the clicker's stops", () => {
  it("step t through 0, ¼, ½, ¾, 1, and stop at the ends", () => {
    expect(nextStop(0, 1)).toBe(0.25);
    expect(nextStop(0.3, 1)).toBe(0.5);
    expect(nextStop(0.5, 1)).toBe(0.75);
    expect(nextStop(1, 1)).toBeUndefined();
    expect(nextStop(0.5, -1)).toBe(0.25);
    // 0.3 has passed the ¼ stop, one step taken: one step back is 0, as the counter says.
    expect(nextStop(0.3, -1)).toBe(0);
    expect(nextStop(0.1, -1)).toBeUndefined();
    expect(nextStop(0, -1)).toBeUndefined();
  });

  it("count 4 steps, t's position the stops it has reached, and step from it", () => {
    expect(tStepPosition(0)).toEqual({ at: 0, of: 4 });
    expect(tStepPosition(0.25)).toEqual({ at: 1, of: 4 });
    expect(tStepPosition(0.3)).toEqual({ at: 1, of: 4 });
    expect(tStepPosition(0.7499999999999)).toEqual({ at: 3, of: 4 });
    expect(tStepPosition(1)).toEqual({ at: 4, of: 4 });
    for (let t = 0; t <= 1; t += 0.05)
      for (const d of [1, -1] as const) {
        const p = tStepPosition(t);
        const next = nextStop(t, d);
        expect(next !== undefined).toBe(p !== undefined && (d > 0 ? p.at < p.of : p.at > 0));
        if (next !== undefined && p) expect(tStepPosition(next)).toEqual({ at: p.at + d, of: p.of });
      }
  });
});

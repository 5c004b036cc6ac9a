import { describe, expect, it } from "vitest";
import {
  CYCLE,
  INNER_RADIUS,
  NODE_RADIUS,
  RADIUS,
  arc,
  cycleText,
  direction,
  nodeCenter,
} from "../../../src/widgets/hamilton-table/cycle";

describe("direction around the cycle i → j → k → i", () => {
  it("is with it for ij, jk, ki and against it for ji, kj, ik, naming the third unit", () => {
    expect(direction("i", "j")).toEqual({ kind: "with", from: "i", to: "j", third: "k" });
    expect(direction("k", "i")).toEqual({ kind: "with", from: "k", to: "i", third: "j" });
    expect(direction("j", "i")).toEqual({ kind: "against", from: "j", to: "i", third: "k" });
    expect(direction("i", "k")).toEqual({ kind: "against", from: "i", to: "k", third: "j" });
  });

  it("is a square for a unit times itself, and the identity where 1 is a factor", () => {
    expect(direction("j", "j")).toEqual({ kind: "square", unit: "j" });
    expect(direction("1", "k")).toEqual({ kind: "identity" });
    expect(direction("i", "1")).toEqual({ kind: "identity" });
  });

  it("is said in one sentence", () => {
    expect(cycleText("i", "j")).toBe("i then j goes with the arrows of the cycle i → j → k → i, so ij = +k.");
    expect(cycleText("j", "i")).toContain("so ji = −k: swap the factors and the sign flips, ij = +k.");
    expect(cycleText("k", "k")).toBe("k times itself takes no step around the cycle: k² = −1.");
    expect(cycleText("1", "1")).toMatch(/^1 is not on the cycle/u);
  });
});

describe("the diagram's geometry", () => {
  it("puts i at the top and j, k clockwise on screen, on the circle", () => {
    const i = nodeCenter("i");
    expect(i.x).toBeCloseTo(0, 12);
    expect(i.y).toBeCloseTo(-RADIUS, 12);
    const j = nodeCenter("j");
    expect(j.x).toBeGreaterThan(0);
    expect(j.y).toBeGreaterThan(0);
    for (const u of CYCLE) expect(Math.hypot(nodeCenter(u).x, nodeCenter(u).y)).toBeCloseTo(RADIUS, 12);
  });

  it("draws an arc that starts and ends clear of the discs, with a head of three points", () => {
    const { path, head } = arc("i", "j", RADIUS, true);
    const nums = path.match(/-?\d+(\.\d+)?/gu)?.map(Number) ?? [];
    const [sx = 0, sy = 0] = nums;
    const [ex = 0, ey = 0] = nums.slice(-2);
    expect(path).toMatch(/^M \S+ \S+ A 42 42 0 0 1 \S+ \S+$/u);
    const gap = (p: { x: number; y: number }, x: number, y: number) => Math.hypot(p.x - x, p.y - y);
    expect(gap(nodeCenter("i"), sx, sy)).toBeGreaterThan(NODE_RADIUS);
    expect(gap(nodeCenter("j"), ex, ey)).toBeGreaterThan(NODE_RADIUS);
    expect(head.split(" ")).toHaveLength(3);
    // Against the cycle: inside the circle, anticlockwise.
    expect(arc("j", "i", INNER_RADIUS, false).path).toMatch(/ A 27 27 0 0 0 /u);
  });
});

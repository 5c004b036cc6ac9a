import { describe, expect, it } from "vitest";
import katex from "katex";
import { PRESETS } from "../../../src/math/convention";
import { conventionRows, meant, mistakes } from "../../../src/widgets/convention-table/facts";
import { readoutTex } from "../../../src/widgets/convention-table/readout";

/** The lesson's rotation: <convention-table>'s defaults. */
const LESSON = { yaw: 60, pitch: 30, roll: 45 };
/** Four decimals, as the table shows them. */
const SHOWN = 5e-5;

function shown(n: readonly number[]): number[] {
  return n.map((v) => Math.round(v * 1e4) / 1e4);
}

describe("the convention table's rows", () => {
  const rows = conventionRows(meant(LESSON), PRESETS.course);

  it("has the five presets, this course first, and highlights the one in use", () => {
    expect(rows.map((r) => r.id)).toEqual(["course", "three", "unity", "blender", "ros"]);
    expect(rows.map((r) => r.active)).toEqual([true, false, false, false, false]);
    const unity = conventionRows(meant(LESSON), PRESETS.unity);
    expect(unity.map((r) => r.active)).toEqual([false, false, true, false, false]);
  });

  it("writes the lesson's rotation in each convention's order and axes", () => {
    expect(rows.map((r) => [r.names.join(""), shown(r.components)])).toEqual([
      ["wxyz", [0.8224, 0.3919, 0.3604, 0.2006]],
      ["xyzw", [0.3919, 0.3604, 0.2006, 0.8224]],
      ["xyzw", [-0.3919, -0.3604, 0.2006, 0.8224]],
      ["wxyz", [0.8224, 0.3919, -0.2006, 0.3604]],
      ["xyzw", [0.3919, -0.2006, 0.3604, 0.8224]],
    ]);
    for (const r of rows) expect(Math.hypot(...r.components)).toBeCloseTo(1, 12);
  });

  it("gives each convention's Euler angles in the order it applies them", () => {
    const said = rows.map((r) =>
      r.euler.map((t) => `${t.axis}${(Math.round(t.degrees * 10) / 10).toFixed(1)}`).join(" "),
    );
    expect(said).toEqual([
      "y60.0 x30.0 z45.0",
      "x49.1 y48.6 z4.1",
      // Unity applies z, then x, then y; in its mirrored axes yaw and pitch change sign.
      "z45.0 x-30.0 y-60.0",
      "x52.2 y-2.7 z48.7",
      "z33.4 y-37.8 x39.2",
    ]);
    expect(rows.some((r) => r.locked)).toBe(false);
  });

  it("adds a row of its own for a convention in use that is no preset, highlighted", () => {
    const custom = { order: "xyzw", axes: "course", euler: "ZYX" } as const;
    const r = conventionRows(meant(LESSON), custom);
    expect(r.map((x) => x.id)).toEqual(["course", "three", "unity", "blender", "ros", "custom"]);
    expect(r.filter((x) => x.active).map((x) => x.id)).toEqual(["custom"]);
    expect(r.at(-1)?.euler.map((t) => t.axis)).toEqual(["z", "y", "x"]);
  });

  it("says when a convention's middle angle is at the lock", () => {
    const atLock = conventionRows(meant({ yaw: 10, pitch: 90, roll: 20 }), PRESETS.course);
    expect(atLock[0]?.locked).toBe(true);
    expect(atLock[0]?.euler.map((t) => Math.round(t.degrees))).toEqual([-10, 90, 0]);
  });
});

describe("the three mistakes with the lesson's rotation", () => {
  it("are off by 91°, 129° and 30°", () => {
    expect(mistakes(LESSON).map((m) => [m.id, Math.round(m.off)])).toEqual([
      ["w-first", 91],
      ["unity", 129],
      ["order", 30],
    ]);
  });

  it("mistake 1's pose is three.js's four numbers read w first", () => {
    const [first] = mistakes(LESSON);
    const p = first!.pose;
    expect(shown([p.w, p.x, p.y, p.z])).toEqual([0.3919, 0.3604, 0.2006, 0.8224]);
    expect(Math.abs(p.w - 0.3919)).toBeLessThan(SHOWN);
  });
});

describe("the build's TeX of the table", () => {
  it("typesets, with every convention and the lesson's numbers", () => {
    const tex = readoutTex(LESSON);
    expect(() => katex.renderToString(tex, { throwOnError: true, displayMode: true })).not.toThrow();
    for (const name of ["This course", "three.js", "Unity", "Blender", "ROS"])
      expect(tex).toContain(`\\text{${name}}`);
    expect(tex).toContain("(x, y, z, w) = (-0.3919, -0.3604, 0.2006, 0.8224)");
    expect(tex).toContain("Z\\;45^\\circ,\\ X\\;-30^\\circ,\\ Y\\;-60^\\circ");
  });
});

/**
 * Lesson 2's review of the dot and cross products: the formulas it states are in its math,
 * they are what src/math/vec3.ts computes, and its worked example and exercise say true things.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { loadSite } from "../../src/content/site";
import { cross, dot, length, vec3 } from "../../src/math/vec3";
import type { Vec3 } from "../../src/math/vec3";
import { rightAnswer } from "../../src/widgets/exercise-rotation/checker";
import { LESSON_PROBLEMS } from "../../src/widgets/exercise-rotation/problems";
import { lessonMath, lessonText, normalize } from "./lecture-formulas";

const SLUG = "02-quaternion-algebra";
const math = lessonMath(lessonText(SLUG));
const has = (tex: string): boolean => math.some((m) => m.includes(normalize(tex)));
const section = loadSite(process.cwd())
  .lessons.find((l) => l.slug === SLUG)
  ?.doc.sections.find((s) => s.id === "dot-cross");

const small = fc.integer({ min: -9, max: 9 });
const vectors = fc.tuple(small, small, small).map(([x, y, z]) => vec3(x, y, z));

describe("the review's formulas", () => {
  test("are in the lesson: components, |a||b| cos θ, |a||b| sin θ, the right-hand rule's x × y = z", () => {
    expect(section?.title).toBe("Review: the dot and cross products");
    expect(
      has("\\vec a \\cdot \\vec b = a_1 b_1 + a_2 b_2 + a_3 b_3 = |\\vec a|\\,|\\vec b| \\cos\\theta"),
    ).toBe(true);
    expect(
      has("\\vec a \\times \\vec b = (a_2 b_3 - a_3 b_2,\\; a_3 b_1 - a_1 b_3,\\; a_1 b_2 - a_2 b_1)"),
    ).toBe(true);
    expect(has("|\\vec a \\times \\vec b| = |\\vec a|\\,|\\vec b| \\sin\\theta")).toBe(true);
    expect(has("\\mathbf{x} \\times \\mathbf{y} = \\mathbf{z}")).toBe(true);
    expect(has("\\vec b \\times \\vec a = -\\vec a \\times \\vec b")).toBe(true);
    expect(section?.html).toContain("right-hand rule");
  });

  test("the component formulas are vec3's dot and cross", () => {
    fc.assert(
      fc.property(vectors, vectors, (a, b) => {
        expect(dot(a, b)).toBe(a.x * b.x + a.y * b.y + a.z * b.z);
        expect(cross(a, b)).toEqual(
          vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x),
        );
      }),
    );
  });

  test("a·b = |a||b| cos θ and |a × b| = |a||b| sin θ, θ the angle between; a × b ⟂ a, b; b × a = −a × b", () => {
    fc.assert(
      fc.property(vectors, vectors, (a, b) => {
        const la = length(a);
        const lb = length(b);
        if (la === 0 || lb === 0) return;
        const c = cross(a, b);
        const theta = Math.atan2(length(c), dot(a, b));
        expect(dot(a, b)).toBeCloseTo(la * lb * Math.cos(theta), 9);
        expect(length(c)).toBeCloseTo(la * lb * Math.sin(theta), 9);
        expect(dot(c, a)).toBe(0);
        expect(dot(c, b)).toBe(0);
        const back: Vec3 = cross(b, a);
        expect([back.x + c.x, back.y + c.y, back.z + c.z]).toEqual([0, 0, 0]);
      }),
    );
  });

  test("the right-hand rule: x × y = z, y × z = x, z × x = y", () => {
    const [x, y, z] = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)];
    expect(cross(x, y)).toEqual(z);
    expect(cross(y, z)).toEqual(x);
    expect(cross(z, x)).toEqual(y);
  });
});

describe("the review's example and exercise", () => {
  test("(1, 0, 0) and (1, 1, 0), 45° apart: a·b = 1 = √2 cos 45°, a × b = (0, 0, 1) of length √2 sin 45°", () => {
    const a = vec3(1, 0, 0);
    const b = vec3(1, 1, 0);
    expect(dot(a, b)).toBe(1);
    expect(Math.SQRT2 * Math.cos(Math.PI / 4)).toBeCloseTo(1, 15);
    expect(cross(a, b)).toEqual(vec3(0, 0, 1));
    expect(length(cross(a, b))).toBeCloseTo(Math.SQRT2 * Math.sin(Math.PI / 4), 15);
    expect(has("\\vec a \\times \\vec b = (0, 0, 1)")).toBe(true);
  });

  test("the exercise is the checked one, on the vectors the text names", () => {
    expect(section?.html).toMatch(/<exercise-rotation id="exercise-cross" kind="cross"/u);
    const p = LESSON_PROBLEMS.cross;
    expect(p).toMatchObject({ a: vec3(1, 2, 0), b: vec3(0, 1, 3) });
    expect(has("\\vec a = (1, 2, 0)") && has("\\vec b = (0, 1, 3)")).toBe(true);
    expect(rightAnswer(p)).toEqual([6, -3, 1]);
  });

  test("the quaternion product links to the review where p·q and p × q first appear", () => {
    const product = loadSite(process.cwd())
      .lessons.find((l) => l.slug === SLUG)
      ?.doc.sections.find((s) => s.id === "product");
    expect(product?.html).toMatch(/href="#dot-cross"/u);
    // The review comes first, so the product can lean on it.
    const ids =
      loadSite(process.cwd())
        .lessons.find((l) => l.slug === SLUG)
        ?.doc.sections.map((s) => s.id) ?? [];
    expect(ids.indexOf("dot-cross")).toBeLessThan(ids.indexOf("product"));
  });
});

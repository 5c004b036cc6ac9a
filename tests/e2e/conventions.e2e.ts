/**
 * The convention switch, on every lesson and every widget: switching the toolbar's convention
 * rewrites every readout and typed field consistently, and the URL the page then has reads back
 * into the same numbers.
 * - three.js (x, y, z, w; the course's axes): every quaternion a widget writes, (w, x, y, z),
 *   is written (x, y, z, w), and every vector stays as it was.
 * - Unity (x, y, z, w; left-handed, z forward): a typed point (x, y, z) becomes (x, y, −z), an
 *   axis (−x, −y, z), a rotation (w, x, y, z) becomes (−x, −y, z, w); a quaternion of the
 *   algebra only moves its w last; a point of the complex plane stays.
 * - Each lesson starts from a link with a state of its own (not the lesson's defaults), then is
 *   reloaded from the URL written in Unity's convention, and the blender and ROS conventions
 *   round-trip on lesson 4 too: the same fields and readouts come back.
 */
import type { Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { requirePage, withQuery } from "./support/site";

/** Each lesson with a state of its own, from the URL: every quaternion and vector kind of widget. */
const LESSONS: readonly (readonly [path: string, query: string])[] = [
  ["lessons/01-complex-numbers.html", "operations-plane.z=-1,1,0"],
  ["lessons/02-quaternion-algebra.html", "product-calculator.q=0,0.6,0,0.8"],
  ["lessons/03-rotation-quaternions.html", "axis-angle-z.axis=1,2,3"],
  ["lessons/04-rotating-vectors.html", "rotate-x-about-z.p=1,2,3&double-cover.axis=0,1,1"],
  ["lessons/05-shortest-arc.html", "shortest-arc-xy.b=0.3,0.4,0.5"],
  ["lessons/06-gimbal-lock.html", "gimbal-free.pitch=40"],
  ["lessons/07-interpolation.html", "slerp-quarter.q=0.5,0.5,0.5,0.5"],
  ["lessons/08-conclusions.html", "ik.target=1,1,1"],
];

/** Widgets whose quaternions are of the algebra (no axes), and of the plane (no convention). */
const ALGEBRA = new Set(["quat-calculator", "exercise-product"]);
const PLANE = new Set(["complex-plane", "hamilton-table"]);
/** It shows one rotation in every convention at once: its numbers do not move with the switch. */
const ALL_CONVENTIONS = new Set(["convention-table"]);

interface Seen {
  readonly id: string;
  readonly tag: string;
  /** The numbers of every (a, b, c, d) the widget writes outside formulas. */
  readonly quats: readonly string[];
  readonly vecs: readonly string[];
  /** Each typed field: its id and text. */
  readonly fields: readonly (readonly [string, string])[];
  readonly note: string;
}

function seen(page: Page): Promise<Seen[]> {
  return page.evaluate(() => {
    const TUPLE = /\(([^()]*)\)/gu;
    const NUMBER = /^[−-]?(?:√\d+(?:\/\d+)?|\d+(?:\.\d+)?(?:\/\d+)?)$/u;
    return [...document.querySelectorAll<HTMLElement>(".widget[id]")].map((w) => {
      const body = w.querySelector<HTMLElement>(".widget-body");
      const copy = body?.cloneNode(true) as HTMLElement | undefined;
      // Formulas (KaTeX) and the 3D views' labels are pictures of the same numbers: the words are checked.
      copy?.querySelectorAll(".katex, .katex-display, canvas, input, select, [hidden]").forEach((n) => {
        n.remove();
      });
      const text = copy?.textContent ?? "";
      const quats: string[] = [];
      const vecs: string[] = [];
      for (const m of text.matchAll(TUPLE)) {
        const parts = (m[1] ?? "").split(",").map((s) => s.trim());
        if (!parts.every((p) => NUMBER.test(p))) continue;
        if (parts.length === 4) quats.push(parts.join(","));
        if (parts.length === 3) vecs.push(parts.join(","));
      }
      const fields = [...w.querySelectorAll<HTMLInputElement>("input[type=text]")].map(
        (i) => [i.id, i.value] as [string, string],
      );
      const note = w.querySelector<HTMLElement>(".widget-convention");
      return {
        id: w.id,
        tag: w.localName,
        quats,
        vecs,
        fields,
        note: note && !note.hidden ? note.textContent : "",
      };
    });
  });
}

function value(text: string): number {
  const t = text.replace("−", "-");
  const sign = t.startsWith("-") ? -1 : 1;
  const u = t.replace(/^-/u, "");
  const [num = "", den] = u.split("/");
  const top = num.startsWith("√") ? Math.sqrt(Number(num.slice(1))) : Number(num);
  return (sign * top) / (den === undefined ? 1 : Number(den));
}

/** A typed list of numbers, or undefined for anything else (a sum in i, j, k; an empty field). */
function numbers(text: string): number[] | undefined {
  const parts = text
    .replace(/^\(|\)$/gu, "")
    .split(/\s*,\s*|\s+/u)
    .filter((p) => p !== "");
  if (parts.length < 3 || parts.some((p) => !/^[−-]?(?:√\d+|\d+(?:\.\d+)?)(?:\/\d+)?$/u.test(p)))
    return undefined;
  return parts.map(value);
}

function expectNumbers(
  actual: readonly number[] | undefined,
  expected: readonly number[],
  what: string,
): void {
  expect(actual, what).toBeDefined();
  expect(actual?.length, what).toBe(expected.length);
  expected.forEach((e, i) => {
    expect(Math.abs((actual?.[i] ?? NaN) - e), `${what}: component ${i}`).toBeLessThan(1e-6);
  });
}

async function choose(page: Page, convention: string): Promise<void> {
  await page.selectOption("select[name=convention]", convention);
  // The widgets rewrite their links after the URL writer's throttle.
  await page.waitForFunction(
    (c) => new URL(location.href).searchParams.get("convention") === c,
    convention === "course" ? null : convention,
  );
  await page.evaluate(() => {
    window.dispatchEvent(new Event("rotations:flush-url"));
  });
}

describe("the convention switch changes every readout and typed field, and the URL reads back", () => {
  let open: Watched;
  beforeAll(async () => {
    open = await openContext({ viewport: { width: 1280, height: 800 } });
  });
  afterAll(async () => {
    await open.close();
  });

  it.each(LESSONS)("%s", async (path, query) => {
    const { page } = open;
    open.clear();
    await gotoReady(page, withQuery(requirePage(path), query));
    // The last test's choice is kept in the progress store, as a student's is: back to the course's.
    if ((await page.inputValue("select[name=convention]")) !== "course") await choose(page, "course");
    const course = await seen(page);
    expect(course.length).toBeGreaterThan(0);

    await choose(page, "three");
    const three = await seen(page);
    let moved = 0;
    course.forEach((c, n) => {
      const t = three[n];
      expect(t?.id).toBe(c.id);
      if (!t || PLANE.has(c.tag) || ALL_CONVENTIONS.has(c.tag)) return;
      // Every quaternion is written w last, each one where it was; no vector moves.
      expect(t.quats.length, `${c.id}: quaternions`).toBe(c.quats.length);
      c.quats.forEach((q, i) => {
        const [w, x, y, z] = q.split(",");
        expect(t.quats[i], `${c.id}: quaternion ${i}`).toBe([x, y, z, w].join(","));
        if (w !== z) moved += 1;
      });
      if (c.tag !== "gimbal-lock") expect(t.vecs, `${c.id}: vectors`).toEqual(c.vecs);
      for (const [id, text] of c.fields) {
        const before = numbers(text);
        const after = numbers(t.fields.find(([i]) => i === id)?.[1] ?? "");
        if (before?.length === 4) {
          const [w = 0, x = 0, y = 0, z = 0] = before;
          expectNumbers(after, [x, y, z, w], `${c.id} field ${id}`);
        } else if (before) expectNumbers(after, before, `${c.id} field ${id}`);
      }
      if (c.quats.length > 0 || c.fields.length > 0) {
        expect(t.note, `${c.id}: says its convention`).toMatch(
          ALGEBRA.has(c.tag) ? /\(x, y, z, w\)/u : /three\.js/u,
        );
      }
    });
    if (course.some((c) => !PLANE.has(c.tag) && c.quats.length > 0)) expect(moved).toBeGreaterThan(0);

    await choose(page, "unity");
    const unity = await seen(page);
    let converted = 0;
    course.forEach((c, n) => {
      const u = unity[n];
      if (!u || ALL_CONVENTIONS.has(c.tag)) return;
      for (const [id, text] of c.fields) {
        const before = numbers(text);
        if (!before) continue;
        converted += 1;
        const after = numbers(u.fields.find(([i]) => i === id)?.[1] ?? "");
        const what = `${c.id} field ${id}`;
        if (PLANE.has(c.tag)) expectNumbers(after, before, what);
        else if (before.length === 4) {
          const [w = 0, x = 0, y = 0, z = 0] = before;
          expectNumbers(after, ALGEBRA.has(c.tag) ? [x, y, z, w] : [-x, -y, z, w], what);
        } else {
          const [x = 0, y = 0, z = 0] = before;
          expectNumbers(after, id.endsWith("-axis") ? [-x, -y, z] : [x, y, -z], what);
        }
      }
    });

    // The link written in Unity's convention reads back into the same numbers.
    const link = page.url();
    expect(new URL(link).searchParams.get("convention")).toBe("unity");
    await gotoReady(page, link.slice(link.indexOf("/lessons/") + 1));
    const back = await seen(page);
    expect(back.map((b) => [b.id, b.fields, b.quats, b.vecs])).toEqual(
      unity.map((u) => [u.id, u.fields, u.quats, u.vecs]),
    );
    const quats = course.reduce((n, c) => n + c.quats.length, 0);
    console.log(
      `conventions: ${path}: ${course.length} widgets, ${quats} quaternions written (${moved} of them moved by w last), ${converted} typed fields taken into Unity's axes, the Unity link read back`,
    );
    expect(open.errors()).toEqual([]);
  });

  it("lesson 4's link round-trips in Blender's, ROS's and a convention of three choices", async () => {
    const { page } = open;
    open.clear();
    // A link written in ROS's convention: (0.5, 0.5, 0.5, 0.5) is the same in either order, and
    // p's three numbers are shown as they were typed, since the link's values are in its convention.
    const lesson = requirePage("lessons/04-rotating-vectors.html");
    await gotoReady(
      page,
      withQuery(lesson, "rotate-x-about-z.q=0.5,0.5,0.5,0.5&rotate-x-about-z.p=1,2,3&convention=ros"),
    );
    const rv = (await seen(page)).find((s) => s.id === "rotate-x-about-z");
    expect(rv?.fields.map(([, t]) => numbers(t))).toEqual([
      [0.5, 0.5, 0.5, 0.5],
      [1, 2, 3],
    ]);
    for (const convention of ["ros", "blender", "xyzw,zup,YXZ"]) {
      if (convention === "xyzw,zup,YXZ") {
        await page.selectOption("select[name=convention]", "custom");
        await page.selectOption("select[name=convention-order]", "xyzw");
        await page.selectOption("select[name=convention-euler]", "YXZ");
        await page.waitForFunction(
          () => new URL(location.href).searchParams.get("convention") === "xyzw,zup,YXZ",
        );
        await page.evaluate(() => {
          window.dispatchEvent(new Event("rotations:flush-url"));
        });
      } else if (convention !== "ros") await choose(page, convention);
      const before = await seen(page);
      const link = page.url();
      expect(new URL(link).searchParams.get("convention")).toBe(convention);
      await gotoReady(page, link.slice(link.indexOf("/lessons/") + 1));
      const back = await seen(page);
      expect(
        back.map((b) => [b.id, b.fields, b.quats, b.vecs]),
        convention,
      ).toEqual(before.map((f) => [f.id, f.fields, f.quats, f.vecs]));
      expect(await page.inputValue("select[name=convention]")).toBe(
        convention.includes(",") ? "custom" : convention,
      );
    }
    expect(open.errors()).toEqual([]);
  });
});

/**
 * <shortest-arc> in Chromium, on lesson 5: the canvas draws; keys, drags and presets change
 * q exactly as src/math's fromTo says (read from the widget's text readout and its fields),
 * including the exactly antiparallel preset; a zero vector is refused in words and the state
 * kept; the URL round trips; without WebGL the keys and presets keep working; the float32 plot has both series. Measures the JS time per frame while
 * dragging, and saves screenshots under /tmp/shortest-arc/. What every 3D widget must do
 * (idle frames, lost context, freeing it, no WebGL) is in kit/scene-widget-suite.ts.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { conj, fromTo, norm, rotate } from "../../../src/math/quat";
import type { Vec3 } from "../../../src/math/vec3";
import * as V from "../../../src/math/vec3";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "../../../src/widgets/shortest-arc/layout";
import { nextFrames, openContext, type Watched } from "../support/browser";
import { screenOf as canvasPoint, type ScreenPoint } from "../support/canvas";
import { frameStats as stats } from "../support/frames";
import { numbers } from "../support/numbers";
import { gotoReady } from "../support/settle";
import { requirePage, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets, themeShots } from "../support/screenshots";

const LESSON = "lessons/05-shortest-arc.html";
const ID = "shortest-arc-xy";
const ANTI_ID = "shortest-arc-antiparallel";
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

/** Scrolls the widget into view (3D widgets load near the viewport) and waits until it is ready. */
async function ready(page: Page, id = ID): Promise<void> {
  const w = page.locator(`[id="${id}"]`);
  await w.scrollIntoViewIfNeeded();
  await page.waitForFunction(
    (i) => document.getElementById(i)?.classList.contains("widget-ready") === true,
    id,
  );
  await nextFrames(page, 2);
}

interface Readout {
  a: Vec3;
  b: Vec3;
  q: Quat;
  theta: number;
}

async function readout(page: Page, id = ID): Promise<Readout> {
  const w = page.locator(`[id="${id}"]`);
  const field = async (name: "a" | "b"): Promise<Vec3> => {
    const [x = NaN, y = NaN, z = NaN] = numbers(await w.locator(`input[id="${id}-${name}"]`).inputValue());
    return V.vec3(x, y, z);
  };
  const line = async (name: string): Promise<string> =>
    (await w.locator(`.sa-text li[data-value="${name}"]`).textContent()) ?? "";
  const [w0 = NaN, x = NaN, y = NaN, z = NaN] = numbers(await line("q"));
  const [theta = NaN] = numbers(await line("theta"));
  return { a: await field("a"), b: await field("b"), q: { w: w0, x, y, z }, theta };
}

function expectQ(actual: Quat, expected: Quat): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(Math.abs(actual[k] - expected[k]), k).toBeLessThanOrEqual(SHOWN);
}

/** The q shown is fromTo of the a and b shown, and (to four decimals) a unit quaternion turning â onto b̂. */
function expectConsistent(r: Readout): void {
  const q = fromTo(r.a, r.b);
  expectQ(r.q, q);
  expect(Math.abs(norm(r.q) - 1)).toBeLessThan(4 * SHOWN);
  const turned = rotate(r.q, V.normalize(r.a));
  expect(V.maxAbsDiff(turned, V.normalize(r.b))).toBeLessThan(8 * SHOWN);
}

async function frameEntries(page: Page, name = "frame:shortest-arc"): Promise<number[]> {
  return page.evaluate((n) => (window.rotationsFrames?.entries(n) ?? []).map((e) => e.duration), name);
}

/** The screen position of a camera-plane point in the widget's canvas. */
const screenOf = (page: Page, p: ScreenPoint, id = ID): Promise<ScreenPoint> =>
  canvasPoint(page.locator(`[id="${id}"] canvas`), HALF_HEIGHT, p);

describe(`<shortest-arc> on ${LESSON}`, () => {
  it("starts at x onto y with q = (√2/2, 0, 0, √2/2), draws, and adopts the build's typeset readout", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const r = await readout(page);
    expectQ(r.q, { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
    expect(r.theta).toBe(90);
    expectConsistent(r);
    await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
    await expect.poll(() => page.locator(`[id="${ID}"] .sa-tex .katex`).count()).toBeGreaterThan(0);
    const second = await readout(page, ANTI_ID);
    expectConsistent(second);
    expect(open.errors()).toEqual([]);
  });

  it("turns the selected direction with the arrow keys, Space switches which, and q follows fromTo", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const widget = page.locator(`[id="${ID}"]`);
    const stage = widget.locator(".sa-stage");
    await stage.focus();
    const start = await readout(page);
    // b = +Y stands nearly along the screen's up axis, which ← and → turn about: ↓ tips it.
    for (let i = 0; i < 3; i++) await stage.press("ArrowDown");
    let r = await readout(page);
    expect(V.maxAbsDiff(r.b, start.b), "b moved").toBeGreaterThan(0.1);
    expect(r.a).toEqual(start.a);
    expectConsistent(r);

    await stage.press(" ");
    expect(await widget.locator('input[type="radio"][value="a"]').isChecked()).toBe(true);
    await stage.press("ArrowUp");
    await stage.press("ArrowUp");
    const moved = await readout(page);
    // Two 5° steps about a screen axis about 35° from a: a turns by some 8°.
    expect(V.angleBetween(moved.a, r.a) / (Math.PI / 180), "a moved, degrees").toBeGreaterThan(5);
    expect(moved.b).toEqual(r.b);
    expectConsistent(moved);

    // Shift turns the view, not a direction.
    await stage.press("Shift+ArrowLeft");
    r = await readout(page);
    expect(r.a).toEqual(moved.a);
    expect(r.b).toEqual(moved.b);
    expect(open.errors()).toEqual([]);
  });

  it("drags b's tip to the point of the sphere under the pointer, then a's, with q following, and frames are drawn", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    // The widget is taller than the window: the view itself must be on screen to be dragged.
    await page.locator(`[id="${ID}"] canvas`).scrollIntoViewIfNeeded();
    const drag = async (from: { x: number; y: number }, to: { x: number; y: number }): Promise<void> => {
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      const steps = 40;
      for (let i = 1; i <= steps; i++) {
        await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
      }
      await nextFrames(page, 2);
      await page.mouse.up();
    };
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:shortest-arc");
      window.rotationsFrames?.clear("input:shortest-arc");
    });
    // b = +Y: its tip, seen through the start view, dragged to the sphere's point in front.
    await drag(
      await screenOf(page, rotate(START_VIEW, V.vec3(0, SPHERE, 0))),
      await screenOf(page, { x: 0, y: 0 }),
    );
    const frames = await frameEntries(page);
    const inputs = await frameEntries(page, "input:shortest-arc");
    expect(frames.length, "frames drawn during the drag").toBeGreaterThan(5);
    const f = stats(frames);
    const i = stats(inputs);
    console.log(
      `shortest-arc frame JS time while dragging: ${frames.length} frames, mean ${f.mean.toFixed(2)} ms, p95 ${f.p95.toFixed(2)} ms, max ${f.max.toFixed(2)} ms; ` +
        `pointer-move handling (readouts, plot marks): ${inputs.length} moves, mean ${i.mean.toFixed(2)} ms, max ${i.max.toFixed(2)} ms`,
    );
    // The figures are reported, not asserted: speed is judged by `npm run bench:frames`.

    let r = await readout(page);
    const front = V.normalize(rotate(conj(START_VIEW), V.vec3(0, 0, 1)));
    expect(V.maxAbsDiff(r.b, front), "b is the direction in front of the viewer").toBeLessThan(0.02);
    expectConsistent(r);

    // a = +X, dragged up to the top of the sphere as seen.
    await drag(
      await screenOf(page, rotate(START_VIEW, V.vec3(SPHERE, 0, 0))),
      await screenOf(page, { x: 0, y: 1 }),
    );
    r = await readout(page);
    expect(V.maxAbsDiff(r.a, V.vec3(1, 0, 0)), "a moved").toBeGreaterThan(0.1);
    expect(await page.locator(`[id="${ID}"] input[type="radio"][value="a"]`).isChecked()).toBe(true);
    expectConsistent(r);
    expect(open.errors()).toEqual([]);
  });

  it("has presets: perpendicular, near parallel, exactly antiparallel (a unit half-turn onto b̂), near antiparallel", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const widget = page.locator(`[id="${ID}"]`);
    const preset = (name: RegExp) => widget.getByRole("button", { name });
    const line = async (name: string): Promise<string> =>
      (await widget.locator(`.sa-text li[data-value="${name}"]`).textContent()) ?? "";

    await preset(/^Antiparallel/u).click();
    let r = await readout(page);
    expect(r.b).toEqual(V.vec3(-1, 0, 0));
    // fromTo's choice for x onto −x: the half-turn about +Y, the perpendicular nearest up.
    expectQ(r.q, { w: 0, x: 0, y: 1, z: 0 });
    expect(r.theta).toBe(180);
    expectConsistent(r);
    const said = widget.locator(".sa-case");
    await expect.poll(() => said.isVisible()).toBe(true);
    expect(await said.innerText()).toMatch(
      /exactly antiparallel.*collinearity check.*nearest world up \(\+Y\)/su,
    );

    await preset(/^Near parallel/u).click();
    r = await readout(page);
    expectConsistent(r);
    expect(V.angleBetween(r.a, r.b) / (Math.PI / 180)).toBeCloseTo(0.005, 9);
    expect(await line("arccos32")).toMatch(/q = \(1\.00000000, 0\.00000000, 0\.00000000, 0\.00000000\)/u);
    expect(await line("melax32")).toMatch(/error \d/u);
    expect(await said.isVisible()).toBe(false);

    await preset(/^Near antiparallel/u).click();
    r = await readout(page);
    expectConsistent(r);
    expect(180 - V.angleBetween(r.a, r.b) / (Math.PI / 180)).toBeCloseTo(0.005, 9);
    expect(await line("melax32")).toMatch(/fails: s rounded to 0/u);
    expect(await widget.locator(".sa-table32").innerText()).toMatch(/fails: s = 0/u);

    await preset(/^Perpendicular/u).click();
    r = await readout(page);
    expect(r.theta).toBe(90);
    expectConsistent(r);

    // The lesson's own example: (0, 0, 1) onto (0, 0, −1) is q = (0, 0, 1, 0).
    await ready(page, ANTI_ID);
    await page
      .locator(`[id="${ANTI_ID}"]`)
      .getByRole("button", { name: /^Antiparallel/u })
      .click();
    r = await readout(page, ANTI_ID);
    expect(r.b).toEqual(V.vec3(0, 0, -1));
    expectQ(r.q, { w: 0, x: 0, y: 1, z: 0 });
    expectConsistent(r);
    expect(open.errors()).toEqual([]);
  });

  it("refuses a zero vector (and a typo) in words and keeps its state", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const widget = page.locator(`[id="${ID}"]`);
    const field = widget.locator(`input[id="${ID}-b"]`);
    const before = await readout(page);
    await field.fill("0, 0, 0");
    await field.press("Enter");
    const error = widget.locator(`[id="${ID}-b-error"]`);
    await expect.poll(() => error.textContent()).toMatch(/zero vector has no direction.*b is still 0, 1, 0/u);
    expect(await field.getAttribute("aria-invalid")).toBe("true");
    const q = (await readout(page)).q;
    expectQ(q, before.q);
    await field.fill("1, 2");
    await field.press("Enter");
    await expect.poll(() => error.textContent()).toMatch(/^Not a direction: /u);
    expectQ((await readout(page)).q, before.q);
    // A good value clears the message and takes effect.
    await field.fill("0, 0, 2");
    await field.press("Enter");
    await expect.poll(() => error.textContent()).toBe("");
    const r = await readout(page);
    expectQ(r.q, fromTo(V.vec3(1, 0, 0), V.vec3(0, 0, 2)));
    expect(open.errors()).toEqual([]);
  });

  it("round trips its state through the URL", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), `${ID}.a=0,0,1&${ID}.b=0,0,-1&${ID}.plane=true`));
    await ready(page);
    let r = await readout(page);
    expect(r.a).toEqual(V.vec3(0, 0, 1));
    expect(r.b).toEqual(V.vec3(0, 0, -1));
    expectQ(r.q, { w: 0, x: 0, y: 1, z: 0 });
    expect(await page.locator(`[id="${ID}"] input[type="checkbox"]`).isChecked()).toBe(true);
    const stage = page.locator(`[id="${ID}"] .sa-stage`);
    await stage.focus();
    await stage.press("ArrowLeft");
    const moved = await readout(page);
    await expect
      .poll(() => page.evaluate(() => location.search))
      .toMatch(new RegExp(`${ID}\\.b=(?!0,0,-1)`, "u"));
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    await ready(page);
    r = await readout(page);
    expect(r.b).toEqual(moved.b);
    expect(r.a).toEqual(V.vec3(0, 0, 1));
    expectConsistent(r);
    expect(open.errors()).toEqual([]);
  });

  it("plots both methods' float32 errors in two panels, with failures, this pair's marks and a table", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const plot = page.locator(`[id="${ID}"] .sa-plot`);
    const report = await plot.evaluate((fig) => {
      const panels = [...fig.querySelectorAll("svg.sa-svg")];
      return panels.map((svg) => ({
        label: svg.getAttribute("aria-label") ?? "",
        arccos: svg.querySelector(".sa-series-arccos path")?.getAttribute("d")?.length ?? 0,
        melax: svg.querySelector(".sa-series-melax path")?.getAttribute("d")?.length ?? 0,
        arccosMarks: svg.querySelectorAll(".sa-series-arccos circle").length,
        melaxMarks: svg.querySelectorAll(".sa-series-melax rect").length,
        melaxFails: svg.querySelectorAll(".sa-series-melax .sa-x").length,
        arccosFails: svg.querySelectorAll(".sa-series-arccos .sa-x").length,
        pairShown: svg.classList.contains("sa-has-pair"),
      }));
    });
    expect(report).toHaveLength(2);
    const [parallel, antiparallel] = report;
    for (const p of report) {
      expect(p.arccos, "arccos series path").toBeGreaterThan(100);
      expect(p.melax, "Melax series path").toBeGreaterThan(100);
      expect(p.label).toMatch(/log scales/u);
    }
    expect(parallel?.melaxFails, "Melax never fails near parallel").toBe(0);
    expect(antiparallel?.melaxFails, "Melax fails near antiparallel").toBeGreaterThan(5);
    expect(antiparallel?.arccosFails).toBe(0);
    // The starting pair, at 90°, belongs to the near-parallel panel.
    expect(report.map((p) => p.pairShown)).toEqual([true, false]);
    expect(await plot.locator(".sa-finding").allInnerTexts()).toEqual([
      expect.stringMatching(/^Near parallel, Melax's trick stays within/u),
      expect.stringMatching(/^Near antiparallel, both lose digits/u),
    ]);
    await plot.locator("details summary").click();
    expect(await plot.locator("details table tbody tr").count()).toBe(16);
    expect(await plot.locator("details table").first().innerText()).toMatch(/fails|\d × 10/u);
    expect(open.errors()).toEqual([]);
  });

  it("says in words that WebGL is missing, and keeps its keys, presets and readouts, without WebGL", async () => {
    open = await openContext({ flavour: "no-webgl" });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page);
    const widget = page.locator(`[id="${ID}"]`);
    await expect.poll(() => widget.innerText()).toMatch(/needs WebGL/u);
    const stage = widget.locator(".sa-stage");
    await stage.focus();
    await stage.press("ArrowRight");
    let r = await readout(page);
    expect(V.maxAbsDiff(r.b, V.vec3(0, 1, 0))).toBeGreaterThan(0.01);
    expectConsistent(r);
    await widget.getByRole("button", { name: /^Antiparallel/u }).click();
    r = await readout(page);
    expectQ(r.q, { w: 0, x: 0, y: 1, z: 0 });
    expect(await widget.locator("svg.sa-svg").count()).toBe(2);
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots in light, dark, projector, phone and presentation",
    async () => {
      await shootWidgets(
        "/tmp/shortest-arc",
        [
          ...themeShots(LESSON, ID),
          {
            name: "antiparallel-plane",
            lesson: LESSON,
            id: ANTI_ID,
            query: `theme=light&${ANTI_ID}.b=0,0,-1&${ANTI_ID}.plane=true`,
          },
          { name: "dark-antiparallel", lesson: LESSON, id: ANTI_ID, query: "theme=dark" },
        ].map((s) => ({ ...s, prepare: (page: Page) => ready(page, s.id) })),
      );
      await shootPresenting("/tmp/shortest-arc", "present", LESSON, "melax.4", ID, (page) => ready(page));
    },
  );
});

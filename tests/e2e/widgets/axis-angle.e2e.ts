/**
 * <axis-angle> in Chromium: the canvas draws, keys and drags change q exactly as
 * fromAxisAngle says (read from the widget's text readout), the URL round trips. Also measures
 * the JS time per frame while dragging, and saves screenshots under /tmp/axis-angle/. What
 * every 3D widget must do (idle frames, lost context, freeing it, no WebGL, bad URL values)
 * is in kit/scene-widget-suite.ts.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import { fromAxisAngle, rotate } from "../../../src/math/quat";
import type { Quat } from "../../../src/math/quat";
import { normalize, vec3 } from "../../../src/math/vec3";
import type { Vec3 } from "../../../src/math/vec3";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "../../../src/widgets/axis-angle/layout";
import { gotoSettled, nextFrames, openContext, type Watched } from "../support/browser";
import { screenOf as canvasPoint, type ScreenPoint } from "../support/canvas";
import { describeFrames, frameEntries as frameEntries_ } from "../support/frames";
import { numbers } from "../support/numbers";
import { gotoReady } from "../support/settle";
import { requirePage, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets, themeShots } from "../support/screenshots";

const LESSON = "lessons/03-rotation-quaternions.html";
const ID = "axis-angle-z";
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;
const DEG = Math.PI / 180;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

interface Readout {
  axis: Vec3;
  angle: number;
  q: Quat;
}

async function readout(page: Page, id = ID): Promise<Readout> {
  const line = async (name: string): Promise<number[]> =>
    numbers((await page.locator(`[id="${id}"] .aa-text li[data-value="${name}"]`).textContent()) ?? "");
  const [ax = NaN, ay = NaN, az = NaN] = await line("axis");
  const [angle = NaN] = await line("angle");
  const [w = NaN, x = NaN, y = NaN, z = NaN] = await line("q");
  return { axis: vec3(ax, ay, az), angle, q: { w, x, y, z } };
}

function expectQ(actual: Quat, expected: Quat): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(Math.abs(actual[k] - expected[k]), k).toBeLessThanOrEqual(SHOWN);
}

/** The q that src/math gives for the shown axis and angle (the axis as shown: 4 decimals). */
function expectConsistent(r: Readout): void {
  expectQ(r.q, fromAxisAngle(r.axis, r.angle * DEG));
}

const frameEntries = (page: Page): Promise<number[]> => frameEntries_(page, "axis-angle");

/** The screen position of a camera-plane point in the widget's stage. */
const screenOf = (page: Page, p: ScreenPoint): Promise<ScreenPoint> =>
  canvasPoint(page.locator(`[id="${ID}"] canvas`), HALF_HEIGHT, p);

describe(`<axis-angle> on ${LESSON}`, () => {
  it("starts at 90° about z with q = (√2/2, 0, 0, √2/2), and draws", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const r = await readout(page);
    expectQ(r.q, { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
    expectConsistent(r);
    await page.locator(`[id="${ID}"] canvas`).scrollIntoViewIfNeeded();
    await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
    // The typeset readout is the build's: its TeX matches what the widget would write.
    await expect.poll(() => page.locator(`[id="${ID}"] .aa-tex .katex`).count()).toBeGreaterThan(0);
    expect(open.errors()).toEqual([]);
  });

  it("loads three.js only once the reader scrolls near a 3D widget", async () => {
    open = await openContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
    const { page } = open;
    const scripts: string[] = [];
    page.on("request", (req) => {
      if (req.resourceType() === "script") scripts.push(new URL(req.url()).pathname.split("/").pop() ?? "");
    });
    await gotoSettled(page, requirePage(LESSON), { wake: false });
    const threeChunk = (): string[] => scripts.filter((s) => /^three-[\w-]+\.js$/u.test(s));
    expect(threeChunk(), "three.js requested at the top of the lesson").toEqual([]);
    expect(await page.evaluate(() => customElements.get("axis-angle") === undefined)).toBe(true);
    await page.locator(`[id="${ID}"]`).scrollIntoViewIfNeeded();
    await page.waitForFunction(() => customElements.get("axis-angle") !== undefined);
    expect(threeChunk()).toHaveLength(1);
    await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
    expect(open.errors()).toEqual([]);
  });

  it("turns q as fromAxisAngle says when the angle slider and the axis keys move", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const slider = page.locator(`[id="${ID}"] input[type=range]`);
    await slider.focus();
    await slider.press("ArrowRight");
    let r = await readout(page);
    expect(r.angle, "after one →").toBe(91);
    expectConsistent(r);
    for (let i = 1; i < 5; i++) await slider.press("ArrowRight");
    r = await readout(page);
    expect(r.angle).toBe(95);
    expectConsistent(r);
    expectQ(r.q, fromAxisAngle(vec3(0, 0, 1), 95 * DEG));

    const stage = page.locator(`[id="${ID}"] .aa-stage`);
    await stage.focus();
    await stage.press("ArrowUp");
    await stage.press("ArrowRight");
    r = await readout(page);
    expect(Math.abs(r.axis.z - 1), "the axis moved off z").toBeGreaterThan(1e-3);
    expectConsistent(r);
    expect(open.errors()).toEqual([]);
  });

  it("drags the axis tip to where the pointer is on the sphere, and q follows", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await page.locator(`[id="${ID}"] canvas`).scrollIntoViewIfNeeded();
    const tip = rotate(START_VIEW, vec3(0, 0, SPHERE));
    const from = await screenOf(page, tip);
    // To the sphere's point straight in front of the viewer: the axis becomes the view direction.
    const to = await screenOf(page, { x: 0, y: 0 });
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:axis-angle");
    });
    const steps = 40;
    for (let i = 1; i <= steps; i++) {
      await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    }
    await nextFrames(page, 2);
    await page.mouse.up();
    const durations = await frameEntries(page);
    expect(durations.length, "frames drawn during the drag").toBeGreaterThan(5);
    console.log(`axis-angle frame JS time while dragging: ${describeFrames(durations)}`);

    const r = await readout(page);
    // The point in front of the viewer, seen through the start view, in world coordinates.
    const expected = normalize(
      rotate({ w: START_VIEW.w, x: -START_VIEW.x, y: -START_VIEW.y, z: -START_VIEW.z }, vec3(0, 0, 1)),
    );
    for (const k of ["x", "y", "z"] as const) expect(Math.abs(r.axis[k] - expected[k]), k).toBeLessThan(0.02);
    expectConsistent(r);
    expect(open.errors()).toEqual([]);
  });

  it("round trips its state through the URL, and the preset brings back 90° about z", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), `${ID}.axis=1,1,0&${ID}.angle=120`));
    let r = await readout(page);
    expect(r.angle).toBe(120);
    expectQ(r.q, fromAxisAngle(vec3(1, 1, 0), 120 * DEG));
    const slider = page.locator(`[id="${ID}"] input[type=range]`);
    await slider.focus();
    await slider.press("ArrowLeft");
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${ID}.angle=119`);
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    r = await readout(page);
    expect(r.angle).toBe(119);
    expectQ(r.q, fromAxisAngle(vec3(1, 1, 0), 119 * DEG));
    await page.locator(`[id="${ID}"] .aa-preset`).click();
    r = await readout(page);
    expectQ(r.q, { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
    expect(open.errors()).toEqual([]);
  });

  it("keeps its axis and says why when a typed axis is not one", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const field = page.locator(`[id="${ID}"] .aa-axis input`);
    await field.fill("0, 0, 0");
    await field.press("Enter");
    await expect.poll(() => page.locator(`[id="${ID}"] .aa-error`).textContent()).toMatch(/zero vector/u);
    expectQ((await readout(page)).q, { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
    expect(open.errors()).toEqual([]);
  });

  it("turns 0° → 720° in the double-cover demo: the plane is back at 360°, q only at 720°", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    await gotoReady(page, requirePage("lessons/04-rotating-vectors.html"));
    const id = "double-cover";
    const widget = page.locator(`[id="${id}"]`);
    await widget.scrollIntoViewIfNeeded();
    const matrix = async (): Promise<number[]> =>
      numbers((await widget.locator('.aa-text li[data-value="matrix"]').textContent()) ?? "");
    const start = await matrix();
    expectQ((await readout(page, id)).q, { w: 1, x: 0, y: 0, z: 0 });
    const play = widget.locator(".aa-cover-play");
    await expect.poll(() => play.textContent()).toMatch(/90° steps/u);
    await play.click();
    // With reduced motion the turn jumps by 90°: it passes 360° on its way to 720°.
    await expect.poll(async () => (await readout(page, id)).angle, { timeout: 8000 }).toBe(360);
    const half = await readout(page, id);
    expectQ(half.q, { w: -1, x: 0, y: 0, z: 0 });
    expectConsistent(half);
    expect(await matrix(), "the plane's matrix at 360° is its matrix at 0°").toEqual(start);
    expect(await widget.locator(".aa-cover-sentence").textContent()).toMatch(
      /back at its start, but q = −1/u,
    );
    await expect.poll(async () => (await readout(page, id)).angle, { timeout: 8000 }).toBe(720);
    expectQ((await readout(page, id)).q, { w: 1, x: 0, y: 0, z: 0 });
    await expect.poll(() => play.textContent()).toMatch(/^Turn/u);
    // Finished: no frame loop is left running.
    await page.waitForTimeout(300);
    const before = (await frameEntries(page)).length;
    await page.waitForTimeout(1000);
    expect((await frameEntries(page)).length - before, "frames drawn after the turn ended").toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots in light, dark, projector, phone and presentation",
    async () => {
      await shootWidgets("/tmp/axis-angle", [
        ...themeShots(LESSON, ID),
        {
          name: "turned-120-about-111",
          lesson: LESSON,
          id: ID,
          query: `theme=light&${ID}.axis=1,1,1&${ID}.angle=120`,
        },
      ]);
      await shootPresenting("/tmp/axis-angle", "present", LESSON, "axis-angle", ID);
    },
  );
});

/**
 * <slerp-sphere> in Chromium, on lesson 7 where it stands three times: the four paths draw,
 * each in its own viewport of one canvas and in its own colour; t, the rotation rule and the
 * short-way test change the picture and the readouts exactly as src/math says; the URL round
 * trips; typed input is normalized or refused with a message; without WebGL the quaternion
 * circle and the plots still show. Measures the JS time per frame while dragging, checks
 * that nothing is drawn while idle (after Play too), and saves screenshots under
 * /tmp/slerp-sphere/.
 */
import type { Locator, Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import type { Method } from "../../../src/math/interp-series";
import { METHODS, interpolateBy } from "../../../src/math/interp-series";
import type { Quat } from "../../../src/math/quat";
import { dot, neg, norm, normalize, rotate, rotateByConjugate } from "../../../src/math/quat";
import type { Vec3 } from "../../../src/math/vec3";
import { Z_AXIS, length } from "../../../src/math/vec3";
import { METHOD_COLOUR_HEX } from "../../../src/widgets/slerp-sphere/palette";
import { SIDE_ORDER, cells } from "../../../src/widgets/slerp-sphere/layout";
import { nextFrames, openContext, type Watched } from "../support/browser";

import { numbers } from "../support/numbers";
import { gotoReady } from "../support/settle";
import { decodePng, type Image } from "../support/png";
import { requirePage, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets } from "../support/screenshots";

const LESSON = "lessons/07-interpolation.html";
const QUARTER = "slerp-quarter";
const LONG = "slerp-long-way";
const SHORT = "slerp-short-way";
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;
/**
 * A shown quaternion is rounded to SHOWN per component, and a value computed from it (a tip,
 * a norm) moves by at most a few times that: the interpolations and q v q⁻¹ are Lipschitz
 * with small constants on unit inputs.
 */
const FROM_SHOWN = 10 * SHOWN;
/** A pixel of a method's colour: MeshBasicMaterial draws it flat, up to sRGB rounding and antialiasing inside the tube. */
const COLOUR_TOLERANCE = 12;
const SHOTS = "/tmp/slerp-sphere";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

function widget(page: Page, id: string): Locator {
  return page.locator(`[id="${id}"]`);
}

async function line(page: Page, id: string, name: string): Promise<string> {
  return (await widget(page, id).locator(`.ss-values li[data-value="${name}"]`).textContent()) ?? "";
}

async function quatLine(page: Page, id: string, name: string): Promise<Quat> {
  const text = await line(page, id, name);
  // "slerp(t) = (…)", "q used = −q = (…): a turn of 90°": the four numbers in the parentheses.
  const [w = NaN, x = NaN, y = NaN, z = NaN] = numbers(/\(([^()]*,[^()]*)\)/u.exec(text)?.[1] ?? "");
  return { w, x, y, z };
}

interface Shown {
  t: number;
  p: Quat;
  q: Quat;
  used: Quat;
  dot: number;
  values: Record<Method, Quat>;
  lerpNorm: number;
  tips: Record<Method, Vec3>;
}

async function readout(page: Page, id: string): Promise<Shown> {
  const [t = NaN] = numbers(await line(page, id, "t"));
  const [d = NaN] = numbers(await line(page, id, "dot"));
  const [lerpNorm = NaN] = numbers(await line(page, id, "lerp-norm"));
  const values = {} as Record<Method, Quat>;
  for (const m of METHODS) values[m] = await quatLine(page, id, m);
  const tipNumbers = numbers(await line(page, id, "tips"));
  const tips = {} as Record<Method, Vec3>;
  METHODS.forEach((m, i) => {
    const [x = NaN, y = NaN, z = NaN] = tipNumbers.slice(3 * i, 3 * i + 3);
    tips[m] = { x, y, z };
  });
  return {
    t,
    p: await quatLine(page, id, "p"),
    q: await quatLine(page, id, "q"),
    used: await quatLine(page, id, "used"),
    dot: d,
    values,
    lerpNorm,
    tips,
  };
}

function expectNear(actual: Quat | Vec3, expected: Quat | Vec3, tolerance: number, what: string): void {
  for (const k of Object.keys(expected) as (keyof typeof expected)[]) {
    const a = (actual as unknown as Record<string, number>)[k]!;
    const e = (expected as unknown as Record<string, number>)[k]!;
    expect(Math.abs(a - e), `${what}.${k}: shown ${a}, src/math ${e}`).toBeLessThanOrEqual(tolerance);
  }
}

/** Every readout against src/math, from the p, q and t the widget shows. */
function expectConsistent(r: Shown, shortest: boolean, rule: "inverse" | "conjugate"): void {
  const p = normalize(r.p);
  const q = normalize(r.q);
  const opts = { shortest };
  expect(Math.abs(r.dot - dot(p, q))).toBeLessThanOrEqual(FROM_SHOWN);
  expectNear(r.used, shortest && dot(p, q) < 0 ? neg(q) : q, SHOWN, "q used");
  for (const m of METHODS) {
    const v = interpolateBy(m, p, q, r.t, opts);
    expectNear(r.values[m], v, FROM_SHOWN, m);
    const tip = rule === "conjugate" ? rotateByConjugate(v, Z_AXIS) : rotate(v, Z_AXIS);
    expectNear(r.tips[m], tip, FROM_SHOWN, `${m}'s tip`);
  }
  expect(Math.abs(r.lerpNorm - norm(interpolateBy("lerp", p, q, r.t, opts)))).toBeLessThanOrEqual(FROM_SHOWN);
}

async function frameEntries(page: Page): Promise<number[]> {
  return page.evaluate(() =>
    (window.rotationsFrames?.entries("frame:slerp-sphere") ?? []).map((e) => e.duration),
  );
}

/** Waits until the widget's module has loaded and its canvas has drawn at least once. */
async function shown(page: Page, id: string): Promise<void> {
  await widget(page, id).scrollIntoViewIfNeeded();
  await page.waitForFunction(() => customElements.get("slerp-sphere") !== undefined);
  // The widget is taller than the screen: its views, not its end, must be in sight.
  await widget(page, id).locator(".ss-stage").scrollIntoViewIfNeeded();
  await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
  await nextFrames(page, 2);
}

async function canvasImage(page: Page, id: string): Promise<Image> {
  const canvas = widget(page, id).locator("canvas");
  return decodePng(await canvas.screenshot({ animations: "disabled" }));
}

/** Pixels of a colour in a rectangle of an image, within COLOUR_TOLERANCE on each channel. */
function countColour(
  img: Image,
  hex: number,
  box: { x: number; y: number; width: number; height: number },
): number {
  const r = (hex >> 16) & 255;
  const g = (hex >> 8) & 255;
  const b = hex & 255;
  let n = 0;
  const x1 = Math.min(img.width, Math.round(box.x + box.width));
  const y1 = Math.min(img.height, Math.round(box.y + box.height));
  for (let y = Math.round(box.y); y < y1; y++)
    for (let x = Math.round(box.x); x < x1; x++) {
      const o = 4 * (y * img.width + x);
      if (
        Math.abs(img.rgba[o]! - r) <= COLOUR_TOLERANCE &&
        Math.abs(img.rgba[o + 1]! - g) <= COLOUR_TOLERANCE &&
        Math.abs(img.rgba[o + 2]! - b) <= COLOUR_TOLERANCE
      )
        n++;
    }
  return n;
}

/** A cheap fingerprint of a rectangle's pixels, to tell whether it changed. */
function fingerprint(img: Image, box: { x: number; y: number; width: number; height: number }): string {
  let h = 2166136261;
  for (let y = Math.round(box.y); y < Math.round(box.y + box.height); y++)
    for (let x = Math.round(box.x); x < Math.round(box.x + box.width); x++) {
      const o = 4 * (y * img.width + x);
      for (let k = 0; k < 3; k++) h = Math.imul(h ^ img.rgba[o + k]!, 16777619) >>> 0;
    }
  return h.toString(16);
}

/** The viewports in the screenshot's pixels (it is taken at a device pixel ratio of 1). */
function quadrants(img: Image): ReturnType<typeof cells> {
  return cells("side", img.width, img.height);
}

describe(`<slerp-sphere> on ${LESSON}`, () => {
  it("draws the four paths, each in its own viewport and its own colour, from one WebGL context", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    expect(await widget(page, QUARTER).locator("canvas").count(), "one canvas for four views").toBe(1);
    const img = await canvasImage(page, QUARTER);
    for (const [i, cell] of quadrants(img).entries()) {
      const own = SIDE_ORDER[i]!;
      const ownCount = countColour(img, METHOD_COLOUR_HEX[own], cell);
      expect(ownCount, `${own}'s colour in its view`).toBeGreaterThan(150);
      for (const other of METHODS.filter((m) => m !== own)) {
        expect(
          countColour(img, METHOD_COLOUR_HEX[other], cell),
          `${other}'s colour in ${own}'s view`,
        ).toBeLessThan(ownCount * 0.03);
      }
    }
    const labels = await widget(page, QUARTER).locator(".ss-label").allTextContents();
    expect(labels).toEqual(["lerp", "nlerp", "slerp", "fast slerp"]);
    expectConsistent(await readout(page, QUARTER), true, "inverse");
    expect(open.errors()).toEqual([]);
  });

  it("moves every method's point as src/math says when t changes, and redraws", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    let r = await readout(page, QUARTER);
    expect(r.t).toBe(0.25);
    expectConsistent(r, true, "inverse");
    const before = await canvasImage(page, QUARTER);
    const slider = widget(page, QUARTER).locator('input[type="range"]');
    await slider.focus();
    for (let i = 0; i < 25; i++) await slider.press("ArrowRight");
    r = await readout(page, QUARTER);
    expect(r.t).toBe(0.5);
    expectConsistent(r, true, "inverse");
    // The lesson's worked example: slerp at ½ is (cos 22.5°, sin 22.5°, 0, 0).
    expectNear(
      r.values.slerp,
      { w: Math.cos(Math.PI / 8), x: Math.sin(Math.PI / 8), y: 0, z: 0 },
      SHOWN,
      "slerp(½)",
    );
    await nextFrames(page, 2);
    const after = await canvasImage(page, QUARTER);
    for (const cell of quadrants(after)) expect(fingerprint(after, cell)).not.toBe(fingerprint(before, cell));
    expect(open.errors()).toEqual([]);
  });

  it("with the slides' q v q*, shrinks only lerp's tip, to |lerp|², and says so", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const w = widget(page, QUARTER);
    const before = await canvasImage(page, QUARTER);
    let r = await readout(page, QUARTER);
    // With q v q⁻¹ lerp turns the nose exactly as nlerp does.
    expectNear(r.tips.lerp, r.tips.nlerp, SHOWN, "lerp's tip against nlerp's");
    await expect
      .poll(() => w.locator(".ss-note").first().textContent())
      .toMatch(/lerp and nlerp are even the same rotation/u);
    await w.getByLabel("q v q* (the slides)").check();
    r = await readout(page, QUARTER);
    expectConsistent(r, true, "conjugate");
    expect(Math.abs(length(r.tips.lerp) - r.lerpNorm ** 2)).toBeLessThanOrEqual(FROM_SHOWN);
    expect(length(r.tips.lerp)).toBeLessThan(0.9);
    for (const m of ["nlerp", "slerp", "fast"] as const)
      expect(Math.abs(length(r.tips[m]) - 1)).toBeLessThanOrEqual(FROM_SHOWN);
    await expect.poll(() => w.locator(".ss-note").first().textContent()).toMatch(/sinks inside the sphere/u);
    await nextFrames(page, 2);
    const after = await canvasImage(page, QUARTER);
    const [lerpCell, ...rest] = quadrants(after);
    expect(fingerprint(after, lerpCell!), "lerp's view").not.toBe(fingerprint(before, lerpCell!));
    // Unit quaternions turn the same by both rules: those three views do not change at all.
    for (const cell of rest) expect(fingerprint(after, cell)).toBe(fingerprint(before, cell));
    expect(open.errors()).toEqual([]);
  });

  it("takes the long way or the short way as the toggle says, draws both, and says which the test picks", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, LONG);
    const w = widget(page, LONG);
    let r = await readout(page, LONG);
    expect(r.dot).toBeCloseTo(-Math.SQRT1_2, 4);
    expectNear(r.used, r.q, 0, "q used on the long way");
    expectConsistent(r, false, "inverse");
    expect(await w.locator(".ss-choice").textContent()).toMatch(
      /short way is off: the path goes to q itself, the long way \(a turn of 270°\)/u,
    );
    const longImage = await canvasImage(page, LONG);
    await w.getByLabel("Short way: use −q when p·q < 0").check();
    r = await readout(page, LONG);
    expectNear(r.used, neg(r.q), 0, "q used on the short way");
    expectConsistent(r, true, "inverse");
    expect(await w.locator(".ss-choice").textContent()).toMatch(
      /the test picks −q, the short way \(a turn of 90°\)/u,
    );
    expect(await w.locator(".ss-choice").textContent()).toMatch(/take −p/u);
    await nextFrames(page, 2);
    const shortImage = await canvasImage(page, LONG);
    expect(fingerprint(shortImage, quadrants(shortImage)[2]!)).not.toBe(
      fingerprint(longImage, quadrants(longImage)[2]!),
    );
    // The short-way widget below it shows the same state, drawn the same.
    await shown(page, SHORT);
    const other = await readout(page, SHORT);
    for (const m of METHODS) expectNear(other.values[m], r.values[m], 0, m);
    // q → −q with the short way on: the test flips it back, so the path does not change.
    await w.getByRole("button", { name: "q → −q" }).click();
    const negated = await readout(page, LONG);
    expectNear(negated.q, neg(r.q), 0, "q after q → −q");
    expectNear(negated.used, r.used, 0, "q used after q → −q");
    for (const m of METHODS) expectNear(negated.values[m], r.values[m], 0, m);
    // The circle draws both ways: the faint one goes to the other of ±q.
    expect(await w.locator(".ss-c-other path").getAttribute("d")).toMatch(/^M/u);
    expect(await w.locator(".ss-c-taken path").getAttribute("d")).toMatch(/^M/u);
    expect(open.errors()).toEqual([]);
  });

  it("round trips t, the view and the way through the URL, and Reset brings back the lesson's state", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(
      page,
      withQuery(requirePage(LESSON), `${QUARTER}.t=0.7&${QUARTER}.view=overlay&${QUARTER}.rotate=conjugate`),
    );
    await shown(page, QUARTER);
    const w = widget(page, QUARTER);
    expect((await readout(page, QUARTER)).t).toBe(0.7);
    expect(await w.getByLabel("overlaid").isChecked()).toBe(true);
    expect(await w.getByLabel("q v q* (the slides)").isChecked()).toBe(true);
    expect(await w.locator(".ss-label").allTextContents()).toEqual([
      "Overlaid, in lanes from the sphere out: lerp, nlerp, slerp, fast slerp",
    ]);
    // The overlay draws all four colours in one view.
    const img = await canvasImage(page, QUARTER);
    const whole = { x: 0, y: 0, width: img.width, height: img.height };
    for (const m of METHODS) expect(countColour(img, METHOD_COLOUR_HEX[m], whole), m).toBeGreaterThan(100);
    const slider = w.locator('input[type="range"]');
    await slider.focus();
    await slider.press("ArrowLeft");
    await w.getByLabel("side by side").check();
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${QUARTER}.t=0.69`);
    await expect.poll(() => page.evaluate(() => location.search)).not.toContain(`${QUARTER}.view=`);
    await page.reload();
    await shown(page, QUARTER);
    const r = await readout(page, QUARTER);
    expect(r.t).toBe(0.69);
    expectConsistent(r, true, "conjugate");
    expect(await w.getByLabel("side by side").isChecked()).toBe(true);
    await w.getByRole("button", { name: "Reset" }).click();
    expect((await readout(page, QUARTER)).t).toBe(0.25);
    expect(await w.getByLabel("q v q⁻¹").isChecked()).toBe(true);
    await expect.poll(() => page.evaluate(() => location.search)).not.toContain(QUARTER);
    expect(open.errors()).toEqual([]);
  });

  it("normalizes a typed non-unit p with a message, and keeps p and says why when the input is not a quaternion", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const w = widget(page, QUARTER);
    const field = w.getByRole("textbox", { name: /^q$/u });
    await field.fill("0, 0, 2, 0");
    await field.press("Enter");
    await expect
      .poll(() => w.locator(`[id="${QUARTER}-q-message"]`).textContent())
      .toMatch(/Normalized: \|q\| was 2\.0000/u);
    let r = await readout(page, QUARTER);
    expectNear(r.q, { w: 0, x: 0, y: 1, z: 0 }, 0, "q");
    expectConsistent(r, true, "inverse");
    await field.fill("1, 2, oops");
    await field.press("Enter");
    await expect
      .poll(() => w.locator(`[id="${QUARTER}-q-message"]`).textContent())
      .toMatch(/^Not a quaternion: .*q is still \(0\.0000, 0\.0000, 1\.0000, 0\.0000\)/u);
    expect(await field.getAttribute("aria-invalid")).toBe("true");
    await field.fill("0,0,0,0");
    await field.press("Enter");
    await expect
      .poll(() => w.locator(`[id="${QUARTER}-q-message"]`).textContent())
      .toMatch(/zero quaternion is no rotation/u);
    r = await readout(page, QUARTER);
    expectNear(r.q, { w: 0, x: 0, y: 1, z: 0 }, 0, "q kept");
    // A preset: the pair with p·q < 0.
    await w.getByRole("button", { name: "p·q < 0" }).click();
    r = await readout(page, QUARTER);
    expect(r.dot).toBeCloseTo(-Math.SQRT1_2, 4);
    expectNear(r.used, neg(r.q), 0, "q used");
    expect(await field.getAttribute("aria-invalid")).toBeNull();
    expect(open.errors()).toEqual([]);
  });

  it("draws frames while the view is dragged, and turns q itself in the q mode", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const w = widget(page, QUARTER);
    /** Drags from and to points given as fractions of the canvas, measured now (a click above may have scrolled). */
    const drag = async (
      from: { x: number; y: number },
      to: { x: number; y: number },
      steps = 40,
    ): Promise<number[]> => {
      await w.locator(".ss-stage").scrollIntoViewIfNeeded();
      const box = await w.locator("canvas").boundingBox();
      if (!box) throw new Error("no canvas box");
      const at = (f: { x: number; y: number }): { x: number; y: number } => ({
        x: box.x + box.width * f.x,
        y: box.y + box.height * f.y,
      });
      const a = at(from);
      const b = at(to);
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      await page.evaluate(() => {
        window.rotationsFrames?.clear("frame:slerp-sphere");
      });
      for (let i = 1; i <= steps; i++) {
        await page.mouse.move(a.x + ((b.x - a.x) * i) / steps, a.y + ((b.y - a.y) * i) / steps);
      }
      await nextFrames(page, 2);
      await page.mouse.up();
      return frameEntries(page);
    };
    /**
     * Logs the figures and returns the median: a frame's measure is wall-clock time, and on a
     * shared CI machine a few frames are preempted by other processes for tens of ms (p95 and
     * max show it); the median is what a frame of this widget costs.
     */
    const report = (what: string, d: number[]): number => {
      const mean = d.reduce((a, b) => a + b, 0) / d.length;
      const sorted = [...d].sort((a, b) => a - b);
      const median = sorted[Math.floor(sorted.length / 2)] ?? NaN;
      const p95 = sorted[Math.floor(sorted.length * 0.95)] ?? NaN;
      console.log(
        `slerp-sphere frame JS time while dragging ${what}: ${d.length} frames, mean ${mean.toFixed(2)} ms, median ${median.toFixed(2)} ms, p95 ${p95.toFixed(2)} ms, max ${Math.max(...d).toFixed(2)} ms`,
      );
      return median;
    };
    const q0 = (await readout(page, QUARTER)).q;
    // In the lerp view (top left), across the sphere: the camera turns, q does not.
    const start = { x: 0.15, y: 0.25 };
    const end = { x: 0.35, y: 0.3 };
    const viewFrames = await drag(start, end, 80);
    expect(viewFrames.length, "frames drawn during the drag").toBeGreaterThan(5);
    // The figures are reported, not asserted: speed is judged by `npm run bench:frames`.
    report("the view", viewFrames);
    expectNear((await readout(page, QUARTER)).q, q0, 0, "q after turning the view");

    await w.locator(`[id="${QUARTER}-drag-q"]`).check();
    const qFrames = await drag(start, end, 80);
    expect(qFrames.length).toBeGreaterThan(5);
    report("q (every path resampled)", qFrames);
    const r = await readout(page, QUARTER);
    expect(
      Math.abs(r.q.w - q0.w) + Math.abs(r.q.x - q0.x) + Math.abs(r.q.y - q0.y) + Math.abs(r.q.z - q0.z),
    ).toBeGreaterThan(0.05);
    expect(Math.abs(norm(r.q) - 1)).toBeLessThanOrEqual(2 * SHOWN);
    expectConsistent(r, true, "inverse");
    // Let go: the dragged q is in the URL.
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${QUARTER}.q=`);
    expect(open.errors()).toEqual([]);
  });

  it("turns the view or q with the arrow keys on the views", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const w = widget(page, QUARTER);
    const stage = w.locator(".ss-stage");
    const before = await canvasImage(page, QUARTER);
    await stage.focus();
    await stage.press("ArrowRight");
    await nextFrames(page, 2);
    expect(
      fingerprint(await canvasImage(page, QUARTER), {
        x: 0,
        y: 0,
        width: before.width,
        height: before.height,
      }),
    ).not.toBe(fingerprint(before, { x: 0, y: 0, width: before.width, height: before.height }));
    const q0 = (await readout(page, QUARTER)).q;
    await w.locator(`[id="${QUARTER}-drag-p"]`).check();
    await stage.focus();
    await stage.press("ArrowUp");
    const r = await readout(page, QUARTER);
    expectNear(r.q, q0, 0, "q while p turns");
    expect(Math.abs(r.p.w - 1)).toBeGreaterThan(1e-4);
    expectConsistent(r, true, "inverse");
    expect(open.errors()).toEqual([]);
  });

  it("steps t through 0, ¼, ½, ¾, 1 for the presentation clicker, then lets the slide move on", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const step = (d: 1 | -1): Promise<boolean> =>
      widget(page, QUARTER).evaluate(
        (el, dir) => (el as unknown as { step(d: 1 | -1): boolean }).step(dir),
        d,
      );
    const seen: number[] = [];
    while (await step(1)) seen.push((await readout(page, QUARTER)).t);
    expect(seen).toEqual([0.5, 0.75, 1]);
    expect(await step(-1)).toBe(true);
    expect((await readout(page, QUARTER)).t).toBe(0.75);
    expect(open.errors()).toEqual([]);
  });

  it("draws no frame while idle, and none once Play has run t to 1", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    await page.waitForTimeout(500);
    let before = (await frameEntries(page)).length;
    await page.waitForTimeout(1000);
    expect((await frameEntries(page)).length - before, "frames drawn in 1 s of idleness").toBe(0);
    const play = widget(page, QUARTER).locator(".ss-play");
    await play.click();
    await expect.poll(() => play.textContent()).toBe("Pause");
    await expect.poll(async () => (await readout(page, QUARTER)).t, { timeout: 10_000 }).toBe(1);
    await expect.poll(() => play.textContent()).toBe("Play");
    expectConsistent(await readout(page, QUARTER), true, "inverse");
    await page.waitForTimeout(300);
    before = (await frameEntries(page)).length;
    await page.waitForTimeout(1000);
    expect((await frameEntries(page)).length - before, "frames drawn after Play ended").toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it("plays in steps with reduced motion", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await shown(page, QUARTER);
    const play = widget(page, QUARTER).locator(".ss-play");
    expect(await play.textContent()).toBe("Play (in steps)");
    const seen = new Set<number>();
    await play.click();
    await expect
      .poll(
        async () => {
          seen.add((await readout(page, QUARTER)).t);
          return seen.has(1);
        },
        { timeout: 8000, interval: 100 },
      )
      .toBe(true);
    expect(
      [...seen].every((t) => [0.25, 0.5, 0.75, 1].includes(t)),
      `t seen: ${[...seen].join(", ")}`,
    ).toBe(true);
    expect(open.errors()).toEqual([]);
  });

  it("without WebGL says so in words, and still shows the quaternion circle, the plots and the values", async () => {
    open = await openContext({ flavour: "no-webgl" });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const w = widget(page, QUARTER);
    await w.scrollIntoViewIfNeeded();
    await expect.poll(() => w.innerText()).toMatch(/needs WebGL/u);
    expect(await w.locator(".ss-circle").isVisible()).toBe(true);
    expect(await w.locator(".ss-c-taken path").getAttribute("d")).toMatch(/^M/u);
    expect(await w.locator(".ssa-plots svg").count()).toBeGreaterThanOrEqual(3);
    const slider = w.locator('input[type="range"]');
    await slider.focus();
    await slider.press("ArrowRight");
    const r = await readout(page, QUARTER);
    expect(r.t).toBe(0.26);
    expectConsistent(r, true, "inverse");
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots at t = 0.5, short way and long way, in every theme, on a phone and presenting",
    async () => {
      const prepare = (id: string) => (page: Page) => shown(page, id);
      await shootWidgets(
        SHOTS,
        [
          { name: "short-way-light", id: SHORT, query: "theme=light" },
          { name: "long-way-light", id: LONG, query: "theme=light" },
          { name: "short-way-dark", id: SHORT, query: "theme=dark" },
          { name: "long-way-projector", id: LONG, query: "theme=projector" },
          {
            name: "quarter-overlay-conjugate",
            id: QUARTER,
            query: `theme=light&${QUARTER}.view=overlay&${QUARTER}.rotate=conjugate&${QUARTER}.t=0.5`,
          },
          { name: "short-way-phone", id: SHORT, query: "theme=light", viewport: { width: 390, height: 844 } },
        ].map((s) => ({
          ...s,
          lesson: LESSON,
          viewport: s.viewport ?? { width: 1280, height: 900 },
          prepare: prepare(s.id),
        })),
      );
      await shootPresenting(SHOTS, "present", LESSON, "short-way.3", LONG, prepare(LONG));
    },
  );
});

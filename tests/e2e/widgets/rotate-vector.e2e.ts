/**
 * <rotate-vector> in Chromium, on lesson 4: the canvas draws; keys and drags turn p exactly
 * as src/math says, and p′ = q p q⁻¹ follows (read from the widget's text readout); the
 * stepper shows w of q p (non-zero once p leaves the plane perpendicular to the axis) and
 * w = 0 after the second product; the presentation clicker walks the steps; a non-unit q
 * shows q p q* scaled by |q|²; bad typed input is explained and loses nothing; the URL round
 * trips; its labels follow a lost context; without WebGL the stepper still works. Measures
 * the JS time per frame while dragging, and saves screenshots under /tmp/rotate-vector/.
 * What every 3D widget must do (idle frames, freeing its context…) is in kit/scene-widget-suite.ts.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { conj, inverse, mul, pure, rotate, rotateByConjugate } from "../../../src/math/quat";
import type { Vec3 } from "../../../src/math/vec3";
import { length, normalize, scale, vec3 } from "../../../src/math/vec3";
import { keyTurn, turnInView } from "../../../src/scene/arcball";
import { HALF_HEIGHT, START_VIEW, cameraOf, sceneScale } from "../../../src/widgets/rotate-vector/layout";
import { roundVec, stateOf } from "../../../src/widgets/rotate-vector/readout";
import { nextFrames, openContext, type Watched } from "../support/browser";
import { frameEntries as frameEntries_ } from "../support/frames";
import { numbers } from "../support/numbers";
import { gotoReady } from "../support/settle";
import { decodePng, distinctColours } from "../support/png";
import { requirePage, sectionState, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets, themeShots } from "../support/screenshots";

const LESSON = "lessons/04-rotating-vectors.html";
const UNIT = "rotate-x-about-z";
const NON_UNIT = "rotate-non-unit";
const C = Math.SQRT1_2;
const QUARTER_Z: Quat = { w: C, x: 0, y: 0, z: C };
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;
const DEG = Math.PI / 180;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

async function line(page: Page, id: string, name: string): Promise<string> {
  return (await page.locator(`[id="${id}"] .rv-text li[data-value="${name}"]`).textContent()) ?? "";
}

async function vecLine(page: Page, id: string, name: string): Promise<Vec3> {
  const [x = NaN, y = NaN, z = NaN] = numbers(await line(page, id, name));
  return vec3(x, y, z);
}

async function quatLine(page: Page, id: string, name: string): Promise<Quat> {
  const [w = NaN, x = NaN, y = NaN, z = NaN] = numbers(await line(page, id, name));
  return { w, x, y, z };
}

function expectVec(actual: Vec3, expected: Vec3, what: string): void {
  for (const k of ["x", "y", "z"] as const)
    expect(
      Math.abs(actual[k] - expected[k]),
      `${what}.${k}: ${actual[k]} vs ${expected[k]}`,
    ).toBeLessThanOrEqual(SHOWN);
}

function expectQuat(actual: Quat, expected: Quat, what: string): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(
      Math.abs(actual[k] - expected[k]),
      `${what}.${k}: ${actual[k]} vs ${expected[k]}`,
    ).toBeLessThanOrEqual(SHOWN);
}

/**
 * Every product shown agrees with src/math for the q and p shown. q and p are read at four
 * decimals, and the products of a q read so differ from the exact ones by about |q|·|p|·1e-4,
 * so the check recomputes from the shown q only where it must: p′ is compared with rotate().
 */
async function expectConsistent(page: Page, id: string, q: Quat): Promise<void> {
  const p = await vecLine(page, id, "p");
  expectQuat(await quatLine(page, id, "qp"), mul(q, pure(p)), "q p");
  expectQuat(await quatLine(page, id, "second"), mul(mul(q, pure(p)), inverse(q)), "(q p) q⁻¹");
  expectVec(await vecLine(page, id, "result"), rotate(q, p), "p′");
  expectVec(await vecLine(page, id, "conjugate"), rotateByConjugate(q, p), "q p q*");
  const [wMiddle = NaN] = numbers(await line(page, id, "w-middle"));
  expect(Math.abs(wMiddle - mul(q, pure(p)).w), "w of q p").toBeLessThanOrEqual(SHOWN);
  const [wResult = NaN] = numbers(await line(page, id, "w-result"));
  expect(wResult, "w of (q p) q⁻¹").toBe(0);
}

const frameEntries = (page: Page): Promise<number[]> => frameEntries_(page, "rotate-vector");

async function ready(page: Page, id: string): Promise<void> {
  const canvas = page.locator(`[id="${id}"] canvas`);
  await canvas.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => customElements.get("rotate-vector") !== undefined);
  await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
}

/** The screen position of a camera-plane point in the widget's stage. */
async function screenOf(
  page: Page,
  id: string,
  p: { x: number; y: number },
): Promise<{ x: number; y: number }> {
  const box = await page.locator(`[id="${id}"] canvas`).boundingBox();
  if (!box) throw new Error("no canvas box");
  const s = box.height / (2 * HALF_HEIGHT);
  return { x: box.x + box.width / 2 + p.x * s, y: box.y + box.height / 2 - p.y * s };
}

describe(`<rotate-vector> on ${LESSON}`, () => {
  it("turns p = (1, 0, 0) a quarter turn about z onto (0, 1, 0), and draws it", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    expectQuat(await quatLine(page, UNIT, "q"), QUARTER_Z, "q");
    expectVec(await vecLine(page, UNIT, "p"), vec3(1, 0, 0), "p");
    expectVec(await vecLine(page, UNIT, "result"), vec3(0, 1, 0), "p′");
    // The lesson's intermediate: q (0, p) = (0, c, c, 0), pure because p is perpendicular to z.
    expectQuat(await quatLine(page, UNIT, "qp"), { w: 0, x: C, y: C, z: 0 }, "q p");
    await expectConsistent(page, UNIT, QUARTER_Z);
    expect(await line(page, UNIT, "axis")).toMatch(/90° about \(0\.0000, 0\.0000, 1\.0000\)/u);
    // The starting readout is the build's typesetting, adopted without loading KaTeX.
    expect(await page.locator(`[id="${UNIT}"] .rv-tex .katex`).count()).toBeGreaterThan(0);
    const png = await page.locator(`[id="${UNIT}"] canvas`).screenshot();
    expect(distinctColours(decodePng(png)), "colours in the canvas").toBeGreaterThan(20);
    const labels = await page
      .locator(`[id="${UNIT}"] .rv-label:not([hidden])`)
      .evaluateAll((els) => els.map((e) => e.textContent));
    expect(labels).toEqual(expect.arrayContaining(["p", "p′ = q p q⁻¹ = q p q*", "axis of q"]));
    expect(labels, "no q p q* arrow of its own for a unit q").not.toContain("q p q* = 1 p′");
    expect(open.errors()).toEqual([]);
  });

  it("steps through q p and then (q p) q⁻¹, showing w of each, and w of q p is not 0 off the plane", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const widget = page.locator(`[id="${UNIT}"]`);
    const pressed = (): Promise<string[]> =>
      widget.locator(".rv-steps button[aria-pressed=true]").evaluateAll((bs) => bs.map((b) => b.textContent));
    expect(await pressed()).toEqual(["p as (0, p)"]);

    // p perpendicular to the axis: the first product stays pure, and the note says why.
    await widget.getByRole("button", { name: "Step 1: q p" }).click();
    expect(await pressed()).toEqual(["Step 1: q p"]);
    expect(await line(page, UNIT, "w-middle")).toMatch(/^w of q p = 0\.0000: p is perpendicular/u);
    expect(await widget.locator(".rv-note").textContent()).toMatch(/w = 0: p is perpendicular/u);

    // Off that plane: w of q p = −(0, 0, c)·(1, 0, 1) = −c, out in the fourth dimension.
    await widget.locator(".rv-preset").click();
    expectVec(await vecLine(page, UNIT, "p"), vec3(1, 0, 1), "p");
    const qp = mul(QUARTER_Z, pure(vec3(1, 0, 1)));
    expect(Math.abs(qp.w + C)).toBeLessThan(1e-15);
    const [wMiddle = NaN] = numbers(await line(page, UNIT, "w-middle"));
    expect(Math.abs(wMiddle - qp.w)).toBeLessThanOrEqual(SHOWN);
    expect(await widget.locator(".rv-note").textContent()).toMatch(/w = −0\.7071, not 0.*fourth dimension/u);
    await expect
      .poll(() => widget.locator(".rv-tex .katex-mathml").textContent())
      .toMatch(/−0\.7071[\s\S]*w[\s\S]*≠[\s\S]*0/u);
    expect(await widget.locator(".rv-label-mid").isVisible(), "the vector part of q p is drawn").toBe(true);

    await widget.getByRole("button", { name: "Step 2: (q p) q⁻¹" }).click();
    expect(await pressed()).toEqual(["Step 2: (q p) q⁻¹"]);
    const [wResult = NaN] = numbers(await line(page, UNIT, "w-result"));
    expect(wResult).toBe(0);
    expectVec(await vecLine(page, UNIT, "result"), rotate(QUARTER_Z, vec3(1, 0, 1)), "p′");
    expectVec(await vecLine(page, UNIT, "result"), vec3(0, 1, 1), "p′");
    expect(await widget.locator(".rv-note").textContent()).toMatch(/w = 0.*back into 3D/u);
    await expect.poll(() => widget.locator(".rv-tex .katex-mathml").textContent()).toMatch(/q\s*−1/u);
    expect(await widget.locator(".rv-label-mid").isVisible(), "the halfway arrow belongs to step 1").toBe(
      false,
    );
    await expectConsistent(page, UNIT, QUARTER_Z);
    expect(open.errors()).toEqual([]);
  });

  it("takes the presentation's forward steps, p → q p → q p q⁻¹, before the next slide", async () => {
    open = await openContext({ viewport: { width: 1280, height: 720 } });
    const { page } = open;
    // The widget is the section's third slide (after the formula and its worked example).
    await gotoReady(page, `${withQuery(requirePage(LESSON), "present")}#pure.3`);
    await ready(page, UNIT);
    // A click in the corner of the screen, off the widget: the stage fills the window, so the body has no box of its own to click.
    await page.mouse.click(5, 5);
    const pressedStep = (): Promise<string | undefined> =>
      page
        .locator(`[id="${UNIT}"] .rv-steps button[aria-pressed=true]`)
        .getAttribute("data-step")
        .then((s) => s ?? undefined);
    expect(await pressedStep()).toBe("0");
    await page.keyboard.press("ArrowRight");
    expect(await pressedStep()).toBe("1");
    expect((await sectionState(page)).currentSlides).toEqual(["pure.3"]);
    await page.keyboard.press("ArrowRight");
    expect(await pressedStep()).toBe("2");
    expect((await sectionState(page)).currentSlides).toEqual(["pure.3"]);
    await page.keyboard.press("ArrowLeft");
    expect(await pressedStep()).toBe("1");
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await expect.poll(async () => (await sectionState(page)).current).toEqual(["why-it-works"]);
    expect(open.errors()).toEqual([]);
  });

  it("turns p by 5° per arrow key about the screen's axes, and p′ follows as src/math says", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const stage = page.locator(`[id="${UNIT}"] .rv-stage`);
    await stage.focus();
    let expected = vec3(1, 0, 0);
    for (const key of ["ArrowRight", "ArrowUp", "ArrowUp"] as const) {
      await stage.press(key);
      expected = roundVec(turnInView(START_VIEW, keyTurn(key, 5 * DEG), expected));
      expectVec(await vecLine(page, UNIT, "p"), expected, `p after ${key}`);
    }
    expect(Math.abs(length(expected) - 1), "keys turn p, they do not stretch it").toBeLessThan(1e-3);
    await expectConsistent(page, UNIT, QUARTER_Z);
    // Shift+arrows turn the view, not p.
    await stage.press("Shift+ArrowLeft");
    expectVec(await vecLine(page, UNIT, "p"), expected, "p after Shift+ArrowLeft");
    expect(open.errors()).toEqual([]);
  });

  it("drags the tip of p to where the pointer is on its sphere, p′ follows, and frames are drawn", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const k = sceneScale(stateOf(QUARTER_Z, vec3(1, 0, 0)));
    const from = await screenOf(page, UNIT, cameraOf(START_VIEW, k, vec3(1, 0, 0)));
    // To the sphere's point straight in front of the viewer: p becomes the view direction.
    const to = await screenOf(page, UNIT, { x: 0, y: 0 });
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:rotate-vector");
    });
    const steps = 40;
    for (let i = 1; i <= steps; i++) {
      await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    }
    await nextFrames(page, 2);
    await page.mouse.up();
    const durations = await frameEntries(page);
    expect(durations.length, "frames drawn during the drag").toBeGreaterThan(5);
    const mean = durations.reduce((a, b) => a + b, 0) / durations.length;
    const sorted = [...durations].sort((a, b) => a - b);
    const p95 = sorted[Math.floor(sorted.length * 0.95)] ?? NaN;
    const max = Math.max(...durations);
    console.log(
      `rotate-vector frame JS time while dragging: ${durations.length} frames, mean ${mean.toFixed(2)} ms, p95 ${p95.toFixed(2)} ms, max ${max.toFixed(2)} ms`,
    );
    // The figure is reported, not asserted: speed is judged by `npm run bench:frames`.

    const p = await vecLine(page, UNIT, "p");
    const front = normalize(rotate(conj(START_VIEW), vec3(0, 0, 1)));
    for (const c of ["x", "y", "z"] as const) expect(Math.abs(p[c] - front[c]), c).toBeLessThan(0.02);
    await expectConsistent(page, UNIT, QUARTER_Z);
    expect(open.errors()).toEqual([]);
  });

  it("drags p by touch as well", async () => {
    open = await openContext({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const k = sceneScale(stateOf(QUARTER_Z, vec3(1, 0, 0)));
    const from = await screenOf(page, UNIT, cameraOf(START_VIEW, k, vec3(1, 0, 0)));
    const to = await screenOf(page, UNIT, { x: 0, y: 0 });
    const scrolled = await page.evaluate(() => window.scrollY);
    const cdp = await page.context().newCDPSession(page);
    const touch = (
      type: "touchStart" | "touchMove" | "touchEnd",
      at: { x: number; y: number }[],
    ): Promise<unknown> =>
      cdp.send("Input.dispatchTouchEvent", { type, touchPoints: at.map((p) => ({ x: p.x, y: p.y })) });
    // On a touch screen the view rests until tapped (src/scene/stage.ts): a swipe over a
    // resting view scrolls the page. The tap first, as a reader does, then the drag.
    await touch("touchStart", [from]);
    await touch("touchEnd", []);
    expect(await page.locator(`[id="${UNIT}"] [data-touch]`).getAttribute("data-touch")).toBe("active");
    await touch("touchStart", [from]);
    for (let i = 1; i <= 20; i++) {
      await touch("touchMove", [
        { x: from.x + ((to.x - from.x) * i) / 20, y: from.y + ((to.y - from.y) * i) / 20 },
      ]);
    }
    await touch("touchEnd", []);
    const p = await vecLine(page, UNIT, "p");
    const front = normalize(rotate(conj(START_VIEW), vec3(0, 0, 1)));
    for (const c of ["x", "y", "z"] as const) expect(Math.abs(p[c] - front[c]), c).toBeLessThan(0.03);
    await expectConsistent(page, UNIT, QUARTER_Z);
    expect(await page.evaluate(() => window.scrollY), "the drag does not scroll the page").toBe(scrolled);
    expect(open.errors()).toEqual([]);
  });

  it("for the non-unit q = (√2, 0, 0, √2) draws q p q⁻¹ of length 1 and q p q* scaled by |q|² = 4", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, NON_UNIT);
    const q: Quat = { w: Math.SQRT2, x: 0, y: 0, z: Math.SQRT2 };
    expect(numbers(await line(page, NON_UNIT, "norm"))).toEqual([4]);
    expectVec(await vecLine(page, NON_UNIT, "result"), vec3(0, 1, 0), "q p q⁻¹");
    expectVec(await vecLine(page, NON_UNIT, "conjugate"), vec3(0, 4, 0), "q p q*");
    expectVec(await vecLine(page, NON_UNIT, "conjugate"), scale(rotate(q, vec3(1, 0, 0)), 4), "q p q*");
    await expectConsistent(page, NON_UNIT, q);
    const widget = page.locator(`[id="${NON_UNIT}"]`);
    expect(await widget.locator(".rv-compare").textContent()).toMatch(
      /^\|q\|² = 4: q p q⁻¹ = \(0, 1, 0\) keeps the length of p \(1\), while the slides' q p q\* = \(0, 4, 0\) is that vector scaled by \|q\|² = 4 \(length 4\)\.$/u,
    );
    // Two arrows, two labels, and the longer one is 4 times as far from the centre.
    const box = await widget.locator("canvas").boundingBox();
    if (!box) throw new Error("no canvas box");
    const centre = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    const label = async (name: string): Promise<{ text: string; d: number }> => {
      const l = widget.locator(`.rv-label-${name}`);
      expect(await l.isVisible(), `label ${name}`).toBe(true);
      const b = await l.boundingBox();
      if (!b) throw new Error(`no box for ${name}`);
      return {
        text: (await l.textContent()) ?? "",
        d: Math.hypot(b.x + b.width / 2 - centre.x, b.y + b.height / 2 - centre.y),
      };
    };
    const short = await label("result");
    const long = await label("conj");
    expect(short.text).toBe("p′ = q p q⁻¹");
    expect(long.text).toBe("q p q* = 4 p′");
    expect(long.d / short.d, "the q p q* label is much farther out").toBeGreaterThan(2);
    await widget.getByRole("button", { name: "Step 2: (q p) q⁻¹" }).click();
    await expect
      .poll(() => widget.locator(".rv-tex .katex-mathml").textContent())
      .toMatch(/\(q\s*p\)\s*q\s*[*∗]=\(0,\s*0,\s*4,\s*0\)/u);

    // Normalizing q makes the two agree, and says so.
    const field = widget.locator(".rv-field-q input");
    await field.fill("(√2/2, 0, 0, √2/2)");
    await field.press("Enter");
    expect(numbers(await line(page, NON_UNIT, "norm"))).toEqual([1]);
    expect(await widget.locator(".rv-compare").textContent()).toMatch(/unit quaternion.*the same p′/u);
    expect(await widget.locator(".rv-label-conj").isVisible()).toBe(false);
    expect(open.errors()).toEqual([]);
  });

  it("keeps q and p, and says why, when what is typed is not usable", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const widget = page.locator(`[id="${UNIT}"]`);
    const qField = widget.locator(".rv-field-q input");
    const pField = widget.locator(".rv-field-p input");
    const before = await page.evaluate(() => location.search);
    const cases: { field: typeof qField; text: string; error: string; message: RegExp }[] = [
      {
        field: qField,
        text: "1, 2, 3",
        error: ".rv-field-q .rv-error",
        message: /needs 4 components.*q is still \(√2\/2, 0, 0, √2\/2\)/u,
      },
      { field: qField, text: "0", error: ".rv-field-q .rv-error", message: /q = 0 has no inverse/u },
      {
        field: qField,
        text: "<img src=x onerror=alert(1)>",
        error: ".rv-field-q .rv-error",
        message: /^Not a usable quaternion: /u,
      },
      {
        field: pField,
        text: "1, two, 3",
        error: ".rv-field-p .rv-error",
        message: /^Not a vector: .*p is still 1, 0, 0\.$/u,
      },
      { field: pField, text: "1e7, 0, 0", error: ".rv-field-p .rv-error", message: /within ±1,000,000/u },
    ];
    for (const c of cases) {
      await c.field.fill(c.text);
      await c.field.press("Enter");
      await expect.poll(() => widget.locator(c.error).textContent()).toMatch(c.message);
      expect(await c.field.getAttribute("aria-invalid")).toBe("true");
      expectQuat(await quatLine(page, UNIT, "q"), QUARTER_Z, `q after "${c.text}"`);
      expectVec(await vecLine(page, UNIT, "p"), vec3(1, 0, 0), `p after "${c.text}"`);
    }
    expect(await widget.locator("img").count(), "typed text never becomes markup").toBe(0);
    await page.waitForTimeout(400);
    expect(await page.evaluate(() => location.search)).toBe(before);
    // A good value clears the message.
    await pField.fill("0, 0, 2");
    await pField.press("Enter");
    expect(await widget.locator(".rv-field-p .rv-error").textContent()).toBe("");
    expectVec(await vecLine(page, UNIT, "result"), vec3(0, 0, 2), "p along the axis stays put");
    expect(open.errors()).toEqual([]);
  });

  it("round trips q and p through the URL, and replaces a q = 0 there with the lesson's q", async () => {
    open = await openContext();
    const { page } = open;
    const q: Quat = { w: 0.5, x: 0.5, y: 0.5, z: 0.5 };
    await gotoReady(page, withQuery(requirePage(LESSON), `${UNIT}.q=(1/2,1/2,1/2,1/2)&${UNIT}.p=1,0,0`));
    await ready(page, UNIT);
    // 120° about (1, 1, 1) cycles the axes: x → y.
    expectVec(await vecLine(page, UNIT, "result"), vec3(0, 1, 0), "p′");
    await expectConsistent(page, UNIT, q);
    const stage = page.locator(`[id="${UNIT}"] .rv-stage`);
    await stage.focus();
    await stage.press("ArrowDown");
    const turned = roundVec(turnInView(START_VIEW, keyTurn("ArrowDown", 5 * DEG), vec3(1, 0, 0)));
    const text = [turned.x, turned.y, turned.z].map(String).join(",");
    await expect
      .poll(() => page.evaluate(() => decodeURIComponent(location.search)))
      .toContain(`${UNIT}.p=${text}`);
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    expectVec(await vecLine(page, UNIT, "p"), turned, "p after reload");
    expectQuat(await quatLine(page, UNIT, "q"), q, "q after reload");
    await expectConsistent(page, UNIT, q);

    await gotoReady(page, withQuery(requirePage(LESSON), `${NON_UNIT}.q=0`));
    await expect
      .poll(() => page.locator("#notices").textContent())
      .toMatch(/q = 0 cannot be used .*no inverse.*using \(√2, 0, 0, √2\)/u);
    expect(numbers(await line(page, NON_UNIT, "norm"))).toEqual([4]);
    expect(open.errors()).toEqual([]);
  });

  it("hides its labels when the WebGL context is lost, and draws them again when it is restored", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, UNIT);
    const widget = page.locator(`[id="${UNIT}"]`);
    const lost = await widget.locator("canvas").evaluate((c: HTMLCanvasElement) => {
      const ext = c.getContext("webgl2")?.getExtension("WEBGL_lose_context");
      ext?.loseContext();
      (window as unknown as { loseExt?: unknown }).loseExt = ext;
      return ext !== undefined && ext !== null;
    });
    expect(lost, "WEBGL_lose_context available").toBe(true);
    await expect.poll(() => widget.locator(".scene-notice").innerText()).toMatch(/lost its WebGL context/u);
    expect(await widget.locator(".rv-labels").isHidden()).toBe(true);
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:rotate-vector");
      (window as unknown as { loseExt: { restoreContext(): void } }).loseExt.restoreContext();
    });
    await expect.poll(() => widget.locator(".scene-notice").isHidden()).toBe(true);
    await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);
    expect(await widget.locator(".rv-labels").isHidden()).toBe(false);
    expect(open.errors()).toEqual([]);
  });

  it("says in words that WebGL is missing, and its readouts and stepper still work, without WebGL", async () => {
    open = await openContext({ flavour: "no-webgl" });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const widget = page.locator(`[id="${NON_UNIT}"]`);
    await widget.scrollIntoViewIfNeeded();
    await expect.poll(() => widget.innerText()).toMatch(/needs WebGL/u);
    expect(await widget.locator(".rv-labels").isHidden()).toBe(true);
    const field = widget.locator(".rv-field-p input");
    await field.fill("0, 1, 0");
    await field.press("Enter");
    const q: Quat = { w: Math.SQRT2, x: 0, y: 0, z: Math.SQRT2 };
    expectVec(await vecLine(page, NON_UNIT, "result"), vec3(-1, 0, 0), "p′");
    await expectConsistent(page, NON_UNIT, q);
    await widget.getByRole("button", { name: "Step 1: q p" }).click();
    expect(await widget.locator(".rv-note").textContent()).toMatch(/w = 0/u);
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots in light, dark, projector, phone and presentation",
    async () => {
      const step = (id: string, name: string) => async (page: Page) => {
        await ready(page, id);
        await page.locator(`[id="${id}"]`).getByRole("button", { name }).click();
      };
      const lesson = requirePage(LESSON);
      await shootWidgets("/tmp/rotate-vector", [
        ...themeShots(lesson, UNIT).map((s) => ({ ...s, prepare: (page: Page) => ready(page, UNIT) })),
        ...[
          { name: "non-unit-light", query: "theme=light" },
          { name: "non-unit-dark", query: "theme=dark" },
          { name: "non-unit-phone", query: "theme=dark", viewport: { width: 390, height: 844 } },
        ].map((s) => ({ ...s, lesson, id: NON_UNIT, prepare: step(NON_UNIT, "Step 2: (q p) q⁻¹") })),
        {
          name: "tilted-step1",
          lesson,
          id: UNIT,
          query: `theme=light&${UNIT}.p=1,0,1`,
          prepare: step(UNIT, "Step 1: q p"),
        },
      ]);
      await shootPresenting("/tmp/rotate-vector", "present-pure", lesson, "pure", UNIT, (page) =>
        ready(page, UNIT),
      );
      await shootPresenting(
        "/tmp/rotate-vector",
        "present-conjugate-vs-inverse",
        lesson,
        "conjugate-vs-inverse",
        NON_UNIT,
        (page) => ready(page, NON_UNIT),
      );
    },
  );
});

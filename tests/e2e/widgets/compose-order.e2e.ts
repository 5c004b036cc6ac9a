/**
 * <compose-order> in Chromium, on lessons 3 and 4: both canvases draw; the scrubber and the
 * world/body toggle move each plane exactly as src/math says (read from the widget's text
 * readout); Exercise 1's products are (½, ½, ½, ½) and (½, −½, ½, ½); bad input keeps the
 * state and says why; the URL round trips; Play and the clicker's steps end in silence
 * (no frame drawn once stopped). Also measures the JS time per frame of the two views
 * together while dragging, and saves screenshots under /tmp/compose-order/. What every 3D
 * widget must do (idle frames, lost context, freeing it, no WebGL) is in kit/scene-widget-suite.ts.
 */
import type { Locator, Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { fromAxisAngle, mul, quat } from "../../../src/math/quat";
import { vec3 } from "../../../src/math/vec3";
import { decodePng } from "../support/png";
import { nextFrames, openContext, type Watched } from "../support/browser";

import { gotoReady } from "../support/settle";
import { requirePage, sectionState, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets, themeShots } from "../support/screenshots";

const LESSON_4 = "lessons/04-rotating-vectors.html";
const LESSON_3 = "lessons/03-rotation-quaternions.html";
const ID = "compose-exercise-1";
const ID_3 = "compose-exercise-1-revisited";
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;
/** The budget for the JS of one drawn frame, both views together. */
const DEG = Math.PI / 180;
const Z = vec3(0, 0, 1);
const Y = vec3(0, 1, 0);
const H = Math.SQRT1_2;
const Q1 = quat(H, 0, 0, H);
const Q2 = quat(H, 0, H, 0);

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

function widget(page: Page, id = ID): Locator {
  return page.locator(`[id="${id}"]`);
}

/** The numbers after the first "=" of a readout line (the label's q₁, q₂ are not digits). */
function numbersAfterEquals(text: string): number[] {
  const rest = text.slice(text.indexOf("=") + 1);
  return [...rest.replaceAll("\u2212", "-").matchAll(/-?\d+(?:\.\d+)?/gu)].map((m) => Number(m[0]));
}

async function line(page: Page, name: string, id = ID): Promise<string> {
  return (await widget(page, id).locator(`.co-text li[data-value="${name}"]`).textContent()) ?? "";
}

async function quatLine(page: Page, name: string, id = ID): Promise<Quat> {
  const [w = NaN, x = NaN, y = NaN, z = NaN] = numbersAfterEquals(await line(page, name, id));
  return { w, x, y, z };
}

function expectQ(actual: Quat, expected: Quat, what: string): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(
      Math.abs(actual[k] - expected[k]),
      `${what}: ${k} of (${Object.values(actual).join(", ")})`,
    ).toBeLessThanOrEqual(SHOWN);
}

/** A quarter turn's first fraction t, from src/math: the definition the widget must agree with. */
function quarter(axis: typeof Z, t: number): Quat {
  return fromAxisAngle(axis, t * 90 * DEG);
}

/**
 * What src/math says each plane shows at s for Exercise 1's pair. About the world axes,
 * q2 q1 is q1 (about z) and then q2 (about y); about the body axes, q2 first and then q1
 * about the plane's own axes: q2 · q1^t.
 */
function expected(frame: "world" | "body", s: number): { left: Quat; right: Quat } {
  const a = Math.min(s, 1);
  const b = Math.max(s - 1, 0);
  if (frame === "world") {
    return {
      left: s <= 1 ? quarter(Z, a) : mul(quarter(Y, b), Q1),
      right: s <= 1 ? quarter(Y, a) : mul(quarter(Z, b), Q2),
    };
  }
  return {
    left: s <= 1 ? quarter(Y, a) : mul(Q2, quarter(Z, b)),
    right: s <= 1 ? quarter(Z, a) : mul(Q1, quarter(Y, b)),
  };
}

/** Moves the scrubber to s as a drag of its thumb would: its value, then an input event. */
async function scrubTo(page: Page, s: number, id = ID): Promise<void> {
  await widget(page, id)
    .locator("input[type=range]")
    .evaluate((el: HTMLInputElement, v) => {
      el.value = String(v);
      el.dispatchEvent(new Event("input", { bubbles: true }));
    }, s);
}

async function frameEntries(page: Page): Promise<{ start: number; end: number }[]> {
  return page.evaluate(() =>
    (window.rotationsFrames?.entries("frame:compose-order") ?? []).map((e) => ({
      start: e.startTime,
      end: e.startTime + e.duration,
    })),
  );
}

/**
 * The JS time of each drawn frame, both views together: the two views draw in the same
 * animation frame, one right after the other, so entries less than 4 ms apart are one frame.
 */
function perFrame(entries: { start: number; end: number }[]): { ms: number[]; views: number[] } {
  const ms: number[] = [];
  const views: number[] = [];
  let lastEnd = -Infinity;
  for (const e of [...entries].sort((a, b) => a.start - b.start)) {
    if (e.start - lastEnd < 4 && ms.length > 0) {
      ms[ms.length - 1]! += e.end - e.start;
      views[views.length - 1]! += 1;
    } else {
      ms.push(e.end - e.start);
      views.push(1);
    }
    lastEnd = e.end;
  }
  return { ms, views };
}

async function canvasShot(page: Page, side: "left" | "right", id = ID): Promise<Buffer> {
  return widget(page, id).locator(`.co-view-${side} canvas`).screenshot({ animations: "disabled" });
}

function differs(a: Buffer, b: Buffer): boolean {
  const x = decodePng(a).rgba;
  const y = decodePng(b).rgba;
  if (x.length !== y.length) return true;
  let changed = 0;
  for (let i = 0; i < x.length; i += 4)
    if (x[i] !== y[i] || x[i + 1] !== y[i + 1] || x[i + 2] !== y[i + 2]) changed++;
  // More than a few anti-aliased pixels: the picture moved.
  return changed > 200;
}

function distinct(png: Buffer): number {
  const { rgba } = decodePng(png);
  const seen = new Set<number>();
  for (let i = 0; i < rgba.length && seen.size < 3; i += 4)
    seen.add(((rgba[i]! << 16) | (rgba[i + 1]! << 8) | rgba[i + 2]!) >>> 0);
  return seen.size;
}

async function loaded(page: Page, id = ID): Promise<void> {
  const w = widget(page, id);
  await w.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => customElements.get("compose-order") !== undefined);
  await expect.poll(() => w.locator(".co-text li").count()).toBeGreaterThan(0);
}

async function drawn(page: Page): Promise<void> {
  await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThanOrEqual(2);
}

describe(`<compose-order> on ${LESSON_4} and ${LESSON_3}`, () => {
  it("starts at s = 0 in lesson 4, draws both views, and reads q2 q1 = (½, ½, ½, ½) and q1 q2 = (½, −½, ½, ½)", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    await drawn(page);
    expectQ(await quatLine(page, "left"), mul(Q2, Q1), "q2 q1");
    expectQ(await quatLine(page, "left"), quat(0.5, 0.5, 0.5, 0.5), "q2 q1");
    expectQ(await quatLine(page, "right"), quat(0.5, -0.5, 0.5, 0.5), "q1 q2");
    expect(await line(page, "left")).toContain("120° about (0.5774, 0.5774, 0.5774) = (1, 1, 1)/√3");
    expect(await line(page, "right")).toContain(
      "120° about (\u22120.5774, 0.5774, 0.5774) = (\u22121, 1, 1)/√3",
    );
    expectQ(await quatLine(page, "left-now"), quat(1, 0, 0, 0), "left at s = 0");
    for (const side of ["left", "right"] as const) {
      await expect
        .poll(async () => distinct(await canvasShot(page, side)), { message: `${side} canvas draws` })
        .toBeGreaterThan(1);
    }
    // The typeset readout is the build's own, adopted: KaTeX's script is not needed yet
    // (renderTex tags every box it draws into with data-tex-ticket).
    await expect.poll(() => widget(page).locator(".co-tex .katex").count()).toBeGreaterThan(0);
    expect(await widget(page).locator(".co-tex").getAttribute("data-tex-ticket")).toBeNull();
    expect(open.errors()).toEqual([]);
  });

  it("moves each plane as src/math says while the scrubber runs and the reading toggles", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    for (const frame of ["world", "body"] as const) {
      if (frame === "body") await widget(page).getByLabel("turns about the plane's own axes").check();
      expect(await line(page, "frame")).toContain(frame === "world" ? "world axes" : "plane's own axes");
      for (const s of [0.25, 0.5, 1, 1.5, 1.8, 2]) {
        await scrubTo(page, s);
        const want = expected(frame, s);
        expectQ(await quatLine(page, "left-now"), want.left, `${frame} left at s = ${s}`);
        expectQ(await quatLine(page, "right-now"), want.right, `${frame} right at s = ${s}`);
        expect(numbersAfterEquals(await line(page, "s"))[0]).toBe(s);
      }
    }
    // At s = 1 the two readings differ (q1 or q2 done first) and at s = 2 they agree.
    await scrubTo(page, 1);
    expectQ(await quatLine(page, "left-now"), Q2, "body left at s = 1: q2 about the world y axis");
    await widget(page).getByLabel("turns about the world axes").check();
    expectQ(await quatLine(page, "left-now"), Q1, "world left at s = 1: q1 about the world z axis");
    // The keyboard moves the scrubber too, a hundredth of s per arrow.
    const slider = widget(page).locator("input[type=range]");
    await slider.focus();
    await slider.press("ArrowRight");
    expectQ(await quatLine(page, "left-now"), expected("world", 1.01).left, "world left at s = 1.01");
    // A screen reader hears what changed in the summary, once the change settles: the reading
    // and the stage come first (the planes' sentences may follow, if their words changed).
    // The reading's own change may have been said just before, and messages are 2 s apart.
    await expect
      .poll(() => widget(page).locator(".widget-live").textContent(), { timeout: 5000 })
      .toMatch(
        /^Read as turns about the world axes: the first turn is done and the second has just begun\./u,
      );
    // The typeset readout follows too: its partial product is now q2 to the power 0.01.
    await expect.poll(() => widget(page).locator(".co-tex").textContent()).toContain("0.01");
    expect(open.errors()).toEqual([]);
  });

  it("lets the clicker step 0 → 1 → 2 and then move to the next slide", async () => {
    open = await openContext({ viewport: { width: 1280, height: 720 } });
    const { page } = open;
    // The two orders are the section's third slide (after the derivation and the worked example).
    await gotoReady(page, withQuery(requirePage(LESSON_4), "present") + "#composition.3");
    await loaded(page);
    expect((await sectionState(page)).currentSlides).toEqual(["composition.3"]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => line(page, "s"), { timeout: 5000 }).toMatch(/^s = 1\.00/u);
    expectQ(await quatLine(page, "left-now"), Q1, "after one step");
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => line(page, "s"), { timeout: 5000 }).toMatch(/^s = 2\.00/u);
    expectQ(await quatLine(page, "left-now"), mul(Q2, Q1), "after two steps");
    expect((await sectionState(page)).currentSlides, "the steps stay on the slide").toEqual([
      "composition.3",
    ]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(async () => (await sectionState(page)).currentSlides).toEqual(["composition.4"]);
    // Back on the slide, ← steps back through the stages before the slide changes.
    await page.keyboard.press("ArrowLeft");
    await expect.poll(async () => (await sectionState(page)).currentSlides).toEqual(["composition.3"]);
    await page.keyboard.press("ArrowLeft");
    await expect.poll(() => line(page, "s")).toMatch(/^s = 1\.00/u);
    expect(open.errors()).toEqual([]);
  });

  it("plays s from 0 to 2, resting at 1, and draws nothing once it has stopped", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    await drawn(page);
    const play = widget(page).getByRole("button", { name: /^Play/u });
    await play.click();
    await expect.poll(() => widget(page).locator(".co-play").textContent()).toBe("Pause");
    await expect.poll(() => line(page, "s"), { timeout: 8000 }).toMatch(/^s = 2\.00/u);
    // The readout rounds to hundredths, so 2.00 shows a frame or two before the motion ends.
    await expect.poll(() => widget(page).locator(".co-play").textContent()).toBe("Play");
    expectQ(await quatLine(page, "left-now"), mul(Q2, Q1), "left after Play");
    expectQ(await quatLine(page, "right-now"), mul(Q1, Q2), "right after Play");
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${ID}.s=2`);
    await page.waitForTimeout(300);
    const before = (await frameEntries(page)).length;
    await page.waitForTimeout(1000);
    expect((await frameEntries(page)).length - before, "frames drawn in 1 s after Play ended").toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it("with reduced motion, Play jumps in half turns instead of moving", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    const play = widget(page).locator(".co-play");
    expect(await play.textContent()).toBe("Play (in steps)");
    const seen = new Set<string>();
    await play.click();
    for (const deadline = Date.now() + 8000; Date.now() < deadline;) {
      const s = (await line(page, "s")).slice(0, 8);
      seen.add(s);
      if (s === "s = 2.00") break;
      await page.waitForTimeout(50);
    }
    expect([...seen].sort()).toEqual(["s = 0.00", "s = 0.50", "s = 1.00", "s = 1.50", "s = 2.00"]);
    expect(open.errors()).toEqual([]);
  });

  it("keeps its state and says why when a typed quaternion is not a rotation; a non-unit one is normalized and said", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    const field = widget(page).getByRole("textbox", { name: /^q₁/u });
    const message = widget(page).locator(`[id="${ID}-q1-message"]`);
    for (const [text, reason] of [
      ["1, 2, x", /q₁ is not a quaternion: .*q₁ is still \(√2\/2, 0, 0, √2\/2\)/u],
      ["0, 0, 0, 0", /q₁ = 0 is no rotation/u],
    ] as const) {
      await field.fill(text);
      await field.press("Enter");
      await expect.poll(() => message.textContent()).toMatch(reason);
      expect(await field.getAttribute("aria-invalid")).toBe("true");
      expectQ(await quatLine(page, "q1"), Q1, `q1 after "${text}"`);
      expectQ(await quatLine(page, "left"), mul(Q2, Q1), `q2 q1 after "${text}"`);
    }
    await field.fill("1, 0, 0, 1");
    await field.press("Enter");
    await expect.poll(() => message.textContent()).toMatch(/\|q₁\| = 1\.4142, not 1: using q₁\/\|q₁\|/u);
    expect(await field.getAttribute("aria-invalid")).toBeNull();
    expectQ(await quatLine(page, "q1"), Q1, "q1 typed as (1, 0, 0, 1)");
    expect(open.errors()).toEqual([]);
  });

  it("swaps q1 and q2: the left view then shows what the right one did", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    await widget(page).getByRole("button", { name: "Swap q₁ and q₂" }).click();
    expectQ(await quatLine(page, "q1"), Q2, "q1 after the swap");
    expectQ(await quatLine(page, "left"), quat(0.5, -0.5, 0.5, 0.5), "q2 q1 after the swap");
    expect(open.errors()).toEqual([]);
  });

  it("round trips q1, q2, the reading and s through the URL", async () => {
    open = await openContext();
    const { page } = open;
    const q1 = "1/2,1/2,1/2,1/2";
    await gotoReady(
      page,
      withQuery(requirePage(LESSON_4), `${ID}.q1=${encodeURIComponent(q1)}&${ID}.frame=body&${ID}.s=1.5`),
    );
    await loaded(page);
    const Q = quat(0.5, 0.5, 0.5, 0.5);
    expectQ(await quatLine(page, "q1"), Q, "q1 from the URL");
    expect(await line(page, "frame")).toContain("plane's own axes");
    // Body reading at s = 1.5 on the left: q2, then half of q1 about the plane's axes.
    const { axis, angle } = { axis: vec3(1, 1, 1), angle: 120 * DEG };
    expectQ(await quatLine(page, "left-now"), mul(Q2, fromAxisAngle(axis, angle / 2)), "left at s = 1.5");
    await scrubTo(page, 0.75);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${ID}.s=0.75`);
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    await loaded(page);
    expect(await line(page, "s")).toMatch(/^s = 0\.75/u);
    expectQ(await quatLine(page, "q1"), Q, "q1 after the reload");
    expectQ(
      await quatLine(page, "left-now"),
      quarter(Y, 0.75),
      "left after the reload: q2 three quarters done",
    );
    await widget(page).getByRole("button", { name: "Reset" }).click();
    expect(await line(page, "s")).toMatch(/^s = 0\.00/u);
    expect(await page.evaluate(() => location.search)).not.toContain(`${ID}.`);
    expect(open.errors()).toEqual([]);
  });

  it("turns both cameras together when either view is dragged or the arrow keys pressed", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_4));
    await loaded(page);
    await scrubTo(page, 1.5);
    await drawn(page);
    await nextFrames(page, 3);
    const before = { left: await canvasShot(page, "left"), right: await canvasShot(page, "right") };
    const box = await widget(page).locator(".co-view-left canvas").boundingBox();
    if (!box) throw new Error("no canvas box");
    const from = { x: box.x + box.width * 0.5, y: box.y + box.height * 0.5 };
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:compose-order");
    });
    const steps = 40;
    for (let i = 1; i <= steps; i++)
      await page.mouse.move(from.x + (box.width * 0.3 * i) / steps, from.y + (box.height * 0.15 * i) / steps);
    await nextFrames(page, 2);
    await page.mouse.up();
    const { ms, views } = perFrame(await frameEntries(page));
    expect(ms.length, "frames drawn during the drag").toBeGreaterThan(5);
    expect(
      views.every((n) => n === 2),
      "every frame draws both views",
    ).toBe(true);
    const mean = ms.reduce((a, b) => a + b, 0) / ms.length;
    const sorted = [...ms].sort((a, b) => a - b);
    const p95 = sorted[Math.floor(sorted.length * 0.95)] ?? NaN;
    console.log(
      `compose-order frame JS time while dragging (both views): ${ms.length} frames, mean ${mean.toFixed(2)} ms, median ${(sorted[Math.floor(sorted.length / 2)] ?? NaN).toFixed(2)} ms, p95 ${p95.toFixed(2)} ms, max ${Math.max(...ms).toFixed(2)} ms`,
    );
    // The figures are reported, not asserted: speed is judged by `npm run bench:frames`.
    await nextFrames(page, 2);
    const dragged = { left: await canvasShot(page, "left"), right: await canvasShot(page, "right") };
    expect(differs(before.left, dragged.left), "the dragged view turned").toBe(true);
    expect(differs(before.right, dragged.right), "the other view turned with it").toBe(true);
    // The planes' orientations are the state's, not the camera's: the readout did not move.
    expectQ(await quatLine(page, "left-now"), expected("world", 1.5).left, "left after the drag");

    const views3 = widget(page).locator(".co-views");
    await views3.focus();
    for (let i = 0; i < 4; i++) await views3.press("ArrowLeft");
    await nextFrames(page, 3);
    const keyed = { left: await canvasShot(page, "left"), right: await canvasShot(page, "right") };
    expect(differs(dragged.left, keyed.left), "the left view turned by keys").toBe(true);
    expect(differs(dragged.right, keyed.right), "the right view turned by keys").toBe(true);
    expect(open.errors()).toEqual([]);
  });

  it("shows both products, as 120° turns, applied to the plane in lesson 3's Exercise 1 revisited", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON_3));
    await loaded(page, ID_3);
    expect(await line(page, "s", ID_3)).toMatch(/^s = 2\.00/u);
    expectQ(await quatLine(page, "left-now", ID_3), quat(0.5, 0.5, 0.5, 0.5), "left plane");
    expectQ(await quatLine(page, "right-now", ID_3), quat(0.5, -0.5, 0.5, 0.5), "right plane");
    expect(await line(page, "left", ID_3)).toContain("120° about (0.5774, 0.5774, 0.5774) = (1, 1, 1)/√3");
    expect(await line(page, "right", ID_3)).toContain("= (\u22121, 1, 1)/√3");
    const section = await widget(page, ID_3).evaluate((el) => el.closest("section")?.id);
    expect(section).toBe("exercise-1-revisited");
    for (const side of ["left", "right"] as const) {
      await expect.poll(async () => distinct(await canvasShot(page, side, ID_3))).toBeGreaterThan(1);
    }
    expect(open.errors()).toEqual([]);
  });

  it.runIf(takingScreenshots)(
    "looks right: screenshots in light, dark, projector, phone and presentation",
    async () => {
      const dir = "/tmp/compose-order";
      const prepare = (id: string) => async (page: Page) => {
        await loaded(page, id);
        await nextFrames(page, 3);
      };
      const tall = { width: 1280, height: 900 };
      await shootWidgets(
        dir,
        [
          { name: "l4-light", lesson: LESSON_4, id: ID, query: "theme=light", viewport: tall },
          { name: "l4-dark-mid", lesson: LESSON_4, id: ID, query: `theme=dark&${ID}.s=1.5`, viewport: tall },
          {
            name: "l4-projector-body",
            lesson: LESSON_4,
            id: ID,
            query: `theme=projector&${ID}.s=1.5&${ID}.frame=body`,
            viewport: tall,
          },
          {
            name: "l4-phone",
            lesson: LESSON_4,
            id: ID,
            query: `theme=light&${ID}.s=0.5`,
            viewport: { width: 390, height: 844 },
          },
          ...themeShots(LESSON_3, ID_3, "l3-").map((s) => ({ ...s, viewport: s.viewport ?? tall })),
        ].map((s) => ({ ...s, prepare: prepare(s.id) })),
      );
      await shootPresenting(dir, "l4-present", LESSON_4, "composition", ID, prepare(ID));
      await shootPresenting(dir, "l3-present", LESSON_3, "exercise-1-revisited", ID_3, prepare(ID_3));
    },
  );
});

/**
 * The analysis parts of <slerp-sphere> on lesson 7, in Chromium: the three plots print the
 * maxima that src/math/interp-series gives for each widget's own p, q and way; moving t moves
 * only the markers; the float32 panel shows the textbook formula's cliff and the guard that
 * never fails; "Measure it yourself" runs the four batch kernels in a worker (and, without
 * workers, on the main thread in slices), reports figures, and can be cancelled. What keeps the
 * page answering is asserted as a mechanism (the run is in a worker; the sweep yields between
 * slices), never as milliseconds: on a loaded 2-core machine a wall-clock bound fails for
 * reasons that are not the page's. The long tasks are only printed, with the other figures,
 * and screenshots are saved under /tmp/slerp-analysis/.
 */
import { mkdirSync } from "node:fs";
import { AxeBuilder } from "@axe-core/playwright";
import type { Locator, Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, it } from "vitest";
import { sampleSeries } from "../../src/math/interp-series";
import type { Quat } from "../../src/math/quat";
import { WIDGETS, parseAttr } from "../../src/core/schema";
import { maxLabel } from "../../src/widgets/slerp-sphere/plot-geometry";
import { gotoReady } from "./support/settle";
import { nextFrames, openContext, type Watched } from "./support/browser";
import { requirePage, withQuery } from "./support/site";

const LESSON = "lessons/07-interpolation.html";
const IDS = ["slerp-quarter", "slerp-long-way", "slerp-short-way"] as const;
/** How much slower than this machine the float32 sweep is made to run, so that it needs many slices. */
const CPU_SLOWDOWN = 20;
/** float32's floor for a slerp result, in degrees of rotation (tests/math/float32-slerp.test.ts). */
const FLOAT32_FLOOR_DEG = 2 * 8 * 2 ** -24 * (180 / Math.PI);
const SHOTS = "/tmp/slerp-analysis";
const AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"];
const THEMES = [
  { theme: "light", colorScheme: "light" },
  { theme: "dark", colorScheme: "dark" },
  { theme: "projector", colorScheme: "dark" },
] as const;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

function widget(page: Page, id: string): Locator {
  return page.locator(`[id="${id}"]`);
}

/** The widget's starting pair and way, from its attributes, read through the schema as the widget does. */
async function startingState(page: Page, id: string): Promise<{ p: Quat; q: Quat; shortest: boolean }> {
  const attrs = await widget(page, id).evaluate((el) => ({
    p: el.getAttribute("p"),
    q: el.getAttribute("q"),
    shortest: el.getAttribute("shortest"),
  }));
  const spec = WIDGETS["slerp-sphere"].attributes;
  const p = parseAttr(spec.p, attrs.p ?? spec.p.default) as Quat;
  const q = parseAttr(spec.q, attrs.q ?? spec.q.default) as Quat;
  // A boolean attribute: absent is the default, present (empty) is true, or "true"/"false".
  const shortest = parseAttr(
    spec.shortest,
    attrs.shortest === null ? spec.shortest.default : attrs.shortest || "true",
  ) as boolean;
  return { p, q, shortest };
}

/** Opens the widget's folded "under the hood" part, where the two panels are. */
async function openMore(page: Page, id: string): Promise<void> {
  const more = widget(page, id).locator("details.ss-more");
  await more.locator("summary").scrollIntoViewIfNeeded();
  if (!(await more.evaluate((d) => (d as HTMLDetailsElement).open))) await more.locator("summary").click();
}

/**
 * Starts recording long tasks, and what slow frames were made of (for the log). Passive: a
 * requestAnimationFrame loop to measure frame gaps would itself keep the page rendering.
 */
async function watchMainThread(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __long: number[]; __loaf: string[] };
    w.__long = [];
    w.__loaf = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__long.push(e.duration);
    }).observe({ type: "longtask" });
    // What a slow frame was made of, for the log: scripts (and whose), style and layout, paint.
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as unknown as {
        duration: number;
        blockingDuration: number;
        startTime: number;
        renderStart: number;
        styleAndLayoutStart: number;
        scripts: { invoker: string; duration: number; sourceURL: string }[];
      }[]) {
        if (e.duration < 60) continue;
        const end = e.startTime + e.duration;
        const scripts = e.scripts.map((x) => `${x.invoker} ${Math.round(x.duration)} ms`).join("; ");
        w.__loaf.push(
          `frame ${Math.round(e.duration)} ms (blocking ${Math.round(e.blockingDuration)}, render ${Math.round(e.renderStart ? end - e.renderStart : 0)}, ` +
            `style+layout ${Math.round(e.styleAndLayoutStart ? end - e.styleAndLayoutStart : 0)}) ${scripts}`,
        );
      }
    }).observe({ type: "long-animation-frame" });
  });
}

async function mainThreadRecord(page: Page): Promise<{ longest: number; count: number }> {
  const r = await page.evaluate(() => {
    const w = window as unknown as { __long: number[]; __loaf: string[] };
    return { longest: Math.max(0, ...w.__long), count: w.__long.length, loaf: w.__loaf.splice(0) };
  });
  if (r.loaf.length > 0) console.log(`slow frames:\n  ${r.loaf.join("\n  ")}`);
  return { longest: r.longest, count: r.count };
}

interface BenchRow {
  method: string;
  ns: number;
  error: number;
}

async function benchRows(panel: Locator): Promise<BenchRow[]> {
  return panel.locator("tbody tr").evaluateAll((rows) =>
    rows.map((r) => ({
      method: (r as HTMLElement).dataset.method ?? "",
      ns: Number((r as HTMLElement).dataset.ns),
      error: Number((r as HTMLElement).dataset.error),
    })),
  );
}

describe(`the analysis of <slerp-sphere> on ${LESSON}`, () => {
  // The plots of the lesson's own state, read and then moved along t, on one load; each test
  // begins with the three widgets' Reset buttons.
  describe("on one load, from the lesson's state", () => {
    let shared: Watched;
    let page: Page;
    beforeAll(async () => {
      shared = await openContext();
      page = shared.page;
      await gotoReady(page, requirePage(LESSON));
    });
    afterAll(async () => {
      await shared.close();
    });
    beforeEach(async () => {
      for (const id of IDS)
        await widget(page, id).getByRole("button", { name: "Reset", exact: true }).click();
      await expect.poll(() => page.evaluate(() => location.search), { timeout: 5000 }).toBe("");
    });

    it("prints, for each widget's own p, q and way, the maxima that src/math gives", async () => {
      for (const id of IDS) {
        const w = widget(page, id);
        await w.locator(".ssa-plots").scrollIntoViewIfNeeded();
        await w.locator('.ssa-maxima li[data-max="nlerp"]').waitFor();
        const { p, q, shortest } = await startingState(page, id);
        const s = sampleSeries(p, q, { shortest });
        for (const m of ["nlerp", "fast"] as const) {
          const shown = (await w.locator(`.ssa-maxima li[data-max="${m}"]`).textContent()) ?? "";
          expect(shown, `${id} ${m}`).toContain(maxLabel(s.maxErrorDeg[m]));
        }
        // The text alternative says the same, and, once scanned, the worst over the hemisphere.
        const error = w.locator('figure[data-plot="error"] .ssa-plot-summary');
        await expect
          .poll(async () => (await error.textContent()) ?? "")
          .toContain("the worst are 8.1491° and 1.0554°");
        expect(await error.textContent()).toContain(
          `nlerp's largest is ${maxLabel(s.maxErrorDeg.nlerp).slice(4)}`,
        );
        const norm = (await w.locator('figure[data-plot="norm"] .ssa-plot-summary').textContent()) ?? "";
        expect(norm).toContain(`${s.normMin.value.toFixed(4)} = cos(α/2)`);
        const speed = (await w.locator('figure[data-plot="speed"] .ssa-plot-summary').textContent()) ?? "";
        expect(speed).toContain(`slerp a constant ${((2 * s.alpha * 180) / Math.PI).toFixed(4)}°`);
      }
      expect(shared.errors()).toEqual([]);
    });

    it("moves only the markers when t changes: the curves are not redrawn", async () => {
      const w = widget(page, IDS[0]);
      await w.locator(".ssa-plots").scrollIntoViewIfNeeded();
      await w.locator('.ssa-maxima li[data-max="nlerp"]').waitFor();
      const snapshot = (): Promise<{ curves: string[]; cursor: string | null; marker: string | null }> =>
        w.locator(".ssa-plots").evaluate((el) => ({
          curves: [...el.querySelectorAll("path.ssa-curve")].map((c) => c.getAttribute("d") ?? ""),
          cursor: el.querySelector(".ssa-cursor")?.getAttribute("x1") ?? null,
          marker:
            el
              .querySelector('figure[data-plot="error"] .ssa-marker[data-method="nlerp"]')
              ?.getAttribute("d") ?? null,
        }));
      const before = await snapshot();
      const slider = w.locator('input[type="range"]').first();
      await slider.focus();
      for (let i = 0; i < 10; i++) await slider.press("ArrowRight");
      await nextFrames(page);
      const after = await snapshot();
      expect(after.curves).toEqual(before.curves);
      expect(after.cursor).not.toBe(before.cursor);
      expect(after.marker).not.toBe(before.marker);
      expect(shared.errors()).toEqual([]);
    });
  });

  it("the float32 panel shows the textbook formula's cliff (NaN below α ≈ 3.5e-4 rad) and a guard that never fails", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await watchMainThread(page);
    // A slower CPU, so the sweep cannot finish inside one slice even on a fast machine; then
    // count the turns of the event loop that other tasks get while it runs. A sweep written as
    // one loop gives them none.
    const cdp = await page.context().newCDPSession(page);
    await cdp.send("Emulation.setCPUThrottlingRate", { rate: CPU_SLOWDOWN });
    await page.evaluate(() => {
      const w = window as unknown as { __turns: number };
      w.__turns = 0;
      const tick = (): void => {
        const state = document.querySelector<HTMLElement>(".ssa-f32")?.dataset.state;
        if (state === "running") w.__turns++;
        if (state !== "ready") setTimeout(tick, 0);
      };
      tick();
    });
    await openMore(page, IDS[0]);
    const panel = widget(page, IDS[0]).locator(".ssa-f32");
    await panel.scrollIntoViewIfNeeded();
    await expect.poll(() => panel.getAttribute("data-state"), { timeout: 60_000 }).toBe("ready");
    await cdp.send("Emulation.setCPUThrottlingRate", { rate: 1 });
    const turns = await page.evaluate(() => (window as unknown as { __turns: number }).__turns);
    expect(turns, "tasks that ran between the sweep's slices").toBeGreaterThanOrEqual(2);
    const data = await panel.evaluate((el) =>
      Object.fromEntries(Object.entries((el as HTMLElement).dataset)),
    );
    const first = Number(data.firstFailure);
    expect(first).toBeGreaterThan(2.4e-4);
    expect(first).toBeLessThan(3.7e-4);
    expect(Number(data.failureShare)).toBeGreaterThan(0.75);
    expect(Number(data.plainWorst)).toBeLessThan(FLOAT32_FLOOR_DEG);
    expect(Number(data.guardedFailures)).toBe(0);
    expect(Number(data.guardedWorst)).toBeLessThan(FLOAT32_FLOOR_DEG);
    expect(await panel.locator(".ssa-fail-bar").count()).toBeGreaterThan(10);
    expect(await panel.locator(".ssa-f32-plain").textContent()).toMatch(/returns NaN for \d+% of the pairs/);
    expect(await panel.locator(".ssa-f32-guard").textContent()).toMatch(/It never fails/);
    const main = await mainThreadRecord(page);
    console.log(
      `float32 panel: NaN from α = ${first.toExponential(2)} rad down for ${(100 * Number(data.failureShare)).toFixed(0)}% of samples; ` +
        `textbook worst finite ${Number(data.plainWorst).toExponential(2)}°, guarded worst ${Number(data.guardedWorst).toExponential(2)}°; ` +
        `${turns} other tasks ran between its slices (CPU ${CPU_SLOWDOWN}× slower); longest task ${main.longest.toFixed(0)} ms`,
    );
    mkdirSync(SHOTS, { recursive: true });
    await panel.screenshot({ path: `${SHOTS}/float32-panel.png` });
    expect(open.errors()).toEqual([]);
  });

  it("“Measure it yourself” runs the four kernels in a worker over a million pairs and reports figures", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await openMore(page, IDS[0]);
    const panel = widget(page, IDS[0]).locator(".ssa-bench");
    await panel.scrollIntoViewIfNeeded();
    await watchMainThread(page);
    await panel.getByRole("button", { name: "Measure it yourself" }).click();
    expect(await panel.getAttribute("data-state")).toBe("running");
    expect(await panel.getByRole("button", { name: "Cancel" }).isEnabled()).toBe(true);
    await expect
      .poll(() => panel.getAttribute("data-state"), { timeout: 110_000, interval: 500 })
      .toBe("done");
    expect(await panel.getAttribute("data-where")).toBe("worker");
    const main = await mainThreadRecord(page);
    const rows = await benchRows(panel);
    const by = Object.fromEntries(rows.map((r) => [r.method, r]));
    for (const r of rows) expect(r.ns, r.method).toBeGreaterThan(0);
    // Over a million random pairs the worst errors come within a few per cent of the
    // hemisphere's maxima (8.149° and 1.055°), never above them.
    expect(by.nlerp!.error).toBeLessThanOrEqual(8.1492);
    expect(by.nlerp!.error).toBeGreaterThan(8.0);
    expect(by.fast!.error).toBeLessThanOrEqual(1.0555);
    expect(by.fast!.error).toBeGreaterThan(1.0);
    expect(by.slerp!.error).toBe(0);
    // The slide's "near to lerp speed": fast slerp is faster than slerp; its time is close to lerp's.
    expect(by.fast!.ns).toBeLessThan(by.slerp!.ns);
    expect(await panel.locator(".ssa-bench-verdict").textContent()).toMatch(/^Fast slerp took/);
    console.log(
      `benchmark (Chromium, worker): ns per interpolation lerp ${by.lerp!.ns.toFixed(2)}, nlerp ${by.nlerp!.ns.toFixed(2)}, ` +
        `slerp ${by.slerp!.ns.toFixed(2)}, fast ${by.fast!.ns.toFixed(2)}; slerp/fast ${(by.slerp!.ns / by.fast!.ns).toFixed(2)}, ` +
        `fast/lerp ${(by.fast!.ns / by.lerp!.ns).toFixed(2)}; max error nlerp ${by.nlerp!.error.toFixed(4)}°, fast ${by.fast!.error.toFixed(4)}°; ` +
        `long tasks ${main.count}, longest ${main.longest.toFixed(0)} ms`,
    );
    mkdirSync(SHOTS, { recursive: true });
    await panel.screenshot({ path: `${SHOTS}/bench-panel.png` });
    expect(open.errors()).toEqual([]);
  });

  it("Cancel stops a run at once, the bar where it was; without workers the run goes on the main thread in slices", async () => {
    open = await openContext();
    const { page } = open;
    // A browser without workers: the panel falls back to slices on the main thread.
    await page.addInitScript(() => {
      Object.defineProperty(window, "Worker", { value: undefined });
    });
    await gotoReady(page, requirePage(LESSON));
    await openMore(page, IDS[1]);
    const panel = widget(page, IDS[1]).locator(".ssa-bench");
    await panel.scrollIntoViewIfNeeded();
    const run = panel.getByRole("button", { name: "Measure it yourself" });
    const cancel = panel.getByRole("button", { name: "Cancel" });
    await run.click();
    await cancel.click();
    expect(await panel.getAttribute("data-state")).toBe("cancelled");
    expect(await cancel.isDisabled()).toBe(true);
    expect(await run.isEnabled()).toBe(true);
    expect(await panel.getByRole("status").textContent()).toMatch(/Cancelled/);
    // The progress bar stops where it was: nothing runs on after Cancel.
    const at = await panel.locator("progress").evaluate((p) => (p as HTMLProgressElement).value);
    await page.waitForTimeout(300);
    expect(await panel.locator("progress").evaluate((p) => (p as HTMLProgressElement).value)).toBe(at);

    await watchMainThread(page);
    await run.click();
    // Sliced: the page answers while the run goes on, again and again, its bar moving. (How
    // long each slice takes on the wall clock depends on what else the machine runs: the
    // long tasks are only logged.)
    const answers: number[] = [];
    while ((await panel.getAttribute("data-state")) === "running" && answers.length < 8) {
      answers.push(await panel.locator("progress").evaluate((p) => (p as HTMLProgressElement).value));
      await page.waitForTimeout(250);
    }
    expect(answers.length).toBe(8);
    expect(answers.at(-1)!).toBeGreaterThan(answers[0]!);
    await expect
      .poll(() => panel.getAttribute("data-state"), { timeout: 110_000, interval: 500 })
      .toBe("done");
    expect(await panel.getAttribute("data-where")).toBe("main");
    const main = await mainThreadRecord(page);
    const rows = await benchRows(panel);
    for (const r of rows) expect(r.ns, r.method).toBeGreaterThan(0);
    console.log(
      `benchmark (Chromium, main thread in slices): ${rows.map((r) => `${r.method} ${r.ns.toFixed(2)} ns`).join(", ")}; ` +
        `long tasks ${main.count}, longest ${main.longest.toFixed(0)} ms`,
    );
    expect(open.errors()).toEqual([]);
  });

  it.each(THEMES)(
    "the plots and both panels, unfolded, have no axe violation (WCAG 2.2 AA) in the $theme theme",
    async ({ theme, colorScheme }) => {
      open = await openContext({ colorScheme });
      const { page } = open;
      await gotoReady(page, withQuery(requirePage(LESSON), `theme=${theme}`));
      await openMore(page, IDS[0]);
      const panel = widget(page, IDS[0]).locator(".ssa-f32");
      await panel.scrollIntoViewIfNeeded();
      await expect.poll(() => panel.getAttribute("data-state"), { timeout: 30_000 }).toBe("ready");
      const results = await new AxeBuilder({ page })
        .include(`[id="${IDS[0]}"] .ssa-plots`)
        .include(`[id="${IDS[0]}"] details.ss-more`)
        .withTags(AXE_TAGS)
        .analyze();
      const found = results.violations.map(
        (v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`,
      );
      expect(found).toEqual([]);
      mkdirSync(SHOTS, { recursive: true });
      await widget(page, IDS[0])
        .locator(".ssa-plots")
        .screenshot({ path: `${SHOTS}/plots-${theme}.png` });
      await panel.screenshot({ path: `${SHOTS}/float32-${theme}.png` });
      expect(open.errors()).toEqual([]);
    },
  );

  it("reads on a phone (390 px), and on its slide (1280 × 720) shows the views, not the plots", async () => {
    mkdirSync(SHOTS, { recursive: true });
    open = await openContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    let page = open.page;
    await gotoReady(page, requirePage(LESSON));
    // On a phone the plots start folded (kit/fold.ts): the reader opens them.
    const fold = widget(page, IDS[0]).locator("details.ss-fold-plots");
    expect(await fold.evaluate((d) => (d as HTMLDetailsElement).open), "folded on a phone").toBe(false);
    await fold.locator("summary").click();
    const plots = widget(page, IDS[0]).locator(".ssa-plots");
    await plots.scrollIntoViewIfNeeded();
    await plots.locator('.ssa-maxima li[data-max="nlerp"]').waitFor();
    // No plot wider than the screen: the page does not scroll sideways.
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    await plots.screenshot({ path: `${SHOTS}/plots-phone.png` });
    await openMore(page, IDS[0]);
    const f32 = widget(page, IDS[0]).locator(".ssa-f32");
    await f32.scrollIntoViewIfNeeded();
    await expect.poll(() => f32.getAttribute("data-state"), { timeout: 30_000 }).toBe("ready");
    await f32.screenshot({ path: `${SHOTS}/float32-phone.png` });
    await widget(page, IDS[0])
      .locator(".ssa-bench")
      .screenshot({ path: `${SHOTS}/bench-phone.png` });
    expect(open.errors()).toEqual([]);
    await open.close();

    // On the deck the widget has a slide of its own, in its slide layout: the views and the
    // circle; the plots are the reading view's (the same element, so they are there, hidden).
    open = await openContext({ viewport: { width: 1280, height: 720 } });
    page = open.page;
    await gotoReady(page, withQuery(requirePage(LESSON), "present"));
    const slide = await page.evaluate(
      (id) => document.getElementById(id)?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
      IDS[0],
    );
    expect(slide).toMatch(/^slerp\.\d+$/u);
    await gotoReady(page, `${withQuery(requirePage(LESSON), "present")}#${slide}`);
    const views = widget(page, IDS[0]).locator(".ss-views");
    await views.waitFor({ state: "visible" });
    const stage = await page.locator("main").boundingBox();
    const box = await views.boundingBox();
    expect(stage).not.toBeNull();
    expect(box).not.toBeNull();
    if (stage && box) {
      expect(box.y + box.height, "the views end on the slide").toBeLessThanOrEqual(stage.y + stage.height);
      expect(box.height, "the views fill most of the slide's height").toBeGreaterThan(0.6 * stage.height);
    }
    const hidden = widget(page, IDS[0]).locator(".ssa-plots");
    expect(await hidden.count()).toBe(1);
    expect(await hidden.isVisible()).toBe(false);
    await page.screenshot({ path: `${SHOTS}/present.png` });
    expect(open.errors()).toEqual([]);
  });
});

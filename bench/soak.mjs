/**
 * Soak: every animated widget played for a simulated lecture, and what is left behind.
 *
 * Each animated widget (the ones with a Play button) gets its own page. Once it has drawn, a
 * Playwright clock takes over the page's timers, requestAnimationFrame and performance.now,
 * Play is pressed, and the clock is run in steps of SOAK_FRAME_MS (33 ms, 30 Hz) for
 * SOAK_MINUTES (10) of simulated time: 18,000 frames, each really drawn by three.js (or by
 * the 2D widget), only faster than the wall clock; two widgets at a time, at a phone's width. Whenever an animation has run to its end, Play is pressed again.
 * Before and after (the widget paused and reset, so that it shows the same state), in the page: the JS heap after a full GC (CDP HeapProfiler.collectGarbage,
 * then Runtime.getHeapUsage), performance.getEntries().length, the DOM nodes and event
 * listeners (CDP Memory.getDOMCounters), and the live WebGL contexts (every getContext call
 * is recorded by an init script; live = not lost). The targets: heap growth under 1 MB, and
 * no growth at all in entries, nodes, listeners and contexts.
 *
 *   npm run bench:soak                      (builds, then soaks every animated widget)
 *   SOAK_DIST=dir SOAK_MINUTES=2 SOAK_ONLY=axis-angle,ik-ccd node bench/soak.mjs
 *
 * Writes bench/soak-report.md. Not part of npm test: it takes several minutes.
 */
import { writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { ARGS, serve } from "./serve.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const DIST = path.resolve(process.env.SOAK_DIST ?? path.join(ROOT, "dist"));
const MINUTES = Math.max(1, Number(process.env.SOAK_MINUTES ?? "10") || 10);
const REPORT = path.resolve(process.env.SOAK_REPORT ?? path.join(ROOT, "bench", "soak-report.md"));
/**
 * The fake clock's step: 33 ms, a 30 Hz animation. Every step runs the page's animation
 * frame, so 10 minutes are 18,000 frames drawn per widget; 60 Hz (SOAK_FRAME_MS=16) doubles
 * that and the run's time (SwiftShader draws on the CPU, and the run must stay near 15 min).
 */
const FRAME_MS = Math.max(1, Number(process.env.SOAK_FRAME_MS ?? "33") || 33);
/** Widgets soaked at once, each in its own page: the machine has two cores. */
const PARALLEL = Math.max(1, Number(process.env.SOAK_PARALLEL ?? "2") || 2);
/** Simulated time run between two looks at the Play button. */
const CHUNK_MS = 10_000;
const MB = 1024 * 1024;
/** A phone's width: the views are drawn smaller, and the CPU's drawing cost with them. */
const WIDTH = Math.max(320, Number(process.env.SOAK_WIDTH ?? "480") || 480);
/** Simulated play before the first sample: what is made once (programs, caches, readouts) settles. */
const WARM_UP_MS = 20_000;

/** The animated widgets, where each first appears, and its Play button. */
const WIDGETS = [
  { name: "complex-plane", lesson: "01-complex-numbers.html", play: ".cp-play" },
  // The one with the double-cover demo (sweep): its Play turns 0 → 720°.
  { name: "axis-angle", lesson: "04-rotating-vectors.html", play: ".aa-cover-play" },
  { name: "compose-order", lesson: "03-rotation-quaternions.html", play: ".co-play" },
  // Its animation, Euler angles against slerp, is inside a <details> that starts closed.
  { name: "gimbal-lock", lesson: "06-gimbal-lock.html", open: "details.gl-compare", play: ".gl-play" },
  { name: "slerp-sphere", lesson: "07-interpolation.html", play: ".ss-play" },
  { name: "ik-ccd", lesson: "08-conclusions.html", play: ".ik-play" },
];

/** Records every WebGL context the page makes, so that the live ones can be counted. */
function trackContexts() {
  const made = [];
  const get = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
    const ctx = get.call(this, kind, ...rest);
    if (ctx && (kind === "webgl" || kind === "webgl2") && !made.some((r) => r.deref() === ctx))
      made.push(new WeakRef(ctx));
    return ctx;
  };
  window.__liveContexts = () => made.filter((r) => r.deref()?.isContextLost() === false).length;
  // Playwright's clock replaces performance with a fake whose measure() and getEntries() keep
  // nothing: kept here, and put back after the clock is installed, so entries stay real.
  window.__realPerformance = window.performance;
}

/** Puts the real user-timing and entry methods back on the clock's fake performance. */
function realEntries() {
  const real = window.__realPerformance;
  for (const k of [
    "mark",
    "measure",
    "getEntries",
    "getEntriesByName",
    "getEntriesByType",
    "clearMarks",
    "clearMeasures",
  ])
    window.performance[k] = real[k].bind(real);
}

/**
 * Pauses and resets the widget before a sample: what it shows (readouts, typeset formulas)
 * depends on where the animation is, so only the same state twice compares node for node.
 */
async function atRest(page, button, name) {
  if ((await button.textContent())?.trim() === "Pause") await button.click();
  await button.locator(`xpath=ancestor::${name}[1]`).locator(".widget-reset").first().click();
  // A reset may close what had to be opened to reach Play.
  await button.locator(`xpath=ancestor::details[1]`).evaluateAll((ds) => {
    for (const d of ds) d.open = true;
  });
  await page.clock.runFor(2000);
}

async function sample(page, cdp) {
  await cdp.send("HeapProfiler.collectGarbage");
  await cdp.send("HeapProfiler.collectGarbage");
  const heap = await cdp.send("Runtime.getHeapUsage");
  const dom = await cdp.send("Memory.getDOMCounters");
  const inPage = await page.evaluate(() => ({
    // Less the two kinds the browser itself adds and caps (Chromium buffers at most a few
    // hundred): long-animation-frame (the fake clock runs 100 frames in one task) and
    // soft-navigation (each Reset rewrites the address).
    entries: window.__realPerformance
      .getEntries()
      .filter((e) => e.entryType !== "long-animation-frame" && e.entryType !== "soft-navigation").length,
    contexts: window.__liveContexts(),
  }));
  return { heap: heap.usedSize, nodes: dom.nodes, listeners: dom.jsEventListeners, ...inPage };
}

/** Presses Play when the widget is not playing (its button does not say Pause). */
async function keepPlaying(button) {
  const text = (await button.textContent())?.trim() ?? "";
  if (text === "Pause") return false;
  await button.click();
  return true;
}

/** Brings each element of the widget near the viewport once, so every one has started. */
async function wake(page, name) {
  const count = await page.locator(name).count();
  for (let i = 0; i < count; i++) {
    await page.locator(name).nth(i).scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
  }
}

async function soak(browser, base, w) {
  const context = await browser.newContext({
    viewport: { width: WIDTH, height: 720 },
    reducedMotion: "no-preference",
  });
  await context.addInitScript(trackContexts);
  const page = await context.newPage();
  await page.goto(`${base}/lessons/${w.lesson}`, { waitUntil: "load" });
  // The first of the widget's elements that shows a Play button (some modes have none).
  await page.locator(w.name).first().scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => customElements.get(n) !== undefined, w.name, { timeout: 30_000 });
  await wake(page, w.name);
  const host = page.locator(w.name).nth(
    await page.evaluate(
      ({ name, play, open }) =>
        Math.max(
          0,
          [...document.querySelectorAll(name)].findIndex((el) => {
            const details = open ? el.querySelector(open) : null;
            if (details) details.open = true;
            return el.querySelector(play)?.checkVisibility() ?? false;
          }),
        ),
      w,
    ),
  );
  const button = host.locator(w.play).first();
  await button.waitFor({ timeout: 15_000 });
  await button.scrollIntoViewIfNeeded();
  await page.waitForTimeout(1500);
  const cdp = await context.newCDPSession(page);
  await cdp.send("HeapProfiler.enable");

  await page.clock.install();
  await page.evaluate(realEntries);
  await keepPlaying(button);
  for (let t = 0; t < WARM_UP_MS; t += CHUNK_MS) {
    await runFrames(page, CHUNK_MS);
    await keepPlaying(button);
  }
  await atRest(page, button, w.name);
  const before = await sample(page, cdp);
  const started = Date.now();
  let presses = 0;
  let frames = 0;
  for (let t = 0; t < MINUTES * 60_000; t += CHUNK_MS) {
    frames += await runFrames(page, CHUNK_MS);
    if (await keepPlaying(button)) presses++;
  }
  await atRest(page, button, w.name);
  const after = await sample(page, cdp);
  const log = await page.evaluate((n) => {
    const e = window.rotationsFrames?.entries(`frame:${n}`) ?? [];
    return { drawn: e.length, mean: e.reduce((a, b) => a + b.duration, 0) / Math.max(1, e.length) };
  }, w.name);
  process.stderr.write(`soak: ${w.name}: mean frame JS ${log.mean.toFixed(2)} ms (fake clock)\n`);
  const drawn = log.drawn;
  await context.close();
  return { ...w, before, after, frames, presses, drawn, seconds: (Date.now() - started) / 1000 };
}

/** Steps the fake clock frame by frame over `ms`, so every animation frame really runs. */
async function runFrames(page, ms) {
  const steps = Math.round(ms / FRAME_MS);
  for (let i = 0; i < steps; i += 100) await page.clock.runFor(FRAME_MS * Math.min(100, steps - i));
  return steps;
}

/** Written after each widget, so that a run cut short still leaves what it measured. */
async function writeReport(rows, version) {
  const sign = (n, digits = 0) => `${n > 0 ? "+" : ""}${n.toFixed(digits)}`;
  const met = (r) =>
    (r.after.heap - r.before.heap) / MB < 1 &&
    r.after.entries === r.before.entries &&
    r.after.nodes <= r.before.nodes &&
    r.after.listeners <= r.before.listeners &&
    r.after.contexts <= r.before.contexts;
  const lines = [
    "# Soak: every animated widget through a simulated lecture",
    "",
    `Chromium ${version} with SwiftShader (no GPU), ${WIDTH}×720, ${PARALLEL} widgets at once, pages from ${path.relative(ROOT, DIST) || "."}/. ` +
      `Generated ${new Date().toISOString().slice(0, 16).replace("T", " ")} UTC by \`node bench/soak.mjs\`. ` +
      `Each widget plays for ${MINUTES} minutes of simulated time (a Playwright clock stepped ${FRAME_MS} ms at a ` +
      `time: every animation frame runs and draws, faster than real time), after ${WARM_UP_MS / 1000} s of warm-up; Play is ` +
      "pressed again whenever an animation ends. Growth is the last sample minus the first: JS heap after a full GC, " +
      "`performance.getEntries().length` (less the browser-capped long-animation-frame and soft-navigation kinds), DOM nodes and event listeners (CDP Memory.getDOMCounters), live WebGL " +
      "contexts. Targets: heap under 1 MB, 0 for the others.",
    "",
    "| Widget | Lesson | Frames | Drawn (last in log) | Plays | Heap (MB) | Entries | Nodes | Listeners | Contexts (live at end) | Targets |",
    "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |",
    ...rows.map((r) =>
      r.error
        ? `| ${r.name} | ${r.lesson} | — | — | — | — | — | — | — | — | failed: ${r.error} |`
        : `| ${r.name} | ${r.lesson} | ${r.frames} | ${r.drawn} | ${r.presses + 1} | ${sign((r.after.heap - r.before.heap) / MB, 3)} | ${sign(r.after.entries - r.before.entries)} | ${sign(r.after.nodes - r.before.nodes)} | ${sign(r.after.listeners - r.before.listeners)} | ${sign(r.after.contexts - r.before.contexts)} (${r.after.contexts}) | ${met(r) ? "met" : "missed"} |`,
    ),
    "",
  ];
  await writeFile(REPORT, lines.join("\n"));
}

async function main() {
  const server = await serve(DIST);
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ARGS,
  });
  const rows = [];
  try {
    const only = process.env.SOAK_ONLY?.split(",");
    const queue = WIDGETS.filter((x) => !only || only.includes(x.name));
    const worker = async () => {
      for (let w = queue.shift(); w; w = queue.shift()) await one(w);
    };
    const one = async (w) => {
      try {
        const r = await soak(browser, base, w);
        rows.push(r);
        await writeReport(rows, browser.version());
        process.stderr.write(
          `soak: ${w.name}: ${r.frames} frames in ${r.seconds.toFixed(0)} s, heap ${((r.after.heap - r.before.heap) / MB).toFixed(3)} MB, entries ${r.after.entries - r.before.entries}, nodes ${r.after.nodes - r.before.nodes}, listeners ${r.after.listeners - r.before.listeners}, contexts ${r.after.contexts - r.before.contexts}\n`,
        );
      } catch (e) {
        rows.push({ ...w, error: String(e instanceof Error ? e.message : e).split("\n")[0] });
        process.stderr.write(`soak: ${w.name} failed: ${String(e)}\n`);
      }
    };
    await Promise.all(Array.from({ length: PARALLEL }, worker));
    rows.sort(
      (a, b) =>
        WIDGETS.indexOf(WIDGETS.find((x) => x.name === a.name)) -
        WIDGETS.indexOf(WIDGETS.find((x) => x.name === b.name)),
    );
  } finally {
    await browser.close();
    server.close();
  }
  await writeReport(rows, browser.version());
  process.stderr.write(`soak: wrote ${path.relative(ROOT, REPORT)}\n`);
}

await main();

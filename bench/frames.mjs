/**
 * Frame cost of the 3D widgets, measured in Chromium: the JS time of each frame drawn while
 * a pointer drags across a widget's canvas, and the frames drawn while it sits idle.
 *
 * Every 3D widget records its frame's JS time as "frame:<widget>" in the page's bounded frame
 * log (window.rotationsFrames, src/scene/frame-log.ts: the last 4096 frames), so the figure
 * is the widget's own JS plus three.js's draw calls, not the GPU's time (SwiftShader here,
 * which draws on the CPU in another thread). It is a benchmark, not a test: the machine is
 * shared and noisy, so it reports medians of several drags and leaves judging to the reader;
 * the target is a mean under 4 ms, and no frame at all while idle.
 *
 *   npm run bench:frames            (builds, then measures every 3D widget on every lesson)
 *   FRAMES_DIST=dir FRAMES_RUNS=5 node bench/frames.mjs
 *
 * Writes bench/frames-report.md.
 */
import { readdir, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { ARGS, serve } from "./serve.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const DIST = path.resolve(process.env.FRAMES_DIST ?? path.join(ROOT, "dist"));
const RUNS = Math.max(1, Number.parseInt(process.env.FRAMES_RUNS ?? "3", 10) || 3);
const REPORT = path.join(ROOT, "bench", "frames-report.md");
/** Pointer moves per drag: about two seconds of dragging at 60 Hz. */
const MOVES = 120;
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s[Math.floor((s.length - 1) / 2)];
};
const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

/** The first element of each 3D widget on a page: [{ name, id }]. */
async function widgetsOn(page) {
  return page.evaluate(() => {
    const names = [
      "axis-angle",
      "rotate-vector",
      "compose-order",
      "shortest-arc",
      "gimbal-lock",
      "slerp-sphere",
      "rotation-average",
      "fk-chain",
      "ik-ccd",
    ];
    const out = [];
    for (const name of names) {
      const el = document.querySelector(name);
      if (el) out.push({ name, id: el.id });
    }
    return out;
  });
}

async function measure(page, { name, id }) {
  const widget = page.locator(`[id="${id}"]`);
  await widget.scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => customElements.get(n) !== undefined, name, { timeout: 15_000 });
  const canvas = widget.locator("canvas").first();
  await canvas.waitFor({ state: "visible", timeout: 15_000 });
  await canvas.scrollIntoViewIfNeeded();
  await page.waitForTimeout(500);
  const box = await canvas.boundingBox();
  if (!box) throw new Error(`${id}: no canvas box`);
  // A widget with two views (compose-order) measures each view's draw in the same animation
  // frame: entries that follow each other within 4 ms are one frame, their times summed.
  const entries = () =>
    page.evaluate((n) => {
      const frames = [];
      let end = -Infinity;
      for (const e of window.rotationsFrames?.entries(`frame:${n}`) ?? []) {
        if (e.startTime - end < 4 && frames.length > 0) frames[frames.length - 1] += e.duration;
        else frames.push(e.duration);
        end = e.startTime + e.duration;
      }
      return frames;
    }, name);
  const runs = [];
  for (let run = 0; run < RUNS; run++) {
    // The log keeps only the last frames: emptied before each drag, it holds all of that drag's.
    await page.evaluate(() => window.rotationsFrames?.clear());
    // A circle in the canvas's outer ring: the view's arcball there, for every widget.
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    const r = Math.min(box.width, box.height) * 0.38;
    await page.mouse.move(cx + r, cy);
    await page.mouse.down();
    for (let i = 1; i <= MOVES; i++) {
      const a = (2 * Math.PI * i) / MOVES;
      await page.mouse.move(cx + r * Math.cos(a), cy + r * Math.sin(a) * 0.6);
    }
    await page.mouse.up();
    await page.waitForTimeout(200);
    runs.push(await entries());
  }
  await page.waitForTimeout(300);
  const settled = (await entries()).length;
  await page.waitForTimeout(1000);
  const idle = (await entries()).length - settled;
  const means = runs.map((d) => d.reduce((a, b) => a + b, 0) / Math.max(1, d.length));
  const all = runs.flat();
  return {
    frames: median(runs.map((d) => d.length)),
    mean: median(means),
    p95: quantile(all, 0.95),
    max: Math.max(...all),
    idle,
  };
}

async function main() {
  const lessons = (await readdir(path.join(DIST, "lessons"))).filter((f) => f.endsWith(".html")).sort();
  const server = await serve(DIST);
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ARGS,
  });
  const rows = [];
  try {
    for (const lesson of lessons) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
      const page = await context.newPage();
      await page.goto(`${base}/lessons/${lesson}`, { waitUntil: "load" });
      for (const w of await widgetsOn(page)) {
        try {
          const r = await measure(page, w);
          rows.push({ lesson, ...w, ...r });
          process.stderr.write(
            `frames: ${w.name} (#${w.id}) mean ${r.mean.toFixed(2)} ms, p95 ${r.p95.toFixed(2)}, max ${r.max.toFixed(2)}, ${r.frames} frames/drag, idle ${r.idle}\n`,
          );
        } catch (e) {
          rows.push({ lesson, ...w, error: String(e instanceof Error ? e.message : e).split("\n")[0] });
          process.stderr.write(`frames: ${w.name} (#${w.id}) failed: ${String(e)}\n`);
        }
      }
      await context.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
  const version = browser.version();
  const lines = [
    "# Frame cost of the 3D widgets",
    "",
    `Chromium ${version} with SwiftShader (no GPU), 1280×900, pages from ${path.relative(ROOT, DIST) || "."}/. ` +
      `Generated ${new Date().toISOString().slice(0, 16).replace("T", " ")} UTC by \`node bench/frames.mjs\`. ` +
      `Each widget: ${RUNS} drags of ${MOVES} pointer moves across its canvas; mean is the median over the drags of ` +
      "each drag's mean JS time per frame (the page's frame log, `window.rotationsFrames`); p95 and max over all frames. " +
      "Idle: frames drawn in the second after the drags ended.",
    "",
    "| Lesson | Widget | Frames per drag | Mean (ms) | p95 (ms) | Max (ms) | Idle frames | Mean < 4 ms |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ...rows.map((r) =>
      r.error
        ? `| ${r.lesson} | ${r.name} #${r.id} | — | — | — | — | — | failed: ${r.error} |`
        : `| ${r.lesson} | ${r.name} #${r.id} | ${r.frames} | ${r.mean.toFixed(2)} | ${r.p95.toFixed(2)} | ${r.max.toFixed(2)} | ${r.idle} | ${r.mean < 4 ? "met" : "missed"} |`,
    ),
    "",
  ];
  await writeFile(REPORT, lines.join("\n"));
  process.stderr.write(`frames: wrote ${path.relative(ROOT, REPORT)}\n`);
}

await main();

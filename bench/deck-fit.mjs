/**
 * Does every presentation step fit the projector? Steps through every lesson in presentation
 * mode with PageDown (what a clicker sends) at 1024×768, 1280×720 and 1920×1080, and at each
 * step asks what a lecturer cannot fix with a clicker in hand:
 *
 * - the page scrolls (the document is taller or wider than the screen);
 * - something visible in the current section lies outside the screen;
 * - a box inside it scrolls (a formula cut at the right edge, a panel cut at its bottom);
 * - a widget in the current section is not wholly on screen.
 *
 * The baseline for issue 14 (the slide deck): it measures today's presentation mode, which is
 * expected to fail most steps. A measurement, not a test: it reports and always exits 0.
 *
 *   npm run bench:deck      (builds, then measures; DECK_DIST=dir node bench/deck-fit.mjs for another build)
 *
 * Writes bench/deck-fit-report.md.
 */
import { readdir, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { ARGS, serve } from "./serve.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const DIST = path.resolve(process.env.DECK_DIST ?? path.join(ROOT, "dist"));
const REPORT = path.join(ROOT, "bench", "deck-fit-report.md");
const SIZES = [
  { width: 1024, height: 768 },
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
];
/** A press that changes nothing this many times in a row is the end of the lesson. */
const STILL = 3;
const MAX_PRESSES = 300;

/** What is wrong with the step on screen now: a list of short reasons, empty when it fits. */
function problemsNow() {
  const w = innerWidth;
  const h = innerHeight;
  const out = [];
  const doc = document.documentElement;
  if (doc.scrollHeight > h + 1) out.push(`page scrolls down (${doc.scrollHeight} > ${h} px)`);
  if (doc.scrollWidth > w + 1) out.push(`page scrolls sideways (${doc.scrollWidth} > ${w} px)`);
  const section = document.querySelector("section.lesson-section.is-current");
  if (!section) return ["no current section"];
  const seen = (e) => e.checkVisibility({ visibilityProperty: true, opacityProperty: true });
  let outside = 0;
  let scrolling = 0;
  for (const e of section.querySelectorAll("*")) {
    if (!seen(e)) continue;
    const r = e.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if (r.bottom > h + 1 || r.right > w + 1 || r.top < -1 || r.left < -1) outside++;
    const s = getComputedStyle(e);
    const scrollsX = /auto|scroll/u.test(s.overflowX) && e.scrollWidth > e.clientWidth + 1;
    const scrollsY = /auto|scroll/u.test(s.overflowY) && e.scrollHeight > e.clientHeight + 1;
    if (scrollsX || scrollsY) scrolling++;
  }
  if (outside > 0) out.push(`${outside} visible elements off screen`);
  if (scrolling > 0) out.push(`${scrolling} boxes scroll`);
  const widgets = [...section.querySelectorAll("*")].filter((e) => e.localName.includes("-") && seen(e));
  const cut = widgets.filter((e) => {
    const r = e.getBoundingClientRect();
    return r.top < -1 || r.left < -1 || r.bottom > h + 1 || r.right > w + 1;
  });
  if (cut.length > 0)
    out.push(`widget not wholly visible: ${cut.map((e) => e.id || e.localName).join(", ")}`);
  return out;
}

/** Where the presentation is: what a press may have changed. */
function whereNow() {
  const section = document.querySelector("section.lesson-section.is-current");
  const text = section?.textContent ?? "";
  return `${location.hash}|${scrollY}|${text.length}|${text.slice(-200)}`;
}

async function lessons() {
  return (await readdir(path.join(DIST, "lessons")))
    .filter((f) => f.endsWith(".html"))
    .sort()
    .map((f) => `lessons/${f}`);
}

const server = await serve(DIST);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ARGS,
});
const rows = [];
try {
  for (const size of SIZES) {
    for (const lesson of await lessons()) {
      const page = await browser.newPage({ viewport: size });
      await page.goto(`${base}${lesson}?present`, { waitUntil: "load" });
      await page.waitForTimeout(1500);
      let steps = 0;
      let failing = 0;
      const examples = [];
      let still = 0;
      let where = await page.evaluate(whereNow);
      for (let press = 0; press < MAX_PRESSES && still < STILL; press++) {
        if (still === 0) {
          steps++;
          const problems = await page.evaluate(problemsNow);
          if (problems.length > 0) {
            failing++;
            if (examples.length < 3)
              examples.push(`step ${steps} (${where.split("|")[0]}): ${problems.join("; ")}`);
          }
        }
        await page.keyboard.press("PageDown");
        await page.waitForTimeout(350);
        const next = await page.evaluate(whereNow);
        still = next === where ? still + 1 : 0;
        where = next;
      }
      console.log(
        `deck-fit: ${size.width}×${size.height} ${lesson}: ${failing} of ${steps} steps do not fit`,
      );
      rows.push({ size, lesson, steps, failing, examples });
      await page.close();
    }
  }
} finally {
  await browser.close();
  server.close();
}

const lines = [
  "# Do the presentation steps fit the screen?",
  "",
  `Generated ${new Date().toISOString().slice(0, 16).replace("T", " ")} UTC by \`node bench/deck-fit.mjs\` from ${path.relative(ROOT, DIST).startsWith("..") ? DIST : path.relative(ROOT, DIST) || "."}/: every lesson in ?present, stepped with PageDown until a press changes nothing ${STILL} times.`,
  "",
  "| Screen | Lesson | Steps | Steps that do not fit | First problems |",
  "| --- | --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.size.width}×${r.size.height} | ${r.lesson} | ${r.steps} | ${r.failing} | ${r.examples.join("<br>").replaceAll("|", "/")} |`,
  ),
  "",
];
for (const size of SIZES) {
  const mine = rows.filter((r) => r.size === size);
  const steps = mine.reduce((a, r) => a + r.steps, 0);
  const failing = mine.reduce((a, r) => a + r.failing, 0);
  lines.push(`- ${size.width}×${size.height}: ${failing} of ${steps} steps do not fit.`);
}
await writeFile(REPORT, lines.join("\n") + "\n");
console.log(`deck-fit: wrote ${path.relative(ROOT, REPORT)}`);

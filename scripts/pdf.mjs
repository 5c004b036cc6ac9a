/**
 * The lessons' decks as PDF handouts: dist/pdf/NN-slug.pdf, one 1280×720 page per slide, each
 * 3D view a still of its state, the formulas as vector text. The same Chromium the tests
 * use prints each deck as the deck's Print button does (`?present&print-pdf`, then
 * Playwright's page.pdf once the page says `html.print-ready`).
 *
 *   npm run pdf                       (builds, then prints every lesson)
 *   PDF_DIST=dir node scripts/pdf.mjs (another build; the PDFs go to dir/pdf/)
 */
import { mkdir, readdir, stat } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { ARGS, serve } from "../bench/serve.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const DIST = path.resolve(process.env.PDF_DIST ?? path.join(ROOT, "dist"));
const OUT = path.join(DIST, "pdf");
/** A lesson whose deck is not ready by then has a widget that never loads: a failure to say. */
const READY_MS = 180_000;

const lessons = (await readdir(path.join(DIST, "lessons"))).filter((f) => /^\d\d-.+\.html$/u.test(f)).sort();
if (lessons.length === 0) {
  console.error(`pdf: no lessons in ${DIST}/lessons: build first (npm run pdf does).`);
  process.exit(1);
}
await mkdir(OUT, { recursive: true });
const server = await serve(DIST);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROME_PATH ?? "/usr/bin/chromium",
  args: ARGS,
});
let failed = false;
try {
  for (const file of lessons) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, reducedMotion: "reduce" });
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(`${base}lessons/${file}?present&print-pdf`, { waitUntil: "load" });
    try {
      await page.waitForSelector("html.print-ready", { state: "attached", timeout: READY_MS });
    } catch {
      console.error(`pdf: ${file}: the deck was not ready for print within ${READY_MS / 1000} s`);
      failed = true;
      await page.close();
      continue;
    }
    const facts = await page.evaluate(() => ({
      slides: document.querySelectorAll("section.lesson-section > .slide").length,
      stills: Number(document.documentElement.dataset.stills ?? "0"),
    }));
    const out = path.join(OUT, file.replace(/\.html$/u, ".pdf"));
    await page.pdf({ path: out, preferCSSPageSize: true, printBackground: true });
    const size = (await stat(out)).size;
    console.log(
      `pdf: ${path.relative(ROOT, out)}: ${facts.slides} slides, ${facts.stills} 3D stills, ${(size / 1024).toFixed(0)} KiB`,
    );
    if (errors.length > 0) {
      console.error(`pdf: ${file}: page errors: ${errors.join("; ")}`);
      failed = true;
    }
    await page.close();
  }
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);

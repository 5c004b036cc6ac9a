/**
 * The deck's handout (`?present&print-pdf`, what `npm run pdf` prints): one page per slide,
 * and every 3D view on a slide printed as a still of its picture, not a blank box.
 */
import { describe, expect, it } from "vitest";
import { openContext, site } from "./support/browser";
import { decodePng, distinctColours } from "./support/png";
import { lessonPages, withQuery } from "./support/site";

/** Pages of a PDF as Chromium writes it: one `/Type /Page` dictionary each (not `/Pages`). */
function pdfPages(pdf: Buffer): number {
  return pdf.toString("latin1").match(/\/Type\s*\/Page(?![a-z])/gu)?.length ?? 0;
}

function pdfImages(pdf: Buffer): number {
  return pdf.toString("latin1").match(/\/Subtype\s*\/Image/gu)?.length ?? 0;
}

describe("the PDF handout of each deck", () => {
  it.each(lessonPages())(
    "%s: a page per slide, each 3D view a still that shows something",
    async (lesson) => {
      const open = await openContext({ viewport: { width: 1280, height: 720 }, reducedMotion: "reduce" });
      try {
        const { page } = open;
        await page.goto(site(withQuery(lesson, "present&print-pdf")), { waitUntil: "load" });
        await page.waitForSelector("html.print-ready", { state: "attached", timeout: 100_000 });
        const facts = await page.evaluate(() => ({
          slides: document.querySelectorAll("section.lesson-section > .slide").length,
          views: Number(document.documentElement.dataset.views),
          stills: [...document.querySelectorAll<HTMLImageElement>("img.print-still")].map((i) => i.src),
          needs3d: document.body.dataset.needs3d === "true",
        }));
        expect(facts.slides, "the deck has slides").toBeGreaterThan(2);
        if (facts.needs3d)
          expect(facts.views, "a lesson with 3D widgets shows them on its slides").toBeGreaterThan(0);
        expect(facts.stills.length, "every 3D view seen on a slide has a still").toBe(facts.views);
        for (const [i, url] of facts.stills.entries()) {
          const png = decodePng(new Uint8Array(Buffer.from(url.slice(url.indexOf(",") + 1), "base64")));
          expect(distinctColours(png, 64), `still ${i + 1} shows a picture, not one colour`).toBeGreaterThan(
            8,
          );
        }
        const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
        expect(pdfPages(pdf), "one page per slide").toBe(facts.slides);
        expect(pdfImages(pdf), "the stills are in the PDF").toBeGreaterThanOrEqual(facts.stills.length);
        expect(open.errors()).toEqual([]);
      } finally {
        await open.close();
      }
    },
  );
});

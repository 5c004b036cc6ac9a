/**
 * The build typesets the hints of each checked exercise's starting problem into its page,
 * so that the lesson's own hints need no KaTeX script: one typeset step per hint, each
 * carrying the TeX the widget will look it up by.
 */
import { describe, expect, it } from "vitest";
import { loadSite } from "../../src/content/site";
import { LESSON_PROBLEMS } from "../../src/widgets/exercise-rotation/problems";
import { steps } from "../../src/widgets/exercise-rotation/solution";
import { hints } from "../../src/widgets/exercise-interp/feedback";
import { problemFor } from "../../src/widgets/exercise-interp/problems";

const site = loadSite(process.cwd());
const html = (slug: string): string => site.files.get(`lessons/${slug}.html`)?.() ?? "";

/** The data-tex of each prerendered step in the widget with this id, decoded. */
function prerendered(page: string, id: string): string[] {
  const at = page.indexOf(`id="${id}"`);
  const box = /<div class="widget-prerendered-hints" hidden>([\s\S]*?)<\/div><\/(?:exercise-[a-z]+)>/u.exec(
    page.slice(at),
  );
  const decode = (s: string): string =>
    s.replace(/&#(\d+);/gu, (_m, n: string) => String.fromCharCode(Number(n))).replace(/&amp;/gu, "&");
  return [...(box?.[1] ?? "").matchAll(/<div data-tex="([^"]*)">/gu)].map((m) => decode(m[1] ?? ""));
}

describe("prerendered hints", () => {
  it("lesson 3's axis-angle exercise carries its three steps, typeset, with their TeX", () => {
    const page = html("03-rotation-quaternions");
    expect(prerendered(page, "exercise-axis-angle")).toEqual(
      steps(LESSON_PROBLEMS["axis-angle"]).map((s) => s.tex),
    );
    expect(page).toMatch(/widget-prerendered-hints" hidden><div data-tex="[^"]*">[^<]*<span class="katex">/u);
  });

  it("lesson 7's short-way exercise and lesson 2's Exercise 1 and cross product carry theirs", () => {
    expect(prerendered(html("07-interpolation"), "exercise-short-way")).toEqual(
      hints(problemFor("short-way", 0)).map((s) => s.tex),
    );
    expect(prerendered(html("02-quaternion-algebra"), "exercise-1-check")).toHaveLength(5);
    expect(prerendered(html("02-quaternion-algebra"), "exercise-cross")).toEqual(
      steps(LESSON_PROBLEMS.cross).map((s) => s.tex),
    );
  });
});

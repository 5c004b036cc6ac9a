/**
 * Does every step of every slide fit the projector? (tests/e2e/deck-fit-1.e2e.ts and -2 run it.) Each lesson in `?present`, stepped with
 * PageDown (what a clicker sends) at 1024×768, 1280×720 and 1920×1080; at each step the test
 * asks what a lecturer with a clicker in hand cannot fix:
 *
 * - the page scrolls (the document is taller or wider than the screen);
 * - something visible on the slide lies outside the screen or outside the slide's stage;
 * - a box inside it scrolls, or clips what it holds (a formula cut at the right edge);
 * - a widget on the slide is not wholly visible.
 *
 * At 1280×720 it also saves a picture of each slide with all its steps taken
 * (test-results/screenshots/deck-NN-slug-SS.png), the artefacts to look at.
 */
import type { Page } from "playwright-core";
import { afterAll, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./browser";
import { lessonPages, withQuery } from "./site";
import { gotoReady } from "./settle";
import { saveScreenshot } from "./screenshots";

const SIZES = [
  { width: 1024, height: 768 },
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
] as const;

/** A press that changes nothing this many times in a row is the end of the lesson. */
const STILL = 2;
const MAX_PRESSES = 400;

/** What is wrong with the step on screen now: short reasons, none when it fits. */
function problemsNow(): string[] {
  // Everything this needs is inside it: page.evaluate sends the function's text alone.
  /** The smallest type a widget on a slide may show at 1280×720: read from the back of a hall. */
  const MIN_WIDGET_PX = 24;

  /**
   * The text inside the slide's widgets drawn smaller than MIN_WIDGET_PX on screen: each element
   * that holds visible text of its own, by its font size on the stage (the size on screen at
   * 1280×720, where the stage's scale is 1; at other sizes the whole slide scales). SVG text is
   * sized by its viewBox, not by CSS px, and is left out; so is text for screen readers only.
   */
  function smallWidgetText(slide: Element): string[] {
    const out: string[] = [];
    for (const w of slide.querySelectorAll(".widget")) {
      for (const e of w.querySelectorAll("*")) {
        if (
          e instanceof SVGElement ||
          !e.checkVisibility({ visibilityProperty: true, opacityProperty: true })
        )
          continue;
        if (e.closest(".visually-hidden, .katex-mathml, svg")) continue;
        // KaTeX's struts and spacers hold a zero-width space: no text anyone reads.
        const own = [...e.childNodes].some(
          (n) => n.nodeType === Node.TEXT_NODE && /[^\s\u200b]/u.test(n.textContent ?? ""),
        );
        if (!own) continue;
        const r = e.getBoundingClientRect();
        if (r.width <= 1 || r.height <= 1) continue;
        const px = parseFloat(getComputedStyle(e).fontSize);
        if (px < MIN_WIDGET_PX - 0.05)
          out.push(
            `${w.id}: ${e.localName}.${e.classList.item(0) ?? ""} ${px.toFixed(1)} px "${e.textContent.trim().slice(0, 24)}"`,
          );
      }
    }
    return out;
  }

  const w = innerWidth;
  const h = innerHeight;
  const out: string[] = [];
  const doc = document.documentElement;
  if (doc.scrollHeight > h + 1) out.push(`page scrolls down (${doc.scrollHeight} > ${h} px)`);
  if (doc.scrollWidth > w + 1) out.push(`page scrolls sideways (${doc.scrollWidth} > ${w} px)`);
  const slide =
    document.querySelector<HTMLElement>(".slide.is-current") ??
    document.querySelector<HTMLElement>("section.lesson-section.is-current");
  if (!slide) return ["no current slide"];
  // The stage (main, scaled) when there is one; the screen in any case.
  const m = document.querySelector("main")?.getBoundingClientRect();
  const box = {
    left: Math.max(0, m?.left ?? 0),
    top: Math.max(0, m?.top ?? 0),
    right: Math.min(w, m?.right ?? w),
    bottom: Math.min(h, m?.bottom ?? h),
  };
  const seen = (e: Element): boolean =>
    e.checkVisibility({ visibilityProperty: true, opacityProperty: true });
  const name = (e: Element): string => {
    const text = e.textContent.replace(/\s+/gu, " ").trim().slice(0, 40);
    return `${e.localName}${e.id ? `#${e.id}` : ""}${e.classList[0] ? `.${e.classList[0]}` : ""} "${text}"`;
  };
  const outside: string[] = [];
  const scrolling: string[] = [];
  for (const e of slide.querySelectorAll("*")) {
    if (!seen(e)) continue;
    // Screen-reader text is a 1 px box whose content may lie anywhere; KaTeX draws a root
    // sign as an SVG 400em wide that its own box cuts to the formula: neither is seen.
    if (e.closest(".katex-mathml, .visually-hidden")) continue;
    const inFormula = e.closest(".katex") !== null;
    if (inFormula && (e instanceof SVGElement || e.closest(".hide-tail"))) continue;
    const r = e.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if (r.bottom > box.bottom + 1 || r.right > box.right + 1 || r.top < box.top - 1 || r.left < box.left - 1)
      outside.push(name(e));
    const s = getComputedStyle(e);
    if (e instanceof SVGElement && !(e instanceof SVGSVGElement)) continue;
    // Text for screen readers only (KaTeX's MathML, .visually-hidden) is a 1 px box on purpose.
    if (e.clientWidth <= 1 && e.clientHeight <= 1) continue;
    // Inside a formula KaTeX clips on purpose (struts, root signs); a formula too wide for
    // the slide shows on its .katex-display box, or off the slide, both checked.
    if (inFormula) continue;
    const boxed = (v: string): boolean => /auto|scroll|hidden|clip/u.test(v);
    // A KaTeX strut is taller than its line on purpose; what is cut is what matters.
    const overX = boxed(s.overflowX) && e.scrollWidth > e.clientWidth + 1;
    const overY = boxed(s.overflowY) && e.scrollHeight > e.clientHeight + 1;
    if (overX || overY)
      scrolling.push(`${name(e)} (${e.scrollWidth}×${e.scrollHeight} in ${e.clientWidth}×${e.clientHeight})`);
  }
  if (outside.length > 0)
    out.push(`${outside.length} visible elements off the slide: ${outside.slice(0, 3).join(", ")}`);
  if (scrolling.length > 0)
    out.push(`${scrolling.length} boxes scroll or clip: ${scrolling.slice(0, 3).join(", ")}`);
  const cut = [...slide.querySelectorAll("*")]
    .filter((e) => e.localName.includes("-") && seen(e))
    .filter((e) => {
      const r = e.getBoundingClientRect();
      return (
        r.top < box.top - 1 || r.left < box.left - 1 || r.bottom > box.bottom + 1 || r.right > box.right + 1
      );
    });
  if (cut.length > 0)
    out.push(`widget not wholly visible: ${cut.map((e) => e.id || e.localName).join(", ")}`);
  const small = smallWidgetText(slide);
  if (small.length > 0) out.push(`widget text under ${MIN_WIDGET_PX} px: ${small.slice(0, 3).join(", ")}`);
  return out;
}

/** The smallest text inside a widget on the slide now, in CSS px on the stage, or 0 without a widget. */
function smallestWidgetText(): { px: number; where: string } {
  const slide = document.querySelector(".slide.is-current");
  let px = 0;
  let where = "";
  for (const w of slide?.querySelectorAll(".widget") ?? []) {
    for (const e of w.querySelectorAll("*")) {
      if (e instanceof SVGElement || !e.checkVisibility({ visibilityProperty: true, opacityProperty: true }))
        continue;
      if (e.closest(".visually-hidden, .katex-mathml, svg")) continue;
      if (
        ![...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && (n.textContent ?? "").trim() !== "")
      )
        continue;
      const size = parseFloat(getComputedStyle(e).fontSize);
      if (px === 0 || size < px) {
        px = size;
        where = `${w.id} ${e.localName}.${e.classList.item(0) ?? ""}`;
      }
    }
  }
  return { px, where };
}

interface Where {
  readonly key: string;
  readonly position: string;
  readonly steps: string;
}

function whereNow(): Where {
  const position = document.querySelector(".deck-position")?.textContent ?? "";
  const stepsEl = document.querySelector<HTMLElement>(".deck-steps");
  const steps = stepsEl && !stepsEl.hidden ? stepsEl.textContent : "";
  const slide = document.querySelector(".slide.is-current, section.lesson-section.is-current");
  const text = slide?.textContent ?? "";
  return { key: `${location.hash}|${position}|${steps}|${scrollY}|${text.length}`, position, steps };
}

/** "Step 3 / 12" → true when all the slide's steps are taken (or it has none). */
function complete(steps: string): boolean {
  const m = /(\d+)\s*\/\s*(\d+)/u.exec(steps);
  return !m || m[1] === m[2];
}

interface Run {
  readonly steps: number;
  /** What did not fit, by screen ("1024×768"). */
  readonly failures: Map<string, string[]>;
  readonly last: string;
}

const label = (size: (typeof SIZES)[number]): string => `${size.width}×${size.height}`;

/** Two frames: the stage's scale and a step are drawn by then (motion is reduced). */
async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/**
 * Waits (up to 10 s) until the current slide's widgets are defined and ready and each 3D view
 * on it has drawn once (its frame record): a step taken before that is not the slide the room sees.
 */
async function widgetsDrawn(page: Page): Promise<void> {
  await page
    .waitForFunction(
      () => {
        const slide = document.querySelector(".slide.is-current");
        if (!slide) return true;
        const ready = [...slide.querySelectorAll("*")].every(
          (e) =>
            !e.localName.includes("-") ||
            e.getClientRects().length === 0 ||
            (customElements.get(e.localName) && e.classList.contains("widget-ready")),
        );
        if (!ready) return false;
        const drawn = (window.rotationsFrames?.entries() ?? []).map((e) => e.name);
        return [...slide.querySelectorAll<HTMLCanvasElement>(".scene-canvas:not([hidden])")].every((c) => {
          if (c.getBoundingClientRect().width === 0) return true;
          let host: Element | null = c.parentElement;
          while (host && !host.localName.includes("-")) host = host.parentElement;
          const name = host?.localName ?? "";
          return drawn.some((n) => n === `frame:${name}` || n.startsWith(`frame:${name}-`));
        });
      },
      undefined,
      { timeout: 10_000, polling: 50 },
    )
    .catch(() => undefined);
}

/**
 * Presses PageDown until the end of the lesson. Each step is looked at on every screen in
 * turn, the window resized between: the lecture's state is the same, only the screen differs,
 * as when a laptop is plugged into another projector.
 */
async function stepThrough(page: Page, lesson: string): Promise<Run> {
  let steps = 0;
  let still = 0;
  const failures = new Map<string, string[]>(SIZES.map((size) => [label(size), []]));
  let where = await page.evaluate(whereNow);
  for (let press = 0; press < MAX_PRESSES && still < STILL; press++) {
    if (still === 0) {
      steps++;
      for (const size of SIZES) {
        await page.setViewportSize(size);
        await frames(page);
        const problems = await page.evaluate(problemsNow);
        if (problems.length > 0)
          failures
            .get(label(size))
            ?.push(`step ${steps} (${where.key.split("|")[0]}, ${where.steps}): ${problems.join("; ")}`);
        if (size.width === 1280) {
          const small = await page.evaluate(smallestWidgetText);
          if (small.px > 0 && (smallest.px === 0 || small.px < smallest.px)) smallest = small;
        }
        if (size.width === 1280 && complete(where.steps)) {
          const slide = where.position.split("/")[0]?.trim().padStart(2, "0") ?? String(steps);
          const colours = saveScreenshot(
            await page.screenshot(),
            `deck-${lesson.replace(/^lessons\/|\.html$/gu, "")}-${slide}.png`,
          );
          // A blank frame is the commonest way a page breaks in a browser and nowhere else.
          if (colours <= 2)
            failures
              .get(label(size))
              ?.push(`step ${steps}: the slide's picture is blank (${colours} colours)`);
        }
      }
      await page.setViewportSize(SIZES[1]);
    }
    await page.keyboard.press("PageDown");
    await frames(page);
    await widgetsDrawn(page);
    const next = await page.evaluate(whereNow);
    still = next.key === where.key ? still + 1 : 0;
    where = next;
  }
  return { steps, failures, last: where.position };
}

const totals = new Map<string, { steps: number; failing: number }>();
/** For the record (issue 14 asks for it): the smallest widget text on any slide at 1280×720. */
let smallest = { px: 0, where: "" };

afterAll(() => {
  for (const [size, t] of totals) console.log(`deck-fit: ${size}: ${t.failing} of ${t.steps} steps overflow`);
  console.log(
    `deck-fit: smallest text in a widget on a slide at 1280×720: ${smallest.px} px (${smallest.where})`,
  );
});

/** The fit test of the lessons `which` keeps (two files share the lessons, one per worker). */
export function fitLessons(which: (path: string) => boolean): void {
  describe(`every slide step fits at ${SIZES.map(label).join(", ")}`, () => {
    let open: Watched | undefined;
    afterAll(async () => {
      await open?.close();
    });
    it.each(lessonPages().filter(which))("%s", async (lesson) => {
      open ??= await openContext({ viewport: SIZES[1], reducedMotion: "reduce" });
      const page = open.page;
      await page.setViewportSize(SIZES[1]);
      await gotoReady(page, withQuery(lesson, "present"));
      const run = await stepThrough(page, lesson);
      for (const [size, failing] of run.failures) {
        const t = totals.get(size) ?? { steps: 0, failing: 0 };
        totals.set(size, { steps: t.steps + run.steps, failing: t.failing + failing.length });
      }
      const [n, total] = run.last.split("/").map((x) => x.trim());
      console.log(`deck-fit: ${lesson}: ${total ?? "?"} slides, ${run.steps} steps`);
      expect(n, `the presses reached the last slide (${run.last})`).toBe(total);
      const report = [...run.failures].flatMap(([size, failing]) =>
        failing.length > 0 ? [`${size}: ${failing.length} of ${run.steps} steps do not fit`, ...failing] : [],
      );
      expect(report, `${lesson}: every step fits on every screen`).toEqual([]);
      expect(open.errors()).toEqual([]);
      open.clear();
    });
  });
}

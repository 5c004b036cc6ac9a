/**
 * Facts every built page must hold, checked on each .html file the build produced: it loads
 * cleanly and self-contained, its formulas render accessibly, its canvases draw, and the
 * keyboard reaches all of its controls.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { gotoSettled, openContext, undefinedElementTexts, type Watched } from "./support/browser";
import { isBuilt, NOT_BUILT } from "./support/site";
import { decodePng, distinctColours } from "./support/png";
import { saveScreenshot, screenshotName } from "./support/screenshots";

const pages = inject("pages");

// One load per page, shared by its tests in the order written: the first asserts the load
// itself, and the later ones (scrolling, pressing Tab) act on the page it left. The
// screenshot in test-results/screenshots/ is taken straight after the load, before any of them.
describe.each(pages)("%s", (path) => {
  let open: Watched;
  let loaded: string[];
  let colours: number;
  beforeAll(async () => {
    open = await openContext({ viewport: { width: 1280, height: 800 } });
    await gotoSettled(open.page, path);
    loaded = open.problems();
    colours = saveScreenshot(await open.page.screenshot(), screenshotName(path, "1280x800"));
  });
  afterAll(async () => {
    await open.close();
  });

  it("at 1280×800 shows something (its screenshot in test-results/screenshots/)", () => {
    expect(colours, "distinct colours").toBeGreaterThan(2);
  });

  it("loads with no console error, no page error and no request outside the site", () => {
    expect(loaded).toEqual([]);
  });

  it("defines every built widget on it, and each widget not built yet says so", async () => {
    const undefinedOnes = await undefinedElementTexts(open.page);
    expect(
      undefinedOnes.filter((u) => isBuilt(u.name)).map((u) => u.name),
      "built widgets not loaded",
    ).toEqual([]);
    for (const u of undefinedOnes) expect(u.text, `<${u.name}> explains itself`).toMatch(NOT_BUILT);
  });

  it("renders every formula, each with MathML for screen readers and KaTeX's CSS and fonts", async () => {
    const report = await open.page.evaluate(() => {
      const all = [...document.querySelectorAll(".katex")];
      const describe = (e: Element) => e.textContent.slice(0, 60);
      const fonts = [...document.fonts].filter((f) => f.family.replace(/["']/g, "").startsWith("KaTeX"));
      return {
        count: all.length,
        errors: [...document.querySelectorAll(".katex-error")].map(
          (e) => `${e.getAttribute("title") ?? ""} in ${describe(e)}`,
        ),
        withoutMathml: all.filter((e) => !e.querySelector(".katex-mathml math")).map(describe),
        // Without KaTeX's CSS the MathML shows next to the HTML rendering: every formula twice.
        mathmlShown: all
          .map((e) => e.querySelector(".katex-mathml"))
          .filter((m): m is Element => m !== null && getComputedStyle(m).position !== "absolute")
          .map((m) => describe(m.parentElement ?? m)),
        fontsFailed: fonts.filter((f) => f.status === "error").map((f) => f.family),
        fontsLoaded: fonts.filter((f) => f.status === "loaded").length,
      };
    });
    expect(report.errors, "formulas KaTeX could not render").toEqual([]);
    expect(report.withoutMathml, "formulas without MathML").toEqual([]);
    expect(report.mathmlShown, "formulas whose MathML copy is visible (KaTeX CSS missing)").toEqual([]);
    expect(report.fontsFailed, "KaTeX fonts that failed to load").toEqual([]);
    if (report.count > 0) expect(report.fontsLoaded, "KaTeX fonts loaded").toBeGreaterThan(0);
  });

  it("draws something in every canvas (not all one colour)", async () => {
    const { page } = open;
    const canvases = page.locator("canvas");
    const blank: string[] = [];
    for (let i = 0; i < (await canvases.count()); i++) {
      const canvas = canvases.nth(i);
      const visible = await canvas.evaluate(
        (c) => c.checkVisibility({ visibilityProperty: true }) && c.clientWidth > 0 && c.clientHeight > 0,
      );
      // A canvas in a closed dialog or a hidden part of the page draws nothing to see.
      if (!visible) continue;
      await canvas.scrollIntoViewIfNeeded();
      const label = await canvas.evaluate((c: HTMLCanvasElement, n) => {
        const host = c.closest("[id]");
        return `canvas #${n} ${c.width}×${c.height} in ${host ? `#${host.id}` : "the page"}`;
      }, i);
      // Widgets may draw on the next frame, or once they come into view: give them 10 s.
      let colours = 0;
      for (const deadline = Date.now() + 10_000; Date.now() < deadline;) {
        colours = distinctColours(decodePng(await canvas.screenshot({ animations: "disabled" })), 2);
        if (colours > 1) break;
        await page.waitForTimeout(500);
      }
      if (colours <= 1) blank.push(label);
    }
    expect(blank, "canvases that show a single colour").toEqual([]);
  });

  it("lets the keyboard reach every visible, enabled control with Tab", async () => {
    const { page } = open;
    await page.evaluate(() => {
      window.scrollTo(0, 0);
    });
    const count = await page.evaluate(() => {
      const selector = [
        "a[href]",
        "area[href]",
        "button",
        "input:not([type=hidden])",
        "select",
        "textarea",
        "iframe",
        "summary",
        "[tabindex]",
        "[contenteditable='']",
        "[contenteditable='true']",
        "audio[controls]",
        "video[controls]",
      ].join(",");
      const found: Element[] = [];
      const walk = (root: Document | ShadowRoot): void => {
        for (const el of root.querySelectorAll("*")) {
          if (el.matches(selector)) found.push(el);
          if (el.shadowRoot) walk(el.shadowRoot);
        }
      };
      walk(document);
      const reachable = found.filter((el): el is HTMLElement => {
        if (!(el instanceof HTMLElement)) return false;
        if (el.matches(":disabled") || el.tabIndex < 0 || el.closest("[inert]")) return false;
        return el.checkVisibility({ visibilityProperty: true });
      });
      const w = window as unknown as { __e2eTargets: HTMLElement[]; __e2eSeen: Set<HTMLElement> };
      w.__e2eTargets = reachable;
      w.__e2eSeen = new Set();
      return reachable.length;
    });
    // Start from the top of the document, as a keyboard user arriving on the page does.
    await page.evaluate(() => {
      (document.activeElement as HTMLElement | null)?.blur();
    });
    const presses = count + 10;
    for (let i = 0; i < presses; i++) {
      await page.keyboard.press("Tab");
      const done = await page.evaluate(() => {
        const w = window as unknown as { __e2eTargets: HTMLElement[]; __e2eSeen: Set<Element> };
        let a: Element | null = document.activeElement;
        while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
        if (a) w.__e2eSeen.add(a);
        const radioGroups = new Set(
          [...w.__e2eSeen]
            .filter((e) => e instanceof HTMLInputElement && e.type === "radio")
            .map((e) => (e as HTMLInputElement).name),
        );
        return w.__e2eTargets.every(
          (t) =>
            w.__e2eSeen.has(t) ||
            (t instanceof HTMLInputElement && t.type === "radio" && radioGroups.has(t.name)),
        );
      });
      if (done) break;
    }
    const missed = await page.evaluate(() => {
      const w = window as unknown as { __e2eTargets: HTMLElement[]; __e2eSeen: Set<Element> };
      // Tab stops at one radio button of a group; the arrow keys choose within it.
      const radioGroups = new Set(
        [...w.__e2eSeen]
          .filter((e) => e instanceof HTMLInputElement && e.type === "radio")
          .map((e) => (e as HTMLInputElement).name),
      );
      return w.__e2eTargets
        .filter((t) => !w.__e2eSeen.has(t))
        .filter((t) => !(t instanceof HTMLInputElement && t.type === "radio" && radioGroups.has(t.name)))
        .map((t) => t.outerHTML.replace(/\s+/g, " ").slice(0, 120));
    });
    expect(count, "focusable controls found").toBeGreaterThan(0);
    expect(missed, `controls Tab never reached (of ${count})`).toEqual([]);
  });

  it("stays free of errors while it is used (scrolled, tabbed through)", () => {
    expect(open.problems().filter((p) => !loaded.includes(p))).toEqual([]);
  });
});

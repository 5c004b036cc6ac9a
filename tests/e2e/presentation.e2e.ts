/**
 * Presentation mode (the deck) and the presenter view, on the algebra lesson: the keys a
 * lecturer and a clicker send, the stage's scale, the step counter, the overview, and the
 * second window that follows the projected one and takes the same steps.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import { openContext, site, type Watched } from "./support/browser";
import {
  ALGEBRA_LESSON,
  currentSectionHasSteps,
  requirePage,
  sectionState,
  visibleText,
  withQuery,
} from "./support/site";
import { gotoReady } from "./support/settle";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

async function present(query = "present"): Promise<Page> {
  open = await openContext();
  await gotoReady(open.page, withQuery(requirePage(ALGEBRA_LESSON), query));
  return open.page;
}

async function currentIndex(page: Page): Promise<number> {
  const s = await sectionState(page);
  expect(s.currentSlides, "exactly one current slide").toHaveLength(1);
  expect(s.current, "exactly one current section").toHaveLength(1);
  return s.slides.indexOf(s.currentSlides[0]!);
}

/**
 * Presses `key` and expects the slide to move by `by`. A widget with steps may take a few
 * presses first (that is its contract); a section without one must move on the first press.
 */
async function pressAndExpectMove(page: Page, key: string, by: 1 | -1): Promise<void> {
  const before = await currentIndex(page);
  const stepping = await currentSectionHasSteps(page);
  let after = before;
  for (let i = 0; i < (stepping ? 30 : 1) && after === before; i++) {
    await page.keyboard.press(key);
    after = await currentIndex(page);
  }
  expect(after - before, `${key} from slide ${before}`).toBe(by);
  const s = await sectionState(page);
  expect(s.shownSlides, `${key}: only the current slide is shown`).toEqual(s.currentSlides);
  expect(s.shown, `${key}: only its section is shown`).toEqual(s.current);
  expect(s.hash, `${key}: the hash names the current slide`).toBe(`#${s.currentSlides[0]!}`);
  expect(s.position, `${key}: the corner counts the slides`).toBe(`${after + 1} / ${s.slides.length}`);
}

describe(`presentation mode on ${ALGEBRA_LESSON}`, () => {
  // One load for three facts that read or drive the same page in turn (formerly three tests:
  // "?present shows one section at a time, the first, marked is-current", "→, PageDown and
  // space go forward; ← and PageUp go back", "B blanks the screen").
  it("?present shows one slide at a time, the first, marked is-current; →, PageDown and space go forward, ← and PageUp back; B blanks the screen", async () => {
    const page = await present();
    const s = await sectionState(page);
    expect(s.presenting).toBe(true);
    expect(s.slides.length, "a lesson with several slides").toBeGreaterThan(3);
    expect(s.currentSlides).toEqual([s.slides[0]]);
    expect(s.shownSlides).toEqual([s.slides[0]]);
    expect(s.current).toEqual([s.ids[0]]);
    expect(open?.errors()).toEqual([]);

    await pressAndExpectMove(page, "ArrowRight", 1);
    await pressAndExpectMove(page, "PageDown", 1);
    await pressAndExpectMove(page, "Space", 1);
    await pressAndExpectMove(page, "ArrowLeft", -1);
    await pressAndExpectMove(page, "PageUp", -1);
    expect(open?.errors()).toEqual([]);

    expect((await sectionState(page)).blanked, "blanked before B").toBe(false);
    await page.keyboard.press("b");
    expect((await sectionState(page)).blanked, "blanked after B").toBe(true);
    expect((await sectionState(page)).presenting).toBe(true);
  });

  it("PageDown moves on while a range slider has focus, and → is left to the slider", async () => {
    const page = await present();
    await pressAndExpectMove(page, "ArrowRight", 1);
    const injected = await page.evaluate(() => {
      const section = document.querySelector(".slide.is-current")!;
      if (section.querySelector("input[type=range]")) return false;
      // No widget of this section has a slider (yet): a plain one stands in for it, since
      // the rule is about what has focus, not about which widget owns it.
      const slider = document.createElement("input");
      slider.type = "range";
      slider.min = "0";
      slider.max = "100";
      slider.value = "50";
      slider.setAttribute("aria-label", "test slider");
      section.append(slider);
      return true;
    });
    const slider = page.locator(".slide.is-current input[type=range]").first();
    await slider.focus();
    const index = await currentIndex(page);
    const value = await slider.inputValue();
    await page.keyboard.press("ArrowRight");
    expect(await currentIndex(page), "→ on a slider stays on the slide").toBe(index);
    expect(await slider.inputValue(), "→ moved the slider").not.toBe(value);
    await page.keyboard.press("PageDown");
    expect(await currentIndex(page), `PageDown on a slider (injected: ${injected})`).toBe(index + 1);
  });

  it("Esc leaves presentation mode and shows every section and slide again", async () => {
    const page = await present();
    await pressAndExpectMove(page, "ArrowRight", 1);
    await page.keyboard.press("Escape");
    const s = await sectionState(page);
    expect(s.presenting).toBe(false);
    expect(s.current).toEqual([]);
    expect(s.currentSlides).toEqual([]);
    expect(s.shown).toEqual(s.ids);
    expect(s.shownSlides).toEqual(s.slides);
  });

  it("the slide is one 1280×720 stage scaled to the screen: 0.8 and letterboxed at 1024×768, 1.5 at 1920×1080", async () => {
    const page = await present();
    const stage = () =>
      page.evaluate(() => {
        const r = document.querySelector("main")!.getBoundingClientRect();
        return [r.left, r.top, r.width, r.height].map((v) => Math.round(v));
      });
    expect(await stage()).toEqual([0, 40, 1280, 720]);
    await page.setViewportSize({ width: 1024, height: 768 });
    await expect.poll(stage).toEqual([0, 96, 1024, 576]);
    await page.setViewportSize({ width: 1920, height: 1080 });
    await expect.poll(stage).toEqual([0, 0, 1920, 1080]);
    // The layout inside is the authored one whatever the screen: the same line breaks.
    const width = await page.evaluate(() => document.querySelector(".slide.is-current h1")!.clientWidth);
    await page.setViewportSize({ width: 1024, height: 768 });
    await expect
      .poll(() => page.evaluate(() => document.querySelector(".slide.is-current h1")!.clientWidth))
      .toBe(width);
  });

  it("O shows every slide in a grid: the current one marked and focused, arrows move, Enter goes there, Esc closes", async () => {
    const page = await present();
    await pressAndExpectMove(page, "PageDown", 1);
    const s = await sectionState(page);
    await page.keyboard.press("o");
    const cards = page.locator("#deck-overview[open] .deck-overview-card");
    await expect.poll(() => cards.count()).toBe(s.slides.length);
    expect(await page.locator('.deck-overview-card[aria-current="true"]').count()).toBe(1);
    expect(
      await page.evaluate(() => document.activeElement?.querySelector(".deck-overview-number")?.textContent),
    ).toBe("2");
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("Enter");
    expect(await page.locator("#deck-overview").count(), "Enter closed the overview").toBe(0);
    expect(await currentIndex(page), "Enter went to the focused card's slide").toBe(3);
    await page.keyboard.press("o");
    await page.waitForSelector("#deck-overview[open]");
    await page.keyboard.press("Escape");
    expect(await page.locator("#deck-overview").count(), "Esc closed the overview").toBe(0);
    expect((await sectionState(page)).presenting, "Esc in the overview stays in the deck").toBe(true);
    expect(open?.errors()).toEqual([]);
  });

  it("P on the page enters presentation mode", async () => {
    open = await openContext();
    await gotoReady(open.page, requirePage(ALGEBRA_LESSON));
    expect((await sectionState(open.page)).presenting).toBe(false);
    await open.page.keyboard.press("p");
    const s = await sectionState(open.page);
    expect(s.presenting).toBe(true);
    expect(s.shown).toHaveLength(1);
  });

  it("letter keys typed into a text field are text, not commands", async () => {
    const page = await present();
    const injected = await page.evaluate(() => {
      const section = document.querySelector(".slide.is-current")!;
      if (section.querySelector("input[type=text], input:not([type]), textarea")) return false;
      // The first section has no widget with a text field: a plain field stands in for one.
      const field = document.createElement("input");
      field.type = "text";
      field.setAttribute("aria-label", "test field");
      section.append(field);
      return true;
    });
    const field = page.locator(".slide.is-current :is(input[type=text], input:not([type]), textarea)");
    await field.first().focus();
    await field.first().fill("");
    await page.keyboard.type("bpfs.");
    const s = await sectionState(page);
    expect(s.blanked, `b blanked the screen (field injected: ${injected})`).toBe(false);
    expect(s.presenting, "p left presentation").toBe(true);
    expect(open?.context.pages(), "s opened the presenter view").toHaveLength(1);
    expect(await field.first().inputValue()).toBe("bpfs.");
  });
});

describe(`the presenter view (?presenter) of ${ALGEBRA_LESSON}`, () => {
  async function presenterFacts(presenter: Page, projector: Page) {
    const s = await sectionState(projector);
    const id = s.currentSlides[0]!;
    const next = s.slides[s.slides.indexOf(id) + 1];
    const expected = await projector.evaluate(
      ({ id, next }) => {
        const slide = (slideId: string) =>
          document.querySelector(`.slide[data-slide="${CSS.escape(slideId)}"]`);
        const notes = slide(id)?.querySelector(":scope > .notes");
        const texts: string[] = [];
        if (notes) {
          const clone = notes.cloneNode(true) as Element;
          for (const k of clone.querySelectorAll(".katex")) k.replaceWith(" ");
          const walker = document.createTreeWalker(clone, NodeFilter.SHOW_TEXT);
          for (let n = walker.nextNode(); n; n = walker.nextNode())
            texts.push((n.textContent ?? "").replace(/\s+/g, " ").trim());
        }
        // The longest plain run of the notes: a formula would read differently on screen.
        const snippet = texts.sort((a, b) => b.length - a.length)[0]?.slice(0, 50) ?? "";
        const section = next ? slide(next)?.closest<HTMLElement>("section.lesson-section") : null;
        return { snippet, nextTitle: section?.dataset.title ?? "" };
      },
      { id, next },
    );
    return {
      id,
      ...expected,
      presenterState: await sectionState(presenter),
      presenterText: await visibleText(presenter),
    };
  }

  it("follows the projected window, and leads it, over BroadcastChannel", async () => {
    open = await openContext();
    const projector = open.page;
    const path = requirePage(ALGEBRA_LESSON);
    await gotoReady(projector, withQuery(path, "present"));
    const presenter = await open.context.newPage();
    await gotoReady(presenter, withQuery(path, "presenter"));

    // Along the lesson from the projector, checking the presenter after each move.
    for (let i = 0; i < 3; i++) {
      await pressAndExpectMove(projector, "ArrowRight", 1);
      const want = (await sectionState(projector)).currentSlides[0]!;
      await presenter
        .waitForFunction((id) => location.hash === `#${id}`, want, { timeout: 5000 })
        .catch(() => undefined);
      const f = await presenterFacts(presenter, projector);
      expect(f.presenterState.hash, "presenter's slide").toBe(`#${f.id}`);
      if (f.snippet) expect(f.presenterText, "presenter shows the notes").toContain(f.snippet);
      if (f.nextTitle) expect(f.presenterText, "presenter shows the next title").toContain(f.nextTitle);
    }

    // And back: a move made in the presenter view moves the projector.
    const before = (await sectionState(projector)).currentSlides[0]!;
    await presenter.bringToFront();
    await presenter.keyboard.press("PageDown");
    await projector
      .waitForFunction((id) => location.hash !== `#${id}`, before, { timeout: 5000 })
      .catch(() => undefined);
    const s = await sectionState(projector);
    expect(
      s.slides.indexOf(s.currentSlides[0]!) - s.slides.indexOf(before),
      "projector followed the presenter",
    ).toBe(1);
    expect((await sectionState(presenter)).hash).toBe(s.hash);
    expect(open.errors()).toEqual([]);
  });
});

describe("the presenter view's Next on a slide with steps", () => {
  it("takes exactly the steps PageDown takes, and both windows show the same step counter", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const projector = open.page;
    const path = requirePage("lessons/07-interpolation.html");
    const slideOf = (id: string) =>
      projector.evaluate(
        (id) => document.getElementById(id)?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
        id,
      );
    await gotoReady(projector, withQuery(path, "present"));
    const slide = await slideOf("slerp-quarter");
    expect(slide, "the slerp widget is on a slide").not.toBe("");
    await gotoReady(projector, `${withQuery(path, "present")}#${slide}`);
    const presenter = await open.context.newPage();
    await gotoReady(presenter, `${withQuery(path, "presenter")}#${slide}`);
    const counter = (page: Page, selector: string) =>
      page.evaluate((sel) => {
        const e = document.querySelector<HTMLElement>(sel);
        return e && !e.hidden ? e.textContent : "";
      }, selector);
    await expect.poll(() => counter(projector, ".deck-steps")).toMatch(/^Step \d+ \/ \d+$/u);
    // The widget starts where the lesson put it (t = ¼ is a step already taken).
    const [start, total] = /(\d+) \/ (\d+)/u
      .exec(await counter(projector, ".deck-steps"))!
      .slice(1)
      .map(Number) as [number, number];
    expect(total - start, "the slide has steps left to take").toBeGreaterThan(1);
    await expect.poll(() => counter(presenter, ".presenter-steps")).toBe(`Step ${start} / ${total}`);
    await presenter.bringToFront();
    for (let at = start + 1; at <= total; at++) {
      await presenter.keyboard.press("PageDown");
      await expect
        .poll(() => counter(projector, ".deck-steps"), { timeout: 5000 })
        .toBe(`Step ${at} / ${total}`);
      await expect
        .poll(() => counter(presenter, ".presenter-steps"), { timeout: 5000 })
        .toBe(`Step ${at} / ${total}`);
      expect((await sectionState(projector)).currentSlides, "the steps stay on the slide").toEqual([slide]);
    }
    // All steps taken: the next press is the next slide, in both windows.
    await presenter.click(".presenter-next-button");
    await expect
      .poll(async () => (await sectionState(projector)).currentSlides[0], { timeout: 5000 })
      .not.toBe(slide);
    await expect
      .poll(async () => (await sectionState(presenter)).hash)
      .toBe((await sectionState(projector)).hash);
    // The presenter's window is laid out to fit: nothing of the slide under the panel, nothing scrolls.
    const fits = await presenter.evaluate(() => {
      const main = document.querySelector("main")!.getBoundingClientRect();
      const panel = document.querySelector(".presenter-panel")!.getBoundingClientRect();
      const doc = document.documentElement;
      return (
        main.right <= panel.left + 1 && main.bottom <= innerHeight && doc.scrollHeight <= innerHeight + 1
      );
    });
    expect(fits, "the presenter view fits its window").toBe(true);
    expect(open.errors()).toEqual([]);
  });
});

describe("a 3D view on a slide scaled up", () => {
  it("is drawn at its size on screen, not blown up from its layout size, and again when the window changes", async () => {
    open = await openContext({ viewport: { width: 1920, height: 1080 }, reducedMotion: "reduce" });
    const { page } = open;
    const path = requirePage("lessons/07-interpolation.html");
    await page.goto(site(withQuery(path, "present")), { waitUntil: "load" });
    const slide = await page.evaluate(
      () => document.getElementById("slerp-quarter")?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
    );
    await gotoReady(page, `${withQuery(path, "present")}#${slide}`);
    const ratio = () =>
      page.evaluate(() => {
        const c = [
          ...document.querySelectorAll<HTMLCanvasElement>(".slide.is-current canvas.scene-canvas"),
        ].find((x) => x.clientWidth > 0);
        return c ? Math.round((c.width / c.clientWidth) * 100) / 100 : 0;
      });
    await expect.poll(ratio).toBe(1.5);
    await page.setViewportSize({ width: 1280, height: 720 });
    await expect.poll(ratio).toBe(1);
    expect(open.errors()).toEqual([]);
  });
});

describe("a widget's state between the deck and the reading view", () => {
  it("is the URL's: stepped on its slide, it is the same after Esc, after another slide, and in a deck opened from the URL", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    const path = requirePage("lessons/07-interpolation.html");
    await gotoReady(page, withQuery(path, "present"));
    const slide = await page.evaluate(
      () => document.getElementById("slerp-quarter")?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
    );
    await gotoReady(page, `${withQuery(path, "present")}#${slide}`);
    const t = () => page.evaluate(() => new URLSearchParams(location.search).get("slerp-quarter.t"));
    // The widget's readout of its state: what slerp gives at its t (the rest of its text,
    // a measurement that runs when its panel is scrolled to, may change on its own).
    const text = (w: Element) => /slerp\(t\) = \([^)]*\)/u.exec(w.textContent)?.[0] ?? "";
    const readout = () => page.locator("#slerp-quarter").evaluate(text);
    await page.keyboard.press("PageDown");
    await expect.poll(t, { message: "the step is in the URL" }).not.toBeNull();
    const stepped = await t();
    const shown = await readout();
    // To another slide and back (by link: the clicker's PageUp would step the widget back first).
    await page.evaluate(() => (location.hash = "#intro"));
    await expect.poll(async () => (await sectionState(page)).currentSlides).toEqual(["intro"]);
    await page.evaluate((id) => (location.hash = `#${id}`), slide);
    await expect.poll(async () => (await sectionState(page)).currentSlides).toEqual([slide]);
    expect(await t()).toBe(stepped);
    expect(await readout()).toBe(shown);
    await page.keyboard.press("Escape");
    expect((await sectionState(page)).presenting).toBe(false);
    expect(await t(), "the reading view keeps the state").toBe(stepped);
    expect(await readout(), "and shows it").toBe(shown);
    // A deck opened from that URL (the lecturer's link, a reload) starts there.
    const url = page.url().replace(/#.*$/u, "");
    const again = await open.context.newPage();
    await again.goto(`${url}${url.includes("present") ? "" : "&present"}#${slide}`, { waitUntil: "load" });
    await again.waitForSelector("#slerp-quarter.widget-ready");
    expect(await again.evaluate(() => new URLSearchParams(location.search).get("slerp-quarter.t"))).toBe(
      stepped,
    );
    expect(await again.locator("#slerp-quarter").evaluate(text)).toBe(shown);
    expect(open.errors()).toEqual([]);
  });
});

describe("a press while the slide's demo is loading", () => {
  it("waits for the demo instead of skipping its steps unseen", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    // A slow network (a lecture hall's Wi-Fi): the slerp widget's module takes 2 s to arrive.
    await page.route("**/assets/slerp-sphere-*.js", async (route) => {
      await new Promise((r) => setTimeout(r, 2000));
      await route.continue();
    });
    const path = requirePage("lessons/07-interpolation.html");
    await page.goto(site(withQuery(path, "present")), { waitUntil: "load" });
    const slide = await page.evaluate(
      () => document.getElementById("slerp-quarter")?.closest<HTMLElement>(".slide")?.dataset.slide ?? "",
    );
    await page.evaluate((id) => (location.hash = `#${id}`), slide);
    await expect.poll(async () => (await sectionState(page)).currentSlides).toEqual([slide]);
    expect(await page.locator("#slerp-quarter.widget-ready").count(), "the module is still on its way").toBe(
      0,
    );
    await page.keyboard.press("PageDown");
    expect((await sectionState(page)).currentSlides, "the press did not leave the slide").toEqual([slide]);
    await page.waitForSelector("#slerp-quarter.widget-ready");
    const before = (await sectionState(page)).steps;
    expect(before).toMatch(/^Step \d+ \/ \d+$/u);
    await page.keyboard.press("PageDown");
    await expect.poll(async () => (await sectionState(page)).steps).not.toBe(before);
    expect((await sectionState(page)).currentSlides, "the next press is the widget's step").toEqual([slide]);
    expect(open.errors()).toEqual([]);
  });
});

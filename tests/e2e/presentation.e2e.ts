/**
 * Presentation mode and the presenter view, on the algebra lesson: the keys a lecturer and a
 * clicker send, and the second window that follows the projected one.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import { openContext, type Watched } from "./support/browser";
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
  expect(s.current, "exactly one current section").toHaveLength(1);
  return s.ids.indexOf(s.current[0]!);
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
  expect(after - before, `${key} from section ${before}`).toBe(by);
  const s = await sectionState(page);
  expect(s.shown, `${key}: only the current section is shown`).toEqual(s.current);
  expect(s.hash, `${key}: the hash names the current section`).toBe(`#${s.current[0]!}`);
}

describe(`presentation mode on ${ALGEBRA_LESSON}`, () => {
  // One load for three facts that read or drive the same page in turn (formerly three tests:
  // "?present shows one section at a time, the first, marked is-current", "→, PageDown and
  // space go forward; ← and PageUp go back", "B blanks the screen").
  it("?present shows one section at a time, the first, marked is-current; →, PageDown and space go forward, ← and PageUp back; B blanks the screen", async () => {
    const page = await present();
    const s = await sectionState(page);
    expect(s.presenting).toBe(true);
    expect(s.ids.length, "a lesson with several sections").toBeGreaterThan(3);
    expect(s.current).toEqual([s.ids[0]]);
    expect(s.shown).toEqual([s.ids[0]]);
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
      const section = document.querySelector("section.lesson-section.is-current")!;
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
    const slider = page.locator("section.lesson-section.is-current input[type=range]").first();
    await slider.focus();
    const index = await currentIndex(page);
    const value = await slider.inputValue();
    await page.keyboard.press("ArrowRight");
    expect(await currentIndex(page), "→ on a slider stays on the slide").toBe(index);
    expect(await slider.inputValue(), "→ moved the slider").not.toBe(value);
    await page.keyboard.press("PageDown");
    expect(await currentIndex(page), `PageDown on a slider (injected: ${injected})`).toBe(index + 1);
  });

  it("Esc leaves presentation mode and shows every section again", async () => {
    const page = await present();
    await pressAndExpectMove(page, "ArrowRight", 1);
    await page.keyboard.press("Escape");
    const s = await sectionState(page);
    expect(s.presenting).toBe(false);
    expect(s.current).toEqual([]);
    expect(s.shown).toEqual(s.ids);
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
      const section = document.querySelector("section.lesson-section.is-current")!;
      if (section.querySelector("input[type=text], input:not([type]), textarea")) return false;
      // The first section has no widget with a text field: a plain field stands in for one.
      const field = document.createElement("input");
      field.type = "text";
      field.setAttribute("aria-label", "test field");
      section.append(field);
      return true;
    });
    const field = page.locator(
      "section.lesson-section.is-current :is(input[type=text], input:not([type]), textarea)",
    );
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
    const id = s.current[0]!;
    const next = s.ids[s.ids.indexOf(id) + 1];
    const expected = await projector.evaluate(
      ({ id, next }) => {
        const notes = document.querySelector(`section#${CSS.escape(id)} .notes`);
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
        const h = next ? document.querySelector(`section#${CSS.escape(next)} :is(h1, h2)`) : null;
        return { snippet, nextTitle: h?.textContent.replace(/\s+/g, " ").trim() ?? "" };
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
      const want = (await sectionState(projector)).current[0]!;
      await presenter
        .waitForFunction((id) => location.hash === `#${id}`, want, { timeout: 5000 })
        .catch(() => undefined);
      const f = await presenterFacts(presenter, projector);
      expect(f.presenterState.hash, "presenter's section").toBe(`#${f.id}`);
      if (f.snippet) expect(f.presenterText, "presenter shows the notes").toContain(f.snippet);
      if (f.nextTitle) expect(f.presenterText, "presenter shows the next title").toContain(f.nextTitle);
    }

    // And back: a move made in the presenter view moves the projector.
    const before = (await sectionState(projector)).current[0]!;
    await presenter.bringToFront();
    await presenter.keyboard.press("PageDown");
    await projector
      .waitForFunction((id) => location.hash !== `#${id}`, before, { timeout: 5000 })
      .catch(() => undefined);
    const s = await sectionState(projector);
    expect(s.ids.indexOf(s.current[0]!) - s.ids.indexOf(before), "projector followed the presenter").toBe(1);
    expect((await sectionState(presenter)).hash).toBe(s.hash);
    expect(open.errors()).toEqual([]);
  });
});

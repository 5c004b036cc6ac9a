/**
 * What every 3D widget must do, said once and run over every widget with `needs3d: true` in
 * the schema, each where the first lesson places it: it draws; it draws nothing while idle;
 * bad input (typed, or in the URL) keeps its state and says why in words; a lost WebGL
 * context is said in words, the readouts go on, and the picture comes back when the context
 * does; it frees its context when it leaves the page; and without WebGL it says so and its
 * readouts still follow every change.
 *
 * "Its state" is everything the widget shows in text and in its fields (the live region and
 * the 3D notice aside): compared whole, so that no readout can drift unnoticed. The readouts
 * without WebGL or with a lost context must equal those the same key gives with a healthy
 * view, which each widget's own file checks against src/math.
 *
 * One page per widget (and one per lesson without WebGL): each test starts from the widget's
 * Reset, on the lesson's clean URL, so the tests do not depend on their order.
 */
import { readFileSync } from "node:fs";
import { join } from "node:path";
import type { Locator, Page } from "playwright-core";
import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from "vitest";
import { WIDGETS, type WidgetName } from "../../../../src/core/schema";
import { openContext, site, type Watched } from "../../support/browser";
import { widgetFrameCount } from "../../support/frames";
import { decodePng, distinctColours } from "../../support/png";
import { gotoReady } from "../../support/settle";
import { lessonPages } from "../../support/site";
import "../../setup/context";

/** The 3D widgets, in schema order: the two files that run this suite take half each. */
export const THREE_D = (Object.keys(WIDGETS) as WidgetName[]).filter((n) => WIDGETS[n].needs3d);

interface Placed {
  readonly name: WidgetName;
  readonly path: string;
  readonly id: string;
}

/** Each 3D widget where the built lessons first place it (in lesson order), with its id. */
function placements(): Placed[] {
  const html = new Map(lessonPages().map((p) => [p, readFileSync(join(inject("distDir"), p), "utf8")]));
  return THREE_D.map((name) => {
    for (const [path, text] of html) {
      const tag = new RegExp(`<${name}\\b[^>]*\\bid="([^"]+)"`, "u").exec(text);
      if (tag?.[1]) return { name, path, id: tag[1] };
    }
    throw new Error(`No lesson places a <${name}> with an id.`);
  });
}

const PLACED = placements();

/** A sentence, not a code: three words of letters at least. */
const IN_WORDS = /\p{L}{2,}[^\p{L}]+\p{L}{2,}[^\p{L}]+\p{L}{2,}/u;

function host(page: Page, id: string): Locator {
  return page.locator(`[id="${id}"]`);
}

/**
 * What the widget says: its text (the live region, the 3D notice and the hint aside, which
 * say how, not what) and the value of every field, checkbox and radio button. A typeset
 * formula is aria-hidden and left out: it is typeset a moment after a change (KaTeX loads
 * lazily and is throttled while busy), and the words beside it give the same values.
 */
function snapshot(page: Page, id: string): Promise<string> {
  return host(page, id).evaluate((w) => {
    // A typeset formula (KaTeX's, or the build's before it) is skipped whether or not it is
    // aria-hidden at that moment: LiveTex makes one that overflows its box a named Tab stop.
    const skip =
      '.widget-live, .scene-notice, .widget-hint, .katex, .widget-prerendered, [aria-hidden="true"]';
    const texts: string[] = [];
    const walker = document.createTreeWalker(w, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const t = n.textContent?.trim() ?? "";
      if (t !== "" && !n.parentElement?.closest(skip)) texts.push(t);
    }
    const fields = [
      ...w.querySelectorAll<HTMLInputElement | HTMLSelectElement>("input, select, textarea"),
    ].map((f) =>
      f instanceof HTMLInputElement && (f.type === "checkbox" || f.type === "radio")
        ? String(f.checked)
        : f.value,
    );
    return JSON.stringify({ texts, fields });
  });
}

/**
 * One change from the keyboard, as a reader makes it: → on the first slider, or ↑ on the
 * 3D stage for a widget without one (the stage's keys turn what it shows).
 */
async function poke(page: Page, id: string): Promise<void> {
  const w = host(page, id);
  const slider = w.locator("input[type=range]").first();
  if ((await slider.count()) > 0) {
    await slider.focus();
    await slider.press("ArrowRight");
  } else {
    const stage = w.locator(".scene-stage[tabindex]").first();
    await stage.focus();
    await stage.press("ArrowUp");
  }
}

async function reset(page: Page, id: string): Promise<void> {
  await host(page, id).locator(".widget-reset").click();
}

/** Scrolls the widget into view and waits until each of its views has drawn a frame. */
async function shown(page: Page, p: Placed): Promise<void> {
  await host(page, p.id).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => customElements.get(n) !== undefined, p.name);
  // Not expect.poll: this runs in beforeAll too, where only a test may poll.
  await page.waitForFunction(
    (n) =>
      (window.rotationsFrames?.entries() ?? []).some(
        (e) => e.name === `frame:${n}` || e.name.startsWith(`frame:${n}-`),
      ),
    p.name,
    { timeout: 30_000 },
  );
}

/**
 * How many colours (up to 16) the canvas itself shows: the labels and badges a widget lays
 * over its picture are hidden for the shot, and its edge is left out (the stage's rounded,
 * anti-aliased border shows there), so that a scene with nothing drawn, its clear colour
 * alone, cannot pass for one.
 */
async function canvasColours(canvas: Locator): Promise<number> {
  const hide = (c: Element, hidden: boolean): void => {
    for (const e of c.parentElement?.children ?? [])
      if (e !== c && e instanceof HTMLElement) e.style.visibility = hidden ? "hidden" : "";
  };
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  if (!box || box.width < 16 || box.height < 16) return 0;
  const inset = 6;
  await canvas.evaluate(hide, true);
  try {
    const clip = {
      x: box.x + inset,
      y: box.y + inset,
      width: box.width - 2 * inset,
      height: box.height - 2 * inset,
    };
    return distinctColours(decodePng(await canvas.page().screenshot({ clip })), 16);
  } finally {
    await canvas.evaluate(hide, false);
  }
}

interface Reference {
  /** What the widget shows on the lesson's clean URL. */
  readonly start: string;
  /** What it shows after one poke() from there. */
  readonly poked: string;
}

const references = new Map<string, Promise<Reference>>();

/** The widget's start and poked state with WebGL, read once (on `page` when given). */
function reference(p: Placed, page?: Page): Promise<Reference> {
  const known = references.get(p.id);
  if (known) return known;
  const made = (async (): Promise<Reference> => {
    const own = page ? undefined : await openContext();
    const on = page ?? own!.page;
    try {
      if (own) await gotoReady(on, p.path);
      await shown(on, p);
      const start = await snapshot(on, p.id);
      await poke(on, p.id);
      const poked = await snapshot(on, p.id);
      await reset(on, p.id);
      return { start, poked };
    } finally {
      await own?.close();
    }
  })();
  references.set(p.id, made);
  return made;
}

/** The lines of `after` that `before` did not have. */
function newLines(before: string, after: string): string[] {
  const had = new Set(before.split("\n").map((l) => l.trim()));
  return after
    .split("\n")
    .map((l) => l.trim())
    .filter((l) => l !== "" && !had.has(l));
}

/** The suite over the 3D widgets `keep` names (tests/e2e/widgets/kit/scene-widget-1 and -2 run it). */
export function sceneWidgetSuite(keep: (name: WidgetName) => boolean): void {
  const placed = PLACED.filter((p) => keep(p.name));
  describe.each(placed.map((p) => [`<${p.name}> (#${p.id} on ${p.path})`, p] as const))("%s", (_, p) => {
    let open: Watched;
    const page = (): Page => open.page;
    const clean = (): string => site(p.path);

    beforeAll(async () => {
      open = await openContext();
      await gotoReady(open.page, p.path);
      await reference(p, open.page);
    });
    afterAll(async () => {
      await open.close();
    });
    beforeEach(async () => {
      // Back to the lesson as it is written: a test before may have left a URL or removed the widget.
      const present = await host(page(), p.id).count();
      if (page().url() !== clean() || present === 0) await gotoReady(page(), p.path);
      await shown(page(), p);
      await reset(page(), p.id);
      open.clear();
    });

    it("draws: every view shows a picture, with no notice in its place", async () => {
      const w = host(page(), p.id);
      const canvases = w.locator("canvas");
      expect(await canvases.count(), "canvases").toBeGreaterThan(0);
      for (let i = 0; i < (await canvases.count()); i++) {
        await expect
          .poll(() => canvasColours(canvases.nth(i)), { message: `colours drawn in canvas ${i + 1}` })
          .toBeGreaterThan(2);
      }
      expect(await w.locator(".scene-notice:visible").count(), "3D notices shown").toBe(0);
      expect(await snapshot(page(), p.id), "after Reset, the lesson's state").toBe(
        (await reference(p)).start,
      );
      expect(open.errors()).toEqual([]);
    });

    it("draws no frame while idle, every one of them on the page", async () => {
      // Each of them seen, so that each has drawn (and could go on drawing), then back to this one.
      const all = page().locator(p.name);
      for (let i = 0; i < (await all.count()); i++) {
        await all.nth(i).scrollIntoViewIfNeeded();
        await page().waitForTimeout(500);
      }
      await host(page(), p.id).scrollIntoViewIfNeeded();
      await page().waitForTimeout(500);
      const before = await widgetFrameCount(page(), p.name);
      await page().waitForTimeout(1000);
      expect((await widgetFrameCount(page(), p.name)) - before, "frames drawn in 1 s of idleness").toBe(0);
    });

    it("keeps its state, and says why in words, when a value in the URL is not one", async () => {
      const ref = await reference(p);
      const names = Object.keys(WIDGETS[p.name].attributes);
      const query = names.map((n) => `${p.id}.${n}=nonsense`).join("&");
      await gotoReady(page(), `${p.path}?${query}`);
      await shown(page(), p);
      const notices = await page().locator("#notices").innerText();
      for (const n of names) {
        // The summary notice shortens a long name to its first 24 characters (with the "?") and "…".
        const key = `${p.id}.${n}`;
        const short = key.length + 1 > 24 ? `${Array.from(`?${key}`).slice(1, 24).join("")}…` : key;
        expect(
          notices.includes(`?${key}:`) || notices.includes(short),
          `a notice names ?${key} (or ${short}): ${notices}`,
        ).toBe(true);
      }
      const said = [...notices.matchAll(/Ignored \?(\S+): ([^\n]+)/gu)];
      expect(said.length, "ignored values explained one by one").toBeGreaterThan(0);
      for (const [, key, why] of said) expect(why, `why ?${key} was ignored`).toMatch(IN_WORDS);
      expect(await snapshot(page(), p.id), "state with bad URL values").toBe(ref.start);
      expect(open.errors()).toEqual([]);
    });

    it("keeps its state, and says why in words, when what is typed is not usable", async () => {
      const ref = await reference(p);
      const w = host(page(), p.id);
      const fields = w.locator('input[type="text"]');
      const count = await fields.count();
      console.log(`scene-widget: <${p.name}> has ${count} text fields`);
      for (let i = 0; i < count; i++) {
        // Per field: typing the old text back into the field before may have written it to the URL.
        const search = await page().evaluate(() => location.search);
        const field = fields.nth(i);
        const typedBefore = await field.inputValue();
        const before = await w.innerText();
        const noticesBefore = await page().locator("#notices").innerText();
        await field.fill("nonsense");
        await field.press("Enter");
        // The message is new text, in the widget or among the page's notices.
        await expect
          .poll(
            async () => {
              const added = newLines(before, await w.innerText()).concat(
                newLines(noticesBefore, await page().locator("#notices").innerText()),
              );
              return added.filter((l) => IN_WORDS.test(l)).join(" | ");
            },
            { message: `a message for "nonsense" in field ${i + 1}` },
          )
          .not.toBe("");
        // Everything else it shows is as it was: the field keeps the text typed, to be corrected.
        const index = await field.evaluate(
          (f, id) =>
            [...(document.getElementById(id)?.querySelectorAll("input, select, textarea") ?? [])].indexOf(f),
          p.id,
        );
        const now = JSON.parse(await snapshot(page(), p.id)) as { texts: string[]; fields: string[] };
        const start = JSON.parse(ref.start) as { texts: string[]; fields: string[] };
        expect(
          now.fields.filter((_, k) => k !== index),
          "the other fields",
        ).toEqual(start.fields.filter((_, k) => k !== index));
        expect(
          start.texts.filter((t) => !now.texts.includes(t)),
          `readouts changed by "nonsense" in field ${i + 1} (was "${typedBefore}")`,
        ).toEqual([]);
        await page().waitForTimeout(400);
        expect(await page().evaluate(() => location.search), "the URL").toBe(search);
        // What was there before, typed back, is taken and clears the message.
        await field.fill(typedBefore);
        await field.press("Enter");
        expect(await snapshot(page(), p.id), `after "${typedBefore}" is typed back in field ${i + 1}`).toBe(
          ref.start,
        );
      }
      expect(open.errors()).toEqual([]);
    });

    it("says in words when its WebGL context is lost, keeps its readouts going, and draws again when it is restored", async () => {
      const ref = await reference(p);
      const w = host(page(), p.id);
      const lost = await page().evaluate((id) => {
        const exts = [...(document.getElementById(id)?.querySelectorAll("canvas") ?? [])].map((c) =>
          c.getContext("webgl2")?.getExtension("WEBGL_lose_context"),
        );
        for (const ext of exts) ext?.loseContext();
        (window as unknown as { loseExts?: unknown }).loseExts = exts;
        return exts.length > 0 && exts.every((e) => e !== undefined && e !== null);
      }, p.id);
      expect(lost, "WEBGL_lose_context available on every canvas").toBe(true);
      const notices = w.locator(".scene-notice");
      for (let i = 0; i < (await notices.count()); i++)
        await expect.poll(() => notices.nth(i).innerText()).toMatch(/lost its WebGL context/u);
      expect(await snapshot(page(), p.id), "readouts with the context lost").toBe(ref.start);
      await poke(page(), p.id);
      expect(await snapshot(page(), p.id), "readouts after a key, with the context lost").toBe(ref.poked);
      const before = await widgetFrameCount(page(), p.name);
      await page().evaluate(() => {
        for (const ext of (window as unknown as { loseExts: ({ restoreContext(): void } | null)[] }).loseExts)
          ext?.restoreContext();
      });
      await expect
        .poll(() => w.locator(".scene-notice:visible").count(), {
          message: "3D notices shown",
          timeout: 30_000,
        })
        .toBe(0);
      await expect
        .poll(async () => (await widgetFrameCount(page(), p.name)) - before, {
          message: "frames drawn",
          timeout: 30_000,
        })
        .toBeGreaterThan(0);
      const canvases = w.locator("canvas:not([hidden])");
      expect(await canvases.count(), "canvases shown").toBeGreaterThan(0);
      for (let i = 0; i < (await canvases.count()); i++)
        await expect
          .poll(() => canvasColours(canvases.nth(i)), {
            message: `colours in canvas ${i + 1}`,
          })
          .toBeGreaterThan(2);
      expect(open.errors()).toEqual([]);
    });

    it("frees its WebGL context when it leaves the page, and draws anew when it comes back", async () => {
      const w = host(page(), p.id);
      const views = await w.locator("canvas").count();
      expect(views, "canvases before").toBeGreaterThan(0);
      const freed = await page().evaluate(async (id) => {
        const el = document.getElementById(id);
        const gls = [...(el?.querySelectorAll("canvas") ?? [])].map((c) => c.getContext("webgl2"));
        if (!el || gls.length === 0 || gls.some((gl) => !gl)) return "no context to free";
        const parent = el.parentElement;
        const next = el.nextSibling;
        el.remove();
        await new Promise((r) => setTimeout(r, 100));
        const verdict = gls.every((gl) => gl?.isContextLost()) ? "freed" : "still held";
        // Back where it was, as when a slide is shown again or a page comes back from the cache.
        parent?.insertBefore(el, next);
        return verdict;
      }, p.id);
      expect(freed).toBe("freed");
      // As many views as before, each a new context that is live, with a picture in it.
      await w.scrollIntoViewIfNeeded();
      await expect
        .poll(() =>
          w.evaluate((el) =>
            [...el.querySelectorAll("canvas")].map((c) =>
              c.getContext("webgl2")?.isContextLost() ? "lost" : "live",
            ),
          ),
        )
        .toEqual(Array.from({ length: views }, () => "live"));
      const canvases = w.locator("canvas");
      for (let i = 0; i < views; i++)
        await expect
          .poll(() => canvasColours(canvases.nth(i)), { message: `colours drawn in the new canvas ${i + 1}` })
          .toBeGreaterThan(2);
      expect(open.errors()).toEqual([]);
    });
  });

  const BY_LESSON = [...new Set(placed.map((p) => p.path))].map((path) => ({
    path,
    widgets: placed.filter((p) => p.path === path),
  }));

  describe.each(BY_LESSON.map((l) => [l.path, l] as const))(
    "without WebGL (Chromium --disable-webgl), on %s",
    (_, { path, widgets }) => {
      let open: Watched;
      beforeAll(async () => {
        open = await openContext({ flavour: "no-webgl" });
        await gotoReady(open.page, path);
      });
      afterAll(async () => {
        await open.close();
      });

      it.each(widgets)(
        "<$name> says in words that WebGL is missing, and its readouts follow every change",
        async (p) => {
          const { page } = open;
          const ref = await reference(p);
          open.clear();
          const w = host(page, p.id);
          await w.scrollIntoViewIfNeeded();
          await page.waitForFunction((n) => customElements.get(n) !== undefined, p.name);
          const notices = w.locator(".scene-notice");
          expect(await notices.count(), "3D notices").toBeGreaterThan(0);
          for (let i = 0; i < (await notices.count()); i++)
            await expect.poll(() => notices.nth(i).innerText()).toMatch(/needs WebGL/u);
          await reset(page, p.id);
          expect(await snapshot(page, p.id), "readouts without WebGL").toBe(ref.start);
          await poke(page, p.id);
          expect(await snapshot(page, p.id), "readouts after a key, without WebGL").toBe(ref.poked);
          await reset(page, p.id);
          expect(open.errors()).toEqual([]);
        },
      );
    },
  );
}

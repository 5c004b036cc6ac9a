/**
 * A faster gotoSettled for pages whose widgets the test then drives: instead of waiting for
 * the network to be quiet for 500 ms (twice: after load, and again after waking the 3D
 * widgets), it waits for what those quiet spells stood for, the readiness signal itself:
 * every custom element on the page defined and marked `.widget-ready` by its base class,
 * every 3D view on screen drawn once, the fonts loaded, and two frames drawn. On a loaded
 * machine that saves seconds a page.
 *
 * Whether a widget gets defined is for a test to assert, not for the wait to hide: after
 * READY_MS the wait gives up and the test goes on to find what is missing.
 */
import type { Page } from "playwright-core";
import { gotoSettled, nextFrames, scrollPastUndefined, site, type SettleOptions } from "./browser";

/** As long as the old waits allowed a widget module to arrive after being woken (5 s), and then some. */
const READY_MS = 10_000;

/** Loads `path` and waits until every widget on it is defined and ready (see above). */
export async function gotoReady(page: Page, path: string, options: SettleOptions = {}): Promise<void> {
  // A reader who has not scrolled leaves the 3D widgets undefined on purpose: nothing to
  // wait for but the network, so the old wait is the right one.
  if (options.wake === false) return gotoSettled(page, path, options);
  await page.goto(site(path), { waitUntil: "load" });
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await scrollPastUndefined(page);
  await page
    .waitForFunction(
      () => {
        // A widget with no box (in a slide presentation mode hides) cannot be woken by
        // scrolling: waiting for it would only wait out READY_MS.
        const ready = [...document.querySelectorAll("*")].every(
          (e) =>
            !e.localName.includes("-") ||
            e.getClientRects().length === 0 ||
            (customElements.get(e.localName) && e.classList.contains("widget-ready")),
        );
        if (!ready) return false;
        // And a drawn frame: every 3D view on screen has drawn once (its frame:<widget> record).
        const drawn = (window.rotationsFrames?.entries() ?? []).map((e) => e.name);
        return [...document.querySelectorAll<HTMLCanvasElement>(".scene-canvas:not([hidden])")].every((c) => {
          const r = c.getBoundingClientRect();
          if (r.width === 0 || r.bottom < 0 || r.top > innerHeight) return true;
          let host: Element | null = c.parentElement;
          while (host && !host.localName.includes("-")) host = host.parentElement;
          const name = host?.localName ?? "";
          return drawn.some((n) => n === `frame:${name}` || n.startsWith(`frame:${name}-`));
        });
      },
      undefined,
      { timeout: READY_MS, polling: 50 },
    )
    .catch(() => undefined);
  // A widget may have brought a stylesheet with fonts of its own (KaTeX's).
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await nextFrames(page);
}

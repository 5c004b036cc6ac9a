/**
 * One Chromium per worker, and pages opened under watch: every console error, page error and
 * request that leaves the site is recorded, and requests that leave are aborted so that a page
 * that depends on a CDN fails here instead of working by luck.
 */
import {
  chromium,
  type Browser,
  type BrowserContext,
  type BrowserContextOptions,
  type Page,
} from "playwright-core";
import { inject } from "vitest";
import "../setup/context";

export const LAUNCH_ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  // WebGL2 on the CPU: there is no GPU on the CI machine.
  "--enable-unsafe-swiftshader",
];

type Flavour = "webgl" | "no-webgl";

// On globalThis rather than in module scope: with isolate: false the worker process lives on
// between files, and this is what lets the next file find the browser the last one launched.
const KEY = Symbol.for("rotations.e2e.browsers");
type Store = Partial<Record<Flavour, Promise<Browser>>>;
const store: Store = ((globalThis as Record<symbol, unknown>)[KEY] as Store | undefined) ?? {};
(globalThis as Record<symbol, unknown>)[KEY] = store;

export function getBrowser(flavour: Flavour = "webgl"): Promise<Browser> {
  const existing = store[flavour];
  if (existing) return existing;
  const args = flavour === "webgl" ? LAUNCH_ARGS : [...LAUNCH_ARGS, "--disable-webgl", "--disable-webgl2"];
  const launched = chromium.launch({ executablePath: inject("chromePath"), args, timeout: 60_000 });
  store[flavour] = launched;
  // A crashed browser must not be handed to the next file.
  void launched.then((b) =>
    b.on("disconnected", () => {
      if (store[flavour] === launched) store[flavour] = undefined;
    }),
  );
  return launched;
}

export const baseURL = (): string => inject("baseURL");

/** A page of the site: `site("lessons/02-quaternion-algebra.html?present")`. */
export function site(path: string): string {
  return new URL(path, baseURL()).href;
}

export interface Watched {
  readonly context: BrowserContext;
  readonly page: Page;
  readonly consoleErrors: string[];
  readonly pageErrors: string[];
  /** Requests to anywhere but the site (the test server under its sub-path), all aborted. */
  readonly outside: string[];
  /** Responses of the site with a status of 400 or more. */
  readonly failedResponses: string[];
  /** alert(), confirm(), prompt(): an injected script's favourite first move. */
  readonly dialogs: string[];
  /** Everything above, in one list of lines; empty when the page behaved. */
  problems(): string[];
  /**
   * Page errors, dialogs and requests outside the site: what a feature test asserts. Console
   * errors are left to pages.e2e.ts, so that one noisy page does not fail every feature.
   */
  errors(): string[];
  /** Forgets what was recorded so far: for a test that loads many URLs in one page. */
  clear(): void;
  /** A page opened later in the same context (presenter view, popups) is watched too. */
  watch(page: Page): void;
  close(): Promise<void>;
}

export interface OpenOptions extends BrowserContextOptions {
  flavour?: Flavour;
}

export async function openContext(options: OpenOptions = {}): Promise<Watched> {
  const { flavour, ...contextOptions } = options;
  const browser = await getBrowser(flavour);
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, ...contextOptions });
  const root = baseURL();
  const consoleErrors: string[] = [];
  const pageErrors: string[] = [];
  const outside: string[] = [];
  const failedResponses: string[] = [];
  const dialogs: string[] = [];

  await context.route("**/*", async (route) => {
    const url = route.request().url();
    if (url.startsWith(root)) {
      await route.continue();
    } else {
      outside.push(url);
      await route.abort("blockedbyclient");
    }
  });

  const watch = (page: Page): void => {
    page.on("console", (msg) => {
      if (msg.type() === "error") {
        const where = msg.location().url ? ` (at ${msg.location().url}:${msg.location().lineNumber})` : "";
        consoleErrors.push(`${msg.text()}${where}`);
      }
    });
    page.on("pageerror", (err) => pageErrors.push(err.stack ?? err.message));
    page.on("response", (res) => {
      if (res.status() >= 400 && res.url().startsWith(root))
        failedResponses.push(`${res.status()} ${res.url()}`);
    });
    page.on("dialog", (d) => {
      dialogs.push(`${d.type()}: ${d.message()}`);
      void d.dismiss();
    });
  };
  context.on("page", watch);
  const page = await context.newPage();

  return {
    context,
    page,
    consoleErrors,
    pageErrors,
    outside,
    failedResponses,
    dialogs,
    watch,
    problems: () =>
      [
        ...pageErrors.map((e) => `page error: ${e}`),
        ...consoleErrors.map((e) => `console error: ${e}`),
        ...outside.map((u) => `request outside the site: ${u}`),
        ...failedResponses.map((r) => `failed response: ${r}`),
        ...dialogs.map((d) => `dialog: ${d}`),
      ].map((line) => {
        // A data: URL in a message can run to kilobytes; its start says what it was.
        const short = line.replace(/(data:[\w/+.-]+[;,][^'"\s]{0,24})[^'"\s]*/gu, "$1…");
        return short.length > 600 ? `${short.slice(0, 600)}…` : short;
      }),
    errors: () => [
      ...pageErrors.map((e) => `page error: ${e}`),
      ...outside.map((u) => `request outside the site: ${u}`),
      ...dialogs.map((d) => `dialog: ${d}`),
    ],
    clear: () => {
      for (const list of [consoleErrors, pageErrors, outside, failedResponses, dialogs]) list.length = 0;
    },
    close: () => context.close(),
  };
}

export interface SettleOptions {
  /**
   * 3D widgets load only when they come near the viewport. By default the wait scrolls each
   * widget not yet defined into view once, then back to where the page was, so that a test
   * sees every widget of the page; `wake: false` leaves them as a reader who has not
   * scrolled would find them.
   */
  wake?: boolean;
}

/**
 * Loads a page of the site and waits until it has settled: network quiet (so every widget
 * module has arrived), fonts loaded, the custom elements on it defined (or 1 s more gone by:
 * whether they are defined is for a test to assert, not for the wait to hide), two frames drawn.
 */
export async function gotoSettled(page: Page, path: string, options: SettleOptions = {}): Promise<void> {
  await page.goto(site(path), { waitUntil: "load" });
  await page.waitForLoadState("networkidle").catch(() => undefined);
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  if (options.wake !== false) await wakeWidgets(page);
  await page
    .waitForFunction(
      () =>
        [...document.querySelectorAll("*")].every(
          (e) => !e.localName.includes("-") || customElements.get(e.localName),
        ),
      undefined,
      { timeout: 1_000 },
    )
    .catch(() => undefined);
  await nextFrames(page);
}

/**
 * Brings each undefined custom element near the viewport once (a frame each, so that the
 * loader's IntersectionObserver sees it), then scrolls back to where the page was. Returns
 * how many it brought.
 */
export function scrollPastUndefined(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const frame = (): Promise<void> =>
      new Promise((resolve) => {
        requestAnimationFrame(() => {
          requestAnimationFrame(() => {
            resolve();
          });
        });
      });
    const { scrollX, scrollY } = window;
    let count = 0;
    for (const el of document.querySelectorAll("*")) {
      if (!el.localName.includes("-") || customElements.get(el.localName)) continue;
      el.scrollIntoView({ block: "center", behavior: "instant" });
      count++;
      await frame();
    }
    if (count > 0) window.scrollTo({ left: scrollX, top: scrollY, behavior: "instant" });
    return count;
  });
}

/** Brings each undefined custom element near the viewport once, so its module loads, and scrolls back. */
export async function wakeWidgets(page: Page): Promise<void> {
  const woken = await scrollPastUndefined(page);
  // The page has been network-idle since load, so Playwright's load state cannot tell when
  // the modules asked for now have arrived: wait until no new resource appears for 500 ms.
  if (woken > 0)
    await page.evaluate(
      () =>
        new Promise<void>((resolve) => {
          const deadline = performance.now() + 5000;
          let count = -1;
          const check = (): void => {
            const now = performance.getEntriesByType("resource").length;
            if (now === count || performance.now() > deadline) resolve();
            else {
              count = now;
              setTimeout(check, 500);
            }
          };
          check();
        }),
    );
}

/**
 * Waits until the page has stopped scrolling (the same scroll position for 5 frames, at most
 * 3 s): a hash change on a loaded page scrolls smoothly, over several hundred ms.
 */
export async function scrollSettled(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        const deadline = performance.now() + 3000;
        let last = -1;
        let same = 0;
        const tick = (): void => {
          const y = window.scrollY;
          same = y === last ? same + 1 : 0;
          last = y;
          if (same >= 5 || performance.now() > deadline) resolve();
          else requestAnimationFrame(tick);
        };
        tick();
      }),
  );
}

export async function nextFrames(page: Page, count = 2): Promise<void> {
  await page.evaluate(
    (n) =>
      new Promise<void>((resolve) => {
        const step = (left: number): void => {
          if (left === 0) resolve();
          else
            requestAnimationFrame(() => {
              step(left - 1);
            });
        };
        step(n);
      }),
    count,
  );
}

/** The custom elements on the page whose module never defined them, by tag name. */
/** Custom elements on the page with no definition, each with the text it shows instead. */
export function undefinedElementTexts(page: Page): Promise<{ name: string; text: string }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll("*")]
      .filter((e) => e.localName.includes("-") && !customElements.get(e.localName))
      .map((e) => ({ name: e.localName, text: (e as HTMLElement).innerText })),
  );
}

export function undefinedElements(page: Page): Promise<string[]> {
  return page.evaluate(() => [
    ...new Set(
      [...document.querySelectorAll("*")]
        .map((e) => e.localName)
        .filter((n) => n.includes("-") && !customElements.get(n)),
    ),
  ]);
}

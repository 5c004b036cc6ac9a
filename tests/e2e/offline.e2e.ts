/**
 * The offline course (issue 7): one visit installs the service worker, which precaches the
 * whole build; then the server is stopped, for real, and every page must still load from
 * the precache: its heading, its formulas and KaTeX's fonts, its widgets defined and drawing.
 * The site is served under its own sub-path here, so the worker's scope and the manifest are
 * checked to follow wherever the course is unpacked.
 *
 * And a new version: a notice offers the reload, which brings the new worker in. And the
 * other side: embed mode and embed.html register no worker.
 */
import { appendFileSync, cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { BrowserContext, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { serveStatic, type StaticServer } from "./setup/server";
import { getBrowser, openContext, wakeWidgets, type Watched } from "./support/browser";
import { decodePng, distinctColours } from "./support/png";
import { isBuilt, requirePage, withQuery } from "./support/site";
import { OFFLINE_TEXT, UPDATE_TEXT } from "../../src/shell/offline";
import "./setup/context";

/** Not the suite's mount: this file starts and stops a server of its own. */
const MOUNT = "/offline/courses/rotations/";

const distDir = inject("distDir");

/** What the generated worker precaches, as written in dist/sw.js. */
function precacheList(): string[] {
  const sw = readFileSync(join(distDir, "sw.js"), "utf8");
  return [...new Set([...sw.matchAll(/\{url:"([^"]+)"/gu)].map((m) => m[1]!))].sort();
}

/**
 * Every page, and a few with the query strings the course puts in its links (a theme,
 * presentation mode, widget state, embed.html's widget): the same precached file must answer.
 */
function visits(): string[] {
  const pages = inject("pages").filter((p) => p !== "embed.html");
  const lesson3 = requirePage("lessons/03-rotation-quaternions.html");
  const algebra = requirePage("lessons/02-quaternion-algebra.html");
  return [
    ...pages,
    withQuery("index.html", "theme=dark"),
    withQuery(lesson3, "present"),
    withQuery(
      algebra,
      "theme=projector&product-calculator.p=0.5,0.5,-0.5,0.5&product-calculator.q=(0,1,0,0)",
    ),
    "embed.html?widget=axis-angle",
  ];
}

describe("after one visit, the course with the server stopped", () => {
  let server: StaticServer | undefined;
  let context: BrowserContext;
  let page: Page;
  let base: string;
  const problems: string[] = [];
  /** File names the page asked for, and those the worker fetched to precache them. */
  const byPage: string[] = [];
  const byWorker: string[] = [];

  beforeAll(async () => {
    server = await serveStatic(distDir, MOUNT);
    base = server.baseURL;
    // No routing here: with a route installed Playwright, not the worker, would answer.
    context = await (
      await getBrowser()
    ).newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: "allow" });
    context.on("requestfailed", (r) =>
      problems.push(`failed: ${r.url()} (${r.failure()?.errorText ?? "?"})`),
    );
    context.on("response", (r) => {
      if (r.status() >= 400) problems.push(`${r.status()}: ${r.url()}`);
    });
    context.on("request", (r) => {
      const name = new URL(r.url()).pathname.split("/").pop() ?? "";
      (r.serviceWorker() ? byWorker : byPage).push(name);
    });
    page = await context.newPage();
    page.on("console", (m) => {
      if (m.type() === "error") problems.push(`console error: ${m.text()}`);
    });
    page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  });

  afterAll(async () => {
    await context.close();
    await server?.close();
  });

  it("installs a worker scoped to the sub-path, precaches every file of the build, and says so", async () => {
    const started = Date.now();
    await page.goto(new URL("index.html", base).href, { waitUntil: "load" });
    // The footer line appears once the first install has finished precaching.
    await page.locator(".offline-status").waitFor({ timeout: 60_000 });
    expect(await page.locator(".offline-status").textContent()).toBe(OFFLINE_TEXT);
    const installed = await page.evaluate(async () => {
      const registration = await navigator.serviceWorker.ready;
      const name = (await caches.keys()).find((n) => n.startsWith("workbox-precache"));
      const keys = name === undefined ? [] : await (await caches.open(name)).keys();
      return {
        scope: registration.scope,
        state: registration.active?.state,
        cached: keys.map((r) => new URL(r.url).pathname),
      };
    });
    console.log(`offline: installed and precached in ${Date.now() - started} ms`);
    expect(installed.scope).toBe(base);
    expect(installed.state).toBe("activated");
    const expected = precacheList();
    const basePath = new URL(base).pathname;
    expect(installed.cached.map((p) => p.slice(basePath.length)).sort()).toEqual(expected);
    // The whole course, not a shell: every page, three.js, the benchmark's worker, the fonts.
    for (const path of inject("pages")) expect(expected).toContain(path);
    for (const pattern of [/^assets\/three-[\w-]+\.js$/u, /^assets\/bench\.worker-[\w-]+\.js$/u, /\.woff2$/u])
      expect(
        expected.some((p) => pattern.test(p)),
        `precached: ${pattern}`,
      ).toBe(true);
    // The worker fetched three.js to precache it; the course map itself, with no 3D widget,
    // never asked for it. (So the suite's request counts, which listen to the page, still
    // measure what the page loads: axis-angle.e2e.ts's lazy three.js test.)
    const three = /^three-[\w-]+\.js$/u;
    expect(
      byWorker.some((n) => three.test(n)),
      "three.js fetched by the worker",
    ).toBe(true);
    expect(
      byPage.filter((n) => three.test(n)),
      "three.js requested by the course map",
    ).toEqual([]);
    const manifestHref = await page.locator('link[rel="manifest"]').evaluate((l: HTMLLinkElement) => l.href);
    expect(manifestHref).toBe(new URL("manifest.webmanifest", base).href);
    expect(problems).toEqual([]);

    await server?.close();
    server = undefined;
    // The server is gone: a request that reaches the network now fails.
    await expect(fetch(new URL("index.html", base))).rejects.toThrow();
  });

  it.each(visits())("loads %s from the precache, with its formulas, fonts and widgets", async (path) => {
    problems.length = 0;
    const response = await page.goto(new URL(path, base).href, { waitUntil: "load" });
    expect(response?.status()).toBe(200);
    expect(response?.fromServiceWorker(), "answered by the service worker").toBe(true);
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    // Brings each widget near the viewport once: the 3D ones load three.js only then.
    await wakeWidgets(page);

    const heading = page.locator("h1, h2").first();
    expect((await heading.textContent())?.trim()).not.toBe("");
    // In presentation mode only the current section shows, and only its widgets load.
    const undefinedShown = await page.evaluate(() =>
      [...document.querySelectorAll("*")]
        .filter((e) => e.localName.includes("-") && !customElements.get(e.localName) && e.checkVisibility())
        .map((e) => e.localName),
    );
    expect(undefinedShown.filter(isBuilt), "widgets whose module did not load offline").toEqual([]);

    const report = await page.evaluate(() => {
      const fonts = [...document.fonts].filter((f) => f.family.replace(/["']/g, "").startsWith("KaTeX"));
      return {
        formulas: document.querySelectorAll(".katex").length,
        errors: document.querySelectorAll(".katex-error").length,
        fontsFailed: fonts.filter((f) => f.status === "error").map((f) => f.family),
        fontsLoaded: fonts.filter((f) => f.status === "loaded").length,
      };
    });
    if (path.startsWith("lessons/")) expect(report.formulas, "formulas on a lesson").toBeGreaterThan(0);
    expect(report.errors).toBe(0);
    expect(report.fontsFailed, "KaTeX fonts that failed offline").toEqual([]);
    if (report.formulas > 0) expect(report.fontsLoaded, "KaTeX fonts loaded").toBeGreaterThan(0);

    // The first visible canvas (a 3D widget's, where the page has one) must draw.
    const canvas = page.locator("canvas:visible").first();
    if ((await canvas.count()) > 0) {
      await canvas.scrollIntoViewIfNeeded();
      let colours = 0;
      for (const deadline = Date.now() + 10_000; Date.now() < deadline;) {
        colours = distinctColours(decodePng(await canvas.screenshot({ animations: "disabled" })), 2);
        if (colours > 1) break;
        await page.waitForTimeout(250);
      }
      expect(colours, "the first canvas draws").toBeGreaterThan(1);
    }
    // Every page of the site (not embed.html, which registers nothing) says it works offline,
    // once its own registration has run: leaving before would abort that import mid-way.
    if (!path.startsWith("embed.html")) {
      await page.locator(".offline-status").waitFor({ state: "attached", timeout: 15_000 });
    }
    expect(problems).toEqual([]);
  });
});

/** Resolves once the page has had its load, an idle moment and a second more: the page's own registration would have run. */
async function pastRegistration(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        requestIdleCallback(() => setTimeout(resolve, 1000), { timeout: 5000 });
      }),
  );
}

const registrations = (page: Page): Promise<number> =>
  page.evaluate(async () => (await navigator.serviceWorker.getRegistrations()).length);

describe("embedded, the course registers no worker", () => {
  let open: Watched;
  beforeAll(async () => {
    open = await openContext();
  });
  afterAll(async () => {
    await open.close();
  });

  it("registers none from embed.html or a lesson in ?embed mode, and one from the plain page", async () => {
    const { page } = open;
    const lesson = requirePage("lessons/03-rotation-quaternions.html");
    for (const path of ["embed.html?widget=axis-angle", withQuery(lesson, "embed")]) {
      await page.goto(new URL(path, inject("baseURL")).href, { waitUntil: "load" });
      await pastRegistration(page);
      expect(await registrations(page), `workers registered by ${path}`).toBe(0);
    }
    // The same wait is long enough for the plain page to register: the zeros above mean something.
    await page.goto(new URL(lesson, inject("baseURL")).href, { waitUntil: "load" });
    await pastRegistration(page);
    expect(await registrations(page)).toBe(1);
    expect(open.errors()).toEqual([]);
  });
});

describe("a new version of the course", () => {
  let copy: string;
  let server: StaticServer;
  let open: { context: BrowserContext; page: Page };

  beforeAll(async () => {
    // A copy, so that "deploying" a new worker leaves the suite's build alone.
    copy = mkdtempSync(join(tmpdir(), "rotations-offline-"));
    cpSync(distDir, copy, { recursive: true });
    server = await serveStatic(copy, MOUNT);
    const context = await (await getBrowser()).newContext({ serviceWorkers: "allow" });
    open = { context, page: await context.newPage() };
  });
  afterAll(async () => {
    await open.context.close();
    await server.close();
    rmSync(copy, { recursive: true, force: true });
  });

  it("waits for the reader: a notice offers Reload, which brings the new worker in", async () => {
    const { page } = open;
    const index = new URL("index.html", server.baseURL).href;
    await page.goto(index, { waitUntil: "load" });
    await page.locator(".offline-status").waitFor({ timeout: 60_000 });
    const first = await page.evaluate(async () => (await navigator.serviceWorker.ready).active?.scriptURL);
    // Any changed byte in sw.js is a new version to the browser.
    appendFileSync(join(copy, "sw.js"), "\n// the next version\n");
    await page.goto(index, { waitUntil: "load" });
    const notice = page.locator(".notice", { hasText: UPDATE_TEXT });
    await notice.waitFor({ timeout: 30_000 });
    // Not taken over behind the reader's back: the old worker still controls the page.
    expect(
      await page.evaluate(async () => Boolean((await navigator.serviceWorker.getRegistration())?.waiting)),
    ).toBe(true);
    await Promise.all([page.waitForEvent("load"), notice.getByRole("button", { name: "Reload" }).click()]);
    const after = await page.evaluate(async () => {
      const registration = await navigator.serviceWorker.getRegistration();
      return {
        waiting: Boolean(registration?.waiting),
        controlled: navigator.serviceWorker.controller !== null,
      };
    });
    expect(after).toEqual({ waiting: false, controlled: true });
    expect(first).toBe(new URL("sw.js", server.baseURL).href);
    expect(await page.locator(".notice", { hasText: UPDATE_TEXT }).count()).toBe(0);
  });
});

/**
 * Issue 17: Reload in the update notice must apply the new version whatever the page was
 * doing. The failing case was a student who had just typed an answer: the change it commits
 * rewrites the address (history.replaceState), Chromium fetches the favicon again for the
 * "new" address through the old worker, and the new worker's skipWaiting() then waited
 * behind that fetch with the page never reloading. One page, ATTEMPTS deployments in a row.
 */
describe("a new version, while the reader types", () => {
  const ATTEMPTS = 10;
  /**
   * Only a guard against a Reload that never applies: how soon it does is the machine's
   * business, not a fact to assert (issue 13), and on a loaded machine 6 s was not enough.
   */
  const APPLIED_GIVE_UP_MS = 30_000;
  let copy: string;
  let server: StaticServer;
  let context: BrowserContext;
  let page: Page;

  beforeAll(async () => {
    copy = mkdtempSync(join(tmpdir(), "rotations-update-"));
    cpSync(distDir, copy, { recursive: true });
    server = await serveStatic(copy, MOUNT);
    context = await (await getBrowser()).newContext({ serviceWorkers: "allow" });
    page = await context.newPage();
  });
  afterAll(async () => {
    await context.close();
    await server.close();
    rmSync(copy, { recursive: true, force: true });
  });

  // Ten deployments, each a load, a notice and a reload: more than the default limit allows on a loaded machine.
  it(
    `Reload, pressed straight after typing an answer, brings the new version in ${ATTEMPTS} times of ${ATTEMPTS}, keeping the answer and the progress`,
    { timeout: 400_000 },
    async () => {
      const lesson = new URL(requirePage("lessons/02-quaternion-algebra.html"), server.baseURL).href;
      await page.goto(lesson, { waitUntil: "load" });
      await page.locator(".offline-status").waitFor({ timeout: 60_000 });
      // Some progress to keep: an exercise result, as the store writes it.
      await page.evaluate(() => {
        localStorage.setItem(
          "rotations.progress.v1",
          JSON.stringify({ visited: { "01-complex-numbers": "2026-01-01T00:00:00.000Z" }, exercises: {} }),
        );
      });
      const progressBefore = await page.evaluate(() => localStorage.getItem("rotations.progress.v1"));
      const failed: string[] = [];
      for (let attempt = 1; attempt <= ATTEMPTS; attempt++) {
        // A new version: the lesson page changed (its precache revision with it), and a changed
        // sw.js whose worker, once in control, names itself.
        const lessonFile = join(copy, "lessons/02-quaternion-algebra.html");
        writeFileSync(
          lessonFile,
          readFileSync(lessonFile, "utf8").replace(
            /<meta name="course-version"[^>]*>|<\/head>/u,
            (m) => `<meta name="course-version" content="v${attempt}">${m === "</head>" ? m : ""}`,
          ),
        );
        const swFile = join(copy, "sw.js");
        writeFileSync(
          swFile,
          readFileSync(swFile, "utf8").replace(
            /(url:"lessons\/02-quaternion-algebra\.html",revision:")[^"]*/u,
            `$1v${attempt}`,
          ),
        );
        appendFileSync(
          join(copy, "sw.js"),
          `\nself.addEventListener("message",(e)=>{if(e.data==="version?")e.source.postMessage("v${attempt}")});\n`,
        );
        // A reload left over from a failed attempt may still arrive and abort this visit: once more.
        await page.goto(lesson, { waitUntil: "load" }).catch(() => page.goto(lesson, { waitUntil: "load" }));
        const notice = page.locator(".notice", { hasText: UPDATE_TEXT });
        const offered = await notice.waitFor({ timeout: 30_000 }).then(
          () => true,
          () => false,
        );
        if (!offered) {
          // The last attempt's worker may have taken over late, so there is nothing to offer.
          failed.push(`attempt ${attempt}: no update notice (the previous new version was still pending)`);
          continue;
        }
        await page.evaluate(() => {
          (window as unknown as { beforeReload?: boolean }).beforeReload = true;
        });
        const answer = `(0, ${attempt}, 0.5, 0.5)`;
        const field = page.locator("exercise-product input").first();
        await field.click();
        await field.pressSequentially(answer);
        await notice.getByRole("button", { name: "Reload" }).click();
        // Applied: a new document, controlled by this attempt's worker.
        const applied = await page
          .waitForFunction(
            async (want) => {
              if ((window as unknown as { beforeReload?: boolean }).beforeReload) return false;
              const worker = navigator.serviceWorker.controller;
              if (!worker) return false;
              const said = await new Promise<unknown>((resolve) => {
                const channel = (e: MessageEvent): void => {
                  navigator.serviceWorker.removeEventListener("message", channel);
                  resolve(e.data);
                };
                navigator.serviceWorker.addEventListener("message", channel);
                worker.postMessage("version?");
                setTimeout(resolve, 500, undefined);
              });
              return said === want;
            },
            `v${attempt}`,
            { timeout: APPLIED_GIVE_UP_MS, polling: 250 },
          )
          .then(
            () => true,
            () => false,
          );
        if (!applied) {
          failed.push(`attempt ${attempt}: Reload did not bring version ${attempt} in`);
          continue;
        }
        await page.waitForLoadState("load");
        // Read once the document has its head: on a loaded machine the read could land on the
        // new document before it is parsed, and say "undefined" of a page that is the new one.
        // An old page never gets the meta, so it still fails here (after the wait).
        const shown = await page
          .waitForFunction(
            () => document.querySelector<HTMLMetaElement>('meta[name="course-version"]')?.content,
            undefined,
            { timeout: 10_000, polling: 100 },
          )
          .then(
            (h) => h.jsonValue(),
            () =>
              page.evaluate(
                () => document.querySelector<HTMLMetaElement>('meta[name="course-version"]')?.content,
              ),
          );
        if (shown !== `v${attempt}`) failed.push(`attempt ${attempt}: the page shown is ${String(shown)}`);
        // What was typed survived the reload, in the address and in the field.
        const key = "exercise-1-check.a1";
        const kept = await page.evaluate((k) => new URLSearchParams(location.search).get(k), key);
        if (kept?.replace(/\s+/gu, "") !== answer.replace(/\s+/gu, ""))
          failed.push(`attempt ${attempt}: the typed answer ${answer} came back as ${String(kept)}`);
        expect(await page.evaluate(() => localStorage.getItem("rotations.progress.v1"))).toBe(progressBefore);
      }
      console.log(`update: ${ATTEMPTS - failed.length} of ${ATTEMPTS} reloads applied the new version`);
      expect(failed).toEqual([]);
    },
  );
});

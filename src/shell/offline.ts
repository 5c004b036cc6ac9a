/**
 * The offline course: registers the service worker that vite-plugin-pwa generates
 * (src/content/pwa-plugin.ts), says in the footer once the course works offline, and offers a
 * reload when a new version is waiting.
 *
 * Only in the plain site build: not on the dev server (nothing to precache), not in the SCORM
 * build (`vite build --mode scorm` builds no worker, and an LMS package must register none),
 * not in embed mode (a frame inside someone else's page should not install the whole course).
 */
import { notify } from "../core/notice";
import { FLUSH_URL_EVENT } from "../core/url-state";

/** The worker's file, at the site's root (vite-plugin-pwa's default name). */
const SW_FILE = "sw.js";

/**
 * After Reload, the new worker gets this long to take control before the page says in words
 * that it is still waiting: "a few seconds" to a reader, and far more than an unhindered
 * takeover needs (a few hundred ms here).
 */
const TAKEOVER_TIMEOUT_MS = 3000;

/** Registration waits for an idle moment after load, at most this long. */
const IDLE_TIMEOUT_MS = 5000;

export const OFFLINE_TEXT = "This course works offline on this device.";
export const UPDATE_TEXT = "A new version of the course is ready.";
export const UPDATE_SLOW_TEXT =
  "The new version is taking longer to start. This page reloads by itself as soon as it is ready, and keeps what you typed.";

/** Every build with the worker: `vite build` without `--mode scorm`. */
const WITH_WORKER = import.meta.env.PROD && import.meta.env.MODE !== "scorm";

/**
 * The site's root, from this module's own address: the page entry's chunks all sit in
 * assets/, one level down, whichever page (index.html or lessons/…) loaded them and whatever
 * sub-path the course is served from. (Passed through a variable so that Vite does not take
 * `new URL("…", import.meta.url)` for an asset to bundle.)
 */
function siteRoot(): URL {
  const here = import.meta.url;
  return new URL("../", here);
}

function showOfflineReady(): void {
  const footer = document.querySelector(".site-footer");
  if (!footer || footer.querySelector(".offline-status")) return;
  const line = document.createElement("p");
  line.className = "offline-status";
  line.textContent = OFFLINE_TEXT;
  footer.append(line);
}

function afterLoadAndIdle(run: () => void): void {
  const idle = (): void => {
    if ("requestIdleCallback" in window) requestIdleCallback(run, { timeout: IDLE_TIMEOUT_MS });
    else setTimeout(run, 0);
  };
  if (document.readyState === "complete") idle();
  else window.addEventListener("load", idle, { once: true });
}

async function register(): Promise<void> {
  const root = siteRoot();
  const { Workbox } = await import("workbox-window");
  const wb = new Workbox(new URL(SW_FILE, root).href, { scope: root.pathname });
  // The first install has precached everything by the time it reports "installed".
  wb.addEventListener("installed", (event) => {
    if (!event.isUpdate) showOfflineReady();
  });
  wb.addEventListener("waiting", () => {
    notify(UPDATE_TEXT, {
      action: {
        label: "Reload",
        run: () => {
          // What was just typed reaches the address now, not after a widget's throttle.
          window.dispatchEvent(new Event(FLUSH_URL_EVENT));
          let reloading = false;
          const reload = (): void => {
            if (reloading) return;
            reloading = true;
            location.reload();
          };
          // Reload once the new worker controls the page, or the old files come back. Not
          // "reload anyway" after a timeout: while the new worker is activating, Chromium holds
          // a navigation until it is done, so a forced reload can leave a blank, stuck tab.
          wb.addEventListener("controlling", reload);
          wb.messageSkipWaiting();
          setTimeout(() => {
            if (!reloading) notify(UPDATE_SLOW_TEXT);
          }, TAKEOVER_TIMEOUT_MS);
        },
      },
    });
  });
  const registration = await wb.register();
  if (registration?.active) showOfflineReady();
}

export function setupOffline(embedded: boolean): void {
  if (!WITH_WORKER || embedded || !("serviceWorker" in navigator)) return;
  afterLoadAndIdle(() => {
    register().catch((e: unknown) => {
      // Offline use is a bonus and the page itself works; a browser that refuses workers (a
      // private window, storage blocked) would otherwise show this on every page.
      console.warn("The course could not be saved for offline use:", e);
    });
  });
}

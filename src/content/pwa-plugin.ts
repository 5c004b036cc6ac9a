/**
 * The offline course: vite-plugin-pwa's web app manifest and a generated Workbox service
 * worker that precaches the whole build (every page, the lazy three.js and benchmark worker
 * chunks, CSS, KaTeX's fonts, the icons), plus the two things the plugin cannot know about
 * this site: its icons are drawn here, and its pages sit at two depths (index.html and
 * lessons/…), so the manifest link each page gets must be relative to that page.
 *
 * Registration is not injected: src/shell/offline.ts registers from the page entry, after
 * load, and only in the plain site build (never in embed mode, the SCORM build or dev).
 */
import { readFileSync } from "node:fs";
import type { Plugin } from "vite";
import { VitePWA } from "vite-plugin-pwa";
import { APP_ICONS, ICON_ACCENT, ICON_BACKGROUND, drawIcon } from "./icons";
import { COURSE_TITLE } from "./templates";

export const MANIFEST_FILE = "manifest.webmanifest";

/**
 * three.js is about 540 kB and the largest file; 3 MiB leaves it room to grow while still
 * refusing something absurd (a stray video in public/) that would make the install slow.
 */
const MAX_PRECACHED_FILE = 3 * 1024 * 1024;

/** Draws the icons into the build, where the service worker's glob and the manifest find them. */
function iconsPlugin(): Plugin {
  return {
    name: "course-pwa-icons",
    apply: "build",
    generateBundle() {
      for (const icon of APP_ICONS) {
        this.emitFile({ type: "asset", fileName: icon.src, source: drawIcon(icon.size, icon.content) });
      }
    },
  };
}

/**
 * The plugin links `./manifest.webmanifest` into every page, which from lessons/NN.html
 * would name lessons/manifest.webmanifest. Rewritten here to the site root as seen from
 * each page, so the link also holds under whatever sub-path the course is served from.
 */
function manifestLinkPlugin(): Plugin {
  return {
    name: "course-pwa-manifest-link",
    apply: "build",
    enforce: "post",
    transformIndexHtml: {
      order: "post",
      handler(html, ctx) {
        const depth = ctx.path.replace(/^\/+/u, "").split("/").length - 1;
        const root = "../".repeat(depth);
        return html.replace(/(<link rel="manifest" href=")[^"]*(")/u, `$1${root}${MANIFEST_FILE}$2`);
      },
    },
  };
}

/**
 * The favicon goes into every page as a data: URL. Chromium fetches a page's icon again after
 * each history.replaceState (every widget writes its state that way), and such a fetch through
 * the old service worker could hold the new one's skipWaiting() for many seconds: the update
 * notice's Reload then did nothing (issue 17). An icon that is part of the page is never
 * fetched at all. public/favicon.svg stays for anyone who links to it.
 */
function inlineFaviconPlugin(): Plugin {
  let icon = "";
  return {
    name: "course-pwa-inline-favicon",
    apply: "build",
    enforce: "post",
    buildStart() {
      const svg = readFileSync(new URL("../../public/favicon.svg", import.meta.url), "utf8").trim();
      icon = `data:image/svg+xml,${encodeURIComponent(svg)}`;
    },
    transformIndexHtml: {
      order: "post",
      handler(html) {
        return html.replace(/(<link rel="icon" href=")[^"]*favicon\.svg(")/u, `$1${icon}$2`);
      },
    },
  };
}

export function offlinePlugins(): Plugin[] {
  return [
    iconsPlugin(),
    ...VitePWA({
      // src/shell/offline.ts registers it (after load; not in embed mode) with workbox-window.
      injectRegister: false,
      // A new version waits until the reader chooses to reload (a notice offers it): reloading
      // by itself could throw away an answer being typed in an exercise.
      registerType: "prompt",
      manifestFilename: MANIFEST_FILE,
      includeManifestIcons: false,
      manifest: {
        name: COURSE_TITLE,
        short_name: "Rotations",
        description:
          "An interactive course on rotations in 3D: complex numbers, quaternions, gimbal lock and slerp.",
        lang: "en",
        // Relative to the manifest, which sits at the site's root: the course works from any sub-path.
        start_url: "./index.html",
        scope: "./",
        id: "./index.html",
        display: "standalone",
        theme_color: ICON_ACCENT,
        background_color: ICON_BACKGROUND,
        icons: APP_ICONS.map(({ src, sizes, type, purpose }) => ({ src, sizes, type, purpose })),
      },
      workbox: {
        // Everything the course shows: the pages, every chunk (the lazy three.js and the
        // slerp benchmark's worker included), the CSS, KaTeX's woff2 fonts, images, icons.
        globPatterns: ["**/*.{html,js,css,woff2,svg,png}"],
        // Vite's build manifest is for tools, not readers.
        globIgnores: [".vite/**"],
        maximumFileSizeToCacheInBytes: MAX_PRECACHED_FILE,
        // Each page is precached under its own URL, so no navigation fallback: an address that
        // is not a page must stay a "not found", not turn into the course map.
        navigateFallback: null,
        // The query string is page state (?theme=dark, ?present, widget values, embed.html's
        // ?widget=): the same file whatever it says, so it is ignored when matching the cache.
        ignoreURLParametersMatching: [/.*/u],
        directoryIndex: "index.html",
        cleanupOutdatedCaches: true,
        // Hashed file names already change with their content; only the pages need a revision.
        dontCacheBustURLsMatching: /^assets\//u,
        sourcemap: false,
      },
    }),
    manifestLinkPlugin(),
    inlineFaviconPlugin(),
  ];
}

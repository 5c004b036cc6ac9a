/**
 * Loads the module of each widget present on a page, by dynamic import, so that a page
 * without a 3D widget never downloads three.js, and a page with one downloads it only when
 * the reader gets near it. A widget whose module is not written yet keeps the build's
 * fallback text.
 */
import { notify } from "../core/notice";
import type { WidgetName } from "../core/schema";
import { WIDGETS } from "../core/schema";

const MODULES: Partial<Record<WidgetName, () => Promise<unknown>>> = {
  "complex-plane": () => import("./complex-plane/index"),
  "hamilton-table": () => import("./hamilton-table/index"),
  "quat-calculator": () => import("./quat-calculator/index"),
  "exercise-product": () => import("./exercise-product/index"),
  "exercise-rotation": () => import("./exercise-rotation/index"),
  "exercise-interp": () => import("./exercise-interp/index"),
  "axis-angle": () => import("./axis-angle/index"),
  "compose-order": () => import("./compose-order/index"),
  "rotate-vector": () => import("./rotate-vector/index"),
  "gimbal-lock": () => import("./gimbal-lock/index"),
  "shortest-arc": () => import("./shortest-arc/index"),
  "slerp-sphere": () => import("./slerp-sphere/index"),
  "rotation-average": () => import("./rotation-average/index"),
  "fk-chain": () => import("./fk-chain/index"),
  "ik-ccd": () => import("./ik-ccd/index"),
  "convention-table": () => import("./convention-table/index"),
};

/** The widgets that have a module; the others are left as their fallback text. */
export const BUILT = Object.keys(MODULES) as readonly WidgetName[];

/** The widget names that occur under `root`, in schema order. */
export function widgetNamesIn(root: ParentNode): WidgetName[] {
  return (Object.keys(WIDGETS) as WidgetName[]).filter((name) => root.querySelector(name) !== null);
}

/**
 * How close to the viewport a 3D widget must come before its module loads. three.js and a
 * WebGL context cost about a second of main-thread work on a phone, which a page should not
 * pay for a view the reader never scrolls to; a screen's worth of margin hides the wait.
 */
const NEAR = "100% 0px";

function say(name: WidgetName, root: ParentNode): void {
  // Honest about it: without a module the description is all there is, for now.
  for (const el of root.querySelectorAll(`${name} .widget-loading`)) {
    el.textContent =
      "The interactive version of this widget is not built yet: the description above says what it will show.";
    el.classList.add("widget-not-built");
  }
}

async function load(name: WidgetName): Promise<void> {
  const module = MODULES[name];
  if (!module) return;
  try {
    await module();
  } catch {
    notify(`The ${WIDGETS[name].title} could not load; its description is shown instead.`);
  }
}

/**
 * Loads the widgets under `root`: 2D widgets at once, 3D widgets when one of their elements
 * comes near the viewport (or is shown, in presentation mode). The promise settles when the
 * widgets in view at the start have loaded, so that the page can then settle on its #hash.
 */
export async function loadWidgets(root: ParentNode = document): Promise<void> {
  const now: Promise<void>[] = [];
  const later: WidgetName[] = [];
  for (const name of widgetNamesIn(root)) {
    if (!MODULES[name]) say(name, root);
    else if (WIDGETS[name].needs3d && typeof IntersectionObserver === "function") later.push(name);
    else now.push(load(name));
  }
  if (later.length > 0) now.push(whenNear(root, later));
  await Promise.all(now);
}

/** Loads each name's module once any of its elements is near the viewport; settles after the first look. */
function whenNear(root: ParentNode, names: WidgetName[]): Promise<void> {
  return new Promise((resolve) => {
    const waiting = new Set(names);
    let first = true;
    const observer = new IntersectionObserver(
      (entries) => {
        const jobs: Promise<void>[] = [];
        for (const entry of entries) {
          const name = entry.target.localName as WidgetName;
          if (!entry.isIntersecting || !waiting.has(name)) continue;
          waiting.delete(name);
          for (const el of root.querySelectorAll(name)) observer.unobserve(el);
          jobs.push(load(name));
        }
        if (waiting.size === 0) observer.disconnect();
        if (first) {
          first = false;
          void Promise.all(jobs).then(() => {
            resolve();
          });
        }
      },
      { rootMargin: NEAR },
    );
    for (const name of names) for (const el of root.querySelectorAll(name)) observer.observe(el);
  });
}

/**
 * Loads the modules of the widgets under `root` now, near the viewport or not: the deck calls
 * it for the next slide, so that its demo is ready when the clicker gets there. A 3D view
 * made this way takes no WebGL context until it is on screen (src/scene/view.ts).
 */
export function preloadWidgets(root: ParentNode): Promise<void> {
  return Promise.all(widgetNamesIn(root).map((name) => load(name))).then(() => undefined);
}

/**
 * Loads the module of each widget present on a page, by dynamic import, so that a page
 * without a 3D widget never downloads three.js. A widget whose module is not written yet
 * keeps the build's fallback text.
 */
import { notify } from "../shell/notice";
import type { WidgetName } from "./schema";
import { WIDGETS } from "./schema";

const MODULES: Partial<Record<WidgetName, () => Promise<unknown>>> = {
  "complex-plane": () => import("./complex-plane/index"),
  "hamilton-table": () => import("./hamilton-table/index"),
  "quat-calculator": () => import("./quat-calculator/index"),
  "exercise-product": () => import("./exercise-product/index"),
  "axis-angle": () => import("./axis-angle/index"),
};

/** The widgets that have a module; the others are left as their fallback text. */
export const BUILT = Object.keys(MODULES) as readonly WidgetName[];

/** The widget names that occur under `root`, in schema order. */
export function widgetNamesIn(root: ParentNode): WidgetName[] {
  return (Object.keys(WIDGETS) as WidgetName[]).filter((name) => root.querySelector(name) !== null);
}

export async function loadWidgets(root: ParentNode = document): Promise<void> {
  const jobs = widgetNamesIn(root).map(async (name) => {
    const load = MODULES[name];
    if (!load) {
      // Honest about it: without a module the description is all there is, for now.
      for (const el of root.querySelectorAll(`${name} .widget-loading`)) {
        el.textContent =
          "The interactive version of this widget is not built yet: the description above says what it will show.";
        el.classList.add("widget-not-built");
      }
      return;
    }
    try {
      await load();
    } catch {
      notify(`The ${WIDGETS[name].title} could not load; its description is shown instead.`);
    }
  });
  await Promise.all(jobs);
}

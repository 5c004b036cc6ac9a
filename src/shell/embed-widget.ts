/**
 * The entry of embed.html?widget=NAME&NAME.attr=…: one widget alone, for an LMS frame.
 * Its state comes from the URL, prefixed by its name, exactly as on a lesson page.
 */
import "./base.css";
import "./print.css";
import "katex/dist/katex.min.css";
import { loadWidgets } from "../widgets/load";
import { WIDGETS, isWidgetName } from "../widgets/schema";
import { setupEmbed } from "./embed";
import { notify } from "./notice";
import { setupTheme } from "./theme";
import { currentEntries, quoteForNotice, shellParam } from "./url-state";

function start(): void {
  const entries = currentEntries();
  const name = shellParam(entries, "widget") ?? "";
  // Without ?widget= the page is the list of widgets, read like any other page.
  setupTheme(shellParam(entries, "theme"), name === "" ? document.getElementById("toolbar") : null);
  if (name === "") return;
  if (!isWidgetName(name)) {
    notify(
      `Ignored ?widget=${quoteForNotice(name)}: there is no such widget. Known: ${Object.keys(WIDGETS).join(", ")}.`,
    );
    return;
  }
  setupEmbed();
  const host = document.getElementById("embed-root") ?? document.querySelector("main") ?? document.body;
  // The page's own text (its heading, the list of widgets) is for ?widget-less visits.
  for (const sibling of host.parentElement?.children ?? []) {
    if (sibling !== host && sibling instanceof HTMLElement) sibling.hidden = true;
  }
  const widget = document.createElement(name);
  widget.id = name;
  const fallback = document.createElement("p");
  fallback.className = "widget-fallback";
  fallback.textContent = WIDGETS[name].description;
  widget.append(fallback);
  host.append(widget);
  document.title = `${WIDGETS[name].title} — Rotations in 3D`;
  void loadWidgets(host);
}

start();

/**
 * The entry of embed.html?widget=NAME&NAME.attr=…: one widget alone, for an LMS frame.
 * Its state comes from the URL, prefixed by its name, exactly as on a lesson page.
 */
import "./base.css";
import "./print.css";
import "katex/dist/katex.min.css";
import { BUILT, loadWidgets } from "../widgets/load";
import { WIDGETS, isWidgetName } from "../core/schema";
import { setupEmbed } from "./embed";
import { notify } from "../core/notice";
import { setupTheme } from "./theme";
import { setupConvention } from "./convention";
import { currentEntries, quoteForNotice, shellParam } from "../core/url-state";

function start(): void {
  const entries = currentEntries();
  const name = shellParam(entries, "widget") ?? "";
  // Without ?widget= the page is the list of widgets, read like any other page.
  setupTheme(shellParam(entries, "theme"), name === "" ? document.getElementById("toolbar") : null);
  if (name === "") return;
  if (!isWidgetName(name)) {
    notify(
      `Ignored ?widget=${quoteForNotice(name)}: there is no such widget. Known: ${Object.keys(WIDGETS).join(", ")}.`,
      { ignored: "?widget" },
    );
    return;
  }
  setupEmbed();
  // A course that teaches with Unity embeds ?widget=…&convention=unity: no toolbar, the link says it.
  setupConvention(shellParam(entries, "convention"), null);
  const host = document.getElementById("embed-root") ?? document.querySelector("main") ?? document.body;
  // The page's own text (its heading, the list of widgets) is for ?widget-less visits.
  for (const sibling of host.parentElement?.children ?? []) {
    if (sibling !== host && sibling instanceof HTMLElement) sibling.hidden = true;
  }
  const spec = WIDGETS[name];
  const widget = document.createElement(name);
  widget.id = name;
  // The same fallback as the build writes into a lesson: the title, the description, and a
  // line that load.ts replaces when the widget has no module yet.
  const fallback = document.createElement("div");
  fallback.className = "widget-fallback";
  const about = document.createElement("p");
  const title = document.createElement("strong");
  title.textContent = `${spec.title}.`;
  about.append(title, ` ${spec.description}`);
  const loading = document.createElement("p");
  loading.className = "widget-loading";
  loading.textContent = "The interactive view loads with the page's script.";
  fallback.append(about, loading);
  widget.append(fallback);
  if (!BUILT.includes(name)) {
    // Nothing interactive will replace the fallback: the page needs a heading of its own.
    const heading = document.createElement("h1");
    heading.className = "embed-title";
    heading.textContent = spec.title;
    host.append(heading);
  }
  host.append(widget);
  document.title = `${spec.title} — Rotations in 3D`;
  void loadWidgets(host);
}

start();

/**
 * The entry of every built page: the shell first (theme, embed mode, progress, toolbar,
 * deep links, presentation or presenter view), then the widgets present on the page.
 */
import "./base.css";
import "../content/content.css";
import "./print.css";
import "katex/dist/katex.min.css";
import { loadWidgets, widgetNamesIn } from "../widgets/load";
import { setupCourseMap } from "./course-map";
import { setupEmbed } from "./embed";
import { notify } from "./notice";
import { addPresentButton, setupPresentation } from "./present";
import { setupPresenterView } from "./presenter";
import { visit } from "./progress";
import { lessonSections, pageSlug } from "./sections";
import { setupShare } from "./share";
import { setupTheme } from "./theme";
import { currentEntries, followSections, quoteForNotice, shellParam, unknownKeys } from "./url-state";

function widgetIds(): string[] {
  return widgetNamesIn(document).flatMap((name) =>
    [...document.querySelectorAll(name)].map((el) => (el.id === "" ? name : el.id)),
  );
}

function start(): void {
  const entries = currentEntries();
  const has = (key: string): boolean => shellParam(entries, key) !== undefined;
  const toolbar = document.getElementById("toolbar");

  setupTheme(shellParam(entries, "theme"), toolbar);
  if (has("embed")) setupEmbed();

  const isLesson = document.body.classList.contains("page-lesson");
  const slug = pageSlug();
  if (isLesson && slug !== "") visit(slug);
  setupCourseMap();

  for (const { key, message } of unknownKeys(entries, widgetIds())) {
    notify(`Ignored ?${quoteForNotice(key)}: ${message}`);
  }

  const sections = lessonSections();
  if (has("presenter")) {
    setupPresenterView();
  } else {
    const presentation = setupPresentation(has("present"));
    if (toolbar) {
      if (presentation && !has("embed")) addPresentButton(toolbar, presentation);
      setupShare(toolbar);
    }
    followSections(sections);
  }

  void loadWidgets(document);
}

start();

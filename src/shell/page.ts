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
import { notify } from "../core/notice";
import { setupOffline } from "./offline";
import { addPresentButton, setupPresentation } from "./present";
import { setupPresenterView } from "./presenter";
import { followSections, settleOnHash } from "./follow";
import { lessonSections, pageSlug } from "./sections";
import { setupScrollables } from "./scrollables";
import { setupShare } from "./share";
import { setupTheme } from "./theme";
import { setupConvention } from "./convention";
import { setupKeyHelp } from "./key-help";
import {
  clearHash,
  currentEntries,
  quoteForNotice,
  shellParam,
  unknownHashNotice,
  unknownKeys,
} from "../core/url-state";
import { setupVisit } from "./visit";
import { FRAME_NAME as SCORM_FRAME_NAME } from "../lms/messages";
import { launchFrameStorageKey } from "../lms/learner";
import { useStorageKey } from "../core/progress";

function widgetIds(): string[] {
  return widgetNamesIn(document).flatMap((name) =>
    [...document.querySelectorAll(name)].map((el) => (el.id === "" ? name : el.id)),
  );
}

/** A hash that names nothing on the page is said, and dropped, so Copy link does not pass it on. */
function checkHash(): void {
  const problem = unknownHashNotice(location.hash, (id) => document.getElementById(id) !== null);
  if (problem === undefined) return;
  notify(problem);
  clearHash();
}

function start(): void {
  // In the SCORM launch page's frame the progress is the LMS learner's own, chosen before
  // anything (the visit, the course map, an exercise) reads or writes it.
  if (import.meta.env.MODE === "scorm" && window.name === SCORM_FRAME_NAME) {
    useStorageKey(launchFrameStorageKey());
  }
  const entries = currentEntries();
  const has = (key: string): boolean => shellParam(entries, key) !== undefined;
  const toolbar = document.getElementById("toolbar");

  setupTheme(shellParam(entries, "theme"), toolbar);
  // Before any widget reads its state: they read links and show numbers in this convention.
  setupConvention(shellParam(entries, "convention"), toolbar);
  if (has("embed")) setupEmbed();

  const isLesson = document.body.classList.contains("page-lesson");
  const sections = lessonSections();
  if (isLesson) setupVisit(pageSlug(), sections);
  setupCourseMap();
  setupScrollables();

  for (const { key, message } of unknownKeys(entries, widgetIds())) {
    notify(`Ignored ?${quoteForNotice(key)}: ${message}`, { ignored: `?${quoteForNotice(key)}` });
  }
  checkHash();
  window.addEventListener("hashchange", checkHash);

  if (has("presenter")) {
    setupPresenterView();
  } else {
    const presentation = setupPresentation(has("present"), has("print-pdf"));
    if (toolbar) {
      if (presentation && !has("embed")) addPresentButton(toolbar, presentation);
      setupShare(toolbar);
    }
    setupKeyHelp(toolbar);
    followSections(sections);
  }

  settleOnHash(loadWidgets(document));
  // Last, and itself waiting for load and an idle moment: precaching the course (three.js
  // included) must not compete with what this page needs first.
  setupOffline(has("embed"));

  // Only the SCORM build has the reporter, and only its launch page's frame loads it.
  if (import.meta.env.MODE === "scorm" && window.name === SCORM_FRAME_NAME) {
    void import("../lms/frame-report")
      .then((m) => {
        if (m.inLaunchFrame()) m.startReporting();
      })
      .catch(() => undefined);
  }
}

start();

/** Which built pages the tests work on, and small helpers for their URLs and DOM. */
import { existsSync } from "node:fs";
import { inject } from "vitest";
import type { Page } from "playwright-core";
import "../setup/context";

/**
 * Whether a widget's module exists yet. The lesson engine places every widget of the
 * lecture, and their modules arrive issue by issue; until then a widget shows its
 * description and says it is not built yet (src/widgets/load.ts).
 */
export function isBuilt(name: string): boolean {
  return existsSync(new URL(`../../../src/widgets/${name}/index.ts`, import.meta.url));
}

/** What an unbuilt widget says in place of its interactive view. */
export const NOT_BUILT = /not built yet/u;

/** The lesson the deep-link and presentation tests use: it has the algebra widgets. */
export const ALGEBRA_LESSON = "lessons/02-quaternion-algebra.html";

export function lessonPages(): string[] {
  return inject("pages").filter((p) => /^lessons\/\d\d-[^/]+\.html$/u.test(p));
}

/** Fails, naming what is missing, when the build has not produced `path`. */
export function requirePage(path: string): string {
  const pages = inject("pages");
  if (!pages.includes(path)) {
    throw new Error(`The build has no ${path} (it has: ${pages.join(", ")}).`);
  }
  return path;
}

export function withQuery(path: string, query: string): string {
  const [before, hash] = path.split("#", 2) as [string, string | undefined];
  const joined = before.includes("?") ? `${before}&${query}` : `${before}?${query}`;
  return hash === undefined ? joined : `${joined}#${hash}`;
}

export interface SectionState {
  presenting: boolean;
  /** The deck's slides, by id (`why`, `why.2`), and those shown and current. */
  slides: string[];
  shownSlides: string[];
  currentSlides: string[];
  /** The deck's corner: "5 / 23", and "Step 2 / 5" or "" when the slide has no steps. */
  position: string;
  steps: string;
  blanked: boolean;
  ids: string[];
  /** Sections not hidden, by id. */
  shown: string[];
  /** Sections with the class is-current. */
  current: string[];
  hash: string;
}

export function sectionState(page: Page): Promise<SectionState> {
  return page.evaluate(() => {
    const sections = [...document.querySelectorAll<HTMLElement>("section.lesson-section")];
    const slides = [...document.querySelectorAll<HTMLElement>("section.lesson-section > .slide")];
    const html = document.documentElement;
    const steps = document.querySelector<HTMLElement>(".deck-steps");
    return {
      presenting: html.classList.contains("presenting"),
      slides: slides.map((s) => s.dataset.slide ?? ""),
      shownSlides: slides.filter((s) => s.checkVisibility()).map((s) => s.dataset.slide ?? ""),
      currentSlides: slides
        .filter((s) => s.classList.contains("is-current"))
        .map((s) => s.dataset.slide ?? ""),
      position: document.querySelector(".deck-position")?.textContent ?? "",
      steps: steps && !steps.hidden ? steps.textContent : "",
      blanked: html.classList.contains("blanked"),
      ids: sections.map((s) => s.id),
      shown: sections.filter((s) => !s.hidden && s.checkVisibility()).map((s) => s.id),
      current: sections.filter((s) => s.classList.contains("is-current")).map((s) => s.id),
      hash: location.hash,
    };
  });
}

/** Whether the current slide has steps (a :::steps block, a widget's), which take a key before the slide does. */
export function currentSectionHasSteps(page: Page): Promise<boolean> {
  return page.evaluate(() => {
    const slide =
      document.querySelector(".slide.is-current") ??
      document.querySelector("section.lesson-section.is-current");
    return (
      slide?.querySelector(".steps") != null ||
      [...(slide?.querySelectorAll("*") ?? [])].some((el) =>
        Object.hasOwn(Object.getPrototypeOf(el) as object, "step"),
      )
    );
  });
}

/** The text a reader sees, whitespace folded. */
export function visibleText(page: Page, selector = "body"): Promise<string> {
  return page
    .locator(selector)
    .first()
    .evaluate((el) => (el as HTMLElement).innerText.replace(/\s+/g, " ").trim());
}

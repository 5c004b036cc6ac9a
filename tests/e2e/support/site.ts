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
    const html = document.documentElement;
    return {
      presenting: html.classList.contains("presenting"),
      blanked: html.classList.contains("blanked"),
      ids: sections.map((s) => s.id),
      shown: sections.filter((s) => !s.hidden && s.checkVisibility()).map((s) => s.id),
      current: sections.filter((s) => s.classList.contains("is-current")).map((s) => s.id),
      hash: location.hash,
    };
  });
}

/** Whether a widget in the current section overrides step(), and may take a key before the slide does. */
export function currentSectionHasSteps(page: Page): Promise<boolean> {
  return page.evaluate(() =>
    [...document.querySelectorAll("section.lesson-section.is-current *")].some((el) =>
      Object.hasOwn(Object.getPrototypeOf(el) as object, "step"),
    ),
  );
}

/** The text a reader sees, whitespace folded. */
export function visibleText(page: Page, selector = "body"): Promise<string> {
  return page
    .locator(selector)
    .first()
    .evaluate((el) => (el as HTMLElement).innerText.replace(/\s+/g, " ").trim());
}

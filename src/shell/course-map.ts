/**
 * The course map's live parts: each lesson card says whether the student has visited it,
 * and the four wishes tick off as the lessons that fulfil them are visited. Progress comes
 * from the one store, progress.ts; the cards and wishes are rendered at build time.
 */
import type { Progress } from "../core/progress";
import { read, subscribe } from "../core/progress";

export interface WishState {
  readonly done: boolean;
  /** For a screen reader and the sighted alike: "done", "1 of 2 lessons", "not yet". */
  readonly label: string;
}

/** A wish is fulfilled once every lesson that fulfils it has been visited. */
export function wishState(lessons: readonly string[], progress: Progress): WishState {
  const seen = lessons.filter((slug) => Object.hasOwn(progress.visited, slug)).length;
  if (lessons.length > 0 && seen === lessons.length) return { done: true, label: "done" };
  if (seen === 0) return { done: false, label: "not yet" };
  return { done: false, label: `${seen} of ${lessons.length} lessons` };
}

export function visitedLabel(iso: string | undefined, locale?: string): string {
  if (iso === undefined) return "Not visited yet";
  const date = new Date(iso);
  return `Visited on ${date.toLocaleDateString(locale, { day: "numeric", month: "short", year: "numeric" })}`;
}

/**
 * The lesson's exercise results, from the ids exercises record under ("02-…/exercise-1"),
 * each by its exercise's title (`titles`, by section id; the section id in words where the
 * build gave none): "Exercise 1: q1 q2 and q2 q1: 2 of 2". Empty when none is recorded.
 */
export function exercisesLabel(
  slug: string,
  progress: Progress,
  titles: Readonly<Record<string, string>> = {},
): string {
  return Object.entries(progress.exercises)
    .filter(([id]) => id.startsWith(`${slug}/`))
    .map(([id, r]) => {
      const section = id.slice(slug.length + 1);
      const title = Object.hasOwn(titles, section) ? titles[section] : undefined;
      return `${title ?? section.replace(/-/gu, " ")}: ${r.score} of ${r.max}`;
    })
    .sort()
    .join("; ");
}

/** The titles the build wrote on a lesson card; none if the attribute is missing or not an object. */
function titlesOf(el: HTMLElement): Record<string, string> {
  try {
    const parsed: unknown = JSON.parse(el.dataset.exerciseTitles ?? "{}");
    if (typeof parsed !== "object" || parsed === null) return {};
    return Object.fromEntries(
      Object.entries(parsed).filter((e): e is [string, string] => typeof e[1] === "string"),
    );
  } catch {
    return {};
  }
}

function show(progress: Progress): void {
  for (const el of document.querySelectorAll<HTMLElement>("[data-progress-for]")) {
    const slug = el.dataset.progressFor ?? "";
    const iso = Object.hasOwn(progress.visited, slug) ? progress.visited[slug] : undefined;
    const exercises = exercisesLabel(slug, progress, titlesOf(el));
    el.textContent =
      visitedLabel(iso) + (exercises === "" ? "" : `. ${exercises[0]!.toUpperCase()}${exercises.slice(1)}.`);
    el.closest(".lesson-card")?.toggleAttribute("data-visited", iso !== undefined);
  }
  for (const li of document.querySelectorAll<HTMLElement>(".wish[data-lessons]")) {
    const lessons = (li.dataset.lessons ?? "").split(" ").filter((s) => s !== "");
    const state = wishState(lessons, progress);
    li.toggleAttribute("data-done", state.done);
    const label = li.querySelector(".wish-state");
    if (label) label.textContent = state.label;
  }
}

export function setupCourseMap(): void {
  if (!document.body.classList.contains("page-map")) return;
  show(read());
  // Another tab finishing a lesson updates this one too.
  subscribe(show);
}

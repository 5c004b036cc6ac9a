/**
 * The whole site at build time: every lesson and page rendered from Markdown, checked
 * against each other (links to lessons and sections that exist, errata placed in their
 * lesson), and turned into the HTML of each output file. Used by the Vite plugin for the
 * build and the dev server, and by the content tests.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import { ERRATA } from "./errata";
import type { Erratum } from "./errata";
import { ContentError, escapeHtml, renderDoc } from "./markdown";
import type { Doc, RenderOptions } from "./markdown";
import * as T from "./templates";
import { exerciseTitlesIn } from "../widgets/exercise-titles";
import { WIDGETS } from "../core/schema";
import type { WidgetName } from "../core/schema";

export interface LessonEntry {
  /** "01-complex-numbers" */
  readonly slug: string;
  readonly number: number;
  readonly doc: Doc;
  readonly needs3d: boolean;
}

export interface PageEntry {
  /** "privacy" */
  readonly slug: string;
  readonly doc: Doc;
}

export interface Site {
  readonly lessons: readonly LessonEntry[];
  readonly pages: readonly PageEntry[];
  /** Output path (relative to the site root, "lessons/01-complex-numbers.html") → its HTML. */
  readonly files: ReadonlyMap<string, () => string>;
}

const LESSON_FILE = /^(\d\d)-[a-z0-9-]+\.md$/u;
const PAGE_FILE = /^[a-z][a-z0-9-]*\.md$/u;

/** The pages that are not Markdown: the course map is index.html itself. */
export const GENERATED_PAGES = ["errata.html", "embed.html"] as const;

export function loadSite(root: string): Site {
  const lessonDir = join(root, "lessons");
  const pageDir = join(root, "src", "content", "pages");
  const rel = (path: string) => relative(root, path);

  const lessonFiles = listMarkdown(lessonDir, LESSON_FILE);
  const slugs = lessonFiles.map((f) => f.replace(/\.md$/u, ""));
  const lessons: LessonEntry[] = lessonFiles.map((f, i) => {
    const slug = slugs[i]!;
    const doc = renderDoc(readFileSync(join(lessonDir, f), "utf8"), rel(join(lessonDir, f)), {
      erratum: (id) => T.erratumHtml(findErratum(id, slug)),
      lessonHref: (s) => `${s}.html`,
    } satisfies RenderOptions);
    return {
      slug,
      number: Number(f.slice(0, 2)),
      doc,
      needs3d: doc.widgets.some((w) => WIDGETS[w.name as WidgetName].needs3d),
    };
  });
  const pages: PageEntry[] = listMarkdown(pageDir, PAGE_FILE).map((f) => ({
    slug: f.replace(/\.md$/u, ""),
    doc: renderDoc(readFileSync(join(pageDir, f), "utf8"), rel(join(pageDir, f)), {
      lessonHref: (s) => `lessons/${s}.html`,
    }),
  }));

  checkLinks(lessons, pages);
  checkErrata(lessons);

  const model = siteModel(lessons, pages);

  const files = new Map<string, () => string>();
  lessons.forEach((l, i) => {
    files.set(`lessons/${l.slug}.html`, () => T.lessonPage(model, l, lessons[i - 1], lessons[i + 1]));
  });
  for (const p of pages) files.set(`${p.slug}.html`, () => T.textPage(model, p));
  files.set("errata.html", () => T.errataPage(model, ERRATA));
  files.set("embed.html", () => T.embedPage(model));
  return { lessons, pages, files };
}

/** What the templates need to know of every lesson and page: the course map, the footer. */
export function siteModel(lessons: readonly LessonEntry[], pages: readonly PageEntry[]): T.SiteModel {
  return {
    lessons: lessons.map((l) => ({
      slug: l.slug,
      number: l.number,
      title: l.doc.meta.title,
      summary: l.doc.meta.summary,
      goals: l.doc.meta.goals,
      wishes: l.doc.meta.wishes,
      exercises: exerciseTitlesIn(l.doc.sections),
    })),
    pages: pages.map((p) => ({ slug: p.slug, title: p.doc.meta.title })),
  };
}

function listMarkdown(dir: string, pattern: RegExp): string[] {
  let names: string[];
  try {
    names = readdirSync(dir);
  } catch {
    return [];
  }
  return names.filter((n) => pattern.test(n)).sort();
}

function findErratum(id: string, lesson: string): Erratum {
  const e = ERRATA.find((x) => x.id === id);
  if (!e) throw new Error(`no erratum "${id}" in src/content/errata.ts`);
  if (e.lesson !== lesson) throw new Error(`erratum "${id}" belongs to lesson ${e.lesson}, not ${lesson}`);
  return e;
}

function checkLinks(lessons: readonly LessonEntry[], pages: readonly PageEntry[]): void {
  const sectionsOf = new Map(lessons.map((l) => [l.slug, new Set(l.doc.sections.map((s) => s.id))]));
  for (const { doc } of [...lessons, ...pages]) {
    for (const link of doc.links) {
      const sections = sectionsOf.get(link.target);
      if (!sections)
        throw new ContentError(
          doc.file,
          link.line,
          `link to a lesson that does not exist: ${link.target}.md`,
        );
      if (link.hash && !sections.has(link.hash)) {
        throw new ContentError(
          doc.file,
          link.line,
          `${link.target}.md has no section #${link.hash}: its sections are ${[...sections].join(", ")}`,
        );
      }
    }
  }
}

/** Every erratum is shown in its lesson, as the issue asks, not only on the errata page. */
function checkErrata(lessons: readonly LessonEntry[]): void {
  if (lessons.length === 0) return;
  for (const e of ERRATA) {
    const lesson = lessons.find((l) => l.slug === e.lesson);
    if (!lesson)
      throw new ContentError("src/content/errata.ts", 1, `erratum "${e.id}" names no lesson: ${e.lesson}`);
    if (!lesson.doc.errata.includes(e.id)) {
      throw new ContentError(
        lesson.doc.file,
        1,
        `erratum "${e.id}" is not placed: add :::erratum ${e.id} and ::: to the lesson`,
      );
    }
  }
}

export { escapeHtml };

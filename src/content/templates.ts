/**
 * The HTML around the rendered Markdown: head (with the CSP), header, table of contents,
 * pager, footer, and the generated pages (errata, embed). Strings only, built at build time;
 * every piece of text from the content is escaped here or was rendered by markdown-it.
 */
import type { Erratum } from "./errata";
import { escapeHtml as esc, renderInline } from "./markdown";
import type { Doc, Wish } from "./markdown";
import { WIDGETS } from "../core/schema";

export interface SiteModel {
  readonly lessons: readonly {
    readonly slug: string;
    readonly number: number;
    readonly title: string;
    readonly summary: string;
    readonly goals: readonly string[];
    readonly wishes: readonly Wish[];
    /** The lesson's checked exercises' titles, by section id. */
    readonly exercises?: Readonly<Record<string, string>>;
  }[];
  readonly pages: readonly { readonly slug: string; readonly title: string }[];
}

interface LessonLike {
  readonly slug: string;
  readonly number: number;
  readonly doc: Doc;
  readonly needs3d: boolean;
}

/**
 * Scripts from this site only; inline styles allowed because KaTeX's output uses style
 * attributes; nothing from another origin. (frame-ancestors cannot be set from a meta tag,
 * which is as well: an LMS must be able to frame the pages.)
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "media-src 'self'",
  "worker-src 'self'",
  "frame-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join("; ");

export const COURSE_TITLE = "Rotations in 3D";
export const CREDIT =
  "After the lecture “03. Rotations in 3D (part 2)” of the course Computer Graphics, by Dr Joan Llobera (joanllobera@enti.cat).";

export const WISH_TEXT: Readonly<Record<Wish, string>> = {
  compact: "A compact representation",
  calculation: "Simple calculation",
  composition: "Robust composition",
  interpolation: "Robust interpolation",
};

interface Frame {
  readonly title: string;
  readonly description: string;
  readonly bodyClass: string;
  readonly dataPage: string;
  /** "" at the top level, "../" in lessons/. */
  readonly root: string;
  readonly needs3d: boolean;
  readonly main: string;
  readonly toc?: string;
  readonly pager?: string;
  readonly entry?: string;
}

/**
 * The two KaTeX faces nearly every formula uses, fetched with the page rather than when the
 * CSS is applied: text set in the fallback face and then swapped made errata.html shift
 * (Lighthouse CLS up to 0.3).
 */
const MATH_FONTS = ["KaTeX_Main-Regular", "KaTeX_Math-Italic"]
  .map(
    (f) =>
      `<link rel="preload" as="font" type="font/woff2" crossorigin href="/node_modules/katex/dist/fonts/${f}.woff2" />`,
  )
  .join("\n    ");

export function head(title: string, description: string, entry = "/src/shell/page.ts", math = false): string {
  return `<meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <meta http-equiv="Content-Security-Policy" content="${CSP}" />
    <meta name="description" content="${esc(description)}" />
    <meta name="color-scheme" content="light dark" />
    <title>${esc(title)}</title>
    <link rel="icon" href="/favicon.svg" type="image/svg+xml" />${math ? `\n    ${MATH_FONTS}` : ""}
    <script type="module" src="${entry}"></script>`;
}

export function courseData(model: SiteModel, root: string): string {
  const data = {
    root,
    lessons: model.lessons.map((l) => ({
      slug: l.slug,
      number: l.number,
      title: l.title,
      url: `${root}lessons/${l.slug}.html`,
      wishes: l.wishes,
    })),
  };
  // "<" escaped so that no text can close the script element.
  const json = JSON.stringify(data).replace(/</gu, "\\u003c");
  return `<script type="application/json" id="course-data">${json}</script>`;
}

export function siteHeader(root: string, extra = ""): string {
  return `<a class="skip-link" href="#content">Skip to the content</a>
    <header class="site-header">
      <a class="site-title" href="${root}index.html">${COURSE_TITLE}</a>
      ${extra}
      <div class="toolbar" id="toolbar"></div>
    </header>`;
}

export function siteFooter(model: SiteModel, root: string): string {
  const pageLinks = model.pages
    .map((p) => `<li><a href="${root}${p.slug}.html">${esc(p.title)}</a></li>`)
    .join("");
  return `<footer class="site-footer">
      <p class="credit">${esc(CREDIT)} The slides' portraits are left out: this course is text only.</p>
      <ul class="footer-links">
        <li><a href="${root}index.html">Course map</a></li>
        <li><a href="${root}errata.html">Errata</a></li>
        ${pageLinks}
      </ul>
    </footer>
    <div id="notices" class="notices" role="status" aria-live="polite"></div>`;
}

function frame(model: SiteModel, f: Frame): string {
  return `<!doctype html>
<html lang="en">
  <head>
    ${head(f.title, f.description, f.entry, f.main.includes('class="katex'))}
  </head>
  <body class="page ${f.bodyClass}" data-page="${esc(f.dataPage)}" data-needs-3d="${f.needs3d}">
    ${siteHeader(f.root)}
    <div class="layout">
      ${f.toc ?? ""}
      <main id="content" class="${f.bodyClass === "page-lesson" ? "lesson" : "text"}" tabindex="-1">
${f.main}
      </main>
    </div>
    ${f.pager ?? ""}
    ${siteFooter(model, f.root)}
    ${courseData(model, f.root)}
  </body>
</html>
`;
}

export function lessonPage(
  model: SiteModel,
  lesson: LessonLike,
  prev: LessonLike | undefined,
  next: LessonLike | undefined,
): string {
  const { doc } = lesson;
  const total = model.lessons.length;
  const sections = doc.sections.map((s, i) => {
    const heading =
      i === 0
        ? `<p class="kicker">Lesson ${lesson.number} of ${total}</p>
          <h1 id="intro-h">${esc(doc.meta.title)}</h1>
          <p class="summary">${esc(doc.meta.summary)}</p>
          ${goals(doc.meta.goals)}`
        : "";
    const slides = s.slides.map((slide, n) => {
      const notes = slide.notesHtml ? `<aside class="notes" hidden>${slide.notesHtml}</aside>` : "";
      // The first slide is reached by the section's own id; a later one gets `why.2`, a
      // link the reading view also follows, and repeats the section's title on the slide.
      const open =
        n === 0
          ? `<div class="slide" data-slide="${s.id}">${heading}`
          : `<div class="slide" data-slide="${s.id}.${n + 1}" id="${s.id}.${n + 1}"><p class="slide-title" aria-hidden="true">${esc(s.title)}</p>`;
      return `${open}
          ${slide.html}
          ${notes}
          </div>`;
    });
    return `<section class="lesson-section" id="${s.id}" aria-labelledby="${s.id}-h" data-title="${esc(s.title)}">
          ${slides.join("\n")}
        </section>`;
  });
  const toc = `<nav class="toc" aria-label="Sections in this lesson">
        <p class="toc-title">In this lesson</p>
        <ol>${doc.sections.map((s) => `<li><a href="#${s.id}">${esc(s.title)}</a></li>`).join("")}</ol>
      </nav>`;
  const link = (l: LessonLike | undefined, rel: "prev" | "next") =>
    l
      ? `<a class="pager-${rel}" rel="${rel}" href="${l.slug}.html"><span class="pager-label">${rel === "prev" ? "Previous" : "Next"}: lesson ${l.number}</span> <span class="pager-title">${esc(l.doc.meta.title)}</span></a>`
      : `<a class="pager-${rel}" href="../index.html"><span class="pager-label">Back to</span> <span class="pager-title">the course map</span></a>`;
  const pager = `<nav class="pager" aria-label="Lessons">${link(prev, "prev")}${link(next, "next")}</nav>`;
  return frame(model, {
    title: `${doc.meta.title} — ${COURSE_TITLE}`,
    description: doc.meta.summary,
    bodyClass: "page-lesson",
    dataPage: lesson.slug,
    root: "../",
    needs3d: lesson.needs3d,
    main: sections.join("\n"),
    toc,
    pager,
  });
}

function goals(list: readonly string[]): string {
  if (list.length === 0) return "";
  return `<div class="goals"><p class="goals-title">In this lesson you will:</p><ul>${list
    .map((g) => `<li>${renderInline(g)}</li>`)
    .join("")}</ul></div>`;
}

export function textPage(model: SiteModel, page: { slug: string; doc: Doc }): string {
  const { doc } = page;
  const main = doc.sections
    .map((s, i) =>
      i === 0
        ? `<section id="intro" aria-labelledby="intro-h"><h1 id="intro-h">${esc(doc.meta.title)}</h1><p class="summary">${esc(doc.meta.summary)}</p>${s.html}</section>`
        : `<section id="${s.id}" aria-labelledby="${s.id}-h">${s.html}</section>`,
    )
    .join("\n");
  return frame(model, {
    title: `${doc.meta.title} — ${COURSE_TITLE}`,
    description: doc.meta.summary,
    bodyClass: "page-text",
    dataPage: page.slug,
    root: "",
    needs3d: false,
    main,
  });
}

/** One erratum as it appears in its lesson and on the errata page. */
export function erratumHtml(e: Erratum, lessonLink = ""): string {
  return `<aside class="erratum" id="erratum-${e.id}" aria-labelledby="erratum-${e.id}-h">
  <p class="erratum-title" id="erratum-${e.id}-h"><span class="erratum-badge">Erratum</span> Slide “${esc(e.slide)}”</p>
  <dl>
    <dt>The slide has</dt><dd>${renderInline(e.wrong)}</dd>
    <dt>Correct</dt><dd>${renderInline(e.correct)}</dd>
    <dt>Why</dt><dd>${renderInline(e.reason)}</dd>
    <dt>Checked by the test</dt><dd><code>${esc(e.test)}</code></dd>
  </dl>${lessonLink}
</aside>
`;
}

export function errataPage(model: SiteModel, errata: readonly Erratum[]): string {
  const byLesson = model.lessons
    .map((l) => {
      const mine = errata.filter((e) => e.lesson === l.slug);
      if (mine.length === 0) return "";
      return `<section id="${l.slug}" aria-labelledby="${l.slug}-h">
        <h2 id="${l.slug}-h">Lesson ${l.number}: ${esc(l.title)}</h2>
        ${mine
          .map((e) =>
            erratumHtml(
              e,
              `<p class="erratum-where"><a href="lessons/${l.slug}.html#erratum-${e.id}">See it in lesson ${l.number}</a></p>`,
            ),
          )
          .join("\n")}
      </section>`;
    })
    .join("\n");
  const main = `<section id="intro" aria-labelledby="intro-h">
        <h1 id="intro-h">Errata: what the slides get wrong</h1>
        <p class="summary">Every mistake found in the lecture's slides, with the correction the course uses, the reason, and the test that pins the correct form. ${errata.length} in all.</p>
      </section>
      ${byLesson}`;
  return frame(model, {
    title: `Errata — ${COURSE_TITLE}`,
    description:
      "Every mistake found in the lecture's slides, with its correction, its reason and the test that pins it.",
    bodyClass: "page-text page-errata",
    dataPage: "errata",
    root: "",
    needs3d: false,
    main,
  });
}

/** embed.html: one widget alone from ?widget=NAME; without it, the list of widgets. */
export function embedPage(model: SiteModel): string {
  const list = Object.entries(WIDGETS)
    .map(
      ([name, spec]) =>
        `<li><a href="embed.html?widget=${name}"><code>${name}</code></a>: ${esc(spec.title)}. ${esc(spec.description)}</li>`,
    )
    .join("\n");
  const main = `<section id="intro" aria-labelledby="intro-h">
        <h1 id="intro-h">Embed one widget</h1>
        <p class="summary">Open <code>embed.html?widget=NAME</code> to show one widget on its own, with its starting state from the URL. See the <a href="embed-guide.html">embed guide</a> for Moodle, Canvas and Blackboard.</p>
        <div id="embed-root"></div>
        <ul class="widget-list">${list}</ul>
      </section>`;
  return frame(model, {
    title: `Embed a widget — ${COURSE_TITLE}`,
    description: "One widget of the course on its own, for an LMS page.",
    bodyClass: "page-text page-embed",
    dataPage: "embed",
    root: "",
    needs3d: false,
    main,
    entry: "/src/shell/embed-widget.ts",
  });
}

/** The course map's generated parts: the lesson list and the four wishes. */
export function courseMap(model: SiteModel): string {
  const lessons = model.lessons
    .map(
      (l) => `<li class="lesson-card" data-slug="${l.slug}">
          <h3 class="lesson-card-title"><a href="lessons/${l.slug}.html"><span class="lesson-number">Lesson ${l.number}</span> ${esc(l.title)}</a></h3>
          <p class="lesson-summary">${esc(l.summary)}</p>
          ${l.goals.length > 0 ? `<details class="lesson-goals"><summary>Learning goals</summary><ul>${l.goals.map((g) => `<li>${renderInline(g)}</li>`).join("")}</ul></details>` : ""}
          <p class="lesson-progress" data-progress-for="${l.slug}" data-exercise-titles="${esc(JSON.stringify(l.exercises ?? {}))}">Not visited yet</p>
        </li>`,
    )
    .join("\n");
  const wishes = (Object.keys(WISH_TEXT) as Wish[])
    .map((w) => {
      const by = model.lessons.filter((l) => l.wishes.includes(w));
      const where = by.map((l) => `<a href="lessons/${l.slug}.html">lesson ${l.number}</a>`).join(" and ");
      return `<li class="wish" data-wish="${w}" data-lessons="${by.map((l) => l.slug).join(" ")}"><span class="wish-box" aria-hidden="true"></span> <span class="wish-text">${WISH_TEXT[w]}</span>${where ? ` <span class="wish-where">(${where})</span>` : ""} <span class="wish-state">not yet</span></li>`;
    })
    .join("\n");
  return `<section class="wishes-section" aria-labelledby="wishes-h">
        <h2 id="wishes-h">What we want from a rotation</h2>
        <p>The lecture's four wishes. Each fills in as you work through the lesson that fulfils it.</p>
        <ul class="wishes">${wishes}</ul>
      </section>
      <section class="lessons-section" aria-labelledby="lessons-h">
        <h2 id="lessons-h">Lessons</h2>
        <ol class="lesson-list">${lessons}</ol>
      </section>`;
}

/**
 * Lesson Markdown → HTML, at build time (Node). The dialect is described in README.md here:
 * front matter, `##` sections with optional `{#id}`, `$…$` and `$$…$$` math rendered by
 * KaTeX with throwOnError, widget custom elements checked against src/core/schema.ts,
 * `:::notes` and `:::erratum ID` blocks.
 *
 * Every problem is a ContentError carrying the file and line, so that a broken formula or a
 * misspelt widget fails the build with a message that says where to look, as rehype-katex
 * does.
 */
import katex from "katex";
import MarkdownIt from "markdown-it";
import type { StateBlock, StateInline, Token } from "markdown-it";
import { parse as parseYaml } from "yaml";
import { PRERENDER, PRERENDER_DESCRIPTION, PRERENDER_HINTS } from "../widgets/prerender";
import type { HintsTex } from "../widgets/prerender";
import { splitProse } from "../core/katex-lazy";
import { isWidgetName, parseAttr, WIDGETS } from "../core/schema";
import type { AttrSpec, WidgetSpec } from "../core/schema";

export class ContentError extends Error {
  constructor(
    readonly file: string,
    readonly line: number,
    message: string,
  ) {
    super(`${file}:${line}: ${message}`);
    this.name = "ContentError";
  }
}

export const WISHES = ["compact", "calculation", "composition", "interpolation"] as const;
export type Wish = (typeof WISHES)[number];

export interface DocMeta {
  readonly title: string;
  readonly summary: string;
  readonly goals: readonly string[];
  readonly wishes: readonly Wish[];
}

export interface Section {
  readonly id: string;
  /** Plain text of the heading (the lesson title for the intro). */
  readonly title: string;
  /** The section's body HTML, heading included, notes excluded. */
  readonly html: string;
  /** Speaker notes, HTML; empty when the section has none. */
  readonly notesHtml: string;
  /** The section cut into slides at its `---` lines: at least one. */
  readonly slides: readonly Slide[];
}

/** One slide of the deck: a part of a section, with the notes written inside it. */
export interface Slide {
  readonly html: string;
  readonly notesHtml: string;
}

export interface WidgetUse {
  readonly name: string;
  readonly id: string;
  readonly line: number;
}

export interface Doc {
  readonly file: string;
  readonly meta: DocMeta;
  readonly sections: readonly Section[];
  readonly widgets: readonly WidgetUse[];
  /** Links to other documents, to check once every document is known. */
  readonly links: readonly { readonly target: string; readonly hash: string; readonly line: number }[];
  readonly errata: readonly string[];
}

export interface RenderOptions {
  /** Renders `:::erratum ID` as HTML, or throws an Error if there is no such erratum. */
  readonly erratum?: (id: string) => string;
  /**
   * Where a link to `NN-slug.md` points from this document: lessons link to siblings
   * (`NN-slug.html`), top-level pages to `lessons/NN-slug.html`.
   */
  readonly lessonHref?: (slug: string) => string;
}

/** What KaTeX is told everywhere, so that build and live readouts typeset alike. */
export const KATEX_OPTIONS = {
  throwOnError: true,
  output: "htmlAndMathml",
  // Unicode letters inside \text{} are fine for us; every other laxity is an error.
  strict: (code: string) => (code === "unicodeTextInMathMode" ? "ignore" : "error"),
} as const;

export function renderTex(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, { ...KATEX_OPTIONS, displayMode });
}

interface Env {
  // markdown-it's env is an open record (string and symbol keys); ours has these fields.
  [key: string | symbol]: unknown;
  file: string;
  /** Lines taken by the front matter: Markdown line 0 is file line offset + 1. */
  offset: number;
  widgets: WidgetUse[];
  links: { target: string; hash: string; line: number }[];
  errata: string[];
  options: RenderOptions;
}

const FRONT_MATTER = /^---\r?\n([\s\S]*?)\r?\n---\r?\n/u;

export function renderDoc(source: string, file: string, options: RenderOptions = {}): Doc {
  const fm = FRONT_MATTER.exec(source);
  if (!fm) throw new ContentError(file, 1, "the file must start with front matter between --- lines");
  const meta = readMeta(fm[1] ?? "", file);
  const offset = fm[0].split("\n").length - 1;
  const env: Env = { file, offset, widgets: [], links: [], errata: [], options };
  const md = createMarkdown();
  const tokens = md.parse(source.slice(fm[0].length), env);
  const sections = splitSections(md, tokens, env, meta);
  checkUniqueIds(
    sections.map((s) => s.id),
    file,
  );
  return { file, meta, sections, widgets: env.widgets, links: env.links, errata: env.errata };
}

/**
 * One line of Markdown with math (goals, errata fields), without a paragraph around it.
 * Errors name `file`, since such text has no line of its own.
 */
export function renderInline(text: string, file = "(inline text)"): string {
  const env: Env = { file, offset: 0, widgets: [], links: [], errata: [], options: {} };
  return createMarkdown().renderInline(text, env);
}

function readMeta(yamlText: string, file: string): DocMeta {
  let data: unknown;
  try {
    data = parseYaml(yamlText);
  } catch (e) {
    throw new ContentError(file, 2, `front matter: ${e instanceof Error ? e.message : String(e)}`);
  }
  if (typeof data !== "object" || data === null)
    throw new ContentError(file, 2, "front matter must be a mapping");
  const d = data as Record<string, unknown>;
  const text = (key: string): string => {
    const v = d[key];
    if (typeof v !== "string" || v.trim() === "")
      throw new ContentError(file, 2, `front matter needs a "${key}"`);
    return v.trim();
  };
  const list = (key: string): unknown[] => {
    const v = d[key] ?? [];
    if (!Array.isArray(v)) throw new ContentError(file, 2, `front matter "${key}" must be a list`);
    return v as unknown[];
  };
  const goals = list("goals").map((g) => {
    if (typeof g !== "string") throw new ContentError(file, 2, "every goal must be text");
    return g;
  });
  const wishes = list("wishes").map((w) => {
    if (!(WISHES as readonly unknown[]).includes(w)) {
      throw new ContentError(file, 2, `unknown wish ${JSON.stringify(w)}: use ${WISHES.join(", ")}`);
    }
    return w as Wish;
  });
  return { title: text("title"), summary: text("summary"), goals, wishes };
}

type Md = InstanceType<typeof MarkdownIt>;

function createMarkdown(): Md {
  // html: true, because widgets are custom elements; typographer for the prose's quotes.
  const md = new MarkdownIt({ html: true, linkify: false, typographer: true });
  md.block.ruler.before("fence", "math_block", mathBlock, {
    alt: ["paragraph", "reference", "blockquote", "list"],
  });
  md.block.ruler.before("fence", "container", container, {
    alt: ["paragraph", "reference", "blockquote", "list"],
  });
  md.block.ruler.before("html_block", "widget", widgetBlock, {
    alt: ["paragraph", "reference", "blockquote"],
  });
  md.inline.ruler.after("escape", "math_inline", mathInline);
  md.core.ruler.after("inline", "course", courseRule);
  md.renderer.rules.math_inline = (tokens, i) => tokens[i]!.content;
  md.renderer.rules.math_block = (tokens, i) => tokens[i]!.content;
  md.renderer.rules.erratum = (tokens, i) => tokens[i]!.content;
  md.renderer.rules.notes_open = () => '<aside class="notes" hidden>\n';
  md.renderer.rules.notes_close = () => "</aside>\n";
  // A slide-only block is hidden in the reading view by the attribute, so that a page read
  // without the deck's CSS (a feed reader, print of the reading view) does not show it twice.
  md.renderer.rules.view_open = (tokens, i) =>
    tokens[i]!.info === "slide"
      ? '<div class="slide-only" hidden>\n'
      : `<div class="${tokens[i]!.info === "steps" ? "steps" : "reading-only"}">\n`;
  md.renderer.rules.view_close = () => "</div>\n";
  return md;
}

// ---------------------------------------------------------------------------------------
// Math. The rules only cut the TeX out; courseRule renders it, because only there is the
// line known (inline rules do not see their block's position).

function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const start = state.bMarks[startLine]! + state.tShift[startLine]!;
  const firstLine = state.src.slice(start, state.eMarks[startLine]);
  if (!firstLine.startsWith("$$")) return false;
  if (silent) return true;
  let content = firstLine.slice(2);
  let line = startLine;
  let closed = content.trimEnd().endsWith("$$") && content.trim().length >= 2;
  if (closed) content = content.trimEnd().slice(0, -2);
  while (!closed) {
    line++;
    if (line >= endLine) {
      throw new ContentError(envOf(state).file, lineOf(state, startLine), "$$ is never closed");
    }
    const text = state.src.slice(state.bMarks[line]! + state.tShift[line]!, state.eMarks[line]);
    if (text.trimEnd().endsWith("$$")) {
      content += "\n" + text.trimEnd().slice(0, -2);
      closed = true;
    } else {
      content += "\n" + text;
    }
  }
  const token = state.push("math_block", "math", 0);
  token.block = true;
  token.content = content.trim();
  token.map = [startLine, line + 1];
  state.line = line + 1;
  return true;
}

function mathInline(state: StateInline, silent: boolean): boolean {
  const src = state.src;
  const start = state.pos;
  if (src.charCodeAt(start) !== 0x24 /* $ */) return false;
  // "$$" inside a paragraph is a display formula that lost its blank lines: say so.
  if (src.charCodeAt(start + 1) === 0x24) {
    const env = envOf(state);
    throw new ContentError(env.file, env.offset + 1, "$$ … $$ must be a paragraph of its own");
  }
  let end = start + 1;
  while (end < src.length) {
    const c = src.charCodeAt(end);
    if (c === 0x5c /* \ */) {
      end += 2;
      continue;
    }
    if (c === 0x24) break;
    end++;
  }
  if (end >= src.length) return false;
  const tex = src.slice(start + 1, end);
  // "$5 and $6" is money, not math: TeX inside $…$ neither starts nor ends with a space.
  if (tex.trim() === "" || /^\s|\s$/u.test(tex)) return false;
  if (!silent) {
    const token = state.push("math_inline", "math", 0);
    token.content = tex;
    // Where in the inline text, for the line number.
    token.meta = { offset: start };
  }
  state.pos = end + 1;
  return true;
}

// ---------------------------------------------------------------------------------------
// A widget: a custom element starting a line, up to its closing tag. CommonMark would make
// "<x-y a="1"></x-y>" on one line inline HTML inside a paragraph; a widget is a block.

function widgetBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const start = state.bMarks[startLine]! + state.tShift[startLine]!;
  const m = /^<([a-z][a-z0-9]*-[a-z0-9-]*)[\s>/]/u.exec(state.src.slice(start, state.eMarks[startLine]! + 1));
  if (!m) return false;
  if (silent) return true;
  const closing = `</${m[1]!}>`;
  let line = startLine;
  while (line < endLine && !state.src.slice(state.bMarks[line], state.eMarks[line]).includes(closing)) line++;
  if (line >= endLine)
    throw new ContentError(
      envOf(state).file,
      lineOf(state, startLine),
      `<${m[1]!}> is never closed by ${closing}`,
    );
  const token = state.push("html_block", "", 0);
  token.map = [startLine, line + 1];
  token.content = state.getLines(startLine, line + 1, state.blkIndent, true);
  state.line = line + 1;
  return true;
}

// ---------------------------------------------------------------------------------------
// :::notes … :::, :::slide, :::reading and :::steps … ::: and :::erratum ID :::

/** Blocks that say in which view their content appears (src/content/README.md, "Slides"). */
const VIEW_BLOCKS = new Set(["slide", "reading", "steps"]);

function container(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const start = state.bMarks[startLine]! + state.tShift[startLine]!;
  const first = state.src.slice(start, state.eMarks[startLine]);
  const m = /^:::\s*([a-z]+)\s*(.*)$/u.exec(first);
  if (!m) return false;
  if (silent) return true;
  const env = envOf(state);
  const kind = m[1]!;
  const arg = m[2]!.trim();
  // Blocks nest (an erratum inside :::reading): the closing line is the one that ends this block.
  let close = startLine + 1;
  for (let depth = 0; close < endLine; close++) {
    const line = state.src.slice(state.bMarks[close]! + state.tShift[close]!, state.eMarks[close]).trim();
    if (line === ":::") {
      if (depth === 0) break;
      depth--;
    } else if (/^:::\s*[a-z]+/u.test(line)) {
      depth++;
    }
  }
  if (close >= endLine)
    throw new ContentError(env.file, lineOf(state, startLine), `:::${kind} is never closed by a ::: line`);
  if (kind === "notes" || VIEW_BLOCKS.has(kind)) {
    const notes = kind === "notes";
    const open = state.push(notes ? "notes_open" : "view_open", notes ? "aside" : "div", 1);
    open.map = [startLine, close + 1];
    open.info = kind;
    const oldParent = state.parentType;
    const oldMax = state.lineMax;
    state.parentType = "blockquote";
    state.lineMax = close;
    state.md.block.tokenize(state, startLine + 1, close);
    state.parentType = oldParent;
    state.lineMax = oldMax;
    state.push(notes ? "notes_close" : "view_close", notes ? "aside" : "div", -1);
  } else if (kind === "erratum") {
    if (!/^[a-z0-9-]+$/u.test(arg))
      throw new ContentError(env.file, lineOf(state, startLine), ":::erratum needs an id");
    const render = env.options.erratum;
    if (!render) throw new ContentError(env.file, lineOf(state, startLine), "errata are not available here");
    const token = state.push("erratum", "aside", 0);
    try {
      token.content = render(arg);
    } catch (e) {
      throw new ContentError(env.file, lineOf(state, startLine), e instanceof Error ? e.message : String(e));
    }
    token.block = true;
    env.errata.push(arg);
  } else {
    throw new ContentError(
      env.file,
      lineOf(state, startLine),
      `unknown block :::${kind} (use :::notes, :::slide, :::reading, :::steps or :::erratum ID)`,
    );
  }
  state.line = close + 1;
  return true;
}

function envOf(state: { env: unknown }): Env {
  return state.env as Env;
}

function lineOf(state: StateBlock, line: number): number {
  return envOf(state).offset + line + 1;
}

// ---------------------------------------------------------------------------------------
// The core pass: render math, check widgets, read heading ids, rewrite lesson links.

function courseRule(state: { tokens: Token[]; env: unknown }): void {
  const env = envOf(state);
  const tokens = state.tokens;
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i]!;
    const line = env.offset + (t.map?.[0] ?? 0) + 1;
    if (t.type === "math_block") {
      t.content = `<div class="math-display">${typeset(t.content, true, env.file, line)}</div>\n`;
    } else if (t.type === "html_block") {
      t.content = checkWidgets(t.content, env, line);
    } else if (t.type === "inline") {
      if (tokens[i - 1]?.type === "heading_open") readHeadingId(tokens[i - 1]!, t);
      for (const c of t.children ?? []) {
        if (c.type === "math_inline") {
          const offset = (c.meta as { offset: number }).offset;
          const cLine = line + (t.content.slice(0, offset).match(/\n/gu)?.length ?? 0);
          c.content = typeset(c.content, false, env.file, cLine);
        } else if (c.type === "html_inline") {
          if (/^<[a-z][a-z0-9]*-/u.test(c.content)) {
            throw new ContentError(
              env.file,
              line,
              `a widget (${c.content.slice(0, 40)}) must stand on lines of its own`,
            );
          }
        } else if (c.type === "link_open") {
          rewriteLink(c, env, line);
        }
      }
    }
  }
}

function typeset(tex: string, display: boolean, file: string, line: number): string {
  try {
    return renderTex(tex, display);
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    throw new ContentError(
      file,
      line,
      `KaTeX cannot typeset ${display ? "$$" : "$"}${tex}${display ? "$$" : "$"}: ${why}`,
    );
  }
}

function readHeadingId(open: Token, inline: Token): void {
  const m = /\s*\{#([A-Za-z][\w-]*)\}\s*$/u.exec(inline.content);
  if (m) {
    open.attrSet("id", m[1]!);
    inline.content = inline.content.slice(0, m.index);
    const last = inline.children?.at(-1);
    if (last?.type === "text") last.content = last.content.replace(/\s*\{#[A-Za-z][\w-]*\}\s*$/u, "");
  }
}

const LESSON_LINK = /^(\d\d-[a-z0-9-]+)\.md(#[A-Za-z][\w-]*)?$/u;

function rewriteLink(link: Token, env: Env, line: number): void {
  const href = String(link.attrGet("href") ?? "");
  const m = LESSON_LINK.exec(href);
  if (m) {
    const slug = m[1]!;
    const hash = m[2] ?? "";
    env.links.push({ target: slug, hash: hash.slice(1), line });
    link.attrSet("href", (env.options.lessonHref ?? ((s: string) => `${s}.html`))(slug) + hash);
  } else if (/^https?:\/\//iu.test(href)) {
    // A reference the student may follow; the page itself never fetches it. It opens apart
    // from the course (an LMS frame must not navigate away), without a referrer.
    link.attrSet("rel", "external noopener noreferrer");
    link.attrSet("target", "_blank");
    link.attrJoin("class", "external");
  } else if (/^[a-z][a-z0-9+.-]*:/iu.test(href) && !href.startsWith("mailto:")) {
    throw new ContentError(
      env.file,
      line,
      `link ${href}: only http(s): and mailto: links may leave the site`,
    );
  }
}

// ---------------------------------------------------------------------------------------
// Widgets

const OPEN_TAG =
  /<([a-z][a-z0-9]*-[a-z0-9-]+)((?:\s+[^\s=>/]+(?:\s*=\s*(?:"[^"]*"|'[^']*'|[^\s"'>]+))?)*)\s*(\/?)>/gu;
const ATTR = /([^\s=>/]+)(?:\s*=\s*(?:"([^"]*)"|'([^']*)'|([^\s"'>]+)))?/gu;

function checkWidgets(html: string, env: Env, line: number): string {
  return html.replace(
    OPEN_TAG,
    (whole: string, name: string, attrText: string, selfClose: string, at: number) => {
      const tagLine = line + (html.slice(0, at).match(/\n/gu)?.length ?? 0);
      const fail = (msg: string): never => {
        throw new ContentError(env.file, tagLine, msg);
      };
      if (!isWidgetName(name))
        fail(`unknown widget <${name}>: the widgets are ${Object.keys(WIDGETS).join(", ")}`);
      if (selfClose) fail(`<${name} /> is not valid HTML for a custom element: write <${name}></${name}>`);
      const spec: WidgetSpec = WIDGETS[name as keyof typeof WIDGETS];
      const attrs = new Map<string, string>();
      for (const a of attrText.matchAll(ATTR)) {
        const key = a[1]!;
        const value = a[2] ?? a[3] ?? a[4] ?? "";
        if (attrs.has(key)) fail(`<${name}> has the attribute ${key} twice`);
        attrs.set(key, value);
      }
      let id = name;
      for (const [key, value] of attrs) {
        if (key === "id") {
          if (!/^[a-z][a-z0-9-]*$/u.test(value))
            fail(`<${name} id="${value}">: an id is lower-case letters, digits and -`);
          id = value;
          continue;
        }
        const attrSpec: AttrSpec | undefined = spec.attributes[key];
        if (!attrSpec) {
          fail(
            `<${name}> has no attribute "${key}": it takes ${Object.keys(spec.attributes).join(", ") || "none"}`,
          );
        } else {
          try {
            parseAttr(attrSpec, value);
          } catch (e) {
            fail(`<${name} ${key}="${value}">: ${e instanceof Error ? e.message : String(e)}`);
          }
        }
      }
      if (env.widgets.some((w) => w.id === id)) {
        fail(
          `two widgets on this page have the id "${id}": give each its own id (URL keys are prefixed by it)`,
        );
      }
      env.widgets.push({ name, id, line: tagLine });
      const idAttr = attrs.has("id") ? "" : ` id="${id}"`;
      const prerender = PRERENDER[name as keyof typeof WIDGETS];
      let readout = "";
      if (prerender) {
        const tex = prerender(attrs);
        readout = `<div class="widget-prerendered" data-tex="${escapeHtml(tex)}" aria-hidden="true">${typeset(tex, true, env.file, tagLine)}</div>`;
      }
      const hints = PRERENDER_HINTS[name as keyof typeof WIDGETS];
      if (hints) readout += hintsHtml(hints(attrs), env.file, tagLine);
      const description = PRERENDER_DESCRIPTION[name as keyof typeof WIDGETS]?.(attrs) ?? spec.description;
      return `<${name}${idAttr}${attrText}>${fallback(spec, description)}${readout}`;
    },
  );
}

/** A checked exercise's hints for its starting problem, typeset, hidden until the widget shows one. */
function hintsHtml(hints: HintsTex, file: string, line: number): string {
  const steps = hints.steps.map((tex) => {
    const html =
      hints.mode === "display"
        ? typeset(tex, true, file, line)
        : splitProse(tex)
            .map((part) => (part.math ? typeset(part.text, false, file, line) : escapeHtml(part.text)))
            .join("");
    // "$" as a character reference: no formula delimiter is left in the page's text.
    return `<div data-tex="${escapeHtml(tex).replace(/\$/gu, "&#36;")}">${html}</div>`;
  });
  return `<div class="widget-prerendered-hints" hidden>${steps.join("")}</div>`;
}

/** What a reader gets before the widget's script runs, or without it. */
function fallback(spec: WidgetSpec, description: string): string {
  return `<div class="widget-fallback"><p><strong>${escapeHtml(spec.title)}.</strong> ${escapeHtml(description)}</p><p class="widget-loading">The interactive view loads with the page's script.</p></div>`;
}

export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/gu, (c) => `&#${c.charCodeAt(0)};`);
}

// ---------------------------------------------------------------------------------------
// Sections

function splitSections(md: Md, tokens: Token[], env: Env, meta: DocMeta): Section[] {
  const groups: { id: string; title: string; tokens: Token[] }[] = [
    { id: "intro", title: meta.title, tokens: [] },
  ];
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i]!;
    if (t.type === "heading_open" && t.tag === "h2") {
      const inline = tokens[i + 1]!;
      const title = plainText(inline);
      const id = String(t.attrGet("id") ?? slugify(title));
      t.attrSet("id", `${id}-h`);
      groups.push({ id, title, tokens: [] });
    } else if (t.type === "heading_open" && t.tag === "h1") {
      throw new ContentError(
        env.file,
        env.offset + (t.map?.[0] ?? 0) + 1,
        "use ## for sections: the title is in the front matter",
      );
    }
    groups.at(-1)!.tokens.push(t);
  }
  return groups.map((g) => {
    const slides: { body: Token[]; notes: Token[] }[] = [{ body: [], notes: [] }];
    let notesDepth = 0;
    let depth = 0;
    for (const t of g.tokens) {
      if (t.type === "hr") {
        // A slide break inside a block would leave the block's halves on two slides.
        if (depth > 0)
          throw new ContentError(
            env.file,
            env.offset + (t.map?.[0] ?? 0) + 1,
            "a slide break (---) cannot be inside a ::: block or a list",
          );
        slides.push({ body: [], notes: [] });
        continue;
      }
      const slide = slides.at(-1)!;
      if (t.type === "notes_open") notesDepth++;
      if (notesDepth > 0 && t.type !== "notes_open" && t.type !== "notes_close") slide.notes.push(t);
      else if (notesDepth === 0) slide.body.push(t);
      if (t.type === "notes_close") notesDepth--;
      depth += t.nesting;
    }
    const rendered = slides.map((p) => ({
      html: md.renderer.render(p.body, md.options, env),
      notesHtml: p.notes.length > 0 ? md.renderer.render(p.notes, md.options, env) : "",
    }));
    return {
      id: g.id,
      title: g.title,
      html: rendered.map((p) => p.html).join(""),
      notesHtml: rendered.map((p) => p.notesHtml).join(""),
      slides: rendered,
    };
  });
}

function plainText(inline: Token): string {
  return (inline.children ?? [])
    .map((c) => (c.type === "text" || c.type === "code_inline" ? c.content : ""))
    .join("")
    .trim();
}

export function slugify(text: string): string {
  return (
    text
      .toLowerCase()
      .normalize("NFKD")
      .replace(/\p{Mark}/gu, "")
      .replace(/[^\p{Letter}\p{Number}]+/gu, "-")
      .replace(/^-+|-+$/gu, "")
      .slice(0, 60) || "section"
  );
}

function checkUniqueIds(ids: readonly string[], file: string): void {
  const seen = new Set<string>();
  for (const id of ids) {
    if (seen.has(id))
      throw new ContentError(file, 1, `two sections have the id "${id}": give one a {#other-id}`);
    seen.add(id);
  }
}

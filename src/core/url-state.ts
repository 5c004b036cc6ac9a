/**
 * Deep links: widget state in the query string (`?plane.z=1,1`), the current section in the
 * hash. The parsing half is pure (strings in, plain values out) so that hostile URLs can be
 * fuzzed in Node; the DOM half at the bottom only reads and writes `location`.
 */
import type { AttrSpec, AttrValue, WidgetSpec } from "./schema";
import { parseAttr } from "./schema";

/** Longer values are refused unread: no lesson state needs them, and a hostile link could. */
export const MAX_VALUE_LENGTH = 500;
/** A query string longer than this is cut before parsing, so a 10 MB link costs nothing. */
export const MAX_QUERY_LENGTH = 20_000;
/** Keys the shell itself reads; they never belong to a widget. */
export const SHELL_KEYS: readonly string[] = [
  "theme",
  "present",
  "presenter",
  "embed",
  "widget",
  "print-pdf",
  "convention",
];

export type QueryEntry = readonly [key: string, value: string];

export interface Problem {
  /** The key as it appeared in the URL, for the notice "Ignored ?key: …". */
  readonly key: string;
  readonly message: string;
}

export interface WidgetParams {
  /** Attribute name → the parsed value and the text it came from. */
  readonly values: ReadonlyMap<string, { readonly value: AttrValue; readonly text: string }>;
  readonly problems: readonly Problem[];
}

/** The query's key/value pairs in order. Never throws: broken escapes decode to U+FFFD. */
export function splitQuery(search: string): QueryEntry[] {
  try {
    return [...new URLSearchParams(search.slice(0, MAX_QUERY_LENGTH))];
  } catch {
    return [];
  }
}

/** What a value looks like in a notice: short, one line, and clearly quoted. */
export function quoteForNotice(text: string, max = 40): string {
  const oneLine = text.replace(/[\p{Cc}\p{Cf}\u2028\u2029]/gu, " ");
  // By code point, so a cut never splits a surrogate pair into a lone half.
  const chars = Array.from(oneLine);
  return chars.length > max ? `${chars.slice(0, max).join("")}…` : oneLine;
}

function errorMessage(e: unknown): string {
  return e instanceof Error ? e.message : "not a valid value";
}

/**
 * The parameters addressed to one widget (keys `${prefix}name`), each parsed by its
 * attribute spec. Anything else that starts with the prefix is a problem, never an error:
 * unknown names, repeated keys (the first one applies), over-long or unparsable values.
 */
export function readWidgetParams(
  entries: readonly QueryEntry[],
  prefix: string,
  spec: WidgetSpec,
): WidgetParams {
  const values = new Map<string, { value: AttrValue; text: string }>();
  const problems: Problem[] = [];
  const seen = new Set<string>();
  for (const [key, text] of entries) {
    if (!key.startsWith(prefix)) continue;
    const name = key.slice(prefix.length);
    if (!Object.hasOwn(spec.attributes, name)) {
      problems.push({ key, message: `this widget has no setting "${quoteForNotice(name)}"` });
      continue;
    }
    if (seen.has(name)) {
      problems.push({ key, message: "given more than once; the first value applies" });
      continue;
    }
    seen.add(name);
    if (text.length > MAX_VALUE_LENGTH) {
      problems.push({
        key,
        message: `the value is ${text.length} characters long, more than ${MAX_VALUE_LENGTH}`,
      });
      continue;
    }
    // hasOwn above makes this lookup safe even for names such as "__proto__".
    const attr = spec.attributes[name];
    if (attr === undefined) continue;
    try {
      values.set(name, { value: parseAttr(attr, text), text });
    } catch (e) {
      problems.push({ key, message: errorMessage(e) });
    }
  }
  return { values, problems };
}

/**
 * Keys that neither the shell nor any widget on the page reads: named in a notice so that a
 * mistyped link is not silently half-applied.
 */
export function unknownKeys(entries: readonly QueryEntry[], widgetIds: readonly string[]): Problem[] {
  const problems: Problem[] = [];
  const reported = new Set<string>();
  for (const [key] of entries) {
    if (SHELL_KEYS.includes(key) || reported.has(key)) continue;
    const dot = key.indexOf(".");
    if (dot > 0 && widgetIds.includes(key.slice(0, dot))) continue;
    reported.add(key);
    problems.push({
      key,
      message:
        dot > 0
          ? `no widget on this page has the id "${quoteForNotice(key.slice(0, dot))}"`
          : "unknown setting",
    });
  }
  return problems;
}

/** The first value of a shell key, or undefined when absent. `?present` alone is "". */
export function shellParam(entries: readonly QueryEntry[], key: string): string | undefined {
  return entries.find(([k]) => k === key)?.[1];
}

// Commas, parentheses and a few math characters stay readable in a shared link; everything
// else goes through encodeURIComponent, so nothing can end the value or the key early.
function encodePart(text: string): string {
  return encodeURIComponent(text).replace(/%2C/gu, ",").replace(/%28/gu, "(").replace(/%29/gu, ")");
}

/** A query string from entries, "" when there are none; a key with an empty value has no "=". */
export function stringifyQuery(entries: readonly QueryEntry[]): string {
  if (entries.length === 0) return "";
  return `?${entries.map(([k, v]) => (v === "" ? encodePart(k) : `${encodePart(k)}=${encodePart(v)}`)).join("&")}`;
}

/**
 * The query with one widget's keys replaced: `updates` maps attribute names to their new
 * text, or to null to drop the key. Other keys keep their order; new keys go at the end.
 */
export function withWidgetParams(
  search: string,
  prefix: string,
  updates: ReadonlyMap<string, string | null>,
): string {
  const out: QueryEntry[] = [];
  const done = new Set<string>();
  for (const [key, value] of splitQuery(search)) {
    if (!key.startsWith(prefix)) {
      out.push([key, value]);
      continue;
    }
    const name = key.slice(prefix.length);
    if (!updates.has(name)) {
      out.push([key, value]);
      continue;
    }
    const next = updates.get(name);
    if (done.has(name) || next === null || next === undefined) continue;
    done.add(name);
    out.push([key, next]);
  }
  for (const [name, next] of updates) {
    if (next !== null && !done.has(name)) out.push([prefix + name, next]);
  }
  return stringifyQuery(out);
}

/** The query without any key that starts with `prefix`: what Reset leaves behind. */
export function withoutPrefix(search: string, prefix: string): string {
  return stringifyQuery(splitQuery(search).filter(([key]) => !key.startsWith(prefix)));
}

/** A section (`why`) or a later slide of it (`why.2`). */
const SECTION_ID = /^[A-Za-z][\w-]{0,99}(?:\.\d{1,3})?$/u;

/** The section id named by a hash ("#why" → "why"), or undefined if it cannot be one. */
export function sectionFromHash(hash: string): string | undefined {
  let id = hash.startsWith("#") ? hash.slice(1) : hash;
  try {
    id = decodeURIComponent(id);
  } catch {
    return undefined;
  }
  return SECTION_ID.test(id) ? id : undefined;
}

/** Numbers in a URL: as short as they can be while still round-tripping to the 1e-9 the lessons show. */
export function formatNumber(n: number): string {
  if (Object.is(n, -0) || Math.abs(n) < 1e-12) return "0";
  return String(Number(n.toPrecision(10)));
}

/** A value as text in the format its spec reads back (the inverse of parseAttr). */
export function formatValue(spec: AttrSpec, value: AttrValue): string {
  if (typeof value === "string") return value;
  if (typeof value === "boolean") return value ? "true" : "false";
  if (typeof value === "number") return formatNumber(value);
  if ("w" in value && spec.type === "quat") {
    return [value.w, value.x, value.y, value.z].map(formatNumber).join(",");
  }
  return [value.x, value.y, value.z].map(formatNumber).join(",");
}

/* ------------------------------------------------------------------ DOM */

export function currentEntries(): QueryEntry[] {
  return splitQuery(location.search);
}

/** Replaces the query (and keeps the hash) without a new history entry or a reload. */
/**
 * Dispatched on window just before the page reloads itself (the update notice's Reload): every
 * widget writes its URL state at once instead of after its throttle, so that a reload never
 * throws away what was just typed.
 */
export const FLUSH_URL_EVENT = "rotations:flush-url";

export function replaceSearch(search: string): void {
  const url = `${location.pathname}${search}${location.hash}`;
  try {
    history.replaceState(history.state, "", url);
  } catch {
    // Sandboxed frames (an LMS's iframe) may refuse; the state simply stays out of the URL.
  }
}

export function replaceHash(id: string): void {
  const url = `${location.pathname}${location.search}#${encodeURIComponent(id)}`;
  try {
    history.replaceState(history.state, "", url);
  } catch {
    // As above: a refused replaceState only costs the deep link.
  }
}

export function currentSectionId(): string | undefined {
  return sectionFromHash(location.hash);
}

/**
 * The query with one shell key set to `value` (in place, or at the end), or dropped when
 * `value` is null: how the theme menu keeps ?theme= in step with the choice.
 */
export function withShellParam(search: string, key: string, value: string | null): string {
  const out: QueryEntry[] = [];
  let placed = false;
  for (const entry of splitQuery(search)) {
    if (entry[0] !== key) {
      out.push(entry);
      continue;
    }
    if (value !== null && !placed) out.push([key, value]);
    placed = true;
  }
  if (value !== null && !placed) out.push([key, value]);
  return stringifyQuery(out);
}

/**
 * The notice for a hash that names nothing on the page (`exists` says what does), or
 * undefined when there is no hash or it names something.
 */
export function unknownHashNotice(hash: string, exists: (id: string) => boolean): string | undefined {
  const raw = hash.startsWith("#") ? hash.slice(1) : hash;
  if (raw === "") return undefined;
  let id = raw;
  try {
    id = decodeURIComponent(raw);
  } catch {
    // Broken escapes are quoted as typed.
  }
  if (exists(id) || exists(raw)) return undefined;
  return `Ignored #${quoteForNotice(id)}: no such section`;
}

/** Drops the hash from the address (no scroll, no history entry), keeping the query. */
export function clearHash(): void {
  try {
    history.replaceState(history.state, "", `${location.pathname}${location.search}`);
  } catch {
    // A refused replaceState leaves the hash; the notice has said it is ignored.
  }
}

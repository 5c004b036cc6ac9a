/**
 * Deep links on the algebra lesson: widget state and the section travel in the URL, and a
 * hostile or broken URL costs nothing but a notice. The fuzz is seeded, so a failure names
 * a URL that fails again.
 */
import { readFileSync } from "node:fs";
import { join } from "node:path";
import type { Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, describe, expect, inject, it } from "vitest";
import { parseQuat } from "../../src/math/parse";
import type { Quat } from "../../src/math/quat";
import { WIDGETS, parseAttr, type AttrSpec, type WidgetName } from "../../src/core/schema";
import { gotoSettled, openContext, scrollSettled, site, type Watched } from "./support/browser";
import { ALGEBRA_LESSON, requirePage, sectionState, withQuery } from "./support/site";
import { calculatorField, readCalculator, readCalculatorOp, readTable, setTable } from "./support/widgets";
import { mulberry32 as random } from "../../src/math/random";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

const close = (a: Quat, b: Quat) =>
  Math.abs(a.w - b.w) < 1e-9 &&
  Math.abs(a.x - b.x) < 1e-9 &&
  Math.abs(a.y - b.y) < 1e-9 &&
  Math.abs(a.z - b.z) < 1e-9;

async function widgetIds(page: Page, name: WidgetName): Promise<string[]> {
  return page.evaluate((n) => [...document.querySelectorAll(n)].map((e) => (e.id === "" ? n : e.id)), name);
}

async function firstId(page: Page, name: WidgetName): Promise<string> {
  const ids = await widgetIds(page, name);
  expect(ids, `a <${name}> on ${ALGEBRA_LESSON}`).not.toEqual([]);
  return ids[0]!;
}

/**
 * The id of the first <name> in the built page, as firstId() reads it in the browser: what a
 * test needs before its first load, to put that widget's state in the URL it loads.
 */
function firstIdInBuild(name: WidgetName): string {
  const html = readFileSync(join(inject("distDir"), requirePage(ALGEBRA_LESSON)), "utf8");
  const tag = new RegExp(`<${name}(\\s[^>]*)?>`, "u").exec(html);
  expect(tag, `a <${name}> on ${ALGEBRA_LESSON}`).not.toBeNull();
  return /\sid="([^"]*)"/u.exec(tag![1] ?? "")?.[1] || name;
}

async function notices(page: Page): Promise<string> {
  return page.evaluate(() => {
    const box = document.getElementById("notices");
    if (!box) return "";
    // The notice must be seen, not only be in the DOM.
    return box.checkVisibility() && box.getAttribute("role") === "status"
      ? box.innerText
      : "(hidden or not role=status)";
  });
}

describe(`deep links on ${ALGEBRA_LESSON}`, () => {
  it("a quat-calculator's state given in the URL is restored", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(ALGEBRA_LESSON);
    const id = firstIdInBuild("quat-calculator");
    await gotoSettled(page, withQuery(path, `${id}.p=0.5,0.5,-0.5,0.5&${id}.q=(0,1,0,0)`));
    expect(await firstId(page, "quat-calculator"), "the first <quat-calculator> in the browser").toBe(id);
    const state = await readCalculator(page, id);
    expect(close(parseQuat(state.p), { w: 0.5, x: 0.5, y: -0.5, z: 0.5 }), `p shows ${state.p}`).toBe(true);
    expect(close(parseQuat(state.q), { w: 0, x: 1, y: 0, z: 0 }), `q shows ${state.q}`).toBe(true);
    expect(open.errors()).toEqual([]);
  });

  it("a hamilton-table's state given in the URL is restored, and choosing a cell writes the URL", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(ALGEBRA_LESSON);
    const id = firstIdInBuild("hamilton-table");
    await gotoSettled(page, withQuery(path, `${id}.row=k&${id}.col=1`));
    expect(await firstId(page, "hamilton-table"), "the first <hamilton-table> in the browser").toBe(id);
    expect(await readTable(page, id)).toEqual({ row: "k", col: "1" });
    await setTable(page, id, "i", "k");
    await expect
      .poll(() => page.evaluate(() => location.search), { timeout: 5000 })
      .toMatch(new RegExp(`${id.replace(/[-.]/g, "\\$&")}\\.row=i(&|$)`));
    const query = new URLSearchParams(await page.evaluate(() => location.search));
    expect({ row: query.get(`${id}.row`), col: query.get(`${id}.col`) }).toEqual({ row: "i", col: "k" });
    expect(open.errors()).toEqual([]);
  });

  it("editing a quat-calculator writes its state to the URL, and the URL reloads it", async () => {
    open = await openContext();
    const { page } = open;
    await gotoSettled(page, requirePage(ALGEBRA_LESSON));
    const id = await firstId(page, "quat-calculator");
    const field = calculatorField(page, id, "p");
    await field.fill("0, 0, 1, 0");
    await field.press("Enter");
    // Writes are throttled (250 ms in the shell's contract): allow a few seconds.
    await expect
      .poll(() => page.evaluate((k) => new URLSearchParams(location.search).get(k), `${id}.p`), {
        timeout: 5000,
      })
      .not.toBeNull();
    const written = await page.evaluate((k) => new URLSearchParams(location.search).get(k)!, `${id}.p`);
    expect(close(parseQuat(written), { w: 0, x: 0, y: 1, z: 0 }), `URL has ${id}.p=${written}`).toBe(true);
    await page.reload();
    await gotoSettled(page, page.url().slice(page.url().indexOf(ALGEBRA_LESSON)));
    expect(close(parseQuat((await readCalculator(page, id)).p), { w: 0, x: 0, y: 1, z: 0 })).toBe(true);
    expect(open.errors()).toEqual([]);
  });

  it("the section in the hash is scrolled to on load, and is the first slide with ?present", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(ALGEBRA_LESSON);
    await gotoSettled(page, path);
    const ids = (await sectionState(page)).ids;
    // A section in the middle: neither the top of the page nor the end of it.
    const target = ids[Math.floor(ids.length / 2)]!;
    await gotoSettled(page, `${path}#${target}`);
    // On a page already loaded, only the hash changes, and the browser scrolls smoothly.
    await scrollSettled(page);
    const top = await page.locator(`section#${target}`).evaluate((s) => s.getBoundingClientRect().top);
    expect(top, `#${target}'s top, in px from the viewport's`).toBeGreaterThan(-10);
    expect(top).toBeLessThan(200);
    expect(await page.evaluate(() => location.hash)).toBe(`#${target}`);

    await gotoSettled(page, `${withQuery(path, "present")}#${target}`);
    expect((await sectionState(page)).current).toEqual([target]);
  });
});

/* ------------------------------------------------------------------ fuzz */

const SEED = 20_241_214;

/** A fragment of a query, raw: percent signs, ampersands and the like are meant to break it. */
const VALUE_PARTS = [
  "0",
  "1",
  "-1",
  "0.5",
  "1e308",
  "1e-320",
  "NaN",
  "Infinity",
  ",",
  ",,",
  "(",
  ")",
  "√2/2",
  "%E2%88%9A",
  "%",
  "%zz",
  "%E0%A4%A",
  "%00",
  "+",
  "&",
  "=",
  "#",
  "<",
  ">",
  '"',
  "'",
  "`",
  "\\",
  "/",
  "°",
  "deg",
  "true",
  "false",
  "i",
  "j",
  "k",
  "mul",
  "inverse",
  "𝑖",
  "\u202e",
  "\u200b",
  "ﬀ",
  "🙃",
  "__proto__",
  "constructor",
  "javascript:",
  "<b>",
];

interface FuzzCase {
  /** The raw query string, without "?". */
  readonly query: string;
  readonly why: string;
}

const HOSTILE = (calc: string, table: string): FuzzCase[] => [
  { query: `${calc}.p=<img src=x onerror=alert(1)>`, why: "an HTML payload as a value" },
  { query: `${calc}.q=javascript:alert(1)`, why: "a javascript: URL as a value" },
  { query: `${calc}.op=<script>alert(1)</script>`, why: "a script tag for an enum" },
  { query: `<img src=x onerror=alert(1)>=1`, why: "an HTML payload as a key" },
  { query: `%3Csvg%20onload%3Dalert(1)%3E=1`, why: "an encoded SVG payload as a key" },
  { query: `__proto__=1`, why: "__proto__ as a key" },
  { query: `${calc}.__proto__=1`, why: "__proto__ as a widget setting" },
  { query: `${calc}.constructor=1`, why: "constructor as a widget setting" },
  { query: `__proto__.polluted=1`, why: "prototype pollution by path" },
  { query: `constructor.prototype.polluted=1`, why: "prototype pollution by constructor" },
  { query: `${calc}.p=${"9".repeat(10_240)}`, why: "a 10 kB value" },
  { query: `${"k".repeat(10_240)}=1`, why: "a 10 kB key" },
  { query: `${calc}.p=%E0%A4%A`, why: "broken percent-encoding in a value" },
  { query: `${calc}.p=%`, why: "a lone percent sign" },
  { query: `${table}.row=%zz`, why: "invalid percent-encoding in an enum" },
  { query: `${table}.row=𝑖`, why: "a look-alike unicode letter" },
  { query: `${table}.row=\u202ek`, why: "a right-to-left override" },
  { query: `${table}.col=%EF%BC%8A`, why: "a full-width asterisk" },
  { query: `${calc}.p=1,2,3,4&${calc}.p=<b>`, why: "a repeated key" },
  { query: `${calc}.p=1e999,0,0,0`, why: "an infinite component" },
  { query: `${calc}.p=NaN,0,0,0`, why: "NaN" },
  { query: `nosuchwidget.p=1`, why: "a widget id that is not on the page" },
  { query: `theme=<img src=x onerror=alert(1)>`, why: "an HTML payload for the theme" },
  { query: `theme=javascript:alert(1)`, why: "a javascript: URL for the theme" },
];

/** The keys of a query that the contract says must be named in a notice. */
function badKeys(query: string, widgets: ReadonlyMap<string, WidgetName>): string[] {
  const bad: string[] = [];
  const seen = new Set<string>();
  let entries: [string, string][];
  try {
    entries = [...new URLSearchParams(query)];
  } catch {
    return [];
  }
  for (const [key, value] of entries) {
    // The shell's own keys fall back silently to their default: they need not be named.
    if (["theme", "present", "presenter", "embed", "widget"].includes(key)) continue;
    const dot = key.indexOf(".");
    const name = dot > 0 ? widgets.get(key.slice(0, dot)) : undefined;
    const attrs = name ? (WIDGETS[name].attributes as Readonly<Record<string, AttrSpec>>) : undefined;
    const attr =
      name && attrs && Object.hasOwn(attrs, key.slice(dot + 1)) ? attrs[key.slice(dot + 1)] : undefined;
    let ok = attr !== undefined && !seen.has(key) && value.length <= 500;
    if (ok && attr) {
      try {
        parseAttr(attr, value);
      } catch {
        ok = false;
      }
    }
    seen.add(key);
    if (!ok) bad.push(key);
  }
  return bad;
}

/** A console message without its " (at URL:line)", which differs with every fuzzed URL. */
function withoutWhere(problem: string): string {
  const at = problem.lastIndexOf(" (at http");
  return at < 0 ? problem : problem.slice(0, at);
}

/** Whatever a notice must show of a key: its start, printable. */
function expectedName(key: string): string {
  return Array.from(key.replace(/[\p{Cc}\p{Cf}\u2028\u2029]/gu, " "))
    .slice(0, 20)
    .join("");
}

describe(`a fuzzed URL on ${ALGEBRA_LESSON} (seed ${SEED})`, () => {
  let fuzz: Watched;
  let baselineTags: Set<string>;
  let cleanProblems: Set<string>;
  let widgets: Map<string, WidgetName>;
  let calc = "";
  let table = "";
  const path = ALGEBRA_LESSON;

  beforeAll(async () => {
    requirePage(path);
    fuzz = await openContext();
    await gotoSettled(fuzz.page, path);
    baselineTags = new Set(await tagsOf(fuzz.page));
    cleanProblems = new Set(fuzz.problems().map(withoutWhere));
    widgets = new Map();
    for (const name of Object.keys(WIDGETS) as WidgetName[]) {
      // Only widgets whose module ran read the URL and name its problems; the others are
      // still the build's fallback text (pages.e2e.ts fails on them).
      const defined = await fuzz.page.evaluate((n) => customElements.get(n) !== undefined, name);
      if (!defined) continue;
      for (const id of await widgetIds(fuzz.page, name)) widgets.set(id, name);
    }
    calc = [...widgets].find(([, n]) => n === "quat-calculator")?.[0] ?? "quat-calculator";
    table = [...widgets].find(([, n]) => n === "hamilton-table")?.[0] ?? "hamilton-table";
  });
  afterAll(async () => {
    await fuzz.close();
  });

  function tagsOf(page: Page): Promise<string[]> {
    return page.evaluate(() => {
      const tags: string[] = [];
      const walk = (root: Document | ShadowRoot) => {
        for (const el of root.querySelectorAll("*")) {
          tags.push(el.localName);
          if (el.shadowRoot) walk(el.shadowRoot);
        }
      };
      walk(document);
      return tags;
    });
  }

  async function check(c: FuzzCase): Promise<void> {
    const { page } = fuzz;
    fuzz.clear();
    // A good setting alongside the bad: it must still apply.
    const used = new Set([...new URLSearchParams(c.query).keys()]);
    const goods = [...widgets].flatMap(([id, name]) =>
      name === "hamilton-table"
        ? [
            { key: `${id}.col`, value: "1", read: async () => (await readTable(page, id)).col },
            { key: `${id}.row`, value: "k", read: async () => (await readTable(page, id)).row },
          ]
        : name === "quat-calculator"
          ? [{ key: `${id}.op`, value: "norm", read: () => readCalculatorOp(page, id) }]
          : [],
    );
    const chosen = goods.find((g) => !used.has(g.key));
    if (!chosen) throw new Error(`no good parameter left to add to ?${c.query}`);
    const good = `${chosen.key}=${chosen.value}`;
    // The good one first: a raw "#" in the fuzz ends the query, and what follows is the hash.
    await page.goto(site(`${path}?${good}&${c.query}`), { waitUntil: "load" });
    // Faster than waiting for the network to go quiet, and a fact of its own: whatever the
    // URL says, every widget that the clean page starts still starts.
    const ready = await page
      .waitForFunction(
        (ids) => ids.every((id) => document.getElementById(id)?.classList.contains("widget-ready") === true),
        [...widgets.keys()],
        { timeout: 10_000 },
      )
      .then(() => true)
      .catch(() => false);
    expect(ready, `${c.why}: every widget started`).toBe(true);
    const seen = new URL(page.url()).search;
    const label = `${c.why}: ?${c.query.slice(0, 120)}`;

    // What a clean load already reports is pages.e2e.ts's to fail on, not the fuzz's.
    expect(
      fuzz.problems().filter((p) => !cleanProblems.has(withoutWhere(p))),
      label,
    ).toEqual([]);
    const injected = await page.evaluate(() => {
      const found: string[] = [];
      const walk = (root: Document | ShadowRoot) => {
        for (const el of root.querySelectorAll("*")) {
          for (const a of el.getAttributeNames()) {
            const v = el.getAttribute(a) ?? "";
            if (/^on/i.test(a) || /^\s*javascript:/i.test(v))
              found.push(`<${el.localName} ${a}="${v.slice(0, 40)}">`);
          }
          if (el.shadowRoot) walk(el.shadowRoot);
        }
      };
      walk(document);
      return found;
    });
    expect(injected, label).toEqual([]);
    const newTags = (await tagsOf(page)).filter(
      (t) => !baselineTags.has(t) && !["div", "p", "button"].includes(t),
    );
    expect([...new Set(newTags)], `${label}: elements a clean load does not have`).toEqual([]);
    expect(
      await page.evaluate(() => Object.hasOwn(Object.prototype, "polluted")),
      `${label}: Object.prototype polluted`,
    ).toBe(false);

    const text = await notices(page);
    for (const key of badKeys(seen, widgets)) {
      expect(text, `${label}: a notice naming ?${expectedName(key)}`).toContain(expectedName(key));
    }
    expect(await chosen.read(), `${label}: the good ?${good} still applies`).toBe(chosen.value);
  }

  // Twelve loads a test; the ids are known only once the page has loaded, the count before.
  const hostileCount = HOSTILE("", "").length;
  for (let from = 0; from < hostileCount; from += 12) {
    it(
      `hostile parameters, #${from} to #${Math.min(from + 12, hostileCount) - 1}: no page error, no injected element, a notice naming each, the good one kept`,
      { timeout: 300_000 },
      async () => {
        for (const c of HOSTILE(calc, table).slice(from, from + 12)) await check(c);
      },
    );
  }

  /** The 60 random queries of the seed, made once: each test below checks ten of them. */
  let randomCases: FuzzCase[] | undefined;
  function randomQueries(): FuzzCase[] {
    if (randomCases) return randomCases;
    const next = random(SEED);
    const pick = <T>(xs: readonly T[]): T => xs[Math.floor(next() * xs.length)]!;
    const keys = [...widgets].flatMap(([id, name]) =>
      Object.keys(WIDGETS[name].attributes).map((a) => `${id}.${a}`),
    );
    randomCases = [];
    for (let n = 0; n < 60; n++) {
      const entries: string[] = [];
      for (let e = 1 + Math.floor(next() * 3); e > 0; e--) {
        const r = next();
        const key =
          r < 0.6
            ? pick(keys)
            : r < 0.7
              ? "theme"
              : r < 0.85
                ? `${pick([calc, table])}.${pick(VALUE_PARTS)}`
                : pick(VALUE_PARTS);
        let value = "";
        for (let p = Math.floor(next() * 6); p > 0; p--) value += pick(VALUE_PARTS);
        if (next() < 0.05) value = value.repeat(200);
        entries.push(`${key}=${value}`);
      }
      randomCases.push({ query: entries.join("&"), why: `random #${n}` });
    }
    return randomCases;
  }

  // Ten loads a test, not sixty: on a loaded machine sixty outlasted any sane time limit.
  for (let from = 0; from < 60; from += 10) {
    it(
      `60 random queries, #${from} to #${from + 9}: no page error, no injected element, a notice naming each bad key, the good one kept`,
      { timeout: 300_000 },
      async () => {
        for (const c of randomQueries().slice(from, from + 10)) await check(c);
      },
    );
  }
});

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { WIDGETS } from "../../src/core/schema";
import {
  MAX_VALUE_LENGTH,
  formatValue,
  quoteForNotice,
  readWidgetParams,
  sectionFromHash,
  splitQuery,
  stringifyQuery,
  unknownHashNotice,
  unknownKeys,
  withShellParam,
  withWidgetParams,
  withoutPrefix,
} from "../../src/core/url-state";

const calc = WIDGETS["quat-calculator"];
const read = (search: string, prefix = "calc.") => readWidgetParams(splitQuery(search), prefix, calc);

/** Enough random URLs to meet every branch many times, few enough for a shared 2-core machine. */
const FUZZ_RUNS = 300;

describe("reading a widget's parameters", () => {
  it("reads p, q and op under the widget's id, in parseQuat's format", () => {
    const { values, problems } = read(
      "?calc.p=0.5,0.5,0.5,0.5&calc.q=(%E2%88%9A2/2,0,0,%E2%88%9A2/2)&calc.op=add",
    );
    expect(problems).toEqual([]);
    expect(values.get("p")?.value).toEqual({ w: 0.5, x: 0.5, y: 0.5, z: 0.5 });
    expect(values.get("q")?.text).toBe("(√2/2,0,0,√2/2)");
    expect(values.get("op")?.value).toBe("add");
  });

  it("ignores keys with another widget's prefix without a word", () => {
    expect(read("?plane.z=1,1&other.p=2")).toEqual({ values: new Map(), problems: [] });
  });

  it("names an unparsable value and keeps the good ones", () => {
    const { values, problems } = read("?calc.p=1,2,three,4&calc.op=mul");
    expect(values.has("p")).toBe(false);
    expect(values.get("op")?.value).toBe("mul");
    expect(problems.map((p) => p.key)).toEqual(["calc.p"]);
  });

  it("names an unknown setting, even one called __proto__ or constructor", () => {
    const { values, problems } = read("?calc.__proto__=1&calc.constructor=2&calc.toString=3");
    expect([...values.keys()]).toEqual([]);
    expect(problems.map((p) => p.key)).toEqual(["calc.__proto__", "calc.constructor", "calc.toString"]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it("applies the first of repeated keys and names the others", () => {
    const { values, problems } = read("?calc.op=add&calc.op=norm");
    expect(values.get("op")?.value).toBe("add");
    expect(problems).toHaveLength(1);
  });

  it("refuses a 10 kB value before parsing it", () => {
    const { values, problems } = read(`?calc.p=${"1".repeat(10_000)}&calc.op=norm`);
    expect(values.has("p")).toBe(false);
    expect(problems[0]?.message).toContain(String(MAX_VALUE_LENGTH));
    expect(values.get("op")?.value).toBe("norm");
  });

  it("treats script tags and javascript: URLs as the bad values they are", () => {
    const { values, problems } = read(
      "?calc.p=%3Cscript%3Ealert(1)%3C/script%3E&calc.op=javascript:alert(1)",
    );
    expect(values.size).toBe(0);
    expect(problems).toHaveLength(2);
  });

  it("never throws, and keeps a good parameter, whatever else the query holds", () => {
    const hostile = fc.constantFrom(
      "<script>alert(1)</script>",
      "javascript:alert(1)",
      "%",
      "%E0%A4%A",
      "__proto__",
      "constructor",
      "calc.",
      "calc.p",
      "calc.op",
      "\u0000",
      "\u202e",
      "😀",
      "=",
      "&",
      "#",
      "x".repeat(10_000),
    );
    const part = fc.oneof(
      fc.string({ maxLength: 30 }),
      fc.string({ unit: "grapheme", maxLength: 10 }),
      hostile,
    );
    const pair = fc.tuple(part, part).map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`);
    const raw = fc.oneof(pair, part);
    fc.assert(
      fc.property(fc.array(raw, { maxLength: 8 }), fc.array(raw, { maxLength: 8 }), (before, after) => {
        // The good parameter comes first, so that "repeated keys" leave it in charge.
        const search = `?${["calc.q=1,2,3,4", ...before, ...after].join("&")}`;
        const { values, problems } = read(search);
        expect(values.get("q")?.value).toEqual({ w: 1, x: 2, y: 3, z: 4 });
        for (const p of problems) expect(typeof p.message).toBe("string");
        unknownKeys(splitQuery(search), ["calc"]);
      }),
      { numRuns: FUZZ_RUNS },
    );
  });
});

describe("keys no one reads", () => {
  it("are named unless the shell or a widget on the page reads them", () => {
    const entries = splitQuery("?theme=dark&present&calc.p=1&plane.z=1,1&utm_source=x&utm_source=y");
    expect(unknownKeys(entries, ["calc"]).map((p) => p.key)).toEqual(["plane.z", "utm_source"]);
  });
});

describe("writing a widget's parameters", () => {
  it("replaces this widget's keys, keeps the others in order and the commas readable", () => {
    const next = withWidgetParams("?theme=dark&calc.p=1&plane.z=1,1", "calc.", new Map([["p", "0,1,0,0"]]));
    expect(next).toBe("?theme=dark&calc.p=0,1,0,0&plane.z=1,1");
  });

  it("drops a key set to null and appends new ones", () => {
    const next = withWidgetParams(
      "?calc.p=1&calc.p=2",
      "calc.",
      new Map([
        ["p", null],
        ["op", "add"],
      ]),
    );
    expect(next).toBe("?calc.op=add");
  });

  it("encodes what could end a value early, so it reads back unchanged", () => {
    const text = "a&b=c#d %e √";
    const search = withWidgetParams("", "calc.", new Map([["p", text]]));
    expect(splitQuery(search)).toEqual([["calc.p", text]]);
  });

  it("reset leaves only the other widgets' keys", () => {
    expect(withoutPrefix("?calc.p=1&present&calc.op=add", "calc.")).toBe("?present");
    expect(withoutPrefix("?calc.p=1", "calc.")).toBe("");
  });

  it("round-trips keys and values through stringifyQuery", () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.string({ minLength: 1 }), fc.string()), { maxLength: 6 }),
        (entries) => {
          expect(splitQuery(stringifyQuery(entries))).toEqual(entries);
        },
      ),
      { numRuns: FUZZ_RUNS },
    );
  });

  it("formats a quaternion w first, as parseAttr reads it back", () => {
    expect(formatValue(calc.attributes.p, { w: Math.SQRT1_2, x: 0, y: -0, z: Math.SQRT1_2 })).toBe(
      "0.7071067812,0,0,0.7071067812",
    );
  });
});

describe("the section hash", () => {
  it("names a section id, or nothing", () => {
    expect(sectionFromHash("#why")).toBe("why");
    expect(sectionFromHash("#%77hy")).toBe("why");
    expect(sectionFromHash("")).toBeUndefined();
    expect(sectionFromHash("#%E0%A4%A")).toBeUndefined();
    expect(sectionFromHash("#<img src=x onerror=alert(1)>")).toBeUndefined();
    expect(sectionFromHash(`#${"a".repeat(200)}`)).toBeUndefined();
  });
});

describe("a hash that names nothing", () => {
  const ids = new Set(["intro", "product", "content"]);
  const exists = (id: string) => ids.has(id);

  it("is fine when empty or when it names something on the page", () => {
    expect(unknownHashNotice("", exists)).toBeUndefined();
    expect(unknownHashNotice("#", exists)).toBeUndefined();
    expect(unknownHashNotice("#product", exists)).toBeUndefined();
    expect(unknownHashNotice("#%70roduct", exists)).toBeUndefined();
  });

  it("is named in a notice, decoded, on one line and length-capped", () => {
    expect(unknownHashNotice("#%3Cscript%3E", exists)).toBe("Ignored #<script>: no such section");
    expect(unknownHashNotice("#nosuch", exists)).toBe("Ignored #nosuch: no such section");
    expect(unknownHashNotice("#%E0%A4%A", exists)).toBe("Ignored #%E0%A4%A: no such section");
    expect(unknownHashNotice("#a%0Ab", exists)).toBe("Ignored #a b: no such section");
    expect(unknownHashNotice(`#${"x".repeat(5000)}`, exists)?.length).toBeLessThan(80);
  });
});

describe("setting a shell key", () => {
  it("replaces it in place, drops repeats, or adds it at the end", () => {
    expect(withShellParam("?theme=dark&a.p=1", "theme", "projector")).toBe("?theme=projector&a.p=1");
    expect(withShellParam("?theme=dark&a.p=1&theme=x", "theme", "light")).toBe("?theme=light&a.p=1");
    expect(withShellParam("?a.p=1", "theme", "dark")).toBe("?a.p=1&theme=dark");
  });

  it("removes it with null", () => {
    expect(withShellParam("?theme=dark", "theme", null)).toBe("");
    expect(withShellParam("?present&theme=dark", "theme", null)).toBe("?present");
  });
});

describe("quoting a value in a notice", () => {
  it("keeps it on one line and short, without splitting a surrogate pair", () => {
    expect(quoteForNotice("a\nb\u202ec")).toBe("a b c");
    expect(quoteForNotice("😀".repeat(50), 3)).toBe("😀😀😀…");
  });
});

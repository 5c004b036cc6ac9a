/**
 * The embed guide's tables are written by hand for the reader, so they can fall behind the
 * schema: an LMS admin would then not learn of a key the widget reads. Every widget and
 * every attribute of src/core/schema.ts must have its row, and every widget its iframe
 * height (which tests/e2e/embed.e2e.ts checks against the widget in Chromium).
 */
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { WIDGETS } from "../../src/core/schema";
import { guideHeights } from "./guide-heights";

const guide = readFileSync(new URL("../../src/content/pages/embed-guide.md", import.meta.url), "utf8");

/** Each table row's widget (carried down from the row that names it) and its keys. */
function rows(): Map<string, Set<string>> {
  const out = new Map<string, Set<string>>();
  let widget = "";
  for (const line of guide.split("\n")) {
    const cells = line.split("|").map((c) => c.trim());
    if (cells.length < 4 || !line.startsWith("|")) continue;
    const first = cells[1] ?? "";
    const key = cells[2] ?? "";
    if (/^`[a-z-]+`$/u.test(first)) widget = first.slice(1, -1);
    else if (first !== "") continue;
    if (widget === "") continue;
    const keys = out.get(widget) ?? new Set<string>();
    for (const m of key.matchAll(/`([\w-]+)`/gu)) keys.add(m[1] ?? "");
    out.set(widget, keys);
  }
  return out;
}

describe("the embed guide", () => {
  it("gives an iframe height for every widget, and for nothing else", () => {
    const heights = guideHeights(guide);
    expect([...heights.keys()].sort()).toEqual(Object.keys(WIDGETS).sort());
    for (const [name, h] of heights) expect(h, name).toBeGreaterThan(0);
  });

  it("says the SCORM package is there, not that it is planned", () => {
    expect(guide).not.toMatch(/planned, not available yet/u);
    expect(guide).toMatch(/npm run package:scorm/u);
  });

  it("has a row for every attribute of every widget in the schema", () => {
    const table = rows();
    const missing: string[] = [];
    for (const [name, spec] of Object.entries(WIDGETS)) {
      for (const attr of Object.keys(spec.attributes)) {
        if (!table.get(name)?.has(attr)) missing.push(`${name}.${attr}`);
      }
    }
    expect(missing).toEqual([]);
  });

  it("names no attribute the schema does not have", () => {
    const extra: string[] = [];
    for (const [name, keys] of rows()) {
      const spec = (WIDGETS as Record<string, { attributes: Record<string, unknown> } | undefined>)[name];
      if (!spec) continue;
      for (const k of keys) if (!Object.hasOwn(spec.attributes, k)) extra.push(`${name}.${k}`);
    }
    expect(extra).toEqual([]);
  });
});

import { describe, expect, it } from "vitest";
import { emptyProgress, parseProgress } from "../../src/core/progress";

const AT = "2026-12-14T10:00:00.000Z";

describe("reading stored progress", () => {
  it("reads a well-formed value as it was written", () => {
    const stored = {
      visited: { "02-quaternion-algebra": AT },
      exercises: { "ex-1": { score: 1, max: 2, at: AT } },
    };
    expect(parseProgress(JSON.stringify(stored))).toEqual(stored);
  });

  it.each([
    ["nothing stored", null],
    ["an empty string", ""],
    ["broken JSON", "{visited:"],
    ["a number", "42"],
    ["null", "null"],
    ["an array", "[1,2]"],
    ["a string", '"visited"'],
    ["another app's object", '{"user":"x","token":"y"}'],
  ])("treats %s as no progress", (_what, text) => {
    expect(parseProgress(text)).toEqual(emptyProgress());
  });

  it("keeps the valid entries and drops the rest", () => {
    const text = JSON.stringify({
      visited: { good: AT, noDate: "yesterday?", number: 5, "": AT },
      exercises: {
        ok: { score: 2, max: 2, at: AT },
        over: { score: 3, max: 2, at: AT },
        negative: { score: -1, max: 2, at: AT },
        zeroMax: { score: 0, max: 0, at: AT },
        strings: { score: "1", max: "2", at: AT },
        noDate: { score: 1, max: 2 },
        notObject: 7,
      },
    });
    const p = parseProgress(text);
    expect(Object.keys(p.visited)).toEqual(["good"]);
    expect(Object.keys(p.exercises)).toEqual(["ok"]);
  });

  it("keeps a key called __proto__ as a plain key, without touching any prototype", () => {
    const p = parseProgress(
      `{"visited":{"__proto__":"${AT}"},"exercises":{"__proto__":{"score":1,"max":1,"at":"${AT}"}}}`,
    );
    expect(Object.getPrototypeOf(p.visited)).toBe(Object.prototype);
    expect(Object.hasOwn(p.visited, "__proto__")).toBe(true);
    expect(({} as Record<string, unknown>).score).toBeUndefined();
  });

  it("drops non-finite scores that JSON cannot even carry", () => {
    expect(
      parseProgress('{"exercises":{"e":{"score":1e999,"max":1e999,"at":"' + AT + '"}}}').exercises,
    ).toEqual({});
  });
});

describe("the sound preference", () => {
  it("is off unless the store says true, and a stored true is kept", () => {
    expect(parseProgress(JSON.stringify({ visited: {}, exercises: {} })).sound).toBeUndefined();
    for (const odd of ["yes", 1, "true", null, {}]) {
      expect(parseProgress(JSON.stringify({ visited: {}, exercises: {}, sound: odd })).sound).toBeUndefined();
    }
    expect(parseProgress(JSON.stringify({ visited: {}, exercises: {}, sound: true })).sound).toBe(true);
  });
});

describe("the convention preference", () => {
  const stored = (convention: unknown): string => JSON.stringify({ visited: {}, exercises: {}, convention });

  it("keeps a convention that parses, in its written form, and the sound beside it", () => {
    expect(parseProgress(stored("unity")).convention).toBe("unity");
    expect(parseProgress(stored("xyzw,zup,YXZ")).convention).toBe("xyzw,zup,YXZ");
    // Three choices that make a preset are kept as its name.
    expect(parseProgress(stored("xyzw,unity,unity")).convention).toBe("unity");
    const both = JSON.stringify({ visited: {}, exercises: {}, sound: true, convention: "ros" });
    expect(parseProgress(both)).toEqual({ visited: {}, exercises: {}, sound: true, convention: "ros" });
  });

  it("drops anything else, and the course's own convention, which is the default", () => {
    for (const odd of ["Unity", "course", "", 3, null, {}, "xyzw,unity", "x".repeat(300), "__proto__"]) {
      expect(parseProgress(stored(odd)).convention).toBeUndefined();
    }
  });
});

/**
 * Decimal commas where no comma separates anything (review of issue 12, findings 2 and 7):
 * w + xi + yj + zk with decimal commas is one expression; a list that mixes separating
 * commas with decimal commas is refused with the note on how to write them, whatever its count.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { readQuat } from "../../src/math/answer";
import { InputSyntaxError, parseQuat, parseVec3 } from "../../src/math/parse";

/** v to d decimals with a decimal comma: "0,612", "-0,354". */
const comma = (v: number, d: number): string => v.toFixed(d).replace(".", ",");

describe("finding 2: w + xi + yj + zk with decimal commas", () => {
  test("the issue's answer and a three-term one are read, each component with its precision", () => {
    expect(parseQuat("0,612+0,354i+0,612j+0,354k")).toEqual({ w: 0.612, x: 0.354, y: 0.612, z: 0.354 });
    expect(parseQuat("0,707 + 0,5i + 0,5j")).toEqual({ w: 0.707, x: 0.5, y: 0.5, z: 0 });
    expect(readQuat("0,612 + 0,35i − 0,6124j").map((t) => t.decimals)).toEqual([3, 2, 4, undefined]);
    // A complex answer kept in the URL as the quaternion re + im·i reads back.
    expect(parseQuat("-1,232 + 1,866i")).toEqual({ w: -1.232, x: 1.866, y: 0, z: 0 });
  });

  test("any quaternion typed as w + xi + yj + zk with decimal commas reads as with points", () => {
    const c = fc.double({ min: -2, max: 2, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, fc.integer({ min: 1, max: 5 }), (w, x, y, z, d) => {
        const term = (v: number, unit: string): string =>
          `${v < 0 ? " − " : " + "}${comma(Math.abs(v), d)}${unit}`;
        const text = `${comma(w, d)}${term(x, "i")}${term(y, "j")}${term(z, "k")}`;
        expect(parseQuat(text), text).toEqual(parseQuat(text.replace(/,/gu, ".")));
      }),
    );
  });

  test("a list of components is still a list: 1,2i,3,4 is refused, not read as 1.2i + 3.4", () => {
    expect(() => parseQuat("1,2i,3,4")).toThrow(InputSyntaxError);
    expect(parseQuat("1,0,0,0")).toEqual({ w: 1, x: 0, y: 0, z: 0 });
  });
});

describe("finding 7: commas used both ways in one list are refused, with the note, whatever the count", () => {
  const note = /decimal comma, separate the components with ";"/u;

  test("0,5, 0,5 is not (0, 5, 0, 5) and 1,5, 2 is not (1, 5, 2)", () => {
    expect(() => parseQuat("0,5, 0,5")).toThrow(note);
    expect(() => parseVec3("1,5, 2")).toThrow(note);
    expect(() => parseVec3("(1,5, 2)")).toThrow(note);
  });

  test("the refusal points at a comma, and says where", () => {
    try {
      parseVec3("1,5, 2");
      expect.unreachable();
    } catch (e) {
      expect(e).toBeInstanceOf(InputSyntaxError);
      const { start, end, message } = e as InputSyntaxError;
      expect(message).toMatch(/character \d+/u);
      expect("1,5, 2".slice(start, end)).toContain(",");
    }
  });

  test("0,707 0 0 0,707 says how to write decimal commas", () => {
    expect(() => parseQuat("0,707 0 0 0,707")).toThrow(note);
  });

  test("a comma with a decimal point beside it is no decimal comma: 0.5,0.5, 0.5 and 1,2,3 are read", () => {
    expect(parseVec3("0.5,0.5, 0.5")).toEqual({ x: 0.5, y: 0.5, z: 0.5 });
    expect(parseVec3("1,2,3")).toEqual({ x: 1, y: 2, z: 3 });
    expect(parseVec3("1, 2, 3")).toEqual({ x: 1, y: 2, z: 3 });
    expect(parseQuat("(1,0,0,0)")).toEqual({ w: 1, x: 0, y: 0, z: 0 });
  });

  test('any list typed with decimal commas and ", " between the components is refused, never misread', () => {
    const c = fc.double({ min: -9, max: 9, noNaN: true });
    fc.assert(
      fc.property(fc.array(c, { minLength: 1, maxLength: 4 }), fc.integer({ min: 1, max: 4 }), (vs, d) => {
        const text = vs.map((v) => comma(v, d)).join(", ");
        for (const parse of [parseVec3, parseQuat]) expect(() => parse(text), text).toThrow(note);
      }),
    );
  });
});

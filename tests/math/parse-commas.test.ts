/**
 * Decimal commas where no comma separates anything (review of issue 12, findings 2 and 7):
 * w + xi + yj + zk with decimal commas is one expression; a list that mixes separating
 * commas with decimal commas is refused with the note on how to write them, whatever its count.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { readQuat } from "../../src/math/answer";
import { InputSyntaxError, parseQuat } from "../../src/math/parse";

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

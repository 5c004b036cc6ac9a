import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { evenStops, positionAmong, stopFrom } from "../../../src/widgets/kit/steps";

/** Ascending stops, at least two, far enough apart that the slack never joins two. */
const stopsArb = fc
  .uniqueArray(fc.integer({ min: -1000, max: 1000 }), { minLength: 2, maxLength: 12 })
  .map((a) => [...a].sort((x, y) => x - y));
const SLACK = 1e-6;

describe("steps over a list of stops", () => {
  it("count the stops a value has reached: before the first is at 0, past the last at the end", () => {
    const stops = [0, 0.25, 0.5, 0.75, 1];
    expect(positionAmong(stops, 0, SLACK)).toEqual({ at: 0, of: 4 });
    expect(positionAmong(stops, 0.3, SLACK)).toEqual({ at: 1, of: 4 });
    expect(positionAmong(stops, 0.5 - SLACK / 2, SLACK)).toEqual({ at: 2, of: 4 });
    expect(positionAmong(stops, -1, SLACK)).toEqual({ at: 0, of: 4 });
    expect(positionAmong(stops, 2, SLACK)).toEqual({ at: 4, of: 4 });
    expect(positionAmong([5], 5, SLACK)).toBeUndefined();
  });

  it("step from the position: between two stops, forward to the next and back past the one reached", () => {
    const stops = [0, 1, 2];
    expect(stopFrom(stops, 1.5, 1, SLACK)).toBe(2);
    expect(stopFrom(stops, 1.5, -1, SLACK)).toBe(0);
    expect(stopFrom(stops, 0.5, -1, SLACK)).toBeUndefined();
    expect(stopFrom(stops, 2, 1, SLACK)).toBeUndefined();
  });

  it("agree for any stops and any value: forward iff at < of, to at + 1; back iff at > 0, to at − 1", () => {
    fc.assert(
      fc.property(
        stopsArb,
        fc.double({ min: -1100, max: 1100, noNaN: true }),
        fc.constantFrom<1 | -1>(1, -1),
        (stops, v, d) => {
          const p = positionAmong(stops, v, SLACK);
          if (!p || p.at < 0 || p.at > p.of || p.of !== stops.length - 1) return false;
          const next = stopFrom(stops, v, d, SLACK);
          const can = d > 0 ? p.at < p.of : p.at > 0;
          if (next === undefined) return !can;
          const q = positionAmong(stops, next, SLACK);
          return can && q?.at === p.at + d && q.of === p.of;
        },
      ),
    );
  });

  it("space even stops evenly, ends included", () => {
    expect(evenStops(0, 90, 8)).toEqual([0, 90, 180, 270, 360, 450, 540, 630, 720]);
  });
});

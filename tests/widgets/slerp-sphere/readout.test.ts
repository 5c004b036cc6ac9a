/**
 * What <slerp-sphere> says: the short-way test's choice, each method's value at t, and the
 * lesson's worked examples.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { METHODS, interpolateBy } from "../../../src/math/interp-series";
import { parseQuat } from "../../../src/math/parse";
import * as Q from "../../../src/math/quat";
import * as V from "../../../src/math/vec3";
import { RAD_PER_DEG as DEG } from "../../../src/widgets/kit/format";
import {
  choiceSentence,
  circleDescription,
  quatText,
  readQuatInput,
  readoutLines,
  rotationSentence,
  stateOf,
  turnDegrees,
} from "../../../src/widgets/slerp-sphere/readout";
import { CHAIN, ROUNDING, expectClose, tUnit, unitQuat } from "../../math/support";

const QUARTER = Q.quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0);
const LONG = Q.quat(-Math.SQRT1_2, Math.SQRT1_2, 0, 0);

function line(s: ReturnType<typeof stateOf>, name: string): string {
  return readoutLines(s).find((l) => l.name === name)?.text ?? "";
}

describe("the state at t", () => {
  it("holds each method's value as src/math gives it, and the end the short-way test picks", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, fc.boolean(), (p, q, t, shortest) => {
        const s = stateOf(p, q, t, shortest, "inverse");
        for (const m of METHODS) expectClose(s.values[m], interpolateBy(m, p, q, t, { shortest }), 0);
        expect(s.negated).toBe(shortest && Q.dot(p, q) < 0);
        expectClose(s.used, s.negated ? Q.neg(q) : q, 0);
        expectClose(s.other, Q.neg(s.used), 0);
        // The way taken and the way not taken share the circle: α + α' = π.
        expect(s.alpha + s.otherAlpha).toBeCloseTo(Math.PI, 14);
        if (shortest) expect(s.alpha).toBeLessThanOrEqual(Math.PI / 2 + ROUNDING);
      }),
      { numRuns: 1000 },
    );
  });

  it("matches the lesson's worked example: slerp at ½ is an eighth of a turn, |lerp| = cos 22.5°", () => {
    const s = stateOf(Q.IDENTITY, QUARTER, 0.5, true, "inverse");
    expectClose(s.values.slerp, Q.quat(Math.cos(Math.PI / 8), Math.sin(Math.PI / 8), 0, 0), ROUNDING);
    expect(s.lerpNorm).toBeCloseTo(Math.cos(Math.PI / 8), 14);
    expect(s.alpha).toBeCloseTo(Math.PI / 4, 14);
    expect(line(s, "lerp-norm")).toBe("|lerp(t)| = 0.9239");
    expect(line(s, "slerp")).toBe("slerp(t) = (0.9239, 0.3827, 0.0000, 0.0000)");
  });

  it("takes −q for the lesson's long-way pair when the short way is on (90°), q itself when off (270°)", () => {
    const short = stateOf(Q.IDENTITY, LONG, 0.5, true, "inverse");
    expect(short.negated).toBe(true);
    expect(2 * short.alpha).toBeCloseTo(90 * DEG, 13);
    expect(line(short, "used")).toBe("q used = −q = (0.7071, −0.7071, 0.0000, 0.0000): a turn of 90°");
    expect(choiceSentence(short)).toMatch(
      /p·q = −0\.7071 < 0: the test picks −q, the short way \(a turn of 90°\)/u,
    );
    expect(choiceSentence(short)).toMatch(/take −p/u);
    const long = stateOf(Q.IDENTITY, LONG, 0.5, false, "inverse");
    expect(long.negated).toBe(false);
    expect(2 * long.alpha).toBeCloseTo(270 * DEG, 13);
    expect(choiceSentence(long)).toMatch(
      /short way is off: the path goes to q itself, the long way \(a turn of 270°\)/u,
    );
    // At t = ½ the long way's slerp has turned 135° about +x; the short way's 45° about −x.
    expectClose(long.tips.slerp!, Q.rotate(Q.fromAxisAngle(V.X_AXIS, 135 * DEG), V.Z_AXIS), CHAIN);
    expectClose(short.tips.slerp!, Q.rotate(Q.fromAxisAngle(V.X_AXIS, -45 * DEG), V.Z_AXIS), CHAIN);
  });

  it("keeps q when p·q = 0, where both ways turn 180°", () => {
    const s = stateOf(Q.IDENTITY, Q.quat(0, 0, 1, 0), 0.5, true, "inverse");
    expect(s.negated).toBe(false);
    expect(choiceSentence(s)).toMatch(/equally far \(each a turn of 180°\).*keeps q/u);
  });

  it("says nothing moves when p = q", () => {
    const s = stateOf(Q.IDENTITY, Q.IDENTITY, 0.3, true, "inverse");
    expect(choiceSentence(s)).toMatch(/same quaternion/u);
    for (const m of METHODS) expectClose(s.tips[m]!, V.Z_AXIS, ROUNDING);
  });

  it("says under q v q* how far lerp's tip sinks: |lerp|², cos² 22.5° = 0.8536 at ½", () => {
    const s = stateOf(Q.IDENTITY, QUARTER, 0.5, true, "conjugate");
    expect(V.length(s.tips.lerp!)).toBeCloseTo(Math.cos(Math.PI / 8) ** 2, 14);
    expect(line(s, "lerp-norm")).toMatch(/\|lerp\|² = 0\.8536/u);
    expect(rotationSentence(s)).toMatch(/sinks inside the sphere \(to \|lerp\|² = 0\.8536 at t = 0\.5\)/u);
    expect(rotationSentence(stateOf(Q.IDENTITY, QUARTER, 0.5, true, "inverse"))).toMatch(
      /lerp and nlerp are even the same rotation/u,
    );
  });
});

describe("the slides' −p", () => {
  it("is the same choice seen from the other end: from −p to q is the path from p to −q, negated", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tUnit, (p, q, t) => {
        for (const m of METHODS) {
          const fromMinusP = interpolateBy(m, Q.neg(p), q, t, { shortest: false });
          const toMinusQ = interpolateBy(m, p, Q.neg(q), t, { shortest: false });
          expectClose(fromMinusP, Q.neg(toMinusQ), CHAIN);
        }
      }),
      { numRuns: 1000 },
    );
  });
});

describe("the text", () => {
  it("writes numbers with four decimals and a true minus sign", () => {
    const s = stateOf(Q.IDENTITY, LONG, 0.25, false, "inverse");
    expect(line(s, "q")).toBe("q = (−0.7071, 0.7071, 0.0000, 0.0000)");
    expect(line(s, "t")).toBe("t = 0.25");
    expect(readoutLines(s).map((l) => l.name)).toEqual([
      "t",
      "p",
      "q",
      "dot",
      "used",
      "lerp",
      "lerp-norm",
      "nlerp",
      "slerp",
      "fast",
      "tips",
    ]);
  });

  it("writes a quaternion for the URL that parseQuat reads back to within 1e-6", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const back = parseQuat(quatText(q));
        expect(Q.maxAbsDiff(back, q)).toBeLessThanOrEqual(0.5e-6 + ROUNDING);
      }),
      { numRuns: 1000 },
    );
  });
});

describe("typed p and q", () => {
  it("reads four numbers as typed, not yet normalized, √2/2 and all", () => {
    expect(readQuatInput("0, 0, 2, 0")).toEqual(Q.quat(0, 0, 2, 0));
    expectClose(readQuatInput("(√2/2, √2/2, 0, 0)"), QUARTER, ROUNDING);
  });

  it("refuses what is no quaternion, and the zero quaternion, saying why in words", () => {
    expect(() => readQuatInput("1, 2, oops")).toThrow(/^Not a quaternion: .+\.$/u);
    expect(() => readQuatInput("0,0,0,0")).toThrow(
      "The zero quaternion is no rotation: give four numbers, not all zero.",
    );
  });
});

describe("degrees and the circle's description", () => {
  it("writes a turn in degrees to a tenth, trailing .0 dropped, a true minus, never −0", () => {
    expect(turnDegrees(Math.PI / 2)).toBe("90°");
    expect(turnDegrees(12.5 * DEG)).toBe("12.5°");
    expect(turnDegrees(-45 * DEG)).toBe("−45°");
    expect(turnDegrees(-0.04 * DEG)).toBe("0°");
    expect(turnDegrees(179.96 * DEG)).toBe("180°");
  });

  it("says which end lerp's chord runs to: q, or −q when the short way took it", () => {
    const kept = circleDescription(stateOf(Q.IDENTITY, QUARTER, 0.5, true, "inverse"));
    expect(kept).toMatch(/from p to q, inside the circle/u);
    expect(kept).toMatch(/the other way, to −q\.$/u);
    const taken = circleDescription(stateOf(Q.IDENTITY, LONG, 0.5, true, "inverse"));
    expect(taken).toMatch(/from p to −q, inside the circle/u);
    expect(taken).toMatch(/the other way, to q\.$/u);
  });
});

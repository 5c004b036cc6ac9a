/**
 * <exercise-interp>'s pure part: for every kind and (sampled) variant the worked solution
 * passes, −q passes with its note, and each recognised mistake, typed to four decimals as a
 * student would, gets its own hint; the answers agree with src/math.
 */
import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { markleyMean } from "../../../src/math/average";
import { fromEuler, toEuler } from "../../../src/math/euler";
import { slerp } from "../../../src/math/interpolate";
import type { Quat } from "../../../src/math/quat";
import * as Q from "../../../src/math/quat";
import { mulberry32 } from "../../../src/math/random";
import * as V from "../../../src/math/vec3";
import type { Verdict } from "../../../src/widgets/exercise-interp/checker";
import { checkGimbal, checkQuatAnswers } from "../../../src/widgets/exercise-interp/checker";
import { hints, message, showQuat } from "../../../src/widgets/exercise-interp/feedback";
import type { GimbalProblem, Kind, Problem } from "../../../src/widgets/exercise-interp/problems";
import {
  LESSON_CASES,
  MAX_VARIANT,
  candidates,
  gimbalAnswer,
  gimbalValues,
  nextSeed,
  problemFor,
  shortWayAnswer,
  shortestArcAnswer,
  unitPair,
  usable,
} from "../../../src/widgets/exercise-interp/problems";

/** Variants sampled per property: each check is a few µs, so hundreds cost nothing. */
const RUNS = 300;
const seeds = fc.integer({ min: 0, max: MAX_VARIANT });
/** What a student types: four decimals, as the solution shows them. */
const typed = (q: Quat): string => showQuat(q).replace(/−/gu, "-");

type QuatProblem = Exclude<Problem, GimbalProblem>;

function one(p: QuatProblem, a1: string, a2 = ""): Record<string, Verdict> {
  return checkQuatAnswers(p, { a1, a2 }).fields;
}

describe("every variant is usable and reproducible", () => {
  for (const kind of ["shortest-arc", "gimbal", "short-way", "average"] as const satisfies readonly Kind[]) {
    it(`${kind}: the same seed gives the same problem, and its mistakes are told apart`, () => {
      fc.assert(
        fc.property(seeds, (seed) => {
          const p = problemFor(kind, seed);
          expect(problemFor(kind, seed)).toEqual(p);
          expect(usable(p)).toBe(true);
        }),
        { numRuns: RUNS },
      );
    });
  }

  it("variant 0 is the lesson's case, and New numbers never repeats the current seed", () => {
    expect(problemFor("gimbal", 0)).toBe(LESSON_CASES.gimbal);
    fc.assert(
      fc.property(seeds, fc.integer({ min: 0, max: 2 ** 31 }), (seed, r) => {
        const next = nextSeed(seed, mulberry32(r));
        expect(next).not.toBe(seed);
        expect(next >= 1 && next <= MAX_VARIANT).toBe(true);
      }),
      { numRuns: 50 },
    );
  });
});

describe("shortest-arc", () => {
  it("the answer is fromTo(a, b): it turns â onto b̂", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("shortest-arc", seed) as Extract<Problem, { kind: "shortest-arc" }>;
        const q = shortestArcAnswer(p);
        const turned = Q.rotate(q, V.normalize(p.a));
        expect(V.maxAbsDiff(turned, V.normalize(p.b))).toBeLessThan(1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  it("the solution typed to four decimals is right, −q is right with a note, 2q is 'not normalized'", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("shortest-arc", seed) as QuatProblem;
        const q = shortestArcAnswer(p as Extract<Problem, { kind: "shortest-arc" }>);
        expect(one(p, typed(q)).a1).toEqual({ kind: "right" });
        expect(one(p, typed(Q.neg(q))).a1).toEqual({ kind: "right", note: "negated" });
        expect(one(p, typed(Q.scale(q, 2))).a1?.kind).toBe("not-normalized");
      }),
      { numRuns: RUNS },
    );
  });

  it("the slide's Melax form, the unnormalized axis, the reverse turn and the full angle each get their own hint", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("shortest-arc", seed) as QuatProblem;
        const [, ...mistakes] = candidates(p);
        expect(mistakes.map((m) => m.id)).toEqual([
          "melax-slide",
          "axis-not-normalized",
          "reverse",
          "full-angle",
        ]);
        const messages = new Set<string>();
        for (const m of mistakes) {
          const v = one(p, typed(m.value)).a1;
          expect(v).toEqual({ kind: "mistake", id: m.id });
          messages.add(message(v!, p, "a1"));
          // Negated, the mistake is still recognised as itself.
          expect(one(p, typed(Q.neg(m.value))).a1).toEqual({ kind: "mistake", id: m.id });
        }
        expect(messages.size).toBe(mistakes.length);
      }),
      { numRuns: RUNS },
    );
  });

  it("the lesson's case: a = x, b = 2y gives the quarter turn about z, and the slide's form (2√2, 0, 0, √2/2)", () => {
    const p = LESSON_CASES["shortest-arc"];
    expect(one(p, "(√2/2, 0, 0, √2/2)").a1).toEqual({ kind: "right" });
    expect(one(p, "(2.8284, 0, 0, 0.7071)").a1).toEqual({ kind: "mistake", id: "melax-slide" });
    // The arccos form with r = a × b = (0, 0, 2) unnormalized.
    expect(one(p, "(0.7071, 0, 0, 1.4142)").a1).toEqual({ kind: "mistake", id: "axis-not-normalized" });
    expect(one(p, "(0.7071, 0, 0, -0.7071)").a1).toEqual({ kind: "mistake", id: "reverse" });
    expect(one(p, "(0, 0, 0, 1)").a1).toEqual({ kind: "mistake", id: "full-angle" });
  });
});

describe("gimbal", () => {
  it("the answer agrees with toEuler: locked exactly at ±90°, and fromEuler of the combination alone is the same rotation", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("gimbal", seed) as GimbalProblem;
        const a = gimbalAnswer(p);
        const rad = Math.PI / 180;
        expect(a.locked).toBe(Math.abs(p.pitch) === 90);
        const q = fromEuler({ yaw: p.yaw * rad, pitch: p.pitch * rad, roll: p.roll * rad });
        expect(toEuler(q).locked).toBe(a.locked);
        if (a.locked) {
          const alone = fromEuler({ yaw: a.value * rad, pitch: p.pitch * rad, roll: 0 });
          expect(Q.sameRotation(alone, q, 1e-12)).toBe(true);
          const combination = a.combination === "difference" ? p.yaw - p.roll : p.yaw + p.roll;
          expect(Math.abs(((combination - a.value + 540) % 360) - 180)).toBeLessThan(1e-9);
        }
      }),
      { numRuns: RUNS },
    );
  });

  it("the right answers score 2 of 2; each recognised mistake gets its own hint", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("gimbal", seed) as GimbalProblem;
        const a = gimbalAnswer(p);
        const yes = a.locked ? "yes" : "no";
        const combination = a.combination ?? "";
        const [right, ...wrong] = gimbalValues(p).map((v) => v.toFixed(1));
        const r = checkGimbal(p, { locked: yes, combination, value: right! });
        expect([r.score, r.max, r.readable]).toEqual([2, 2, true]);
        const ids = wrong.map((value) => {
          const v = checkGimbal(p, { locked: yes, combination, value }).fields.deg!;
          expect(v.kind).toBe("mistake");
          return v.kind === "mistake" ? v.id : "";
        });
        expect(ids).toEqual(a.locked ? ["combination", "sign"] : ["distance-sign", "distance-sign"]);
        if (a.locked) {
          const other = combination === "difference" ? "sum" : "difference";
          expect(checkGimbal(p, { locked: "yes", combination: other, value: right! }).fields.deg).toEqual({
            kind: "mistake",
            id: "combination",
          });
          expect(checkGimbal(p, { locked: "no", combination: "", value: "0" }).fields.locked).toEqual({
            kind: "mistake",
            id: "missed-lock",
          });
        } else {
          const near = 90 - Math.abs(p.pitch) <= 2;
          expect(checkGimbal(p, { locked: "yes", combination: "sum", value: "1" }).fields.locked).toEqual({
            kind: "mistake",
            id: near ? "near-lock" : "not-near-lock",
          });
        }
      }),
      { numRuns: RUNS },
    );
  });

  it("the lesson's case: yaw 30°, pitch 90°, roll 10° leaves yaw − roll = 20°", () => {
    const p = LESSON_CASES.gimbal;
    expect(checkGimbal(p, { locked: "yes", combination: "difference", value: "20°" }).score).toBe(2);
    expect(checkGimbal(p, { locked: "yes", combination: "difference", value: "40" }).fields.deg).toEqual({
      kind: "mistake",
      id: "combination",
    });
    expect(checkGimbal(p, { locked: "yes", combination: "difference", value: "-20" }).fields.deg).toEqual({
      kind: "mistake",
      id: "sign",
    });
    // 20° and 380° are one angle.
    expect(checkGimbal(p, { locked: "yes", combination: "difference", value: "380" }).score).toBe(2);
    // 89° is close but not locked.
    const near: GimbalProblem = { ...p, pitch: 89 };
    expect(
      checkGimbal(near, { locked: "yes", combination: "difference", value: "20" }).fields.locked,
    ).toEqual({
      kind: "mistake",
      id: "near-lock",
    });
    expect(checkGimbal(near, { locked: "no", combination: "", value: "1" }).score).toBe(2);
  });

  it("an unreadable angle is a syntax verdict, and nothing is scored", () => {
    const r = checkGimbal(LESSON_CASES.gimbal, { locked: "yes", combination: "difference", value: "2o" });
    expect(r.fields.deg?.kind).toBe("syntax");
    expect(r.readable).toBe(false);
  });
});

describe("short-way", () => {
  it("the answer is slerp's own: it heads for the end with p·end ≥ 0, and its point at t is slerp(p, q, t)", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("short-way", seed) as Extract<Problem, { kind: "short-way" }>;
        const { p: from, q } = unitPair(p);
        const a = shortWayAnswer(p);
        expect(Q.dot(from, a.end)).toBeGreaterThan(0);
        expect(Q.maxAbsDiff(a.at, slerp(from, q, p.t))).toBe(0);
      }),
      { numRuns: RUNS },
    );
  });

  it("the solution scores 2 of 2; the long way, lerp, nlerp each get their own hint; the slides' −p is accepted with a note", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("short-way", seed) as Extract<Problem, { kind: "short-way" }>;
        const a = shortWayAnswer(p);
        const right = checkQuatAnswers(p, { a1: typed(a.end), a2: typed(a.at) });
        expect([right.score, right.max]).toEqual([2, 2]);
        const { p: from, q } = unitPair(p);
        const negative = Q.dot(from, q) < 0;
        const wrongEnd = one(p, typed(Q.neg(a.end)), typed(a.at)).a1;
        expect(wrongEnd).toEqual({ kind: "mistake", id: negative ? "long-way" : "needless-negation" });
        if (negative) {
          // Keep q, start from −p: slerp(−p, q, t) = −slerp(p, −q, t).
          const minusP = slerp(Q.neg(from), q, p.t);
          const r = checkQuatAnswers(p, { a1: typed(q), a2: typed(minusP) });
          expect(r.fields.a1).toEqual({ kind: "right", note: "minus-p" });
          expect(r.score).toBe(2);
        }
        const [, ...mistakes] = candidates(p, "at");
        const messages = new Set<string>();
        for (const m of mistakes) {
          const v = one(p, typed(a.end), typed(m.value)).a2;
          expect(v).toEqual({ kind: "mistake", id: m.id });
          messages.add(message(v!, p, "a2"));
        }
        expect(messages.size).toBe(mistakes.length);
        // nlerp is a mistake only where it differs from slerp: never at t = ½.
        if (p.t === 0.5) expect(mistakes.some((m) => m.id === "nlerp")).toBe(false);
      }),
      { numRuns: RUNS },
    );
  });

  it("the lesson's case: p = 1, q = (−0.866, 0, 0, 0.5) has p·q < 0; slerp heads for −q and passes (0.9659, 0, 0, −0.2588)", () => {
    const p = LESSON_CASES["short-way"];
    const r = checkQuatAnswers(p, { a1: "(0.866, 0, 0, -0.5)", a2: "(0.9659, 0, 0, -0.2588)" });
    expect(r.score).toBe(2);
    expect(one(p, "(-0.866, 0, 0, 0.5)", "(0.2588, 0, 0, 0.9659)")).toEqual({
      a1: { kind: "mistake", id: "long-way" },
      a2: { kind: "mistake", id: "long-way" },
    });
    expect(one(p, "(0.866, 0, 0, -0.5)", "(0.933, 0, 0, -0.25)").a2).toEqual({
      kind: "mistake",
      id: "lerp-not-normalized",
    });
  });
});

describe("average", () => {
  it("the answer is Markley's mean; the naive mean of the components as given gets its own hint", () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p = problemFor("average", seed) as Extract<Problem, { kind: "average" }>;
        const m = markleyMean(p.qs);
        expect(one(p, typed(m)).a1).toEqual({ kind: "right" });
        expect(one(p, typed(Q.neg(m))).a1).toEqual({ kind: "right", note: "negated" });
        const [, naive, raw] = candidates(p);
        expect(one(p, typed(naive!.value)).a1).toEqual({ kind: "mistake", id: "naive-mean" });
        expect(one(p, typed(raw!.value)).a1).toEqual({ kind: "mistake", id: "naive-sum" });
        // The mixed signs are real: some member is in the other hemisphere.
        expect(p.qs.some((q) => Q.dot(q, m) < 0)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("hints", () => {
  it("every problem has hints ending in a solution that the checker accepts", () => {
    for (const kind of ["shortest-arc", "short-way", "average"] as const) {
      fc.assert(
        fc.property(seeds, (seed) => {
          const p = problemFor(kind, seed) as QuatProblem;
          const steps = hints(p);
          expect(steps.at(-1)?.title).toBe("Solution");
          // The quaternions the solution shows, typed back as they read.
          const shown = [...(steps.at(-1)?.text ?? "").matchAll(/\([−\d., ]+\)/gu)].map((x) =>
            x[0].replace(/−/gu, "-"),
          );
          const r = checkQuatAnswers(p, { a1: shown[0] ?? "", a2: shown[1] ?? "" });
          expect(r.score).toBe(r.max);
        }),
        { numRuns: 100 },
      );
    }
  });
});

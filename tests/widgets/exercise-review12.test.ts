/**
 * The review of issue 12's answer model (/work/brief/review-12.md): answers a student would
 * type that the checkers misjudged, one test per finding. Each asserts what a student must
 * be told; none loosens what counts as right.
 */
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { coarseText, compare, readNumber, roundsFrom } from "../../src/math/answer";
import { mul } from "../../src/math/quat";
import { vec3 } from "../../src/math/vec3";
import type { Quat } from "../../src/math/quat";
import { checkExercise } from "../../src/widgets/exercise-product/checker";
import { MAX_VARIANT as PRODUCT_VARIANTS, variant } from "../../src/widgets/exercise-product/variants";
import { candidates, check, distinct, rightAnswer } from "../../src/widgets/exercise-rotation/checker";
import {
  KINDS as ROTATION_KINDS,
  LESSON_PROBLEMS,
  MAX_VARIANT as ROTATION_VARIANTS,
  variant as rotationVariant,
} from "../../src/widgets/exercise-rotation/problems";
import { checkQuatAnswers, readDegrees } from "../../src/widgets/exercise-interp/checker";
import { steps } from "../../src/widgets/exercise-rotation/solution";
import { message } from "../../src/widgets/exercise-interp/feedback";
import { WIDGETS, parseAttr } from "../../src/core/schema";
import type { Problem as InterpProblem } from "../../src/widgets/exercise-interp/problems";
import {
  candidates as interpCandidates,
  problemFor,
  shortWayAnswer,
} from "../../src/widgets/exercise-interp/problems";

type QuatProblem = Exclude<InterpProblem, { kind: "gimbal" }>;

const DECIMALS = [3, 4] as const;

/** v to d decimals as a student writes it, with a decimal comma or point: "0,612", "0". */
function rounded(v: number, d: number, comma: boolean): string {
  const t = (Math.abs(v) < 0.5 * 10 ** -d ? 0 : v).toFixed(d);
  return comma ? t.replace(".", ",") : t;
}

/** (w, x, y, z) typed as w + xi + yj + zk, each term rounded to d decimals. */
function algebraic(c: readonly number[], d: number, comma: boolean): string {
  const [w, ...v] = c.map((x) => rounded(x, d, comma));
  return [w, ...v.map((x, n) => `${x.startsWith("-") ? "- " + x.slice(1) : "+ " + x}${"ijk"[n]}`)].join(" ");
}

/** A tuple typed to d decimals: "(0.612, 0.354, …)". */
function tuple(c: readonly number[], d: number): string {
  return `(${c.map((v) => rounded(v, d, false)).join(", ")})`;
}

const four = (q: Quat): number[] => [q.w, q.x, q.y, q.z];

describe("finding 1: exact forms against data shown rounded to 4 decimals", () => {
  const lesson = problemFor("short-way", 0) as QuatProblem;

  test("the lesson's short way, typed exactly, is right: (√3/2, 0, 0, −1/2) and cos(15°) − sin(15°)k", () => {
    const r = checkQuatAnswers(lesson, { a1: "(√3/2, 0, 0, −1/2)", a2: "cos(15°) − sin(15°)k" });
    expect(r.fields).toEqual({ a1: { kind: "right" }, a2: { kind: "right" } });
    expect(r.score).toBe(2);
  });

  test("a quaternion of length 1 to three decimals is never told to divide by its norm", () => {
    // The answer scaled by 1.0002 … 1.0009, typed exactly: off by more than FLOOR, yet a unit
    // quaternion to the three decimals asked for, so "Divide by the norm" would contradict itself.
    fc.assert(
      fc.property(fc.integer({ min: 10002, max: 10009 }), (n) => {
        const v = checkQuatAnswers(lesson, { a1: `(√3/2·${n}/10000, 0, 0, −${n}/20000)`, a2: "" }).fields.a1;
        expect(v?.kind).not.toBe("not-normalized");
        expect(v?.kind).not.toBe("right");
      }),
    );
  });
});

describe("finding 2: w + xi + yj + zk with decimal commas, in every variant", () => {
  test("a complex answer with decimal commas, kept in the URL, reads back on reload", () => {
    const spec = WIDGETS["exercise-rotation"].attributes.answer;
    expect(parseAttr(spec, "-1,232 + 1,866i")).toEqual({ w: -1.232, x: 1.866, y: 0, z: 0 });
  });

  for (const d of DECIMALS) {
    test(`axis-angle: the answer as w + xi + yj + zk to ${d} decimals with commas is right`, () => {
      fc.assert(
        fc.property(fc.integer({ min: 0, max: ROTATION_VARIANTS }), (seed) => {
          const p = rotationVariant("axis-angle", seed, distinct);
          const text = algebraic(rightAnswer(p), d, true);
          expect(check(p, text).score, text).toBe(1);
        }),
        { numRuns: 300 },
      );
    });

    test(`Exercise 1: both products as w + xi + yj + zk to ${d} decimals with commas are right`, () => {
      fc.assert(
        fc.property(fc.integer({ min: 1, max: PRODUCT_VARIANTS }), (seed) => {
          const { q1, q2 } = variant(seed);
          const r = checkExercise(
            q1,
            q2,
            algebraic(four(mul(q1, q2)), d, true),
            algebraic(four(mul(q2, q1)), d, true),
          );
          expect(r.score).toBe(2);
        }),
        { numRuns: 300 },
      );
    });
  }
});

describe("finding 5: a right answer rounded to 1 or 2 decimals is coarse, never a mistake", () => {
  const quatKinds = fc.constantFrom("shortest-arc", "short-way", "average" as const);
  /** Sampled: a full sweep of every variant takes seconds, too long for a loaded CI machine. */
  const RUNS = 300;

  test("roundsFrom: the truth rounded to the decimals typed, and nothing a unit further", () => {
    expect(roundsFrom([readNumber("0.6")], [0.63])).toBe(true);
    expect(roundsFrom([readNumber("0.6")], [0.66])).toBe(false);
    expect(roundsFrom([readNumber("0.61")], [0.6124])).toBe(true);
    // A whole number is held as 0.000 would be: "1" is no rounding of 0.6.
    expect(roundsFrom([readNumber("1")], [0.6])).toBe(false);
  });

  test("short-way variant 677: the point at t to 1 decimal, (0.6, 0.0, −0.8, 0.0), is coarse, not nlerp", () => {
    const p = problemFor("short-way", 677) as QuatProblem;
    const v = checkQuatAnswers(p, { a1: "", a2: "(0.6, 0.0, -0.8, 0.0)" }).fields.a2;
    expect(v).toMatchObject({ kind: "coarse", decimals: 1 });
  });

  /** The verdicts on a quaternion problem's right answers typed to d decimals that are neither right nor coarse. */
  function interpNotCoarse(p: QuatProblem, d: number): string[] {
    const texts =
      p.kind === "short-way"
        ? { a1: tuple(four(shortWayAnswer(p).end), d), a2: tuple(four(shortWayAnswer(p).at), d) }
        : { a1: tuple(four(interpCandidates(p)[0]!.value), d) };
    return Object.entries(checkQuatAnswers(p, texts).fields)
      .filter(([, v]) => v.kind !== "right" && v.kind !== "coarse")
      .map(([field, v]) => `${field}: ${v.kind}`);
  }

  // The short-way variants (of all 9999) whose point at t, to 1 decimal, was taken for a mistake.
  test.each([677, 947, 1614, 2979, 3492, 3643, 5285, 6248, 6520, 7152, 7694, 8108, 8318, 8477])(
    "short-way variant %i, to 1 and 2 decimals",
    (seed) => {
      const p = problemFor("short-way", seed) as QuatProblem;
      expect([...interpNotCoarse(p, 1), ...interpNotCoarse(p, 2)]).toEqual([]);
    },
  );

  for (const d of [1, 2]) {
    const s = d === 1 ? "" : "s";
    test(`lessons 5–8, every kind, to ${d} decimal${s}`, () => {
      fc.assert(
        fc.property(quatKinds, fc.integer({ min: 0, max: 9999 }), (kind, seed) => {
          expect(interpNotCoarse(problemFor(kind, seed) as QuatProblem, d)).toEqual([]);
        }),
        { numRuns: RUNS },
      );
    });

    test(`axis-angle, complex-rotate, compose and cross, to ${d} decimal${s}`, () => {
      fc.assert(
        fc.property(
          fc.constantFrom(...ROTATION_KINDS),
          fc.integer({ min: 0, max: ROTATION_VARIANTS }),
          (kind, seed) => {
            const p = rotationVariant(kind, seed, distinct);
            const a = rightAnswer(p);
            const text =
              p.kind === "complex-rotate"
                ? `${rounded(a[0]!, d, false)} + ${rounded(a[1]!, d, false)}i`
                : tuple(a, d);
            expect(["correct", "negated", "coarse"]).toContain(check(p, text).verdict.kind);
          },
        ),
        { numRuns: RUNS },
      );
    });

    test(`Exercise 1, to ${d} decimal${s}`, () => {
      fc.assert(
        fc.property(fc.integer({ min: 1, max: PRODUCT_VARIANTS }), (seed) => {
          const { q1, q2 } = variant(seed);
          const r = checkExercise(q1, q2, tuple(four(mul(q1, q2)), d), tuple(four(mul(q2, q1)), d));
          expect(["correct", "coarse"]).toContain(r.pq.verdict.kind);
          expect(["correct", "coarse"]).toContain(r.qp.verdict.kind);
        }),
        { numRuns: RUNS },
      );
    });
  }
});

describe("finding 3: the length check allows for the precision typed", () => {
  test("axis-angle variant 1, the full angle typed to 2 decimals, is not blamed on the length", () => {
    const p = rotationVariant("axis-angle", 1, distinct);
    expect(p).toMatchObject({ axis: { x: 1, y: 0, z: 1 }, degrees: 60 });
    expect(check(p, "(0.50, 0.61, 0.00, 0.61)").verdict.kind).not.toBe("length");
  });

  test("no unit quaternion or length-keeping answer typed to 1 or 2 decimals is told its length is wrong", () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...ROTATION_KINDS),
        fc.integer({ min: 0, max: ROTATION_VARIANTS }),
        fc.integer({ min: 1, max: 2 }),
        (kind, seed, d) => {
          const p = rotationVariant(kind, seed, distinct);
          if (p.kind === "cross") return;
          const right = rightAnswer(p);
          const size = Math.hypot(...right);
          // Every mistake of the same length as the answer: a turn the wrong way, the full angle, …
          for (const c of candidates(p).filter((m) => Math.abs(Math.hypot(...m.value) - size) < 1e-9)) {
            const text =
              p.kind === "complex-rotate"
                ? `${rounded(c.value[0]!, d, false)} + ${rounded(c.value[1]!, d, false)}i`
                : tuple(c.value, d);
            expect(check(p, text).verdict.kind, `${kind} ${seed} ${text}`).not.toBe("length");
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe("finding 8: the degree field takes one unit, at the end", () => {
  test.each([
    ["20", 20, 0],
    ["20°", 20, 0],
    ["20º", 20, 0],
    ["20 deg", 20, 0],
    ["20 degrees", 20, 0],
    ["20 Degrees", 20, 0],
    ["-20,5 °", -20.5, 1],
    ["(20°)", 20, 0],
  ])("%s is %d degrees, typed to %i decimals", (text, value, decimals) => {
    const r = readDegrees(text);
    expect(r).toEqual({ value, typed: { value, decimals } });
  });

  test.each(["20°°", "20° deg", "20 degrees°"])("%s is refused, at the second unit", (text) => {
    const r = readDegrees(text);
    expect("verdict" in r && r.verdict.kind).toBe("syntax");
    if ("verdict" in r && r.verdict.kind === "syntax") expect(r.verdict.message).toMatch(/character \d+/u);
  });
});

describe('finding 6: "cut off" only for digits that were cut off', () => {
  const S2 = Math.SQRT1_2;

  test("0.708 for 0.70711 was rounded up wrongly, not cut off, and is not told to round", () => {
    const c = compare([readNumber("0.708")], [S2]);
    expect(c).toMatchObject({ kind: "coarse", decimals: 2, typed: 3, cutOff: false });
    if (c.kind === "coarse") expect(coarseText(c)).not.toMatch(/cut it off|give 3/u);
  });

  test("0.353 for √2/4 = 0.35355 is cut off, and told so", () => {
    expect(compare([readNumber("0.353")], [S2 / 2])).toMatchObject({ kind: "coarse", cutOff: true });
  });

  test("three decimals cut off are said to be; one unit off the rounding, when not the cut, is not", () => {
    fc.assert(
      fc.property(fc.double({ min: -5, max: 5, noNaN: true }), (v) => {
        const cut = Math.trunc(v * 1000) / 1000;
        const c = compare([readNumber(cut.toFixed(3))], [v]);
        if (c.kind === "coarse") expect(c.cutOff, cut.toFixed(3)).toBe(true);
        const up = (Number(v.toFixed(3)) + Math.sign(v) * 1e-3).toFixed(3);
        const d = compare([readNumber(up)], [v]);
        if (d.kind === "coarse") expect(d.cutOff, up).toBe(false);
      }),
    );
  });
});

describe("finding 4: a calculator left in radians, typed as numbers, in the axis-angle exercise", () => {
  test("the lesson's (1, 1, 0), 90°: (0.525, 0.602, 0.602, 0), cos and sin of 45 radians, is that mistake", () => {
    const p = LESSON_PROBLEMS["axis-angle"];
    expect(check(p, "0.525, 0.602, 0.602, 0").verdict).toEqual({ kind: "mistake", mistake: "wrong-unit" });
  });

  test("in most variants the radians' answer is told apart, and then to 3 and 4 decimals it is that mistake", () => {
    let told = 0;
    for (let seed = 0; seed <= 300; seed++) {
      const p = rotationVariant("axis-angle", seed, distinct);
      if (p.kind !== "axis-angle") continue;
      const c = candidates(p).find((m) => m.mistake === "wrong-unit");
      if (!c) continue;
      told++;
      for (const d of DECIMALS)
        expect(check(p, tuple(c.value, d)).verdict).toEqual({ kind: "mistake", mistake: "wrong-unit" });
    }
    expect(told).toBeGreaterThan(200);
  });
});

describe("finding 10: Exercise 1's swapped product typed to 2 decimals", () => {
  test("the issue's pair: (0.61, 0.35, 0.61, −0.35) for q1q2 is the swap, not the k component", () => {
    const q1 = { w: Math.sqrt(3) / 2, x: 0.5, y: 0, z: 0 };
    const q2 = { w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 };
    expect(checkExercise(q1, q2, "(0.61, 0.35, 0.61, -0.35)", "").pq.verdict.kind).toBe("swapped");
  });

  test("in every variant, the other product to 2 decimals is the swap, or coarse where it rounds as the answer", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: PRODUCT_VARIANTS }), (seed) => {
        const { q1, q2 } = variant(seed);
        const v = checkExercise(q1, q2, tuple(four(mul(q2, q1)), 2), "").pq.verdict.kind;
        expect(["swapped", "coarse"]).toContain(v);
      }),
      { numRuns: 300 },
    );
  });
});

describe("finding 10: the cross product's worked solution in text", () => {
  test("brackets a negative factor, as the typeset one does: 2·(−3), never 2·−3 or − −3", () => {
    const p = { kind: "cross", a: vec3(1, 2, -1), b: vec3(-3, 0, 2) } as const;
    const text = steps(p).at(-1)!.text;
    expect(text).toContain("2·2 − (−1)·0");
    expect(text).not.toMatch(/·−|− −/u);
    for (let seed = 1; seed <= 200; seed++) {
      const q = rotationVariant("cross", seed, distinct);
      expect(steps(q).at(-1)!.text).not.toMatch(/·−|− −/u);
    }
  });
});

describe("finding 4: cos(45) for cos(45°) in the shortest-arc exercise", () => {
  test("the lesson's x onto 2y, typed cos(45) + sin(45)k, is the radians mistake, with the course's hint", () => {
    const p = problemFor("shortest-arc", 0) as QuatProblem;
    expect(checkQuatAnswers(p, { a1: "cos(45°) + sin(45°)k" }).score).toBe(1);
    const v = checkQuatAnswers(p, { a1: "cos(45) + sin(45)k" }).fields.a1!;
    expect(v).toEqual({ kind: "mistake", id: "radians" });
    expect(message(v, p, "a1")).toMatch(/cos\(45\) is the cosine of 45 radians/u);
  });
});

describe("the e2e's cases, as units", () => {
  test('two decimals rounded right, 0.61 for 0.6124, are not "cut off": give 3', () => {
    const c = compare([readNumber("0.61")], [0.6124]);
    expect(c).toMatchObject({ kind: "coarse", decimals: 2, cutOff: false });
    if (c.kind === "coarse") expect(coarseText(c)).toBe("Right to 2 decimals: give 3.");
  });

  test("cos(45) typed as text in the axis-angle exercise is the radians slip, not the calculator's", () => {
    const p = LESSON_PROBLEMS["axis-angle"];
    expect(check(p, "cos(45), sin(45)·√2/2, sin(45)·√2/2, 0").verdict).toEqual({
      kind: "mistake",
      mistake: "radians",
    });
  });
});

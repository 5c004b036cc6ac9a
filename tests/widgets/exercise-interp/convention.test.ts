/**
 * <exercise-interp>'s quaternion kinds in another convention (issue 16): posed in its axes,
 * a right answer typed in its order and axes is right, and the same numbers w first are not.
 */
import { describe, expect, it } from "vitest";
import { PRESETS, quatToAxes, quatToConvention } from "../../../src/math/convention";
import type { Quat } from "../../../src/math/quat";
import { checkQuatAnswers } from "../../../src/widgets/exercise-interp/checker";
import { hints, question } from "../../../src/widgets/exercise-interp/feedback";
import { setComponentOrder } from "../../../src/widgets/kit/format";
import {
  KINDS,
  LESSON_CASES,
  MAX_VARIANT,
  averageAnswer,
  problemFor,
  problemIn,
  shortWayAnswer,
  shortestArcAnswer,
} from "../../../src/widgets/exercise-interp/problems";
import type { Problem } from "../../../src/widgets/exercise-interp/problems";

const UNITY = PRESETS.unity;
const listed = (n: readonly number[]): string => n.map((v) => v.toFixed(4)).join(", ");
const inUnity = (q: Quat): string => listed(quatToConvention(q, UNITY));
const wFirst = (q: Quat): string => {
  const r = quatToAxes(q, UNITY.axes);
  return listed([r.w, r.x, r.y, r.z]);
};

describe("the lesson's cases in Unity's convention", () => {
  it("shortest-arc: a and b in Unity's axes, the arc typed x, y, z, w", () => {
    const course = LESSON_CASES["shortest-arc"];
    const posed = problemIn(course, UNITY.axes);
    expect([posed.a, posed.b]).toEqual([
      { x: 1, y: 0, z: 0 },
      { x: 0, y: 2, z: 0 },
    ]);
    const q = shortestArcAnswer(course);
    // (0, 0, √2/2, √2/2) in the course is (0, 0, √2/2, √2/2) in Unity too: the turn about z keeps its sign.
    expect(checkQuatAnswers(posed, { a1: inUnity(q) }, "xyzw").fields.a1?.kind).toBe("right");
    expect(checkQuatAnswers(posed, { a1: wFirst(q) }, "xyzw").fields.a1?.kind).not.toBe("right");
  });

  it("shortest-arc: the question and the solution written w last, its formula too", () => {
    setComponentOrder("xyzw");
    try {
      const posed = problemIn(LESSON_CASES["short-way"], UNITY.axes);
      expect(question(posed)).toContain("p = (0, 0, 0, 1)");
      const arc = problemIn(LESSON_CASES["shortest-arc"], UNITY.axes);
      expect(hints(arc).at(-1)?.text).toBe(
        "q = (sin θ/2 · r̂, cos θ/2) = (0, 0, 0.7071, 0.7071). −q is the same rotation.",
      );
    } finally {
      setComponentOrder("wxyz");
    }
  });

  it("average: the members in Unity's axes, the mean typed in its order", () => {
    const course = LESSON_CASES.average;
    const posed = problemIn(course, UNITY.axes);
    expect(posed.qs[0]).toEqual({ w: 0.9659, x: -0.2588, y: 0, z: 0 });
    const mean = averageAnswer(course);
    expect(checkQuatAnswers(posed, { a1: inUnity(mean) }, "xyzw").fields.a1?.kind).toBe("right");
    expect(checkQuatAnswers(posed, { a1: wFirst(mean) }, "xyzw").fields.a1?.kind).not.toBe("right");
    // In the course's own axes the Unity numbers are another rotation.
    expect(checkQuatAnswers(course, { a1: wFirst(mean) }).fields.a1?.kind).not.toBe("right");
  });

  it("short-way: both answers typed in Unity's order and axes score 2", () => {
    const course = LESSON_CASES["short-way"];
    const posed = problemIn(course, UNITY.axes);
    const { end, at } = shortWayAnswer(course);
    const r = checkQuatAnswers(posed, { a1: inUnity(end), a2: inUnity(at) }, "xyzw");
    expect(r.score).toBe(2);
  });

  it("gimbal keeps the course's yaw, pitch and roll", () => {
    expect(problemIn(LESSON_CASES.gimbal, UNITY.axes)).toBe(LESSON_CASES.gimbal);
  });
});

it("every variant's right answer, converted, is right posed in each convention", () => {
  for (const kind of KINDS) {
    if (kind === "gimbal") continue;
    for (let seed = 1; seed <= MAX_VARIANT; seed += 97) {
      const p = problemFor(kind, seed) as Exclude<Problem, { kind: "gimbal" }>;
      for (const c of [PRESETS.unity, PRESETS.ros, PRESETS.blender]) {
        const posed = problemIn(p, c.axes);
        const answer =
          p.kind === "shortest-arc"
            ? { a1: shortestArcAnswer(p) }
            : p.kind === "average"
              ? { a1: averageAnswer(p) }
              : { a1: shortWayAnswer(p).end, a2: shortWayAnswer(p).at };
        const texts = {
          a1: listed(quatToConvention(answer.a1, c)),
          ...(answer.a2 ? { a2: listed(quatToConvention(answer.a2, c)) } : {}),
        };
        const r = checkQuatAnswers(posed, texts, c.order);
        expect(r.score, `${kind} ${seed} ${c.axes}`).toBe(r.max);
      }
    }
  }
});

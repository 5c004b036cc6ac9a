/**
 * The rotation exercises in another convention (issue 16): the problem posed in its axes, a
 * right answer typed in its order and axes is right, and the order mistake is the other order.
 */
import { afterEach, describe, expect, test } from "vitest";
import {
  PRESETS,
  quatFromAxes,
  quatToConvention,
  vecFromAxes,
  vecToAxes,
} from "../../../src/math/convention";
import { rotate } from "../../../src/math/quat";
import type { Quat } from "../../../src/math/quat";
import { check, distinct, rightAnswer, rotationOf } from "../../../src/widgets/exercise-rotation/checker";
import type { Problem } from "../../../src/widgets/exercise-rotation/problems";
import {
  KINDS,
  LESSON_PROBLEMS,
  MAX_VARIANT,
  problemIn,
  variant,
} from "../../../src/widgets/exercise-rotation/problems";
import {
  answerText,
  feedback,
  placeholder,
  question,
  steps,
} from "../../../src/widgets/exercise-rotation/solution";
import { setComponentOrder } from "../../../src/widgets/kit/format";

const UNITY = PRESETS.unity;
const THREE = PRESETS.three;
const list = (n: readonly number[]): string => n.map((v) => v.toFixed(4)).join(", ");

function close(got: readonly number[], want: readonly number[]): void {
  expect(got).toHaveLength(want.length);
  got.forEach((g, n) => {
    expect(g).toBeCloseTo(want[n] ?? NaN, 12);
  });
}

afterEach(() => {
  setComponentOrder("wxyz");
});

describe("axis-angle in Unity's and three.js's conventions", () => {
  const course = LESSON_PROBLEMS["axis-angle"];
  const q = rotationOf(course as Extract<Problem, { kind: "axis-angle" }>);

  test("the axis is posed in Unity's axes, and the answer is the course's q converted", () => {
    const posed = problemIn(course, UNITY.axes);
    expect(posed.kind === "axis-angle" && posed.axis).toEqual({ x: -1, y: -1, z: 0 });
    // The tool's own formula on its own axis gives the course's rotation written in its axes.
    const n = quatToConvention(q, UNITY);
    close(rightAnswer(posed), [n[3], n[0], n[1], n[2]]);
  });

  test("the right answer typed x, y, z, w in Unity's axes is right; in the course's it is not", () => {
    const posed = problemIn(course, UNITY.axes);
    const typed = list(quatToConvention(q, UNITY));
    expect(check(posed, typed, "xyzw").verdict.kind).toBe("correct");
    // The same numbers where w comes first are not this rotation.
    expect(check(problemIn(course, "course"), typed, "wxyz").verdict.kind).not.toBe("correct");
  });

  test("a sum w + xi + yj + zk is read as written in a w-last convention", () => {
    const posed = problemIn(course, THREE.axes);
    expect(check(posed, "√2/2 + 1/2 i + 1/2 j + 0k", "xyzw").verdict.kind).toBe("correct");
  });

  test("the order mistake flips: w first typed where w comes last", () => {
    const posed = problemIn(course, UNITY.axes);
    const [x, y, z, w] = quatToConvention(q, UNITY);
    const wFirst = list([w, x, y, z]);
    expect(check(posed, wFirst, "xyzw").verdict).toEqual({ kind: "mistake", mistake: "xyzw" });
    // x, y, z, w typed in Unity's order is no mistake there, only in the course's.
    expect(check(posed, list([x, y, z, w]), "xyzw").verdict.kind).toBe("correct");
    const c = quatToConvention(q, PRESETS.course);
    expect(check(course, list([c[1], c[2], c[3], c[0]]), "wxyz").verdict).toEqual({
      kind: "mistake",
      mistake: "xyzw",
    });
  });

  test("the hint, the question and the worked solution name the order they read", () => {
    setComponentOrder("xyzw");
    const posed = problemIn(course, UNITY.axes);
    const hint = feedback(posed, { kind: "mistake", mistake: "xyzw" });
    expect(hint).toContain("in the order (w, x, y, z)");
    expect(hint).toContain("w comes last");
    expect(question(posed)).toContain("(x,\u00a0y,\u00a0z,\u00a0w), w last");
    expect(question(posed)).toContain("r = (−1,\u00a0−1,\u00a00)");
    expect(placeholder(posed)).toBe("(x, y, z, w) or w + xi + yj + zk");
    const solution = steps(posed).at(-1);
    expect(solution?.text).toContain(`q = ${answerText(posed)}, w last`);
    expect(answerText(posed)).toBe("(−1/2, −1/2, 0, √2/2)");
    expect(solution?.tex).toContain("$w$ last");
    setComponentOrder("wxyz");
    expect(feedback(course, { kind: "mistake", mistake: "xyzw" })).toContain("in the order (x, y, z, w)");
  });

  test("a negated answer is still right in Unity's order", () => {
    const posed = problemIn(course, UNITY.axes);
    const n = quatToConvention(q, UNITY).map((v) => -v);
    expect(check(posed, list(n), "xyzw").verdict.kind).toBe("negated");
  });
});

describe("compose in other axes", () => {
  const course = LESSON_PROBLEMS.compose as Extract<Problem, { kind: "compose" }>;

  test.each(["unity", "zup"] as const)(
    "the point posed in %s's axes, the answer the converted image",
    (axes) => {
      const posed = problemIn(course, axes);
      const image = rotate(rotationOf(course), course.p);
      const v = vecToAxes(image, axes);
      close(rightAnswer(posed), [v.x, v.y, v.z]);
      expect(check(posed, list([v.x, v.y, v.z])).verdict.kind).toBe("correct");
      // A point typed in the tool's axes is kept as the course's (the widget's courseValue).
      const back = vecFromAxes(v, axes);
      close([back.x, back.y, back.z], [image.x, image.y, image.z]);
    },
  );

  test("in Unity's left-handed axes a positive angle turns clockwise, and the hint says so", () => {
    const posed = problemIn(course, "unity");
    const v = { kind: "mistake", mistake: "angle-sign" } as const;
    expect(feedback(posed, v, true)).toContain(
      "clockwise seen from the tip of the axis in these left-handed axes",
    );
    expect(feedback(course, v)).toContain("counterclockwise seen from the tip of the axis");
    expect(feedback(posed, { kind: "mistake", mistake: "conjugate" }, true)).toContain("left hand");
  });

  test("Unity's turn about the course's x axis is the opposite angle about its own x", () => {
    const posed = problemIn(course, "unity");
    expect(posed.kind === "compose" && [posed.q1, posed.q2]).toEqual([
      { axis: "z", degrees: 90 },
      { axis: "x", degrees: -90 },
    ]);
    const q: Quat = rotationOf(posed as Extract<Problem, { kind: "compose" }>);
    const back = quatFromAxes(q, "unity");
    const course2 = rotationOf(course);
    expect(
      Math.abs(back.w * course2.w + back.x * course2.x + back.y * course2.y + back.z * course2.z),
    ).toBeCloseTo(1, 12);
  });
});

describe("the complex plane and the cross product follow no convention", () => {
  test.each(["complex-rotate", "cross"] as const)("%s is posed the same in every axes", (kind) => {
    for (const axes of ["unity", "zup"] as const)
      expect(problemIn(LESSON_PROBLEMS[kind], axes)).toBe(LESSON_PROBLEMS[kind]);
  });
});

test("every variant stays distinct posed in every convention's axes", () => {
  for (const kind of KINDS) {
    for (let seed = 1; seed <= MAX_VARIANT; seed += 13) {
      const p = variant(kind, seed, distinct);
      for (const axes of ["unity", "zup"] as const) expect(distinct(problemIn(p, axes))).toBe(true);
    }
  }
});

/**
 * Exercise 1 in a w-last convention (issue 16): the algebra follows only the component order,
 * so a product typed x, y, z, w is read so, a sum as written, and the pair and the worked
 * solution are shown in that order.
 */
import { afterEach, describe, expect, it } from "vitest";
import { mul, quat } from "../../../src/math/quat";
import { checkExercise } from "../../../src/widgets/exercise-product/checker";
import { feedback } from "../../../src/widgets/exercise-product/feedback";
import { showTuple, solve, withExact } from "../../../src/widgets/exercise-product/solution";
import { setComponentOrder } from "../../../src/widgets/kit/format";

const s = Math.SQRT1_2;
const Q1 = quat(s, 0, 0, s);
const Q2 = quat(s, 0, s, 0);
const LESSON = withExact({ q1: Q1, q2: Q2 });
const xyzw = (q: { w: number; x: number; y: number; z: number }): string =>
  [q.x, q.y, q.z, q.w].map((v) => v.toFixed(4)).join(", ");
const wxyz = (q: { w: number; x: number; y: number; z: number }): string =>
  [q.w, q.x, q.y, q.z].map((v) => v.toFixed(4)).join(", ");

afterEach(() => {
  setComponentOrder("wxyz");
});

describe("exercise-product in (x, y, z, w) order", () => {
  const pq = mul(Q1, Q2);
  const qp = mul(Q2, Q1);

  it("reads both products typed x, y, z, w as right", () => {
    const r = checkExercise(Q1, Q2, xyzw(pq), xyzw(qp), "xyzw");
    expect([r.pq.verdict.kind, r.qp.verdict.kind, r.score]).toEqual(["correct", "correct", 2]);
  });

  it("does not take the same numbers w first: (w, x, y, z) typed where w comes last is wrong", () => {
    // q2q1 = (1/2, 1/2, 1/2, 1/2) reads the same in both orders; q1q2 = (1/2, −1/2, 1/2, 1/2) does not.
    expect(checkExercise(Q1, Q2, wxyz(pq), wxyz(qp), "xyzw").pq.verdict.kind).not.toBe("correct");
    // And in the course's order the w-last list is the wrong one.
    expect(checkExercise(Q1, Q2, xyzw(pq), xyzw(qp)).pq.verdict.kind).not.toBe("correct");
  });

  it("reads a sum w + xi + yj + zk as written in either order", () => {
    const sum = "1/2 − 1/2 i + 1/2 j + 1/2 k";
    expect([pq.w, pq.x]).toEqual([expect.closeTo(0.5, 12), expect.closeTo(-0.5, 12)] as number[]);
    expect(checkExercise(Q1, Q2, sum, "0", "xyzw").pq.verdict.kind).toBe("correct");
  });

  it("shows the pair and the products in the active order", () => {
    setComponentOrder("xyzw");
    expect(showTuple(Q1, LESSON.exact?.q1).text).toBe("(0, 0, √2/2, √2/2)");
    const solution = solve(LESSON);
    expect(solution.shownPq.text).toBe("(−1/2, 1/2, 1/2, 1/2)");
    expect(solution.steps.at(-1)?.text).toContain(`= ${solution.shownQp.text}`);
    const right = checkExercise(Q1, Q2, xyzw(pq), xyzw(qp), "xyzw");
    expect(feedback(right.qp.verdict, "qp", LESSON)).toContain(solution.shownQp.text);
  });
});

/**
 * <exercise-rotation kind="…" variant="…">: the checked exercises of lessons 1, 3 and 4.
 * The student types a complex number, a quaternion or a vector; Check says whether it is
 * right and, when not, which common mistake it looks like (checker.ts), with a hint of its
 * own (solution.ts). Hints come one step at a time, the last being the worked solution.
 * "New numbers" draws a seeded variant (problems.ts), kept in the URL as `variant`; the
 * answer goes in the URL (`answer` or `vector`) once the student leaves the field or checks,
 * and a link with an answer is checked again on load. Each Check is recorded in the progress
 * store, keeping the best score. Messages are plain text; the hints are typeset with
 * KaTeX, loaded when the first hint is shown.
 *
 * The problem follows the toolbar's convention (problems.ts, problemIn): its axes, points and
 * quaternions are written in the convention's axes, a quaternion is typed and shown in its
 * component order, and the answer is kept in the course's (the URL's `answer` and `vector`
 * are written in the convention, as every widget's). The complex plane and the cross product
 * follow none (see problemIn).
 */
import "../exercise.css";
import "./exercise-rotation.css";
import { defineWidget } from "../base";
import type { AnswerField } from "../exercise-kit";
import { texStep } from "../exercise-hints";
import { ExerciseElement, isZero } from "../exercise-kit";
import type { Convention } from "../../math/convention";
import { quatFromAxes, sameConvention, vecFromAxes } from "../../math/convention";
import type { Space } from "../kit/convention";
import { activeConvention, attrTextIn } from "../kit/convention";
import { vec3 } from "../../math/vec3";
import { exerciseRotationPurpose, summarizeExerciseRotation } from "../kit/summaries/exercise-rotation";
import type { AttrSpec, AttrValue } from "../../core/schema";
import { WIDGETS } from "../../core/schema";
import type { Verdict } from "./checker";
import { MAX_SCORE, asQuat, check, distinct, parseAnswer, turnQuat } from "./checker";
import type { CodeRotation } from "../kit/code";
import { fromAxisAngle } from "../../math/quat";
import type { Kind, Problem } from "./problems";
import { KINDS, LESSON_PROBLEMS, MAX_VARIANT, nextSeed, problemIn, variant } from "./problems";
import { answerLabel, feedback, placeholder, question, steps } from "./solution";

const SPEC = WIDGETS["exercise-rotation"].attributes;
/** The answer attributes' "nothing typed" values: 0 is never a rotated point or a rotation quaternion, (0, 0, 0) never a rotated non-zero p, nor a × b here (a and b are never parallel: b × a would be no mistake). */
const NO_ANSWER = SPEC.answer.default;
const NO_VECTOR = SPEC.vector.default;

class ExerciseRotation extends ExerciseElement<"exercise-rotation"> {
  /** Built in setup(): its id comes from the widget's id, which a constructor cannot read yet. */
  private answer!: AnswerField;
  private readonly hintList = this.hintsFor({
    solutionLabel: "Show the worked solution",
    steps: () => steps(this.posed),
    item: texStep,
  });
  private shown: { kind: Kind; seed: number; convention: Convention } | undefined;
  /** The problem in the course's convention, as drawn. */
  private problem: Problem = LESSON_PROBLEMS["complex-rotate"];
  /** The problem as the convention shown poses it: what the question, the checker and the hints use. */
  private posed: Problem = this.problem;

  constructor() {
    super("exercise-rotation", "er");
  }

  private get kind(): Kind {
    return this.kindOf(this.state.kind, KINDS, "complex-rotate");
  }

  /** 0 is the lesson's own problem. */
  private get seed(): number {
    return this.seedBelow(this.state.variant, MAX_VARIANT);
  }

  /** The attribute this kind's answer is kept in. */
  private get answerAttr(): "answer" | "vector" {
    return this.kind === "compose" || this.kind === "cross" ? "vector" : "answer";
  }

  /**
   * `answer` is a complex number for complex-rotate (the plane: no convention) and a rotation
   * for axis-angle; `vector` a point for compose, and the cross product's numbers for cross.
   */
  protected override attrSpace(
    values: Readonly<Record<string, AttrValue>>,
    name: string,
    spec: AttrSpec,
  ): Space {
    const kind = values.kind;
    if (name === "answer") return kind === "axis-angle" ? "full" : "none";
    if (name === "vector") return kind === "compose" ? "full" : "none";
    return super.attrSpace(values, name, spec);
  }

  /**
   * A switch of convention with an answer typed: the field keeps the same rotation or point,
   * written in the new convention, even when it was not yet stored; a text that does not
   * parse stays as it is, to be told so on Check.
   */
  protected override conventionChanged(): void {
    const before = this.shown?.convention;
    const text = this.answer.input.value.trim();
    if (!before || text === "") return;
    const attr = this.answerAttr;
    try {
      const value = this.courseValue(parseAnswer(this.posed, text, before.order), before);
      const space = this.attrSpace({ kind: this.kind }, attr, SPEC[attr]);
      const again = attrTextIn(value, space, activeConvention());
      if (again !== undefined) this.answer.input.value = again;
    } catch {
      // Unreadable in either convention: left for Check to say so.
    }
  }

  /** A parsed answer (in convention `c`) as the course value its attribute keeps. */
  private courseValue(a: readonly number[], c: Convention): AttrValue {
    const p = this.problem;
    if (p.kind === "axis-angle") return quatFromAxes(asQuat(a), c.axes);
    const v = vec3(a[0] ?? 0, a[1] ?? 0, a[2] ?? 0);
    if (p.kind === "compose") return vecFromAxes(v, c.axes);
    return p.kind === "cross" ? v : complexAsQuat(p, a);
  }

  protected setup(): void {
    this.answer = this.answerField("answer", () => {
      this.storeAnswer();
    });
    // A phone's keyboard would capitalise the first letter, an i or a j here.
    this.answer.input.setAttribute("autocapitalize", "off");
    this.layout({
      fields: [this.answer.wrap],
      hints: this.hintList,
      another: "New numbers",
      onAnother: () => {
        this.newNumbers();
      },
      summary: false,
    });
  }

  /** An answer that parses goes in the URL; a typo stays on screen, never in a link. */
  private storeAnswer(): void {
    const text = this.answer.input.value.trim();
    const attr = this.answerAttr;
    const none = attr === "vector" ? NO_VECTOR : NO_ANSWER;
    if (text === "") {
      this.setValues({ [attr]: this.emptyValue(attr) }, { [attr]: none });
      return;
    }
    let value: AttrValue;
    const c = this.shown?.convention ?? activeConvention();
    try {
      value = this.courseValue(parseAnswer(this.posed, text, c.order), c);
    } catch {
      // Said under the field when it is checked; the URL keeps the last answer that parsed.
      return;
    }
    this.setValues({ [attr]: value }, { [attr]: text });
  }

  private emptyValue(attr: "answer" | "vector"): AttrValue {
    return attr === "vector" ? { x: 0, y: 0, z: 0 } : { w: 0, x: 0, y: 0, z: 0 };
  }

  /** Checks the answer; `record` (a press of Check) stores the score, a restore from a link does not. */
  protected check(record: boolean): void {
    const order = (this.shown?.convention ?? activeConvention()).order;
    const result = check(this.posed, this.answer.input.value, order);
    this.showVerdict(result.verdict);
    const readable = result.value !== undefined;
    this.noteProgress(
      readable ? { kind: "scored", score: result.score, max: MAX_SCORE } : { kind: "unreadable" },
    );
    if (readable && record) {
      this.recordBest(result.score, MAX_SCORE);
      this.storeAnswer();
    }
    if (record && !readable) {
      this.answer.input.focus();
      if (result.verdict.kind === "syntax") {
        const { start, end } = result.verdict;
        const n = this.answer.input.value.length;
        this.answer.input.setSelectionRange(Math.min(start, n), Math.min(Math.max(end, start + 1), n));
      }
    }
    this.announce(this.answer.message.textContent);
  }

  private showVerdict(v: Verdict): void {
    const leftHanded = this.shown?.convention.axes === "unity";
    this.verdict(
      this.answer,
      feedback(this.posed, v, leftHanded),
      v.kind === "correct" || v.kind === "negated",
      v,
    );
  }

  private newNumbers(): void {
    const attr = this.answerAttr;
    this.setValues(
      { variant: nextSeed(this.seed), [attr]: this.emptyValue(attr) },
      { [attr]: attr === "vector" ? NO_VECTOR : NO_ANSWER },
    );
    this.answer.input.focus();
  }

  protected update(): void {
    const kind = this.kind;
    const seed = this.seed;
    const convention = activeConvention();
    const before = this.shown;
    const same = before !== undefined && before.kind === kind && before.seed === seed;
    if (same && sameConvention(before.convention, convention) && !this.resetting) return;
    // Only the convention changed: the same problem in new numbers, the typed answer kept
    // (conventionChanged wrote it anew) and judged again if it had been.
    const switched = same && !this.resetting;
    const wasJudged = switched && this.answer.message.textContent !== "";
    const fresh = before !== undefined;
    this.shown = { kind, seed, convention };
    this.problem = seed === 0 ? LESSON_PROBLEMS[kind] : variant(kind, seed, distinct);
    this.posed = problemIn(this.problem, convention.axes);
    if (!switched) this.newProblem(exerciseRotationPurpose(kind));
    this.dataset.kind = kind;
    this.given.textContent = question(this.posed);
    this.variantLabel.textContent = this.variantWords(seed);
    this.answer.label.textContent = answerLabel(this.posed);
    this.answer.input.placeholder = placeholder(this.posed);
    if (switched) this.hintList.redraw();
    else this.hintList.clear();
    this.clearVerdict(this.answer);
    if (switched) {
      if (wasJudged) this.check(false);
      return;
    }
    this.answer.input.value = isZero(this.state[this.answerAttr]) ? "" : this.text(this.answerAttr);
    // An answer restored from a link is checked again, so the page shows what its sender saw.
    if (!fresh && this.answer.input.value !== "") this.check(false);
  }

  protected override summary(): readonly string[] {
    return summarizeExerciseRotation({
      kind: this.kind,
      variant: this.variantLabel.textContent,
      progress: this.progress,
      hints: this.hintProgress(),
    });
  }

  protected describe(): string {
    return `${this.given.textContent} ${this.variantLabel.textContent} ${this.answer.message.textContent}`.trim();
  }

  /** The rotation of the solution: θ about the axis, or q1, q2 and q2 q1 (q1 first). */
  protected override solutionRotations(): readonly CodeRotation[] {
    const p = this.problem;
    if (p.kind === "axis-angle")
      return [{ name: "q", q: fromAxisAngle(p.axis, (p.degrees * Math.PI) / 180) }];
    if (p.kind !== "compose") return [];
    const q1 = turnQuat(p.q1);
    const q2 = turnQuat(p.q2);
    return [
      { name: "q1", q: q1 },
      { name: "q2", q: q2 },
      { name: "q2q1", q: q2, product: { by: q1 } },
    ];
  }
}

/** A complex answer is kept as the quaternion re + im·i, the form the schema's `answer` reads. */
function complexAsQuat(p: Problem, a: readonly number[]): AttrValue {
  if (p.kind === "complex-rotate") return { w: a[0] ?? 0, x: a[1] ?? 0, y: 0, z: 0 };
  return asQuat(a);
}

defineWidget("exercise-rotation", ExerciseRotation);

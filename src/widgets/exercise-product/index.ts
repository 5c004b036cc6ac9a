/**
 * <exercise-product q1="…" q2="…">: Exercise 1, checked. The student types q1q2 and q2q1 in
 * any form parseQuat reads; Check says which are right and, for a wrong one, which common
 * mistake it looks like and where (checker.ts). Hints come one step at a time, the last
 * being the worked solution (KaTeX, loaded only then). "Try another" draws a seeded pair
 * (variants.ts), kept in the URL as `variant`; the answers go in the URL as `a1` and `a2`
 * once the student leaves a field or checks. Each check is recorded in the progress store.
 *
 * Of the toolbar's convention only the component order applies (the algebra has no axes): the
 * pair, the answers and the worked solution are written and read in it, (x, y, z, w) where w
 * comes last, and a switch writes the typed answers again in the new order.
 */
import "../exercise.css";
import "./exercise-product.css";
import { renderTex } from "../../core/katex-lazy";
import type { ExactQuat } from "../../math/exact";
import { parseQuat, parseQuatExact } from "../../math/parse";
import type { ComponentOrder } from "../../math/convention";
import { eQuat } from "../../math/exact";
import { activeConvention, attrTextIn, followOrderWords, parseQuatIn } from "../kit/convention";
import { listsFour, toWxyz } from "../exercise-convention";
import type { Quat } from "../../math/quat";
import { norm, quat } from "../../math/quat";
import type { CodeRotation } from "../kit/code";
import { defineWidget } from "../base";
import type { AnswerField } from "../exercise-kit";
import { ExerciseElement } from "../exercise-kit";
import { EXERCISE_PRODUCT_PURPOSE, summarizeExerciseProduct } from "../kit/summaries/exercise-product";
import { el } from "../kit/dom";
import { WIDGETS } from "../../core/schema";
import type { Check, Which } from "./checker";
import { checkExercise } from "./checker";
import { feedback } from "./feedback";
import { fourOf, productName, showTuple, solve, withExact } from "./solution";
import type { Problem } from "./variants";
import { MAX_VARIANT, nextSeed, variant } from "./variants";

/** The answers' attribute value that means "nothing typed": 0 is never a product of two unit quaternions. */
const NO_ANSWER = WIDGETS["exercise-product"].attributes.a1.default;
const NONE = quat(0, 0, 0, 0);

interface Field extends AnswerField {
  readonly which: Which;
  readonly attr: "a1" | "a2";
}

class ExerciseProduct extends ExerciseElement<"exercise-product"> {
  private readonly fields: Field[] = [];
  private readonly hintList = this.hintsFor({
    solutionLabel: "Show the worked solution",
    steps: () => solve(this.problem).steps,
    item: (step, li, prerendered) => {
      const math = el("div", { className: "ep-tex" });
      li.append(el("strong", { text: step.title }), math);
      // The lesson's own pair was typeset by the build: then KaTeX is not even loaded.
      if (prerendered) math.append(prerendered);
      void (prerendered ? Promise.resolve() : renderTex(math, step.tex, true, step.text)).then(() => {
        // A formula wider than the widget scrolls: then it must be reachable by keyboard too.
        if (math.scrollWidth > math.clientWidth + 1) {
          math.tabIndex = 0;
          math.setAttribute("role", "group");
          math.setAttribute("aria-label", `${step.title}, scrolls sideways: ${step.text}`);
        }
      });
    },
  });
  /** The seed the view was built for; a change (try another, Reset, the URL) rebuilds it. */
  private shownSeed: number | undefined;
  /** The component order the view is written in; a switch writes it again. */
  private shownOrder: ComponentOrder = activeConvention().order;
  private problem: Problem = { q1: { w: 1, x: 0, y: 0, z: 0 }, q2: { w: 1, x: 0, y: 0, z: 0 } };

  constructor() {
    super("exercise-product", "ep");
  }

  /** 0 is the lesson's own q1 and q2. */
  private get seed(): number {
    return this.seedBelow(this.state.variant, MAX_VARIANT);
  }

  private problemFor(seed: number): Problem {
    const own = (name: "q1" | "q2"): Quat => this.state[name];
    if (seed !== 0) return variant(seed);
    // The lesson's pair is exact when its text is ("√2/2"); a decimal such as 0.3 stays a double.
    let exact: { q1: ExactQuat; q2: ExactQuat } | undefined;
    try {
      const e1 = exactIn(this.text("q1"), this.shownOrder);
      const e2 = exactIn(this.text("q2"), this.shownOrder);
      exact = e1 && e2 ? { q1: e1, q2: e2 } : undefined;
    } catch {
      exact = undefined;
    }
    return exact ? { q1: own("q1"), q2: own("q2"), exact } : withExact({ q1: own("q1"), q2: own("q2") });
  }

  protected setup(): void {
    for (const [which, attr] of [
      ["pq", "a1"],
      ["qp", "a2"],
    ] as const) {
      const f: Field = {
        ...this.answerField(attr, () => {
          this.storeAnswers();
        }),
        which,
        attr,
      };
      f.label.textContent = `${productName(which).text} =`;
      f.input.placeholder = "w + xi + yj + zk, or (w, x, y, z)";
      followOrderWords(f.input, "placeholder");
      this.fields.push(f);
    }
    this.layout({
      fields: this.fields.map((f) => f.wrap),
      hints: this.hintList,
      another: "Try another",
      onAnother: () => {
        this.tryAnother();
      },
      summary: true,
    });
  }

  /** The answers that parse go in the URL (a typo is kept on screen, never in a link). */
  private storeAnswers(): void {
    const values: Record<string, Quat> = {};
    const texts: Record<string, string> = {};
    for (const f of this.fields) {
      const text = f.input.value.trim();
      if (text === "") {
        values[f.attr] = NONE;
        texts[f.attr] = NO_ANSWER;
        continue;
      }
      try {
        values[f.attr] = parseQuatIn(text, activeConvention(), false);
        texts[f.attr] = text;
      } catch {
        // Said under the field when it is checked; the URL keeps the last answer that parsed.
      }
    }
    if (Object.keys(values).length > 0) this.setValues(values, texts);
  }

  /** Checks both answers; `record` (a press of Check) stores the score, a URL restore does not. */
  protected check(record: boolean): void {
    const [pqField, qpField] = this.fields;
    if (!pqField || !qpField) return;
    const result = checkExercise(
      this.problem.q1,
      this.problem.q2,
      pqField.input.value,
      qpField.input.value,
      this.shownOrder,
    );
    this.showVerdict(pqField, result.pq);
    this.showVerdict(qpField, result.qp);
    const readable = [result.pq, result.qp].every((c) => c.value !== undefined);
    const firstBad = [pqField, qpField].find((f) => f.input.getAttribute("aria-invalid") === "true");
    this.scoreLine(
      { readable, score: result.score, max: result.max },
      record,
      {
        unreadable: "Not checked yet: both answers must be quaternions I can read.",
        allRight: "Both products are right.",
      },
      () => {
        this.storeAnswers();
      },
    );
    if (record && firstBad) {
      firstBad.input.focus();
      const span = this.spans.get(firstBad);
      if (span) firstBad.input.setSelectionRange(span.start, Math.max(span.end, span.start + 1));
    }
    this.announce(
      [this.scoreText.textContent, pqField.message.textContent, qpField.message.textContent].join(" "),
    );
  }

  private readonly spans = new Map<Field, { start: number; end: number }>();

  private showVerdict(f: Field, c: Check): void {
    const v = c.verdict;
    const span = this.verdict(f, feedback(v, f.which, this.problem), v.kind === "correct", v);
    if (span) this.spans.set(f, span);
    else this.spans.delete(f);
  }

  private tryAnother(): void {
    const seed = nextSeed(this.seed);
    this.setValues({ variant: seed, a1: NONE, a2: NONE }, { a1: NO_ANSWER, a2: NO_ANSWER });
  }

  /**
   * A switch of convention: each typed answer that parses in the order it was typed in is
   * written again in the new one, the same quaternion; a text that does not parse stays.
   */
  protected override conventionChanged(): void {
    const c = activeConvention();
    for (const f of this.fields) {
      const text = f.input.value.trim();
      if (text === "") continue;
      try {
        const q = parseQuatIn(text, { ...c, order: this.shownOrder }, false);
        f.input.value = attrTextIn(q, "algebra", c) ?? text;
      } catch {
        // Unreadable in either order: left for Check to say so.
      }
    }
  }

  protected update(): void {
    const seed = this.seed;
    const order = activeConvention().order;
    const switched = seed === this.shownSeed && order !== this.shownOrder && !this.resetting;
    if (seed === this.shownSeed && !switched && !this.resetting) return;
    this.shownOrder = order;
    if (switched) {
      this.rewrite();
      return;
    }
    const fresh = this.shownSeed !== undefined;
    this.shownSeed = seed;
    this.problem = this.problemFor(seed);
    this.newProblem(EXERCISE_PRODUCT_PURPOSE);
    this.writeGiven();
    this.variantLabel.textContent =
      seed !== 0
        ? `Variant ${seed}: a new pair of unit quaternions.`
        : this.pairFromLesson()
          ? "The lesson's pair."
          : "The pair from the link.";
    this.hintList.clear();
    this.scoreText.textContent = "";
    for (const f of this.fields) {
      this.clearVerdict(f);
      f.input.value = this.answerText(f.attr, NO_ANSWER);
    }
    // Answers restored from a link are checked again, so the page shows what its sender saw.
    if (!fresh && this.fields.every((f) => f.input.value !== "")) this.check(false);
  }

  private writeGiven(): void {
    const q1 = showTuple(this.problem.q1, this.problem.exact?.q1).text;
    const q2 = showTuple(this.problem.q2, this.problem.exact?.q2).text;
    this.given.textContent = `Given q1 = ${q1} and q2 = ${q2}, compute q1q2 and q2q1.`;
  }

  /** The same problem in the new order: the pair, the open hints, and a verdict judged again. */
  private rewrite(): void {
    this.writeGiven();
    this.hintList.redraw();
    const judged = this.fields.some((f) => f.message.textContent !== "");
    if (judged) this.check(false);
  }

  /**
   * Whether q1 and q2 are the lesson's own, as its attributes give them, and not a link's:
   * compared as values, since a text in another component order is the same pair written anew.
   */
  private pairFromLesson(): boolean {
    const spec = WIDGETS["exercise-product"].attributes;
    return (["q1", "q2"] as const).every((name) => {
      const own = ownQuat(this.getAttribute(name) ?? spec[name].default);
      const q = this.state[name];
      return (
        own !== undefined &&
        [q.w - own.w, q.x - own.x, q.y - own.y, q.z - own.z].every((d) => Math.abs(d) < 1e-12)
      );
    });
  }

  protected override summary(): readonly string[] {
    return summarizeExerciseProduct({
      variant: this.variantLabel.textContent,
      progress: this.progress,
      hints: this.hintProgress(),
    });
  }

  protected describe(): string {
    return `${this.given.textContent} ${this.scoreText.textContent}`.trim();
  }

  /** The two factors and both products, when both are rotations (unit quaternions). */
  protected override solutionRotations(): readonly CodeRotation[] {
    const { q1, q2 } = this.problem;
    if (Math.abs(norm(q1) - 1) > UNIT || Math.abs(norm(q2) - 1) > UNIT) return [];
    return [
      { name: "q1", q: q1 },
      { name: "q2", q: q2 },
      { name: "q1q2", q: q1, product: { by: q2 } },
      { name: "q2q1", q: q2, product: { by: q1 } },
    ];
  }
}

/** The lesson's attribute, written in the course's order; undefined if it does not parse. */
function ownQuat(text: string): Quat | undefined {
  try {
    return parseQuat(text);
  } catch {
    return undefined;
  }
}

/** An exact quaternion from a text listed in `order` (a sum is read as written); undefined if not exact. */
function exactIn(text: string, order: ComponentOrder): ExactQuat | undefined {
  const e = parseQuatExact(text);
  if (!e || order === "wxyz" || !listsFour(text)) return e;
  const [w, x, y, z] = toWxyz(fourOf(e), order);
  return w && x && y && z ? eQuat(w, x, y, z) : undefined;
}

/** A factor typed to 15 digits is still a rotation; an algebra exercise's (1, 2, 0, 0) is not. */
const UNIT = 1e-9;

defineWidget("exercise-product", ExerciseProduct);

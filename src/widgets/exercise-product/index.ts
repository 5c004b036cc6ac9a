/**
 * <exercise-product q1="…" q2="…">: Exercise 1, checked. The student types q1q2 and q2q1 in
 * any form parseQuat reads; Check says which are right and, for a wrong one, which common
 * mistake it looks like and where (checker.ts). Hints come one step at a time, the last
 * being the worked solution (KaTeX, loaded only then). "Try another" draws a seeded pair
 * (variants.ts), kept in the URL as `variant`; the answers go in the URL as `a1` and `a2`
 * once the student leaves a field or checks. Each check is recorded in the progress store.
 */
import "./exercise-product.css";
import { recordExercise, read as readProgress } from "../../shell/progress";
import { renderTex } from "../../shell/katex-lazy";
import type { ExactQuat } from "../../math/exact";
import { parseQuat, parseQuatExact } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { quat } from "../../math/quat";
import { WidgetElement, defineWidget } from "../base";
import { WIDGETS } from "../schema";
import type { Check, Which } from "./checker";
import { checkExercise } from "./checker";
import { feedback, productName, showTuple, solve, withExact } from "./solution";
import type { Problem } from "./variants";
import { MAX_VARIANT, nextSeed, variant } from "./variants";

/** The answers' attribute value that means "nothing typed": 0 is never a product of two unit quaternions. */
const NO_ANSWER = WIDGETS["exercise-product"].attributes.a1.default;
const NONE = quat(0, 0, 0, 0);

interface Field {
  readonly which: Which;
  readonly attr: "a1" | "a2";
  readonly input: HTMLInputElement;
  readonly message: HTMLParagraphElement;
  readonly echo: HTMLParagraphElement;
}

class ExerciseProduct extends WidgetElement {
  private readonly given = document.createElement("p");
  private readonly variantLabel = document.createElement("p");
  private readonly fields: Field[] = [];
  private readonly summary = document.createElement("p");
  private readonly hintButton = document.createElement("button");
  private readonly hintList = document.createElement("ol");
  private hintsShown = 0;
  /** The seed the view was built for; a change (try another, Reset, the URL) rebuilds it. */
  private shownSeed: number | undefined;
  private problem: Problem = { q1: { w: 1, x: 0, y: 0, z: 0 }, q2: { w: 1, x: 0, y: 0, z: 0 } };
  private resetting = false;

  constructor() {
    super("exercise-product");
  }

  /** The variant's seed: 0 is the lesson's own q1 and q2; a fraction from a hand-typed URL counts as its whole part. */
  private get seed(): number {
    const n = Math.floor(this.getNumber("variant"));
    return Number.isFinite(n) && n >= 0 && n <= MAX_VARIANT ? n : 0;
  }

  private problemFor(seed: number): Problem {
    const own = (name: "q1" | "q2"): Quat => this.getQuat(name);
    if (seed !== 0) return variant(seed);
    // The lesson's pair is exact when its text is ("√2/2"); a decimal such as 0.3 stays a double.
    let exact: { q1: ExactQuat; q2: ExactQuat } | undefined;
    try {
      const e1 = parseQuatExact(this.text("q1"));
      const e2 = parseQuatExact(this.text("q2"));
      exact = e1 && e2 ? { q1: e1, q2: e2 } : undefined;
    } catch {
      exact = undefined;
    }
    return exact ? { q1: own("q1"), q2: own("q2"), exact } : withExact({ q1: own("q1"), q2: own("q2") });
  }

  /** Where the score is kept: "02-quaternion-algebra/exercise-1" (the lesson, then the section). */
  private get exerciseId(): string {
    const page = document.body.dataset.page ?? "";
    const section = this.closest("section.lesson-section")?.id ?? "";
    return `${page === "" ? "embed" : page}/${section === "" ? this.widgetId : section}`;
  }

  protected setup(): void {
    this.given.className = "ep-given";
    this.variantLabel.className = "ep-variant";

    const form = document.createElement("form");
    form.className = "ep-form";
    form.noValidate = true;
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      this.check(true);
    });
    for (const [which, attr] of [
      ["pq", "a1"],
      ["qp", "a2"],
    ] as const) {
      form.append(this.field(which, attr));
    }

    const actions = document.createElement("div");
    actions.className = "ep-actions";
    const check = document.createElement("button");
    check.type = "submit";
    check.className = "ep-check";
    check.textContent = "Check";
    this.hintButton.type = "button";
    this.hintButton.className = "ep-hint";
    this.hintButton.addEventListener("click", () => {
      this.revealHint();
    });
    const another = document.createElement("button");
    another.type = "button";
    another.className = "ep-another";
    another.textContent = "Try another";
    another.addEventListener("click", () => {
      this.tryAnother();
    });
    actions.append(check, this.hintButton, another);
    form.append(actions);

    this.summary.className = "ep-summary";
    this.summary.setAttribute("role", "status");
    this.hintList.className = "ep-hints";
    this.hintList.setAttribute("aria-label", "Hints");
    this.body.append(this.given, this.variantLabel, form, this.summary, this.hintList);
  }

  private field(which: Which, attr: "a1" | "a2"): HTMLDivElement {
    const base = `${this.widgetId}-${attr}`;
    const wrap = document.createElement("div");
    wrap.className = "ep-field";
    const label = document.createElement("label");
    label.htmlFor = base;
    label.textContent = `${productName(which).text} =`;
    const input = document.createElement("input");
    input.id = base;
    input.className = "ep-input";
    input.autocomplete = "off";
    input.spellcheck = false;
    input.placeholder = "w + xi + yj + zk, or (w, x, y, z)";
    input.setAttribute("aria-describedby", `${base}-message ${base}-echo`);
    const message = document.createElement("p");
    message.id = `${base}-message`;
    message.className = "ep-message";
    const echo = document.createElement("p");
    echo.id = `${base}-echo`;
    echo.className = "ep-echo";
    echo.hidden = true;
    const f: Field = { which, attr, input, message, echo };
    input.addEventListener("input", () => {
      // The verdict was on what was typed before: it no longer applies.
      this.clearVerdict(f);
    });
    // change fires on leaving the field or Enter: the student has stopped typing.
    input.addEventListener("change", () => {
      this.storeAnswers();
    });
    wrap.append(label, input, message, echo);
    this.fields.push(f);
    return wrap;
  }

  private clearVerdict(f: Field): void {
    f.input.removeAttribute("aria-invalid");
    f.message.textContent = "";
    f.message.className = "ep-message";
    f.echo.hidden = true;
    f.echo.replaceChildren();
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
        values[f.attr] = parseQuat(text);
        texts[f.attr] = text;
      } catch {
        // Said under the field when it is checked; the URL keeps the last answer that parsed.
      }
    }
    if (Object.keys(values).length > 0) this.setValues(values, texts);
  }

  /** Checks both answers; `record` (a press of Check) stores the score, a URL restore does not. */
  private check(record: boolean): void {
    const [pqField, qpField] = this.fields;
    if (!pqField || !qpField) return;
    const result = checkExercise(this.problem.q1, this.problem.q2, pqField.input.value, qpField.input.value);
    this.showVerdict(pqField, result.pq);
    this.showVerdict(qpField, result.qp);
    const readable = [result.pq, result.qp].every((c) => c.value !== undefined);
    const firstBad = [pqField, qpField].find((f) => f.input.getAttribute("aria-invalid") === "true");
    if (!readable) {
      this.summary.textContent = "Not checked yet: both answers must be quaternions I can read.";
    } else if (result.score === result.max) {
      this.summary.textContent = "Both products are right.";
    } else {
      this.summary.textContent = `${result.score} of ${result.max} right. The message under each answer says where to look.`;
    }
    if (readable && record) {
      this.record(result.score, result.max);
      this.storeAnswers();
    }
    if (record && firstBad) {
      firstBad.input.focus();
      const span = this.spans.get(firstBad);
      if (span) firstBad.input.setSelectionRange(span.start, Math.max(span.end, span.start + 1));
    }
    this.announce(
      [this.summary.textContent, pqField.message.textContent, qpField.message.textContent].join(" "),
    );
  }

  private readonly spans = new Map<Field, { start: number; end: number }>();

  private showVerdict(f: Field, c: Check): void {
    const v = c.verdict;
    f.message.textContent = feedback(v, f.which, this.problem);
    f.message.className = `ep-message ${v.kind === "correct" ? "is-right" : "is-wrong"}`;
    this.spans.delete(f);
    f.echo.replaceChildren();
    f.echo.hidden = true;
    if (v.kind === "syntax" || v.kind === "empty") {
      f.input.setAttribute("aria-invalid", "true");
    } else {
      f.input.removeAttribute("aria-invalid");
    }
    if (v.kind !== "syntax") return;
    // The typed text again, with the part that could not be read marked: text nodes only.
    const text = f.input.value;
    const start = Math.min(v.start, text.length);
    const end = Math.max(start, Math.min(v.end, text.length));
    this.spans.set(f, { start, end });
    const mark = document.createElement("mark");
    mark.textContent = end > start ? text.slice(start, end) : " ";
    const label = document.createElement("span");
    label.className = "visually-hidden";
    label.textContent = "Here: ";
    f.echo.append(label, text.slice(0, start), mark, text.slice(end));
    f.echo.hidden = false;
  }

  /** Keeps the best score of this exercise: a later, worse try of a new variant does not undo a success. */
  private record(score: number, max: number): void {
    const id = this.exerciseId;
    const before = readProgress().exercises[id];
    if (before && before.score / before.max > score / max) return;
    recordExercise(id, score, max);
  }

  private revealHint(): void {
    const steps = solve(this.problem).steps;
    if (this.hintsShown >= steps.length) return;
    this.hintsShown++;
    this.renderHints();
    const last = this.hintList.lastElementChild;
    if (last instanceof HTMLElement) last.scrollIntoView({ block: "nearest" });
    const step = steps[this.hintsShown - 1];
    if (step) this.announce(`${step.title}: ${step.text}`);
  }

  private renderHints(): void {
    const steps = solve(this.problem).steps;
    while (this.hintList.children.length > this.hintsShown) this.hintList.lastElementChild?.remove();
    for (let n = this.hintList.children.length; n < this.hintsShown; n++) {
      const step = steps[n];
      if (!step) break;
      const li = document.createElement("li");
      li.className = n === steps.length - 1 ? "ep-step ep-solution" : "ep-step";
      const title = document.createElement("strong");
      title.textContent = step.title;
      const math = document.createElement("div");
      math.className = "ep-tex";
      li.append(title, math);
      this.hintList.append(li);
      void renderTex(math, step.tex, true, step.text).then(() => {
        // A formula wider than the widget scrolls: then it must be reachable by keyboard too.
        if (math.scrollWidth > math.clientWidth + 1) {
          math.tabIndex = 0;
          math.setAttribute("role", "group");
          math.setAttribute("aria-label", `${step.title}, scrolls sideways: ${step.text}`);
        }
      });
    }
    const total = steps.length;
    const done = this.hintsShown >= total;
    this.hintButton.textContent = done
      ? "Solution shown"
      : this.hintsShown === total - 1
        ? "Show the worked solution"
        : `Show a hint (${this.hintsShown + 1} of ${total})`;
    this.hintButton.setAttribute("aria-disabled", String(done));
    this.hintList.hidden = this.hintsShown === 0;
  }

  private tryAnother(): void {
    const seed = nextSeed(this.seed);
    this.setValues({ variant: seed, a1: NONE, a2: NONE }, { a1: NO_ANSWER, a2: NO_ANSWER });
  }

  override reset(): void {
    this.resetting = true;
    super.reset();
    this.resetting = false;
  }

  protected update(): void {
    const seed = this.seed;
    if (seed === this.shownSeed && !this.resetting) return;
    const fresh = this.shownSeed !== undefined;
    this.shownSeed = seed;
    this.problem = this.problemFor(seed);
    const q1 = showTuple(this.problem.q1, this.problem.exact?.q1).text;
    const q2 = showTuple(this.problem.q2, this.problem.exact?.q2).text;
    this.given.textContent = `Given q1 = ${q1} and q2 = ${q2}, compute q1q2 and q2q1.`;
    this.variantLabel.textContent =
      seed === 0 ? "The lesson's pair." : `Variant ${seed}: a new pair of unit quaternions.`;
    this.hintsShown = 0;
    this.hintList.replaceChildren();
    this.renderHints();
    this.summary.textContent = "";
    for (const f of this.fields) {
      this.clearVerdict(f);
      const text = this.text(f.attr);
      f.input.value = text === NO_ANSWER ? "" : text;
    }
    // Answers restored from a link are checked again, so the page shows what its sender saw.
    if (!fresh && this.fields.every((f) => f.input.value !== "")) this.check(false);
  }

  protected describe(): string {
    return `${this.given.textContent} ${this.summary.textContent}`.trim();
  }
}

defineWidget("exercise-product", ExerciseProduct);

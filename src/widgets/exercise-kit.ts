/**
 * What the checked exercises (<exercise-product>, <exercise-rotation>, <exercise-interp>)
 * share, so that a fix to how an answer is judged on screen, how hints unfold or how a score
 * is kept happens once: the question and its variant line, the answer field with its
 * message and echo, the Check / hint / "another" buttons, the hint list, the score line,
 * the best-score record and the seed read from the URL. Each widget keeps its own problems,
 * checker and solution text.
 *
 * Every part gets two classes: `ex-<part>`, styled once in exercise.css, and the widget's own
 * `<prefix>-<part>` (ep-, er-, ei-), which its tests and its own stylesheet read.
 */
import { recordExercise, read as readProgress } from "../core/progress";
import type { StateName } from "../core/schema";
import type { KeyHelp } from "./base";
import { WidgetElement } from "./base";
import type { CodeRotation } from "./kit/code";
import type { HintOptions, HintStep } from "./exercise-hints";
import { HintList, partClass } from "./exercise-hints";
import { button, el } from "./kit/dom";
import type { ExerciseProgress, HintProgress } from "./kit/summaries/exercise";
import { EXERCISE_KEYS, UNCHECKED } from "./kit/summaries/exercise";

/** The widgets that are checked exercises. */
export type ExerciseName = "exercise-product" | "exercise-rotation" | "exercise-interp";

/** The verdicts every checker gives before its own mistakes: nothing typed, unreadable, right, right but too coarse. */
export type CommonVerdict =
  | { readonly kind: "empty" }
  | { readonly kind: "syntax"; readonly message: string; readonly start: number; readonly end: number }
  | { readonly kind: "correct" }
  /** Right to the decimals typed, but too few of them: "right to 2 decimals: give 3". */
  | {
      readonly kind: "coarse";
      readonly decimals: number;
      readonly typed: number;
      readonly cutOff: boolean;
    };

/** What the score line needs of a Check. */
export interface Score {
  /** Every answer could be read (else nothing is scored). */
  readonly readable: boolean;
  readonly score: number;
  readonly max: number;
}

/** Whether a value is a quaternion or vector with every component 0: no answer typed. */
export function isZero(v: unknown): boolean {
  if (typeof v !== "object" || v === null) return false;
  return Object.values(v).every((n) => n === 0);
}

/** The base of a checked exercise: Reset rebuilds the problem, and a Check keeps the best score. */
export abstract class ExerciseElement<N extends ExerciseName> extends WidgetElement<N> {
  /** True during Reset: update() must rebuild even when the seed did not change, to clear the answers. */
  protected resetting = false;
  /** The problem, in words. */
  protected readonly given: HTMLParagraphElement;
  /** Whose numbers these are: the lesson's, a link's or a variant's. */
  protected readonly variantLabel: HTMLParagraphElement;
  /** The score of the last Check, read out as it changes. */
  protected readonly scoreText: HTMLParagraphElement;
  /** The last Check, for the summary: unchecked again with each new problem. */
  protected progress: ExerciseProgress = UNCHECKED;
  /** The hint list (hintsFor), whose open steps the summary counts. */
  private hints: { progress(): HintProgress } | undefined;

  /** `partPrefix` is the widget's own class prefix (ep-, er-, ei-). */
  protected constructor(
    name: N,
    protected readonly partPrefix: string,
  ) {
    super(name);
    this.given = el("p", { className: partClass(partPrefix, "given") });
    this.variantLabel = el("p", { className: partClass(partPrefix, "variant") });
    this.scoreText = el("p", { className: partClass(partPrefix, "summary"), attrs: { role: "status" } });
  }

  /** Checks the answers; `record` (a press of Check) stores the score, a restore from a link does not. */
  protected abstract check(record: boolean): void;

  /**
   * A new problem is on screen (a variant, Reset, a link): nothing is checked yet, and the
   * widget's description says what this kind asks (`purpose`), not what every kind of the
   * widget could ask. Without `purpose` (a widget of one kind) the description stays.
   */
  protected newProblem(purpose?: string): void {
    this.progress = UNCHECKED;
    if (purpose === undefined) return;
    const description = this.querySelector(":scope > .widget-status > .widget-description");
    if (description && description.textContent !== purpose) description.textContent = purpose;
  }

  /** Records what a Check found, for the summary. */
  protected noteProgress(progress: ExerciseProgress): void {
    this.progress = progress;
    this.changed();
  }

  /** Enter checks; N (the base's) says the numbers, outside a field. */
  override keyHelp(): readonly KeyHelp[] {
    const choices = this.querySelector('input[type="radio"]') !== null;
    return [EXERCISE_KEYS.check, ...(choices ? [EXERCISE_KEYS.choices] : []), ...super.keyHelp()];
  }

  /** Copy as code: the worked solution's rotations, once the solution is shown. */
  override codeRotations(): readonly CodeRotation[] {
    const { shown, total } = this.hintProgress();
    return total > 0 && shown >= total ? this.solutionRotations() : [];
  }

  /** The rotations of the problem's worked solution; none where it has none (the plane, a cross product). */
  protected solutionRotations(): readonly CodeRotation[] {
    return [];
  }

  /** The hints open now, of how many. */
  protected hintProgress(): HintProgress {
    return this.hints?.progress() ?? { shown: 0, total: 0 };
  }

  override reset(): void {
    this.resetting = true;
    super.reset();
    this.resetting = false;
  }

  /**
   * Builds the exercise into the body: the question and its variant line, the form (the
   * `fields`, then Check, the hint button and the "another" button labelled `another`),
   * the score line when `summary`, and the hints.
   */
  protected layout(o: {
    readonly fields: readonly Node[];
    readonly hints: { readonly button: HTMLButtonElement; readonly list: HTMLOListElement };
    readonly another: string;
    readonly onAnother: () => void;
    readonly summary: boolean;
  }): void {
    const form = exerciseForm(this.partPrefix, () => {
      this.check(true);
    });
    form.append(...o.fields, exerciseActions(this.partPrefix, o.hints.button, o.another, o.onAnother));
    this.body.append(
      this.given,
      this.variantLabel,
      form,
      ...(o.summary ? [this.scoreText] : []),
      o.hints.list,
    );
  }

  /** The answer field of attribute `attr`; `onStopTyping` runs when the answer may go in the URL. */
  protected answerField(attr: string, onStopTyping: () => void): AnswerField {
    return answerField(this.partPrefix, `${this.widgetId}-${attr}`, onStopTyping);
  }

  /** Shows a verdict under `f`; returns the unreadable span, if any (see showVerdict). */
  protected verdict(
    f: AnswerField,
    text: string,
    right: boolean,
    v: Judged,
  ): { start: number; end: number } | undefined {
    return showVerdict(this.partPrefix, f, text, right, v);
  }

  protected clearVerdict(f: AnswerField): void {
    clearVerdict(this.partPrefix, f);
  }

  /**
   * An answer attribute's text for its field: `none` (the "nothing typed" value) is an empty
   * field. So is its all-zero value written in another convention ("0,0,0,0" for "0").
   */
  protected answerText(attr: StateName<N>, none: string): string {
    const text = this.text(attr);
    return text === none || isZero(this.state[attr]) ? "" : text;
  }

  /** "The lesson's numbers." or "Variant 3: new numbers.": the variant line of a seeded exercise. */
  protected variantWords(seed: number): string {
    return seed === 0 ? "The lesson's numbers." : `Variant ${seed}: new numbers.`;
  }

  /**
   * The score line after a Check of several answers; with `record`, the best score is kept
   * and `store` puts the answers in the URL. `unreadable` says what is missing, `allRight`
   * what a full score is.
   */
  protected scoreLine(
    result: Score,
    record: boolean,
    words: { unreadable: string; allRight: string },
    store: () => void,
  ): void {
    this.noteProgress(
      result.readable ? { kind: "scored", score: result.score, max: result.max } : { kind: "unreadable" },
    );
    if (!result.readable) {
      this.scoreText.textContent = words.unreadable;
    } else if (result.score === result.max) {
      this.scoreText.textContent = words.allRight;
    } else {
      this.scoreText.textContent = `${result.score} of ${result.max} right. The message under each answer says where to look.`;
    }
    if (result.readable && record) {
      this.recordBest(result.score, result.max);
      store();
    }
  }

  /** The variant's seed: 0 is the lesson's own problem; a fraction from a hand-typed URL counts as its whole part. */
  protected seedBelow(variant: number, max: number): number {
    const n = Math.floor(variant);
    return Number.isFinite(n) && n >= 0 && n <= max ? n : 0;
  }

  /** The `kind` attribute, or `fallback` for a kind this widget does not know (a hand-typed URL). */
  protected kindOf<K extends string>(k: string, kinds: readonly K[], fallback: K): K {
    return (kinds as readonly string[]).includes(k) ? (k as K) : fallback;
  }

  /** A hint list whose steps are read out through this widget's throttled announcements. */
  protected hintsFor<S extends HintStep>(o: Omit<HintOptions<S>, "announce" | "prefix">): HintList<S> {
    const list = new HintList({
      ...o,
      prefix: this.partPrefix,
      item: (step, li) => {
        o.item(
          step,
          li,
          "tex" in step && typeof step.tex === "string" ? this.prerenderedHint(step.tex) : undefined,
        );
      },
      announce: (text) => {
        this.announce(text);
        // One more step is open: the summary counts it (the step itself was just said).
        this.changed();
      },
    });
    this.hints = list;
    return list;
  }

  /**
   * The build's typesetting of a hint (src/widgets/prerender.ts), when the step is one the
   * build set: the starting problem's. Another variant's steps differ and get undefined.
   */
  private prerenderedHint(tex: string): DocumentFragment | undefined {
    const box = this.querySelector(":scope > .widget-prerendered-hints");
    const match = [...(box?.children ?? [])].find(
      (el) => el instanceof HTMLElement && el.dataset.tex === tex,
    );
    if (!match) return undefined;
    const fragment = document.createDocumentFragment();
    for (const node of match.childNodes) fragment.append(node.cloneNode(true));
    return fragment;
  }

  /** Where the score is kept: "02-quaternion-algebra/exercise-1" (the lesson, then the section). */
  protected get exerciseId(): string {
    const page = document.body.dataset.page ?? "";
    const section = this.closest("section.lesson-section")?.id ?? "";
    return `${page === "" ? "embed" : page}/${section === "" ? this.widgetId : section}`;
  }

  /** Keeps the best score: a later, worse try at new numbers does not undo a success. */
  protected recordBest(score: number, max: number): void {
    const id = this.exerciseId;
    const before = readProgress().exercises[id];
    if (before && before.score / before.max > score / max) return;
    recordExercise(id, score, max);
  }
}

/** The form the fields and buttons sit in; the browser's own validation bubbles are off, the messages say it in words. */
export function exerciseForm(prefix: string, onCheck: () => void): HTMLFormElement {
  const form = el("form", { className: partClass(prefix, "form") });
  form.noValidate = true;
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    onCheck();
  });
  return form;
}

export interface AnswerField {
  readonly wrap: HTMLDivElement;
  readonly label: HTMLLabelElement;
  readonly input: HTMLInputElement;
  readonly message: HTMLParagraphElement;
  /** The typed text again with the unreadable part marked; hidden unless there is one. */
  readonly echo: HTMLParagraphElement;
}

/**
 * A labelled text field with its message and echo under it, both read out with the field.
 * `onStopTyping` runs on change (leaving the field or Enter), when the answer may go in the URL.
 * (Not the kit's field(): an answer is judged on Check, against the problem, not parsed on Enter.)
 */
export function answerField(prefix: string, id: string, onStopTyping: () => void): AnswerField {
  const label = el("label");
  label.htmlFor = id;
  const input = el("input", {
    id,
    className: partClass(prefix, "input"),
    attrs: { "aria-describedby": `${id}-message ${id}-echo` },
  });
  input.autocomplete = "off";
  input.spellcheck = false;
  const message = el("p", { id: `${id}-message`, className: partClass(prefix, "message") });
  const echo = el("p", { id: `${id}-echo`, className: partClass(prefix, "echo"), hidden: true });
  const wrap = el("div", { className: partClass(prefix, "field") }, label, input, message, echo);
  const f: AnswerField = { wrap, label, input, message, echo };
  input.addEventListener("input", () => {
    // The verdict was on what was typed before: it no longer applies.
    clearVerdict(prefix, f);
  });
  input.addEventListener("change", onStopTyping);
  return f;
}

/** A message's class: right and wrong are said in words too, the class only adds the colour and the mark. */
export function messageClass(prefix: string, state: "right" | "wrong" | "none"): string {
  const base = partClass(prefix, "message");
  return state === "none" ? base : `${base} is-${state}`;
}

export function clearVerdict(prefix: string, f: AnswerField): void {
  f.input.removeAttribute("aria-invalid");
  f.message.textContent = "";
  f.message.className = messageClass(prefix, "none");
  f.echo.hidden = true;
  f.echo.replaceChildren();
}

/** What every checker says of an answer it could not judge: nothing typed, or unreadable from `start` to `end`. */
export type Judged =
  { readonly kind: "syntax"; readonly start: number; readonly end: number } | { readonly kind: string };

/** Shows a verdict under the field; returns the unreadable span, clamped to the typed text, if any. */
export function showVerdict(
  prefix: string,
  f: AnswerField,
  text: string,
  right: boolean,
  v: Judged,
): { start: number; end: number } | undefined {
  f.message.textContent = text;
  f.message.className = messageClass(prefix, right ? "right" : "wrong");
  f.echo.replaceChildren();
  f.echo.hidden = true;
  if (v.kind === "syntax" || v.kind === "empty") f.input.setAttribute("aria-invalid", "true");
  else f.input.removeAttribute("aria-invalid");
  if (v.kind !== "syntax" || !("start" in v)) return undefined;
  // The typed text again, with the part that could not be read marked: text nodes only.
  const typed = f.input.value;
  const start = Math.min(v.start, typed.length);
  const end = Math.max(start, Math.min(v.end, typed.length));
  f.echo.append(
    el("span", { className: "visually-hidden", text: "Here: " }),
    typed.slice(0, start),
    el("mark", { text: end > start ? typed.slice(start, end) : " " }),
    typed.slice(end),
  );
  f.echo.hidden = false;
  return { start, end };
}

/** Check (the form's submit), the hint button and "another" (`anotherText`: each widget words it its own way). */
export function exerciseActions(
  prefix: string,
  hintButton: HTMLButtonElement,
  anotherText: string,
  onAnother: () => void,
): HTMLDivElement {
  const check = el("button", { className: partClass(prefix, "check"), text: "Check" });
  check.type = "submit";
  hintButton.type = "button";
  hintButton.className = partClass(prefix, "hint");
  const another = button(anotherText, partClass(prefix, "another"), onAnother);
  return el("div", { className: partClass(prefix, "actions") }, check, hintButton, another);
}

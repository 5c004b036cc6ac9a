/**
 * What the checked exercises (<exercise-product>, <exercise-rotation>, <exercise-interp>)
 * share, so that a fix to how an answer is judged on screen, how hints unfold or how a score
 * is kept happens once: the answer field with its message and echo, the Check / hint /
 * "another" buttons, the hint list, the best-score record and the seed read from the URL.
 * Each widget keeps its own problems, checker and solution text.
 *
 * Every part gets two classes: `ex-<part>`, styled once in exercise.css, and the widget's own
 * `<prefix>-<part>` (ep-, er-, ei-), which its tests and its own stylesheet read.
 */
import { renderProse } from "../core/katex-lazy";
import { recordExercise, read as readProgress } from "../core/progress";
import { WidgetElement } from "./base";

export function partClass(prefix: string, part: string): string {
  return `ex-${part} ${prefix}-${part}`;
}

/** The base of a checked exercise: Reset rebuilds the problem, and a Check keeps the best score. */
/** The widgets that are checked exercises. */
export type ExerciseName = "exercise-product" | "exercise-rotation" | "exercise-interp";

export abstract class ExerciseElement<N extends ExerciseName> extends WidgetElement<N> {
  /** True during Reset: update() must rebuild even when the seed did not change, to clear the answers. */
  protected resetting = false;

  override reset(): void {
    this.resetting = true;
    super.reset();
    this.resetting = false;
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
  protected hintsFor<S extends HintStep>(o: Omit<HintOptions<S>, "announce">): HintList<S> {
    return new HintList({
      ...o,
      item: (step, li) => {
        o.item(
          step,
          li,
          "tex" in step && typeof step.tex === "string" ? this.prerenderedHint(step.tex) : undefined,
        );
      },
      announce: (text) => {
        this.announce(text);
      },
    });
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
  const form = document.createElement("form");
  form.className = partClass(prefix, "form");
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
 */
export function answerField(prefix: string, id: string, onStopTyping: () => void): AnswerField {
  const wrap = document.createElement("div");
  wrap.className = partClass(prefix, "field");
  const label = document.createElement("label");
  label.htmlFor = id;
  const input = document.createElement("input");
  input.id = id;
  input.className = partClass(prefix, "input");
  input.autocomplete = "off";
  input.spellcheck = false;
  input.setAttribute("aria-describedby", `${id}-message ${id}-echo`);
  const message = document.createElement("p");
  message.id = `${id}-message`;
  message.className = partClass(prefix, "message");
  const echo = document.createElement("p");
  echo.id = `${id}-echo`;
  echo.className = partClass(prefix, "echo");
  echo.hidden = true;
  const f: AnswerField = { wrap, label, input, message, echo };
  input.addEventListener("input", () => {
    // The verdict was on what was typed before: it no longer applies.
    clearVerdict(prefix, f);
  });
  input.addEventListener("change", onStopTyping);
  wrap.append(label, input, message, echo);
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
  const mark = document.createElement("mark");
  mark.textContent = end > start ? typed.slice(start, end) : " ";
  const here = document.createElement("span");
  here.className = "visually-hidden";
  here.textContent = "Here: ";
  f.echo.append(here, typed.slice(0, start), mark, typed.slice(end));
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
  const actions = document.createElement("div");
  actions.className = partClass(prefix, "actions");
  const check = document.createElement("button");
  check.type = "submit";
  check.className = partClass(prefix, "check");
  check.textContent = "Check";
  hintButton.type = "button";
  hintButton.className = partClass(prefix, "hint");
  const another = document.createElement("button");
  another.type = "button";
  another.className = partClass(prefix, "another");
  another.textContent = anotherText;
  another.addEventListener("click", onAnother);
  actions.append(check, hintButton, another);
  return actions;
}

export interface HintStep {
  readonly title: string;
  readonly text: string;
}

export interface HintOptions<S extends HintStep> {
  readonly prefix: string;
  /** The button's words before the last step: "Show the worked solution", or just "Show the solution". */
  readonly solutionLabel: string;
  /** Read afresh each time: the problem changes with the seed. */
  readonly steps: () => readonly S[];
  /** Draws one step into its list item, from the build's typesetting when there is one. */
  readonly item: (step: S, li: HTMLLIElement, prerendered?: DocumentFragment) => void;
  /** The widget's throttled announcement, so a screen reader hears the step that appeared. */
  readonly announce: (text: string) => void;
}

/** Hints one at a time behind one button, the last being the solution. */
export class HintList<S extends HintStep> {
  readonly button = document.createElement("button");
  readonly list = document.createElement("ol");
  private shown = 0;

  constructor(private readonly o: HintOptions<S>) {
    this.list.className = partClass(o.prefix, "hints");
    this.list.setAttribute("aria-label", "Hints");
    this.button.addEventListener("click", () => {
      this.reveal();
    });
  }

  private reveal(): void {
    const all = this.o.steps();
    if (this.shown >= all.length) return;
    this.shown++;
    this.render();
    const last = this.list.lastElementChild;
    if (last instanceof HTMLElement) last.scrollIntoView({ block: "nearest" });
    const step = all[this.shown - 1];
    if (step) this.o.announce(`${step.title}: ${step.text}`);
  }

  /** Back to no hints, for a new problem. */
  clear(): void {
    this.shown = 0;
    this.list.replaceChildren();
    this.render();
  }

  private render(): void {
    const all = this.o.steps();
    while (this.list.children.length > this.shown) this.list.lastElementChild?.remove();
    for (let n = this.list.children.length; n < this.shown; n++) {
      const step = all[n];
      if (!step) break;
      const li = document.createElement("li");
      li.className =
        n === all.length - 1
          ? `${partClass(this.o.prefix, "step")} ${partClass(this.o.prefix, "solution")}`
          : partClass(this.o.prefix, "step");
      this.o.item(step, li);
      this.list.append(li);
    }
    const total = all.length;
    const done = this.shown >= total;
    this.button.textContent = done
      ? "Solution shown"
      : this.shown === total - 1
        ? this.o.solutionLabel
        : `Show a hint (${this.shown + 1} of ${total})`;
    this.button.setAttribute("aria-disabled", String(done));
    this.list.hidden = this.shown === 0;
  }
}

/** A step whose words carry inline math: `tex` is the same as `text`, with $…$ for KaTeX. */
export interface TexStep extends HintStep {
  readonly tex: string;
}

/**
 * A typeset step: its title in bold, then its words with the math set by KaTeX, as the
 * build set it (`prerendered`) or else loaded when the first hint is shown.
 */
export function texStep(step: TexStep, li: HTMLLIElement, prerendered?: DocumentFragment): void {
  const title = document.createElement("strong");
  title.textContent = `${step.title}. `;
  const body = document.createElement("span");
  body.className = "ex-tex";
  li.append(title, body);
  void renderProse(body, step.tex, step.text, prerendered);
}

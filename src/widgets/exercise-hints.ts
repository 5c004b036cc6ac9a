/**
 * The hints of a checked exercise (exercise-kit.ts): one step at a time behind one button,
 * the last being the solution, each read out as it appears, typeset by KaTeX (or by the
 * build, for the lesson's own problem).
 */
import { renderProse } from "../core/katex-lazy";
import { el } from "./kit/dom";

/** `ex-<part>` (exercise.css) and the widget's own `<prefix>-<part>` (its tests and stylesheet). */
export function partClass(prefix: string, part: string): string {
  return `ex-${part} ${prefix}-${part}`;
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
  readonly button = el("button");
  readonly list = el("ol", { attrs: { "aria-label": "Hints" } });
  private shown = 0;

  constructor(private readonly o: HintOptions<S>) {
    this.list.className = partClass(o.prefix, "hints");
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

  /** How many steps are open, of how many (the last is the solution): the summary says it. */
  progress(): { shown: number; total: number } {
    return { shown: this.shown, total: this.o.steps().length };
  }

  /** Back to no hints, for a new problem. */
  clear(): void {
    this.shown = 0;
    this.list.replaceChildren();
    this.render();
  }

  /** The same steps open, written again: the problem's numbers changed (a switch of convention). */
  redraw(): void {
    this.list.replaceChildren();
    this.render();
  }

  private render(): void {
    const all = this.o.steps();
    while (this.list.children.length > this.shown) this.list.lastElementChild?.remove();
    for (let n = this.list.children.length; n < this.shown; n++) {
      const step = all[n];
      if (!step) break;
      const stepClass = partClass(this.o.prefix, "step");
      const li = el("li", {
        className: n === all.length - 1 ? `${stepClass} ${partClass(this.o.prefix, "solution")}` : stepClass,
      });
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
  const body = el("span", { className: "ex-tex" });
  li.append(el("strong", { text: `${step.title}. ` }), body);
  void renderProse(body, step.tex, step.text, prerendered);
}

/**
 * The controls and readouts of <rotate-vector>, built with the kit: the typed q and p (with
 * the preset beside p), the stepper through the two products, the typeset formula, the
 * step's note, the comparison with q p q* and the values in words. No state here: index.ts
 * wires these to the widget's state.
 */
import type { Field } from "../kit/controls";
import { field } from "../kit/controls";
import { button, el } from "../kit/dom";
import type { LineName, RotateVectorState, Step } from "./readout";
import { STEPS, readoutLines } from "./readout";

export type Typed = "q" | "p";

const LABELS: Readonly<Record<Typed, string>> = { q: "Quaternion q (w, x, y, z)", p: "Vector p (x, y, z)" };

/**
 * A typed q or p: `parse` reads the text or throws with the reason in words; a refused text
 * keeps the value, and the sentence says which one is kept (`current`, as it is shown).
 */
export function typedField<T>(
  widgetId: string,
  name: Typed,
  parse: (text: string) => T,
  current: () => string,
  commit: (value: T, text: string) => void,
): Field {
  const what = name === "q" ? "Not a usable quaternion" : "Not a vector";
  return field({
    id: `${widgetId}-${name}`,
    label: LABELS[name],
    className: `rv-field rv-field-${name}`,
    errorClass: "rv-error",
    parse,
    commit,
    refused: (reason) => `${what}: ${reason}. ${name} is still ${current()}.`,
    fallbackReason: "give its components",
  });
}

/** The preset beside p: a p with w ≠ 0 in q p for the lesson's q. */
export function presetButton(onClick: () => void): HTMLButtonElement {
  return button("p = (1, 0, 1)", "rv-preset", onClick);
}

/** The three steps of p′ = q p q⁻¹, one pressed at a time. */
export function stepButtons(onStep: (step: Step) => void): {
  readonly group: HTMLDivElement;
  readonly buttons: ReadonlyMap<Step, HTMLButtonElement>;
} {
  const group = el("div", {
    className: "rv-steps",
    attrs: { role: "group", "aria-label": "Steps of p′ = q p q⁻¹" },
  });
  const buttons = new Map<Step, HTMLButtonElement>();
  for (const { step, label } of STEPS) {
    const b = el("button", { text: label, attrs: { type: "button", "data-step": String(step) } });
    b.addEventListener("click", () => {
      onStep(step);
    });
    buttons.set(step, b);
    group.append(b);
  }
  return { group, buttons };
}

export interface Readouts {
  readonly tex: HTMLDivElement;
  readonly note: HTMLParagraphElement;
  readonly compare: HTMLParagraphElement;
  readonly lines: ReadonlyMap<LineName, HTMLLIElement>;
  /** The column beside the picture: the stepper above the readouts. */
  readonly column: HTMLDivElement;
}

export function readouts(s: RotateVectorState, steps: HTMLElement): Readouts {
  const tex = el("div", { className: "rv-tex" });
  const note = el("p", { className: "rv-note" });
  const compare = el("p", { className: "rv-compare" });
  // The same values in words; the typeset formula beside it is for the eye.
  const list = el("ul", {
    className: "kit-values rv-text visually-hidden",
    attrs: { "aria-label": "Values" },
  });
  const lines = new Map<LineName, HTMLLIElement>();
  for (const line of readoutLines(s)) {
    const li = el("li");
    li.dataset.value = line.name;
    lines.set(line.name, li);
    list.append(li);
  }
  const column = el("div", { className: "rv-readouts" }, steps, tex, note, compare, list);
  return { tex, note, compare, lines, column };
}

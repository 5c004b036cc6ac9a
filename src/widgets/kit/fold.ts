/**
 * A secondary panel (a float32 study, a benchmark, extra plots, a long readout) folded into a
 * disclosure on a phone, so that no widget is taller than about two of its screens; open on a
 * wider screen, where there is room beside and below. Decided once, at setup: a reader who
 * opens or closes one keeps it so, and a closed one still holds its content (a screen
 * reader's find, a test's read, the widget's own updates all reach it).
 */
import { el } from "./dom";
import type { Child } from "./dom";

/** A phone's width: the kit's one-column layouts begin here too (kit.css, 40rem). */
export const NARROW = "(max-width: 40rem)";

/** Whether secondary panels start folded here. */
export function startsFolded(): boolean {
  return typeof matchMedia === "function" && matchMedia(NARROW).matches;
}

/**
 * `content` in a <details> of class `kit-fold` and `className`, under `summary`. On a wider
 * screen (kit.css) the fold leaves no trace: no summary, no box of its own.
 */
export function fold(summary: string, className: string, ...content: Child[]): HTMLDetailsElement {
  return disclosure(summary, `kit-fold ${className}`, content);
}

/** A fold whose summary is the panel's own heading: on a wider screen it stays, as the heading. */
export function titledFold(summary: string, className: string, ...content: Child[]): HTMLDetailsElement {
  return disclosure(summary, `kit-fold kit-fold-titled ${className}`, content);
}

function disclosure(summary: string, className: string, content: Child[]): HTMLDetailsElement {
  const details = el(
    "details",
    { className },
    el("summary", { className: "kit-fold-summary", text: summary }),
    ...content,
  );
  details.open = !startsFolded();
  return details;
}

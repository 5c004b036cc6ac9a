/**
 * The controls every widget is built from. Each keeps the markup the widgets had by hand
 * (a row with a label, the control and its output or error; the class names the lessons'
 * CSS and the browser tests know) and the behaviour they had in common:
 *
 * - a range shows its value in an <output> and says it in words (aria-valuetext);
 * - a typed field parses on Enter or on leaving it, and a text it cannot read is refused
 *   with the reason in words beside it, the previous value kept (a typo loses nothing); in
 *   draft mode it also shows each keystroke that parses at once, as a draft;
 * - a radio group and a select hand over only their own values.
 */
import { followOrderWords } from "./convention";
import "./kit.css";
import { el } from "./dom";
import type { Child } from "./dom";
import { reasonOf } from "./strings";

/** The kit's own class (styled in kit.css) and the widget's (its CSS and the tests know it). */
function classes(kit: string, own: string | undefined): string {
  return own === undefined || own === "" ? kit : `${kit} ${own}`;
}

/* ------------------------------------------------------------------ range */

export interface RangeOptions {
  /** The input's id; the label points at it. */
  readonly id: string;
  readonly label: string;
  /** The row's class (the label, the slider and the output sit in it). */
  readonly className: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The value in words, for the output and for a screen reader. */
  readonly show: (value: number) => string;
  /** The student moved the slider. */
  readonly onInput: (value: number) => void;
  readonly outputClass?: string;
}

export interface Range {
  readonly row: HTMLDivElement;
  readonly input: HTMLInputElement;
  readonly output: HTMLOutputElement;
  /** Shows `value` (from the state): the slider's position, its output and its words. */
  set(value: number): void;
}

export function range(o: RangeOptions): Range {
  const label = el("label", { text: o.label });
  label.htmlFor = o.id;
  const input = el("input", { id: o.id });
  input.type = "range";
  input.min = String(o.min);
  input.max = String(o.max);
  input.step = String(o.step);
  input.addEventListener("input", () => {
    o.onInput(Number(input.value));
  });
  const output = el("output", { className: classes("kit-output", o.outputClass) });
  // The attribute, not htmlFor.add: the same in every browser, and in the unit tests' DOM too.
  output.setAttribute("for", o.id);
  const row = el("div", { className: classes("kit-row kit-range", o.className) }, label, input, output);
  return {
    row,
    input,
    output,
    set(value) {
      // Writing the same value back would move the thumb under a finger that is dragging it.
      if (Number(input.value) !== value) input.value = String(value);
      const words = o.show(value);
      input.setAttribute("aria-valuetext", words);
      output.textContent = words;
    },
  };
}

/* ------------------------------------------------------------ typed field */

/** A text the parser refused: what was typed, and the Error it threw (e.g. with the place of the fault). */
export interface Refusal {
  readonly text: string;
  readonly error: unknown;
}

export interface FieldOptions<T> {
  readonly id: string;
  readonly label: string;
  /** The row's class. */
  readonly className: string;
  /** The class of the error line under the field. */
  readonly errorClass: string;
  /** The input's own class, where the widget's CSS or tests know the input by one. */
  readonly inputClass?: string;
  /** Reads the text, or throws an Error whose message says what is wrong. */
  readonly parse: (text: string) => T;
  /** A value the parser read: the widget takes it (with the text it came from). */
  readonly commit: (value: T, text: string) => void;
  /**
   * What the error line shows when the text is refused, from the parser's reason: it should
   * say what is kept, e.g. "Not an axis: … The axis is still 0, 0, 1." Nodes (text and
   * elements, never the typed text as markup) where the place of the fault is marked too.
   */
  readonly refused: (reason: string, refusal: Refusal) => string | readonly Child[];
  /** The reason when the parser gave none. */
  readonly fallbackReason: string;
  /** Also read while typing (each keystroke), not only on Enter and on leaving the field. */
  readonly live?: boolean;
  /**
   * Draft mode: each keystroke whose text parses is handed here at once, for the widget to
   * show as a draft (`setValues(…, { draft: true })`: on screen, not yet in the URL). Enter
   * or leaving the field then commits, through `commit`, what is typed, or, if that is
   * refused, the last draft that parsed: what the widget shows is what is kept. The error
   * line is then not a live region: it changes with each keystroke, and saying each change
   * would talk over the typing (aria-describedby still gives it with the field).
   */
  readonly onDraft?: (value: T, text: string) => void;
  /** The text was refused (its reason is shown): for a widget that marks what it shows as stale. */
  readonly onRefused?: () => void;
  readonly inputMode?: string;
  readonly placeholder?: string;
}

export interface Field {
  readonly row: HTMLDivElement;
  readonly label: HTMLLabelElement;
  readonly input: HTMLInputElement;
  readonly error: HTMLParagraphElement;
  /** Shows the state's text, unless the student is typing in the field. */
  show(text: string): void;
  /** Reads what is typed now, as Enter would. True when it was taken. */
  commit(): boolean;
  /** The error line and aria-invalid, cleared. */
  clearError(): void;
  /** Shows `text` even in a focused field, the error and any draft not yet committed dropped: a reset. */
  reset(text: string): void;
}

export function field<T>(o: FieldOptions<T>): Field {
  const drafts = o.onDraft !== undefined;
  const label = el("label", { text: o.label });
  label.htmlFor = o.id;
  const input = el("input", { id: o.id });
  if (o.inputClass !== undefined) input.className = o.inputClass;
  input.type = "text";
  input.spellcheck = false;
  input.autocomplete = "off";
  if (o.inputMode !== undefined) input.inputMode = o.inputMode;
  if (o.placeholder !== undefined) input.placeholder = o.placeholder;
  followOrderWords(label);
  followOrderWords(input, "placeholder");
  const error = el("p", {
    className: classes("kit-error", o.errorClass),
    id: `${o.id}-error`,
    attrs: drafts ? {} : { "aria-live": "polite" },
  });
  input.setAttribute("aria-describedby", error.id);
  /** The last draft that parsed and is not yet committed. */
  let pending: { readonly value: T; readonly text: string } | undefined;
  const clearError = (): void => {
    error.textContent = "";
    input.removeAttribute("aria-invalid");
  };
  /** What is typed, parsed; or undefined, the reason shown. */
  const read = (): { readonly value: T; readonly text: string } | undefined => {
    const text = input.value;
    let value: T;
    try {
      value = o.parse(text);
    } catch (e) {
      const shown = o.refused(reasonOf(e, o.fallbackReason), { text, error: e });
      error.replaceChildren(...(typeof shown === "string" ? [shown] : shown));
      input.setAttribute("aria-invalid", "true");
      o.onRefused?.();
      return undefined;
    }
    clearError();
    return { value, text: text.trim() };
  };
  const commit = (): boolean => {
    const typed = read();
    const kept = typed ?? pending;
    pending = undefined;
    if (kept) o.commit(kept.value, kept.text);
    return typed !== undefined;
  };
  input.addEventListener("change", () => {
    commit();
  });
  input.addEventListener("keydown", (e) => {
    if (e.key === "Enter") commit();
  });
  if (o.onDraft !== undefined) {
    const onDraft = o.onDraft;
    input.addEventListener("input", () => {
      const typed = read();
      if (!typed) return;
      pending = typed;
      onDraft(typed.value, typed.text);
    });
  } else if (o.live === true) {
    input.addEventListener("input", () => {
      commit();
    });
  }
  const row = el("div", { className: classes("kit-row kit-field", o.className) }, label, input, error);
  return {
    row,
    label,
    input,
    error,
    show(text) {
      if (document.activeElement !== input) input.value = text;
    },
    commit,
    clearError,
    reset(text) {
      input.value = text;
      pending = undefined;
      clearError();
    },
  };
}

/* ------------------------------------------------------------ radio group */

export interface Choice<V extends string> {
  readonly value: V;
  readonly label: string;
}

/** What a radio group and a select share: their class, their choices, and who hears one chosen. */
interface ChoiceOptions<V extends string> {
  readonly className: string;
  readonly choices: readonly Choice<V>[];
  readonly onChange: (value: V) => void;
}

export interface RadioOptions<V extends string> extends ChoiceOptions<V> {
  /** The radios' name (unique on the page: prefix it with the widget's id) and id prefix. */
  readonly name: string;
  readonly legend: string;
}

export interface RadioGroup<V extends string> {
  readonly fieldset: HTMLFieldSetElement;
  readonly radios: ReadonlyMap<V, HTMLInputElement>;
  /** Checks the radio of `value` (from the state). */
  set(value: V): void;
}

export function radioGroup<V extends string>(o: RadioOptions<V>): RadioGroup<V> {
  const fieldset = el(
    "fieldset",
    { className: classes("kit-radios", o.className) },
    el("legend", { text: o.legend }),
  );
  const radios = new Map<V, HTMLInputElement>();
  for (const choice of o.choices) {
    const radio = el("input", { id: `${o.name}-${choice.value}` });
    radio.type = "radio";
    radio.name = o.name;
    radio.value = choice.value;
    radio.addEventListener("change", () => {
      if (radio.checked) o.onChange(choice.value);
    });
    const label = el("label", { text: choice.label });
    label.htmlFor = radio.id;
    fieldset.append(el("span", {}, radio, label));
    radios.set(choice.value, radio);
  }
  return {
    fieldset,
    radios,
    set(value) {
      for (const [v, radio] of radios) radio.checked = v === value;
    },
  };
}

/* ------------------------------------------------------------------ select */

export interface SelectOptions<V extends string> extends ChoiceOptions<V> {
  readonly id: string;
  readonly label: string;
}

export interface Select<V extends string> {
  readonly row: HTMLDivElement;
  readonly select: HTMLSelectElement;
  set(value: V): void;
}

export function select<V extends string>(o: SelectOptions<V>): Select<V> {
  const label = el("label", { text: o.label });
  label.htmlFor = o.id;
  const sel = el("select", { id: o.id });
  for (const choice of o.choices) {
    const option = el("option", { text: choice.label });
    option.value = choice.value;
    sel.append(option);
  }
  sel.addEventListener("change", () => {
    // Only a value of its own: the DOM can be edited, the widget's state cannot be forced.
    const chosen = o.choices.find((c) => c.value === sel.value);
    if (chosen) o.onChange(chosen.value);
  });
  return {
    row: el("div", { className: classes("kit-select", o.className) }, label, sel),
    select: sel,
    set(value) {
      if (sel.value !== value) sel.value = value;
    },
  };
}

/**
 * <quat-calculator p="…" q="…" op="mul">: two quaternions typed as text (parseQuat, w
 * first) and what the lesson does with them: p + q, pq, qp, p*, |p|, p⁻¹. A typing error is
 * said in words beside its field; the last good result stays on screen, marked as stale and
 * saying which value it is for. The URL takes a typed value once the student stops typing
 * (Enter, leaving the field, or a pause), so that a reload shows what they saw.
 *
 * Values typed exactly (integers, fractions, square roots; not decimals) give exact results (readout.ts);
 * a disclosure writes pq out step by step (expand.ts), typeset only while it is open.
 */
import "./quat-calculator.css";
import { eqToText } from "../../math/exact";
import { errorSpan } from "../../math/parse";
import { activeConvention, parseQuatExactIn, parseQuatIn } from "../kit/convention";
import { renderTex } from "../../core/katex-lazy";
import type { KeyHelp } from "../base";
import { WidgetElement, defineWidget } from "../base";
import { field } from "../kit/controls";
import type { Field } from "../kit/controls";
import { el } from "../kit/dom";
import { QUAT_CALCULATOR_KEYS, summarizeQuatCalculator } from "../kit/summaries/quat-calculator";
import { productSteps } from "./expand";
import { showQuatSum } from "../kit/format";
import { OPS, exactOperands, isOp, readout, results, staleText } from "./readout";
import type { ExactOperands, Op } from "./readout";

/** A valid value typed and then left alone this long goes in the URL. */
const TYPING_PAUSE = 1500;

class QuatCalculator extends WidgetElement<"quat-calculator"> {
  private fields = new Map<"p" | "q", Field>();
  private readonly select = document.createElement("select");
  private readonly tex = document.createElement("div");
  /** What KaTeX draws into; the box around it scrolls when the formula is wider than the widget. */
  private readonly texInner = document.createElement("div");
  private readonly stale = document.createElement("p");
  private readonly invalid = new Set<"p" | "q">();
  private typingTimer: ReturnType<typeof setTimeout> | undefined;
  private readonly list = document.createElement("dl");
  private readonly rows = new Map<string, { row: HTMLDivElement; value: HTMLElement }>();
  private resetting = false;
  private prerendered: HTMLElement | undefined;
  private readonly steps = document.createElement("details");
  /** The steps' formula; like the readout's box, it scrolls when wider than the widget. */
  private readonly stepsTex = document.createElement("div");
  private readonly stepsInner = document.createElement("div");
  /** The TeX the steps show now, so that an unchanged state is not typeset again. */
  private stepsShown = "";
  private exactCache: { p: string; q: string; value: ExactOperands | undefined } | undefined;

  constructor() {
    super("quat-calculator");
  }

  private get op(): Op {
    const v = this.state.op;
    return isOp(v) ? v : "mul";
  }

  /**
   * The field for p or q, in the kit's draft mode: each keystroke that parses shows its
   * results at once, as a draft; a typing pause, Enter or leaving the field puts it in the URL.
   */
  private typedField(name: "p" | "q"): HTMLDivElement {
    const f = field({
      id: `${this.widgetId}-${name}`,
      label: name,
      className: "qc-field",
      inputClass: "qc-input",
      errorClass: "qc-error",
      // The algebra has no axes: only the component order of the convention applies.
      parse: (text) => parseQuatIn(text, activeConvention(), false),
      onDraft: (value, text) => {
        this.invalid.delete(name);
        this.setValues({ [name]: value }, { [name]: text }, { draft: true });
        this.stopTypingTimer();
        this.typingTimer = setTimeout(() => {
          this.commit();
        }, TYPING_PAUSE);
      },
      // The value is on screen already, as a draft (its keystroke set it): the student has
      // stopped typing, so the drafts go in the URL.
      commit: () => {
        this.commit();
      },
      onRefused: () => {
        // The last good p and q (and their results) stay, marked as such.
        this.stopTypingTimer();
        this.invalid.add(name);
        this.showStale();
        // The results on screen are now for the last valid value: the summary says so.
        this.changed();
      },
      refused: (reason, { text, error }) => [`${name}: ${reason}`, ...markedExcerpt(text, errorSpan(error))],
      fallbackReason: "not a quaternion",
    });
    f.show(this.text(name));
    this.fields.set(name, f);
    return f.row;
  }

  private stopTypingTimer(): void {
    if (this.typingTimer !== undefined) clearTimeout(this.typingTimer);
    this.typingTimer = undefined;
  }

  private commit(): void {
    this.stopTypingTimer();
    this.commitUrl(["p", "q"]);
  }

  /** p and q in exact form when both have one, recomputed only when their text changes. */
  private get exact(): ExactOperands | undefined {
    const p = this.text("p");
    const q = this.text("q");
    if (this.exactCache?.p !== p || this.exactCache.q !== q) {
      this.exactCache = { p, q, value: exactOperands(p, q) };
    }
    return this.exactCache.value;
  }

  /** A value as the results show it: exact when it was typed so. */
  private shownValue(name: "p" | "q"): string {
    try {
      const e = parseQuatExactIn(this.text(name));
      if (e) return eqToText(e);
    } catch {
      // The state's text always parses; the double below is the fallback regardless.
    }
    return showQuatSum(this.state[name]).text;
  }

  private showStale(): void {
    const invalid = (["p", "q"] as const)
      .filter((n) => this.invalid.has(n))
      .map((n) => ({ name: n, shown: this.shownValue(n) }));
    this.stale.textContent = staleText(invalid);
    this.stale.hidden = invalid.length === 0;
    this.classList.toggle("is-stale", invalid.length > 0);
  }

  /** The formula box is a tab stop (with a name) only when it has something to scroll to. */
  private fitTex(): void {
    fitScroll(
      this.tex,
      `Formula, scrolls sideways: ${readout(this.state.p, this.state.q, this.op, this.exact).text}`,
    );
  }

  private fitSteps(): void {
    fitScroll(this.stepsTex, "The product pq step by step, scrolls sideways");
  }

  /** Typesets the steps of pq for the current state, while the disclosure is open. */
  private showSteps(): void {
    if (!this.steps.open) return;
    const tex = productSteps(this.state.p, this.state.q, this.exact);
    if (tex === this.stepsShown) return;
    this.stepsShown = tex;
    const pq = results(this.state.p, this.state.q, this.exact).find((r) => r.key === "pq");
    void renderTex(this.stepsInner, tex, true, `pq = ${pq?.value.text ?? ""}`).then(() => {
      this.fitSteps();
    });
  }

  protected setup(): void {
    this.prerendered = this.querySelector<HTMLElement>(":scope > .widget-prerendered") ?? undefined;
    const form = document.createElement("form");
    form.className = "qc-form";
    form.noValidate = true;
    form.addEventListener("submit", (e) => {
      e.preventDefault();
    });
    const opLabel = document.createElement("label");
    opLabel.className = "qc-op";
    opLabel.append("Show ");
    for (const o of OPS) {
      const option = document.createElement("option");
      option.value = o.value;
      option.textContent = o.label;
      this.select.append(option);
    }
    this.select.value = this.op;
    this.select.addEventListener("change", () => {
      if (isOp(this.select.value)) this.setValues({ op: this.select.value });
    });
    opLabel.append(this.select);
    form.append(this.typedField("p"), this.typedField("q"), opLabel);

    this.tex.className = "qc-tex";
    this.texInner.className = "qc-tex-formula";
    // The list below says the same in text; the rendered formula is for the eye.
    this.texInner.setAttribute("aria-hidden", "true");
    this.tex.append(this.texInner);
    if (typeof ResizeObserver === "function") {
      new ResizeObserver(() => {
        this.fitTex();
      }).observe(this.tex);
    }
    this.steps.className = "qc-steps";
    const summary = document.createElement("summary");
    summary.textContent = "Show the product pq step by step";
    this.stepsTex.className = "qc-steps-tex";
    this.stepsInner.className = "qc-steps-formula";
    this.stepsTex.append(this.stepsInner);
    this.steps.append(summary, this.stepsTex);
    this.steps.addEventListener("toggle", () => {
      this.showSteps();
    });
    if (typeof ResizeObserver === "function") {
      new ResizeObserver(() => {
        this.fitSteps();
      }).observe(this.stepsTex);
    }
    this.stale.className = "qc-stale";
    this.stale.hidden = true;
    this.list.className = "qc-results";
    for (const r of results(this.state.p, this.state.q)) {
      const row = document.createElement("div");
      row.className = "qc-result";
      const dt = document.createElement("dt");
      dt.textContent = r.label;
      const dd = document.createElement("dd");
      row.append(dt, dd);
      this.list.append(row);
      this.rows.set(r.key, { row, value: dd });
    }
    this.body.append(form, this.stale, this.tex, this.list, this.steps);
  }

  override reset(): void {
    this.resetting = true;
    super.reset();
    this.resetting = false;
  }

  /** The fields are only written as the student types: after a switch they take the new text. */
  protected override conventionChanged(): void {
    this.stopTypingTimer();
    this.invalid.clear();
    for (const [name, f] of this.fields) f.reset(this.text(name));
  }

  protected update(): void {
    if (this.resetting) {
      this.stopTypingTimer();
      this.invalid.clear();
      for (const [name, f] of this.fields) f.reset(this.text(name));
    }
    this.showStale();
    if (this.select.value !== this.op) this.select.value = this.op;
    const exact = this.exact;
    const all = results(this.state.p, this.state.q, exact);
    for (const r of all) {
      const slot = this.rows.get(r.key);
      if (!slot) continue;
      slot.value.textContent = r.value.text;
      slot.row.classList.toggle("is-featured", r.op === this.op);
    }
    this.showSteps();
    const { tex, text } = readout(this.state.p, this.state.q, this.op, exact);
    // The build typeset the starting state; KaTeX's script is fetched only once it changes.
    const pre = this.prerendered;
    this.prerendered = undefined;
    pre?.remove();
    if (pre?.dataset.tex === tex) {
      this.texInner.replaceChildren(...pre.childNodes);
      this.fitTex();
      return;
    }
    void renderTex(this.texInner, tex, true, text).then(() => {
      this.fitTex();
    });
  }

  protected describe(): string {
    const stale = this.stale.hidden ? "" : ` ${this.stale.textContent}`;
    return `${this.describeResults()}${stale}`;
  }

  protected override summary(): readonly string[] {
    const all = results(this.state.p, this.state.q, this.exact);
    const v = (key: string): string => all.find((r) => r.key === key)?.value.text ?? "";
    return summarizeQuatCalculator({
      op: this.op,
      p: this.state.p,
      q: this.state.q,
      shown: {
        sum: v("sum"),
        pq: v("pq"),
        qp: v("qp"),
        conj: v("conj"),
        norm: v("norm"),
        inverse: v("inverse"),
      },
      stale: (["p", "q"] as const)
        .filter((n) => this.invalid.has(n))
        .map((n) => ({ name: n, shown: this.shownValue(n) })),
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return QUAT_CALCULATOR_KEYS;
  }

  private describeResults(): string {
    return results(this.state.p, this.state.q, this.exact)
      .filter((r) => r.op === this.op)
      .map((r) => `${r.label} = ${r.value.text}`)
      .join("; ");
  }
}

/** Longest stretch of the typed text shown on each side of the fault: the message says the rest. */
const EXCERPT_CONTEXT = 24;

/**
 * The typed text around the fault, the faulty part in a <mark>, so that the error is shown at
 * its place as well as said by its position. Text nodes only: the input never becomes markup.
 */
function markedExcerpt(text: string, span: { start: number; end: number } | undefined): Node[] {
  if (!span || text.trim() === "") return [];
  const from = Math.max(0, span.start - EXCERPT_CONTEXT);
  const to = Math.min(text.length, span.end + EXCERPT_CONTEXT);
  // An empty span is the end of the input, where something is missing: a gap marks it.
  const mark = el("mark", { text: span.end > span.start ? text.slice(span.start, span.end) : "\u2002" });
  return [
    el(
      "span",
      { className: "qc-error-at" },
      from > 0 ? "…" : "",
      text.slice(from, span.start),
      mark,
      text.slice(span.end, to),
      to < text.length ? "…" : "",
    ),
  ];
}

/** A box that scrolls sideways is a tab stop (with a name) only when it has something to scroll to. */
function fitScroll(box: HTMLElement, label: string): void {
  if (box.scrollWidth > box.clientWidth + 1) {
    box.tabIndex = 0;
    box.setAttribute("role", "group");
    box.setAttribute("aria-label", label);
  } else {
    box.removeAttribute("tabindex");
    box.removeAttribute("role");
    box.removeAttribute("aria-label");
  }
}

defineWidget("quat-calculator", QuatCalculator);

/**
 * <quat-calculator p="…" q="…" op="mul">: two quaternions typed as text (parseQuat, w
 * first) and what the lesson does with them: p + q, pq, qp, p*, |p|, p⁻¹. A typing error is
 * said in words beside its field and the last good result stays on screen.
 */
import "./quat-calculator.css";
import { parseQuat } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { add, conj, inverse, mul, norm } from "../../math/quat";
import { renderTex } from "../../shell/katex-lazy";
import { WidgetElement, defineWidget } from "../base";

/** Below this a component is shown as 0: rounding noise of the products, not a value. */
const SHOW_AS_ZERO = 5e-13;
/** How close a component must be to √2/2 or √3/2 to be written that way (double rounding is ~1e-16). */
const EXACT_MATCH = 1e-12;

interface Shown {
  readonly text: string;
  readonly tex: string;
}

const NAMED: readonly { value: number; text: string; tex: string }[] = [
  { value: Math.SQRT2, text: "√2", tex: "\\sqrt{2}" },
  { value: Math.SQRT1_2, text: "√2/2", tex: "\\tfrac{\\sqrt{2}}{2}" },
  { value: Math.sqrt(3) / 2, text: "√3/2", tex: "\\tfrac{\\sqrt{3}}{2}" },
];

function magnitude(v: number): Shown {
  const named = NAMED.find((n) => Math.abs(v - n.value) < EXACT_MATCH);
  if (named) return { text: named.text, tex: named.tex };
  const s = String(Number(v.toFixed(4)));
  return { text: s, tex: s };
}

/** A real number as text and TeX: "−0.5", "√2/2". */
export function showNumber(v: number): Shown {
  if (Math.abs(v) < SHOW_AS_ZERO) return { text: "0", tex: "0" };
  const m = magnitude(Math.abs(v));
  return v < 0 ? { text: `−${m.text}`, tex: `-${m.tex}` } : m;
}

/** A quaternion as w + xi + yj + zk, zero terms left out: "√2/2 + √2/2k". */
export function showQuat(q: Quat): Shown {
  const terms: { sign: 1 | -1; m: Shown; unit: string }[] = [];
  for (const [c, unit] of [
    [q.w, ""],
    [q.x, "i"],
    [q.y, "j"],
    [q.z, "k"],
  ] as const) {
    if (Math.abs(c) < SHOW_AS_ZERO) continue;
    const m = magnitude(Math.abs(c));
    // "1i" reads as a typo: a unit coefficient is left out.
    const bare = unit !== "" && m.text === "1";
    terms.push({ sign: c < 0 ? -1 : 1, m: bare ? { text: "", tex: "" } : m, unit });
  }
  if (terms.length === 0) return { text: "0", tex: "0" };
  let text = "";
  let tex = "";
  terms.forEach(({ sign, m, unit }, n) => {
    const op = n === 0 ? (sign < 0 ? "−" : "") : sign < 0 ? " − " : " + ";
    const texOp = n === 0 ? (sign < 0 ? "-" : "") : sign < 0 ? " - " : " + ";
    // "√2/2k" could be read as √2 over 2k, and "√2i" as √(2i): such a coefficient goes in brackets.
    const coefficient = unit !== "" && /[/√]/u.test(m.text) ? `(${m.text})` : m.text;
    text += `${op}${coefficient}${unit}`;
    tex += `${texOp}${m.tex}${unit === "" ? "" : ` ${unit}`}`;
  });
  return { text, tex };
}

type Op = "add" | "mul" | "conj" | "norm" | "inverse";
const OPS: readonly { value: Op; label: string }[] = [
  { value: "add", label: "p + q" },
  { value: "mul", label: "pq and qp" },
  { value: "conj", label: "p* (conjugate)" },
  { value: "norm", label: "|p| (norm)" },
  { value: "inverse", label: "p⁻¹ (inverse)" },
];

interface Result {
  readonly key: string;
  readonly op: Op;
  readonly label: string;
  readonly tex: string;
  readonly value: Shown;
}

function results(p: Quat, q: Quat): Result[] {
  let inv: Shown;
  try {
    inv = showQuat(inverse(p));
  } catch {
    inv = { text: "none: 0 has no inverse", tex: "\\text{none: } 0 \\text{ has no inverse}" };
  }
  return [
    { key: "sum", op: "add", label: "p + q", tex: "p + q", value: showQuat(add(p, q)) },
    { key: "pq", op: "mul", label: "pq", tex: "pq", value: showQuat(mul(p, q)) },
    { key: "qp", op: "mul", label: "qp", tex: "qp", value: showQuat(mul(q, p)) },
    { key: "conj", op: "conj", label: "p*", tex: "p^{*}", value: showQuat(conj(p)) },
    { key: "norm", op: "norm", label: "|p|", tex: "\\lvert p \\rvert", value: showNumber(norm(p)) },
    { key: "inverse", op: "inverse", label: "p⁻¹", tex: "p^{-1}", value: inv },
  ];
}

function isOp(v: string): v is Op {
  return OPS.some((o) => o.value === v);
}

interface Field {
  readonly input: HTMLInputElement;
  readonly error: HTMLParagraphElement;
}

class QuatCalculator extends WidgetElement {
  private fields = new Map<"p" | "q", Field>();
  private readonly select = document.createElement("select");
  private readonly tex = document.createElement("div");
  private readonly list = document.createElement("dl");
  private readonly rows = new Map<string, { row: HTMLDivElement; value: HTMLElement }>();
  private resetting = false;

  constructor() {
    super("quat-calculator");
  }

  private get op(): Op {
    const v = this.getString("op");
    return isOp(v) ? v : "mul";
  }

  private field(name: "p" | "q"): HTMLDivElement {
    const base = `${this.widgetId}-${name}`;
    const wrap = document.createElement("div");
    wrap.className = "qc-field";
    const label = document.createElement("label");
    label.htmlFor = base;
    label.textContent = name;
    const input = document.createElement("input");
    input.id = base;
    input.className = "qc-input";
    input.autocomplete = "off";
    input.spellcheck = false;
    input.value = this.text(name);
    input.setAttribute("aria-describedby", `${base}-error`);
    const error = document.createElement("p");
    error.id = `${base}-error`;
    error.className = "qc-error";
    input.addEventListener("input", () => {
      this.onInput(name);
    });
    wrap.append(label, input, error);
    this.fields.set(name, { input, error });
    return wrap;
  }

  private onInput(name: "p" | "q"): void {
    const f = this.fields.get(name);
    if (!f) return;
    try {
      const value = parseQuat(f.input.value);
      f.input.removeAttribute("aria-invalid");
      f.error.textContent = "";
      this.setValues({ [name]: value }, { [name]: f.input.value });
    } catch (e) {
      // The last good p and q (and their results) stay; only the message changes.
      f.input.setAttribute("aria-invalid", "true");
      f.error.textContent = `${name}: ${e instanceof Error ? e.message : "not a quaternion"}`;
    }
  }

  protected setup(): void {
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
    form.append(this.field("p"), this.field("q"), opLabel);

    this.tex.className = "qc-tex";
    // The list below says the same in text; the rendered formula is for the eye.
    this.tex.setAttribute("aria-hidden", "true");
    this.list.className = "qc-results";
    for (const r of results(this.getQuat("p"), this.getQuat("q"))) {
      const row = document.createElement("div");
      row.className = "qc-result";
      const dt = document.createElement("dt");
      dt.textContent = r.label;
      const dd = document.createElement("dd");
      row.append(dt, dd);
      this.list.append(row);
      this.rows.set(r.key, { row, value: dd });
    }
    this.body.append(form, this.tex, this.list);
  }

  override reset(): void {
    this.resetting = true;
    super.reset();
    this.resetting = false;
  }

  protected update(): void {
    if (this.resetting) {
      for (const [name, f] of this.fields) {
        f.input.value = this.text(name);
        f.input.removeAttribute("aria-invalid");
        f.error.textContent = "";
      }
    }
    if (this.select.value !== this.op) this.select.value = this.op;
    const all = results(this.getQuat("p"), this.getQuat("q"));
    for (const r of all) {
      const slot = this.rows.get(r.key);
      if (!slot) continue;
      slot.value.textContent = r.value.text;
      slot.row.classList.toggle("is-featured", r.op === this.op);
    }
    const featured = all.filter((r) => r.op === this.op);
    const tex = featured.map((r) => `${r.tex} = ${r.value.tex}`).join(",\\quad ");
    const text = featured.map((r) => `${r.label} = ${r.value.text}`).join(", ");
    void renderTex(this.tex, tex, true, text);
  }

  protected describe(): string {
    return results(this.getQuat("p"), this.getQuat("q"))
      .filter((r) => r.op === this.op)
      .map((r) => `${r.label} = ${r.value.text}`)
      .join("; ");
  }
}

defineWidget("quat-calculator", QuatCalculator);

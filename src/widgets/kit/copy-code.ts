/**
 * The "Copy as code" control of the widget bar (base.ts adds it when a widget has rotations):
 * a button that opens a small panel, where the reader picks the tool, sees the snippet
 * (kit/code.ts) for the state now, and copies it. An LMS frame often refuses the clipboard
 * (no clipboard-write permission in the iframe): then the snippet is selected and the panel
 * says to press Ctrl+C, which works wherever a selection does.
 */
import type { CodeRotation, CodeTarget } from "./code";
import { CODE_TARGETS, codeFor } from "./code";
import type { Select } from "./controls";
import { select } from "./controls";
import { button, el } from "./dom";
import { CODE } from "./strings";

export interface CopyCodeOptions {
  /** The widget's id: the panel's ids are prefixed with it. */
  readonly id: string;
  /** Read at each draw and at the moment of copying: the widget's state now. */
  readonly rotations: () => readonly CodeRotation[];
  /** The widget's live status: said once, politely. */
  readonly announce: (message: string) => void;
}

/** The last tool chosen on this page: a student who wants Unity wants it in every widget. */
let lastTarget: CodeTarget = "three";

export class CopyCode {
  readonly toggle: HTMLButtonElement;
  readonly panel: HTMLDivElement;
  private readonly snippet: HTMLTextAreaElement;
  private readonly status: HTMLParagraphElement;
  private readonly choice: Select<CodeTarget>;
  private target: CodeTarget = lastTarget;

  constructor(private readonly o: CopyCodeOptions) {
    const panelId = `${o.id}-code`;
    this.toggle = button(CODE.button, "widget-code-toggle", () => {
      this.open(this.panel.hidden);
    });
    this.toggle.title = CODE.title;
    this.toggle.setAttribute("aria-expanded", "false");
    this.toggle.setAttribute("aria-controls", panelId);
    this.choice = select<CodeTarget>({
      id: `${o.id}-code-target`,
      label: CODE.legend,
      className: "kit-code-target",
      choices: CODE_TARGETS.map((value) => ({ value, label: CODE.targets[value] })),
      onChange: (value) => {
        this.target = value;
        lastTarget = value;
        this.status.textContent = "";
        this.draw();
      },
    });
    this.snippet = el("textarea", {
      id: `${o.id}-code-snippet`,
      className: "kit-code-snippet",
      attrs: { readonly: "", spellcheck: "false", wrap: "off", autocomplete: "off" },
    });
    this.status = el("p", { className: "kit-code-status" });
    const copy = button(CODE.copy, "kit-code-copy", () => {
      void this.copy();
    });
    this.panel = el(
      "div",
      {
        id: panelId,
        className: "kit-code",
        attrs: { role: "group", "aria-label": CODE.button },
        hidden: true,
      },
      this.choice.row,
      this.snippet,
      el("div", { className: "kit-code-actions" }, copy, this.status),
    );
    // Escape closes it, as a disclosure's panel, and gives the focus back to its button.
    this.panel.addEventListener("keydown", (e) => {
      if (e.key !== "Escape") return;
      e.stopPropagation();
      this.open(false);
      this.toggle.focus();
    });
  }

  /** The widget has (or has no longer) a rotation to export: the control shows or hides. */
  sync(available: boolean): void {
    this.toggle.hidden = !available;
    if (!available) this.open(false);
    else if (!this.panel.hidden) this.draw();
  }

  private open(on: boolean): void {
    this.panel.hidden = !on;
    this.toggle.setAttribute("aria-expanded", String(on));
    if (!on) return;
    // Another widget may have chosen another tool since.
    this.target = lastTarget;
    this.status.textContent = "";
    this.draw();
  }

  private draw(): string {
    this.choice.set(this.target);
    const text = codeFor(this.target, this.o.rotations());
    if (this.snippet.value !== text) this.snippet.value = text;
    this.snippet.rows = Math.min(14, text.split("\n").length);
    this.snippet.setAttribute("aria-label", CODE.snippet(CODE.targets[this.target]));
    return text;
  }

  private async copy(): Promise<void> {
    const text = this.draw();
    const name = CODE.targets[this.target];
    try {
      // Undefined outside a secure context (an http:// LMS), whatever the DOM's types say.
      const clipboard = navigator.clipboard as Clipboard | undefined;
      if (!clipboard) throw new Error("no clipboard");
      await clipboard.writeText(text);
      this.say(CODE.copied(name));
    } catch {
      this.snippet.focus();
      this.snippet.select();
      this.say(CODE.pressCtrlC);
    }
  }

  private say(message: string): void {
    this.status.textContent = message;
    this.o.announce(message);
  }
}

/**
 * WidgetElement: what every widget shares. It reads its starting state from its
 * attributes, then from the URL (keys `${id}.name`), both through the schema; it writes its
 * state back to the URL as it changes; it has a Reset button, a live status for screen
 * readers and a hint when it keeps the arrow keys. A subclass builds its view in `setup()`
 * and redraws from `this.state` in `update()`. The class is generic over the widget's name,
 * so `this.state.axis` has the type the schema gives `axis`, and a misspelt name (in
 * `state`, `text`, `setValues` or `commitUrl`) does not compile.
 */
import { notify } from "../core/notice";
import {
  currentEntries,
  formatValue,
  quoteForNotice,
  readWidgetParams,
  replaceSearch,
  withWidgetParams,
  withoutPrefix,
} from "../core/url-state";
import type { AttrSpec, AttrValue, StateName, WidgetName, WidgetSpec, WidgetState } from "../core/schema";
import { WIDGETS, parseAttr } from "../core/schema";
import { LiveStatus } from "./kit/live";
import type { Convention } from "../math/convention";
import { COURSE, sameConvention } from "../math/convention";
import type { Space } from "./kit/convention";
import {
  activeConvention,
  attrFromText,
  attrTextIn,
  conventionNoteText,
  onConventionChange,
  spaceOf,
  urlConvention,
} from "./kit/convention";
import { UrlWriter } from "./url-writer";
import { describeBy, describedBy, isGlobalAttribute, keyboardFocus, typingInto } from "./element-facts";
import { KEY_HELP, RESET, resetSaid, unknownAttributeText } from "./kit/strings";
import type { CodeRotation } from "./kit/code";
import { CopyCode } from "./kit/copy-code";

/** One line of the keyboard help: the keys, and what they do here. */
export interface KeyHelp {
  readonly keys: string;
  readonly does: string;
}

interface Entry {
  readonly value: AttrValue;
  /** The text the value came from (or will be written as): kept so "√2/2" stays "√2/2". */
  readonly text: string;
}

/**
 * Where a widget is in its presentation steps: `at` steps taken of `of`. The deck shows it
 * as "at / of"; `step(1)` is taken exactly while at < of and `step(-1)` while at > 0.
 */
export interface StepPosition {
  readonly at: number;
  readonly of: number;
}

/** Dispatched (bubbling) by a widget whenever `stepPosition()` changes, so the deck need not poll. */
export const WIDGET_STEP_EVENT = "widget-step";

function messageOf(e: unknown): string {
  return e instanceof Error ? e.message : "not a valid value";
}

export abstract class WidgetElement<N extends WidgetName = WidgetName> extends HTMLElement {
  readonly widgetName: N;
  readonly spec: WidgetSpec;
  private initial = new Map<string, Entry>();
  private entries = new Map<string, Entry>();
  /** The values of `entries`, as one object typed by the schema: replaced, never changed, on each set. */
  private values: WidgetState<N> = {} as WidgetState<N>;
  /** The text of each value as the URL should have it: the state, minus what is still being typed. */
  private committed = new Map<string, string>();
  private started = false;
  private readonly url = new UrlWriter(() => {
    this.writeUrl();
  });
  /** The step position the page was last told of (undefined: none). */
  private toldStep: StepPosition | undefined;
  /** Where a subclass puts its view. */
  protected readonly body: HTMLDivElement;
  protected readonly bar: HTMLDivElement;
  private readonly live = new LiveStatus(() => this.clauses());
  private readonly hint: HTMLParagraphElement;
  /** True while an input event of a text field is being handled (see changed()). */
  private typing = false;
  /** Which convention the numbers are written in, when it is not the course's. */
  private readonly conventionNote = document.createElement("p");
  /** The summary in words: the widget's accessible description, kept current. */
  private readonly summaryText: HTMLParagraphElement;
  /** "Copy as code", made the first time codeRotations() has one. */
  private copyCode: CopyCode | undefined;

  protected constructor(name: N) {
    super();
    this.widgetName = name;
    this.spec = WIDGETS[name];
    this.body = document.createElement("div");
    this.body.className = "widget-body";
    this.bar = document.createElement("div");
    this.bar.className = "widget-controls";
    this.hint = document.createElement("p");
    this.summaryText = document.createElement("p");
  }

  /** The id that prefixes this widget's URL keys: its id attribute, or its name. */
  get widgetId(): string {
    return this.id === "" ? this.widgetName : this.id;
  }

  private get urlPrefix(): string {
    return `${this.widgetId}.`;
  }

  connectedCallback(): void {
    // Moving the element in the DOM calls this again; the state must not be read twice.
    if (this.started) return;
    this.started = true;
    this.followUpdates();
    this.readAttributes();
    this.readUrl();
    this.followConvention();
    this.buildChrome();
    this.setup();
    this.update();
    this.showConvention();
    this.live.heard();
  }

  disconnectedCallback(): void {
    this.flushUrl();
  }

  /** Writes a URL update still waiting on its throttle now. */
  flushUrl(): void {
    this.url.flush();
  }

  /** Builds the view into `this.body` (and controls into `this.bar`), once. */
  protected abstract setup(): void;
  /** Redraws the view from the current state. */
  protected abstract update(): void;
  /** The state's numbers in one sentence: said on request (the N key), and the summary's fallback. */
  protected abstract describe(): string;

  /**
   * The state as a person would say it, in short sentences ("The nose points up and to the
   * left."): the widget's accessible description, updated with the state. When it changes,
   * the sentences that changed (and only those) are said once the change settles. A widget
   * builds it with a pure function of its state (kit/summaries/); the default is describe().
   */
  protected summary(): readonly string[] {
    return [this.describe()];
  }

  /** Sentences the kit adds after the widget's own summary (SceneWidget: the viewpoint). */
  protected contextSummary(): readonly string[] {
    return [];
  }

  /**
   * The widget's keys for the keyboard help (`?`), beyond Tab and the page's own. The default
   * is its arrow-key hint; a widget with more keys lists them.
   */
  keyHelp(): readonly KeyHelp[] {
    const lines: KeyHelp[] = [];
    if (this.hint.textContent !== "") lines.push({ keys: KEY_HELP.arrows, does: this.hint.textContent });
    lines.push({ keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers });
    return lines;
  }

  /** The summary as it is now, the kit's sentences included. */
  private clauses(): readonly string[] {
    return [...this.summary(), ...this.contextSummary()].filter((c) => c !== "");
  }

  /**
   * One presentation step (→ forward, ← back). Returns true when the widget used it, false
   * to let the presentation move to the next section. Widgets without steps keep this.
   */
  // eslint-disable-next-line @typescript-eslint/no-unused-vars -- the signature is the contract subclasses override
  step(direction: 1 | -1): boolean {
    return false;
  }

  /** Where the widget is in its presentation steps: `at` steps taken of `of` (0 ≤ at ≤ of), or undefined when it has none now. */
  stepPosition(): StepPosition | undefined {
    return undefined;
  }

  /**
   * Has every update() tell the page when the step position moved. Widgets redraw from more
   * places than setValues (a step of their own that is not state, the start of a motion),
   * and each of those must move the deck's counter: following update() catches them all
   * here, instead of in each widget.
   */
  private followUpdates(): void {
    const draw = this.update.bind(this);
    this.update = (): void => {
      draw();
      this.tellStepPosition();
      this.refreshSummary();
      this.syncCopyCode();
    };
  }

  /**
   * The rotations this widget holds now, for "Copy as code" (kit/code.ts), in the course's
   * convention; read again at each redraw and at the moment of copying. The default, none,
   * shows no control; an exercise has one only while its solution is shown.
   */
  codeRotations(): readonly CodeRotation[] {
    return [];
  }

  /** Shows "Copy as code" beside Reset while there is a rotation to copy, and keeps it current. */
  private syncCopyCode(): void {
    const available = this.codeRotations().length > 0;
    if (available && !this.copyCode) {
      this.copyCode = new CopyCode({
        id: this.widgetId,
        rotations: () => this.codeRotations(),
        announce: (m) => {
          this.announce(m);
        },
      });
      const reset = this.bar.querySelector(":scope > .widget-reset");
      this.bar.insertBefore(this.copyCode.toggle, reset);
      this.bar.append(this.copyCode.panel);
    }
    this.copyCode?.sync(available);
  }

  private tellStepPosition(): void {
    const now = this.stepPosition();
    const was = this.toldStep;
    if (now?.at === was?.at && now?.of === was?.of) return;
    this.toldStep = now && { at: now.at, of: now.of };
    this.dispatchEvent(new CustomEvent(WIDGET_STEP_EVENT, { bubbles: true }));
  }

  private attrSpec(name: string): AttrSpec | undefined {
    const attrs = this.spec.attributes;
    return Object.hasOwn(attrs, name) ? attrs[name] : undefined;
  }

  private readAttributes(): void {
    // A misspelt attribute in a lesson or an embed is said, not dropped without a word.
    for (const name of this.getAttributeNames()) {
      if (isGlobalAttribute(name) || this.attrSpec(name)) continue;
      notify(unknownAttributeText(this.spec.title, name, Object.keys(this.spec.attributes)));
    }
    for (const [name, spec] of Object.entries(this.spec.attributes)) {
      const fallback: Entry = { value: parseAttr(spec, spec.default), text: spec.default };
      const text = this.getAttribute(name);
      let entry = fallback;
      if (text !== null) {
        try {
          // A present boolean attribute with no value (`snap`) means true.
          const written = spec.type === "boolean" && text === "" ? "true" : text;
          entry = { value: parseAttr(spec, written), text: written };
        } catch (e) {
          notify(
            `${this.spec.title}: ignored the attribute ${name}="${quoteForNotice(text)}" (${messageOf(e)}); using ${spec.default}.`,
          );
        }
      }
      this.initial.set(name, entry);
    }
    this.setEntries(new Map(this.initial));
  }

  private setEntries(entries: Map<string, Entry>): void {
    this.entries = entries;
    this.values = Object.fromEntries([...entries].map(([name, e]) => [name, e.value])) as WidgetState<N>;
  }

  private readUrl(): void {
    const { values, problems } = readWidgetParams(currentEntries(), this.urlPrefix, this.spec);
    for (const { key, message } of problems) {
      notify(`Ignored ?${quoteForNotice(key)}: ${message}`, { ignored: `?${quoteForNotice(key)}` });
    }
    const entries = new Map(this.entries);
    // The schema read each value as the course writes it; a link written in another
    // convention (its ?convention=) is read again in that one.
    const written = urlConvention();
    for (const [name, entry] of values) {
      let value = entry.value;
      if (!sameConvention(written, COURSE)) {
        try {
          value = attrFromText(entry.text, entry.value, this.space(name, entries), written);
        } catch (e) {
          const key = quoteForNotice(this.urlPrefix + name);
          notify(`Ignored ?${key}: ${messageOf(e)}`, { ignored: `?${key}` });
          continue;
        }
      }
      entries.set(name, { value, text: entry.text });
    }
    this.setEntries(entries);
    this.committed = new Map([...this.entries].map(([name, entry]) => [name, entry.text]));
  }

  /**
   * How much of the convention an attribute follows (kit/convention.ts). A widget whose value
   * means different things in different states overrides this; `entries` are the values so far.
   */
  protected attrSpace(values: Readonly<Record<string, AttrValue>>, name: string, spec: AttrSpec): Space {
    return spaceOf(spec);
  }

  private space(name: string, entries: ReadonlyMap<string, Entry> = this.entries): Space {
    const spec = this.attrSpec(name);
    if (!spec) return "none";
    return this.attrSpace(Object.fromEntries([...entries].map(([n, e]) => [n, e.value])), name, spec);
  }

  /** Every value that follows the convention, written again in `c`: the fields and the link show it. */
  private retext(c: Convention): void {
    const entries = new Map<string, Entry>();
    for (const [name, entry] of this.entries) {
      const text = attrTextIn(entry.value, this.space(name), c);
      entries.set(name, text === undefined ? entry : { value: entry.value, text });
      if (text !== undefined && this.committed.has(name)) this.committed.set(name, text);
    }
    this.setEntries(entries);
  }

  /**
   * The values are kept in the course's convention and written in the active one. At the start
   * (a lesson's attributes are the course's; a link may be in another) and at every switch of
   * the toolbar's convention, the texts are written again, the view redrawn and the URL rewritten.
   */
  private followConvention(): void {
    const start = activeConvention();
    if (!sameConvention(start, COURSE) || !sameConvention(urlConvention(), COURSE)) {
      this.retext(start);
      if (!sameConvention(start, urlConvention())) this.scheduleUrlWrite();
    }
    onConventionChange((c) => {
      this.retext(c);
      this.showConvention();
      this.conventionChanged();
      this.update();
      // The toolbar says the switch once; each widget's description follows it without a word.
      this.refreshSummary();
      this.scheduleUrlWrite();
    });
  }

  /**
   * How much of the convention this widget's numbers follow: all of it when it holds a rotation
   * or a vector of the 3D views, the component order alone for the algebra, none for the plane.
   */
  protected conventionSpace(): Space {
    const spaces = Object.keys(this.spec.attributes).map((name) => this.space(name));
    // A widget whose state is angles (gimbal-lock's) still shows a rotation: it has code to copy.
    if (spaces.includes("full") || spaces.includes("axial") || this.codeRotations().length > 0) return "full";
    return spaces.includes("algebra") ? "algebra" : "none";
  }

  private showConvention(): void {
    const c = activeConvention();
    const space = this.conventionSpace();
    this.conventionNote.hidden = space === "none" || sameConvention(c, COURSE);
    this.conventionNote.textContent = conventionNoteText(c, space);
  }

  /**
   * Called after a switch of convention, before the redraw: a widget whose fields are only
   * written as the student types puts `this.text(...)` back in them here.
   */
  protected conventionChanged(): void {}

  private buildChrome(): void {
    const fallback = this.querySelector(":scope > .widget-fallback");
    const description = (fallback ? describedBy(fallback) : "") || this.spec.description;
    fallback?.remove();
    this.classList.add("widget", "widget-ready");

    const status = document.createElement("div");
    status.className = "widget-status visually-hidden";
    const desc = document.createElement("p");
    desc.className = "widget-description";
    desc.textContent = description;
    this.summaryText.className = "widget-summary";
    this.summaryText.id = `${this.widgetId}-summary`;
    status.append(desc, this.summaryText, this.live.element);
    // The widget is one named group, described by its summary: a screen reader entering it
    // hears what the picture shows now, not only what the widget is for.
    if (!this.hasAttribute("role")) this.setAttribute("role", "group");
    if (!this.hasAttribute("aria-label")) this.setAttribute("aria-label", this.spec.title);
    this.setAttribute("aria-describedby", this.summaryText.id);
    this.listenForSettle();

    this.hint.className = "widget-hint";
    this.hint.hidden = true;

    const reset = document.createElement("button");
    reset.type = "button";
    reset.className = "widget-reset";
    reset.textContent = RESET;
    reset.addEventListener("click", () => {
      this.reset();
    });
    this.conventionNote.className = "widget-convention";
    this.conventionNote.hidden = true;
    this.bar.append(this.hint, this.conventionNote, reset);
    this.append(this.body, this.bar, status);
  }

  /** Back to the state the lesson wrote in the attributes; this widget's URL keys are cleared. */
  reset(): void {
    this.setEntries(new Map(this.initial));
    this.committed = new Map([...this.initial].map(([name, entry]) => [name, entry.text]));
    if (!sameConvention(activeConvention(), COURSE)) this.retext(activeConvention());
    this.url.cancel();
    replaceSearch(withoutPrefix(location.search, this.urlPrefix));
    this.update();
    this.announce(resetSaid(this.clauses().join(" ")));
  }

  /* ---------------------------------------------------------- state access */

  /** The current values, typed by the schema: `this.state.axis` is a Vec3 for a vec3 attribute. */
  protected get state(): WidgetState<N> {
    return this.values;
  }

  /** The text the value of `name` came from (or will be written as): "√2/2" stays "√2/2". */
  protected text(name: StateName<N>): string {
    return this.entries.get(name)?.text ?? "";
  }

  /**
   * Sets state (already parsed values; `texts` optionally says how to write them), redraws,
   * announces, and schedules the URL write. With `draft`, the values are shown but kept out
   * of the URL until `commitUrl`: a half-typed "1" on its way to "1,2,3,4" is not a state
   * anyone should reload into.
   */
  protected setValues(
    values: Partial<WidgetState<N>>,
    texts: Partial<Readonly<Record<StateName<N>, string>>> = {},
    { draft = false }: { readonly draft?: boolean } = {},
  ): void {
    const entries = new Map(this.entries);
    const written: Readonly<Record<string, string | undefined>> = texts;
    for (const [name, value] of Object.entries(values) as [string, AttrValue][]) {
      const spec = this.attrSpec(name);
      // The types rule out a name the schema lacks; a value forced past them is a bug to hear of.
      if (!spec) throw new TypeError(`${this.widgetName} has no attribute "${name}"`);
      const text = written[name] ?? this.formatIn(name, spec, value);
      entries.set(name, { value, text });
      if (!draft) this.committed.set(name, text);
    }
    this.setEntries(entries);
    this.update();
    // A draft is said when it is committed (Enter, leaving the field): a screen reader
    // must not talk over the student's typing with each keystroke's result.
    if (draft) this.refreshSummary();
    else this.changed();
    if (!draft) this.scheduleUrlWrite();
  }

  /** Puts the named values, as they are now, in the URL: the student has stopped typing. */
  protected commitUrl(names: readonly StateName<N>[]): void {
    let changed = false;
    for (const name of names) {
      const text = this.entries.get(name)?.text;
      if (text === undefined || this.committed.get(name) === text) continue;
      this.committed.set(name, text);
      changed = true;
    }
    if (!changed) return;
    this.scheduleUrlWrite();
    this.changed();
  }

  private scheduleUrlWrite(): void {
    this.url.schedule();
  }

  private writeUrl(): void {
    // Only what differs from the lesson's own state goes in the URL: links stay short.
    const updates = new Map<string, string | null>();
    for (const [name, entry] of this.entries) {
      const start = this.initial.get(name);
      const text = this.committed.get(name) ?? entry.text;
      // In another convention the lesson's own text reads differently: its value is compared.
      const unchanged = start !== undefined && (start.text === text || this.sameAsStart(name, start, text));
      updates.set(name, unchanged ? null : text);
    }
    replaceSearch(withWidgetParams(location.search, this.urlPrefix, updates));
  }

  /** A value as text in the active convention (formatValue's text in the course's). */
  private formatIn(name: string, spec: AttrSpec, value: AttrValue): string {
    const c = activeConvention();
    if (sameConvention(c, COURSE)) return formatValue(spec, value);
    return attrTextIn(value, this.space(name), c) ?? formatValue(spec, value);
  }

  private sameAsStart(name: string, start: Entry, text: string): boolean {
    const space = this.space(name);
    if (space === "none" || typeof start.value !== "object") return false;
    return attrTextIn(start.value, space, activeConvention()) === text;
  }

  /* ------------------------------------------------------------ speaking */

  /** Says `message` at once (throttled): an answer to what the reader did, a refused value. */
  protected announce(message: string): void {
    this.live.announce(message);
  }

  /**
   * Has `el` (a 3D stage, a picture) described by the summary too: its name says what it is,
   * and the description, kept current, what it shows now.
   */
  protected describedBySummary(el: HTMLElement): void {
    describeBy(el, this.summaryText.id);
  }

  /** Puts the summary, as it is now, in the accessible description. */
  private refreshSummary(): void {
    const text = this.clauses().join(" ");
    if (this.summaryText.textContent !== text) this.summaryText.textContent = text;
  }

  /**
   * The state changed (setValues calls this; so does anything else that changes what the
   * summary says, such as a turn of the view): the sentences that changed are said once the
   * change settles (kit/live.ts).
   */
  protected changed(): void {
    this.refreshSummary();
    this.syncCopyCode();
    // A keystroke in a text field (a draft, a half-typed value refused) is not said: a screen
    // reader must not talk over the typing. Enter or leaving the field commits, and is said.
    if (!this.typing) this.live.changed();
  }

  /** A released pointer or key ends an interaction: what it changed is said shortly after. N says the numbers. */
  private listenForSettle(): void {
    const release = (): void => {
      this.live.released();
    };
    this.addEventListener("pointerup", release);
    this.addEventListener(
      "input",
      (e) => {
        if (!typingInto(e.target)) return;
        // Until the task ends: the field's own input listeners run after this one.
        this.typing = true;
        setTimeout(() => {
          this.typing = false;
        }, 0);
      },
      { capture: true },
    );
    this.addEventListener("keyup", (e) => {
      // A key let go in a text field is typing, not the end of an interaction.
      if (!typingInto(e.target)) release();
    });
    this.addEventListener("change", release);
    this.addEventListener("keydown", (e) => {
      if (e.key.toLowerCase() !== "n" || e.altKey || e.ctrlKey || e.metaKey || e.repeat) return;
      if (typingInto(e.target)) return;
      e.preventDefault();
      this.live.speak(this.describe());
    });
  }

  /**
   * Marks `el` as keeping the arrow keys (presentation mode then leaves them to it), and
   * shows `hint` while focus is inside it, when that focus came from a keyboard: a tap on a
   * phone without one focuses too, and "Arrow keys move…" means nothing there. Screen
   * readers get the hint through aria-describedby either way.
   */
  protected keepsArrowKeys(el: HTMLElement, hint: string): void {
    el.dataset.keepsArrows = "";
    this.hint.textContent = hint;
    this.hint.id = `${this.widgetId}-hint`;
    describeBy(el, this.hint.id);
    el.addEventListener("focusin", (e) => {
      const target = e.target instanceof Element ? e.target : el;
      this.hint.hidden = !keyboardFocus(target);
    });
    el.addEventListener("focusout", (e) => {
      if (!(e.relatedTarget instanceof Node && el.contains(e.relatedTarget))) this.hint.hidden = true;
    });
  }
}

/** Registers a widget class under its name, once (hot reload and double imports are harmless). */
export function defineWidget(name: WidgetName, ctor: CustomElementConstructor): void {
  if (!customElements.get(name)) customElements.define(name, ctor);
}

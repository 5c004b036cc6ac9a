/**
 * WidgetElement: what every widget shares. It reads its starting state from its
 * attributes, then from the URL (keys `${id}.name`), both through the schema; it writes its
 * state back to the URL as it changes; it has a Reset button, a live status for screen
 * readers and a hint when it keeps the arrow keys. A subclass builds its view in `setup()`
 * and redraws from `this.get…()` in `update()`.
 */
import { notify } from "../shell/notice";
import {
  currentEntries,
  formatValue,
  quoteForNotice,
  readWidgetParams,
  replaceSearch,
  withWidgetParams,
  withoutPrefix,
} from "../shell/url-state";
import type { Quat } from "../math/quat";
import type { Vec3 } from "../math/vec3";
import type { AttrSpec, AttrValue, WidgetName, WidgetSpec } from "./schema";
import { WIDGETS, parseAttr } from "./schema";

/** At most one URL write per this many ms: replaceState on every pointer move is slow in Safari. */
const URL_WRITE_INTERVAL = 250;
/** At most one announcement per this many ms, the last one always said: a drag is one message, not fifty. */
const ANNOUNCE_INTERVAL = 500;

interface Entry {
  readonly value: AttrValue;
  /** The text the value came from (or will be written as): kept so "√2/2" stays "√2/2". */
  readonly text: string;
}

function messageOf(e: unknown): string {
  return e instanceof Error ? e.message : "not a valid value";
}

export abstract class WidgetElement extends HTMLElement {
  readonly widgetName: WidgetName;
  readonly spec: WidgetSpec;
  private initial = new Map<string, Entry>();
  private state = new Map<string, Entry>();
  private started = false;
  private urlTimer: ReturnType<typeof setTimeout> | undefined;
  private lastUrlWrite = 0;
  private announceTimer: ReturnType<typeof setTimeout> | undefined;
  private lastAnnounce = 0;
  private pendingAnnouncement = "";
  /** Where a subclass puts its view. */
  protected readonly body: HTMLDivElement;
  protected readonly bar: HTMLDivElement;
  private readonly live: HTMLParagraphElement;
  private readonly hint: HTMLParagraphElement;

  protected constructor(name: WidgetName) {
    super();
    this.widgetName = name;
    this.spec = WIDGETS[name];
    this.body = document.createElement("div");
    this.body.className = "widget-body";
    this.bar = document.createElement("div");
    this.bar.className = "widget-controls";
    this.live = document.createElement("p");
    this.hint = document.createElement("p");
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
    this.readAttributes();
    this.readUrl();
    this.buildChrome();
    this.setup();
    this.update();
  }

  disconnectedCallback(): void {
    if (this.urlTimer !== undefined) {
      clearTimeout(this.urlTimer);
      this.urlTimer = undefined;
      this.writeUrl();
    }
  }

  /** Builds the view into `this.body` (and controls into `this.bar`), once. */
  protected abstract setup(): void;
  /** Redraws the view from the current state. */
  protected abstract update(): void;
  /** The state in one sentence, for the live status. */
  protected abstract describe(): string;

  /**
   * One presentation step (→ forward, ← back). Returns true when the widget used it, false
   * to let the presentation move to the next section. Widgets without steps keep this.
   */
  // eslint-disable-next-line @typescript-eslint/no-unused-vars -- the signature is the contract subclasses override
  step(direction: 1 | -1): boolean {
    return false;
  }

  private attrSpec(name: string): AttrSpec | undefined {
    const attrs = this.spec.attributes;
    return Object.hasOwn(attrs, name) ? attrs[name] : undefined;
  }

  private readAttributes(): void {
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
    this.state = new Map(this.initial);
  }

  private readUrl(): void {
    const { values, problems } = readWidgetParams(currentEntries(), this.urlPrefix, this.spec);
    for (const { key, message } of problems) notify(`Ignored ?${quoteForNotice(key)}: ${message}`);
    for (const [name, entry] of values) this.state.set(name, entry);
  }

  private buildChrome(): void {
    const fallback = this.querySelector(":scope > .widget-fallback");
    const description = fallback?.textContent.trim() ?? this.spec.description;
    fallback?.remove();
    this.classList.add("widget", "widget-ready");

    const status = document.createElement("div");
    status.className = "widget-status visually-hidden";
    const desc = document.createElement("p");
    desc.className = "widget-description";
    desc.textContent = description;
    this.live.className = "widget-live";
    this.live.setAttribute("aria-live", "polite");
    this.live.setAttribute("aria-atomic", "true");
    status.append(desc, this.live);

    this.hint.className = "widget-hint";
    this.hint.hidden = true;

    const reset = document.createElement("button");
    reset.type = "button";
    reset.className = "widget-reset";
    reset.textContent = "Reset";
    reset.addEventListener("click", () => {
      this.reset();
    });
    this.bar.append(this.hint, reset);
    this.append(this.body, this.bar, status);
  }

  /** Back to the state the lesson wrote in the attributes; this widget's URL keys are cleared. */
  reset(): void {
    this.state = new Map(this.initial);
    if (this.urlTimer !== undefined) clearTimeout(this.urlTimer);
    this.urlTimer = undefined;
    replaceSearch(withoutPrefix(location.search, this.urlPrefix));
    this.update();
    this.announce(`Reset. ${this.describe()}`);
  }

  /* ---------------------------------------------------------- state access */

  protected value(name: string): AttrValue | undefined {
    return this.state.get(name)?.value;
  }

  protected text(name: string): string {
    return this.state.get(name)?.text ?? "";
  }

  protected getQuat(name: string): Quat {
    const v = this.value(name);
    return typeof v === "object" && "w" in v ? v : { w: 1, x: 0, y: 0, z: 0 };
  }

  protected getVec3(name: string): Vec3 {
    const v = this.value(name);
    return typeof v === "object" && !("w" in v) ? v : { x: 0, y: 0, z: 0 };
  }

  protected getNumber(name: string): number {
    const v = this.value(name);
    return typeof v === "number" ? v : 0;
  }

  protected getBoolean(name: string): boolean {
    return this.value(name) === true;
  }

  protected getString(name: string): string {
    const v = this.value(name);
    return typeof v === "string" ? v : "";
  }

  /**
   * Sets state (already parsed values; `texts` optionally says how to write them), redraws,
   * announces, and schedules the URL write.
   */
  protected setValues(
    values: Readonly<Record<string, AttrValue>>,
    texts: Readonly<Record<string, string>> = {},
  ): void {
    for (const [name, value] of Object.entries(values)) {
      const spec = this.attrSpec(name);
      if (!spec) continue;
      const text = Object.hasOwn(texts, name) ? (texts[name] ?? "") : formatValue(spec, value);
      this.state.set(name, { value, text });
    }
    this.update();
    this.announce(this.describe());
    this.scheduleUrlWrite();
  }

  private scheduleUrlWrite(): void {
    if (this.urlTimer !== undefined) return;
    const wait = Math.max(0, this.lastUrlWrite + URL_WRITE_INTERVAL - Date.now());
    this.urlTimer = setTimeout(() => {
      this.urlTimer = undefined;
      this.writeUrl();
    }, wait);
  }

  private writeUrl(): void {
    this.lastUrlWrite = Date.now();
    // Only what differs from the lesson's own state goes in the URL: links stay short.
    const updates = new Map<string, string | null>();
    for (const [name, entry] of this.state) {
      const start = this.initial.get(name);
      updates.set(name, start?.text === entry.text ? null : entry.text);
    }
    replaceSearch(withWidgetParams(location.search, this.urlPrefix, updates));
  }

  /* ------------------------------------------------------------ speaking */

  /** Says `message` through the live status, at most once per ANNOUNCE_INTERVAL, the latest last. */
  protected announce(message: string): void {
    this.pendingAnnouncement = message;
    if (this.announceTimer !== undefined) return;
    const wait = Math.max(0, this.lastAnnounce + ANNOUNCE_INTERVAL - Date.now());
    const say = (): void => {
      this.announceTimer = undefined;
      this.lastAnnounce = Date.now();
      this.live.textContent = this.pendingAnnouncement;
    };
    if (wait === 0) say();
    else this.announceTimer = setTimeout(say, wait);
  }

  /**
   * Marks `el` as keeping the arrow keys (presentation mode then leaves them to it), and
   * shows `hint` while focus is inside it.
   */
  protected keepsArrowKeys(el: HTMLElement, hint: string): void {
    el.dataset.keepsArrows = "";
    this.hint.textContent = hint;
    this.hint.id = `${this.widgetId}-hint`;
    el.setAttribute("aria-describedby", this.hint.id);
    el.addEventListener("focusin", () => {
      this.hint.hidden = false;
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

/**
 * The page's visible notices (`#notices`, role="status"): ignored URL parameters, a copied
 * link, a widget that could not load. Text only, set with textContent: a notice often
 * quotes a URL, and a URL is whatever anyone typed. Each one can be dismissed, by mouse or
 * keyboard (the region is last in the page, so Shift+Tab from the top reaches it at once).
 */

/** Ignored-parameter notices shown one by one; the rest are summed up in one notice. */
export const MAX_IGNORED_SHOWN = 3;
/** Other notices: older ones go first once there are more than this. */
const MAX_OTHER = 4;
/** The summary names this many of the remaining parameters, then stops. */
const MAX_NAMED_IN_SUMMARY = 12;
/** A transient notice ("Link copied") goes by itself after this long. */
const TRANSIENT_MS = 8000;

const IGNORED = /^Ignored (\S.*?): /u;

/** What the summary says of the ignored parameters not shown on their own. */
export function summaryText(names: readonly string[]): string {
  const n = names.length;
  // Without the "?": Chrome breaks a line after a question mark, and a list of keys reads as well without.
  const listed = names
    .slice(0, MAX_NAMED_IN_SUMMARY)
    .map((name) => name.replace(/^\?/u, ""))
    .join(", ");
  const end = n > MAX_NAMED_IN_SUMMARY ? ", …" : ".";
  return `And ${n} more ignored parameter${n === 1 ? "" : "s"}: ${listed}${end}`;
}

/** The name an ignored-parameter notice gives ("?plane.z", "#top"), or undefined for other notices. */
export function ignoredName(message: string): string | undefined {
  const m = IGNORED.exec(message);
  return m?.[1] ? shortName(m[1]) : undefined;
}

function shortName(name: string): string {
  const chars = Array.from(name);
  return chars.length > 24 ? `${chars.slice(0, 24).join("")}…` : name;
}

const overflow: string[] = [];
const overflowMessages = new Set<string>();

function clearOverflow(): void {
  overflow.length = 0;
  overflowMessages.clear();
}

function region(): HTMLElement {
  const existing = document.getElementById("notices");
  if (existing) return existing;
  const el = document.createElement("div");
  el.id = "notices";
  el.className = "notices";
  el.setAttribute("role", "status");
  el.setAttribute("aria-label", "Notices");
  // Where the build puts it, last in the page: Shift+Tab from the top reaches its buttons first.
  document.body.append(el);
  return el;
}

function items(box: HTMLElement): HTMLElement[] {
  return [...box.querySelectorAll<HTMLElement>(":scope > .notice")];
}

/** A "Dismiss all" button at the end while there is more than one notice. */
function tidy(box: HTMLElement): void {
  const all = items(box);
  let button = box.querySelector<HTMLButtonElement>(":scope > .notices-dismiss-all");
  if (all.length < 2) {
    button?.remove();
    return;
  }
  if (!button) {
    button = document.createElement("button");
    button.type = "button";
    button.className = "notices-dismiss-all";
    button.textContent = "Dismiss all notices";
    button.addEventListener("click", () => {
      clearOverflow();
      box.replaceChildren();
    });
  }
  box.append(button);
}

function makeItem(box: HTMLElement, message: string, className: string, action?: NoticeAction): HTMLElement {
  const item = document.createElement("div");
  item.className = `notice ${className}`;
  const text = document.createElement("p");
  text.className = "notice-text";
  text.textContent = message;
  const close = document.createElement("button");
  close.type = "button";
  close.className = "notice-close";
  close.textContent = "Dismiss";
  close.addEventListener("click", () => {
    if (item.classList.contains("notice-summary")) clearOverflow();
    item.remove();
    tidy(box);
  });
  if (action) {
    const act = document.createElement("button");
    act.type = "button";
    act.className = "notice-action";
    act.textContent = action.label;
    act.addEventListener("click", action.run);
    item.append(text, act, close);
  } else {
    item.append(text, close);
  }
  return item;
}

/** A button beside Dismiss that does what the notice proposes ("Reload" for a new version). */
export interface NoticeAction {
  readonly label: string;
  readonly run: () => void;
}

export interface NoticeOptions {
  /** Goes by itself after a few seconds: a confirmation, not a problem. */
  readonly transient?: boolean;
  /** The parameter an "Ignored …" notice names, as the summary should name it (else read from the message). */
  readonly ignored?: string;
  readonly action?: NoticeAction;
}

export function notify(message: string, options: NoticeOptions = {}): void {
  const box = region();
  for (const p of box.querySelectorAll<HTMLElement>(".notice-text")) {
    if (p.textContent === message) return;
  }
  const name = options.ignored === undefined ? ignoredName(message) : shortName(options.ignored);
  if (name !== undefined) {
    const shown = box.querySelectorAll(":scope > .notice-ignored").length;
    if (shown >= MAX_IGNORED_SHOWN) {
      // Hundreds of bad keys in a link make one notice, not a wall over the text.
      if (overflowMessages.has(message)) return;
      overflowMessages.add(message);
      overflow.push(name);
      let summary = box.querySelector<HTMLElement>(":scope > .notice-summary");
      if (!summary) {
        summary = makeItem(box, "", "notice-summary");
        const last = [...box.querySelectorAll(":scope > .notice-ignored")].at(-1);
        if (last) last.after(summary);
        else box.append(summary);
      }
      const text = summary.querySelector(".notice-text");
      if (text) text.textContent = summaryText(overflow);
      tidy(box);
      return;
    }
  }
  const item = makeItem(box, message, name === undefined ? "notice-other" : "notice-ignored", options.action);
  const anchor = box.querySelector(":scope > .notice-summary");
  if (name !== undefined && anchor) anchor.before(item);
  else box.append(item);
  const others = box.querySelectorAll(":scope > .notice-other");
  for (let i = 0; i < others.length - MAX_OTHER; i++) others[i]?.remove();
  if (options.transient === true) {
    setTimeout(() => {
      item.remove();
      tidy(box);
    }, TRANSIENT_MS);
  }
  tidy(box);
}

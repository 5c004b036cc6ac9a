/**
 * The keyboard help, as PhET's simulations have it: `?` (or the toolbar's Keys button) opens
 * a dialog that lists the keys of the page (the reading view's or the deck's) and those of
 * the demo that had the focus, which it asks for its own (WidgetElement.keyHelp()). Closing
 * it (Esc, Close) puts the focus back where it was, so the reader goes on from there.
 */
import { KEY_HELP } from "../widgets/kit/strings";

interface KeyLine {
  readonly keys: string;
  readonly does: string;
}

/** What the shell needs of a widget: its title and its keys (duck-typed, so the shell imports no widget). */
interface HasKeys {
  keyHelp(): readonly KeyLine[];
  readonly spec: { readonly title: string };
}

function hasKeys(el: Element | null): el is Element & HasKeys {
  return el !== null && typeof (el as Partial<HasKeys>).keyHelp === "function";
}

/** True when `?` typed here is a character, not a request for help. */
function typing(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement) return true;
  return (
    target instanceof HTMLInputElement && !["button", "checkbox", "radio", "range"].includes(target.type)
  );
}

/** The widget the focus is in (or was in, when the dialog opened), if any. */
function focusedWidget(): (Element & HasKeys) | undefined {
  const w = document.activeElement?.closest(".widget") ?? null;
  return hasKeys(w) ? w : undefined;
}

function table(lines: readonly KeyLine[]): HTMLElement {
  const list = document.createElement("dl");
  list.className = "key-help-list";
  for (const line of lines) {
    const dt = document.createElement("dt");
    const kbd = document.createElement("kbd");
    kbd.textContent = line.keys;
    dt.append(kbd);
    const dd = document.createElement("dd");
    dd.textContent = line.does;
    list.append(dt, dd);
  }
  return list;
}

function heading(text: string): HTMLHeadingElement {
  const h = document.createElement("h3");
  h.textContent = text;
  return h;
}

export function openKeyHelp(): void {
  if (document.getElementById("key-help")) return;
  const back = document.activeElement instanceof HTMLElement ? document.activeElement : undefined;
  const widget = focusedWidget();
  const deck = document.documentElement.classList.contains("presenting");

  const dialog = document.createElement("dialog");
  dialog.id = "key-help";
  dialog.className = "key-help";
  dialog.setAttribute("aria-labelledby", "key-help-title");
  const title = document.createElement("h2");
  title.id = "key-help-title";
  title.textContent = KEY_HELP.title;
  dialog.append(title, heading(KEY_HELP.page), table(deck ? KEY_HELP.deck : KEY_HELP.reading));
  if (widget) {
    dialog.append(heading(KEY_HELP.widget(widget.spec.title)), table(widget.keyHelp()));
  } else {
    const p = document.createElement("p");
    p.textContent = KEY_HELP.noWidget;
    dialog.append(p);
  }
  const close = document.createElement("button");
  close.type = "button";
  close.className = "key-help-close";
  close.textContent = KEY_HELP.close;
  close.addEventListener("click", () => {
    dialog.close();
  });
  dialog.append(close);
  dialog.addEventListener("close", () => {
    dialog.remove();
    if (back?.isConnected) back.focus();
  });
  document.body.append(dialog);
  dialog.showModal();
  close.focus();
}

/** `?` anywhere but in a text field, and a Keys button in the toolbar. */
export function setupKeyHelp(toolbar: HTMLElement | null): void {
  document.addEventListener("keydown", (e) => {
    if (e.key !== "?" || e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented) return;
    if (typing(e.target)) return;
    e.preventDefault();
    openKeyHelp();
  });
  if (!toolbar) return;
  const button = document.createElement("button");
  button.type = "button";
  button.className = "toolbar-keys";
  button.textContent = KEY_HELP.button;
  button.title = KEY_HELP.buttonTitle;
  button.setAttribute("aria-keyshortcuts", "Shift+?");
  button.addEventListener("click", () => {
    openKeyHelp();
  });
  toolbar.append(button);
}

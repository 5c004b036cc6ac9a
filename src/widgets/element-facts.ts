/**
 * Small facts about elements and input that WidgetElement needs, kept out of it: which
 * attributes are the page's, whether focus came from a keyboard, whether a key types into
 * a field, and how a fallback describes its widget.
 */

/**
 * Attributes any element may carry, which are not the widget's settings: `id` names its URL
 * keys, the rest are the page's (styling, ARIA, data for scripts).
 */
export function isGlobalAttribute(name: string): boolean {
  return (
    ["id", "class", "style", "hidden", "lang", "dir", "title", "tabindex", "role", "slot"].includes(name) ||
    name.startsWith("data-") ||
    name.startsWith("aria-")
  );
}

/** Adds `id` to what describes `el`, keeping what already did. */
export function describeBy(el: HTMLElement, id: string): void {
  const ids = (el.getAttribute("aria-describedby") ?? "").split(/\s+/u).filter((x) => x !== "");
  if (!ids.includes(id)) el.setAttribute("aria-describedby", [...ids, id].join(" "));
}

/** True when a key pressed on `target` types into it: N is then a letter, not a request. */
export function typingInto(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (
    target.isContentEditable ||
    target instanceof HTMLTextAreaElement ||
    target instanceof HTMLSelectElement
  )
    return true;
  if (!(target instanceof HTMLInputElement)) return false;
  return !["button", "checkbox", "radio", "range", "reset", "submit", "color", "file", "image"].includes(
    target.type,
  );
}

/** The fallback's description paragraph(s), without the "loads with the page's script" line. */
export function describedBy(fallback: Element): string {
  const copy = fallback.cloneNode(true) as Element;
  for (const el of copy.querySelectorAll(".widget-loading")) el.remove();
  const paragraphs = [...copy.querySelectorAll("p")];
  const parts = paragraphs.length > 0 ? paragraphs.map((p) => p.textContent) : [copy.textContent];
  return parts
    .map((t) => t.replace(/\s+/gu, " ").trim())
    .filter((t) => t !== "")
    .join(" ");
}

const TOUCH_ONLY = "(hover: none) and (pointer: coarse)";

export function keyboardFocus(el: Element): boolean {
  let visible = true;
  try {
    visible = el.matches(":focus-visible");
  } catch {
    // An engine without :focus-visible: fall back on the kind of device.
  }
  const touchOnly = typeof matchMedia === "function" && matchMedia(TOUCH_ONLY).matches;
  // A phone's focus can still be "visible" after script moves it; a coarse, hoverless
  // pointer and no keyboard event since say otherwise.
  return visible && !(touchOnly && !lastInputWasKey);
}

let lastInputWasKey = false;
if (typeof window !== "undefined") {
  window.addEventListener("keydown", () => (lastInputWasKey = true), { capture: true, passive: true });
  window.addEventListener("pointerdown", () => (lastInputWasKey = false), { capture: true, passive: true });
}

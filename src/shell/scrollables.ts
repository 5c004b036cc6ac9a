/**
 * A wide formula, code block or table scrolls sideways inside its box rather than widening
 * the page. Such a box must then be reachable by keyboard (WCAG 2.1.1; axe's
 * scrollable-region-focusable), but only while it really overflows: a Tab stop on every
 * formula of a lesson would bury the controls. So the stop is added and removed as the
 * layout changes (width, theme, presentation mode).
 */

const SELECTOR = ".math-display, pre, .erratum dd, main table";

function kindOf(el: Element): string {
  if (el.matches(".math-display")) return "Formula";
  if (el.matches("pre")) return "Code";
  if (el.matches("table")) return "Table";
  return "Text";
}

/** Whether `el` needs a Tab stop: its content is wider than its box (by more than rounding). */
export function overflows(scrollWidth: number, clientWidth: number): boolean {
  return scrollWidth > clientWidth + 1;
}

function update(el: HTMLElement): void {
  const wide = overflows(el.scrollWidth, el.clientWidth);
  if (wide && !el.hasAttribute("data-scroll-stop")) {
    el.setAttribute("data-scroll-stop", "");
    el.tabIndex = 0;
    el.setAttribute("role", "region");
    el.setAttribute("aria-label", `${kindOf(el)}, wider than the page: scroll it sideways`);
  } else if (!wide && el.hasAttribute("data-scroll-stop")) {
    el.removeAttribute("data-scroll-stop");
    el.removeAttribute("tabindex");
    el.removeAttribute("role");
    el.removeAttribute("aria-label");
  }
}

export function setupScrollables(root: ParentNode = document): void {
  const boxes = [...root.querySelectorAll<HTMLElement>(SELECTOR)];
  if (boxes.length === 0) return;
  for (const el of boxes) update(el);
  // KaTeX's fonts change the formulas' width, not their boxes'.
  void document.fonts.ready.then(() => {
    for (const el of boxes) update(el);
  });
  if (typeof ResizeObserver !== "function") return;
  // Fonts arriving, a theme or presentation mode changing the type size: all resize boxes.
  const observer = new ResizeObserver((entries) => {
    for (const entry of entries) update(entry.target as HTMLElement);
  });
  for (const el of boxes) observer.observe(el);
}

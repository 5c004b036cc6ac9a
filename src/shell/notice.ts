/**
 * The page's visible notices (`#notices`, role="status"): ignored URL parameters, a copied
 * link, a widget that could not load. Text only, set with textContent: a notice often
 * quotes a URL, and a URL is whatever anyone typed.
 */

/** Older notices go first once there are more than this: a hostile link cannot flood the page. */
const MAX_NOTICES = 6;

function region(): HTMLElement {
  const existing = document.getElementById("notices");
  if (existing) return existing;
  const el = document.createElement("div");
  el.id = "notices";
  el.className = "notices";
  el.setAttribute("role", "status");
  // Before the content, so a notice about the link is the first thing read and seen.
  const main = document.querySelector("main");
  if (main?.parentNode) main.parentNode.insertBefore(el, main);
  else document.body.prepend(el);
  return el;
}

export function notify(message: string): void {
  const box = region();
  for (const p of box.querySelectorAll<HTMLElement>(".notice-text")) {
    if (p.textContent === message) return;
  }
  const item = document.createElement("div");
  item.className = "notice";
  const text = document.createElement("p");
  text.className = "notice-text";
  text.textContent = message;
  const close = document.createElement("button");
  close.type = "button";
  close.className = "notice-close";
  close.textContent = "Dismiss";
  close.addEventListener("click", () => {
    item.remove();
  });
  item.append(text, close);
  box.append(item);
  while (box.children.length > MAX_NOTICES) box.firstElementChild?.remove();
}

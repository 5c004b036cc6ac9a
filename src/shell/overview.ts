/**
 * The deck's overview (O): every slide of the lesson as a card in a grid, in a modal dialog.
 * Arrows move between the cards as they stand on screen, Enter or a click shows that slide,
 * Escape closes (the dialog's own). Cards carry a slide's title and its first words rather
 * than a live picture: twelve live 3D views at once would cost more WebGL contexts than a
 * browser gives one page.
 */
import type { Slide } from "./deck";
import { slideTitle } from "./deck";
import { DECK_OVERVIEW, DECK_OVERVIEW_CLOSE } from "../widgets/kit/strings";

/** The words a card shows: the slide's own text, notes and widgets' chrome left out. */
export function slideExcerpt(slide: HTMLElement, max = 90): string {
  const copy = slide.cloneNode(true) as HTMLElement;
  for (const drop of copy.querySelectorAll(
    ".notes, .slide-title, .reading-only, h1, h2, .kicker, .katex-mathml",
  ))
    drop.remove();
  for (const w of copy.querySelectorAll("*")) if (w.localName.includes("-")) w.remove();
  // Text nodes joined by a space: list items and paragraphs do not run into one word.
  const walker = document.createTreeWalker(copy, NodeFilter.SHOW_TEXT);
  const parts: string[] = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) parts.push(n.textContent ?? "");
  const text = parts
    .join(" ")
    .replace(/\s+/gu, " ")
    .replace(/\s([,.;:!?)])/gu, "$1")
    .trim();
  return text.length > max ? `${text.slice(0, max - 1).trimEnd()}…` : text;
}

/** The card that an arrow key moves to in a grid of `columns`, or the same one at an edge. */
export function overviewMove(key: string, at: number, count: number, columns: number): number {
  const to =
    key === "ArrowRight"
      ? at + 1
      : key === "ArrowLeft"
        ? at - 1
        : key === "ArrowDown"
          ? at + columns
          : key === "ArrowUp"
            ? at - columns
            : key === "Home"
              ? 0
              : key === "End"
                ? count - 1
                : at;
  return to >= 0 && to < count ? to : at;
}

export function openOverview(slides: readonly Slide[], current: number, go: (index: number) => void): void {
  document.getElementById("deck-overview")?.remove();
  const dialog = document.createElement("dialog");
  dialog.id = "deck-overview";
  dialog.className = "deck-overview";
  dialog.setAttribute("aria-labelledby", "deck-overview-title");
  const title = document.createElement("h2");
  title.id = "deck-overview-title";
  title.textContent = DECK_OVERVIEW;
  const grid = document.createElement("ol");
  grid.className = "deck-overview-grid";
  const cards = slides.map((slide, i) => {
    const item = document.createElement("li");
    const card = document.createElement("button");
    card.type = "button";
    card.className = "deck-overview-card";
    if (i === current) card.setAttribute("aria-current", "true");
    const number = document.createElement("span");
    number.className = "deck-overview-number";
    number.textContent = String(i + 1);
    const name = document.createElement("span");
    name.className = "deck-overview-name";
    name.textContent = slideTitle(slide);
    const excerpt = document.createElement("span");
    excerpt.className = "deck-overview-excerpt";
    excerpt.textContent = slideExcerpt(slide.el);
    card.append(number, name, excerpt);
    card.addEventListener("click", () => {
      dialog.close();
      go(i);
    });
    item.append(card);
    grid.append(item);
    return card;
  });
  const close = document.createElement("button");
  close.type = "button";
  close.className = "deck-overview-close";
  close.textContent = DECK_OVERVIEW_CLOSE;
  close.addEventListener("click", () => {
    dialog.close();
  });
  grid.addEventListener("keydown", (e) => {
    const at = cards.findIndex((c) => c === document.activeElement);
    if (at < 0) return;
    // The grid's columns as laid out now: the cards whose top is the first card's.
    const top = cards[0]?.getBoundingClientRect().top ?? 0;
    const columns = Math.max(
      1,
      cards.filter((c) => Math.abs(c.getBoundingClientRect().top - top) < 2).length,
    );
    const to = overviewMove(e.key, at, cards.length, columns);
    if (to === at && !["ArrowRight", "ArrowLeft", "ArrowUp", "ArrowDown", "Home", "End"].includes(e.key))
      return;
    e.preventDefault();
    cards[to]?.focus();
  });
  dialog.addEventListener("close", () => {
    dialog.remove();
  });
  dialog.append(title, grid, close);
  document.body.append(dialog);
  dialog.showModal();
  cards[current]?.focus();
  cards[current]?.scrollIntoView({ block: "nearest" });
}

/**
 * The presenter view (`?presenter`): the lecturer's second window. It shows the current
 * section's speaker notes, the next section's title and a clock, and follows (or leads)
 * the projected window over the BroadcastChannel.
 */
import { targetKind } from "./present";
import {
  indexOfSection,
  lessonSections,
  openChannel,
  pageSlug,
  parseGoto,
  sectionTitle,
  showOnly,
} from "./sections";
import { currentSectionId, replaceHash } from "../core/url-state";

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function twoDigits(n: number): string {
  return String(n).padStart(2, "0");
}

/** "mm:ss" (or "h:mm:ss") since the view opened: how long the lecture has run. */
export function formatElapsed(ms: number): string {
  const total = Math.max(0, Math.floor(ms / 1000));
  const h = Math.floor(total / 3600);
  const m = Math.floor((total % 3600) / 60);
  const s = total % 60;
  return h > 0 ? `${h}:${twoDigits(m)}:${twoDigits(s)}` : `${twoDigits(m)}:${twoDigits(s)}`;
}

export function setupPresenterView(): void {
  const sections = lessonSections();
  if (sections.length === 0) return;
  document.documentElement.classList.add("presenter-view");
  const channel = openChannel();
  let index = indexOfSection(sections, currentSectionId());

  const panel = el("aside", "presenter-panel");
  panel.setAttribute("aria-label", "Presenter view");
  const clock = el("p", "presenter-clock");
  const time = el("time", "presenter-time");
  const elapsed = el("span", "presenter-elapsed");
  clock.append(time, " · ", elapsed);
  const position = el("p", "presenter-position");
  const notesHeading = el("h2", "presenter-heading", "Notes");
  const notes = el("div", "presenter-notes");
  const nextHeading = el("h2", "presenter-heading", "Next");
  const next = el("p", "presenter-next");
  const buttons = el("div", "presenter-buttons");
  const prevButton = el("button", "presenter-prev", "← Previous");
  const nextButton = el("button", "presenter-next-button", "Next →");
  prevButton.type = "button";
  nextButton.type = "button";
  buttons.append(prevButton, nextButton);
  panel.append(clock, position, notesHeading, notes, nextHeading, next, buttons);
  document.body.append(panel);

  const started = Date.now();
  const tick = (): void => {
    const now = new Date();
    time.dateTime = now.toISOString();
    time.textContent = `${twoDigits(now.getHours())}:${twoDigits(now.getMinutes())}`;
    elapsed.textContent = formatElapsed(now.getTime() - started);
  };
  tick();
  window.setInterval(tick, 1000);

  const render = (broadcast: boolean): void => {
    const section = sections[index];
    if (!section) return;
    showOnly(sections, index);
    replaceHash(section.id);
    position.textContent = `${index + 1} / ${sections.length}: ${sectionTitle(section)}`;
    const source = section.querySelector(".notes");
    // The notes are the page's own built HTML, not user input: cloning keeps their math.
    const copy = [...(source?.childNodes ?? [])].map((n) => n.cloneNode(true));
    if (copy.length > 0) notes.replaceChildren(...copy);
    else notes.replaceChildren(el("p", "presenter-empty", "No notes for this section."));
    const following = sections[index + 1];
    next.textContent = following ? sectionTitle(following) : "End of the lesson.";
    prevButton.disabled = index === 0;
    nextButton.disabled = index === sections.length - 1;
    if (broadcast) channel?.postMessage({ type: "goto", page: pageSlug(), section: section.id });
  };

  const go = (i: number): void => {
    const clamped = Math.min(sections.length - 1, Math.max(0, i));
    if (clamped === index) return;
    index = clamped;
    render(true);
  };

  prevButton.addEventListener("click", () => {
    go(index - 1);
  });
  nextButton.addEventListener("click", () => {
    go(index + 1);
  });
  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    const free = targetKind(e.target) === "other";
    if (e.key === "PageDown" || (free && e.key === "ArrowRight")) go(index + 1);
    else if (e.key === "PageUp" || (free && e.key === "ArrowLeft")) go(index - 1);
    else return;
    e.preventDefault();
  });
  channel?.addEventListener("message", (e: MessageEvent<unknown>) => {
    const msg = parseGoto(e.data);
    if (!msg || msg.page !== pageSlug()) return;
    const i = sections.findIndex((s) => s.id === msg.section);
    if (i < 0 || i === index) return;
    index = i;
    render(false);
  });

  render(false);
  channel?.postMessage({ type: "where", page: pageSlug() });
}

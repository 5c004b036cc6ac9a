/**
 * The presenter view (`?presenter`): the lecturer's second window. It shows the current
 * slide as the room sees it (its demos left out), the slide's speaker notes, its step
 * counter, the next slide's title and a clock. Its Next and Previous are sent to the
 * projected window as presses (`move` messages), so they take exactly the steps PageDown
 * takes there; the projected window answers with where it is now. Alone (no projected
 * window has answered), it moves slide by slide itself.
 */
import { targetKind } from "./present";
import { DECK_HEIGHT, DECK_WIDTH } from "./present";
import { deckSlides, indexOfSlide, showSlide, slideTitle } from "./deck";
import { slideExcerpt } from "./overview";
import { openChannel, pageSlug, parseGoto } from "./sections";
import { currentSectionId, replaceHash } from "../core/url-state";
import { PRESENTER, deckPositionText, deckStepText } from "../widgets/kit/strings";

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

/** The panel's width for a window: a third of it, between 260 and 420 px. */
export function presenterPanelWidth(windowWidth: number): number {
  return Math.round(Math.min(420, Math.max(260, windowWidth / 3)));
}

/** The scale of the slide in the room the panel leaves, with a 12 px margin around it. */
export function presenterScale(windowWidth: number, windowHeight: number): number {
  const room = windowWidth - presenterPanelWidth(windowWidth) - 24;
  return Math.max(0.1, Math.min(room / DECK_WIDTH, (windowHeight - 24) / DECK_HEIGHT));
}

export function setupPresenterView(): void {
  const slides = deckSlides();
  if (slides.length === 0) return;
  const root = document.documentElement;
  root.classList.add("presenter-view", "deck");
  const channel = openChannel();
  let index = indexOfSlide(slides, currentSectionId());
  let steps = "";
  /** A projected window has answered: presses go there. */
  let linked = false;
  let unanswered = 0;

  // The projected window shows the demos; a second live copy here would cost a WebGL
  // context and drift from it. Before the widgets load, so that they never start.
  for (const w of document.querySelectorAll<HTMLElement>("main *")) {
    if (w.localName.includes("-")) w.style.display = "none";
  }

  const panel = el("aside", "presenter-panel");
  panel.setAttribute("aria-label", PRESENTER.label);
  const clock = el("p", "presenter-clock");
  const time = el("time", "presenter-time");
  const elapsed = el("span", "presenter-elapsed");
  clock.append(time, " · ", elapsed);
  const position = el("p", "presenter-position");
  const stepCounter = el("p", "presenter-steps");
  stepCounter.setAttribute("aria-live", "polite");
  const notesHeading = el("h2", "presenter-heading", PRESENTER.notes);
  const notes = el("div", "presenter-notes");
  const nextHeading = el("h2", "presenter-heading", PRESENTER.next);
  const next = el("p", "presenter-next");
  const nextExcerpt = el("p", "presenter-next-excerpt");
  const buttons = el("div", "presenter-buttons");
  const prevButton = el("button", "presenter-prev", PRESENTER.previousButton);
  const nextButton = el("button", "presenter-next-button", PRESENTER.nextButton);
  prevButton.type = "button";
  nextButton.type = "button";
  buttons.append(prevButton, nextButton);
  panel.append(clock, position, stepCounter, buttons, notesHeading, notes, nextHeading, next, nextExcerpt);
  document.body.append(panel);

  const fit = (): void => {
    root.style.setProperty("--presenter-panel", `${presenterPanelWidth(window.innerWidth)}px`);
    root.style.setProperty("--deck-scale", String(presenterScale(window.innerWidth, window.innerHeight)));
  };
  fit();
  window.addEventListener("resize", fit);

  const started = Date.now();
  const tick = (): void => {
    const now = new Date();
    time.dateTime = now.toISOString();
    time.textContent = `${twoDigits(now.getHours())}:${twoDigits(now.getMinutes())}`;
    elapsed.textContent = formatElapsed(now.getTime() - started);
  };
  tick();
  window.setInterval(tick, 1000);

  const render = (): void => {
    const slide = slides[index];
    if (!slide) return;
    showSlide(slides, index);
    replaceHash(slide.id);
    position.textContent = `${deckPositionText(index + 1, slides.length)}: ${slideTitle(slide)}`;
    const [at, of] = steps.split("/").map(Number);
    stepCounter.textContent = at !== undefined && of !== undefined && of > 0 ? deckStepText(at, of) : "";
    stepCounter.hidden = stepCounter.textContent === "";
    const source = slide.el.querySelector(":scope > .notes");
    // The notes are the page's own built HTML, not user input: cloning keeps their math.
    const copy = [...(source?.childNodes ?? [])].map((n) => n.cloneNode(true));
    if (copy.length > 0) notes.replaceChildren(...copy);
    else notes.replaceChildren(el("p", "presenter-empty", PRESENTER.noNotes));
    const following = slides[index + 1];
    // The next slide may be the same section's: its first words tell it from this one.
    next.textContent = following ? slideTitle(following) : PRESENTER.end;
    nextExcerpt.textContent = following ? slideExcerpt(following.el) : "";
    prevButton.disabled = index === 0 && (steps === "" || steps.startsWith("0/"));
    nextButton.disabled =
      index === slides.length - 1 && (steps === "" || steps.split("/")[0] === steps.split("/")[1]);
  };

  const press = (direction: 1 | -1): void => {
    if (linked) {
      channel?.postMessage({ type: "move", page: pageSlug(), direction });
      // A projected window closed since it last answered says nothing: then this view leads.
      window.clearTimeout(unanswered);
      unanswered = window.setTimeout(() => {
        linked = false;
        press(direction);
      }, 1000);
      return;
    }
    const to = Math.min(slides.length - 1, Math.max(0, index + direction));
    if (to === index) return;
    index = to;
    steps = "";
    render();
    channel?.postMessage({ type: "goto", page: pageSlug(), section: slides[index]?.id ?? "", steps: "" });
  };

  prevButton.addEventListener("click", () => {
    press(-1);
  });
  nextButton.addEventListener("click", () => {
    press(1);
  });
  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    const free = targetKind(e.target) === "other";
    if (e.key === "PageDown" || (free && (e.key === "ArrowRight" || e.key === " "))) press(1);
    else if (e.key === "PageUp" || (free && e.key === "ArrowLeft")) press(-1);
    else return;
    e.preventDefault();
  });
  channel?.addEventListener("message", (e: MessageEvent<unknown>) => {
    const msg = parseGoto(e.data);
    if (!msg || msg.page !== pageSlug()) return;
    linked = true;
    window.clearTimeout(unanswered);
    index = indexOfSlide(slides, msg.section);
    steps = msg.steps;
    render();
  });

  render();
  channel?.postMessage({ type: "where", page: pageSlug() });
}

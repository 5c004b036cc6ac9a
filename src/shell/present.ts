/**
 * Presentation mode (`html.presenting`): the lesson as a deck. One slide at a time on a stage
 * of one authored size (DECK_WIDTH × DECK_HEIGHT), scaled uniformly to the screen as reveal.js
 * scales its slides, so that what fits at 1280×720 fits on any projector. The keys are
 * decided in present-keys.ts; this module applies them and keeps the presenter view in step
 * through the BroadcastChannel.
 */
import type { KeyAction, TargetKind } from "./present-keys";
import { decideKey } from "./present-keys";
import type { Slide } from "./deck";
import {
  deckSlides,
  indexOfSlide,
  resetReveals,
  showAllSlides,
  showSlide,
  slideStepPosition,
  stepSlide,
} from "./deck";
import { isMoveMessage, isWhereMessage, openChannel, pageSlug, parseGoto } from "./sections";
import { showQr } from "./share";
import { preloadWidgets } from "../widgets/load";
import { currentSectionId, replaceHash, splitQuery, stringifyQuery } from "../core/url-state";
import {
  DECK_PRINT,
  DECK_PRINT_TITLE,
  DECK_QR,
  DECK_QR_LABEL,
  deckPositionText,
  deckStepText,
} from "../widgets/kit/strings";

/** The slide's authored size in CSS px: 16:9, and 1280×720 is where the type sizes are judged. */
export const DECK_WIDTH = 1280;
export const DECK_HEIGHT = 720;

const TEXT_INPUTS = new Set(["text", "search", "email", "url", "tel", "password", "number", "date", "time"]);

export function targetKind(target: EventTarget | null): TargetKind {
  if (!(target instanceof HTMLElement)) return "other";
  if (target.isContentEditable || target instanceof HTMLTextAreaElement) return "text";
  if (target instanceof HTMLInputElement) {
    if (target.type === "range") return "range";
    return TEXT_INPUTS.has(target.type) ? "text" : "control";
  }
  if (target.closest("[data-keeps-arrows]")) return "widget";
  if (target instanceof HTMLSelectElement || target instanceof HTMLButtonElement) return "control";
  if (target.closest('[role="slider"], [role="listbox"], [role="grid"], [role="menu"]')) return "widget";
  return "other";
}

/** The uniform scale that fits the authored slide in a window, letterboxed on the long side. */
export function deckScale(width: number, height: number): number {
  return Math.max(0.1, Math.min(width / DECK_WIDTH, height / DECK_HEIGHT));
}

/** How long a press waits for the slide's widgets to be ready before it moves on without them. */
const LOADING_HOLD_MS = 4000;

function whenIdle(job: () => void): void {
  if (typeof requestIdleCallback === "function") requestIdleCallback(job, { timeout: 3000 });
  else setTimeout(job, 1000);
}

/** Every widget on the slide has its module and has built itself. */
function widgetsReady(slide: HTMLElement): boolean {
  return [...slide.querySelectorAll("*")].every(
    (e) => !e.localName.includes("-") || e.classList.contains("widget-ready"),
  );
}

export interface Presentation {
  enter(): void;
  goto(id: string, broadcast?: boolean): void;
}

export function setupPresentation(startPresenting: boolean, printPdf = false): Presentation | undefined {
  const slides = deckSlides();
  const root = document.documentElement;
  if (slides.length === 0) return undefined;
  const channel = openChannel();
  let index = indexOfSlide(slides, currentSectionId());
  const chrome = addChrome();

  const presenting = (): boolean => root.classList.contains("presenting");
  const current = (): Slide | undefined => slides[index];

  const fit = (): void => {
    root.style.setProperty("--deck-scale", String(deckScale(window.innerWidth, window.innerHeight)));
  };

  const steps = (): string => {
    const slide = current();
    const p = slide ? slideStepPosition(slide.el) : undefined;
    return p ? `${p.at}/${p.of}` : "";
  };

  const broadcast = (): void => {
    const slide = current();
    if (slide) channel?.postMessage({ type: "goto", page: pageSlug(), section: slide.id, steps: steps() });
  };

  const refreshChrome = (): void => {
    const slide = current();
    if (!slide) return;
    chrome.position.textContent = deckPositionText(index + 1, slides.length);
    const p = slideStepPosition(slide.el);
    chrome.steps.textContent = p ? deckStepText(p.at, p.of) : "";
    chrome.steps.hidden = !p;
  };

  let shownAt = 0;

  const show = (i: number, send: boolean, arriving: 1 | -1 = 1): void => {
    index = Math.min(slides.length - 1, Math.max(0, i));
    const slide = current();
    if (!slide) return;
    if (presenting()) {
      resetReveals(slide.el, arriving === -1);
      showSlide(slides, index);
      window.scrollTo(0, 0);
      shownAt = performance.now();
      // The next slide's demo loads while this one is talked about: once the page is idle,
      // so that it never competes with the slide being shown (or the deck's first paint).
      const following = slides[index + 1];
      if (following) whenIdle(() => void preloadWidgets(following.el));
    }
    replaceHash(slide.id);
    refreshChrome();
    if (send) broadcast();
  };

  // The handout's code comes with the deck, not with every reading page: Ctrl+P in the
  // deck (beforeprint, which cannot wait for an import) finds it already there.
  let handout: Promise<typeof import("./handout")> | undefined;
  const loadHandout = (): Promise<typeof import("./handout")> => {
    handout ??= import("./handout").then((m) => {
      m.setupDeckPrint(presenting, slides);
      return m;
    });
    return handout;
  };
  const enter = (fromUserGesture: boolean): void => {
    if (presenting()) return;
    index = indexOfSlide(slides, currentSectionId());
    fit();
    root.classList.add("presenting", "deck");
    loadHandout().catch(() => undefined);
    import("./overview").catch(() => undefined);
    show(index, true);
    // Browsers refuse full screen without a key press or click (so not for ?present on
    // load), and say so in the console: there the page simply fills the window.
    if (fromUserGesture) root.requestFullscreen().catch(() => undefined);
  };

  const leave = (): void => {
    root.classList.remove("presenting", "deck", "blanked", "handout", "print-ready");
    // The slide's page size is the deck's: the reading view prints on the reader's paper.
    document.getElementById("deck-page")?.remove();
    showAllSlides(slides);
    if (document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
    const slide = current();
    (slide && slide.el.id !== "" ? slide.el : slide?.section)?.scrollIntoView({ block: "start" });
  };

  const move = (direction: 1 | -1): void => {
    const slide = current();
    // A press while the slide's demo is still loading would skip its steps unseen: it waits
    // for the demo, for a few seconds at most (a demo that never loads must not trap the deck).
    if (slide && !widgetsReady(slide.el) && performance.now() - shownAt < LOADING_HOLD_MS) return;
    // A list revealed item by item, or a widget with steps, takes the press before the slide changes.
    if (slide && stepSlide(slide.el, direction)) {
      refreshChrome();
      broadcast();
      return;
    }
    if (index + direction < 0 || index + direction >= slides.length) return;
    show(index + direction, true, direction);
  };

  const openPresenterView = (): void => {
    const query = splitQuery(location.search).filter(([k]) => k !== "present" && k !== "presenter");
    const search = stringifyQuery([...query, ["presenter", ""]]);
    const hash = current()?.id ?? "";
    window.open(`${location.pathname}${search}#${hash}`, "rotations-presenter", "popup,width=900,height=640");
  };

  const act = (action: KeyAction): void => {
    switch (action) {
      case "enter":
        enter(true);
        break;
      case "leave":
        leave();
        break;
      case "next":
        move(1);
        break;
      case "prev":
        move(-1);
        break;
      case "fullscreen":
        if (document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
        else root.requestFullscreen().catch(() => undefined);
        break;
      case "blank":
        root.classList.add("blanked");
        break;
      case "unblank":
        root.classList.remove("blanked");
        break;
      case "presenter":
        openPresenterView();
        break;
      case "qr":
        void showQr();
        break;
      case "overview":
        // Loaded on first use: most lectures never open it, and the page's first script stays small.
        void import("./overview").then((m) => {
          m.openOverview(slides, index, (i) => {
            show(i, true);
          });
        });
        break;
      case "none":
        break;
    }
  };

  document.addEventListener("keydown", (e) => {
    // A dialog's Escape, an IME composition or a widget's own handling come first.
    if (e.defaultPrevented || e.isComposing) return;
    if (document.querySelector("dialog[open]")) return;
    const action = decideKey(
      e.key,
      targetKind(e.target),
      { presenting: presenting(), blanked: root.classList.contains("blanked") },
      { ctrl: e.ctrlKey, meta: e.metaKey, alt: e.altKey },
    );
    if (action === "none") return;
    e.preventDefault();
    act(action);
  });

  // A widget moved by a click or a drag (not by the clicker) moves its steps too.
  document.addEventListener("widget-step", () => {
    if (!presenting()) return;
    refreshChrome();
    broadcast();
  });

  window.addEventListener("resize", fit);

  channel?.addEventListener("message", (e: MessageEvent<unknown>) => {
    if (isWhereMessage(e.data, pageSlug())) {
      broadcast();
      return;
    }
    // The presenter view's Next is a press here: it takes exactly the steps PageDown takes.
    const direction = isMoveMessage(e.data, pageSlug());
    if (direction !== undefined) {
      if (presenting()) move(direction);
      else broadcast();
      return;
    }
    const msg = parseGoto(e.data);
    if (!msg || msg.page !== pageSlug()) return;
    const i = indexOfSlide(slides, msg.section);
    if (i !== index) show(i, false);
  });

  // A link to a section (#why) followed while presenting shows that section.
  window.addEventListener("hashchange", () => {
    const id = currentSectionId();
    if (id === undefined) return;
    const i = indexOfSlide(slides, id);
    if (i !== index) show(i, true);
  });

  const printHandout = async (openDialog: boolean): Promise<void> => {
    const m = await loadHandout();
    await m.prepareHandout(slides, index);
    if (openDialog) window.print();
  };
  chrome.print.addEventListener("click", () => {
    void printHandout(true);
  });

  if (startPresenting || printPdf) enter(false);
  if (printPdf) void printHandout(false);
  return {
    enter: () => {
      enter(true);
    },
    goto: (id: string, send = true) => {
      show(indexOfSlide(slides, id), send);
    },
  };
}

interface Chrome {
  readonly position: HTMLElement;
  readonly steps: HTMLElement;
  readonly print: HTMLButtonElement;
}

/**
 * The deck's corner, inside the stage so that it scales with the slide: the slide number, a
 * slide's step counter, a Print button (the handout: every slide, a page each) and a small
 * QR button for a lecturer with a mouse who does not know the Q key (CSS shows the corner
 * only while presenting).
 */
function addChrome(): Chrome {
  const main = document.querySelector("main") ?? document.body;
  const corner = document.createElement("div");
  corner.className = "present-corner";
  const steps = document.createElement("p");
  steps.className = "deck-steps";
  steps.hidden = true;
  // Polite: a screen reader user presenting hears where the steps are, without an interruption.
  steps.setAttribute("aria-live", "polite");
  const position = document.createElement("p");
  position.className = "deck-position";
  const qr = document.createElement("button");
  qr.type = "button";
  qr.className = "present-qr";
  qr.textContent = DECK_QR;
  qr.setAttribute("aria-label", DECK_QR_LABEL);
  qr.title = `${DECK_QR_LABEL} (Q)`;
  qr.addEventListener("click", () => {
    void showQr();
  });
  const print = document.createElement("button");
  print.type = "button";
  print.className = "present-print";
  print.textContent = DECK_PRINT;
  print.title = DECK_PRINT_TITLE;
  corner.append(steps, position, print, qr);
  main.append(corner);
  return { position, steps, print };
}

export function addPresentButton(toolbar: HTMLElement, presentation: Presentation): void {
  const button = document.createElement("button");
  button.type = "button";
  button.className = "toolbar-present";
  button.textContent = "Present";
  button.title = "Presentation mode (P); Esc leaves";
  button.addEventListener("click", () => {
    presentation.enter();
  });
  toolbar.append(button);
}

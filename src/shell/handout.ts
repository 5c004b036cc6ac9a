/**
 * The deck as a handout: one slide per printed page, each 3D view as a still of its state,
 * formulas as the page's own text (KaTeX prints as vectors). `?present&print-pdf` (reveal.js's
 * name for it) prepares the page and marks it `html.print-ready` for `npm run pdf`; the
 * deck's Print button prepares it the same way and opens the browser's print dialog.
 *
 * Preparing means visiting every slide in turn, as a lecturer would: only a slide on screen
 * loads its widgets and holds a WebGL context, and a browser gives a page only so many.
 */
import type { Slide } from "./deck";
import { resetReveals, showSlide } from "./deck";
import { requestStill } from "../scene/still";

/** The page size the handout asks for: the slide's own, so that nothing is scaled twice. */
const PAGE_RULE = "@page { size: 1280px 720px; margin: 0; }";

/** How long one slide's widgets get to load and draw before its still is taken without them. */
const SLIDE_WAIT_MS = 8000;

function frames(n: number): Promise<void> {
  return new Promise((resolve) => {
    const step = (left: number): void => {
      if (left === 0) resolve();
      else
        requestAnimationFrame(() => {
          step(left - 1);
        });
    };
    step(n);
  });
}

/** True when every widget on the slide is defined, ready, and its 3D views have a canvas. */
function widgetsReady(slide: HTMLElement): boolean {
  return [...slide.querySelectorAll("*")].every(
    (e) =>
      !e.localName.includes("-") ||
      (customElements.get(e.localName) !== undefined && e.classList.contains("widget-ready")),
  );
}

/** The slide's 3D views on screen: each gets a context only once the page sees it near. */
function views(slide: HTMLElement): HTMLCanvasElement[] {
  return [...slide.querySelectorAll<HTMLCanvasElement>("canvas.scene-canvas")].filter(
    (c) => !c.hidden && c.clientWidth > 0 && c.checkVisibility(),
  );
}

async function untilReady(slide: HTMLElement): Promise<void> {
  const until = performance.now() + SLIDE_WAIT_MS;
  while (!widgetsReady(slide) && performance.now() < until) await frames(2);
  // A view draws once it has a context, which comes a few frames after it is seen.
  while (views(slide).some((c) => requestStill(c) === "") && performance.now() < until) await frames(2);
  await frames(2);
}

/** Replaces each drawn 3D view of the slide by its still, for print only (the canvas stays for the screen). */
function takeStills(slide: HTMLElement): number {
  let taken = 0;
  for (const canvas of views(slide)) {
    const url = requestStill(canvas);
    if (url === "") continue;
    canvas.parentElement
      ?.querySelector(`img.print-still[data-for="${canvas.dataset.stillId ?? ""}"]`)
      ?.remove();
    const id = canvas.dataset.stillId ?? String(Math.random()).slice(2);
    canvas.dataset.stillId = id;
    const img = document.createElement("img");
    img.className = "print-still";
    img.dataset.for = id;
    img.alt = canvas.getAttribute("aria-label") ?? "";
    img.src = url;
    img.style.width = `${canvas.clientWidth}px`;
    img.style.height = `${canvas.clientHeight}px`;
    canvas.after(img);
    canvas.classList.add("has-still");
    taken++;
  }
  return taken;
}

function pageRule(): void {
  if (document.getElementById("deck-page")) return;
  const style = document.createElement("style");
  style.id = "deck-page";
  style.textContent = PAGE_RULE;
  document.head.append(style);
}

/**
 * Visits every slide, all its steps shown, and takes the stills; then goes back to the slide
 * it started on. Returns how many stills it took.
 */
export async function prepareHandout(slides: readonly Slide[], current: number): Promise<number> {
  const root = document.documentElement;
  root.classList.remove("print-ready");
  pageRule();
  await document.fonts.ready;
  let stills = 0;
  let seen = 0;
  for (let i = 0; i < slides.length; i++) {
    const slide = slides[i];
    if (!slide) continue;
    showSlide(slides, i);
    resetReveals(slide.el, true);
    await untilReady(slide.el);
    seen += views(slide.el).length;
    stills += takeStills(slide.el);
  }
  showSlide(slides, current);
  // What npm run pdf and its test read: every 3D view seen, and how many have a still.
  root.dataset.views = String(seen);
  root.dataset.stills = String(stills);
  root.classList.add("handout", "print-ready");
  return stills;
}

/** Printing from the deck without the button (Ctrl+P): the page size, and stills of the views drawn now. */
export function setupDeckPrint(presenting: () => boolean, slides: readonly Slide[]): void {
  window.addEventListener("beforeprint", () => {
    if (!presenting()) return;
    pageRule();
    document.documentElement.classList.add("handout");
    for (const s of slides) takeStills(s.el);
  });
  window.addEventListener("afterprint", () => {
    if (!document.documentElement.classList.contains("print-ready"))
      document.documentElement.classList.remove("handout");
  });
}

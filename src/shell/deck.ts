/**
 * The deck's model of the page: the slides the build cut (`section.lesson-section > .slide`,
 * src/content/README.md "Slides"), which one is shown, and the steps inside a slide (the
 * items of a `:::steps` block, then a widget's own steps, in the order they stand).
 */
import type { StepPosition } from "../widgets/base";
import { WidgetElement } from "../widgets/base";

export interface Slide {
  /** `why` for a section's first slide, `why.2` for its second… : the hash that shows it. */
  readonly id: string;
  readonly el: HTMLElement;
  readonly section: HTMLElement;
}

export function deckSlides(root: ParentNode = document): Slide[] {
  return [...root.querySelectorAll<HTMLElement>("section.lesson-section > .slide[data-slide]")].map((el) => ({
    id: el.dataset.slide ?? "",
    el,
    section: el.parentElement as HTMLElement,
  }));
}

/** The slide a hash names: `why.2` itself, `why` the section's first, anything else the first. */
export function indexOfSlide(slides: readonly Slide[], id: string | undefined): number {
  if (id === undefined) return 0;
  const exact = slides.findIndex((s) => s.id === id);
  if (exact >= 0) return exact;
  const ofSection = slides.findIndex((s) => s.section.id === id);
  return Math.max(0, ofSection);
}

export function slideTitle(slide: Slide | undefined): string {
  return slide?.section.dataset.title ?? "";
}

/** Shows only `slides[index]` and its section; the others hidden. */
export function showSlide(slides: readonly Slide[], index: number): void {
  const current = slides[index];
  for (const s of slides) {
    const on = s === current;
    s.el.classList.toggle("is-current", on);
    s.el.hidden = !on;
    const sectionOn = s.section === current?.section;
    s.section.classList.toggle("is-current", sectionOn);
    s.section.hidden = !sectionOn;
  }
}

export function showAllSlides(slides: readonly Slide[]): void {
  for (const s of slides) {
    s.el.classList.remove("is-current");
    s.el.hidden = false;
    s.section.classList.remove("is-current");
    s.section.hidden = false;
    for (const item of revealItems(s.el)) delete item.dataset.step;
  }
}

/** The parts of a `:::steps` block shown one press at a time: a list's items, else its blocks. */
export function revealItems(slide: HTMLElement): HTMLElement[] {
  return [...slide.querySelectorAll<HTMLElement>(".steps")].flatMap((block) =>
    [...block.children].flatMap((child) =>
      child instanceof HTMLUListElement || child instanceof HTMLOListElement
        ? [...child.children].filter((li): li is HTMLElement => li instanceof HTMLElement)
        : child instanceof HTMLElement
          ? [child]
          : [],
    ),
  );
}

function widgetsIn(slide: HTMLElement): WidgetElement[] {
  return [...slide.querySelectorAll("*")].filter((e): e is WidgetElement => e instanceof WidgetElement);
}

/** What a press can change on a slide, in document order. */
type Target = { kind: "reveal"; el: HTMLElement } | { kind: "widget"; el: WidgetElement };

function targets(slide: HTMLElement): Target[] {
  const all: Target[] = [
    ...revealItems(slide).map((el): Target => ({ kind: "reveal", el })),
    ...widgetsIn(slide).map((el): Target => ({ kind: "widget", el })),
  ];
  return all.sort((a, b) => (a.el.compareDocumentPosition(b.el) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
}

/** Hides every reveal item (arriving forwards) or shows them all (arriving back from the next slide). */
export function resetReveals(slide: HTMLElement, shown: boolean): void {
  for (const item of revealItems(slide)) {
    if (shown) item.dataset.step = "shown";
    else item.dataset.step = "hidden";
  }
}

/** One press inside the slide: true when something on it took the press. */
export function stepSlide(slide: HTMLElement, direction: 1 | -1): boolean {
  const list = targets(slide);
  if (direction === -1) list.reverse();
  for (const t of list) {
    if (t.kind === "reveal") {
      const hidden = t.el.dataset.step === "hidden";
      if (direction === 1 && hidden) {
        t.el.dataset.step = "shown";
        return true;
      }
      if (direction === -1 && !hidden) {
        t.el.dataset.step = "hidden";
        return true;
      }
    } else if (t.el.step(direction)) {
      return true;
    }
  }
  return false;
}

/** All the slide's steps as one count, for the "3 / 12" on screen; undefined when it has none. */
export function slideStepPosition(slide: HTMLElement): StepPosition | undefined {
  let at = 0;
  let of = 0;
  for (const t of targets(slide)) {
    if (t.kind === "reveal") {
      of++;
      if (t.el.dataset.step !== "hidden") at++;
    } else {
      const p = t.el.stepPosition();
      if (p) {
        at += p.at;
        of += p.of;
      }
    }
  }
  return of > 0 ? { at, of } : undefined;
}

/**
 * Keeps the hash on the section being read, so that Copy link, the QR code and
 * presentation mode start where the reader is. Only the reader's own scrolling moves it: a
 * hash on load, a table-of-contents link or any other scroll the page or the browser makes
 * is left exactly as it is (a smooth scroll to #product passes #definition and #rules on
 * its way, and must not leave either in the URL).
 */
import { currentSectionId, replaceHash } from "../core/url-state";
import { onUserScroll } from "../core/user-scroll";

export interface SectionView {
  /** Each section's heading top (the section's own top without a heading), in px from the viewport's top, in document order. */
  readonly tops: readonly number[];
  readonly viewportHeight: number;
  /** The page is scrolled to its end: the short last sections can never reach the top. */
  readonly atBottom: boolean;
  /** The site header (with the toolbar) is in view: the reader is at the very top. */
  readonly headerInView: boolean;
}

/** A heading this close to the viewport's top, or above it, has been "passed": its section is being read. */
export function passedLine(viewportHeight: number): number {
  return Math.max(80, viewportHeight * 0.25);
}

/**
 * The index of the section being read, or -1 for "no opinion: keep the hash". At the end of
 * the page it is the last section whose top is in view; elsewhere the last one whose heading
 * has passed near the top. At the very top there is no opinion: whoever scrolls up to the
 * toolbar wants to share the section they came from.
 */
export function currentSectionIndex(view: SectionView): number {
  if (view.headerInView) return -1;
  const { tops, viewportHeight } = view;
  const limit = view.atBottom ? viewportHeight : passedLine(viewportHeight);
  let found = -1;
  tops.forEach((top, i) => {
    if (view.atBottom ? top < limit : top <= limit) found = i;
  });
  return found;
}

/** Within `slack` px of the end: zoom and sub-pixel layout rarely land exactly on it. */
export function isAtBottom(
  scrollY: number,
  viewportHeight: number,
  scrollHeight: number,
  slack = 2,
): boolean {
  return scrollY > 0 && scrollY + viewportHeight >= scrollHeight - slack;
}

/* ------------------------------------------------------------------ DOM */

function headingTop(section: HTMLElement): number {
  const h = section.querySelector(":scope > h1, :scope > h2") ?? section;
  return h.getBoundingClientRect().top;
}

/** The view now, as currentSectionIndex reads it. */
export function measureSections(sections: readonly HTMLElement[]): SectionView {
  const root = document.documentElement;
  const viewportHeight = window.innerHeight;
  const header = document.querySelector(".site-header");
  return {
    tops: sections.map(headingTop),
    viewportHeight,
    atBottom: isAtBottom(window.scrollY, viewportHeight, root.scrollHeight),
    headerInView: header !== null && header.getBoundingClientRect().bottom > 0,
  };
}

export function followSections(sections: readonly HTMLElement[]): void {
  if (sections.length === 0) return;
  onUserScroll(() => {
    const root = document.documentElement;
    if (root.classList.contains("presenting") || root.classList.contains("presenter-view")) return;
    const i = currentSectionIndex(measureSections(sections));
    const section = i < 0 ? undefined : sections[i];
    if (!section || section.id === currentSectionId()) return;
    // The top of the page needs no hash: a plain link stays plain.
    if (i === 0 && location.hash === "") return;
    replaceHash(section.id);
  });
}

/**
 * A link to a section must land on it. The browser scrolls to the hash as soon as it can,
 * but widgets and fonts that load later move the section down; so once they have loaded,
 * the section is put back at the top, unless the reader has scrolled meanwhile. Until then
 * scrolling is instant (base.css: smooth only with html.smooth-scroll): a smooth scroll
 * aimed while the page is still growing stops short of its target.
 */
export function settleOnHash(loaded: Promise<unknown>): void {
  let touched = false;
  const touch = (): void => {
    touched = true;
  };
  for (const type of ["wheel", "touchstart", "keydown", "pointerdown"]) {
    window.addEventListener(type, touch, { once: true, passive: true, capture: true });
  }
  const settle = (): void => {
    const id = currentSectionId();
    const target = id === undefined ? null : document.getElementById(id);
    const root = document.documentElement;
    const presenting = root.classList.contains("presenting") || root.classList.contains("presenter-view");
    if (target && !touched && !presenting) {
      const margin = parseFloat(getComputedStyle(target).scrollMarginTop) || 0;
      if (Math.abs(target.getBoundingClientRect().top - margin) > 4) {
        target.scrollIntoView({ block: "start", behavior: "instant" });
      }
    }
  };
  const done = (): void => {
    settle();
    // Fonts swap in after load, and KaTeX's fonts with them.
    void document.fonts.ready.then(() => {
      settle();
      requestAnimationFrame(() => {
        document.documentElement.classList.add("smooth-scroll");
      });
    });
  };
  const afterLoad = new Promise<void>((resolve) => {
    if (document.readyState === "complete") resolve();
    else
      window.addEventListener(
        "load",
        () => {
          resolve();
        },
        { once: true },
      );
  });
  void Promise.all([afterLoad, loaded.catch(() => undefined)]).then(done);
}

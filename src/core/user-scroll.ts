/**
 * Tells the reader's own scrolling from every other scroll: the shell keeps the hash on the
 * section being read with it, and the LMS frame reports the reading position with it.
 */

/** How long after the last wheel, touch, key or scrollbar drag a scroll still counts as the reader's. */
const INTENT_WINDOW = 600;
/** The hash is written once scrolling has rested this long, not on every frame of it. */
const SETTLE = 250;

const SCROLL_KEYS = new Set(["ArrowUp", "ArrowDown", "PageUp", "PageDown", "Home", "End", " ", "Spacebar"]);

/**
 * Calls `settled` once a scroll of the reader's own (wheel, touch, scroll keys, the
 * scrollbar) has come to rest. Scrolls the reader did not ask for in that way (a hash on
 * load, a followed link, scroll restoration, script) never call it.
 */
export function onUserScroll(settled: () => void): void {
  let intentAt = -Infinity;
  let dragging = false;
  let timer: ReturnType<typeof setTimeout> | undefined;

  const intent = (): void => {
    intentAt = performance.now();
  };
  // A link to a section, followed by a click or Enter, scrolls for the browser: from here
  // on the scroll is not the reader's until they wheel, touch or press a key again.
  const programmatic = (): void => {
    intentAt = -Infinity;
    dragging = false;
    if (timer !== undefined) clearTimeout(timer);
    timer = undefined;
  };

  window.addEventListener("wheel", intent, { passive: true });
  window.addEventListener("touchstart", intent, { passive: true });
  window.addEventListener("touchmove", intent, { passive: true });
  window.addEventListener("keydown", (e) => {
    if (SCROLL_KEYS.has(e.key) && !e.ctrlKey && !e.metaKey && !e.altKey) intent();
  });
  // A press on the page's own scrollbar: it lies outside the root's client area.
  window.addEventListener("pointerdown", (e) => {
    if (e.target === document.documentElement || e.clientX >= document.documentElement.clientWidth) {
      dragging = true;
      intent();
    }
  });
  window.addEventListener("pointerup", () => {
    dragging = false;
  });
  document.addEventListener("click", (e) => {
    const link = e.target instanceof Element ? e.target.closest("a[href]") : null;
    if (link?.getAttribute("href")?.includes("#") === true) programmatic();
  });
  window.addEventListener("hashchange", programmatic);

  window.addEventListener(
    "scroll",
    () => {
      const now = performance.now();
      if (!dragging && now - intentAt > INTENT_WINDOW) return;
      // A smooth scroll from one key press lasts longer than the window: it is still theirs.
      intentAt = now;
      if (timer !== undefined) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = undefined;
        settled();
      }, SETTLE);
    },
    { passive: true },
  );
}

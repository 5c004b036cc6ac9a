/**
 * A live KaTeX readout: the formula a widget shows of its state, kept up to date without
 * making KaTeX the bottleneck of a drag.
 * - It adopts the build's typesetting of the starting state (`.widget-prerendered`, see
 *   src/widgets/prerender.ts), so KaTeX's script is fetched only once the state changes.
 * - While the widget is busy (a drag, an animation) it typesets at most every 150 ms, and
 *   always the latest state; otherwise at once.
 * - It is a Tab stop, with a name, only while the formula is wider than its box.
 */
import { renderTex } from "../core/katex-lazy";
import { onResize } from "./kit/dom";

/** Often enough to read as live, rarely enough that a drag stays under a frame's budget. */
const INTERVAL_MS = 150;

export interface Readout {
  readonly tex: string;
  /** The same in words, shown until KaTeX has loaded (and if it cannot). */
  readonly text: string;
}

export class LiveTex {
  private prerendered: HTMLElement | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private last = 0;
  private shown = "";

  /**
   * @param el the box the formula is drawn in (aria-hidden: the widget says the same in text)
   * @param host the widget element, whose build-time `.widget-prerendered` child is adopted
   * @param current the readout of the widget's state at the moment of typesetting
   */
  constructor(
    readonly el: HTMLElement,
    host: HTMLElement,
    private readonly current: () => Readout,
  ) {
    this.prerendered = host.querySelector<HTMLElement>(":scope > .widget-prerendered") ?? undefined;
    el.setAttribute("aria-hidden", "true");
    onResize(el, () => {
      this.fit();
    });
  }

  /** The state changed: typeset it now, or soon when `busy`. */
  update(busy: boolean): void {
    const { tex } = this.current();
    const pre = this.prerendered;
    this.prerendered = undefined;
    pre?.remove();
    if (pre?.dataset.tex === tex) {
      this.el.replaceChildren(...pre.childNodes);
      this.shown = tex;
      this.fit();
      return;
    }
    if (tex === this.shown || this.timer !== undefined) return;
    const wait = busy ? Math.max(0, this.last + INTERVAL_MS - Date.now()) : 0;
    const render = (): void => {
      this.timer = undefined;
      this.last = Date.now();
      const now = this.current();
      this.shown = now.tex;
      void renderTex(this.el, now.tex, true, now.text).then(() => {
        this.fit();
      });
    };
    if (wait === 0) render();
    else this.timer = setTimeout(render, wait);
  }

  private fit(): void {
    const el = this.el;
    if (el.scrollWidth > el.clientWidth + 1) {
      el.tabIndex = 0;
      el.setAttribute("role", "group");
      el.setAttribute("aria-label", "The values as formulas, scrolls sideways");
      el.removeAttribute("aria-hidden");
    } else {
      el.removeAttribute("tabindex");
      el.removeAttribute("role");
      el.removeAttribute("aria-label");
      el.setAttribute("aria-hidden", "true");
    }
  }
}

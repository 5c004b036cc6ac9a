/**
 * Which key does what in presentation mode, as a pure function of the key, the kind of
 * element that has focus and the mode, so that every rule can be tested without a browser.
 */

/**
 * What has focus. `text`: a field that takes typing (input, textarea, contenteditable);
 * `range`: a slider; `control`: a button, select, checkbox…, which uses space or arrows;
 * `widget`: inside an element that keeps the arrow keys; `other`: the page itself or a link.
 */
export type TargetKind = "text" | "range" | "control" | "widget" | "other";

export interface KeyState {
  readonly presenting: boolean;
  readonly blanked: boolean;
}

export interface Modifiers {
  readonly ctrl?: boolean;
  readonly meta?: boolean;
  readonly alt?: boolean;
}

export type KeyAction =
  | "next"
  | "prev"
  | "enter"
  | "leave"
  | "fullscreen"
  | "blank"
  | "unblank"
  | "presenter"
  | "qr"
  | "overview"
  | "none";

const FORWARD = new Set(["ArrowRight", " ", "Spacebar"]);
const BACK = new Set(["ArrowLeft"]);

export function decideKey(key: string, target: TargetKind, state: KeyState, mods: Modifiers = {}): KeyAction {
  // Ctrl/⌘/Alt combinations are the browser's and the screen reader's, never ours.
  if (mods.ctrl === true || mods.meta === true || mods.alt === true) return "none";
  const letter = key.length === 1 ? key.toLowerCase() : "";
  const typing = target === "text";

  if (!state.presenting) return letter === "p" && !typing ? "enter" : "none";

  if (key === "Escape") return state.blanked ? "unblank" : "leave";

  // PageUp/PageDown come from presentation clickers: they must work whatever has focus,
  // even a slider that would otherwise take them as big steps.
  const pager = key === "PageDown" ? "next" : key === "PageUp" ? "prev" : undefined;
  // Arrows and space belong to a focused control or widget; on the page they navigate.
  const free = target === "other";
  const arrow = free && FORWARD.has(key) ? "next" : free && BACK.has(key) ? "prev" : undefined;
  const move = pager ?? arrow;
  if (move) return state.blanked ? "unblank" : move;

  if (typing || letter === "") return "none";
  if (letter === "f") return "fullscreen";
  if (letter === "b" || letter === ".") return state.blanked ? "unblank" : "blank";
  if (letter === "s") return "presenter";
  // The toolbar (and its QR code button) is hidden while presenting: the lecturer shows the
  // current slide's link to the room with a key.
  if (letter === "q") return state.blanked ? "unblank" : "qr";
  // O, as in reveal.js: every slide of the lesson in a grid.
  if (letter === "o") return state.blanked ? "unblank" : "overview";
  return "none";
}

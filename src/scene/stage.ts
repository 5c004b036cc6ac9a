/**
 * The focusable element a 3D widget draws in and takes its input on, and the
 * leave-and-return lifecycle of its SceneView: what every 3D widget did the same way.
 * The widget keeps what differs — what a press grabs, what a move does — in the handlers.
 */
import "./stage.css";

/** What a widget remembers while a drag lasts; `pointer` ties it to the pointer that began it. */
export interface StageDrag {
  readonly pointer: number;
}

export interface StageOptions<D extends StageDrag> {
  /** The stage's accessible name: role=application, so a screen reader says what the keys act on. */
  readonly label: string;
  /** The words over a resting stage on a touch screen ("Tap to turn", from the kit's strings). */
  readonly hint: string;
  readonly key?: (e: KeyboardEvent) => void;
  /** A press: the drag it begins, or undefined to let it pass (nothing to grab, no picture yet). */
  readonly press: (e: PointerEvent) => D | undefined;
  /** A move of the pointer that began `drag`. */
  readonly move: (e: PointerEvent, drag: D) => void;
  /** The drag is over: released, cancelled, or the capture lost. */
  readonly end?: (drag: D) => void;
}

export interface StageInput<D extends StageDrag> {
  /** The drag under way, if any. */
  readonly drag: D | undefined;
}

/**
 * On a touch screen a stage rests until the reader chooses it, as an embedded map does: a
 * resting stage lets a one-finger vertical swipe scroll the page (touch-action: pan-y, in
 * stage.css) and shows a hint; a tap, or a second finger, makes it active (touch-action:
 * none, drags turn and grab as with a mouse); a press elsewhere or the focus leaving puts it
 * back to rest. Mouse, pen and keyboard never meet the resting state: only a touch does, and
 * only where the primary pointer is coarse (a touch laptop with a mouse keeps today's stage).
 */
export type TouchMode = "resting" | "active";

/** What moves a stage between resting and active. */
export type TouchCue =
  /** A short press that did not move: the reader chose this view. */
  | "tap"
  /** A second finger on the stage: a two-finger gesture is meant for the view, never the page. */
  | "second-finger"
  /** A press somewhere else on the page (which is also how a scroll elsewhere begins). */
  | "press-elsewhere"
  /** The focus went out of the stage. */
  | "focus-left"
  /** The primary pointer became coarse (a phone, a tablet, an emulated one). */
  | "coarse"
  /** The primary pointer became fine: the stage behaves as it always did. */
  | "fine";

export function nextTouchMode(mode: TouchMode, cue: TouchCue, coarse: boolean): TouchMode {
  if (!coarse || cue === "fine") return "active";
  switch (cue) {
    case "tap":
    case "second-finger":
      return "active";
    case "press-elsewhere":
    case "focus-left":
    case "coarse":
      return "resting";
  }
  return mode;
}

/** How far (CSS px) a finger may wander and how long (ms) it may stay for its press to be a tap. */
export const TAP_SLOP = 10;
export const TAP_MS = 600;

export interface TouchPoint {
  readonly x: number;
  readonly y: number;
  /** A timestamp in ms (the event's timeStamp). */
  readonly t: number;
}

/** Whether a press from `down` to `up` is a tap: short, and the finger stayed put. */
export function isTap(down: TouchPoint, up: TouchPoint): boolean {
  return Math.hypot(up.x - down.x, up.y - down.y) <= TAP_SLOP && up.t - down.t <= TAP_MS;
}

/** The media query that decides whether stages rest: the primary pointer, as stage.css reads it. */
export const COARSE_POINTER = "(pointer: coarse)";

/**
 * Makes `element` the keyboard- and pointer-driven stage. A mouse acts with its main button
 * only (a right-click keeps its menu); the pointer is captured, so a drag that leaves the
 * canvas keeps following, and the press's default (text selection, scrolling) is held back.
 * A touch on a resting stage (see TouchMode) begins no drag: it scrolls, or taps it awake.
 */
export function wireStage<D extends StageDrag>(
  element: HTMLElement,
  options: StageOptions<D>,
): StageInput<D> {
  let drag: D | undefined;
  element.tabIndex = 0;
  element.setAttribute("role", "application");
  element.setAttribute("aria-label", options.label);
  const { key } = options;
  if (key) element.addEventListener("keydown", key);

  const media = typeof matchMedia === "function" ? matchMedia(COARSE_POINTER) : undefined;
  const hint = element.ownerDocument.createElement("span");
  hint.className = "scene-hint";
  // What it says is for a finger: a screen reader's user meets the stage by its name and keys.
  hint.setAttribute("aria-hidden", "true");
  hint.textContent = options.hint;
  let mode: TouchMode = "active";
  const cue = (c: TouchCue): void => {
    mode = nextTouchMode(mode, c, media?.matches ?? false);
    element.dataset.touch = mode;
    hint.hidden = mode !== "resting";
    // Last in the stage, so that it floats over the canvas and the labels the widget put there.
    if (mode === "resting" && hint.parentElement !== element) element.append(hint);
  };
  cue(media?.matches ? "coarse" : "fine");
  media?.addEventListener("change", () => {
    cue(media.matches ? "coarse" : "fine");
  });

  /** A finger down on a resting stage: a tap, if it comes up soon where it went down. */
  let pending: (TouchPoint & { readonly pointer: number }) | undefined;
  /** From a second finger until every finger is up: the page must not scroll under them. */
  let holding = false;

  const begin = (e: PointerEvent): void => {
    const started = options.press(e);
    if (!started) return;
    drag = started;
    try {
      element.setPointerCapture(e.pointerId);
    } catch {
      // A pointer that is already gone: the drag simply ends with it.
    }
    e.preventDefault();
  };

  element.addEventListener("pointerdown", (e) => {
    if (e.pointerType === "mouse" && e.button !== 0) return;
    if (e.pointerType === "touch" && mode === "resting") {
      if (pending === undefined || pending.pointer === e.pointerId) {
        pending = { pointer: e.pointerId, x: e.clientX, y: e.clientY, t: e.timeStamp };
        return;
      }
      // Two fingers: the view is meant. This finger's drag turns or grabs at once.
      pending = undefined;
      holding = true;
      cue("second-finger");
    }
    begin(e);
  });
  element.addEventListener("pointermove", (e) => {
    if (drag?.pointer === e.pointerId) options.move(e, drag);
  });
  const end = (e: PointerEvent): void => {
    if (drag?.pointer !== e.pointerId) return;
    const ended = drag;
    drag = undefined;
    options.end?.(ended);
  };
  element.addEventListener("pointerup", (e) => {
    if (pending?.pointer === e.pointerId) {
      const down = pending;
      pending = undefined;
      if (isTap(down, { x: e.clientX, y: e.clientY, t: e.timeStamp })) cue("tap");
    }
    end(e);
  });
  element.addEventListener("pointercancel", (e) => {
    // The browser took the finger for a scroll: the swipe was the page's.
    if (pending?.pointer === e.pointerId) pending = undefined;
    end(e);
  });
  // Capture also goes when the element is hidden or removed mid-drag: no drag is left dangling.
  element.addEventListener("lostpointercapture", end);

  // touch-action is read when the first finger lands (pan-y on a resting stage): a second
  // finger cannot change it for the gesture under way, so the scroll is held back here.
  // Pointer events alone cannot cancel a scroll; only a touch event's preventDefault can.
  const hold = (e: TouchEvent): void => {
    if (holding && e.cancelable) e.preventDefault();
  };
  element.addEventListener("touchstart", hold, { passive: false });
  element.addEventListener("touchmove", hold, { passive: false });
  element.addEventListener("touchend", (e) => {
    if (e.touches.length === 0) holding = false;
  });

  const doc = element.ownerDocument;
  doc.addEventListener(
    "pointerdown",
    (e) => {
      if (mode === "active" && e.target instanceof Node && !element.contains(e.target))
        cue("press-elsewhere");
    },
    { capture: true, passive: true },
  );
  element.addEventListener("focusout", (e) => {
    const next = e.relatedTarget;
    if (mode === "active" && !(next instanceof Node && element.contains(next))) cue("focus-left");
  });

  return {
    get drag() {
      return drag;
    },
  };
}

/**
 * Runs `dispose` when `host` has left the page for good. A move in the DOM is a disconnect
 * then a connect in one task, so the check waits a task: a moved widget keeps its WebGL
 * context, one that left frees it (a page may hold only a few). Call from disconnectedCallback;
 * connectedCallback rebuilds what was disposed.
 */
export function disposeWhenGone(host: HTMLElement, dispose: () => void): void {
  setTimeout(() => {
    if (!host.isConnected) dispose();
  }, 0);
}

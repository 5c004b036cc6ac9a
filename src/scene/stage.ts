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
 * Makes `element` the keyboard- and pointer-driven stage. A mouse acts with its main button
 * only (a right-click keeps its menu); the pointer is captured, so a drag that leaves the
 * canvas keeps following, and the press's default (text selection, scrolling) is held back.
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
  element.addEventListener("pointerdown", (e) => {
    if (e.pointerType === "mouse" && e.button !== 0) return;
    const started = options.press(e);
    if (!started) return;
    drag = started;
    try {
      element.setPointerCapture(e.pointerId);
    } catch {
      // A pointer that is already gone: the drag simply ends with it.
    }
    e.preventDefault();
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
  element.addEventListener("pointerup", end);
  element.addEventListener("pointercancel", end);
  // Capture also goes when the element is hidden or removed mid-drag: no drag is left dangling.
  element.addEventListener("lostpointercapture", end);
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

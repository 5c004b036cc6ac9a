// @vitest-environment happy-dom
/**
 * The stage's resting and active states on a touch screen (src/scene/stage.ts): the pure rules,
 * then wireStage driven by pointer events as a finger, a mouse and a pen send them.
 */
import { afterEach, describe, expect, it, vi } from "vitest";
import type { StageDrag } from "../../src/scene/stage";
import { TAP_MS, TAP_SLOP, isTap, nextTouchMode, wireStage } from "../../src/scene/stage";

describe("nextTouchMode", () => {
  it("wakes on a tap or a second finger, and rests on a press elsewhere or the focus leaving", () => {
    expect(nextTouchMode("resting", "tap", true)).toBe("active");
    expect(nextTouchMode("resting", "second-finger", true)).toBe("active");
    expect(nextTouchMode("active", "press-elsewhere", true)).toBe("resting");
    expect(nextTouchMode("active", "focus-left", true)).toBe("resting");
    expect(nextTouchMode("active", "coarse", true)).toBe("resting");
  });

  it("never rests where the primary pointer is fine", () => {
    for (const cue of ["tap", "second-finger", "press-elsewhere", "focus-left", "coarse", "fine"] as const) {
      expect(nextTouchMode("resting", cue, false), cue).toBe("active");
      expect(nextTouchMode("active", cue, false), cue).toBe("active");
    }
    expect(nextTouchMode("resting", "fine", true)).toBe("active");
  });
});

describe("isTap", () => {
  const down = { x: 100, y: 200, t: 1000 };
  it("is a short press that stayed put", () => {
    expect(isTap(down, { x: 103, y: 204, t: 1100 })).toBe(true);
    expect(isTap(down, { x: 100 + TAP_SLOP, y: 200, t: 1000 + TAP_MS })).toBe(true);
  });
  it("is not a swipe, nor a long press", () => {
    expect(isTap(down, { x: 100, y: 200 - TAP_SLOP - 1, t: 1100 })).toBe(false);
    expect(isTap(down, { x: 100, y: 200, t: 1000 + TAP_MS + 1 })).toBe(false);
  });
});

function pointerAt(coarse: boolean): void {
  vi.stubGlobal("matchMedia", (query: string) => ({
    matches: coarse && query.includes("pointer: coarse"),
    media: query,
    addEventListener: () => undefined,
    removeEventListener: () => undefined,
  }));
}

interface Drag extends StageDrag {
  readonly x: number;
}

function stage(): { element: HTMLElement; presses: number[]; moves: number[]; drag: () => Drag | undefined } {
  const element = document.createElement("div");
  document.body.append(element);
  const presses: number[] = [];
  const moves: number[] = [];
  const input = wireStage<Drag>(element, {
    label: "A view",
    hint: "Tap to turn",
    press: (e) => {
      presses.push(e.clientX);
      return { pointer: e.pointerId, x: e.clientX };
    },
    move: (e) => {
      moves.push(e.clientX);
    },
  });
  return { element, presses, moves, drag: () => input.drag };
}

function send(
  target: EventTarget,
  type: string,
  init: { pointerId?: number; pointerType?: string; x?: number; y?: number; button?: number },
): void {
  target.dispatchEvent(
    new PointerEvent(type, {
      bubbles: true,
      pointerId: init.pointerId ?? 1,
      pointerType: init.pointerType ?? "touch",
      clientX: init.x ?? 10,
      clientY: init.y ?? 10,
      button: init.button ?? 0,
    }),
  );
}

function hint(element: HTMLElement): HTMLElement | null {
  return element.querySelector<HTMLElement>(".scene-hint");
}

afterEach(() => {
  vi.unstubAllGlobals();
  document.body.replaceChildren();
});

describe("wireStage on a touch screen", () => {
  it("rests at first: the hint shows, a finger begins no drag, and a tap wakes it", () => {
    pointerAt(true);
    const s = stage();
    expect(s.element.dataset.touch).toBe("resting");
    expect(hint(s.element)?.hidden).toBe(false);
    expect(hint(s.element)?.textContent).toBe("Tap to turn");
    expect(hint(s.element)?.getAttribute("aria-hidden")).toBe("true");
    send(s.element, "pointerdown", { x: 10 });
    send(s.element, "pointermove", { x: 15 });
    expect(s.presses).toEqual([]);
    expect(s.moves).toEqual([]);
    send(s.element, "pointerup", { x: 12 });
    expect(s.element.dataset.touch).toBe("active");
    expect(hint(s.element)?.hidden).toBe(true);
    // Now a finger drags as a mouse does.
    send(s.element, "pointerdown", { pointerId: 2, x: 20 });
    send(s.element, "pointermove", { pointerId: 2, x: 40 });
    expect(s.presses).toEqual([20]);
    expect(s.moves).toEqual([40]);
  });

  it("stays resting after a swipe the browser took for a scroll (pointercancel), or one that moved", () => {
    pointerAt(true);
    const s = stage();
    send(s.element, "pointerdown", { y: 300 });
    send(s.element, "pointercancel", { y: 290 });
    expect(s.element.dataset.touch).toBe("resting");
    send(s.element, "pointerdown", { x: 10 });
    send(s.element, "pointerup", { x: 10 + TAP_SLOP + 5 });
    expect(s.element.dataset.touch).toBe("resting");
    expect(s.presses).toEqual([]);
  });

  it("wakes at once for a second finger, whose drag begins with it", () => {
    pointerAt(true);
    const s = stage();
    send(s.element, "pointerdown", { pointerId: 1, x: 10 });
    send(s.element, "pointerdown", { pointerId: 2, x: 60 });
    expect(s.element.dataset.touch).toBe("active");
    expect(s.presses).toEqual([60]);
    expect(s.drag()?.pointer).toBe(2);
  });

  it("goes back to rest on a press elsewhere, and when the focus leaves", () => {
    pointerAt(true);
    const s = stage();
    const elsewhere = document.createElement("p");
    const button = document.createElement("button");
    document.body.append(elsewhere, button);
    send(s.element, "pointerdown", {});
    send(s.element, "pointerup", {});
    expect(s.element.dataset.touch).toBe("active");
    send(elsewhere, "pointerdown", {});
    expect(s.element.dataset.touch).toBe("resting");
    expect(hint(s.element)?.hidden).toBe(false);

    send(s.element, "pointerdown", {});
    send(s.element, "pointerup", {});
    s.element.focus();
    button.focus();
    expect(s.element.dataset.touch).toBe("resting");
  });

  it("lets a mouse and a pen drag at once, resting or not", () => {
    pointerAt(true);
    const s = stage();
    send(s.element, "pointerdown", { pointerType: "mouse", x: 5 });
    send(s.element, "pointerup", { pointerType: "mouse", x: 5 });
    send(s.element, "pointerdown", { pointerType: "pen", pointerId: 3, x: 7 });
    expect(s.presses).toEqual([5, 7]);
    expect(s.element.dataset.touch).toBe("resting");
  });
});

describe("wireStage with a fine pointer", () => {
  it("is active from the start, shows no hint, and a finger drags at once as before", () => {
    pointerAt(false);
    const s = stage();
    expect(s.element.dataset.touch).toBe("active");
    expect(hint(s.element)).toBeNull();
    send(s.element, "pointerdown", { x: 30 });
    expect(s.presses).toEqual([30]);
    const elsewhere = document.createElement("p");
    document.body.append(elsewhere);
    send(elsewhere, "pointerdown", {});
    expect(s.element.dataset.touch).toBe("active");
  });

  it("still takes only the main mouse button", () => {
    pointerAt(false);
    const s = stage();
    send(s.element, "pointerdown", { pointerType: "mouse", button: 2 });
    expect(s.presses).toEqual([]);
  });
});

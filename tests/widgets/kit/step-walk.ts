/**
 * What every widget with presentation steps must do, checked the same way for each: its
 * stepPosition() agrees with step(), and it tells the page (a bubbling "widget-step") each
 * time that position moves. Used by tests/widgets/<widget>/steps.test.ts under happy-dom.
 */
import { expect } from "vitest";
import type { StepPosition } from "../../../src/widgets/base";
import { WidgetElement } from "../../../src/widgets/base";

let made = 0;

function isWidget(e: Element): e is WidgetElement {
  return e instanceof WidgetElement;
}

/**
 * A widget of `tag` with `attrs`, put in the page (which upgrades and sets it up). Each gets
 * an id of its own: a widget writes its state to the URL, and the next one must not read it.
 */
export function place(tag: string, attrs: Readonly<Record<string, string>> = {}): WidgetElement {
  const w = document.createElement(tag);
  if (!isWidget(w)) throw new Error(`<${tag}> is not a widget`);
  w.id = `${tag}-${++made}`;
  for (const [name, value] of Object.entries(attrs)) w.setAttribute(name, value);
  document.body.append(w);
  return w;
}

/** Counts the "widget-step" events that reach the page. */
export function stepEvents(): { readonly count: number; stop(): void } {
  let count = 0;
  const heard = (): void => {
    count++;
  };
  document.addEventListener("widget-step", heard);
  return {
    get count() {
      return count;
    },
    stop() {
      document.removeEventListener("widget-step", heard);
    },
  };
}

/**
 * From the first stop, step(1) until it says no, then step(-1) until it says no: the
 * position must run 0, 1, …, of and back, each step heard once by the page. Returns `of`.
 */
export function walk(w: WidgetElement): number {
  const start = w.stepPosition();
  expect(start?.at).toBe(0);
  const of = start?.of ?? 0;
  expect(of).toBeGreaterThan(0);
  const events = stepEvents();
  const seen: StepPosition[] = [];
  while (w.step(1)) {
    const p = w.stepPosition();
    if (p) seen.push(p);
    expect(seen.length).toBeLessThanOrEqual(of);
  }
  expect(seen).toEqual(Array.from({ length: of }, (_, i) => ({ at: i + 1, of })));
  expect(w.stepPosition()).toEqual({ at: of, of });
  const back: StepPosition[] = [];
  while (w.step(-1)) {
    const p = w.stepPosition();
    if (p) back.push(p);
    expect(back.length).toBeLessThanOrEqual(of);
  }
  expect(back).toEqual(Array.from({ length: of }, (_, i) => ({ at: of - 1 - i, of })));
  expect(w.stepPosition()).toEqual({ at: 0, of });
  expect(events.count).toBe(2 * of);
  events.stop();
  return of;
}

/**
 * The contract from wherever `make()` leaves a widget (between stops, say): step(1) is
 * taken iff at < of and then lands on at + 1; step(-1) iff at > 0 and lands on at − 1;
 * a widget with no position takes neither.
 */
export function keepsContract(make: () => WidgetElement): StepPosition | undefined {
  const w = make();
  const p = w.stepPosition();
  if (p === undefined) {
    expect(w.step(1)).toBe(false);
    expect(w.step(-1)).toBe(false);
    w.remove();
    return undefined;
  }
  expect(p.at).toBeGreaterThanOrEqual(0);
  expect(p.at).toBeLessThanOrEqual(p.of);
  expect(Number.isInteger(p.at)).toBe(true);
  const forward = w.step(1);
  expect(forward).toBe(p.at < p.of);
  expect(w.stepPosition()).toEqual(forward ? { at: p.at + 1, of: p.of } : p);
  w.remove();
  const v = make();
  expect(v.stepPosition()).toEqual(p);
  const backward = v.step(-1);
  expect(backward).toBe(p.at > 0);
  expect(v.stepPosition()).toEqual(backward ? { at: p.at - 1, of: p.of } : p);
  v.remove();
  return p;
}

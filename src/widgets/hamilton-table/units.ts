/**
 * The four units 1, i, j, k of Hamilton's table: their products (from src/math/quat.ts, not
 * typed here), the rule each product follows in the words of the slides, and how the keys
 * step through the 4 × 4 grid of them. Pure, so that it is tested without a page.
 */
import { mul, quat } from "../../math/quat";
import type { Quat } from "../../math/quat";
import { MINUS } from "../kit/format";

export const UNITS = ["1", "i", "j", "k"] as const;
export type Unit = (typeof UNITS)[number];

const AS_QUAT: Record<Unit, Quat> = {
  "1": quat(1, 0, 0, 0),
  i: quat(0, 1, 0, 0),
  j: quat(0, 0, 1, 0),
  k: quat(0, 0, 0, 1),
};

export function isUnit(v: string): v is Unit {
  return (UNITS as readonly string[]).includes(v);
}

/** `v` when it names a unit, else `fallback`: the state's text is a unit unless forced. */
export function asUnit(v: string, fallback: Unit): Unit {
  return isUnit(v) ? v : fallback;
}

/** A product of two units is ± a unit; its name, e.g. "−k". */
export function unitName(q: Quat): string {
  const parts: [number, string][] = [
    [q.w, "1"],
    [q.x, "i"],
    [q.y, "j"],
    [q.z, "k"],
  ];
  const found = parts.find(([c]) => c !== 0);
  if (!found) return "0";
  const [c, name] = found;
  return c < 0 ? `${MINUS}${name}` : name;
}

export function product(a: Unit, b: Unit): string {
  return unitName(mul(AS_QUAT[a], AS_QUAT[b]));
}

/** Why a × b is what it is, in the words of the slides. */
export function ruleFor(a: Unit, b: Unit): string {
  if (a === "1" || b === "1") return "1 is the identity: 1x = x1 = x.";
  if (a === b) return "i² = j² = k² = −1.";
  const cycle = "ijk";
  const forward = cycle[(cycle.indexOf(a) + 1) % 3] === b;
  return forward
    ? "Forward in the cycle i → j → k → i gives the third unit: ij = k, jk = i, ki = j."
    : "Backward in the cycle gives minus the third unit: ji = −k, kj = −i, ik = −j.";
}

/** How a product is spoken: "−k" as "minus k", so a screen reader does not drop the sign. */
export function spoken(name: string): string {
  return name.startsWith(MINUS) ? `minus ${name.slice(1)}` : name;
}

/** A cell of the grid: its row and column index, 0 (the unit 1) to 3 (k). */
export interface Cell {
  readonly r: number;
  readonly c: number;
}

const LAST = UNITS.length - 1;
const clamp = (n: number): number => Math.max(0, Math.min(LAST, n));

/** Where each key (without Ctrl) goes from a cell: the arrows one step, Home and End to the row's ends. */
const MOVES: ReadonlyMap<string, (at: Cell) => Cell> = new Map([
  ["ArrowUp", ({ r, c }: Cell) => ({ r: clamp(r - 1), c })],
  ["ArrowDown", ({ r, c }: Cell) => ({ r: clamp(r + 1), c })],
  ["ArrowLeft", ({ r, c }: Cell) => ({ r, c: clamp(c - 1) })],
  ["ArrowRight", ({ r, c }: Cell) => ({ r, c: clamp(c + 1) })],
  ["Home", ({ r }: Cell) => ({ r, c: 0 })],
  ["End", ({ r }: Cell) => ({ r, c: LAST })],
]);

/**
 * The cell a key goes to from `at`, or undefined when the grid does not take the key (it is
 * then left to the page). As in an ARIA grid, Ctrl+Home is the first cell (1 × 1) and
 * Ctrl+End the last (k × k); Alt and Meta combinations are the browser's.
 */
export function nextCell(
  key: string,
  mods: { readonly ctrl: boolean; readonly alt: boolean; readonly meta: boolean },
  at: Cell,
): Cell | undefined {
  if (mods.alt || mods.meta) return undefined;
  if (mods.ctrl) {
    if (key === "Home") return { r: 0, c: 0 };
    if (key === "End") return { r: LAST, c: LAST };
    return undefined;
  }
  return MOVES.get(key)?.(at);
}

/**
 * How the checked exercises read a quaternion typed in the active convention's component
 * order. Pure, no DOM: the checkers get the order as an argument, so that a test can judge an
 * answer in three.js's or Unity's order without a page.
 *
 * Four listed numbers are read in the convention's order, (w, x, y, z) or (x, y, z, w); a sum
 * w + xi + yj + zk names each part and is read as written in either (as kit/convention's
 * parseQuatIn). Whatever was typed, the checker then compares (w, x, y, z) lists, so its right
 * answers and mistakes are computed once, and only the order mistake depends on the order.
 */
import type { TypedNumber } from "../math/answer";
import { readQuat } from "../math/answer";
import type { ComponentOrder } from "../math/convention";
import { parseQuatSyntax } from "../math/parse";

/** Whether the text lists four numbers (read in the convention's order) rather than writing one sum. */
export function listsFour(text: string): boolean {
  return parseQuatSyntax(text).length === 4;
}

/** Four items listed in `order`, as (w, x, y, z). */
export function toWxyz<T>(items: readonly T[], order: ComponentOrder): T[] {
  if (order === "wxyz" || items.length !== 4) return [...items];
  const [x, y, z, w] = items as [T, T, T, T];
  return [w, x, y, z];
}

/** Four items in (w, x, y, z), listed in `order`. */
export function fromWxyz<T>(items: readonly T[], order: ComponentOrder): T[] {
  if (order === "wxyz" || items.length !== 4) return [...items];
  const [w, x, y, z] = items as [T, T, T, T];
  return [x, y, z, w];
}

/**
 * A typed quaternion as (w, x, y, z), each with its precision; the listed numbers read in
 * `order`. Throws parse.ts's errors, with their positions in the text as typed.
 */
export function readQuatIn(text: string, order: ComponentOrder): TypedNumber[] {
  const typed = readQuat(text);
  return order === "xyzw" && listsFour(text) ? toWxyz(typed, order) : typed;
}

/** Values read off the listed text (trigInDegrees' components, in the typed order), as (w, x, y, z). */
export function listedIn(values: readonly number[], text: string, order: ComponentOrder): number[] {
  return order === "xyzw" && listsFour(text) ? toWxyz(values, order) : [...values];
}

/**
 * The order mistake: q = (w, x, y, z) listed in the other order and read in this one. Where w
 * comes first, (x, y, z, w) typed reads as (w, x, y, z) = (x, y, z, w); where w comes last (three.js,
 * Unity, ROS), w typed first reads as (w, x, y, z) = (z, w, x, y).
 */
export function misordered(q: readonly number[], order: ComponentOrder): number[] {
  const other: ComponentOrder = order === "wxyz" ? "xyzw" : "wxyz";
  return toWxyz(fromWxyz(q, other), order);
}

/** The other component order: the one whose listing is the order mistake. */
export function otherOrder(order: ComponentOrder): ComponentOrder {
  return order === "wxyz" ? "xyzw" : "wxyz";
}

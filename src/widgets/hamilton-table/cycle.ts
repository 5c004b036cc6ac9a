/**
 * The cyclic diagram i → j → k → i beside Hamilton's table: which way the chosen row ×
 * column goes around it, and the geometry of the drawing (an SVG in user units). Pure, so
 * that the meaning can be tested without a page.
 */
import { RAD_PER_DEG } from "../kit/format";

export type CycleUnit = "i" | "j" | "k";
export const CYCLE: readonly CycleUnit[] = ["i", "j", "k"];

export type Direction =
  /** Two different units, in the cycle's order: ij = k, jk = i, ki = j. */
  | { readonly kind: "with"; readonly from: CycleUnit; readonly to: CycleUnit; readonly third: CycleUnit }
  /** Two different units against it: ji = −k, kj = −i, ik = −j. */
  | { readonly kind: "against"; readonly from: CycleUnit; readonly to: CycleUnit; readonly third: CycleUnit }
  /** A unit times itself: −1, no step around the cycle. */
  | { readonly kind: "square"; readonly unit: CycleUnit }
  /** 1 is a factor: the identity, off the cycle. */
  | { readonly kind: "identity" };

function isCycleUnit(u: string): u is CycleUnit {
  return (CYCLE as readonly string[]).includes(u);
}

export function direction(row: string, col: string): Direction {
  if (!isCycleUnit(row) || !isCycleUnit(col)) return { kind: "identity" };
  if (row === col) return { kind: "square", unit: row };
  const at = CYCLE.indexOf(row);
  const third = CYCLE.find((u) => u !== row && u !== col) ?? "k";
  const forward = CYCLE[(at + 1) % 3] === col;
  return { kind: forward ? "with" : "against", from: row, to: col, third };
}

/** What the diagram shows, in one sentence: the text for the eye and for screen readers alike. */
export function cycleText(row: string, col: string): string {
  const d = direction(row, col);
  switch (d.kind) {
    case "with":
      return `${d.from} then ${d.to} goes with the arrows of the cycle i → j → k → i, so ${d.from}${d.to} = +${d.third}.`;
    case "against":
      return `${d.from} then ${d.to} goes against the arrows of the cycle i → j → k → i, so ${d.from}${d.to} = −${d.third}: swap the factors and the sign flips, ${d.to}${d.from} = +${d.third}.`;
    case "square":
      return `${d.unit} times itself takes no step around the cycle: ${d.unit}² = −1.`;
    case "identity":
      return "1 is not on the cycle: it is the identity, 1x = x1 = x. Choose two of i, j, k to see the cycle at work.";
  }
}

/* ---------------------------------------------------------------- geometry */

/** The circle the units sit on, and the radius of each unit's disc, in SVG user units. */
export const RADIUS = 42;
export const NODE_RADIUS = 13;
/** The highlighted path against the cycle runs inside the circle, so both arrows stay visible. */
export const INNER_RADIUS = 27;

/** i at the top, then clockwise on screen (y grows downwards): the cycle's own direction. */
export function angleOf(u: CycleUnit): number {
  return (-90 + 120 * CYCLE.indexOf(u)) * RAD_PER_DEG;
}

export interface Point {
  readonly x: number;
  readonly y: number;
}

function at(r: number, angle: number): Point {
  return { x: r * Math.cos(angle), y: r * Math.sin(angle) };
}

export function nodeCenter(u: CycleUnit): Point {
  return at(RADIUS, angleOf(u));
}

const f = (n: number): string => String(Math.round(n * 100) / 100);

/**
 * An arc from unit `from` to unit `to` on a circle of radius `r`, clockwise (with the cycle)
 * or anticlockwise, stopping short of the two discs; and an arrowhead at its end.
 */
export function arc(
  from: CycleUnit,
  to: CycleUnit,
  r: number,
  clockwise: boolean,
): { readonly path: string; readonly head: string } {
  // The angle the disc covers as seen from the centre, plus a little air.
  const gap = (NODE_RADIUS + 3) / RADIUS + (r < RADIUS ? 0.1 : 0);
  const a0 = angleOf(from) + (clockwise ? gap : -gap);
  let a1 = angleOf(to) + (clockwise ? -gap : gap);
  if (clockwise && a1 < a0) a1 += 2 * Math.PI;
  if (!clockwise && a1 > a0) a1 -= 2 * Math.PI;
  const start = at(r, a0);
  const end = at(r, a1);
  const path = `M ${f(start.x)} ${f(start.y)} A ${f(r)} ${f(r)} 0 0 ${clockwise ? 1 : 0} ${f(end.x)} ${f(end.y)}`;
  // The tangent at the end, pointing the way of travel.
  const t = clockwise ? a1 + Math.PI / 2 : a1 - Math.PI / 2;
  const dir = { x: Math.cos(t), y: Math.sin(t) };
  const normal = { x: -dir.y, y: dir.x };
  const size = 6;
  const tip = { x: end.x + dir.x * 2, y: end.y + dir.y * 2 };
  const back = { x: tip.x - dir.x * size, y: tip.y - dir.y * size };
  const left = { x: back.x + normal.x * size * 0.6, y: back.y + normal.y * size * 0.6 };
  const right = { x: back.x - normal.x * size * 0.6, y: back.y - normal.y * size * 0.6 };
  const head = `${f(tip.x)},${f(tip.y)} ${f(left.x)},${f(left.y)} ${f(right.x)},${f(right.y)}`;
  return { path, head };
}

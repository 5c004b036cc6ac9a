/**
 * Where <slerp-sphere> puts things: the viewports of its one canvas, the sizes in scene units,
 * the starting view and the preset pairs. Pure, so that the e2e tests find each view on the
 * screen from the same numbers the widget draws with.
 */
import type { Method } from "../../math/interp-series";
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { X_AXIS, Y_AXIS, Z_AXIS } from "../../math/vec3";
import type { StepPosition } from "../base";
import { RAD_PER_DEG } from "../kit/format";
import { positionAmong, stopFrom } from "../kit/steps";

export type ViewMode = "side" | "overlay";

/** The turned vector whose tip draws the paths: the aeroplane's nose (+Z, src/scene/aeroplane.ts). */
export const TIP_VECTOR: Vec3 = Z_AXIS;

/** The four small views, row by row from the top left: the lesson's order. */
export const SIDE_ORDER: readonly Method[] = ["lerp", "nlerp", "slerp", "fast"];

/**
 * In the overlay, each path runs in its own lane at this multiple of its true radius, so that
 * none hides another where they coincide (and with q v q⁻¹ all four lie on one curve): the
 * ticks of the four can then be compared side by side, like rulers. lerp keeps its true radius.
 */
export const LANE: Readonly<Record<Method, number>> = { lerp: 1, nlerp: 1.07, slerp: 1.14, fast: 1.21 };

/** Half the height the camera sees: the unit sphere, the outermost lane and a margin. */
export function halfHeight(mode: ViewMode): number {
  return mode === "side" ? 1.18 : 1.36;
}

/** The arcball's sphere: the unit sphere itself, so that a drag across it is a half turn. */
export const ARCBALL_RADIUS = 1;

/**
 * A three-quarter look from above and the right: the lesson's turns about x then draw their
 * paths as open ellipses, neither edge on nor on the sphere's outline.
 */
export const START_VIEW: Quat = mul(
  fromAxisAngle(X_AXIS, 24 * RAD_PER_DEG),
  fromAxisAngle(Y_AXIS, -40 * RAD_PER_DEG),
);

/** The aeroplane at the centre, small enough that its nose (at 1.2 of its length) stays inside. */
export const PLANE_SCALE = 0.42;

export interface Cell {
  /** The methods drawn in this viewport. */
  readonly methods: readonly Method[];
  /** CSS pixels from the canvas's top left. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The viewports: a 2 × 2 grid in SIDE_ORDER, or one viewport with all four. */
export function cells(mode: ViewMode, width: number, height: number): Cell[] {
  if (mode === "overlay") return [{ methods: SIDE_ORDER, x: 0, y: 0, width, height }];
  // Whole pixels, so that the scissor boxes tile the canvas without a gap or an overlap.
  const w0 = Math.floor(width / 2);
  const h0 = Math.floor(height / 2);
  return SIDE_ORDER.map((m, i) => {
    const col = i % 2;
    const row = Math.floor(i / 2);
    return {
      methods: [m],
      x: col === 0 ? 0 : w0,
      y: row === 0 ? 0 : h0,
      width: col === 0 ? w0 : width - w0,
      height: row === 0 ? h0 : height - h0,
    };
  });
}

/** The index of the cell under a point (CSS pixels from the canvas's top left), clamped to the canvas. */
export function cellAt(list: readonly Cell[], x: number, y: number): number {
  const i = list.findIndex((c) => x >= c.x && x < c.x + c.width && y >= c.y && y < c.y + c.height);
  if (i >= 0) return i;
  // On the far edge or outside (a drag that left the canvas): the nearest cell.
  let best = 0;
  let bestD = Infinity;
  list.forEach((c, j) => {
    const dx = Math.max(c.x - x, 0, x - (c.x + c.width));
    const dy = Math.max(c.y - y, 0, y - (c.y + c.height));
    if (dx * dx + dy * dy < bestD) {
      bestD = dx * dx + dy * dy;
      best = j;
    }
  });
  return best;
}

/** The camera-plane point (scene units, x right, y up) of a pixel inside a cell. */
export function cellPoint(cell: Cell, mode: ViewMode, x: number, y: number): { x: number; y: number } {
  const scale = cell.height > 0 ? (2 * halfHeight(mode)) / cell.height : 0;
  return {
    x: (x - (cell.x + cell.width / 2)) * scale,
    y: (cell.y + cell.height / 2 - y) * scale,
  };
}

/** The pixel (from the canvas's top left) where a camera-plane point shows in a cell. */
export function cellPixel(cell: Cell, mode: ViewMode, p: { x: number; y: number }): { x: number; y: number } {
  const scale = cell.height / (2 * halfHeight(mode));
  return { x: cell.x + cell.width / 2 + p.x * scale, y: cell.y + cell.height / 2 - p.y * scale };
}

export interface Preset {
  readonly id: string;
  readonly label: string;
  /** As parseQuat reads them, w first: the text goes in the URL as written. */
  readonly p: string;
  readonly q: string;
}

/**
 * The pairs the lesson talks about: its worked examples (a quarter turn about x; the long way
 * with p·q < 0), the half turn where nlerp is worst (α = 90°, p·q = 0), a near pair where
 * all four agree, and no turn at all.
 */
export const PRESETS: readonly Preset[] = [
  { id: "quarter", label: "90° about x", p: "1,0,0,0", q: "(√2/2, √2/2, 0, 0)" },
  { id: "half", label: "180° about y", p: "1,0,0,0", q: "0,0,1,0" },
  { id: "negative", label: "p·q < 0", p: "1,0,0,0", q: "(−√2/2, √2/2, 0, 0)" },
  {
    id: "near",
    label: "A near pair (20°)",
    p: "(cos(30°), 0, sin(30°), 0)",
    q: "(cos(40°), 0, sin(40°), 0)",
  },
  { id: "identity", label: "No turn (p = q = 1)", p: "1,0,0,0", q: "1,0,0,0" },
];

/** The clicker's stops for t. */
export const T_STOPS: readonly number[] = [0, 0.25, 0.5, 0.75, 1];

/** A t that is a stop up to rounding counts as being there. */
const T_SLACK = 1e-9;

/** Where t is in the clicker's steps: the stops it has reached (see kit/steps). */
export function tStepPosition(t: number): StepPosition | undefined {
  return positionAmong(T_STOPS, t, T_SLACK);
}

/** The stop one clicker step from t's position in a direction, or undefined at the end. */
export function nextStop(t: number, direction: 1 | -1): number | undefined {
  return stopFrom(T_STOPS, t, direction, T_SLACK);
}

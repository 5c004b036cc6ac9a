/**
 * What the complex-plane widget computes, without the DOM: the view's coordinates, picking a
 * handle, snapping, the arcs of the arguments, the turned shape and the presentation steps
 * of θ. Pure, so that the unit tests can check the geometry; the words are ./readout. All
 * arithmetic is src/math/complex.ts.
 */
import type { Complex } from "../../math/complex";
import { abs, add, arg, complex, conj, expi, fromPolar, mul } from "../../math/complex";
import type { StepPosition } from "../base";
import { RAD_PER_DEG } from "../kit/format";
import { evenStops, positionAmong, stopFrom } from "../kit/steps";

export type Mode = "product" | "euler" | "rotate" | "scale";
export const MODES: readonly { value: Mode; label: string }[] = [
  { value: "product", label: "z and w: product, sum, conjugate" },
  { value: "euler", label: "Euler's formula: e^(iθ) on the circle" },
  { value: "rotate", label: "A shape times e^(iθ): a rotation" },
  { value: "scale", label: "A shape times z: rotation and scaling" },
];

export function isMode(v: string): v is Mode {
  return MODES.some((m) => m.value === v);
}

export interface PlaneState {
  readonly z: Complex;
  readonly w: Complex;
  /** Degrees, as in the URL and the UI. */
  readonly theta: number;
  readonly snap: boolean;
  readonly mode: Mode;
}

/* ------------------------------------------------------------- the view */

/** The SVG's viewBox is VIEW × VIEW user units, the origin in the middle. */
export const VIEW = 400;
const HALF = VIEW / 2;
/** How far the axes reach, in units of the plane: a few round sizes, so the grid stays readable. */
export const EXTENTS = [1.5, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20] as const;
/** A point this close to the edge (as a share of the extent) would have its label cut off. */
const EDGE_ROOM = 0.85;
/** z and w stay within this modulus: then |zw| ≤ 16 and the largest extent still shows it. */
export const MAX_MODULUS = 4;

export interface ViewPoint {
  readonly x: number;
  readonly y: number;
}

/** The smallest extent that shows every point with room for its label. */
export function fitExtent(points: readonly Complex[]): number {
  const reach = Math.max(0, ...points.map((p) => Math.max(Math.abs(p.re), Math.abs(p.im))));
  return EXTENTS.find((e) => reach <= e * EDGE_ROOM) ?? 20;
}

/** The view's y grows downwards, the imaginary axis upwards. */
export function toView(c: Complex, extent: number): ViewPoint {
  const s = HALF / extent;
  return { x: HALF + c.re * s, y: HALF - c.im * s };
}

export function fromView(p: ViewPoint, extent: number): Complex {
  const s = HALF / extent;
  return complex((p.x - HALF) / s, (HALF - p.y) / s);
}

/** A handle is grabbed from this far (view units, about 2 × 22 px on a phone): a fingertip. */
export const HIT_RADIUS = 30;

/** The handle nearest to `p` within `radius`, or undefined: the nearer wins when two overlap. */
export function pick<N extends string>(
  p: ViewPoint,
  handles: readonly { readonly name: N; readonly at: ViewPoint }[],
  radius = HIT_RADIUS,
): N | undefined {
  let best: N | undefined;
  let bestDistance = radius;
  for (const h of handles) {
    const d = Math.hypot(h.at.x - p.x, h.at.y - p.y);
    if (d <= bestDistance) {
      best = h.name;
      bestDistance = d;
    }
  }
  return best;
}

/* ------------------------------------------------------------- placing a point */

/** Snapping rounds the argument to a multiple of this. */
export const SNAP_ANGLE = 15;
/** …and pulls a modulus this close to 1 onto the unit circle (a quarter of a grid step either side reads as "about 1"). */
export const UNIT_SNAP = 0.2;
/** Without snapping, a dragged point lands on this grid: the readouts then show it exactly. */
export const GRID = 0.01;

function roundTo(v: number, step: number): number {
  // Dividing by the step and back leaves 0.30000000000000004; toFixed-style rounding does not.
  const r = Math.round(v / step) * step;
  return Number(r.toFixed(10)) || 0;
}

export function clampModulus(c: Complex, max = MAX_MODULUS): Complex {
  const r = abs(c);
  return r > max ? fromPolar(max, arg(c)) : c;
}

/** The argument rounded to 15°, and the modulus onto the unit circle when it is near it. 0 stays 0. */
export function snapPoint(c: Complex): Complex {
  const r0 = abs(c);
  if (r0 === 0) return c;
  const r = Math.abs(r0 - 1) < UNIT_SNAP ? 1 : r0;
  const angle = roundTo(arg(c) / RAD_PER_DEG, SNAP_ANGLE) * RAD_PER_DEG;
  const p = fromPolar(r, angle);
  // cos 90° is 6e-17, not 0: a snapped point on an axis should read as on the axis.
  return complex(roundTo(p.re, 1e-12), roundTo(p.im, 1e-12));
}

export function onGrid(c: Complex): Complex {
  return complex(roundTo(c.re, GRID), roundTo(c.im, GRID));
}

/** Where a point asked for ends up: inside the allowed disc, then snapped or on the grid. */
export function place(c: Complex, snap: boolean): Complex {
  const inside = clampModulus(c);
  // On the grid after clamping could land just outside the disc; a hair outside is harmless.
  return snap ? snapPoint(inside) : onGrid(inside);
}

/** Arrow keys: without snapping they move by 0.1 (Shift 0.5); with it, ←/→ turn by 15° (Shift 45°) and ↑/↓ change the modulus by ¼ (Shift 1). */
export function keyStep(c: Complex, key: string, shift: boolean, snap: boolean): Complex | undefined {
  if (!["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"].includes(key)) return undefined;
  if (snap) {
    const r = abs(c);
    if (key === "ArrowLeft" || key === "ArrowRight") {
      const turn = (key === "ArrowRight" ? 1 : -1) * (shift ? 45 : SNAP_ANGLE);
      // A point at 0 has no direction to turn: start it on the unit circle.
      const base = r === 0 ? complex(1, 0) : c;
      return place(mul(base, expi(turn * RAD_PER_DEG)), true);
    }
    const dr = (key === "ArrowUp" ? 1 : -1) * (shift ? 1 : 0.25);
    const next = Math.max(0, roundTo(r + dr, 0.25));
    if (next === 0) return complex(0, 0);
    return place(fromPolar(next, r === 0 ? 0 : arg(c)), true);
  }
  const d = shift ? 0.5 : 0.1;
  const move: Record<string, Complex> = {
    ArrowLeft: complex(-d, 0),
    ArrowRight: complex(d, 0),
    ArrowUp: complex(0, d),
    ArrowDown: complex(0, -d),
  };
  return place(add(c, move[key] ?? complex(0, 0)), false);
}

/* ------------------------------------------------------------- arcs */

export interface Arc {
  /** Where it starts, in radians from the positive real axis. */
  readonly from: number;
  /** How far it turns, in radians, positive counter-clockwise. */
  readonly sweep: number;
}

/**
 * arg z from the real axis, then arg w on from there, and arg zw from the real axis again:
 * the first two end where the third does, up to a whole turn (arg z + arg w = arg zw mod 360°).
 */
export function argumentArcs(z: Complex, w: Complex): { z: Arc; w: Arc; zw: Arc } {
  const az = arg(z);
  return {
    z: { from: 0, sweep: az },
    w: { from: az, sweep: arg(w) },
    zw: { from: 0, sweep: arg(mul(z, w)) },
  };
}

/** An arc around the view's origin as an SVG path, `radius` in view units; "" when there is nothing to draw. */
export function arcPath(arc: Arc, radius: number): string {
  // Below a hundredth of a degree the arc is a dot: draw nothing rather than a speck.
  if (Math.abs(arc.sweep) < 1e-4) return "";
  const at = (a: number): ViewPoint => ({ x: HALF + radius * Math.cos(a), y: HALF - radius * Math.sin(a) });
  const s = at(arc.from);
  const e = at(arc.from + arc.sweep);
  const large = Math.abs(arc.sweep) > Math.PI ? 1 : 0;
  // y points down on screen, so a counter-clockwise turn in the plane is SVG's sweep-flag 0.
  const flag = arc.sweep > 0 ? 0 : 1;
  return `M ${f(s.x)} ${f(s.y)} A ${f(radius)} ${f(radius)} 0 ${large} ${flag} ${f(e.x)} ${f(e.y)}`;
}

function f(v: number): string {
  return String(Number(v.toFixed(2)));
}

/* ------------------------------------------------------------- the shape */

/**
 * A letter F standing beside the origin: it has no mirror symmetry, so a turned F and a
 * mirrored F look different, and a rotation cannot be mistaken for a reflection.
 */
export const SHAPE: readonly Complex[] = [
  [0, 0],
  [0.2, 0],
  [0.2, 0.4],
  [0.5, 0.4],
  [0.5, 0.6],
  [0.2, 0.6],
  [0.2, 0.8],
  [0.6, 0.8],
  [0.6, 1],
  [0, 1],
].map(([re, im]) => complex((re ?? 0) + 0.3, (im ?? 0) + 0.05));

export function transformShape(shape: readonly Complex[], by: Complex): Complex[] {
  return shape.map((p) => mul(by, p));
}

/** The real 2 × 2 matrix of p ↦ by · p (columns: the images of 1 and i), for tests and words. */
export function matrixOf(by: Complex): readonly [readonly [number, number], readonly [number, number]] {
  const one = mul(by, complex(1, 0));
  const i = mul(by, complex(0, 1));
  return [
    [one.re, i.re],
    [one.im, i.im],
  ];
}

export function shapePath(points: readonly Complex[], extent: number): string {
  return `${points
    .map((p, n) => {
      const v = toView(p, extent);
      return `${n === 0 ? "M" : "L"} ${f(v.x)} ${f(v.y)}`;
    })
    .join(" ")} Z`;
}

/* ------------------------------------------------------------- presentation steps */

/** One presentation step moves θ by this much, through one turn (0° to 360°). */
export const THETA_STEP = 30;

/** The clicker's stops for θ: 0°, 30°, … 360°. */
export const THETA_STOPS = evenStops(0, THETA_STEP, 360 / THETA_STEP);

/** A θ a hair off a stop (from a slider or rounding) counts as on it. */
const THETA_SLACK = 1e-9 * THETA_STEP;

/** θ where the slider shows it, on one turn: −90° is where 270° is, the same rotation. */
function onTurn(theta: number): number {
  return theta >= 0 && theta <= 360 ? theta : ((theta % 360) + 360) % 360;
}

/** Where θ is in the clicker's steps: the 30° stops it has reached (see kit/steps). */
export function thetaStepPosition(theta: number): StepPosition | undefined {
  return positionAmong(THETA_STOPS, onTurn(theta), THETA_SLACK);
}

/**
 * The θ after a clicker step: the stop after (or before) the last one θ has reached, within
 * 0°…360°; undefined at the ends, so that the slide moves on.
 */
export function stepTheta(theta: number, direction: 1 | -1): number | undefined {
  return stopFrom(THETA_STOPS, onTurn(theta), direction, THETA_SLACK);
}

export function stateOf(state: PlaneState): {
  zw: Complex;
  sum: Complex;
  conjugate: Complex;
  eitheta: Complex;
} {
  return {
    zw: mul(state.z, state.w),
    sum: add(state.z, state.w),
    conjugate: conj(state.z),
    eitheta: expi(state.theta * RAD_PER_DEG),
  };
}

/**
 * The double-cover demo of <axis-angle sweep>: as θ runs from 0 to 720°, w = cos θ/2 runs
 * from 1 to −1 and back, while the plane has come back to where it started at 360°. This is
 * the geometry of its small plot and the stops of its steps, without the DOM.
 */
import type { StepPosition } from "../base";
import { evenStops, positionAmong, stopFrom } from "../kit/steps";

/** The plot's θ range, in degrees: two full turns of the plane, one full turn of q. */
export const COVER_MAX = 720;
/** The clicker and reduced-motion stops: every quarter turn of the plane. */
export const COVER_STEP = 90;

export interface CoverPlot {
  /** The SVG path of w = cos θ/2 over 0…720°. */
  readonly curve: string;
  /** Where the current θ sits on it (undefined outside 0…720°). */
  readonly marker: { readonly x: number; readonly y: number } | undefined;
  readonly width: number;
  readonly height: number;
  /** x of a θ, for the tick marks. */
  x(deg: number): number;
  /** y of a w, for the tick marks. */
  y(w: number): number;
}

export function coverPlot(angleDeg: number, width = 320, height = 120, pad = 28): CoverPlot {
  const x = (deg: number): number => pad + ((width - 2 * pad) * deg) / COVER_MAX;
  // 10 px above w = 1, room for the θ labels below w = −1.
  const y = (w: number): number => 10 + ((1 - w) / 2) * (height - 34);
  const points: string[] = [];
  for (let deg = 0; deg <= COVER_MAX; deg += 5) {
    const w = Math.cos((deg * Math.PI) / 360);
    points.push(`${points.length === 0 ? "M" : "L"}${x(deg).toFixed(1)} ${y(w).toFixed(1)}`);
  }
  const inside = angleDeg >= 0 && angleDeg <= COVER_MAX;
  return {
    curve: points.join(" "),
    marker: inside ? { x: x(angleDeg), y: y(Math.cos((angleDeg * Math.PI) / 360)) } : undefined,
    width,
    height,
    x,
    y,
  };
}

/** The clicker's stops: 0°, 90°, … 720°. */
export const COVER_STOPS = evenStops(0, COVER_STEP, COVER_MAX / COVER_STEP);

/** An angle a hair off a stop (typed, or rounded) counts as on it. */
const COVER_SLACK = 1e-9 * COVER_STEP;

/** θ on the demo's 0…720°: q = (cos θ/2, sin θ/2 · axis) repeats every 720°, so −90° is where 630° is. */
function onCover(angleDeg: number): number {
  return angleDeg >= 0 && angleDeg <= COVER_MAX ? angleDeg : ((angleDeg % COVER_MAX) + COVER_MAX) % COVER_MAX;
}

/** Where θ is in the demo's clicker steps: the quarter turns it has reached (see kit/steps). */
export function coverStepPosition(angleDeg: number): StepPosition | undefined {
  return positionAmong(COVER_STOPS, onCover(angleDeg), COVER_SLACK);
}

/** The next stop from θ in direction dir (one step from its position), or undefined past the ends of 0…720°. */
export function coverStep(angleDeg: number, dir: 1 | -1): number | undefined {
  return stopFrom(COVER_STOPS, onCover(angleDeg), dir, COVER_SLACK);
}

/** What the demo says about θ: where the plane is, and where q is. */
export function coverSentence(angleDeg: number): string {
  const turns = angleDeg / 360;
  if (Math.abs(angleDeg) < 1e-9) return "θ = 0°: q = 1, the plane at its start.";
  if (Math.abs(angleDeg - 360) < 1e-9)
    return "θ = 360°: the plane is back at its start, but q = −1, the other end of the sphere of quaternions.";
  if (Math.abs(angleDeg - 720) < 1e-9) return "θ = 720°: two turns of the plane, and q is back at 1.";
  if (Math.abs(angleDeg - 180) < 1e-9 || Math.abs(angleDeg - 540) < 1e-9)
    return `θ = ${angleDeg}°: a half turn; w = 0 and q is a pure quaternion.`;
  return turns < 1
    ? "First turn of the plane: w = cos θ/2 falls from 1 towards −1."
    : "Second turn: the plane repeats its first turn, while w climbs from −1 back to 1.";
}

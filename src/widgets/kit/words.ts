/**
 * The plain words the widgets' descriptions share (kit/summaries/ builds each widget's own
 * sentences from them): where a direction points, where the viewer stands, how big a turn
 * is. Pure, so each summary is unit-tested without a DOM, and in one place for a second
 * language.
 *
 * Directions are said as the reader sees them: x to the right, y up, z toward the viewer,
 * the course's right-handed frame with the camera on +z. A turned view is passed in, so
 * "up" stays the screen's up.
 */
import type { Quat } from "../../math/quat";
import { conj, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { normalize, Z_AXIS } from "../../math/vec3";

/** A component at least this large (of a unit vector) names its direction: about 17° off the plane. */
const NAMED = 0.3;
/** Below this, the named direction is "slightly" so: under 30° from the plane. */
const SLIGHT = 0.5;
/** Above this, one component is all there is to say: within about 23° of the axis. */
const STRAIGHT = 0.92;

interface AxisWords {
  readonly plus: string;
  readonly minus: string;
}

const POINTING: readonly AxisWords[] = [
  { plus: "to the right", minus: "to the left" },
  { plus: "up", minus: "down" },
  { plus: "toward you", minus: "away from you" },
];

const STRAIGHT_POINTING: readonly AxisWords[] = [
  { plus: "straight to the right", minus: "straight to the left" },
  { plus: "straight up", minus: "straight down" },
  { plus: "straight toward you", minus: "straight away from you" },
];

function parts(
  v: Vec3,
  words: readonly AxisWords[],
  straight: readonly AxisWords[],
  slightly: (w: string) => string,
): string {
  const u = normalize(v);
  const c = [u.x, u.y, u.z];
  const order = [0, 1, 2].sort((a, b) => Math.abs(c[b]!) - Math.abs(c[a]!));
  const top = order[0]!;
  const side = (i: number, w: readonly AxisWords[]): string => (c[i]! >= 0 ? w[i]!.plus : w[i]!.minus);
  if (Math.abs(c[top]!) >= STRAIGHT) return side(top, straight);
  const named = order.filter((i) => Math.abs(c[i]!) >= NAMED);
  const said = named.map((i, k) =>
    k > 0 && Math.abs(c[i]!) < SLIGHT ? slightly(side(i, words)) : side(i, words),
  );
  return said.length === 1 ? said[0]! : `${said.slice(0, -1).join(", ")} and ${said.at(-1)!}`;
}

/**
 * Where a direction points, in words: "up and to the left", "toward you and slightly down",
 * "straight up". `view` is the widget's view rotation (the world as the camera turns it).
 * A zero or non-finite vector points nowhere, and is said so.
 */
export function directionWords(v: Vec3, view?: Quat): string {
  const seen = view ? rotate(view, v) : v;
  const n = Math.hypot(seen.x, seen.y, seen.z);
  if (!(n > 1e-9) || !Number.isFinite(n)) return "nowhere (it has no length)";
  return parts(seen, POINTING, STRAIGHT_POINTING, (w) => `slightly ${w}`);
}

/**
 * Where the viewer stands, in words, as one would say of a camera: "Seen from the front.",
 * "Seen from the front left, slightly from above.", "Seen from above." The side (front or
 * back, left or right) comes first, the height after it.
 */
export function viewpointWords(view: Quat): string {
  // The camera sits on the screen's +z; in the world that is the view's inverse applied to z.
  const eye = normalize(rotate(conj(view), Z_AXIS));
  if (Math.abs(eye.y) >= STRAIGHT) return `Seen from ${eye.y > 0 ? "above" : "below"}.`;
  const depth = Math.abs(eye.z) >= NAMED ? (eye.z > 0 ? "front" : "back") : "";
  const side = Math.abs(eye.x) >= NAMED ? (eye.x > 0 ? "right" : "left") : "";
  // Mostly to one side, the other only a little: "the left", not "the front left".
  const horizontal =
    depth && side
      ? Math.abs(eye.z) >= STRAIGHT * Math.hypot(eye.x, eye.z)
        ? depth
        : Math.abs(eye.x) >= STRAIGHT * Math.hypot(eye.x, eye.z)
          ? side
          : `${depth} ${side}`
      : depth || side;
  const height =
    Math.abs(eye.y) < NAMED
      ? ""
      : `${Math.abs(eye.y) < SLIGHT ? "slightly " : ""}from ${eye.y > 0 ? "above" : "below"}`;
  if (!horizontal) return `Seen ${height || "from the front"}.`;
  return `Seen from the ${horizontal}${height ? `, ${height}` : ""}.`;
}

/** A turn's size in words a person would use beside the number: "90° (a quarter turn)". */
export function turnWords(degrees: number): string {
  const d = Math.abs(degrees);
  const shown = `${Math.round(d)}°`;
  const near = (target: number): boolean => Math.abs(d - target) < 0.5;
  if (d < 0.5) return "no turn at all";
  if (near(90)) return `${shown} (a quarter turn)`;
  if (near(180)) return `${shown} (a half turn)`;
  if (near(270)) return `${shown} (three quarters of a turn)`;
  if (near(360)) return `${shown} (a full turn)`;
  return shown;
}

/** How far apart two angles are, in words: "3° ahead of", "level with". */
export function aheadWords(leadDegrees: number, other: string): string {
  const d = Math.round(Math.abs(leadDegrees));
  if (d === 0) return `level with ${other}`;
  return `${d}° ${leadDegrees > 0 ? "ahead of" : "behind"} ${other}`;
}

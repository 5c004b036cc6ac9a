/**
 * Two ways from orientation A to orientation B, for the comparison panel of <gimbal-lock>:
 * through the Euler angles (each of yaw, pitch and roll lerped on its own, as an animation
 * system that keys angles does) and by slerp (src/math/interpolate). Pure: the panel draws
 * the paths this samples, and the unit tests measure them.
 *
 * In another convention the presets' angles are that convention's (first, middle, last of its
 * order): each path then runs round the pole, or over the top, of that order's own lock
 * (presetIn).
 */
import type { Convention } from "../../math/convention";
import { COURSE } from "../../math/convention";
import { slerp } from "../../math/interpolate";
import type { Quat } from "../../math/quat";
import { IDENTITY, angleBetween, fromTo, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import type { Angles } from "./gimbal";
import { MINUS, RAD_PER_DEG, showDegrees } from "../kit/format";
import { showQuatIn } from "../kit/convention";
import { anglesOf, exactDegrees, isLocked, orientation, readoutDegrees, wordsOf } from "./gimbal";

/** Lengths and gaps to a tenth of a degree: "30.0°". */
const showTenth = (deg: number): string => showDegrees(deg, 1);

export type PresetId = "pole" | "over" | "far";
export const PRESET_IDS: readonly PresetId[] = ["pole", "over", "far"];

export interface Preset {
  readonly id: PresetId;
  readonly label: string;
  readonly a: Angles;
  readonly b: Angles;
}

/*
 * Negative pitches lift the nose (a positive pitch about X turns +Z towards −Y), so these
 * paths run near the top of the sphere, where the view looks from.
 */
export const PRESETS: Readonly<Record<PresetId, Preset>> = {
  // B is the same orientation as (0°, −105°, 0°): 30° from A, a short pitch over the top.
  // The angles instead swing yaw and roll through 180° each, round the pole.
  pole: {
    id: "pole",
    label: "Round the pole: (0°, −75°, 0°) to (180°, −75°, 180°)",
    a: { yaw: 0, pitch: -75, roll: 0 },
    b: { yaw: 180, pitch: -75, roll: 180 },
  },
  // B is (−90°, −120°, 0°): from A, 60° more pitch, through the nose pointing straight up
  // (pitch −90°, the lock), which slerp crosses without noticing.
  over: {
    id: "over",
    label: "Over the top: (−90°, −60°, 0°) to (90°, −60°, 180°)",
    a: { yaw: -90, pitch: -60, roll: 0 },
    b: { yaw: 90, pitch: -60, roll: 180 },
  },
  // Far from the lock the two ways nearly agree.
  far: {
    id: "far",
    label: "Far from the lock: (0°, 0°, 0°) to (60°, −30°, 20°)",
    a: { yaw: 0, pitch: 0, roll: 0 },
    b: { yaw: 60, pitch: -30, roll: 20 },
  },
};

/** "(180°, −75°, 180°)", as the presets' labels write A and B. */
function tuple(a: Angles): string {
  return `(${[a.yaw, a.pitch, a.roll].map((d) => `${String(d).replace("-", MINUS)}°`).join(", ")})`;
}

/**
 * A preset in the order of `c`. Near the lock only first ∓ last matters (lockReading): in the
 * course's order (and ZYX, and Unity's) turning the first and the last angle the same way
 * swings the plane round the pole; in a cyclic order (XYZ) they would cancel there, so the
 * last angle turns the other way, and the path is the same lesson in that order's letters.
 */
export function presetIn(p: Preset, c: Convention = COURSE): Preset {
  if (wordsOf(c).sign < 0) return p;
  const flip = (a: Angles): Angles => ({ ...a, roll: a.roll === 0 ? 0 : -a.roll });
  const a = flip(p.a);
  const b = flip(p.b);
  const title = p.label.slice(0, p.label.indexOf(":"));
  return { ...p, a, b, label: `${title}: ${tuple(a)} to ${tuple(b)}` };
}

export function isPresetId(s: string): s is PresetId {
  return (PRESET_IDS as readonly string[]).includes(s);
}

/** Each angle on its own, (1 − t) a + t b: what keying yaw, pitch and roll does. */
export function eulerLerp(a: Angles, b: Angles, t: number): Angles {
  const s = 1 - t;
  return { yaw: s * a.yaw + t * b.yaw, pitch: s * a.pitch + t * b.pitch, roll: s * a.roll + t * b.roll };
}

export function eulerAt(p: Preset, t: number, c: Convention = COURSE): Quat {
  return orientation(eulerLerp(p.a, p.b, t), c);
}

export function slerpAt(p: Preset, t: number, c: Convention = COURSE): Quat {
  return slerp(orientation(p.a, c), orientation(p.b, c), t);
}

/** Where the nose points (the aeroplane's +Z), as a unit vector. */
export function nose(q: Quat): Vec3 {
  return rotate(q, V.Z_AXIS);
}

/**
 * The turn the comparison's picture is seen through: the course's presets run round the top of
 * the sphere, where the nose points at pitch −90°; in another order the nose at its own
 * middle angle −90° is turned up there, so that each path is drawn where the camera looks.
 */
export function compareFrame(c: Convention = COURSE): Quat {
  const pole = nose(orientation({ yaw: 0, pitch: -90, roll: 0 }, c));
  return Math.abs(pole.y - 1) < 1e-12 ? IDENTITY : fromTo(pole, V.Y_AXIS);
}

/** n + 1 evenly spaced t from 0 to 1, each with the orientation `at` gives. */
export function sample(at: (t: number) => Quat, n: number): Quat[] {
  return Array.from({ length: n + 1 }, (_, i) => at(i / n));
}

/**
 * How far the body turns along a sampled path, in degrees: the sum of the angles between
 * neighbours. For slerp it is the angle from A to B (a great arc on the sphere of
 * rotations); any other path is longer.
 */
export function turnLength(path: readonly Quat[]): number {
  let sum = 0;
  for (let i = 1; i < path.length; i++) sum += angleBetween(path[i - 1]!, path[i]!);
  return sum / RAD_PER_DEG;
}

/** How far the nose tip travels on its sphere, in degrees of arc. */
export function noseLength(path: readonly Quat[]): number {
  let sum = 0;
  for (let i = 1; i < path.length; i++) sum += V.angleBetween(nose(path[i - 1]!), nose(path[i]!));
  return sum / RAD_PER_DEG;
}

/** Enough samples that the sums above are within 0.1° of the true lengths for the presets. */
export const SAMPLES = 240;

export interface PathSummary {
  readonly euler: readonly Quat[];
  readonly slerp: readonly Quat[];
  readonly eulerTurn: number;
  readonly slerpTurn: number;
  readonly eulerNose: number;
  readonly slerpNose: number;
}

export function summarize(p: Preset, n = SAMPLES, c: Convention = COURSE): PathSummary {
  const euler = sample((t) => eulerAt(p, t, c), n);
  const slerpPath = sample((t) => slerpAt(p, t, c), n);
  return {
    euler,
    slerp: slerpPath,
    eulerTurn: turnLength(euler),
    slerpTurn: turnLength(slerpPath),
    eulerNose: noseLength(euler),
    slerpNose: noseLength(slerpPath),
  };
}

/* ------------------------------------------------------------------ the readout */

export interface CompareLine {
  readonly name: "t" | "euler" | "slerp" | "apart" | "lengths";
  readonly text: string;
  /** The quaternion (w,x,y,z) or number at full precision, for tests. */
  readonly exact: string;
}

function exactQuat(q: Quat): string {
  return [q.w, q.x, q.y, q.z].map(String).join(",");
}

function showReading(a: Angles, c: Convention): string {
  const s = wordsOf(c).symbol;
  return `${s.yaw} = ${readoutDegrees(a.yaw)}, ${s.pitch} = ${readoutDegrees(a.pitch)}, ${s.roll} = ${readoutDegrees(a.roll)}`;
}

/** The panel's readout at t: both orientations, how far apart they are, and both paths' lengths. */
export function compareLines(p: Preset, t: number, s: PathSummary, c: Convention = COURSE): CompareLine[] {
  const angles = eulerLerp(p.a, p.b, t);
  const qe = orientation(angles, c);
  const qs = slerpAt(p, t, c);
  const reading = anglesOf(qs, c);
  const apart = angleBetween(qe, qs) / RAD_PER_DEG;
  return [
    { name: "t", text: `t = ${t.toFixed(2)}`, exact: String(t) },
    {
      name: "euler",
      text: `Euler angles, each lerped: ${showReading(angles, c)}; q = ${showQuatIn(qe, c)}`,
      exact: exactQuat(qe),
    },
    {
      name: "slerp",
      text: `slerp: q = ${showQuatIn(qs, c)}, which reads as ${showReading(reading, c)}${isLocked(reading.pitch) ? " (at the lock, where slerp passes without noticing)" : ""}`,
      exact: exactQuat(qs),
    },
    { name: "apart", text: `The two are ${showTenth(apart)} apart at this t.`, exact: String(apart) },
    {
      name: "lengths",
      text: `From A to B the plane turns through ${showTenth(s.eulerTurn)} in all along the Euler path and ${showTenth(s.slerpTurn)} along slerp's; the nose tip travels ${showTenth(s.eulerNose)} and ${showTenth(s.slerpNose)}.`,
      exact: [s.eulerTurn, s.slerpTurn, s.eulerNose, s.slerpNose].map(String).join(","),
    },
  ];
}

/** The comparison at t in one sentence, for the screen reader's live status. */
export function compareSentence(p: Preset, t: number, c: Convention = COURSE): string {
  const e = eulerLerp(p.a, p.b, t);
  const qe = orientation(e, c);
  const qs = slerpAt(p, t, c);
  const r = anglesOf(qs, c);
  const w = wordsOf(c);
  const n = w.course ? w.name : w.label;
  const short = (a: Angles): string =>
    `${n.yaw} ${exactDegrees(a.yaw)}, ${n.pitch} ${exactDegrees(a.pitch)}, ${n.roll} ${exactDegrees(a.roll)}`;
  return `t = ${t.toFixed(2)}. Through the Euler angles: ${short(e)}. By slerp: ${short(r)}. ${showTenth(angleBetween(qe, qs) / RAD_PER_DEG)} apart.`;
}

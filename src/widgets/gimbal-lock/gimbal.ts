/**
 * What <gimbal-lock> computes and says, without the DOM or three.js: the turn of each of
 * the three nested rings, when the gimbal counts as locked, what is still determined there,
 * and the readout in words. The course's convention is src/math/euler.ts's (intrinsic yaw
 * about Y, then pitch about the turned X, then roll about the new Z: q = qY(ψ) qX(ϑ) qZ(φ));
 * angles are degrees here, at the edge the student sees, and radians inside src/math.
 *
 * In another convention (src/math/convention.ts) the three angles are that convention's, in
 * its Euler order and its axes: `yaw`, `pitch` and `roll` then name the outer, middle and
 * inner ring (the first, middle and last angle of the order), and every function that takes
 * a Convention reads them so. Without one it is the course's, as before.
 */
import type { AxisIndex, Convention } from "../../math/convention";
import {
  AXIS_LETTERS,
  COURSE,
  componentNames,
  eulerFromConvention,
  eulerToConvention,
  intrinsicAxes,
  quatFromAxes,
  quatToConvention,
  vecFromAxes,
} from "../../math/convention";
import type { Euler } from "../../math/euler";
import { fromEuler, toEuler } from "../../math/euler";
import type { Quat } from "../../math/quat";
import { angleBetween, conj, fromAxisAngle, mul, normalize, rotate, toAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { X_AXIS, Y_AXIS, Z_AXIS } from "../../math/vec3";
import { parseAttr, WIDGETS } from "../../core/schema";
import type { StepPosition } from "../base";
import { DIGITS, MINUS, RAD_PER_DEG, showDegrees, showNumber, showQuat } from "../kit/format";
import { positionAmong, stopFrom } from "../kit/steps";
import type { GimbalWords } from "../kit/summaries/gimbal-lock";
import { gimbalWords } from "../kit/summaries/gimbal-lock";

/** Four decimals, as every readout of the course: enough to see 89.9999° is not 90°. */
const SCALE = 10 ** DIGITS;

export type AngleName = "yaw" | "pitch" | "roll";
export const ANGLE_NAMES: readonly AngleName[] = ["yaw", "pitch", "roll"];

/** Yaw, pitch and roll in degrees, as the sliders hold them. */
export interface Angles {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

/** The lesson's letters: ψ for yaw, ϑ for pitch, φ for roll. */
export const SYMBOL: Readonly<Record<AngleName, string>> = { yaw: "ψ", pitch: "ϑ", roll: "φ" };
export const AXIS_NAME: Readonly<Record<AngleName, string>> = { yaw: "Y", pitch: "X", roll: "Z" };

/**
 * The sliders' ranges. Yaw and roll go once round; pitch only from −90° to 90°, where every
 * orientation away from the lock has exactly one reading (toEuler's ranges).
 */
export const RANGE: Readonly<Record<AngleName, { readonly min: number; readonly max: number }>> = {
  yaw: { min: -180, max: 180 },
  pitch: { min: -90, max: 90 },
  roll: { min: -180, max: 180 },
};

export function toRadians(a: Angles): Euler {
  return { yaw: a.yaw * RAD_PER_DEG, pitch: a.pitch * RAD_PER_DEG, roll: a.roll * RAD_PER_DEG };
}

/* ------------------------------------------------------------------ the convention's order */

/**
 * Whether a convention's angles are the course's own: its order YXZ in its axes. Then
 * src/math/euler.ts builds and reads them, to the last bit as before the conventions.
 */
export function isCourseGimbal(c: Convention): boolean {
  return c.euler === COURSE.euler && c.axes === COURSE.axes;
}

/** Two conventions whose angles are the same numbers for every rotation (the component order names no angle). */
export function sameGimbal(a: Convention, b: Convention): boolean {
  return a.euler === b.euler && a.axes === b.axes;
}

/** The convention's axis each ring turns about: outer (yaw), middle (pitch), inner (roll). */
export function ringAxisIndex(c: Convention): Readonly<Record<AngleName, AxisIndex>> {
  const [i, j, k] = intrinsicAxes(c.euler);
  return { yaw: i, pitch: j, roll: k };
}

function unit(i: AxisIndex): Vec3 {
  return { x: i === 0 ? 1 : 0, y: i === 1 ? 1 : 0, z: i === 2 ? 1 : 0 };
}

/**
 * Each ring's axis in its own frame, in the picture (the course's axes): the convention's
 * axis mapped into the scene. In Unity's axes the z ring's axis is the scene's −z.
 */
export function ringLocalAxes(c: Convention = COURSE): Readonly<Record<AngleName, Vec3>> {
  const at = ringAxisIndex(c);
  return {
    yaw: vecFromAxes(unit(at.yaw), c.axes),
    pitch: vecFromAxes(unit(at.pitch), c.axes),
    roll: vecFromAxes(unit(at.roll), c.axes),
  };
}

/** The angles by the axis each turns about, in radians, as src/math/convention.ts takes them. */
function byAxis(a: Angles, c: Convention): { x: number; y: number; z: number } {
  const at = ringAxisIndex(c);
  const out = [0, 0, 0];
  for (const name of ANGLE_NAMES) out[at[name]] = a[name] * RAD_PER_DEG;
  return { x: out[0] ?? 0, y: out[1] ?? 0, z: out[2] ?? 0 };
}

/** The orientation the three angles build: src/math's fromEuler, or the convention's order. */
export function orientation(a: Angles, c: Convention = COURSE): Quat {
  if (isCourseGimbal(c)) return fromEuler(toRadians(a));
  return eulerFromConvention(byAxis(a, c), c);
}

/** The words of the convention's gimbal (kit/summaries/gimbal-lock.ts). */
export function wordsOf(c: Convention = COURSE): GimbalWords {
  return gimbalWords(c);
}

/** Rounds to the readout's four decimals (and turns −0 into 0). */
export function round4(n: number): number {
  return Math.round(n * SCALE) / SCALE + 0;
}

/** The Euler reading of q in degrees, rounded as the readout shows it, and whether toEuler split it at the lock. */
export function anglesOf(q: Quat, c: Convention = COURSE): Angles & { readonly split: boolean } {
  if (!isCourseGimbal(c)) {
    const r = eulerToConvention(q, c);
    const at = ringAxisIndex(c);
    const deg = (name: AngleName): number => round4(r.angles[AXIS_LETTERS[at[name]]] / RAD_PER_DEG);
    return { yaw: deg("yaw"), pitch: deg("pitch"), roll: deg("roll"), split: r.locked };
  }
  const e = toEuler(q);
  return {
    yaw: round4(e.yaw / RAD_PER_DEG),
    pitch: round4(e.pitch / RAD_PER_DEG),
    roll: round4(e.roll / RAD_PER_DEG),
    split: e.locked,
  };
}

/* ------------------------------------------------------------------ the rings */

/**
 * Each ring's turn relative to the ring that carries it: the yaw ring turns about the fixed
 * Y, the pitch ring (inside it) about the yaw ring's X, the roll ring (inside that) about
 * the pitch ring's Z, and the aeroplane sits in the roll ring. Nested as three.js groups,
 * their product is the orientation: qY · qX · qZ = fromEuler (tested).
 */
export interface RingTurns {
  readonly yaw: Quat;
  readonly pitch: Quat;
  readonly roll: Quat;
}

export function ringTurns(a: Angles, c: Convention = COURSE): RingTurns {
  if (!isCourseGimbal(c)) {
    // Each turn about the convention's axis, taken into the scene's axes: the product of the
    // three is then eulerFromConvention, since a change of axes keeps products.
    const at = ringAxisIndex(c);
    const turn = (name: AngleName): Quat =>
      quatFromAxes(fromAxisAngle(unit(at[name]), a[name] * RAD_PER_DEG), c.axes);
    return { yaw: turn("yaw"), pitch: turn("pitch"), roll: turn("roll") };
  }
  return {
    yaw: fromAxisAngle(Y_AXIS, a.yaw * RAD_PER_DEG),
    pitch: fromAxisAngle(X_AXIS, a.pitch * RAD_PER_DEG),
    roll: fromAxisAngle(Z_AXIS, a.roll * RAD_PER_DEG),
  };
}

/** The orientation of each ring in the world: qY, qY qX and qY qX qZ. */
export function ringFrames(a: Angles, c: Convention = COURSE): RingTurns {
  const t = ringTurns(a, c);
  const pitch = mul(t.yaw, t.pitch);
  return { yaw: t.yaw, pitch, roll: mul(pitch, t.roll) };
}

/** The axis each ring turns about, in world coordinates: Y, the yawed X, the nose (in the course). */
export function ringAxes(a: Angles, c: Convention = COURSE): Readonly<Record<AngleName, Vec3>> {
  const f = ringFrames(a, c);
  const local = ringLocalAxes(c);
  return { yaw: local.yaw, pitch: rotate(f.yaw, local.pitch), roll: rotate(f.pitch, local.roll) };
}

/**
 * The world axis and angle (radians) of the turn that takes orientation `from` to `to`:
 * to · from⁻¹. What a slider does to the plane, seen from outside.
 */
export function worldTurn(from: Quat, to: Quat): { readonly axis: Vec3; readonly angle: number } {
  return toAxisAngle(mul(to, conj(from)));
}

/* ------------------------------------------------------------------ the lock */

/**
 * Locked when |pitch| is 90° to the readout's precision: rounded to four decimals it is
 * 90.0000, i.e. within half a unit of the last shown digit (5e-5°). Then the readout says
 * ±90.0000° and "locked" together, never one without the other; 89.9999° is not locked,
 * and its yaw and roll still turn about axes 1e-4° apart. (src/math's toEuler uses a far
 * tighter 1e-9 rad to decide how to split a quaternion; this is about what the student sees.)
 */
export function isLocked(pitchDeg: number): boolean {
  return Math.round(Math.abs(pitchDeg) * SCALE) === 90 * SCALE;
}

/**
 * The warning band: |pitch| within 10° of 90°, as Apollo's gimbal-lock warning light warned
 * before the lock itself. At 80°, 1/cos ϑ = 5.8: a small turn of the plane moves yaw or roll
 * almost six times as far (see rateFactor), so the angles are already hard to steer.
 */
export const NEAR_LOCK_DEG = 10;

export function isNearLock(pitchDeg: number): boolean {
  return !isLocked(pitchDeg) && 90 - Math.abs(pitchDeg) <= NEAR_LOCK_DEG;
}

/**
 * How much faster than the plane the angles can move: a turn of the plane by a small δ about
 * a suitable axis changes yaw (or roll) by δ / cos ϑ, and no turn changes them by more.
 * (The world rate ω = ψ' Y + ϑ' X' + φ' Z'' solved for ψ' divides by the triple product
 * Y · (X' × Z'') = cos ϑ, and X' × Z'' is a unit vector; likewise for φ'.) Infinite at the lock.
 */
export function rateFactor(pitchDeg: number): number {
  const c = Math.abs(Math.cos(pitchDeg * RAD_PER_DEG));
  return isLocked(pitchDeg) ? Infinity : 1 / c;
}

/** An angle in degrees wrapped to (−180°, 180°]. */
export function wrap180(deg: number): number {
  const r = deg - 360 * Math.floor((deg + 180) / 360);
  return r === -180 ? 180 : r + 0;
}

export interface LockReading {
  /** +1 at pitch +90° (ψ − φ matters in the course), −1 at −90° (ψ + φ matters). */
  readonly sign: 1 | -1;
  /** The combination in the lesson's letters: "ψ − φ" or "ψ + φ"; "x + z" in three.js's XYZ. */
  readonly combination: string;
  /** Its value in degrees, in (−180°, 180°]. */
  readonly value: number;
}

/**
 * What is left at the lock: R_Y(ψ) R_X(90°) R_Z(φ) = R_Y(ψ − φ) R_X(90°), and at −90° the
 * sum ψ + φ (lesson 6). In an order whose axes run cyclically (XYZ) it is the other way
 * round: R_X(a) R_Y(90°) R_Z(c) = R_X(a + c) R_Y(90°). Undefined away from the lock.
 */
export function lockReading(a: Angles, c: Convention = COURSE): LockReading | undefined {
  if (!isLocked(a.pitch)) return undefined;
  const w = gimbalWords(c);
  const sign = a.pitch > 0 ? 1 : -1;
  // +1: first + last matters; −1: first − last.
  const sum = sign * w.sign > 0;
  const combination = `${w.symbol.yaw} ${sum ? "+" : MINUS} ${w.symbol.roll}`;
  const value = wrap180(round4(sum ? a.yaw + a.roll : a.yaw - a.roll));
  return { sign, combination, value };
}

/**
 * The angles the sliders can show for the same orientation: yaw and roll in (−180°, 180°]
 * and pitch in [−90°, 90°]. An attribute or a link may say yaw="270" or pitch="100"
 * (the schema allows ±360°); that is read as the orientation it builds.
 */
export function canonical(a: Angles, c: Convention = COURSE): Angles {
  const inRange = (n: AngleName): boolean => a[n] >= RANGE[n].min && a[n] <= RANGE[n].max;
  if (inRange("yaw") && inRange("pitch") && inRange("roll")) return a;
  const { yaw, pitch, roll } = anglesOf(orientation(a, c), c);
  return { yaw, pitch, roll };
}

/* ------------------------------------------------------------------ typing */

/**
 * A typed angle, in degrees. Throws an Error whose message says what is wrong in words: not
 * a number, radians (π) where degrees are meant, or outside the slider's range.
 */
export function parseTypedAngle(name: AngleName, text: string, w: GimbalWords = gimbalWords()): number {
  const trimmed = text.trim();
  const label = w.course ? capital(name) : w.label[name];
  if (trimmed === "") throw new SyntaxError(`type a number of degrees, such as 30`);
  // parseNumber reads "π/2" as a number, 1.5708, which would be taken as degrees here.
  if (/π|pi/iu.test(trimmed)) throw new SyntaxError(`type degrees (such as 90), not radians with π`);
  const spec = WIDGETS["gimbal-lock"].attributes[name];
  let n: number;
  try {
    n = parseAttr(spec, trimmed) as number;
  } catch (e) {
    // The schema's own range (±360°) is wider than the slider's: say the slider's.
    if (e instanceof RangeError && /outside/u.test(e.message)) n = Number.NaN;
    else throw e;
  }
  const { min, max } = RANGE[name];
  if (!(n >= min && n <= max)) {
    const why =
      name !== "pitch"
        ? "; that is once round"
        : w.course
          ? "; past ±90° the same orientation is pitch 180° − ϑ with yaw and roll turned by 180°"
          : `; past ±90° the same orientation is ${w.name.pitch} 180° ${MINUS} ${w.name.pitch} with ${w.pair} turned by 180°`;
    throw new RangeError(`${label} goes from ${exactDegrees(min)} to ${exactDegrees(max)}${why}`);
  }
  return n + 0;
}

/** "yaw" → "Yaw", for a sentence or a label that starts with the name. */
export function capital(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}

/* ------------------------------------------------------------------ the readout */

/**
 * An angle to four decimals, rounded as isLocked rounds: 89.99995° reads 90.0000°, locked,
 * never 89.9999° (toFixed's rounding of the binary value).
 */
export function readoutDegrees(deg: number): string {
  return showDegrees(round4(deg));
}

/** An angle as short as it is exact, for sliders and sentences: "30°", "89.9°", "−0.0001°". */
export function exactDegrees(deg: number): string {
  return `${fieldText(deg)}°`;
}

/** The text for a typed field: the angle with no trailing zeros and no degree sign. */
export function fieldText(deg: number): string {
  return String(round4(deg)).replace("-", MINUS);
}

export type Mode = "euler" | "quaternion";

export interface GimbalState {
  /** In the convention's order: yaw the outer ring's angle, pitch the middle's, roll the inner's. */
  readonly angles: Angles;
  /** The orientation shown: fromEuler of the angles, or the dragged quaternion in quaternion mode. */
  readonly q: Quat;
  readonly mode: Mode;
  /** The convention the angles (and q's readout) are written in; the course's when absent. */
  readonly convention: Convention;
}

export function stateOf(
  angles: Angles,
  mode: Mode = "euler",
  q?: Quat,
  convention: Convention = COURSE,
): GimbalState {
  return { angles, q: q ?? orientation(angles, convention), mode, convention };
}

export type LineName = AngleName | "q" | "locked";

export interface ReadoutLine {
  readonly name: LineName;
  readonly text: string;
  /** The same value(s) at full precision, for tests that check it against src/math. */
  readonly exact: string;
}

/** The sentence of the lock line, without the "locked:" prefix. */
export function lockSentence(s: GimbalState): string {
  const { angles, mode } = s;
  const w = gimbalWords(s.convention);
  const n = w.name;
  const middle = w.course ? "pitch" : w.label.pitch;
  const lock = lockReading(angles, s.convention);
  if (lock) {
    const where = lock.sign > 0 ? "+90°" : `${MINUS}90°`;
    const what = `only ${lock.combination} = ${readoutDegrees(lock.value)} matters`;
    return mode === "quaternion"
      ? `yes: the Euler reading is singular at ${middle} ${where}; ${what}, so it reports ${n.roll} 0 and puts it all in ${n.yaw}`
      : `yes: at ${middle} ${where}, ${what}; ${w.pair} turn the plane about the same ${w.sharedAxis}`;
  }
  const away = readoutDegrees(90 - Math.abs(angles.pitch));
  if (isNearLock(angles.pitch)) {
    const f = rateFactor(angles.pitch).toFixed(1);
    return mode === "quaternion"
      ? `no, but near: ${middle} is ${away} from ±90°, where the reading becomes singular; a small turn of the plane can move ${n.yaw} or ${n.roll} ${f} times as far`
      : `no, but near: ${middle} is ${away} from ±90°; the ${w.pair} axes are only ${exactDegrees(90 - Math.abs(angles.pitch))} from parallel`;
  }
  // The course's readout has said this since lesson 6; another order also says what would merge.
  return w.course
    ? `no: pitch is ${away} from ±90°`
    : `no: ${middle} is ${away} from ±90°, where ${w.pair} would merge`;
}

export function readoutLines(s: GimbalState): ReadoutLine[] {
  const { angles, q } = s;
  const w = gimbalWords(s.convention);
  const angleLine = (n: AngleName): ReadoutLine => ({
    name: n,
    text: `${w.label[n]} = ${readoutDegrees(angles[n])}`,
    exact: String(angles[n]),
  });
  // q as the convention writes it (its component order and axes), named so; exact stays the course's w, x, y, z.
  const c = s.convention;
  const inCourse = c.order === COURSE.order && c.axes === COURSE.axes;
  const shownQ = quatToConvention(q, c);
  return [
    angleLine("yaw"),
    angleLine("pitch"),
    angleLine("roll"),
    {
      name: "q",
      text: inCourse
        ? `q = ${showQuat(q)}`
        : `q (${componentNames(c.order).join(", ")}) = (${shownQ.map((v) => showNumber(v)).join(", ")})`,
      exact: [q.w, q.x, q.y, q.z].map(String).join(","),
    },
    { name: "locked", text: `locked: ${lockSentence(s)}`, exact: String(isLocked(angles.pitch)) },
  ];
}

/** The state in one sentence, for the screen reader's live status. */
export function describeState(s: GimbalState): string {
  const { angles } = s;
  const w = gimbalWords(s.convention);
  const l = w.course ? w.name : w.label;
  const head = `${w.course ? capital(l.yaw) : l.yaw} ${exactDegrees(angles.yaw)}, ${l.pitch} ${exactDegrees(angles.pitch)}, ${l.roll} ${exactDegrees(angles.roll)}.`;
  const lock = lockReading(angles, s.convention);
  if (lock) return `${head} Gimbal lock: only ${lock.combination} = ${exactDegrees(lock.value)} matters.`;
  if (isNearLock(angles.pitch)) return `${head} Near gimbal lock.`;
  return head;
}

/* ------------------------------------------------------------------ quaternion mode */

export interface Jump {
  /** How far the plane turned, degrees. */
  readonly turned: number;
  readonly yaw: number;
  readonly roll: number;
}

/**
 * The plane's orientation after a turn made on the screen (camera space, as the arcball
 * gives it) while the world is seen through `view`: view⁻¹ · turn · view · q. Renormalized,
 * since a long drag is many products and drift would show as a scaling.
 */
export function turnSeenThrough(view: Quat, turn: Quat, q: Quat): Quat {
  return normalize(mul(conj(view), mul(turn, mul(view, q))));
}

/**
 * A jump of the rings: yaw or roll moved by more than 20° and by more than ten times the
 * turn of the plane, in one step of a drag. Far from the lock they move about as far as
 * the plane (1/cos ϑ < 10 for |ϑ| < 84°), so a jump this size marks the singular region.
 */
export function ringJump(before: Angles, after: Angles, qBefore: Quat, qAfter: Quat): Jump | undefined {
  const turned = angleBetween(qBefore, qAfter) / RAD_PER_DEG;
  const yaw = Math.abs(wrap180(after.yaw - before.yaw));
  const roll = Math.abs(wrap180(after.roll - before.roll));
  const most = Math.max(yaw, roll);
  return most > 20 && most > 10 * turned ? { turned, yaw, roll } : undefined;
}

export function jumpSentence(j: Jump, w: GimbalWords = gimbalWords()): string {
  return `the rings jumped: ${w.name.yaw} by ${exactDegrees(round1(j.yaw))} and ${w.name.roll} by ${exactDegrees(round1(j.roll))} while the plane turned ${exactDegrees(round1(j.turned))}`;
}

function round1(n: number): number {
  return Math.round(n * 10) / 10;
}

/* ------------------------------------------------------------------ presentation steps */

/** The pitches a presentation clicker walks through on the way into the lock. */
export const PITCH_STOPS: readonly number[] = [0, 30, 60, 80, 89, 90];

/** Half a shown unit: a pitch typed as 89.99999 is at the stop 90, not before it. */
const PITCH_SLACK = 0.5 / SCALE;

/**
 * The stops of the walk from `start`, the lesson's own pitch: it, then those of PITCH_STOPS
 * above it. ← never goes below `start`, so that it leaves the slide as soon as the widget is
 * back where it began; a lesson that starts in the lock has no walk.
 */
export function pitchStops(start: number): readonly number[] {
  return [start, ...PITCH_STOPS.filter((p) => p > start + PITCH_SLACK)];
}

/** Where `pitch` is in the walk from `start`: the stops it has reached (see kit/steps); below `start` is at 0. */
export function pitchStepPosition(pitch: number, start = -90): StepPosition | undefined {
  return positionAmong(pitchStops(start), pitch, PITCH_SLACK);
}

/** The pitch one clicker step from `pitch`'s position in the walk from `start`, or undefined when it is over. */
export function stepPitch(pitch: number, direction: 1 | -1, start = -90): number | undefined {
  return stopFrom(pitchStops(start), pitch, direction, PITCH_SLACK);
}

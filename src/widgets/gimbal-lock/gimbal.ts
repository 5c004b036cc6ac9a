/**
 * What <gimbal-lock> computes and says, without the DOM or three.js: the turn of each of
 * the three nested rings, when the gimbal counts as locked, what is still determined there,
 * and the readout in words. The convention is src/math/euler.ts's (intrinsic yaw about Y,
 * then pitch about the turned X, then roll about the new Z: q = qY(ψ) qX(ϑ) qZ(φ)); angles
 * are degrees here, at the edge the student sees, and radians inside src/math.
 */
import type { Euler } from "../../math/euler";
import { fromEuler, toEuler } from "../../math/euler";
import type { Quat } from "../../math/quat";
import { angleBetween, conj, fromAxisAngle, mul, normalize, rotate, toAxisAngle } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { X_AXIS, Y_AXIS, Z_AXIS } from "../../math/vec3";
import { parseAttr, WIDGETS } from "../../core/schema";
import type { StepPosition } from "../base";
import { DIGITS, MINUS, RAD_PER_DEG, showDegrees, showQuat } from "../kit/format";
import { positionAmong, stopFrom } from "../kit/steps";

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

/** The orientation the three angles build: src/math's fromEuler. */
export function orientation(a: Angles): Quat {
  return fromEuler(toRadians(a));
}

/** Rounds to the readout's four decimals (and turns −0 into 0). */
export function round4(n: number): number {
  return Math.round(n * SCALE) / SCALE + 0;
}

/** The Euler reading of q in degrees, rounded as the readout shows it, and whether toEuler split it at the lock. */
export function anglesOf(q: Quat): Angles & { readonly split: boolean } {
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

export function ringTurns(a: Angles): RingTurns {
  return {
    yaw: fromAxisAngle(Y_AXIS, a.yaw * RAD_PER_DEG),
    pitch: fromAxisAngle(X_AXIS, a.pitch * RAD_PER_DEG),
    roll: fromAxisAngle(Z_AXIS, a.roll * RAD_PER_DEG),
  };
}

/** The orientation of each ring in the world: qY, qY qX and qY qX qZ. */
export function ringFrames(a: Angles): RingTurns {
  const t = ringTurns(a);
  const pitch = mul(t.yaw, t.pitch);
  return { yaw: t.yaw, pitch, roll: mul(pitch, t.roll) };
}

/** The axis each ring turns about, in world coordinates: Y, the yawed X, the nose. */
export function ringAxes(a: Angles): Readonly<Record<AngleName, Vec3>> {
  const f = ringFrames(a);
  return { yaw: Y_AXIS, pitch: rotate(f.yaw, X_AXIS), roll: rotate(f.pitch, Z_AXIS) };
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
  /** +1 at pitch +90° (ψ − φ matters), −1 at −90° (ψ + φ matters). */
  readonly sign: 1 | -1;
  /** The combination in the lesson's letters: "ψ − φ" or "ψ + φ". */
  readonly combination: string;
  /** Its value in degrees, in (−180°, 180°]. */
  readonly value: number;
}

/**
 * What is left at the lock: R_Y(ψ) R_X(90°) R_Z(φ) = R_Y(ψ − φ) R_X(90°), and at −90° the
 * sum ψ + φ (lesson 6). Undefined away from the lock.
 */
export function lockReading(a: Angles): LockReading | undefined {
  if (!isLocked(a.pitch)) return undefined;
  return a.pitch > 0
    ? { sign: 1, combination: `ψ ${MINUS} φ`, value: wrap180(round4(a.yaw - a.roll)) }
    : { sign: -1, combination: "ψ + φ", value: wrap180(round4(a.yaw + a.roll)) };
}

/**
 * The angles the sliders can show for the same orientation: yaw and roll in (−180°, 180°]
 * and pitch in [−90°, 90°]. An attribute or a link may say yaw="270" or pitch="100"
 * (the schema allows ±360°); that is read as the orientation it builds.
 */
export function canonical(a: Angles): Angles {
  const inRange = (n: AngleName): boolean => a[n] >= RANGE[n].min && a[n] <= RANGE[n].max;
  if (inRange("yaw") && inRange("pitch") && inRange("roll")) return a;
  const { yaw, pitch, roll } = anglesOf(orientation(a));
  return { yaw, pitch, roll };
}

/* ------------------------------------------------------------------ typing */

/**
 * A typed angle, in degrees. Throws an Error whose message says what is wrong in words: not
 * a number, radians (π) where degrees are meant, or outside the slider's range.
 */
export function parseTypedAngle(name: AngleName, text: string): number {
  const trimmed = text.trim();
  const label = capital(name);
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
      name === "pitch"
        ? "; past ±90° the same orientation is pitch 180° − ϑ with yaw and roll turned by 180°"
        : "; that is once round";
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
  readonly angles: Angles;
  /** The orientation shown: fromEuler of the angles, or the dragged quaternion in quaternion mode. */
  readonly q: Quat;
  readonly mode: Mode;
}

export function stateOf(angles: Angles, mode: Mode = "euler", q: Quat = orientation(angles)): GimbalState {
  return { angles, q, mode };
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
  const lock = lockReading(angles);
  if (lock) {
    const where = lock.sign > 0 ? "+90°" : `${MINUS}90°`;
    const what = `only ${lock.combination} = ${readoutDegrees(lock.value)} matters`;
    return mode === "quaternion"
      ? `yes: the Euler reading is singular at pitch ${where}; ${what}, so it reports roll 0 and puts it all in yaw`
      : `yes: at pitch ${where}, ${what}; yaw and roll turn the plane about the same vertical axis`;
  }
  const away = readoutDegrees(90 - Math.abs(angles.pitch));
  if (isNearLock(angles.pitch)) {
    const f = rateFactor(angles.pitch).toFixed(1);
    return mode === "quaternion"
      ? `no, but near: pitch is ${away} from ±90°, where the reading becomes singular; a small turn of the plane can move yaw or roll ${f} times as far`
      : `no, but near: pitch is ${away} from ±90°; the yaw and roll axes are only ${exactDegrees(90 - Math.abs(angles.pitch))} from parallel`;
  }
  return `no: pitch is ${away} from ±90°`;
}

export function readoutLines(s: GimbalState): ReadoutLine[] {
  const { angles, q } = s;
  const angleLine = (n: AngleName): ReadoutLine => ({
    name: n,
    text: `${n} ${SYMBOL[n]} = ${readoutDegrees(angles[n])}`,
    exact: String(angles[n]),
  });
  return [
    angleLine("yaw"),
    angleLine("pitch"),
    angleLine("roll"),
    {
      name: "q",
      text: `q = ${showQuat(q)}`,
      exact: [q.w, q.x, q.y, q.z].map(String).join(","),
    },
    { name: "locked", text: `locked: ${lockSentence(s)}`, exact: String(isLocked(angles.pitch)) },
  ];
}

/** The state in one sentence, for the screen reader's live status. */
export function describeState(s: GimbalState): string {
  const { angles } = s;
  const head = `Yaw ${exactDegrees(angles.yaw)}, pitch ${exactDegrees(angles.pitch)}, roll ${exactDegrees(angles.roll)}.`;
  const lock = lockReading(angles);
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

export function jumpSentence(j: Jump): string {
  return `the rings jumped: yaw by ${exactDegrees(round1(j.yaw))} and roll by ${exactDegrees(round1(j.roll))} while the plane turned ${exactDegrees(round1(j.turned))}`;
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

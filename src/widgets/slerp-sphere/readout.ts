/**
 * What <slerp-sphere> computes and says, without the DOM: the way the short-way test picks,
 * each method's quaternion at t, the tip it turns the nose to, and the sentences that say
 * what the views show. Pure, so that unit tests check it against src/math; degrees appear
 * only here, at the edge the student sees.
 */
import type { Method } from "../../math/interp-series";
import { METHODS, interpolateBy, lerpNorm, sphereAngle } from "../../math/interp-series";
import type { Quat } from "../../math/quat";
import { dot, neg, norm, normalize } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { METHOD_LABELS } from "./palette";
import type { Rotation } from "./paths";
import { tipOf } from "./paths";
import { TIP_VECTOR } from "./layout";
import type { Convention } from "../../math/convention";
import { quatToConvention } from "../../math/convention";
import { activeConvention, parseQuatIn, showQuatIn, showVecIn } from "../kit/convention";
import { RAD_PER_DEG, showNumber, showRounded } from "../kit/format";

export interface SlerpState {
  /** Unit p and q: what the methods are given. */
  readonly p: Quat;
  readonly q: Quat;
  readonly t: number;
  readonly shortest: boolean;
  readonly rotation: Rotation;
  /** p·q, of q as set. */
  readonly dot: number;
  /** True when the short-way test replaced q by −q. */
  readonly negated: boolean;
  /** The far end the methods travel to: q, or −q. */
  readonly used: Quat;
  /** The other one of ±q: the end of the path not taken. */
  readonly other: Quat;
  /** α: the angle on the 4D sphere of the arc travelled (radians); the rotation turns by 2α. */
  readonly alpha: number;
  /** The other way's α: π − α. */
  readonly otherAlpha: number;
  readonly values: Readonly<Record<Method, Quat>>;
  /** |lerp(t)|. */
  readonly lerpNorm: number;
  /** Where each method's quaternion at t turns the nose (+Z); null when it is no rotation. */
  readonly tips: Readonly<Record<Method, Vec3 | null>>;
}

/** A unit quaternion from what was set: a non-unit one is normalized, a zero one is no rotation at all. */
export function unitOrUndefined(q: Quat): Quat | undefined {
  try {
    return normalize(q);
  } catch {
    return undefined;
  }
}

export function stateOf(p: Quat, q: Quat, t: number, shortest: boolean, rotation: Rotation): SlerpState {
  const opts = { shortest };
  const d = dot(p, q);
  const negated = shortest && d < 0;
  const used = negated ? neg(q) : q;
  const values = {} as Record<Method, Quat>;
  const tips = {} as Record<Method, Vec3 | null>;
  for (const m of METHODS) {
    values[m] = interpolateBy(m, p, q, t, opts);
    tips[m] = tipOf(values[m], TIP_VECTOR, rotation);
  }
  const alpha = sphereAngle(p, q, opts);
  return {
    p,
    q,
    t,
    shortest,
    rotation,
    dot: d,
    negated,
    used,
    other: neg(used),
    alpha,
    otherAlpha: Math.PI - alpha,
    values,
    lerpNorm: lerpNorm(p, q, t, opts),
    tips,
  };
}

/** An angle given in radians, in degrees to a tenth ("45°", "12.5°"): the turns here are read, not computed with. */
export function turnDegrees(rad: number): string {
  return `${showRounded(rad / RAD_PER_DEG, 1).text}°`;
}

export type ReadoutName =
  "t" | "p" | "q" | "dot" | "used" | "lerp" | "lerp-norm" | "nlerp" | "slerp" | "fast" | "tips";

export interface ReadoutLine {
  readonly name: ReadoutName;
  readonly text: string;
}

export function readoutLines(s: SlerpState): ReadoutLine[] {
  const tipText = METHODS.map((m) => {
    const tip = s.tips[m];
    return `${METHOD_LABELS[m]} ${tip ? showVecIn(tip) : "none (no rotation)"}`;
  }).join("; ");
  const shrink =
    s.rotation === "conjugate"
      ? `; with q v q*, lerp's tip is at |lerp|² = ${showNumber(s.lerpNorm * s.lerpNorm)} from the centre`
      : "";
  return [
    { name: "t", text: `t = ${showNumber(s.t, 2)}` },
    { name: "p", text: `p = ${showQuatIn(s.p)}` },
    { name: "q", text: `q = ${showQuatIn(s.q)}` },
    {
      name: "dot",
      text: `p·q = ${showNumber(s.dot)}: q is ${turnDegrees(sphereAngleOf(s.dot))} from p on the sphere of quaternions`,
    },
    {
      name: "used",
      text: `q used = ${s.negated ? "−q" : "q"} = ${showQuatIn(s.used)}: a turn of ${turnDegrees(2 * s.alpha)}`,
    },
    { name: "lerp", text: `lerp(t) = ${showQuatIn(s.values.lerp)}` },
    { name: "lerp-norm", text: `|lerp(t)| = ${showNumber(s.lerpNorm)}${shrink}` },
    { name: "nlerp", text: `nlerp(t) = ${showQuatIn(s.values.nlerp)}` },
    { name: "slerp", text: `slerp(t) = ${showQuatIn(s.values.slerp)}` },
    { name: "fast", text: `fast slerp(t) = ${showQuatIn(s.values.fast)}` },
    { name: "tips", text: `nose tip: ${tipText}` },
  ];
}

/** The angle of p·q on the sphere, from the dot product alone (clamped: rounding may pass ±1). */
function sphereAngleOf(d: number): number {
  return Math.acos(Math.min(1, Math.max(-1, d)));
}

/** 1e-9: p and q equal (or opposite) up to rounding of what a student can type. */
const SAME = 1e-9;

/**
 * Which way the dot-product test picks, and why, in words. The slides' "take −p" is said
 * too: from −p to q is the path from p to −q negated, point by point, the same rotations.
 */
export function choiceSentence(s: SlerpState): string {
  const d = showNumber(s.dot);
  const turn = turnDegrees(2 * s.alpha);
  const otherTurn = turnDegrees(2 * s.otherAlpha);
  const slides =
    " The slides take −p instead of p: the path from −p to q is this one negated point by point, the same rotations seen from the other end.";
  if (Math.abs(s.dot) >= 1 - SAME) {
    return s.dot > 0
      ? "p and q are the same quaternion: there is nothing to interpolate, and every path stands still."
      : s.shortest
        ? `q = −p: the same rotation. The test picks −q = p, and nothing moves; the long way would be a full ${otherTurn} turn.`
        : `q = −p: the same rotation, but the short way is off: the path makes a full ${turn} turn, about an axis slerp has to choose (p's own x).`;
  }
  if (s.dot === 0) {
    return `p·q = 0: q and −q are equally far (each a turn of ${turn}); the test changes q only when p·q < 0, so it keeps q.`;
  }
  if (s.dot > 0) {
    return `p·q = ${d} > 0: q is on the short way already (a turn of ${turn}); the test keeps q. The faint path to −q is the long way, a turn of ${otherTurn}.`;
  }
  if (s.shortest) {
    return `p·q = ${d} < 0: the test picks −q, the short way (a turn of ${turn}); the faint path to q itself is the long way, ${otherTurn}.${slides}`;
  }
  return `p·q = ${d} < 0, and the short way is off: the path goes to q itself, the long way (a turn of ${turn}). The test would pick −q, the faint path, a turn of ${otherTurn}.${slides}`;
}

/**
 * What the 3D views show of lerp, by the rotation rule: with q v q⁻¹ lerp and nlerp are one
 * rotation at every t; with q v q* lerp's tip sinks inside the sphere.
 */
export function rotationSentence(s: SlerpState): string {
  if (s.rotation === "inverse") {
    return "All four paths run along one curve: every method stays on the great circle through p and q, so they pass through the same orientations, at different speeds (compare the ticks). With q v q⁻¹, lerp and nlerp are even the same rotation at every t, because q v q⁻¹ divides lerp's shorter length out: their two views are identical, ticks and all. Their speeds differ only on the quaternion circle, where lerp runs along the chord and nlerp along the arc.";
  }
  const mid = showNumber(norm(interpolateBy("lerp", s.p, s.used, 0.5, { shortest: false })) ** 2);
  return `With the slides' q v q*, a quaternion that is not of length 1 also scales the vector by its squared length. Raw lerp's is shorter than 1 between the ends, so its tip sinks inside the sphere (to |lerp|² = ${mid} at t = 0.5); nlerp, slerp and fast slerp have length 1 and stay on it.`;
}

/** The state in one sentence, for the live status. */
export function describeState(s: SlerpState): string {
  const slerpTip = s.tips.slerp;
  const way = s.negated ? "to −q, the short way" : s.dot < 0 ? "to q, the long way" : "to q";
  return (
    `t = ${showNumber(s.t, 2)}, from p ${way}, a turn of ${turnDegrees(2 * s.alpha)}. ` +
    `slerp(t) = ${showQuatIn(s.values.slerp)}, |lerp(t)| = ${showNumber(s.lerpNorm)}` +
    (slerpTip ? `; slerp turns the nose to ${showVecIn(slerpTip)}.` : ".")
  );
}

/**
 * A quaternion as URL text: six decimals (a direction to within 1e-6, far below what a
 * drag can aim), trailing zeros dropped, ASCII minus so that a link stays readable.
 */
export function quatText(q: Quat, c: Convention = activeConvention()): string {
  // In the active convention: the link and the field are written in it (see kit/convention.ts).
  return quatToConvention(q, c)
    .map((n) => {
      const r = Math.round(n * 1e6) / 1e6;
      return Object.is(r, -0) ? "0" : String(r);
    })
    .join(",");
}

/**
 * A typed p or q as read, not yet normalized. Throws an Error whose message says in words
 * why the text is no rotation (the field shows it, and that the value is kept).
 */
export function readQuatInput(text: string): Quat {
  let raw: Quat;
  try {
    raw = parseQuatIn(text);
  } catch (e) {
    throw new Error(`Not a quaternion: ${e instanceof Error ? e.message : "give four numbers w, x, y, z"}.`, {
      cause: e,
    });
  }
  if (!(norm(raw) > 0))
    throw new Error("The zero quaternion is no rotation: give four numbers, not all zero.");
  return raw;
}

/** What the quaternion circle shows, for its SVG title (a screen reader's description). */
export function circleDescription(s: SlerpState): string {
  const to = s.negated ? "−q" : "q";
  return (
    `The great circle through p and q. lerp's chord runs straight from p to ${to}, inside the circle; ` +
    `nlerp's points are lerp's pushed out to the circle, closer together near the ends; ` +
    `slerp's ticks are evenly spaced round the arc, fast slerp's nearly so. ` +
    `The faint chord and arc go the other way, to ${s.negated ? "q" : "−q"}.`
  );
}

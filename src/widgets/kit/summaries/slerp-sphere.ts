/**
 * <slerp-sphere>'s state in words: which way the methods go from p (the short way, the long
 * way, or nowhere), where slerp has turned the nose at t, and which method is ahead of slerp
 * there ("nlerp is 3° ahead of slerp here"). How far each has gone is the angle of its
 * rotation from p, so "ahead" is what the eye sees of the nose; whole degrees keep a sentence
 * still while the lead stays the same.
 */
import type { Quat } from "../../../math/quat";
import { dot, norm } from "../../../math/quat";
import type { Vec3 } from "../../../math/vec3";
import type { KeyHelp } from "../../base";
import { aheadWords, directionWords, turnWords } from "../words";
import { KEY_HELP } from "../strings";

export interface SlerpSphereFacts {
  /** Unit p, where every method starts. */
  readonly p: Quat;
  readonly t: number;
  /** The short-way test replaced q by −q. */
  readonly negated: boolean;
  /** p·q of q as set: below 0 with the test off, the path is the long way. */
  readonly dot: number;
  /** α, the angle of the arc on the sphere of quaternions (radians); the turn is 2α. */
  readonly alpha: number;
  /** Each method's quaternion at t (lerp's not of length 1). */
  readonly values: { readonly lerp: Quat; readonly nlerp: Quat; readonly slerp: Quat; readonly fast: Quat };
  /** Where slerp's quaternion at t turns the nose; null when it is no rotation. */
  readonly slerpTip: Vec3 | null;
  /** The rule that turns the nose: q v q⁻¹, or the slides' q v q* (lerp's tip then sinks inside). */
  readonly rotation: "inverse" | "conjugate";
  readonly view: Quat;
}

/** p and q this close (|p·q| to 1) are the same orientation: nothing moves. */
const SAME = 1e-9;

/** How far a method's quaternion has turned the plane from p, degrees (its length divided out). */
function travelled(p: Quat, m: Quat): number {
  const n = norm(m);
  if (!(n > 0)) return 0;
  const c = Math.min(1, Math.max(-1, dot(p, m) / n));
  return (2 * Math.acos(c) * 180) / Math.PI;
}

function waySentence(f: SlerpSphereFacts): string {
  const turn = turnWords((2 * f.alpha * 180) / Math.PI);
  if (Math.abs(f.dot) >= 1 - SAME && (f.dot > 0 || f.negated)) {
    return "p and q are the same orientation: nothing moves.";
  }
  if (f.negated) return `The methods go from p to −q, the short way: a turn of ${turn}.`;
  if (f.dot < 0)
    return `The methods go from p to q the long way, a turn of ${turn}: the short-way test is off.`;
  return `The methods go from p to q, the short way: a turn of ${turn}.`;
}

function leadSentence(f: SlerpSphereFacts): string {
  const slerp = travelled(f.p, f.values.slerp);
  const lead = (m: Quat): string => aheadWords(travelled(f.p, m) - slerp, "slerp");
  const nlerp = lead(f.values.nlerp);
  const fast = lead(f.values.fast);
  if (nlerp.startsWith("level") && fast.startsWith("level"))
    return "All four methods are level with slerp here.";
  // lerp turns the nose in nlerp's direction (its length only scales the tip, with q v q*).
  return `lerp and nlerp are ${nlerp} here; fast slerp is ${fast}.`;
}

export function summarizeSlerpSphere(f: SlerpSphereFacts): string[] {
  const t = (Math.round(f.t * 100) / 100).toFixed(2);
  const lines = [waySentence(f)];
  if (f.slerpTip) lines.push(`At t = ${t}, slerp's nose points ${directionWords(f.slerpTip, f.view)}.`);
  lines.push(leadSentence(f));
  if (f.rotation === "conjugate" && norm(f.values.lerp) ** 2 < 0.995) {
    lines.push("With q v q*, lerp's tip sinks inside the sphere.");
  }
  return lines;
}

/** The arrows turn what "Dragging turns" chose: the view, p or q. */
export const SLERP_SPHERE_KEYS: readonly KeyHelp[] = [
  { keys: KEY_HELP.arrows, does: "Turn the view, or p, or q (as chosen under “Dragging turns”) by 5°." },
  { keys: "Shift+arrow keys", does: "The same, by 15°." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

/**
 * What <ik-ccd> says about its state, without the DOM: the iterations run, the joint the
 * next one turns, the distance left, and whether the target is reached, out of reach or
 * at the base, in words.
 */
import { showVecIn } from "../kit/convention";
import type { Vec3 } from "../../math/vec3";
import { showNumber } from "../kit/format";
import type { Solution } from "./ccd";
import { REACH } from "./ccd";

export function status(s: Solution, target: Vec3): string {
  if (s.atBase)
    return "The target is at the base: from the first joint it is the zero vector, which has no direction, so CCD skips that joint and the others fold the arm back to the base.";
  if (s.reached) return `Reached: the end effector is within ${showNumber(s.distance)} of the target.`;
  if (s.outOfReach)
    return `Out of reach: the target is ${showNumber(Math.hypot(target.x, target.y, target.z))} from the base and the arm only ${showNumber(REACH)} long, so it stretches straight towards it.`;
  return "Reachable: press Step or Play to run CCD.";
}

export function readoutLines(
  s: Solution,
  target: Vec3,
  iterations: number,
): { name: string; text: string }[] {
  return [
    { name: "iterations", text: `Iterations: ${iterations}; the next one turns joint ${s.nextJoint + 1}` },
    { name: "distance", text: `Distance to the target: ${showNumber(s.distance)}` },
    { name: "end", text: `End effector: ${showVecIn(s.end)}` },
    { name: "target", text: `Target: ${showVecIn(target)}` },
  ];
}

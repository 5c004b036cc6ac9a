/**
 * How far the clicker steps <ik-ccd>: one CCD iteration a press, until there is nothing left
 * to show. Pure, from ./ccd.
 */
import { chainPoses, endEffector } from "../../math/chain";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { ARM_OFFSETS } from "../../scene/arm-layout";
import type { StepPosition } from "../base";
import { START, TOLERANCE, ccdStep, jointOf } from "./ccd";

/** The schema's limit: far more than CCD needs here (about 30 to reach, to 1e-8). */
export const MAX_STEPS = 300;
/** A pass that brings the end effector less than this much closer means CCD has stopped moving. */
export const STALLED = 1e-7;

/**
 * The iterations worth showing for `target`: the first count at which the arm has reached
 * it, or the last whole pass (one turn of each joint) brought it less than STALLED closer,
 * or MAX_STEPS. One run of CCD with its distances kept, not a solve() from the start per count.
 */
export function iterationsNeeded(target: Vec3): number {
  const pass = ARM_OFFSETS.length;
  const distances: number[] = [];
  let locals = [...START];
  for (let n = 0; ; n++) {
    // As solve() measures it, so that the count agrees with the arm the widget draws.
    const d = V.distance(endEffector(chainPoses(locals, ARM_OFFSETS)).position, target);
    distances.push(d);
    const before = distances[n - pass];
    if (d <= TOLERANCE || n >= MAX_STEPS || (before !== undefined && before - d < STALLED)) return n;
    locals = ccdStep(locals, target, jointOf(n)).locals;
  }
}

/**
 * Where `steps` iterations are among the `needed` ones: past the end (the Step button goes on
 * where the clicker stops) counts as at the end. None when the arm needs no iteration at all.
 */
export function iterationPosition(needed: number, steps: number): StepPosition | undefined {
  if (needed < 1) return undefined;
  return { at: Math.min(Math.max(0, steps), needed), of: needed };
}

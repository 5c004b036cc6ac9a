/**
 * Presentation steps over a list of stops, pure: where a value is among them (the deck's
 * "at / of") and the stop one clicker step away. The step is defined from the position, so
 * the two cannot disagree: from {at, of}, a step forward lands on stop at + 1 and a step
 * back on stop at − 1, and either is refused past the ends.
 *
 * A value between stops s_k and s_{k+1} (a student dragged the slider) has passed k steps:
 * forward goes to s_{k+1}, back to s_{k−1}, not to s_k. Going back to s_k would leave the
 * counter where it was after a press that did something, and at k = 0 would take a press
 * the deck had counted as leaving the slide. A value before the first stop counts as on it,
 * one past the last as on the last.
 */
import type { StepPosition } from "../base";

/**
 * Where `value` is among the ascending `stops`: `at` is the last stop it has reached, a
 * value within `slack` short of a stop counting as on it. Undefined with fewer than two
 * stops: there is nothing to step through.
 */
export function positionAmong(
  stops: readonly number[],
  value: number,
  slack: number,
): StepPosition | undefined {
  const of = stops.length - 1;
  if (of < 1) return undefined;
  let at = 0;
  for (let k = 1; k <= of; k++) {
    const stop = stops[k];
    if (stop !== undefined && value >= stop - slack) at = k;
  }
  return { at, of };
}

/** The stop one step from `value` in `direction` (see positionAmong), or undefined past the ends. */
export function stopFrom(
  stops: readonly number[],
  value: number,
  direction: 1 | -1,
  slack: number,
): number | undefined {
  const p = positionAmong(stops, value, slack);
  if (!p) return undefined;
  return stops[p.at + direction];
}

/** `count + 1` stops from `first`, `size` apart: 0°, 30°, … 360°. */
export function evenStops(first: number, size: number, count: number): readonly number[] {
  return Array.from({ length: count + 1 }, (_, k) => first + k * size);
}

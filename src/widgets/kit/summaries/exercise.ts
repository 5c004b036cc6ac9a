/**
 * What the checked exercises' summaries share: where the student is (not checked yet,
 * 2 of 3 right at the last check, an answer unreadable) and how many hints are open. The
 * check is said as the last one: an answer typed since may differ, as on screen. Each exercise's own
 * file (exercise-rotation.ts, exercise-product.ts, exercise-interp.ts) says what its kind asks.
 */

/** The last Check, as the score line shows it. */
export type ExerciseProgress =
  | { readonly kind: "unchecked" }
  | { readonly kind: "unreadable" }
  | { readonly kind: "scored"; readonly score: number; readonly max: number };

/** Hints open of the list's steps, the last step being the solution. */
export interface HintProgress {
  readonly shown: number;
  readonly total: number;
}

export const UNCHECKED: ExerciseProgress = { kind: "unchecked" };

/** "right", "not right", "both right", "2 of 3 right". */
function scoreWords(score: number, max: number): string {
  if (max === 1) return score >= 1 ? "right" : "not right";
  if (score >= max) return max === 2 ? "both right" : `all ${max} right`;
  return `${score} of ${max} right`;
}

/** Where the student is, in one or two sentences: the check, then the hints. */
export function progressWords(progress: ExerciseProgress, hints: HintProgress): string[] {
  const said: string[] = [];
  switch (progress.kind) {
    case "unchecked":
      said.push("Not checked yet.");
      break;
    case "unreadable":
      said.push("Last check: an answer could not be read.");
      break;
    case "scored":
      said.push(`Last check: ${scoreWords(progress.score, progress.max)}.`);
      break;
  }
  if (hints.total > 0 && hints.shown >= hints.total) said.push("The solution is shown.");
  else if (hints.shown > 0)
    said.push(`${hints.shown} of ${hints.total - 1} ${hints.total - 1 === 1 ? "hint" : "hints"} shown.`);
  return said;
}

/** The exercises' keys for the keyboard help, beyond Tab: Enter checks; arrows move within a set of choices. */
export const EXERCISE_KEYS = {
  check: { keys: "Enter", does: "In an answer field: check the answers." },
  choices: { keys: "Arrow keys", does: "In a set of choices: choose another answer." },
} as const;

/**
 * <exercise-product>'s summary: what it asks (both products of the pair given), whose pair
 * it is, and where the student is.
 */
import type { ExerciseProgress, HintProgress } from "./exercise";
import { progressWords } from "./exercise";

export interface ExerciseProductFacts {
  /** The variant line as shown: "The lesson's pair.", "Variant 17: a new pair of unit quaternions." */
  readonly variant: string;
  readonly progress: ExerciseProgress;
  readonly hints: HintProgress;
}

/**
 * The widget's description: the schema's names the lesson's own pair, which a variant or a
 * link does not show.
 */
export const EXERCISE_PRODUCT_PURPOSE =
  "A checked exercise (lesson 2): compute q1q2 and q2q1 for the two unit quaternions given, then check your answers. A hint is given for each common mistake.";

export function summarizeExerciseProduct(f: ExerciseProductFacts): string[] {
  return [
    "The exercise asks for both products of the pair given, q1q2 and q2q1.",
    f.variant,
    ...progressWords(f.progress, f.hints),
  ].filter((s) => s !== "");
}

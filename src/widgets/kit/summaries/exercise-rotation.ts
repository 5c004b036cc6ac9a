/**
 * <exercise-rotation>'s summary: what this kind of exercise asks (one of four: lesson 1's
 * complex rotation, lesson 3's axis and angle, lesson 4's composition, lesson 2's cross
 * product), whose numbers these are, and where the student is.
 */
import type { ExerciseProgress, HintProgress } from "./exercise";
import { progressWords } from "./exercise";

export type RotationExerciseKind = "complex-rotate" | "axis-angle" | "compose" | "cross";

export interface ExerciseRotationFacts {
  readonly kind: RotationExerciseKind;
  /** The variant line as shown: "The lesson's numbers.", "Variant 17: new numbers." */
  readonly variant: string;
  readonly progress: ExerciseProgress;
  readonly hints: HintProgress;
}

const TASKS: Readonly<Record<RotationExerciseKind, string>> = {
  "complex-rotate": "The exercise asks for the point z turned by θ about 0, as a + bi.",
  "axis-angle": "The exercise asks for the unit quaternion of a turn by θ about the axis r.",
  compose: "The exercise asks where the composite q2q1, q1 first, sends the point p.",
  cross: "The exercise asks for the cross product a × b.",
};

const PURPOSES: Readonly<Record<RotationExerciseKind, string>> = {
  "complex-rotate":
    "A checked exercise (lesson 1): rotate a point by multiplying it by a unit complex number.",
  "axis-angle": "A checked exercise (lesson 3): build the unit quaternion of an axis and an angle.",
  compose: "A checked exercise (lesson 4): say where a composition of two rotations sends a vector.",
  cross: "A checked exercise (the review in lesson 2): compute a cross product.",
};

const HOW = " Type the answer, check it, and get a hint for each common mistake.";

/** The widget's description for this kind alone. */
export function exerciseRotationPurpose(kind: RotationExerciseKind): string {
  return `${PURPOSES[kind]}${HOW}`;
}

export function summarizeExerciseRotation(f: ExerciseRotationFacts): string[] {
  return [TASKS[f.kind], f.variant, ...progressWords(f.progress, f.hints)].filter((s) => s !== "");
}

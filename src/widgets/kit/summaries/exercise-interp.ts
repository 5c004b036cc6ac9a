/**
 * <exercise-interp>'s summary: what this kind of exercise asks (one of four: lesson 5's
 * shortest arc, lesson 6's gimbal lock, lesson 7's short way, lesson 8's average), whose
 * numbers these are, and where the student is.
 */
import type { ExerciseProgress, HintProgress } from "./exercise";
import { progressWords } from "./exercise";

export type InterpExerciseKind = "shortest-arc" | "gimbal" | "short-way" | "average";

export interface ExerciseInterpFacts {
  readonly kind: InterpExerciseKind;
  /** The variant line as shown: "The lesson's numbers.", "Variant 17: new numbers." */
  readonly variant: string;
  readonly progress: ExerciseProgress;
  readonly hints: HintProgress;
}

const TASKS: Readonly<Record<InterpExerciseKind, string>> = {
  "shortest-arc":
    "The exercise asks for the unit quaternion that turns a onto the direction of b by the shortest arc.",
  gimbal:
    "The exercise asks whether the yaw, pitch and roll given are in gimbal lock, then for an angle: the combination of yaw and roll that still matters if locked, or how far pitch is from the lock if not.",
  "short-way":
    "The exercise asks which of q and −q slerp from p heads for, and slerp's point at the t given.",
  average:
    "The exercise asks for the mean rotation of three measurements given with mixed signs, as a unit quaternion.",
};

const PURPOSES: Readonly<Record<InterpExerciseKind, string>> = {
  "shortest-arc": "A checked exercise (lesson 5): the shortest-arc quaternion from a to b.",
  gimbal:
    "A checked exercise (lesson 6): whether a yaw, pitch and roll are in gimbal lock, and what is left.",
  "short-way": "A checked exercise (lesson 7): the short way, and slerp's point at t.",
  average: "A checked exercise (lesson 8): the mean of three rotations given with mixed signs.",
};

const HOW = " Answer, check it, and get a hint for each common mistake.";

/** The widget's description for this kind alone. */
export function exerciseInterpPurpose(kind: InterpExerciseKind): string {
  return `${PURPOSES[kind]}${HOW}`;
}

export function summarizeExerciseInterp(f: ExerciseInterpFacts): string[] {
  return [TASKS[f.kind], f.variant, ...progressWords(f.progress, f.hints)].filter((s) => s !== "");
}

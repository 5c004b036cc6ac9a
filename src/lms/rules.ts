/**
 * What the SCO tells the LMS about the student: the score and the lesson status, from the
 * lessons visited and the best result of each exercise. Pure, so that the rules are tested
 * without an LMS. Why these rules, and what each LMS then records: src/lms/README.md.
 *
 * - Score (cmi.core.score.raw on 0–100): the mean, over every checked exercise of the course
 *   (the build lists them), of the best result as a fraction of its maximum. It is sent only
 *   once every exercise has been tried (`finalScore`): an LMS that turns a score below the
 *   mastery score into "failed" (Moodle's "Mastery score overrides status", on by default;
 *   scorm-again's mastery_override) must never see a part-way score. No exercises, no score.
 * - Status: "passed" or "failed" (the score against the mastery score) once every exercise
 *   has been tried; before that "incomplete", whatever was visited, because Moodle opens an
 *   attempt that is "completed", "passed" or "failed" in review mode (no credit) on the next
 *   launch. A course without exercises is "completed" once every lesson has been visited;
 *   one without lessons too (a broken list) stays "incomplete".
 *   Never lower than what the LMS already has: a student who passed stays passed when a
 *   later session starts on a computer with no local progress.
 */
import type { CourseState } from "./suspend-data";

/** The score (of 100) that passes, unless the LMS sets its own; also the manifest's masteryscore. */
export const MASTERY_SCORE = 80;

export interface Course {
  /** Lesson slugs, in course order. */
  readonly lessons: readonly string[];
  /** Exercise ids ("02-quaternion-algebra/exercise-1"), in course order. */
  readonly exercises: readonly string[];
}

export type LessonStatus = "incomplete" | "completed" | "passed" | "failed";

/** Two decimals: enough for any mean of a few exercises, and valid as a CMIDecimal. */
const round2 = (x: number): number => Math.round(x * 100) / 100;

export function scoreOf(course: Course, state: CourseState): number | undefined {
  if (course.exercises.length === 0) return undefined;
  let sum = 0;
  for (const id of course.exercises) {
    const s = state.best.get(id);
    if (s && s.max > 0) sum += Math.min(1, Math.max(0, s.score / s.max));
  }
  return round2((100 * sum) / course.exercises.length);
}

/** Every exercise of the course has a result (right or wrong): the score is final. */
export function triedAll(course: Course, state: CourseState): boolean {
  return course.exercises.length > 0 && course.exercises.every((id) => state.best.has(id));
}

/** The score to send: only once every exercise has been tried, else none at all. */
export function finalScore(course: Course, state: CourseState): number | undefined {
  return triedAll(course, state) ? scoreOf(course, state) : undefined;
}

export function statusOf(course: Course, state: CourseState, masteryScore: number): LessonStatus {
  const score = finalScore(course, state);
  if (score !== undefined) return score >= masteryScore ? "passed" : "failed";
  if (course.exercises.length > 0) return "incomplete";
  // No lessons either means the build's list is missing or broken, not a course done: an
  // empty list's every() is true, and "completed" would close the attempt at the first report.
  if (course.lessons.length === 0) return "incomplete";
  return course.lessons.every((l) => state.visited.has(l)) ? "completed" : "incomplete";
}

/** How far a status goes: a student moves up this order, never down. */
const RANK: Readonly<Record<string, number>> = {
  "not attempted": 0,
  browsed: 0,
  incomplete: 1,
  completed: 2,
  failed: 3,
  passed: 4,
};

/** The status to report: the computed one, unless the LMS already records a further one. */
export function reportedStatus(computed: LessonStatus, previous: string): LessonStatus {
  const before = RANK[previous];
  if (before === undefined || before <= RANK[computed]!) return computed;
  return previous as LessonStatus;
}

/**
 * The score to report, given `finalScore`: never below one the LMS already records (a
 * previous session's). A score the LMS has from before is kept as it is, never blanked.
 */
export function reportedScore(computed: number | undefined, previous: string): number | undefined {
  const before = previous.trim() === "" ? NaN : Number(previous);
  if (!Number.isFinite(before) || before < 0 || before > 100) return computed;
  return computed === undefined ? before : Math.max(computed, before);
}

/**
 * cmi.core.exit: "suspend" keeps the attempt open, so that the next launch resumes it; ""
 * when nothing is left to do (passed, or completed in a course without exercises). A failed
 * student keeps "suspend", to try the exercises again with their progress.
 */
export function exitOf(course: Course, status: LessonStatus): "suspend" | "" {
  if (status === "passed") return "";
  if (status === "completed" && course.exercises.length === 0) return "";
  return "suspend";
}

/** A mastery score from the LMS (cmi.student_data.mastery_score), or the course's own. */
export function masteryFrom(lmsValue: string, fallback: number): number {
  const n = lmsValue.trim() === "" ? NaN : Number(lmsValue);
  return Number.isFinite(n) && n >= 0 && n <= 100 ? n : fallback;
}

/**
 * Whether this session counts: only in normal mode with credit (an LMS that does not say is
 * taken as normal, with credit). In review (Moodle's next launch of a finished attempt),
 * browse or no-credit sessions the LMS keeps what it has, and the SCO sets nothing of it.
 */
export function recordsAttempt(lessonMode: string, credit: string): boolean {
  const mode = lessonMode.trim();
  return (mode === "" || mode === "normal") && credit.trim() !== "no-credit";
}

/**
 * The status to set before an LMSFinish that has nothing else to say (a session that sets no
 * progress), so that the LMS does not mark the attempt done: Moodle turns a status left "not
 * attempted" into "completed" at LMSFinish. Undefined when the LMS already has a status.
 */
export function statusBeforeEmptyFinish(
  previous: string,
  lessonMode: string,
): "incomplete" | "browsed" | undefined {
  const p = previous.trim();
  if (p !== "" && p !== "not attempted") return undefined;
  return lessonMode.trim() === "browse" ? "browsed" : "incomplete";
}

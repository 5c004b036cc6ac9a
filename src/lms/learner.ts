/**
 * One LMS learner, one progress store. On a shared lab computer several students open the
 * course in the same browser: the plain site's store (STORAGE_KEY) belongs to nobody in
 * particular, so inside an LMS each learner (cmi.core.student_id) has a store of their own,
 * which the launch page fills from what the LMS says about them at every launch. Nothing of
 * one learner is read into another's report, and the plain site's store is never touched.
 */
import { STORAGE_KEY } from "../core/progress";

/** Marks the launch page (scorm.html's body) and carries the learner's key to its frame. */
export const KEY_ATTRIBUTE = "progressKey";

/** The store of the LMS learner `studentId` ("" when the LMS gives none: one shared, wiped each launch). */
export function learnerStorageKey(studentId: string): string {
  return `${STORAGE_KEY}.lms.${encodeURIComponent(studentId)}`;
}

/** Whether `key` is a learner's store and not the plain site's or another app's. */
export function isLearnerKey(key: string): boolean {
  return key.startsWith(`${STORAGE_KEY}.lms.`);
}

/**
 * In the launch page's frame: the store the launch page chose for this learner. When it
 * cannot be read (no launch page, another origin) the frame still must not use the plain
 * site's store, so it gets the unknown learner's, which the next launch wipes.
 */
export function launchFrameStorageKey(parent: Window = window.parent): string {
  try {
    const key = parent.document.body.dataset[KEY_ATTRIBUTE];
    if (key !== undefined && isLearnerKey(key)) return key;
  } catch {
    // A parent of another origin: not our launch page.
  }
  return learnerStorageKey("");
}

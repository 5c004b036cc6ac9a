import { describe, expect, it } from "vitest";
import { isLearnerKey, launchFrameStorageKey, learnerStorageKey } from "../../src/lms/learner";
import { STORAGE_KEY } from "../../src/core/progress";

/** A parent window as far as launchFrameStorageKey reads it. */
const parentWith = (dataset: Record<string, string>): Window =>
  ({ document: { body: { dataset } } }) as unknown as Window;

describe("one progress store per LMS learner", () => {
  it("each learner has their own key, never the plain site's", () => {
    const a = learnerStorageKey("student-a");
    const b = learnerStorageKey("student-b");
    expect(a).not.toBe(b);
    expect(a).not.toBe(STORAGE_KEY);
    expect(isLearnerKey(a) && isLearnerKey(b)).toBe(true);
    expect(isLearnerKey(STORAGE_KEY)).toBe(false);
  });

  it("an id that looks like another's key stays apart from it", () => {
    expect(learnerStorageKey("a.lms.b")).not.toBe(learnerStorageKey("a"));
    expect(learnerStorageKey("x/y z")).toBe(`${STORAGE_KEY}.lms.x%2Fy%20z`);
    expect(learnerStorageKey("")).toBe(`${STORAGE_KEY}.lms.`);
  });

  it("the frame takes the launch page's key for the learner", () => {
    const key = learnerStorageKey("s-1");
    expect(launchFrameStorageKey(parentWith({ progressKey: key }))).toBe(key);
  });

  it("no key, a foreign key, or a parent it cannot read: the unknown learner's, never the plain store", () => {
    const unknown = learnerStorageKey("");
    expect(launchFrameStorageKey(parentWith({}))).toBe(unknown);
    expect(launchFrameStorageKey(parentWith({ progressKey: STORAGE_KEY }))).toBe(unknown);
    const crossOrigin = {
      get document(): Document {
        throw new DOMException("Blocked a frame", "SecurityError");
      },
    } as unknown as Window;
    expect(launchFrameStorageKey(crossOrigin)).toBe(unknown);
  });
});

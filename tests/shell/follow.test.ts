import { describe, expect, it } from "vitest";
import type { SectionView } from "../../src/shell/follow";
import { currentSectionIndex, isAtBottom, passedLine } from "../../src/shell/follow";

const view = (tops: number[], extra: Partial<SectionView> = {}): SectionView => ({
  tops,
  viewportHeight: 800,
  atBottom: false,
  headerInView: false,
  ...extra,
});

describe("which section is being read", () => {
  it("is the last one whose heading has passed near the top", () => {
    // Line at 200 px for an 800 px viewport.
    expect(passedLine(800)).toBe(200);
    expect(currentSectionIndex(view([-900, -300, 150, 600]))).toBe(2);
    expect(currentSectionIndex(view([-900, -300, 250, 600]))).toBe(1);
    expect(currentSectionIndex(view([-900, -300, 200, 600]))).toBe(2);
  });

  it("has no opinion before any heading has passed, or with the toolbar in view", () => {
    expect(currentSectionIndex(view([300, 900]))).toBe(-1);
    // Scrolled up to the toolbar to copy the link: the hash stays on the section read.
    expect(currentSectionIndex(view([90, 900], { headerInView: true }))).toBe(-1);
  });

  it("at the end of the page, is the last section whose top is in view, however short", () => {
    expect(currentSectionIndex(view([-2000, -400, 350, 700], { atBottom: true }))).toBe(3);
    // A last section below the fold (a tall footer) does not count.
    expect(currentSectionIndex(view([-2000, -400, 350, 820], { atBottom: true }))).toBe(2);
  });

  it("needs a line of at least 80 px on a short viewport", () => {
    expect(passedLine(200)).toBe(80);
    expect(currentSectionIndex(view([-50, 70, 150], { viewportHeight: 200 }))).toBe(1);
  });

  it("handles a page without sections", () => {
    expect(currentSectionIndex(view([]))).toBe(-1);
    expect(currentSectionIndex(view([], { atBottom: true }))).toBe(-1);
  });
});

describe("the end of the page", () => {
  it("is within a couple of pixels of the scroll height, and never at the very top", () => {
    expect(isAtBottom(1200, 800, 2000)).toBe(true);
    expect(isAtBottom(1198.5, 800, 2000)).toBe(true);
    expect(isAtBottom(1100, 800, 2000)).toBe(false);
    // A page shorter than the window: nothing was scrolled through.
    expect(isAtBottom(0, 800, 600)).toBe(false);
  });
});

import { describe, expect, it } from "vitest";
import type { TargetKind } from "../../src/shell/present-keys";
import { decideKey } from "../../src/shell/present-keys";

const PRESENTING = { presenting: true, blanked: false };
const BLANKED = { presenting: true, blanked: true };
const READING = { presenting: false, blanked: false };
const KINDS: TargetKind[] = ["text", "range", "control", "widget", "other"];

describe("presentation keys", () => {
  it("P on the page enters presentation; in a text field it is a letter", () => {
    expect(decideKey("p", "other", READING)).toBe("enter");
    expect(decideKey("P", "other", READING)).toBe("enter");
    expect(decideKey("p", "text", READING)).toBe("none");
  });

  it("outside presentation no other key is taken", () => {
    for (const key of ["ArrowRight", "PageDown", " ", "b", "f", "s", "q", "Escape"]) {
      expect(decideKey(key, "other", READING), key).toBe("none");
    }
  });

  it("→, PageDown and space go forward, ← and PageUp back, on the page", () => {
    expect(decideKey("ArrowRight", "other", PRESENTING)).toBe("next");
    expect(decideKey("PageDown", "other", PRESENTING)).toBe("next");
    expect(decideKey(" ", "other", PRESENTING)).toBe("next");
    expect(decideKey("ArrowLeft", "other", PRESENTING)).toBe("prev");
    expect(decideKey("PageUp", "other", PRESENTING)).toBe("prev");
  });

  it("PageDown and PageUp navigate even when a slider (or anything else) has focus", () => {
    for (const kind of KINDS) {
      expect(decideKey("PageDown", kind, PRESENTING), kind).toBe("next");
      expect(decideKey("PageUp", kind, PRESENTING), kind).toBe("prev");
    }
  });

  it("arrows and space are left to a focused slider, control, widget or field", () => {
    for (const kind of KINDS.filter((k) => k !== "other")) {
      for (const key of ["ArrowRight", "ArrowLeft", " "])
        expect(decideKey(key, kind, PRESENTING), `${key} on ${kind}`).toBe("none");
    }
  });

  it("F, B, . and S are commands, except while typing in a text field", () => {
    expect(decideKey("f", "other", PRESENTING)).toBe("fullscreen");
    expect(decideKey("b", "range", PRESENTING)).toBe("blank");
    expect(decideKey(".", "widget", PRESENTING)).toBe("blank");
    expect(decideKey("S", "control", PRESENTING)).toBe("presenter");
    for (const key of ["f", "b", ".", "s", "p"]) expect(decideKey(key, "text", PRESENTING), key).toBe("none");
  });

  it("Q shows the QR code of the current slide, except while typing or outside presentation", () => {
    expect(decideKey("q", "other", PRESENTING)).toBe("qr");
    expect(decideKey("Q", "range", PRESENTING)).toBe("qr");
    expect(decideKey("q", "text", PRESENTING)).toBe("none");
    expect(decideKey("q", "other", READING)).toBe("none");
    expect(decideKey("q", "other", PRESENTING, { ctrl: true })).toBe("none");
    // On a blank screen the slide comes back first, as with B.
    expect(decideKey("q", "other", BLANKED)).toBe("unblank");
  });

  it("Esc leaves presentation, or first lifts the blank screen", () => {
    expect(decideKey("Escape", "other", PRESENTING)).toBe("leave");
    expect(decideKey("Escape", "text", PRESENTING)).toBe("leave");
    expect(decideKey("Escape", "other", BLANKED)).toBe("unblank");
  });

  it("on a blank screen B or a forward key brings the slide back without moving", () => {
    expect(decideKey("b", "other", BLANKED)).toBe("unblank");
    expect(decideKey("PageDown", "range", BLANKED)).toBe("unblank");
  });

  it("leaves Ctrl, ⌘ and Alt combinations to the browser", () => {
    expect(decideKey("PageDown", "other", PRESENTING, { ctrl: true })).toBe("none");
    expect(decideKey("f", "other", PRESENTING, { meta: true })).toBe("none");
    expect(decideKey("p", "other", READING, { alt: true })).toBe("none");
  });
});

describe("the overview key", () => {
  it("O opens the overview while presenting, not in a text field, and unblanks first", () => {
    expect(decideKey("o", "other", PRESENTING)).toBe("overview");
    expect(decideKey("O", "control", PRESENTING)).toBe("overview");
    expect(decideKey("o", "text", PRESENTING)).toBe("none");
    expect(decideKey("o", "other", BLANKED)).toBe("unblank");
    expect(decideKey("o", "other", READING)).toBe("none");
  });
});

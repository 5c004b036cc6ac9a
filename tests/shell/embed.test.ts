import { describe, expect, it } from "vitest";
import { contentHeight, frameResizeMessage, heightChanged } from "../../src/shell/embed";

describe("the embedded page's height", () => {
  it("is the body's box and margins, rounded up: not the frame's own height", () => {
    expect(contentHeight({ height: 554.2, marginTop: 0, marginBottom: 0 })).toBe(555);
    expect(contentHeight({ height: 500, marginTop: 8, marginBottom: 8 })).toBe(516);
  });

  it("ignores what cannot be a length", () => {
    expect(contentHeight({ height: 300, marginTop: Number.NaN, marginBottom: -5 })).toBe(300);
  });

  it("is posted again only when it changes by a pixel or more", () => {
    expect(heightChanged(undefined, 555)).toBe(true);
    expect(heightChanged(555, 555.4)).toBe(false);
    expect(heightChanged(900, 555)).toBe(true);
  });

  it("is posted as Canvas's lti.frameResize message", () => {
    expect(JSON.parse(frameResizeMessage(554.2))).toEqual({ subject: "lti.frameResize", height: 555 });
  });
});

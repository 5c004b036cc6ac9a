import { describe, expect, it } from "vitest";
import { IDENTITY } from "../../../../src/math/quat";
import { vec3 } from "../../../../src/math/vec3";
import { START_VIEW } from "../../../../src/widgets/axis-angle/layout";
import { coverSentence } from "../../../../src/widgets/axis-angle/cover";
import { AXIS_ANGLE_KEYS, summarizeAxisAngle } from "../../../../src/widgets/kit/summaries/axis-angle";

describe("summarizeAxisAngle", () => {
  it("says a quarter turn about the vertical axis, its way round, and where the nose and top end up", () => {
    expect(summarizeAxisAngle({ axis: vec3(0, 1, 0), angle: 90, view: IDENTITY })).toEqual([
      "A turn of 90° (a quarter turn) about the vertical axis, pointing up.",
      "Seen from the axis's tip, it turns counterclockwise.",
      "The nose points straight to the right; the top (tail fin) points straight up.",
    ]);
  });

  it("says the axis as the turned view shows it (the lesson's start: 90° about z, seen from above left)", () => {
    expect(summarizeAxisAngle({ axis: vec3(0, 0, 1), angle: 90, view: START_VIEW })).toEqual([
      "A turn of 90° (a quarter turn) about an axis pointing toward you and to the left.",
      "Seen from the axis's tip, it turns counterclockwise.",
      "The nose points toward you and to the left; the top (tail fin) points to the left and away from you.",
    ]);
  });

  it("keeps the sign of a negative angle and turns the other way round", () => {
    const said = summarizeAxisAngle({ axis: vec3(1, 1, 0), angle: -45, view: IDENTITY });
    expect(said[0]).toBe("A turn of −45° about an axis pointing to the right and up.");
    expect(said[1]).toBe("Seen from the axis's tip, it turns clockwise.");
  });

  it("says no turn at all at θ = 0, with the plane at its start", () => {
    expect(summarizeAxisAngle({ axis: vec3(0, 0, 1), angle: 0, view: IDENTITY })).toEqual([
      "No turn at all.",
      "The nose points straight toward you; the top (tail fin) points straight up.",
    ]);
  });

  it("a half turn about x turns the plane upside down", () => {
    expect(summarizeAxisAngle({ axis: vec3(1, 0, 0), angle: 180, view: IDENTITY })).toEqual([
      "A turn of 180° (a half turn) about the horizontal axis, pointing to the right.",
      "Seen from the axis's tip, it turns counterclockwise.",
      "The nose points straight away from you; the top (tail fin) points straight down.",
    ]);
  });

  it("a sentence stays the same while θ moves within a degree (no jitter during Play)", () => {
    const a = summarizeAxisAngle({ axis: vec3(0, 1, 0), angle: 44.8, view: IDENTITY });
    const b = summarizeAxisAngle({ axis: vec3(0, 1, 0), angle: 45.2, view: IDENTITY });
    expect(a).toEqual(b);
  });

  it("the double-cover demo adds its sentence: at 360° the plane is back but q = −1", () => {
    const said = summarizeAxisAngle({
      axis: vec3(0, 0, 1),
      angle: 360,
      view: IDENTITY,
      cover: coverSentence(360),
    });
    expect(said[0]).toBe(
      "A turn of 360° (a full turn) about the axis through the screen, pointing toward you.",
    );
    expect(said.at(-1)).toMatch(/back at its start, but q = −1/u);
    expect(said[2]).toBe("The nose points straight toward you; the top (tail fin) points straight up.");
  });

  it("lists its keys with N", () => {
    expect(AXIS_ANGLE_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Shift+arrow keys", "N"]);
  });
});

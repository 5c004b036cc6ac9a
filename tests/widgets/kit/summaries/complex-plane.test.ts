import { describe, expect, it } from "vitest";
import { complex } from "../../../../src/math/complex";
import type { ComplexPlaneFacts } from "../../../../src/widgets/kit/summaries/complex-plane";
import {
  complexPlaneKeys,
  summarizeComplexPlane,
  whereInPlane,
} from "../../../../src/widgets/kit/summaries/complex-plane";

const facts = (f: Partial<ComplexPlaneFacts>): ComplexPlaneFacts => ({
  mode: "product",
  z: complex(1, 2),
  w: complex(3, -1),
  theta: 30,
  snap: false,
  ...f,
});

describe("summarizeComplexPlane", () => {
  it("says where z, w and zw are, and that the angles add and the lengths multiply", () => {
    expect(summarizeComplexPlane(facts({}))).toEqual([
      "z is up and slightly to the right, at 63° and 2.2 from the origin.",
      "w is straight to the right, at −18° and 3.2 from the origin.",
      "zw is to the right and up, at 45°: the angles add and the lengths multiply, to 7.1.",
    ]);
  });

  it("says a point up and to the left is at 135°", () => {
    expect(whereInPlane(complex(-1, 1.2))).toBe("up and to the left, at 130° and 1.6 from the origin");
  });

  it("says a sum of angles past 180° wraps by a whole turn", () => {
    const said = summarizeComplexPlane(facts({ z: complex(-1, 1), w: complex(-1, 1) }));
    expect(said[2]).toBe(
      "zw is straight down, at −90°: the angles add (less a whole turn) and the lengths multiply, to 2.",
    );
  });

  it("puts a zero point at the origin, and zw with it", () => {
    const said = summarizeComplexPlane(facts({ z: complex(0, 0) }));
    expect(said[0]).toBe("z is at the origin.");
    expect(said[2]).toBe("zw is at the origin: a product with 0 is 0.");
  });

  it("runs e^(iθ) round the circle with its shadows cos θ and sin θ", () => {
    expect(summarizeComplexPlane(facts({ mode: "euler", theta: 90 }))).toEqual([
      "e^(iθ) is on the unit circle, straight up, at 90°: θ is 90° (a quarter turn).",
      "The shadows of e^(iθ) are cos θ = 0 on the real axis and sin θ = 1 on the imaginary axis.",
    ]);
    expect(summarizeComplexPlane(facts({ mode: "euler", theta: 0 }))[0]).toBe(
      "e^(iθ) is on the unit circle, straight to the right, at 0°: θ is 0°.",
    );
    expect(summarizeComplexPlane(facts({ mode: "euler", theta: 135 }))[1]).toBe(
      "The shadows of e^(iθ) are cos θ = −0.71 on the real axis and sin θ = 0.71 on the imaginary axis.",
    );
  });

  it("turns the letter F by θ in rotate mode, and leaves it at a whole turn", () => {
    expect(summarizeComplexPlane(facts({ mode: "rotate", theta: 180 }))).toEqual([
      "The letter F is turned by 180° (a half turn) about the origin, anticlockwise, and keeps its size: |e^(iθ)| = 1.",
    ]);
    expect(summarizeComplexPlane(facts({ mode: "rotate", theta: 360 }))).toEqual([
      "The letter F is where it started: θ is a whole number of turns.",
    ]);
  });

  it("turns and scales the F by z in scale mode, and says snapping", () => {
    expect(summarizeComplexPlane(facts({ mode: "scale", z: complex(0, 2), snap: true }))).toEqual([
      "z is straight up, at 90° and 2 from the origin.",
      "Multiplying by z turns the letter F by 90° and scales it by 2.",
      "Snapping is on.",
    ]);
    expect(summarizeComplexPlane(facts({ mode: "scale", z: complex(0, 0) }))[1]).toBe(
      "Multiplying by z shrinks the letter F to the origin.",
    );
  });

  it("lists the keys of the points, or of θ's slider where there are no points", () => {
    expect(complexPlaneKeys("product", false).map((k) => k.keys)).toEqual([
      "Arrow keys",
      "Shift+arrow keys",
      "N",
    ]);
    expect(complexPlaneKeys("euler", true)[0]).toEqual({
      keys: "Arrow keys",
      does: "On the θ slider: change θ by 15°.",
    });
  });
});

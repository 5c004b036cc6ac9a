// @vitest-environment happy-dom
import { describe, expect, it } from "vitest";
import { cycleView } from "../../../src/widgets/hamilton-table/cycle-view";

describe("the cycle diagram", () => {
  it("lights the arrow of a product with the cycle, and puts +k in the middle", () => {
    const v = cycleView();
    expect(v.show("i", "j")).toBe("with");
    const on = [...v.figure.querySelectorAll(".cycle-arrow.is-on")].map((g) => g.getAttribute("data-from"));
    expect(on).toEqual(["i"]);
    expect(v.figure.querySelector(".cycle-against")?.classList.contains("is-on")).toBe(false);
    expect(v.figure.querySelector(".cycle-sign")?.textContent).toBe("+k");
    expect(v.figure.querySelector(".cycle-node.is-third")?.getAttribute("data-unit")).toBe("k");
  });

  it("draws a product against the cycle inside the circle, its sign −", () => {
    const v = cycleView();
    expect(v.show("j", "i")).toBe("against");
    expect(v.figure.querySelectorAll(".cycle-arrow.is-on")).toHaveLength(0);
    expect(v.figure.querySelector(".cycle-against")?.classList.contains("is-on")).toBe(true);
    expect(v.figure.querySelector(".cycle-against path")?.getAttribute("d")).toMatch(/ A 27 27 /u);
    expect(v.figure.querySelector(".cycle-sign")?.getAttribute("class")).toBe("cycle-sign is-minus");
    expect(v.figure.querySelector(".hamilton-cycle-text")?.textContent).toMatch(/against the arrows/u);
  });

  it("shows −1 for a square and nothing in the middle for the identity", () => {
    const v = cycleView();
    expect(v.show("k", "k")).toBe("square");
    expect(v.figure.querySelector(".cycle-sign")?.textContent).toBe("−1");
    expect(v.figure.querySelector(".cycle-node.is-from")?.getAttribute("data-unit")).toBe("k");
    expect(v.show("1", "j")).toBe("identity");
    expect(v.figure.querySelector(".cycle-sign")?.textContent).toBe("");
    expect(
      v.figure.querySelectorAll(".cycle-node.is-from, .cycle-node.is-to, .cycle-node.is-third"),
    ).toHaveLength(0);
  });
});

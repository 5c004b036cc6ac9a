// @vitest-environment happy-dom
import { afterEach, describe, expect, it, vi } from "vitest";
import { button, el, onResize, setSvg, svg } from "../../../src/widgets/kit/dom";

describe("kit/dom", () => {
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  it("builds an element with its class, id, text, attributes and children", () => {
    const child = el("span", { text: "x" });
    const p = el(
      "p",
      { className: "a b", id: "p1", attrs: { "aria-live": "polite" }, hidden: true },
      child,
      "tail",
    );
    expect([p.tagName, p.className, p.id, p.getAttribute("aria-live"), p.hidden]).toEqual([
      "P",
      "a b",
      "p1",
      "polite",
      true,
    ]);
    expect(p.innerHTML).toBe("<span>x</span>tail");
  });

  it("makes buttons that never submit the form they sit in", () => {
    let clicks = 0;
    const form = el("form");
    let submitted = false;
    form.addEventListener("submit", (e) => {
      submitted = true;
      e.preventDefault();
    });
    const b = button("Go", "go", () => clicks++);
    form.append(b);
    document.body.append(form);
    b.click();
    expect([clicks, submitted, b.type]).toEqual([1, false, "button"]);
    form.remove();
  });

  it("makes SVG in the SVG namespace and moves its marks", () => {
    const c = svg("circle", { r: 2, cx: 1 });
    const g = svg("g", {}, c);
    expect(g.namespaceURI).toBe("http://www.w3.org/2000/svg");
    setSvg(c, { cx: 5 });
    expect([c.getAttribute("r"), c.getAttribute("cx")]).toEqual(["2", "5"]);
  });

  it("calls back on each resize, and never where the browser has no ResizeObserver", () => {
    const seen: Element[] = [];
    let fire: () => void = () => undefined;
    vi.stubGlobal(
      "ResizeObserver",
      class {
        constructor(cb: () => void) {
          fire = cb;
        }
        observe(t: Element): void {
          seen.push(t);
        }
      },
    );
    const target = el("div");
    let calls = 0;
    onResize(target, () => calls++);
    expect(seen).toEqual([target]);
    fire();
    fire();
    expect(calls).toBe(2);
    vi.stubGlobal("ResizeObserver", undefined);
    expect(() => {
      onResize(target, () => calls++);
    }).not.toThrow();
    expect(calls).toBe(2);
  });
});

// @vitest-environment happy-dom
/**
 * The lifecycle SceneWidget owns, without a GPU: happy-dom has no WebGL, so each view shows
 * its words instead of a picture, which is what a browser without WebGL gets too. What is
 * checked is when views are made and freed.
 */
import { describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import { IDENTITY } from "../../../src/math/quat";
import { el } from "../../../src/widgets/kit/dom";
import { SceneWidget } from "../../../src/widgets/kit/scene-widget";

const builds: string[] = [];
const releases: string[] = [];

interface TestDrag {
  readonly pointer: number;
  readonly x: number;
}

class TestScene extends SceneWidget<"fk-chain", TestDrag> {
  readonly stage = el("div", { className: "kit-stage scene-stage" });
  readonly input = this.takeInput(this.stage, "A test stage");
  readonly heard: string[] = [];
  leaves = 0;
  constructor() {
    super("fk-chain");
  }
  protected setup(): void {
    this.body.append(this.stage);
    this.addScene(
      this.stage,
      { name: "test", halfHeight: 1, label: "A test scene" },
      () => builds.push(`build ${this.state.j1}`),
      () => releases.push("release"),
    );
  }
  protected update(): void {
    this.requestRender();
  }
  protected describe(): string {
    return `j1 = ${this.state.j1}`;
  }
  protected override leave(): void {
    this.leaves++;
  }
  protected override stageKey(e: KeyboardEvent): void {
    this.heard.push(`key ${e.key}`);
  }
  protected override stagePress(e: PointerEvent): TestDrag | undefined {
    // Only a press right of x = 10 grabs something.
    return e.clientX > 10 ? { pointer: e.pointerId, x: e.clientX } : undefined;
  }
  protected override stageMove(e: PointerEvent, d: TestDrag): void {
    this.heard.push(`move ${d.x}→${e.clientX}`);
  }
  protected override stageEnd(d: TestDrag): void {
    this.heard.push(`end ${d.x}`);
  }
  get hasView(): boolean {
    return this.view !== undefined;
  }
  get viewNow(): Quat {
    return this.viewQuat;
  }
  press(init: KeyboardEventInit, viewOnly = false): { key: string | undefined; prevented: boolean } {
    const e = new KeyboardEvent("keydown", { cancelable: true, ...init });
    return { key: this.arrowKey(e, Math.PI / 2, viewOnly), prevented: e.defaultPrevented };
  }
}
customElements.define("test-scene-widget", TestScene);

const task = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

describe("SceneWidget", () => {
  it("builds its view once, says in words that there is no WebGL, and keeps it through a move", async () => {
    builds.length = 0;
    const w = new TestScene();
    w.setAttribute("j1", "45");
    document.body.append(w);
    expect(builds).toEqual(["build 45"]);
    expect(w.hasView).toBe(true);
    expect(w.stage.querySelector(".scene-notice")?.textContent).toMatch(/WebGL/u);
    // A move in the DOM: disconnected and connected in one task.
    const other = document.createElement("div");
    document.body.append(other);
    other.append(w);
    await task();
    expect(w.hasView).toBe(true);
    expect(builds).toEqual(["build 45"]);
    expect(w.leaves).toBe(1);
  });

  it("frees its view when it leaves for good, and builds a new one when it comes back", async () => {
    builds.length = 0;
    releases.length = 0;
    const w = new TestScene();
    document.body.append(w);
    w.remove();
    await task();
    expect(w.hasView).toBe(false);
    expect(releases).toEqual(["release"]);
    expect(w.stage.querySelector("canvas")).toBeNull();
    document.body.append(w);
    expect(w.hasView).toBe(true);
    expect(builds).toEqual(["build 30", "build 30"]);
    expect(w.stage.querySelectorAll("canvas")).toHaveLength(1);
  });

  it("names an attribute the widget does not have instead of dropping it", async () => {
    const notices: string[] = [];
    const seen = new MutationObserver(() => {
      for (const n of document.querySelectorAll(".notice, [role=status], [role=alert]"))
        notices.push(n.textContent);
    });
    seen.observe(document.body, { childList: true, subtree: true, characterData: true });
    const w = new TestScene();
    w.setAttribute("jl", "45");
    document.body.append(w);
    await task();
    seen.disconnect();
    expect(notices.join(" ")).toMatch(
      /ignored the attribute jl, which this widget does not have \(it has j1, j2, j3\)/u,
    );
  });

  it("turns the view with Shift+arrows, hands plain arrows to the widget, and leaves the browser's keys alone", () => {
    const w = new TestScene();
    document.body.append(w);
    expect(w.press({ key: "ArrowLeft" })).toEqual({ key: "ArrowLeft", prevented: true });
    expect(w.viewNow).toEqual(IDENTITY);
    expect(w.press({ key: "ArrowLeft", shiftKey: true })).toEqual({ key: undefined, prevented: true });
    // A quarter turn of the view: w = cos 45°.
    expect(w.viewNow.w).toBeCloseTo(Math.SQRT1_2, 9);
    const turned = w.viewNow;
    expect(w.press({ key: "ArrowUp" }, true)).toEqual({ key: undefined, prevented: true });
    expect(w.viewNow).not.toEqual(turned);
    const before = w.viewNow;
    expect(w.press({ key: "ArrowLeft", altKey: true })).toEqual({ key: undefined, prevented: false });
    expect(w.press({ key: "ArrowRight", ctrlKey: true, shiftKey: true })).toEqual({
      key: undefined,
      prevented: false,
    });
    expect(w.press({ key: "a" })).toEqual({ key: undefined, prevented: false });
    expect(w.viewNow).toEqual(before);
    w.remove();
  });

  it("hands its stage's keys and drags to the widget's stage methods, and names the stage", () => {
    const w = new TestScene();
    document.body.append(w);
    expect([w.stage.getAttribute("role"), w.stage.getAttribute("aria-label"), w.stage.tabIndex]).toEqual([
      "application",
      "A test stage",
      0,
    ]);
    const pointer = (type: string, clientX: number): void => {
      w.stage.dispatchEvent(
        new PointerEvent(type, {
          pointerId: 7,
          pointerType: "touch",
          clientX,
          bubbles: true,
          cancelable: true,
        }),
      );
    };
    w.stage.dispatchEvent(new KeyboardEvent("keydown", { key: "ArrowUp", bubbles: true }));
    pointer("pointerdown", 5); // nothing grabbed: the moves after it are not a drag
    pointer("pointermove", 6);
    pointer("pointerup", 6);
    pointer("pointerdown", 20);
    expect(w.input.drag).toEqual({ pointer: 7, x: 20 });
    pointer("pointermove", 30);
    pointer("pointerup", 30);
    expect(w.input.drag).toBeUndefined();
    expect(w.heard).toEqual(["key ArrowUp", "move 20→30", "end 20"]);
    w.remove();
  });
});

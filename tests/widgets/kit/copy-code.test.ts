// @vitest-environment happy-dom
/**
 * "Copy as code" as a reader meets it (kit/copy-code.ts, added by base.ts): on a real
 * widget (axis-angle) and on a real exercise's worked solution (exercise-rotation), with the
 * clipboard granted, and refused as an LMS frame refuses it.
 */
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import "../../../src/widgets/axis-angle/index";
import "../../../src/widgets/exercise-rotation/index";
import { codeFor } from "../../../src/widgets/kit/code";
import { CODE } from "../../../src/widgets/kit/strings";
import { fromAxisAngle } from "../../../src/math/quat";
import { Z_AXIS } from "../../../src/math/vec3";

function part<T extends Element>(root: Element, selector: string, type: abstract new () => T): T {
  const found = root.querySelector(selector);
  if (!(found instanceof type)) throw new Error(`no ${selector}`);
  return found;
}

function mount(html: string): HTMLElement {
  const holder = document.createElement("div");
  holder.innerHTML = html;
  document.body.append(holder);
  const w = holder.firstElementChild;
  if (!(w instanceof HTMLElement)) throw new Error("nothing mounted");
  return w;
}

function grantClipboard(write: (text: string) => Promise<void>): void {
  Object.defineProperty(navigator, "clipboard", { value: { writeText: write }, configurable: true });
}

const flush = (): Promise<void> => new Promise((r) => setTimeout(r, 0));

beforeAll(() => {
  // The live region's throttle and the URL writer run on timers; none matter here.
  vi.useRealTimers();
});

afterEach(() => {
  document.body.replaceChildren();
});

describe("Copy as code on a widget", () => {
  it("sits beside Reset, opens a panel with the snippet of the state now, and follows the state", () => {
    const w = mount('<axis-angle id="cc" axis="0,0,1" angle="90"></axis-angle>');
    const toggle = part(w, ".widget-controls .widget-code-toggle", HTMLButtonElement);
    expect(toggle.textContent).toBe(CODE.button);
    expect(toggle.nextElementSibling?.classList.contains("widget-reset")).toBe(true);
    const panel = part(w, ".kit-code", HTMLElement);
    expect(toggle.getAttribute("aria-controls")).toBe(panel.id);
    expect(toggle.getAttribute("aria-expanded")).toBe("false");
    expect(panel.hidden).toBe(true);

    toggle.click();
    expect(toggle.getAttribute("aria-expanded")).toBe("true");
    expect(panel.hidden).toBe(false);
    const snippet = part(panel, "textarea", HTMLTextAreaElement);
    expect(snippet.value).toBe(codeFor("three", [{ name: "q", q: fromAxisAngle(Z_AXIS, Math.PI / 2) }]));
    expect(snippet.getAttribute("aria-label")).toBe(CODE.snippet("three.js"));

    // The slider moves the rotation: the open snippet is the new one.
    const slider = part(w, "input[type=range]", HTMLInputElement);
    slider.value = "180";
    slider.dispatchEvent(new Event("input"));
    expect(snippet.value).toContain("new THREE.Quaternion(0, 0, 1, ");

    const target = part(panel, "select", HTMLSelectElement);
    target.value = "unity";
    target.dispatchEvent(new Event("change"));
    expect(snippet.value.split("\n")[0]).toBe(`// ${CODE.convention.unity}`);
    expect(snippet.value).toContain("Quaternion.Euler(0f, 0f, 180f)");

    toggle.click();
    expect(panel.hidden).toBe(true);
    expect(toggle.getAttribute("aria-expanded")).toBe("false");

    // Escape in the panel closes it and gives the focus back to the button.
    toggle.click();
    snippet.focus();
    snippet.dispatchEvent(new KeyboardEvent("keydown", { key: "Escape", bubbles: true }));
    expect(panel.hidden).toBe(true);
    expect(document.activeElement).toBe(toggle);
  });

  it("copies the snippet to the clipboard and says so", async () => {
    const written: string[] = [];
    grantClipboard((text) => {
      written.push(text);
      return Promise.resolve();
    });
    const w = mount('<axis-angle id="cc2" axis="0,1,0" angle="30"></axis-angle>');
    part(w, ".widget-code-toggle", HTMLButtonElement).click();
    const target = part(w, ".kit-code select", HTMLSelectElement);
    target.value = "scipy";
    target.dispatchEvent(new Event("change"));
    part(w, ".kit-code-copy", HTMLButtonElement).click();
    await flush();
    expect(written).toEqual([part(w, ".kit-code textarea", HTMLTextAreaElement).value]);
    expect(written[0]).toContain("Rotation.from_euler('YXZ', [30, 0, 0], degrees=True)");
    expect(part(w, ".kit-code-status", HTMLElement).textContent).toBe(CODE.copied("SciPy"));
  });

  it("where the clipboard is refused (an LMS frame), selects the snippet and says to press Ctrl+C", async () => {
    grantClipboard(() => Promise.reject(new DOMException("Write permission denied.", "NotAllowedError")));
    const w = mount('<axis-angle id="cc3" axis="1,0,0" angle="45"></axis-angle>');
    part(w, ".widget-code-toggle", HTMLButtonElement).click();
    part(w, ".kit-code-copy", HTMLButtonElement).click();
    await flush();
    const snippet = part(w, ".kit-code textarea", HTMLTextAreaElement);
    expect(part(w, ".kit-code-status", HTMLElement).textContent).toBe(CODE.pressCtrlC);
    expect(document.activeElement).toBe(snippet);
    expect([snippet.selectionStart, snippet.selectionEnd]).toEqual([0, snippet.value.length]);
  });
});

describe("Copy as code on an exercise", () => {
  it("appears only once the worked solution is shown, with the solution's rotation", () => {
    const w = mount('<exercise-rotation id="ccx" kind="axis-angle"></exercise-rotation>');
    const shown = (): boolean => w.querySelector<HTMLElement>(".widget-code-toggle")?.hidden === false;
    expect(shown()).toBe(false);
    const hints = part(w, ".er-hint", HTMLButtonElement);
    for (let i = 0; i < 10 && hints.getAttribute("aria-disabled") !== "true"; i++) hints.click();
    expect(hints.textContent).toBe("Solution shown");
    expect(shown()).toBe(true);
    part(w, ".widget-code-toggle", HTMLButtonElement).click();
    // The tool chosen last on the page (SciPy, above) is the one shown: a reader picks it once.
    const snippet = part(w, ".kit-code textarea", HTMLTextAreaElement);
    expect(part(w, ".kit-code select", HTMLSelectElement).value).toBe("scipy");
    expect(snippet.value).toMatch(/^q = Rotation\.from_quat\(\[/mu);
    // And Reset's new problem hides it again, until its own solution is shown.
    part(w, ".widget-reset", HTMLButtonElement).click();
    expect(shown()).toBe(false);
  });
});

// @vitest-environment happy-dom
/**
 * The example in src/widgets/README.md is real code: the same text, to the character, is
 * src/widgets/readme-example/index.ts, which `npm run typecheck` and ESLint check with the
 * rest (its imports obey the layering rule); here it is registered and driven as a student
 * would drive it.
 */
import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { QuarterTurn } from "../../src/widgets/readme-example/index";

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), "../..");

function exampleCode(): string {
  const m = /```ts\n([\s\S]*?)```/u.exec(readFileSync(join(ROOT, "src/widgets/README.md"), "utf8"));
  if (!m?.[1]) throw new Error("src/widgets/README.md has no ```ts example");
  return m[1];
}

describe("the widget README's example", () => {
  it("is about 40 lines of code", () => {
    const lines = exampleCode()
      .split("\n")
      .filter((l) => l.trim() !== "");
    expect(lines.length).toBeGreaterThan(30);
    expect(lines.length).toBeLessThanOrEqual(45);
  });

  it("is the code of src/widgets/readme-example/index.ts, which the typecheck and the lint cover", () => {
    expect(exampleCode()).toBe(readFileSync(join(ROOT, "src/widgets/readme-example/index.ts"), "utf8"));
  });

  it("builds a widget that follows its slider, says its state, and keeps it in the URL", async () => {
    customElements.define("quarter-turn", QuarterTurn);
    const w = document.createElement("quarter-turn");
    w.id = "turn";
    w.setAttribute("angle", "90");
    document.body.append(w);
    const slider = w.querySelector<HTMLInputElement>("input[type=range]");
    const readout = w.querySelector(".kit-values");
    expect(slider?.value).toBe("90");
    expect(readout?.textContent).toBe("θ = 90°, q = (0.7071, 0.0000, 0.0000, 0.7071)");
    // No WebGL in this DOM: the view says so in words, as it would in such a browser.
    expect(w.querySelector(".scene-notice")?.textContent).toMatch(/WebGL/u);
    if (!slider) throw new Error("no slider");
    slider.value = "180";
    slider.dispatchEvent(new Event("input"));
    expect(readout?.textContent).toBe("θ = 180°, q = (0.0000, 0.0000, 0.0000, 1.0000)");
    await new Promise((r) => setTimeout(r, 300));
    expect(new URLSearchParams(location.search).get("turn.angle")).toBe("180");
  }, 60_000);
});

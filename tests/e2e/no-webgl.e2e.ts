/**
 * Without WebGL (old machines, locked-down browsers, some school laptops) a lesson is still
 * a lesson: the prose stays, and each 3D widget says in words why it shows no picture.
 */
import { afterEach, describe, expect, it } from "vitest";
import { WIDGETS, type WidgetName } from "../../src/core/schema";
import { openContext, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { lessonPages } from "./support/site";

const THREE_D = (Object.keys(WIDGETS) as WidgetName[]).filter((n) => WIDGETS[n].needs3d);

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

describe("with WebGL disabled (Chromium --disable-webgl)", () => {
  it("the build has lesson pages to check", () => {
    expect(lessonPages()).not.toEqual([]);
  });

  it.each(lessonPages())("%s keeps its prose, and its 3D widgets say that WebGL is missing", async (path) => {
    open = await openContext({ flavour: "no-webgl" });
    const { page } = open;
    await gotoReady(page, path);
    // Otherwise this would test nothing: the browser must really lack WebGL.
    expect(
      await page.evaluate(() => {
        const c = document.createElement("canvas");
        return c.getContext("webgl2") !== null || c.getContext("webgl") !== null;
      }),
      "WebGL available",
    ).toBe(false);

    const prose = await page.evaluate(() =>
      [...document.querySelectorAll("main section.lesson-section p")]
        .filter((p) => p.checkVisibility() && !p.closest("aside.notes"))
        .map((p) => (p as HTMLElement).innerText.trim())
        .join(" "),
    );
    expect(prose.length, "visible prose, in characters").toBeGreaterThan(500);

    const silent = await page.evaluate(
      (names) =>
        [...document.querySelectorAll(names.join(","))]
          // A widget whose module is not written yet shows the build's description, which
          // cannot know about WebGL; pages.e2e.ts fails on the missing module instead.
          .filter((w) => customElements.get(w.localName) !== undefined)
          .filter((w) => !/WebGL/i.test((w as HTMLElement).innerText))
          .map((w) => `<${w.localName} id="${w.id}">: "${(w as HTMLElement).innerText.slice(0, 80)}"`),
      THREE_D,
    );
    expect(silent, "3D widgets that do not say WebGL is missing").toEqual([]);
    expect(open.pageErrors).toEqual([]);
  });
});

/**
 * <complex-plane> in Chromium, driven as a student does (mouse, keyboard, the URL, a
 * clicker) and read from its text readout: zw on screen must be what src/math's mul says
 * for the z and w on screen.
 */
import type { Page } from "playwright-core";
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, it } from "vitest";
import type { Complex } from "../../../src/math/complex";
import { complex, mul } from "../../../src/math/complex";
import { gotoReady } from "../support/settle";
import { openContext, type Watched } from "../support/browser";
import { requirePage, sectionState, withQuery } from "../support/site";

const LESSON = "lessons/01-complex-numbers.html";
const PLANE = "operations-plane";
const EULER = "euler-plane";
/** The readout shows 4 decimals: a value is right when it is within half of the last digit. */
const SHOWN = 0.5e-4;

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

/** "5 − 2.5i", "−i", "3" as a number: the readout's a + bi. */
function parseCartesian(text: string): Complex {
  const t = text.replace(/−/gu, "-").replace(/\s+/gu, "");
  if (!t.endsWith("i")) return complex(Number(t), 0);
  const m = /^(.*?)([+-]?[\d.]*)i$/u.exec(t);
  if (!m) throw new Error(`not a + bi: ${text}`);
  const c = m[2] ?? "";
  const im = c === "" || c === "+" ? 1 : c === "-" ? -1 : Number(c);
  return complex(m[1] === "" ? 0 : Number(m[1]), im);
}

/** A value from the widget's text readout (the screen reader's), e.g. "zw = 5 + 5i; modulus …". */
async function readValue(page: Page, id: string, name: string): Promise<Complex> {
  const text = await page.locator(`[id="${id}"] .cp-text li[data-value="${name}"]`).textContent();
  // The Cartesian form is the last "= …" before the first ";": "e^(i·30°) = cos 30° + i sin 30° = 0.866 + 0.5i".
  const cartesian = (text ?? "").split(";")[0]?.split("=").slice(1).pop()?.trim();
  if (cartesian === undefined) throw new Error(`no ${name} in the readout: ${text}`);
  return parseCartesian(cartesian);
}

async function readAll(page: Page, id: string): Promise<{ z: Complex; w: Complex; zw: Complex }> {
  return {
    z: await readValue(page, id, "z"),
    w: await readValue(page, id, "w"),
    zw: await readValue(page, id, "zw"),
  };
}

function expectClose(actual: Complex, expected: Complex, what: string): void {
  expect(Math.abs(actual.re - expected.re), `${what}: re ${actual.re} vs ${expected.re}`).toBeLessThanOrEqual(
    SHOWN,
  );
  expect(Math.abs(actual.im - expected.im), `${what}: im ${actual.im} vs ${expected.im}`).toBeLessThanOrEqual(
    SHOWN,
  );
}

async function expectProductRight(page: Page, id: string): Promise<{ z: Complex; w: Complex }> {
  const { z, w, zw } = await readAll(page, id);
  expectClose(zw, mul(z, w), `zw for z = ${z.re} + ${z.im}i, w = ${w.re} + ${w.im}i`);
  return { z, w };
}

async function drag(page: Page, id: string, handle: "z" | "w", dx: number, dy: number): Promise<void> {
  const box = await page.locator(`[id="${id}"] .cp-handle.cp-${handle}`).boundingBox();
  if (!box) throw new Error(`${handle}'s handle is not on screen`);
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
}

describe(`<complex-plane> on ${LESSON}`, () => {
  // The tests that start from the lesson's own state share one load of it; each begins with
  // both widgets' Reset buttons, and checks that they are back where the lesson put them.
  describe("from the lesson's state (one load, Reset before each test)", () => {
    let shared: Watched;
    let page: Page;

    beforeAll(async () => {
      shared = await openContext();
      page = shared.page;
      await gotoReady(page, requirePage(LESSON));
    });
    afterAll(async () => {
      await shared.close();
    });

    beforeEach(async () => {
      for (const id of [PLANE, EULER])
        await page.locator(`[id="${id}"]`).getByRole("button", { name: "Reset", exact: true }).click();
      const { z, w } = await expectProductRight(page, PLANE);
      expectClose(z, complex(1, 2), "z after Reset");
      expectClose(w, complex(3, -1), "w after Reset");
      expect(await page.locator(`[id="${EULER}"] .cp-theta-out`).textContent(), "θ after Reset").toBe("0°");
      await expect.poll(() => page.evaluate(() => location.search), { timeout: 5000 }).toBe("");
    });

    it("dragging z and then w with the mouse moves them, and zw stays mul(z, w)", async () => {
      await page.locator(`[id="${PLANE}"] svg`).scrollIntoViewIfNeeded();
      const start = await expectProductRight(page, PLANE);
      expectClose(start.z, complex(1, 2), "the lesson's z");

      await drag(page, PLANE, "z", 40, 30);
      const afterZ = await expectProductRight(page, PLANE);
      expect(afterZ.z.re, "z moved right").toBeGreaterThan(start.z.re);
      expect(afterZ.z.im, "z moved down").toBeLessThan(start.z.im);
      expect(afterZ.w).toEqual(start.w);

      await drag(page, PLANE, "w", -30, -50);
      const afterW = await expectProductRight(page, PLANE);
      expect(afterW.w.re).toBeLessThan(start.w.re);
      expect(afterW.w.im).toBeGreaterThan(start.w.im);
      expect(afterW.z).toEqual(afterZ.z);
      expect(shared.errors()).toEqual([]);
    });

    it("in the euler mode the plane is no tab stop, and no arrow-key hint shows", async () => {
      const host = page.locator(`[id="${EULER}"]`);
      expect(await host.locator("svg").getAttribute("tabindex")).toBe("-1");
      // Tab from the θ slider onward never lands on the svg.
      await host.locator('input[type="range"]').focus();
      for (let n = 0; n < 6; n++) {
        await page.keyboard.press("Tab");
        const onSvg = await page.evaluate(() => document.activeElement?.tagName.toLowerCase() === "svg");
        expect(onSvg).toBe(false);
      }
      expect(await host.locator(".widget-hint").isHidden()).toBe(true);
      // Play says what it does next by its label alone: no aria-pressed besides.
      const play = host.getByRole("button", { name: /^Play/u });
      await play.click();
      await expect.poll(() => host.locator("button", { hasText: "Pause" }).count()).toBe(1);
      expect(await host.locator("button[aria-pressed]").count()).toBe(0);
      await host.locator("button", { hasText: "Pause" }).click();
      expect(await host.locator("button[aria-pressed]").count()).toBe(0);
      expect(shared.errors()).toEqual([]);
    });

    it("the arrow keys move the focused point by 0.1 (Shift: 0.5), and zw stays mul(z, w)", async () => {
      const z = page.locator(`[id="${PLANE}"] .cp-handle.cp-z`);
      await z.focus();
      await page.keyboard.press("ArrowRight");
      await page.keyboard.press("ArrowRight");
      await page.keyboard.press("Shift+ArrowUp");
      let now = await expectProductRight(page, PLANE);
      expectClose(now.z, complex(1.2, 2.5), "z after →, →, Shift+↑ from 1 + 2i");
      expect(await z.getAttribute("aria-valuetext")).toMatch(/^z = 1\.2 \+ 2\.5i/u);

      await page.locator(`[id="${PLANE}"] .cp-handle.cp-w`).focus();
      await page.keyboard.press("ArrowDown");
      await page.keyboard.press("Shift+ArrowLeft");
      now = await expectProductRight(page, PLANE);
      expectClose(now.w, complex(2.5, -1.1), "w after ↓, Shift+← from 3 − i");
      expect(shared.errors()).toEqual([]);
    });
  });

  it("on a phone a finger drags z without scrolling the page, and a swipe beside the points scrolls", async () => {
    open = await openContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    const svg = page.locator(`[id="${PLANE}"] svg`);
    // At once: the page scrolls smoothly, and a touch must land where the handle is now.
    await svg.evaluate((el) => {
      el.scrollIntoView({ block: "center", behavior: "instant" });
    });
    await page.waitForTimeout(100);
    const cdp = await page.context().newCDPSession(page);
    // Real touch input, so that the browser's own scrolling (and touch-action) takes part.
    async function swipe(x: number, y: number, dx: number, dy: number): Promise<void> {
      await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y }] });
      for (let n = 1; n <= 10; n++) {
        const point = { x: x + (dx * n) / 10, y: y + (dy * n) / 10 };
        await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [point] });
        await page.waitForTimeout(16);
      }
      await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
      await page.waitForTimeout(300);
    }
    const scrollY = () => page.evaluate(() => window.scrollY);

    const before = await readValue(page, PLANE, "z");
    const top = await scrollY();
    const box = await page.locator(`[id="${PLANE}"] .cp-handle.cp-z`).boundingBox();
    if (!box) throw new Error("z's handle is not on screen");
    // Up and to the right: a finger moving up would scroll the page down if it were not kept.
    await swipe(box.x + box.width / 2, box.y + box.height / 2, 30, -60);
    const after = await readValue(page, PLANE, "z");
    expect(after.re, "z followed the finger right").toBeGreaterThan(before.re);
    expect(after.im, "z followed the finger up").toBeGreaterThan(before.im);
    expect(await scrollY(), "the page did not scroll under the drag").toBe(top);

    // Beside the points, near the plane's lower left corner: the page scrolls as anywhere else.
    const plane = await svg.boundingBox();
    if (!plane) throw new Error("the plane is not on screen");
    await swipe(plane.x + plane.width * 0.1, plane.y + plane.height * 0.9, 0, -200);
    expect(await scrollY(), "a swipe beside the points scrolls the page").toBeGreaterThan(top + 50);
    expect(await readValue(page, PLANE, "z")).toEqual(after);
    expect(open.errors()).toEqual([]);
  });

  it("the URL restores z and w, and a moved point is written to the URL and reloads", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(LESSON);
    await gotoReady(page, withQuery(path, `${PLANE}.z=0.5,-1.5,0&${PLANE}.w=2,2,0`));
    const restored = await expectProductRight(page, PLANE);
    expectClose(restored.z, complex(0.5, -1.5), "z from the URL");
    expectClose(restored.w, complex(2, 2), "w from the URL");

    await page.locator(`[id="${PLANE}"] .cp-handle.cp-z`).focus();
    await page.keyboard.press("ArrowUp");
    await expect
      .poll(() => page.evaluate((k) => new URLSearchParams(location.search).get(k), `${PLANE}.z`), {
        timeout: 5000,
      })
      .toBe("0.5,-1.4,0");
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf(LESSON)));
    expectClose((await expectProductRight(page, PLANE)).z, complex(0.5, -1.4), "z after the reload");
    expect(open.errors()).toEqual([]);
  });

  it("a bad URL value is named in a notice, and the lesson's value is kept", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), `${PLANE}.z=1,<b>oops&${PLANE}.snap=maybe`));
    const notices = await page.locator("#notices").innerText();
    expect(notices).toContain(`${PLANE}.z`);
    expect(notices).toContain(`${PLANE}.snap`);
    const { z } = await expectProductRight(page, PLANE);
    expectClose(z, complex(1, 2), "z kept at the lesson's 1 + 2i");
    expect(await page.locator(`[id="${PLANE}"] input[type="checkbox"]`).isChecked()).toBe(false);
    expect(await page.locator("b").filter({ hasText: "oops" }).count()).toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it("in presentation, → steps θ by 30° through one turn before the slide moves on, and ← steps back", async () => {
    open = await openContext({ viewport: { width: 1280, height: 720 } });
    const { page } = open;
    // The plane is on the section's fourth slide (the series, the expansion and the polar form come first).
    await gotoReady(page, `${withQuery(requirePage(LESSON), "present")}#euler-formula.4`);
    expect((await sectionState(page)).currentSlides).toEqual(["euler-formula.4"]);
    const theta = page.locator(`[id="${EULER}"] .cp-theta-out`);
    expect(await theta.textContent()).toBe("0°");
    await page.keyboard.press("ArrowRight");
    expect(await theta.textContent()).toBe("30°");
    expect((await readValue(page, EULER, "eitheta")).re).toBeCloseTo(Math.cos(Math.PI / 6), 4);
    await page.keyboard.press("ArrowLeft");
    expect(await theta.textContent()).toBe("0°");
    for (let n = 0; n < 12; n++) await page.keyboard.press("PageDown");
    expect(await theta.textContent()).toBe("360°");
    expect((await sectionState(page)).currentSlides).toEqual(["euler-formula.4"]);
    await page.keyboard.press("PageDown");
    expect((await sectionState(page)).currentSlides).toEqual(["euler-formula.5"]);
    expect(open.errors()).toEqual([]);
  });
});

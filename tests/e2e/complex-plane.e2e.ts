/**
 * <complex-plane> in Chromium, driven as a student does (mouse, keyboard, the URL, a
 * clicker) and read from its text readout: zw on screen must be what src/math's mul says
 * for the z and w on screen.
 */
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import type { Complex } from "../../src/math/complex";
import { complex, mul } from "../../src/math/complex";
import { gotoSettled, openContext, type Watched } from "./support/browser";
import { requirePage, sectionState, withQuery } from "./support/site";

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
  it("dragging z and then w with the mouse moves them, and zw stays mul(z, w)", async () => {
    open = await openContext();
    const { page } = open;
    await gotoSettled(page, requirePage(LESSON));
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
    expect(open.errors()).toEqual([]);
  });

  it("the arrow keys move the focused point by 0.1 (Shift: 0.5), and zw stays mul(z, w)", async () => {
    open = await openContext();
    const { page } = open;
    await gotoSettled(page, requirePage(LESSON));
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
    expect(open.errors()).toEqual([]);
  });

  it("the URL restores z and w, and a moved point is written to the URL and reloads", async () => {
    open = await openContext();
    const { page } = open;
    const path = requirePage(LESSON);
    await gotoSettled(page, withQuery(path, `${PLANE}.z=0.5,-1.5,0&${PLANE}.w=2,2,0`));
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
    await gotoSettled(page, page.url().slice(page.url().indexOf(LESSON)));
    expectClose((await expectProductRight(page, PLANE)).z, complex(0.5, -1.4), "z after the reload");
    expect(open.errors()).toEqual([]);
  });

  it("a bad URL value is named in a notice, and the lesson's value is kept", async () => {
    open = await openContext();
    const { page } = open;
    await gotoSettled(page, withQuery(requirePage(LESSON), `${PLANE}.z=1,<b>oops&${PLANE}.snap=maybe`));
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
    await gotoSettled(page, `${withQuery(requirePage(LESSON), "present")}#euler-formula`);
    expect((await sectionState(page)).current).toEqual(["euler-formula"]);
    const theta = page.locator(`[id="${EULER}"] .cp-theta-out`);
    expect(await theta.textContent()).toBe("0°");
    await page.keyboard.press("ArrowRight");
    expect(await theta.textContent()).toBe("30°");
    expect((await readValue(page, EULER, "eitheta")).re).toBeCloseTo(Math.cos(Math.PI / 6), 4);
    await page.keyboard.press("ArrowLeft");
    expect(await theta.textContent()).toBe("0°");
    for (let n = 0; n < 12; n++) await page.keyboard.press("PageDown");
    expect(await theta.textContent()).toBe("360°");
    expect((await sectionState(page)).current).toEqual(["euler-formula"]);
    await page.keyboard.press("PageDown");
    expect((await sectionState(page)).current).not.toEqual(["euler-formula"]);
    expect(open.errors()).toEqual([]);
  });
});

/**
 * <gimbal-lock> in Chromium, on lesson 6: the canvas draws; sliders, keys and typing change
 * q exactly as src/math says (read from the widget's text readout); `locked` is reported at
 * pitch ±90° and nowhere else; at the lock yaw and roll do the same thing; the quaternion
 * mode's drag turns q and the Euler readout follows toEuler; bad input is refused in words;
 * the state round trips through the URL; the comparison panel agrees with slerp; nothing is
 * drawn once Play has stopped. Measures the JS time per frame while dragging, and saves
 * screenshots, one of them of the gimbal at the lock. What every 3D widget must do (idle
 * frames, lost context, freeing it, no WebGL) is in kit/scene-widget-suite.ts.
 */
import { AxeBuilder } from "@axe-core/playwright";
import type { Page } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import { toEuler } from "../../../src/math/euler";
import { slerp } from "../../../src/math/interpolate";
import type { Quat } from "../../../src/math/quat";
import { angleBetween, fromAxisAngle, sameRotation } from "../../../src/math/quat";
import { X_AXIS } from "../../../src/math/vec3";
import { arcballTurn } from "../../../src/scene/arcball";
import type { Angles } from "../../../src/widgets/gimbal-lock/gimbal";
import { orientation, turnSeenThrough } from "../../../src/widgets/gimbal-lock/gimbal";
import { PRESETS as PRESETS_OF } from "../../../src/math/convention";
import { RAD_PER_DEG as DEG } from "../../../src/widgets/kit/format";
import { PRESETS } from "../../../src/widgets/gimbal-lock/interp";
import { ARCBALL_RADIUS, HALF_HEIGHT, START_VIEW } from "../../../src/widgets/gimbal-lock/layout";
import { nextFrames, openContext, type Watched } from "../support/browser";

import { numbers } from "../support/numbers";
import { gotoReady } from "../support/settle";
import { requirePage, withQuery } from "../support/site";
import { takingScreenshots, shootPresenting, shootWidgets, themeShots } from "../support/screenshots";

const LESSON = "lessons/06-gimbal-lock.html";
const FREE = "gimbal-free";
const LOCKED = "gimbal-locked";
/** The readout shows four decimals: a value agrees with src/math when within half a unit of the last one. */
const SHOWN = 0.5e-4 + 1e-12;
/** data-exact carries the doubles themselves: only the rounding of a few products separates them from src/math. */
const EXACT = 1e-9;
/** The issue's budget for the JS of one frame while dragging. */
const SHOTS = "/tmp/gimbal-lock";

let open: Watched | undefined;
afterEach(async () => {
  await open?.close();
  open = undefined;
});

interface Readout {
  angles: Angles;
  q: Quat;
  /** q at full precision, from data-exact. */
  exact: Quat;
  lockedText: string;
  dataLocked: string | null;
}

function quatOf(list: number[]): Quat {
  const [w = NaN, x = NaN, y = NaN, z = NaN] = list;
  return { w, x, y, z };
}

async function readout(page: Page, id: string): Promise<Readout> {
  const li = (name: string) => page.locator(`[id="${id}"] .gl-state li[data-value="${name}"]`);
  const angle = async (name: string): Promise<number> =>
    numbers((await li(name).textContent()) ?? "")[0] ?? NaN;
  const qText = (await li("q").textContent()) ?? "";
  const exactText = (await li("q").getAttribute("data-exact")) ?? "";
  return {
    angles: { yaw: await angle("yaw"), pitch: await angle("pitch"), roll: await angle("roll") },
    q: quatOf(numbers(qText)),
    exact: quatOf(exactText.split(",").map(Number)),
    lockedText: (await li("locked").textContent()) ?? "",
    dataLocked: await page.locator(`[id="${id}"]`).getAttribute("data-locked"),
  };
}

function expectQ(actual: Quat, expected: Quat, tolerance = SHOWN): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(Math.abs(actual[k] - expected[k]), `q.${k}: ${actual[k]} vs ${expected[k]}`).toBeLessThanOrEqual(
      tolerance,
    );
}

/** In Euler mode, the q shown is fromEuler of the angles shown, and the text is the exact value rounded. */
/** An angle in degrees in (−180°, 180°], as the lock's combination is read out. */
function wrap(deg: number): number {
  const r = deg - 360 * Math.floor((deg + 180) / 360);
  return r === -180 ? 180 : r;
}

function expectConsistent(r: Readout): void {
  expectQ(r.q, r.exact);
  expectQ(r.exact, orientation(r.angles), EXACT);
}

async function ready(page: Page, id: string): Promise<void> {
  const w = page.locator(`[id="${id}"]`);
  await w.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => customElements.get("gimbal-lock") !== undefined);
  await expect.poll(() => w.locator(".gl-state li").count()).toBeGreaterThan(0);
}

async function frameEntries(page: Page, name = "frame:gimbal-lock"): Promise<number[]> {
  return page.evaluate((n) => (window.rotationsFrames?.entries(n) ?? []).map((e) => e.duration), name);
}

async function allFrames(page: Page): Promise<number> {
  return page.evaluate(
    () =>
      (window.rotationsFrames?.entries("frame:gimbal-lock") ?? []).length +
      (window.rotationsFrames?.entries("frame:gimbal-lock-compare") ?? []).length,
  );
}

async function typeAngle(page: Page, id: string, name: string, text: string): Promise<void> {
  const field = page.locator(`[id="${id}-${name}-typed"]`);
  await field.fill(text);
  await field.press("Enter");
}

/** A camera-plane point (scene units) of the widget's stage, in screen pixels. */
async function stageGeometry(page: Page, id: string) {
  const box = await page.locator(`[id="${id}"] .gl-stage canvas`).boundingBox();
  if (!box) throw new Error("no canvas box");
  const s = (2 * HALF_HEIGHT) / box.height;
  return {
    box,
    toScene: (x: number, y: number) => ({
      x: (x - (box.x + box.width / 2)) * s,
      y: (box.y + box.height / 2 - y) * s,
    }),
  };
}

describe(`<gimbal-lock> on ${LESSON}`, () => {
  it("starts where the lesson says, with q = fromEuler, and draws", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    let r = await readout(page, FREE);
    expect(r.angles).toEqual({ yaw: 30, pitch: 20, roll: 10 });
    expectConsistent(r);
    expect(r.dataLocked).toBe("false");
    expect(r.lockedText).toMatch(/^locked: no/u);
    // The convention is stated on screen, in words and as the product.
    await expect
      .poll(() => page.locator(`[id="${FREE}"] .gl-convention`).innerText())
      .toMatch(/yaw ψ about Y, then pitch ϑ about the turned X, then roll φ about the new Z/u);
    await expect.poll(async () => (await frameEntries(page)).length).toBeGreaterThan(0);

    await ready(page, LOCKED);
    r = await readout(page, LOCKED);
    expect(r.angles).toEqual({ yaw: 30, pitch: 90, roll: 0 });
    expectConsistent(r);
    expect(r.dataLocked).toBe("true");
    expect(r.lockedText).toMatch(/^locked: yes: at pitch \+90°, only ψ − φ = 30\.0000° matters/u);
    expect(open.errors()).toEqual([]);
  });

  it("changes q as fromEuler says when the sliders move by keyboard and when angles are typed", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    const yaw = page.locator(`[id="${FREE}-yaw"]`);
    await yaw.focus();
    for (let i = 0; i < 3; i++) await yaw.press("ArrowRight");
    let r = await readout(page, FREE);
    expect(r.angles.yaw).toBe(33);
    expectConsistent(r);
    expectQ(r.exact, orientation({ yaw: 33, pitch: 20, roll: 10 }), EXACT);

    const roll = page.locator(`[id="${FREE}-roll"]`);
    await roll.focus();
    await roll.press("ArrowLeft");
    await typeAngle(page, FREE, "pitch", "−45.5");
    r = await readout(page, FREE);
    expect(r.angles).toEqual({ yaw: 33, pitch: -45.5, roll: 9 });
    expectConsistent(r);
    // The typed value reached the slider too.
    expect(await page.locator(`[id="${FREE}-pitch"]`).getAttribute("aria-valuetext")).toBe("−45.5°");
    expect(open.errors()).toEqual([]);
  });

  it("reports locked at pitch ±90° and not at 0°, 45°, 89°, 89.9°, 89.9999°, −89° or −89.9°", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    for (const p of ["0", "45", "89", "89.9", "89.9999", "−89", "−89.9"]) {
      await typeAngle(page, FREE, "pitch", p);
      const r = await readout(page, FREE);
      expect(r.angles.pitch, p).toBe(Number(p.replace("\u2212", "-")));
      expect(r.dataLocked, `data-locked at pitch ${p}`).toBe("false");
      expect(r.lockedText, `readout at pitch ${p}`).toMatch(/^locked: no/u);
      expectConsistent(r);
    }
    for (const [p, combination, value] of [
      ["90", "ψ − φ", "20.0000"],
      ["−90", "ψ \\+ φ", "40.0000"],
    ] as const) {
      await typeAngle(page, FREE, "pitch", p);
      const r = await readout(page, FREE);
      expect(r.dataLocked, `data-locked at pitch ${p}`).toBe("true");
      expect(r.lockedText).toMatch(
        new RegExp(`^locked: yes: .*only ${combination} = ${value}° matters`, "u"),
      );
      expectConsistent(r);
    }
    // The near-lock warning band is visibly distinct, in words too.
    await typeAngle(page, FREE, "pitch", "85");
    expect(await page.locator(`[id="${FREE}"]`).getAttribute("data-near-lock")).toBe("true");
    await expect
      .poll(() => page.locator(`[id="${FREE}"] .gl-badge`).innerText())
      .toMatch(/near gimbal lock/iu);
    // The slider's End key and the button reach the lock as well.
    const slider = page.locator(`[id="${FREE}-pitch"]`);
    await slider.focus();
    await slider.press("End");
    expect((await readout(page, FREE)).dataLocked).toBe("true");
    await page.locator(`[id="${FREE}"] button`, { hasText: "Pitch to 0°" }).click();
    expect((await readout(page, FREE)).dataLocked).toBe("false");
    await page.locator(`[id="${FREE}"] button`, { hasText: "Pitch to −90° (lock)" }).click();
    expect((await readout(page, FREE)).dataLocked).toBe("true");
    await expect.poll(() => page.locator(`[id="${FREE}"] .gl-badge`).innerText()).toMatch(/gimbal lock/iu);
    expect(open.errors()).toEqual([]);
  });

  it("at the lock, one degree more yaw is one degree less roll: one degree of freedom is gone", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, LOCKED);
    await page.locator(`[id="${LOCKED}-yaw"]`).press("ArrowRight");
    const byYaw = await readout(page, LOCKED);
    expect(byYaw.angles).toEqual({ yaw: 31, pitch: 90, roll: 0 });
    await page.locator(`[id="${LOCKED}"] .widget-reset`).click();
    await page.locator(`[id="${LOCKED}-roll"]`).press("ArrowLeft");
    const byRoll = await readout(page, LOCKED);
    expect(byRoll.angles).toEqual({ yaw: 30, pitch: 90, roll: -1 });
    expect(sameRotation(byYaw.exact, byRoll.exact, EXACT), "the same orientation").toBe(true);
    // Away from the lock the same two moves give orientations 2 sin(1°/2)… apart: not the same.
    await page.locator(`[id="${LOCKED}-pitch"]`).press("ArrowLeft");
    const at89 = await readout(page, LOCKED);
    const yawMore = orientation({ ...at89.angles, yaw: at89.angles.yaw + 1 });
    const rollLess = orientation({ ...at89.angles, roll: at89.angles.roll - 1 });
    expect(angleBetween(yawMore, rollLess) / DEG).toBeGreaterThan(0.01);

    // In every Euler order of the toolbar's switch (issue 16), on this page: the rotation is
    // kept, the rings are named by the order, and the lock is its middle angle at ±90°, where
    // the first and the last angle merge: their sum (XYZ) or their difference (Unity, ZYX).
    const orders = [
      ["three", PRESETS_OF.three, "x (outer)", "x + z", 1],
      ["unity", PRESETS_OF.unity, "y (outer)", "y − z", -1],
      ["ros", PRESETS_OF.ros, "z (outer)", "z − x", -1],
    ] as const;
    for (const [preset, c, outer, combination, sign] of orders) {
      const before = await readout(page, LOCKED);
      await page.locator("select[name=convention]").selectOption(preset);
      await expect
        .poll(() => page.locator(`[id="${LOCKED}"] .gl-angle-yaw label`).innerText())
        .toMatch(outer);
      const after = await readout(page, LOCKED);
      expect(sameRotation(after.exact, before.exact, 1e-6), `${preset}: the same rotation`).toBe(true);
      expectQ(after.exact, orientation(after.angles, c), SHOWN);
      await page.locator(`[id="${LOCKED}"] .gl-lock-buttons button`).first().click();
      const locked = await readout(page, LOCKED);
      expect(locked.angles.pitch).toBe(90);
      expect(locked.dataLocked, `${preset}: locked at the middle angle's 90°`).toBe("true");
      const { yaw, roll } = locked.angles;
      expect(locked.lockedText).toMatch(new RegExp(`only ${combination.replace("+", "\\+")} = `, "u"));
      expect(numbers(locked.lockedText.split("=")[1] ?? "")[0]).toBeCloseTo(wrap(yaw + sign * roll), 3);
      // Five degrees more of the first angle and the last turned so the sum (or difference) stays: the same rotation.
      const merged = orientation({ yaw: yaw + 5, pitch: 90, roll: roll - sign * 5 }, c);
      expect(sameRotation(locked.exact, merged, 1e-5), `${preset}: one degree of freedom is gone`).toBe(true);
    }
    const last = await readout(page, LOCKED);
    await page.locator("select[name=convention]").selectOption("course");
    await expect
      .poll(() => page.locator(`[id="${LOCKED}"] .gl-angle-yaw label`).innerText())
      .toMatch("Yaw ψ");
    const back = await readout(page, LOCKED);
    expect(sameRotation(back.exact, last.exact, 1e-6)).toBe(true);
    expectConsistent(back);
    expect(open.errors()).toEqual([]);
  });

  it("turns q freely by dragging the plane in quaternion mode, the Euler readout following toEuler", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    await page.locator(`[id="${FREE}-mode-quaternion"]`).check();
    expect(await page.locator(`[id="${FREE}"]`).getAttribute("data-mode")).toBe("quaternion");
    const start = await readout(page, FREE);
    const { box, toScene } = await stageGeometry(page, FREE);
    const from = { x: Math.round(box.x + box.width / 2), y: Math.round(box.y + box.height / 2) };
    const to = { x: from.x + Math.round(box.width * 0.2), y: from.y - Math.round(box.height * 0.15) };
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:gimbal-lock");
    });
    const steps = 40;
    for (let i = 1; i <= steps; i++) {
      await page.mouse.move(
        Math.round(from.x + ((to.x - from.x) * i) / steps),
        Math.round(from.y + ((to.y - from.y) * i) / steps),
      );
    }
    await nextFrames(page, 2);
    await page.mouse.up();
    const durations = await frameEntries(page);
    expect(durations.length, "frames drawn during the drag").toBeGreaterThan(5);
    const mean = durations.reduce((a, b) => a + b, 0) / durations.length;
    const sorted = [...durations].sort((a, b) => a - b);
    const p95 = sorted[Math.floor(sorted.length * 0.95)] ?? NaN;
    console.log(
      `gimbal-lock frame JS time while dragging: ${durations.length} frames, mean ${mean.toFixed(2)} ms, p95 ${p95.toFixed(2)} ms, max ${Math.max(...durations).toFixed(2)} ms`,
    );
    // The figure is reported, not asserted: speed is judged by `npm run bench:frames`.

    const r = await readout(page, FREE);
    // The arcball's turn from the press to the release, seen through the view, applied to q.
    const turn = arcballTurn(toScene(from.x, from.y), toScene(to.x, to.y), ARCBALL_RADIUS);
    const expected = turnSeenThrough(START_VIEW, turn, orientation(start.angles));
    expect(angleBetween(r.exact, expected) / DEG, "q is the arcball's").toBeLessThan(1e-6);
    expect(angleBetween(r.exact, start.exact) / DEG, "the plane turned").toBeGreaterThan(10);
    expectQ(r.q, r.exact);
    // The sliders and rings show toEuler(q), to the four decimals shown.
    const e = toEuler(r.exact);
    expect(Math.abs(r.angles.yaw - e.yaw / DEG)).toBeLessThanOrEqual(SHOWN);
    expect(Math.abs(r.angles.pitch - e.pitch / DEG)).toBeLessThanOrEqual(SHOWN);
    expect(Math.abs(r.angles.roll - e.roll / DEG)).toBeLessThanOrEqual(SHOWN);
    expect(Number(await page.locator(`[id="${FREE}-yaw"]`).inputValue())).toBe(Math.round(r.angles.yaw));
    expect(open.errors()).toEqual([]);
  });

  it("turns q by 5° about the screen's horizontal for ↓ in quaternion mode, and the rings jump over the pole", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    await page.locator(`[id="${FREE}-mode-quaternion"]`).check();
    await typeAngle(page, FREE, "pitch", "88");
    const before = await readout(page, FREE);
    expect(await page.locator(`[id="${FREE}"] li[data-value="jump"]`).count()).toBe(0);
    const stage = page.locator(`[id="${FREE}"] .gl-stage`);
    await stage.focus();
    // From (30°, 88°, 10°), ↓ carries the nose (2° from straight down) past the pole.
    await stage.press("ArrowDown");
    const r = await readout(page, FREE);
    const expected = turnSeenThrough(START_VIEW, fromAxisAngle(X_AXIS, 5 * DEG), before.exact);
    expect(angleBetween(r.exact, expected) / DEG).toBeLessThan(1e-6);
    expect(angleBetween(r.exact, before.exact) / DEG).toBeCloseTo(5, 6);
    // The plane turned 5°; the Euler reading swung yaw and roll by more than 150° each.
    const e = toEuler(r.exact);
    expect(Math.abs(r.angles.yaw - e.yaw / DEG)).toBeLessThanOrEqual(SHOWN);
    expect(Math.abs(r.angles.roll - e.roll / DEG)).toBeLessThanOrEqual(SHOWN);
    expect(Math.abs(r.angles.yaw - before.angles.yaw)).toBeGreaterThan(150);
    await expect
      .poll(() => page.locator(`[id="${FREE}"] li[data-value="jump"]`).innerText())
      .toMatch(/^the rings jumped: yaw by 163\.\d° and roll by 163\.\d° while the plane turned 5°$/u);
    expect(open.errors()).toEqual([]);
  });

  it("keeps its angles and says why when a typed angle is not one", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    const before = await readout(page, FREE);
    const error = page.locator(`[id="${FREE}-pitch-error"]`);
    await typeAngle(page, FREE, "pitch", "abc");
    await expect.poll(() => error.textContent()).toMatch(/^Not a pitch: .+\. Pitch is still 20°\.$/u);
    expect(await page.locator(`[id="${FREE}-pitch-typed"]`).getAttribute("aria-invalid")).toBe("true");
    await typeAngle(page, FREE, "pitch", "100");
    await expect.poll(() => error.textContent()).toMatch(/Pitch goes from −90° to 90°/u);
    await typeAngle(page, FREE, "yaw", "π/2");
    await expect
      .poll(() => page.locator(`[id="${FREE}-yaw-error"]`).textContent())
      .toMatch(/degrees .*not radians/u);
    const after = await readout(page, FREE);
    expect(after.angles).toEqual(before.angles);
    expectQ(after.exact, before.exact, 0);
    // Escape puts the field back; a good value clears the message.
    await page.locator(`[id="${FREE}-yaw-typed"]`).press("Escape");
    expect(await page.locator(`[id="${FREE}-yaw-typed"]`).inputValue()).toBe("30");
    await typeAngle(page, FREE, "pitch", "10");
    expect(await error.textContent()).toBe("");
    expect((await readout(page, FREE)).angles.pitch).toBe(10);
    expect(open.errors()).toEqual([]);
  });

  it("round trips its state through the URL, quaternion mode included", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(
      page,
      withQuery(
        requirePage(LESSON),
        `${FREE}.yaw=45&${FREE}.pitch=-30&${FREE}.roll=12.5&${FREE}.mode=quaternion`,
      ),
    );
    await ready(page, FREE);
    let r = await readout(page, FREE);
    expect(r.angles).toEqual({ yaw: 45, pitch: -30, roll: 12.5 });
    expect(await page.locator(`[id="${FREE}"]`).getAttribute("data-mode")).toBe("quaternion");
    await page.locator(`[id="${FREE}-yaw"]`).press("ArrowLeft");
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${FREE}.yaw=44`);
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    await ready(page, FREE);
    r = await readout(page, FREE);
    expect(r.angles).toEqual({ yaw: 44, pitch: -30, roll: 12.5 });
    expectQ(r.exact, orientation({ yaw: 44, pitch: -30, roll: 12.5 }), EXACT);
    expect(await page.locator(`[id="${FREE}"]`).getAttribute("data-mode")).toBe("quaternion");
    // Reset goes back to the lesson's own state and clears the widget's keys.
    await page.locator(`[id="${FREE}"] .widget-reset`).click();
    expect((await readout(page, FREE)).angles).toEqual({ yaw: 30, pitch: 20, roll: 10 });
    await expect.poll(() => page.evaluate(() => location.search)).not.toContain(`${FREE}.`);
    expect(open.errors()).toEqual([]);
  });

  it("walks the pitch into the lock on presentation steps, then lets the slides move on", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, requirePage(LESSON));
    await ready(page, FREE);
    const pitches: number[] = [];
    for (let i = 0; i < 8; i++) {
      const used = await page.evaluate(
        (id) => (document.getElementById(id) as unknown as { step(d: 1 | -1): boolean }).step(1),
        FREE,
      );
      if (!used) break;
      pitches.push((await readout(page, FREE)).angles.pitch);
    }
    expect(pitches).toEqual([30, 60, 80, 89, 90]);
    expect((await readout(page, FREE)).dataLocked).toBe("true");
    const back: number[] = [];
    for (let i = 0; i < 8; i++) {
      const used = await page.evaluate(
        (id) => (document.getElementById(id) as unknown as { step(d: 1 | -1): boolean }).step(-1),
        FREE,
      );
      if (!used) break;
      back.push((await readout(page, FREE)).angles.pitch);
    }
    // Back out to the lesson's own 20°, and no further: then ← goes to the previous slide.
    expect(back).toEqual([89, 80, 60, 30, 20]);
  });

  it("plays Euler-angle interpolation and slerp side by side, agreeing with src/math", async () => {
    open = await openContext();
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), `${FREE}.path=over`));
    await ready(page, FREE);
    await page.locator(`[id="${FREE}"] .gl-compare summary`).click();
    await expect
      .poll(async () => (await frameEntries(page, "frame:gimbal-lock-compare")).length)
      .toBeGreaterThan(0);
    const li = (name: string) => page.locator(`[id="${FREE}"] .gl-compare-readout li[data-value="${name}"]`);
    const p = PRESETS.over;
    const exactOf = async (name: string): Promise<Quat> =>
      quatOf(((await li(name).getAttribute("data-exact")) ?? "").split(",").map(Number));
    // t = 0.5 (the schema's default): slerp has the nose straight up, at the lock; the angles keep pitch −60°.
    expectQ(await exactOf("slerp"), slerp(orientation(p.a), orientation(p.b), 0.5), EXACT);
    expectQ(await exactOf("euler"), orientation({ yaw: 0, pitch: -60, roll: 90 }), EXACT);
    expect(await li("slerp").innerText()).toMatch(/ϑ = −90\.0000°/u);
    expect(await li("euler").innerText()).toMatch(/ϑ = −60\.0000°/u);
    expect(await li("lengths").innerText()).toMatch(
      /347\.7° in all along the Euler path and 60\.0° along slerp's/u,
    );
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${FREE}.compare=true`);

    const scrub = page.locator(`[id="${FREE}-t"]`);
    await scrub.focus();
    await scrub.press("Home");
    expectQ(await exactOf("slerp"), orientation(p.a), EXACT);

    // Play runs to t = 1, then nothing more is drawn.
    await page.locator(`[id="${FREE}"] .gl-play`).click();
    await expect.poll(() => li("t").innerText(), { timeout: 10_000 }).toBe("t = 1.00");
    expect(sameRotation(await exactOf("slerp"), orientation(p.b), EXACT)).toBe(true);
    await nextFrames(page, 3);
    const before = await allFrames(page);
    await page.waitForTimeout(1000);
    expect((await allFrames(page)) - before, "frames drawn in 1 s after Play ended").toBe(0);
    expect(open.errors()).toEqual([]);
  });

  it("plays in tenths, without motion, when the reader prefers reduced motion", async () => {
    open = await openContext({ reducedMotion: "reduce" });
    const { page } = open;
    await gotoReady(page, withQuery(requirePage(LESSON), `${FREE}.compare=true&${FREE}.t=0`));
    await ready(page, FREE);
    const t = page.locator(`[id="${FREE}"] .gl-compare-readout li[data-value="t"]`);
    await page.locator(`[id="${FREE}"] .gl-play`).click();
    const seen = new Set<string>();
    for (const deadline = Date.now() + 9000; Date.now() < deadline && !seen.has("t = 1.00");) {
      seen.add(await t.innerText());
      await page.waitForTimeout(100);
    }
    expect(seen.has("t = 1.00"), `reached the end; saw ${[...seen].join(", ")}`).toBe(true);
    for (const s of seen) expect(s, "every t shown is a tenth").toMatch(/^t = \d\.\d0$/u);
    expect(open.errors()).toEqual([]);
  });

  it.each([
    { theme: "light", colorScheme: "light" },
    { theme: "dark", colorScheme: "dark" },
    { theme: "projector", colorScheme: "dark" },
  ] as const)(
    "has no axe violation with the comparison open, in quaternion mode near the lock ($theme)",
    async ({ theme, colorScheme }) => {
      open = await openContext({ colorScheme });
      const { page } = open;
      await gotoReady(
        page,
        withQuery(
          requirePage(LESSON),
          `theme=${theme}&${FREE}.compare=true&${FREE}.mode=quaternion&${FREE}.pitch=88`,
        ),
      );
      await ready(page, FREE);
      // A jump line, an error message and the near-lock badge, so that all of them are audited.
      const stage = page.locator(`[id="${FREE}"] .gl-stage`);
      await stage.focus();
      await stage.press("ArrowDown");
      await typeAngle(page, FREE, "roll", "x");
      await expect.poll(() => page.locator(`[id="${FREE}"] li[data-value="jump"]`).count()).toBe(1);
      expect(await page.locator(`[id="${FREE}"]`).getAttribute("data-near-lock")).toBe("true");
      const results = await new AxeBuilder({ page })
        .include(`[id="${FREE}"]`)
        .withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"])
        .analyze();
      expect(
        results.violations.map(
          (v) => `${v.id}: ${v.help} — ${v.nodes.map((n) => n.target.join(" ")).join(" | ")}`,
        ),
      ).toEqual([]);
    },
  );

  it.runIf(takingScreenshots)(
    "looks right: light, dark, projector, phone, presentation, and at the lock",
    async () => {
      const prepare = (id: string) => (page: Page) => ready(page, id);
      await shootWidgets(
        SHOTS,
        [
          ...themeShots(LESSON, FREE),
          {
            name: "compare",
            lesson: LESSON,
            id: FREE,
            query: `theme=light&${FREE}.compare=true&${FREE}.t=0.3`,
          },
          { name: "at-lock", lesson: LESSON, id: LOCKED, query: "theme=light" },
          { name: "at-lock-dark", lesson: LESSON, id: LOCKED, query: "theme=dark" },
          { name: "locked-projector", lesson: LESSON, id: LOCKED, query: "theme=projector" },
        ].map((s) => ({ ...s, prepare: prepare(s.id) })),
      );
      await shootPresenting(SHOTS, "present", LESSON, "lock.3", LOCKED, prepare(LOCKED));
    },
  );
});

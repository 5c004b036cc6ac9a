/**
 * The closing lesson's three widgets in Chromium, on one shared page load where the tests
 * allow it: <rotation-average> (the straddling preset puts the naive mean far off and
 * Markley's on the centre, as src/math says; a drag turns a member; frame cost; no idle
 * frames), <fk-chain> (the readout is q1 q2 q3 and the sum of rotated offsets, checked with
 * src/math), <ik-ccd> (reaches a reachable target in N iterations, says so for one out of
 * reach and one at the base, URL round trip), no-WebGL fallback text, and screenshots
 * under /tmp/closing/.
 */
import { numbers } from "./support/numbers";
import { mkdirSync, writeFileSync } from "node:fs";
import type { Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { markleyMean, naiveMean } from "../../src/math/average";
import type { Quat } from "../../src/math/quat";
import { angleBetween, fromAxisAngle, mul, neg, rotate } from "../../src/math/quat";
import type { Vec3 } from "../../src/math/vec3";
import * as V from "../../src/math/vec3";
import { solve, TOLERANCE } from "../../src/widgets/ik-ccd/ccd";
import { presetMembers } from "../../src/widgets/rotation-average/cluster";
import { HALF_HEIGHT as KIN_HALF_HEIGHT, LIFT, START_VIEW as KIN_VIEW } from "../../src/scene/arm-layout";
import { HALF_HEIGHT, MEMBER_AT } from "../../src/widgets/rotation-average/layout";
import { gotoReady } from "./support/settle";
import { nextFrames, openContext, type Watched } from "./support/browser";
import { requirePage, withQuery } from "./support/site";
import { takingScreenshots } from "./support/screenshots";

const LESSON = "lessons/08-conclusions.html";
const AVG = "average";
const FK = "fk";
const IK = "ik";
/** The readouts show four decimals: a value agrees with src/math within half a unit of the last. */
const SHOWN = 0.5e-4 + 1e-12;
const DEG = Math.PI / 180;

async function line(page: Page, id: string, name: string): Promise<string> {
  return (await page.locator(`[id="${id}"] li[data-value="${name}"]`).textContent()) ?? "";
}

/** The first "(w, x, y, z)" of a readout line: a quaternion, w first. */
async function quatIn(page: Page, id: string, name: string): Promise<Quat> {
  const groups = [...(await line(page, id, name)).matchAll(/\(([^()]*)\)/gu)].map((m) => numbers(m[1] ?? ""));
  const [w = NaN, x = NaN, y = NaN, z = NaN] = groups.find((g) => g.length === 4) ?? [];
  return { w, x, y, z };
}

/** The numbers after the "=" or ":" of a readout line: a vector. */
async function vecIn(page: Page, id: string, name: string): Promise<Vec3> {
  const text = await line(page, id, name);
  const [x = NaN, y = NaN, z = NaN] = numbers(text.slice(text.lastIndexOf("(")));
  return V.vec3(x, y, z);
}

function expectQ(actual: Quat, expected: Quat, tolerance = SHOWN): void {
  for (const k of ["w", "x", "y", "z"] as const)
    expect(Math.abs(actual[k] - expected[k]), k).toBeLessThanOrEqual(tolerance);
}

function expectV(actual: Vec3, expected: Vec3, tolerance = SHOWN): void {
  for (const k of ["x", "y", "z"] as const)
    expect(Math.abs(actual[k] - expected[k]), k).toBeLessThanOrEqual(tolerance);
}

async function frames(page: Page, name: string): Promise<number[]> {
  return page.evaluate(
    (n) => (window.rotationsFrames?.entries(`frame:${n}`) ?? []).map((e) => e.duration),
    name,
  );
}

async function wake(page: Page, id: string, name: string): Promise<void> {
  await page.locator(`[id="${id}"]`).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => customElements.get(n) !== undefined, name);
  await expect.poll(async () => (await frames(page, name)).length).toBeGreaterThan(0);
}

describe(`the closing lesson's widgets on ${LESSON}`, () => {
  let open: Watched;
  let page: Page;

  beforeAll(async () => {
    open = await openContext();
    page = open.page;
    await gotoReady(page, requirePage(LESSON));
  });

  afterAll(async () => {
    await open.close();
  });

  it("draws all three canvases", async () => {
    await wake(page, AVG, "rotation-average");
    await wake(page, FK, "fk-chain");
    await wake(page, IK, "ik-ccd");
    expect(open.errors()).toEqual([]);
  });

  it("averaging: the straddling preset puts the naive mean far off and Markley's on the centre", async () => {
    const w = page.locator(`[id="${AVG}"]`);
    await w.scrollIntoViewIfNeeded();
    await w.locator('button[data-preset="straddle"]').click();
    const members = presetMembers("straddle");
    const markley = await quatIn(page, AVG, "markley");
    const naive = await quatIn(page, AVG, "naive");
    expectQ(markley, markleyMean(members));
    expectQ(naive, naiveMean(members));
    const [between = NaN] = numbers(await line(page, AVG, "between"));
    expect(Math.abs(between - angleBetween(markleyMean(members), naiveMean(members)) / DEG)).toBeLessThan(
      SHOWN,
    );
    expect(between, "the naive mean is far off").toBeGreaterThan(170);
    // Markley's is the mean of the same cluster without the minus signs: the tight one.
    expectQ(markley, markleyMean(presetMembers("tight")));
    expect(await line(page, AVG, "m2")).toMatch(/stored as −q/u);
    // "Store it as −q" on member 2 brings it back to the mean's side: Markley's does not move.
    await w.locator(".ra-pick input[value='1']").check();
    await w.locator(".ra-negate").click();
    expectQ(await quatIn(page, AVG, "markley"), markley);
    expectQ(await quatIn(page, AVG, "m2"), neg(members[1] ?? markley));
    expect(open.errors()).toEqual([]);
  });

  it("averaging: dragging a member turns it, both means follow src/math, and idle draws nothing", async () => {
    const w = page.locator(`[id="${AVG}"]`);
    await w.locator('button[data-preset="wide"]').click();
    const box = await w.locator("canvas").boundingBox();
    if (!box) throw new Error("no canvas box");
    const s = box.height / (2 * HALF_HEIGHT);
    const at = MEMBER_AT[0] ?? { x: 0, y: 0 };
    const cx = box.x + box.width / 2 + at.x * s;
    const cy = box.y + box.height / 2 - at.y * s;
    const before = await quatIn(page, AVG, "m1");
    await page.evaluate(() => {
      window.rotationsFrames?.clear("frame:rotation-average");
    });
    await page.mouse.move(cx - 0.2 * s, cy);
    await page.mouse.down();
    const steps = 30;
    for (let i = 1; i <= steps; i++)
      await page.mouse.move(cx - 0.2 * s + (0.7 * s * i) / steps, cy - (0.2 * s * i) / steps);
    await nextFrames(page, 2);
    await page.mouse.up();
    const durations = await frames(page, "rotation-average");
    expect(durations.length, "frames drawn during the drag").toBeGreaterThan(5);
    const mean = durations.reduce((a, b) => a + b, 0) / durations.length;
    console.log(
      `rotation-average frame JS time while dragging: ${durations.length} frames, mean ${mean.toFixed(2)} ms, max ${Math.max(...durations).toFixed(2)} ms`,
    );
    const after = await quatIn(page, AVG, "m1");
    expect(angleBetween(before, after) / DEG, "member 1 turned").toBeGreaterThan(5);
    const shown: Quat[] = [];
    for (let i = 1; i <= 6; i++) shown.push(await quatIn(page, AVG, `m${i}`));
    // The members are shown to four decimals: their mean agrees to a few units of the last.
    expectQ(await quatIn(page, AVG, "markley"), markleyMean(shown), 5e-4);
    expectQ(await quatIn(page, AVG, "naive"), naiveMean(shown), 5e-4);
    await page.waitForTimeout(300);
    const count = (await frames(page, "rotation-average")).length;
    await page.waitForTimeout(1000);
    expect((await frames(page, "rotation-average")).length - count, "frames drawn in 1 s of idleness").toBe(
      0,
    );
    expect(open.errors()).toEqual([]);
  });

  it("forward kinematics: the readout is q1 q2 q3 and the sum of the rotated offsets", async () => {
    const w = page.locator(`[id="${FK}"]`);
    await w.scrollIntoViewIfNeeded();
    const sliders = w.locator("input[type=range]");
    await sliders.nth(0).focus();
    for (let i = 0; i < 5; i++) await sliders.nth(0).press("ArrowRight");
    await sliders.nth(2).focus();
    for (let i = 0; i < 10; i++) await sliders.nth(2).press("ArrowLeft");
    const q1 = fromAxisAngle(V.Y_AXIS, 35 * DEG);
    const q2 = fromAxisAngle(V.X_AXIS, 40 * DEG);
    const q3 = fromAxisAngle(V.X_AXIS, -70 * DEG);
    const Q2 = mul(q1, q2);
    const Q3 = mul(Q2, q3);
    const tip = V.add(
      V.add(rotate(q1, V.vec3(0, 1.2, 0)), rotate(Q2, V.vec3(0, 1, 0))),
      rotate(Q3, V.vec3(0, 0.8, 0)),
    );
    expectQ(await quatIn(page, FK, "q1"), q1);
    expectQ(await quatIn(page, FK, "q3"), q3);
    expectQ(await quatIn(page, FK, "orientation"), Q3);
    expectV(await vecIn(page, FK, "position"), tip);
    expect(open.errors()).toEqual([]);
  });

  it("inverse kinematics: an unreachable target stretches the arm, one at the base is named, a bad one kept", async () => {
    const w = page.locator(`[id="${IK}"]`);
    await w.scrollIntoViewIfNeeded();
    const field = w.locator(".kin-target input");
    await field.fill("5, 1, -2");
    await field.press("Enter");
    await expect.poll(() => w.locator(".kin-status").textContent()).toMatch(/Out of reach/u);
    for (let i = 0; i < 6; i++) await w.locator(".ik-step").click();
    const far = solve(V.vec3(5, 1, -2), 6);
    const [d = NaN] = numbers(await line(page, IK, "distance"));
    expect(Math.abs(d - far.distance)).toBeLessThanOrEqual(SHOWN);
    expect(await line(page, IK, "end")).not.toMatch(/NaN/u);
    await field.fill("0, 0, 0");
    await field.press("Enter");
    await expect.poll(() => w.locator(".kin-status").textContent()).toMatch(/at the base/u);
    await field.fill("1, two, 3");
    await field.press("Enter");
    await expect.poll(() => w.locator(".kin-error").textContent()).toMatch(/Not a target/u);
    expectV(await vecIn(page, IK, "target"), V.ZERO);
    expect(open.errors()).toEqual([]);
  });

  it("inverse kinematics: reaches a reachable target within tolerance in 45 iterations, and round trips the URL", async () => {
    open.clear();
    await gotoReady(
      page,
      withQuery(requirePage(LESSON), `${IK}.target=-1,1.5,0.8&${IK}.steps=44`) + "#next-weeks",
    );
    await wake(page, IK, "ik-ccd");
    const w = page.locator(`[id="${IK}"]`);
    await w.locator(".ik-step").click();
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`${IK}.steps=45`);
    await page.reload();
    await gotoReady(page, page.url().slice(page.url().indexOf("lessons/")));
    await w.scrollIntoViewIfNeeded();
    expect(numbers(await line(page, IK, "iterations"))[0]).toBe(45);
    const target = V.vec3(-1, 1.5, 0.8);
    const s = solve(target, 45);
    expect(s.distance).toBeLessThanOrEqual(TOLERANCE);
    expectV(await vecIn(page, IK, "end"), s.end);
    const [d = NaN] = numbers(await line(page, IK, "distance"));
    expect(d).toBeLessThanOrEqual(TOLERANCE);
    expect(await w.locator(".kin-status").textContent()).toMatch(/^Reached/u);
    expect(open.errors()).toEqual([]);
  });

  it("drags the IK target and turns the FK view drawing frames as they go, and nothing while idle", async () => {
    const figures: string[] = [];
    for (const [id, name] of [
      [IK, "ik-ccd"],
      [FK, "fk-chain"],
    ] as const) {
      const w = page.locator(`[id="${id}"]`);
      await w.scrollIntoViewIfNeeded();
      const box = await w.locator("canvas").boundingBox();
      if (!box) throw new Error("no canvas box");
      const s = box.height / (2 * KIN_HALF_HEIGHT);
      // The IK target is grabbed where the widget draws it: turned by the view, lowered by LIFT.
      const c = V.add(rotate(KIN_VIEW, V.vec3(-1, 1.5, 0.8)), V.vec3(0, -LIFT, 0));
      const from = id === IK ? { x: c.x, y: c.y } : { x: 0.3, y: 0.2 };
      const sx = box.x + box.width / 2 + from.x * s;
      const sy = box.y + box.height / 2 - from.y * s;
      await page.evaluate((n) => {
        window.rotationsFrames?.clear(`frame:${n}`);
      }, name);
      await page.mouse.move(sx, sy);
      await page.mouse.down();
      for (let i = 1; i <= 30; i++) await page.mouse.move(sx + (0.8 * s * i) / 30, sy + (0.3 * s * i) / 30);
      await nextFrames(page, 2);
      await page.mouse.up();
      const durations = await frames(page, name);
      expect(durations.length, `${name}: frames drawn during the drag`).toBeGreaterThan(5);
      const mean = durations.reduce((a, b) => a + b, 0) / durations.length;
      figures.push(
        `${name} frame JS time while dragging: ${durations.length} frames, mean ${mean.toFixed(2)} ms, max ${Math.max(...durations).toFixed(2)} ms`,
      );
    }
    console.log(figures.join("\n"));
    const moved = await vecIn(page, IK, "target");
    expect(V.distance(moved, V.vec3(-1, 1.5, 0.8)), "the target moved with the pointer").toBeGreaterThan(0.5);
    // The arm follows: the shown end effector is solve() for the shown target.
    expectV(await vecIn(page, IK, "end"), solve(moved, 45).end);
    await page.waitForTimeout(300);
    const names = ["rotation-average", "fk-chain", "ik-ccd"];
    const counts = await Promise.all(names.map((n) => frames(page, n)));
    await page.waitForTimeout(1000);
    for (const [i, n] of names.entries())
      expect((await frames(page, n)).length - (counts[i]?.length ?? 0), `${n}: frames in 1 s idle`).toBe(0);
    expect(open.errors()).toEqual([]);
  });
});

describe(`${LESSON} without WebGL`, () => {
  it("says in words that WebGL is missing, and keeps every readout", async () => {
    const open = await openContext({ flavour: "no-webgl" });
    try {
      await gotoReady(open.page, requirePage(LESSON));
      for (const id of [AVG, FK, IK]) {
        const w = open.page.locator(`[id="${id}"]`);
        await w.scrollIntoViewIfNeeded();
        await expect.poll(() => w.innerText()).toMatch(/needs WebGL/u);
      }
      await open.page.locator(`[id="${AVG}"] button[data-preset="straddle"]`).click();
      const [between = NaN] = numbers(await line(open.page, AVG, "between"));
      expect(between).toBeGreaterThan(170);
      expect(open.errors()).toEqual([]);
    } finally {
      await open.close();
    }
  });
});

describe.runIf(takingScreenshots)(`${LESSON} looks right`, () => {
  // One test per look, each with its own load and its own time limit: on a loaded machine
  // the seven loads in one test outlasted the limit.
  const shots = [
    {
      name: "light",
      query: `theme=light&${AVG}.preset=straddle&${IK}.steps=6`,
      viewport: { width: 1280, height: 800 },
    },
    { name: "dark", query: `theme=dark&${IK}.steps=6`, viewport: { width: 1280, height: 800 } },
    {
      name: "projector",
      query: `theme=projector&${IK}.target=5,1,-2&${IK}.steps=60`,
      viewport: { width: 1280, height: 800 },
    },
    { name: "phone", query: "theme=light", viewport: { width: 390, height: 844 } },
  ];
  it.each(shots)("screenshots in the $name look", async (s) => {
    mkdirSync("/tmp/closing", { recursive: true });
    const open = await openContext({ viewport: s.viewport });
    try {
      await gotoReady(open.page, withQuery(requirePage(LESSON), s.query));
      for (const id of [AVG, FK, IK]) {
        const w = open.page.locator(`[id="${id}"]`);
        await w.scrollIntoViewIfNeeded();
        await w.locator("canvas").waitFor();
        await nextFrames(open.page, 3);
        writeFileSync(`/tmp/closing/${s.name}-${id}.png`, await w.screenshot());
      }
    } finally {
      await open.close();
    }
  });

  it("screenshots in presentation", async () => {
    mkdirSync("/tmp/closing", { recursive: true });
    const open = await openContext({ viewport: { width: 1280, height: 720 } });
    try {
      for (const [section, id] of [
        ["averaging", AVG],
        ["next-weeks", FK],
        ["next-weeks", IK],
      ] as const) {
        await gotoReady(open.page, `${withQuery(requirePage(LESSON), "present")}#${section}`);
        await open.page.locator(`[id="${id}"]`).scrollIntoViewIfNeeded();
        await open.page.locator(`[id="${id}"] canvas`).waitFor();
        await nextFrames(open.page, 3);
        writeFileSync(`/tmp/closing/present-${id}.png`, await open.page.screenshot());
      }
    } finally {
      await open.close();
    }
  });
});

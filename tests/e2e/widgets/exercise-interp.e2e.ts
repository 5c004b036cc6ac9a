/**
 * The checked exercises of lessons 5 to 8 in Chromium, as a student uses them: each
 * recognised mistake gets its own hint, bad input a message with nothing lost, the right
 * answer success and a score in the progress store, a variant and answers survive the URL,
 * and the course map shows the results. Lean: one context for the whole file (the progress
 * store carries over to the course map) and one load per lesson, plus one reload.
 */
import { mkdirSync } from "node:fs";
import { resolve } from "node:path";
import type { Locator, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { Quat } from "../../../src/math/quat";
import * as Q from "../../../src/math/quat";
import { slerp } from "../../../src/math/interpolate";
import { markleyMean, naiveMean } from "../../../src/math/average";
import type { GimbalProblem, Problem } from "../../../src/widgets/exercise-interp/problems";
import {
  candidates,
  problemFor,
  problemIn,
  shortWayAnswer,
  shortestArcAnswer,
  unitPair,
} from "../../../src/widgets/exercise-interp/problems";
import { question } from "../../../src/widgets/exercise-interp/feedback";
import { quatToConvention } from "../../../src/math/convention";
import { PRESETS } from "../../../src/math/convention";
import { setComponentOrder } from "../../../src/widgets/kit/format";
import { gotoSettled, openContext, type Watched } from "../support/browser";
import { SCREENSHOTS as SHOTS } from "../support/screenshots";
import { requirePage, withQuery } from "../support/site";

const PROGRESS_KEY = "rotations.progress.v1";

let open: Watched;
let page: Page;
beforeAll(async () => {
  open = await openContext();
  page = open.page;
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await open.close();
});

/** A quaternion as a student types it: four decimals. */
const typed = (q: Quat): string => [q.w, q.x, q.y, q.z].map((c) => c.toFixed(4)).join(", ");

const widget = (id: string): Locator => page.locator(`[id="${id}"]`);
const input = (id: string, label: RegExp): Locator => widget(id).getByRole("textbox", { name: label });
function messageOf(field: Locator): Promise<string> {
  return field.evaluate((el) => {
    const id = (el.getAttribute("aria-describedby") ?? "").split(" ")[0] ?? "";
    return document.getElementById(id)?.textContent ?? "";
  });
}
async function check(id: string): Promise<void> {
  await widget(id).getByRole("button", { name: "Check" }).click();
}
async function stored(id: string): Promise<{ score: number; max: number } | undefined> {
  return page.evaluate(
    ([k, ex]) =>
      (
        JSON.parse(localStorage.getItem(k!) ?? "{}") as {
          exercises?: Record<string, { score: number; max: number }>;
        }
      ).exercises?.[ex!],
    [PROGRESS_KEY, id],
  );
}
const param = (key: string): Promise<string | null> =>
  page.evaluate((k) => new URLSearchParams(location.search).get(k), key);

async function load(path: string, query = ""): Promise<void> {
  requirePage(path);
  // The exercises are 2D widgets that load at once: no need to wake the 3D ones on the page.
  await gotoSettled(page, query === "" ? path : withQuery(path, query), { wake: false });
  open.clear();
}

describe("lesson 5: the shortest-arc quaternion", () => {
  const ID = "exercise-shortest-arc";
  const q = () => input(ID, /^q =/u);

  it("names each mistake, keeps bad input, accepts −q and the answer, and records 1 of 1", async () => {
    await load("lessons/05-shortest-arc.html");
    await widget(ID).scrollIntoViewIfNeeded();
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(
      "Give the unit quaternion that turns a = (1, 0, 0) onto the direction of b = (0, 2, 0) by the shortest arc.",
    );

    const bad = "(0.7071, 0, 0, 0.7q71)";
    await q().fill(bad);
    await check(ID);
    expect(await messageOf(q())).toMatch(/^I cannot read this: /u);
    expect(await q().inputValue()).toBe(bad);
    expect(await q().getAttribute("aria-invalid")).toBe("true");
    expect(await stored("05-shortest-arc/melax")).toBeUndefined();

    const hints: [string, RegExp][] = [
      ["2.8284, 0, 0, 0.7071", /^This is the slide's \(2s, r\/s\)/u],
      ["0.7071, 0, 0, 1.4142", /^The angle is right, but the axis a × b was not normalized/u],
      ["0.7071, 0, 0, -0.7071", /^This turns b onto a/u],
      ["0, 0, 0, 1", /^This uses the full angle θ/u],
      ["1.4142, 0, 0, 1.4142", /^The direction is right, but \|answer\| = 2/u],
    ];
    for (const [answer, hint] of hints) {
      await q().fill(answer);
      await q().press("Enter");
      expect(await messageOf(q())).toMatch(hint);
    }
    expect(await stored("05-shortest-arc/melax")).toEqual(expect.objectContaining({ score: 0, max: 1 }));

    await q().fill("-√2/2 - √2/2k");
    await check(ID);
    expect(await messageOf(q())).toMatch(/^Right: this is −q/u);
    await q().fill("(√2/2, 0, 0, √2/2)");
    await check(ID);
    expect(await messageOf(q())).toBe("Right.");
    expect(await stored("05-shortest-arc/melax")).toEqual(expect.objectContaining({ score: 1, max: 1 }));
    await widget(ID).screenshot({ path: resolve(SHOTS, "exercise-interp-shortest-arc.png") });

    // A worse try of new numbers keeps the best score.
    await widget(ID).getByRole("button", { name: "New numbers" }).click();
    await q().fill("1, 0, 0, 0");
    await check(ID);
    expect(await stored("05-shortest-arc/melax")).toEqual(expect.objectContaining({ score: 1, max: 1 }));
    expect(open.errors()).toEqual([]);
  });

  it("a variant and its answer survive the URL, and are checked again on load", async () => {
    await expect.poll(() => param(`${ID}.variant`), { timeout: 5000 }).not.toBeNull();
    const seed = Number(await param(`${ID}.variant`));
    const p = problemFor("shortest-arc", seed) as Extract<Problem, { kind: "shortest-arc" }>;
    const given = await widget(ID).locator(".ei-given").textContent();
    const answer = typed(shortestArcAnswer(p));
    await q().fill(answer);
    await check(ID);
    expect(await messageOf(q())).toBe("Right.");
    await expect.poll(() => param(`${ID}.a1`), { timeout: 5000 }).toBe(answer);
    await page.reload();
    await page.waitForFunction(() => customElements.get("exercise-interp") !== undefined);
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(given);
    expect(await q().inputValue()).toBe(answer);
    expect(await messageOf(q())).toBe("Right.");

    // Unity's convention from the toolbar: a and b posed in its axes, the typed answer kept as
    // the same rotation (still right), Unity's x, y, z, w right and in the URL; then back.
    await page.selectOption("select[name=convention]", "unity");
    setComponentOrder("xyzw");
    try {
      expect(await widget(ID).locator(".ei-given").textContent()).toBe(question(problemIn(p, "unity")));
    } finally {
      setComponentOrder("wxyz");
    }
    expect(await messageOf(q())).toBe("Right.");
    const inUnity = quatToConvention(shortestArcAnswer(p), PRESETS.unity)
      .map((c) => c.toFixed(4))
      .join(", ");
    await q().fill(inUnity);
    await check(ID);
    expect(await messageOf(q())).toBe("Right.");
    await expect.poll(() => param(`${ID}.a1`), { timeout: 5000 }).toBe(inUnity);
    expect(await param("convention")).toBe("unity");
    await page.selectOption("select[name=convention]", "course");
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(given);
    expect(await messageOf(q())).toBe("Right.");
    await widget(ID).getByRole("button", { name: "Reset" }).click();
    expect(await q().inputValue()).toBe("");
    await expect.poll(() => page.evaluate(() => location.search), { timeout: 5000 }).not.toContain(`${ID}.`);
    expect(open.errors()).toEqual([]);
  });
});

describe("lesson 6: gimbal lock", () => {
  const ID = "exercise-gimbal";
  const deg = () => widget(ID).getByRole("textbox");
  const radio = (name: string) => widget(ID).getByRole("radio", { name });
  const lockedMessage = () => widget(ID).locator(`[id="${ID}-locked-message"]`).textContent();

  it("89° called locked gets its own hint, from a link with the answer in it", async () => {
    // A variant at ±89°, restored from the URL with "locked: yes" already chosen.
    const seed = [...Array(9999).keys()]
      .map((n) => n + 1)
      .find((n) => Math.abs((problemFor("gimbal", n) as GimbalProblem).pitch) === 89)!;
    await load(
      "lessons/06-gimbal-lock.html",
      `${ID}.variant=${seed}&${ID}.locked=yes&${ID}.combination=sum&${ID}.deg=5`,
    );
    await widget(ID).scrollIntoViewIfNeeded();
    expect(await radio("Yes, locked").isChecked()).toBe(true);
    expect(await lockedMessage()).toMatch(/^Close, but not locked: at −?89°/u);
    expect(open.errors()).toEqual([]);
  });

  it("the lesson's case: missed lock, sum for difference, the sign, bad input, then 2 of 2", async () => {
    await widget(ID).getByRole("button", { name: "Reset" }).click();
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(
      "Yaw 30°, pitch 90°, roll 10°. Is this configuration in gimbal lock?",
    );
    expect(await radio("Yes, locked").isChecked()).toBe(false);

    await radio("No, not locked").check();
    await deg().fill("0");
    await check(ID);
    expect(await lockedMessage()).toMatch(/^Pitch is exactly 90°/u);

    await radio("Yes, locked").check();
    await radio("yaw + roll").check();
    await deg().fill("40");
    await check(ID);
    expect(await messageOf(deg())).toMatch(/^Yaw and roll turn about one axis, but in which sense\?/u);

    await radio("yaw − roll").check();
    await deg().fill("-20");
    await check(ID);
    expect(await messageOf(deg())).toMatch(/^The size is right, the sign is not/u);

    await deg().fill("2o");
    await check(ID);
    expect(await messageOf(deg())).toMatch(/^I cannot read this: /u);
    expect(await deg().inputValue()).toBe("2o");
    expect(await radio("yaw − roll").isChecked()).toBe(true);

    // What a Spanish phone keyboard gives: a decimal comma, and º for the degree sign.
    expect(await deg().getAttribute("inputmode")).toBeNull();
    expect(await deg().getAttribute("placeholder")).not.toMatch(/\d/u);
    for (const typed of ["20,0", "20º"]) {
      await deg().fill(typed);
      await check(ID);
      expect(await messageOf(deg()), typed).toBe("Right.");
    }
    await deg().fill("20°");
    await check(ID);
    expect(await messageOf(deg())).toBe("Right.");
    expect(await widget(ID).locator(".ei-summary").textContent()).toBe("All right.");
    expect(await stored("06-gimbal-lock/lock")).toEqual(expect.objectContaining({ score: 2, max: 2 }));
    await widget(ID).screenshot({ path: resolve(SHOTS, "exercise-interp-gimbal.png") });

    // three.js's Euler order is 'XYZ': the exercise keeps the course's yaw, pitch and roll, says
    // so, and still judges the same answers right.
    await page.selectOption("select[name=convention]", "three");
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(
      "Yaw 30°, pitch 90°, roll 10°. Is this configuration in gimbal lock? These are the course's yaw, pitch and roll (intrinsic Y, then X, then Z), whatever Euler order the toolbar is set to.",
    );
    expect(await messageOf(deg())).toBe("Right.");
    await page.selectOption("select[name=convention]", "course");
    expect(await widget(ID).locator(".ei-given").textContent()).toBe(
      "Yaw 30°, pitch 90°, roll 10°. Is this configuration in gimbal lock?",
    );
    expect(open.errors()).toEqual([]);
  });

  it("is described by what this exercise asks, gimbal lock alone, and by where the student is", async () => {
    // The lesson's case, answered right in the link: it is checked again on load.
    await load("lessons/06-gimbal-lock.html", `${ID}.locked=yes&${ID}.combination=difference&${ID}.deg=20`);
    const w = widget(ID);
    await w.scrollIntoViewIfNeeded();
    expect(await w.locator(".widget-description").textContent()).toBe(
      "A checked exercise (lesson 6): whether a yaw, pitch and roll are in gimbal lock, and what is left. Answer, check it, and get a hint for each common mistake.",
    );
    const summary = (): Promise<string> =>
      w.evaluate(
        (el) => document.getElementById(el.getAttribute("aria-describedby") ?? "")?.textContent ?? "",
      );
    const asks =
      "The exercise asks whether the yaw, pitch and roll given are in gimbal lock, then for an angle: the combination of yaw and roll that still matters if locked, or how far pitch is from the lock if not.";
    expect(await summary()).toBe(`${asks} The lesson's numbers. Last check: both right.`);
    await w.getByRole("button", { name: "Reset" }).click();
    expect(await summary()).toBe(`${asks} The lesson's numbers. Not checked yet.`);
    expect(open.errors()).toEqual([]);
  });
});

describe("lesson 7: the short way", () => {
  const ID = "exercise-short-way";
  const end = () => input(ID, /^slerp heads for/u);
  const at = () => input(ID, /^slerp at t =/u);

  it("nlerp in place of slerp gets its own hint (a variant with t ≠ ½, from the URL)", async () => {
    const seed = [...Array(9999).keys()]
      .map((n) => n + 1)
      .find((n) =>
        candidates(problemFor("short-way", n) as Exclude<Problem, GimbalProblem>, "at").some(
          (c) => c.id === "nlerp",
        ),
      )!;
    const p = problemFor("short-way", seed) as Extract<Problem, { kind: "short-way" }>;
    const nl = candidates(p, "at").find((c) => c.id === "nlerp")!.value;
    await load("lessons/07-interpolation.html", `${ID}.variant=${seed}`);
    await widget(ID).scrollIntoViewIfNeeded();
    await end().fill(typed(shortWayAnswer(p).end));
    await at().fill(typed(nl));
    await check(ID);
    expect(await messageOf(end())).toBe("Right.");
    expect(await messageOf(at())).toMatch(/^This is nlerp: normalized lerp/u);
    expect(open.errors()).toEqual([]);
  });

  it("the lesson's case: the long way, lerp unnormalized, the slides' −p, then 2 of 2", async () => {
    await widget(ID).getByRole("button", { name: "Reset" }).click();
    const p = problemFor("short-way", 0) as Extract<Problem, { kind: "short-way" }>;
    const { p: from, q } = unitPair(p);
    const right = shortWayAnswer(p);
    expect(Q.dot(from, q)).toBeLessThan(0);

    await end().fill(typed(q));
    await at().fill(typed(slerp(from, q, 0.5, { shortest: false })));
    await check(ID);
    expect(await messageOf(end())).toMatch(/^This goes the long way round: p·q < 0/u);
    expect(await messageOf(at())).toMatch(/^This goes the long way round/u);

    await end().fill(typed(right.end));
    await at().fill(typed(Q.scale(Q.add(from, right.end), 0.5)));
    await check(ID);
    expect(await messageOf(at())).toMatch(/^This is lerp's \(1 − t\)p \+ t q/u);

    // The slides' way: keep q and start from −p.
    await end().fill(typed(q));
    await at().fill(typed(slerp(Q.neg(from), q, 0.5)));
    await check(ID);
    expect(await messageOf(end())).toMatch(/^Right, the slides' way/u);
    expect(await stored("07-interpolation/short-way")).toEqual(expect.objectContaining({ score: 2, max: 2 }));

    await end().fill(typed(right.end));
    await at().fill(typed(right.at));
    await check(ID);
    expect([await messageOf(end()), await messageOf(at())]).toEqual(["Right.", "Right."]);
    await widget(ID).screenshot({ path: resolve(SHOTS, "exercise-interp-short-way.png") });
    expect(open.errors()).toEqual([]);
  });
});

describe("lesson 8: the mean of three rotations", () => {
  const ID = "exercise-average";
  const mean = () => input(ID, /^mean =/u);

  it("the naive mean gets its hint, Markley's mean is right and recorded", async () => {
    await load("lessons/08-conclusions.html");
    await widget(ID).scrollIntoViewIfNeeded();
    const p = problemFor("average", 0) as Extract<Problem, { kind: "average" }>;
    await mean().fill(typed(naiveMean(p.qs)));
    await check(ID);
    expect(await messageOf(mean())).toMatch(/^This is the average of the components as given/u);
    await mean().fill(typed(markleyMean(p.qs)));
    await check(ID);
    expect(await messageOf(mean())).toBe("Right.");
    const section = await widget(ID).evaluate((el) => el.closest("section")?.id ?? "");
    expect(await stored(`08-conclusions/${section}`)).toEqual(expect.objectContaining({ score: 1, max: 1 }));
    await widget(ID)
      .getByRole("button", { name: /^Show a hint/u })
      .click();
    expect(await widget(ID).locator(".ei-step").count()).toBe(1);
    await widget(ID).screenshot({ path: resolve(SHOTS, "exercise-interp-average.png") });
    expect(open.errors()).toEqual([]);
  });
});

describe("the course map", () => {
  it("shows each lesson's exercise result from the progress store", async () => {
    await load("index.html");
    const label = (slug: string) => page.locator(`[data-progress-for="${slug}"]`).textContent();
    // By the exercise's title, not its section's id.
    expect(await label("05-shortest-arc")).toMatch(/\. The shortest arc from a to b: 1 of 1\.$/u);
    expect(await label("06-gimbal-lock")).toMatch(/\. Gimbal lock or not: 2 of 2\.$/u);
    expect(await label("07-interpolation")).toMatch(/\. Slerp's short way: 2 of 2\.$/u);
    expect(await label("08-conclusions")).toMatch(/\. The mean of three rotations: 1 of 1\.$/u);
    expect(open.errors()).toEqual([]);
  });
});

/**
 * Every widget described in words, read where a screen reader reads it: the accessibility
 * tree (CDP Accessibility.getPartialAXTree), not the DOM. Each widget is a named group whose
 * description is its summary; the description follows the state (here: the lesson's state,
 * then another one from the URL); Play on slerp-sphere gives the live region at most one
 * message per 2 s; a keyboard turn of a 3D view says the new viewpoint; `?` opens the
 * keyboard help with the focused demo's keys, and Escape gives the focus back.
 */
import type { CDPSession, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { openContext, site, type Watched } from "./support/browser";
import { gotoReady } from "./support/settle";
import { requirePage, withQuery } from "./support/site";

/**
 * A second state for each widget, through one of its URL keys: [key, value, value when the
 * lesson's instance already has the first]. Every kind of widget of the course is here.
 */
const OTHER_STATE: Readonly<Record<string, readonly (readonly [string, string, string])[]>> = {
  // z for the modes that show z, θ for the one that shows e^(iθ).
  "complex-plane": [
    ["z", "-1,1,0", "1,-1,0"],
    ["theta", "150", "-60"],
  ],
  "hamilton-table": [["row", "k", "j"]],
  "quat-calculator": [["p", "0,1,0,0", "0,0,0,1"]],
  "exercise-product": [["variant", "7", "8"]],
  "exercise-rotation": [["variant", "7", "8"]],
  "exercise-interp": [["variant", "7", "8"]],
  "axis-angle": [["angle", "180", "45"]],
  "rotate-vector": [["p", "0,1,0", "0,0,1"]],
  "compose-order": [["s", "0", "2"]],
  "shortest-arc": [["b", "0,0,1", "-1,0,0"]],
  "gimbal-lock": [["pitch", "90", "0"]],
  "slerp-sphere": [["t", "0.1", "0.9"]],
  "rotation-average": [["preset", "straddle", "wide"]],
  "fk-chain": [["j1", "-90", "90"]],
  "ik-ccd": [["steps", "30", "0"]],
  "convention-table": [["yaw", "-90", "90"]],
};

/** The lessons that hold, between them, every kind of widget. */
const LESSONS = [
  "lessons/01-complex-numbers.html",
  "lessons/02-quaternion-algebra.html",
  "lessons/04-rotating-vectors.html",
  "lessons/05-shortest-arc.html",
  "lessons/06-gimbal-lock.html",
  "lessons/07-interpolation.html",
  "lessons/08-conclusions.html",
];

interface Described {
  readonly id: string;
  readonly name: string;
  readonly role: string;
  readonly label: string;
  readonly description: string;
  /** The visually hidden summary the description should be. */
  readonly summary: string;
  /** The 3D stages' descriptions (each should include the summary). */
  readonly stages: readonly string[];
}

async function axOf(
  cdp: CDPSession,
  expression: string,
): Promise<{ role: string; name: string; description: string }> {
  const { result } = await cdp.send("Runtime.evaluate", { expression });
  if (!result.objectId) throw new Error(`no element for ${expression}`);
  const { node } = await cdp.send("DOM.describeNode", { objectId: result.objectId });
  const { nodes } = await cdp.send("Accessibility.getPartialAXTree", {
    backendNodeId: node.backendNodeId,
    fetchRelatives: false,
  });
  const ax = nodes[0];
  const text = (v: { value?: unknown } | undefined): string => (typeof v?.value === "string" ? v.value : "");
  return { role: text(ax?.role), name: text(ax?.name), description: text(ax?.description) };
}

/** Text as the accessibility tree gives it: runs of white space (no-break spaces too) as one space. */
const squeeze = (s: string): string => s.replace(/\s+/gu, " ").trim();

/** Each widget on the page as the accessibility tree has it. */
async function described(page: Page, cdp: CDPSession): Promise<Described[]> {
  const widgets = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>(".widget")].map((w) => ({
      id: w.id === "" ? w.localName : w.id,
      name: w.localName,
      summary: w.querySelector(":scope > .widget-status .widget-summary")?.textContent ?? "",
      stages: w.querySelectorAll("[role=application]").length,
    })),
  );
  await cdp.send("DOM.getDocument", { depth: 0 });
  const out: Described[] = [];
  for (const [i, w] of widgets.entries()) {
    const ax = await axOf(cdp, `document.querySelectorAll(".widget")[${i}]`);
    const stages: string[] = [];
    for (let s = 0; s < w.stages; s++) {
      const st = await axOf(
        cdp,
        `document.querySelectorAll(".widget")[${i}].querySelectorAll("[role=application]")[${s}]`,
      );
      stages.push(st.description);
    }
    out.push({
      id: w.id,
      name: w.name,
      role: ax.role,
      label: ax.name,
      description: ax.description,
      summary: w.summary,
      stages,
    });
  }
  return out;
}

describe("every widget is described in words, and the description follows its state", () => {
  let open: Watched;
  beforeAll(async () => {
    open = await openContext({ viewport: { width: 1280, height: 800 } });
  });
  afterAll(async () => {
    await open.close();
  });

  it.each(LESSONS)("%s", async (path) => {
    const { page } = open;
    requirePage(path);
    // The other state's URL from the lesson's own HTML (its widgets, ids and attributes), so
    // that one load serves both states: the other state from the URL, then the lesson's own
    // by each widget's Reset.
    const html = await (await page.request.get(site(path))).text();
    const parts: string[] = [];
    for (const [, name, attrs] of html.matchAll(/<([a-z]+(?:-[a-z]+)+)((?:\s[^>]*)?)>/gu)) {
      const table = OTHER_STATE[name!];
      if (!table) continue;
      const attr = (key: string): string | undefined =>
        new RegExp(`\\s${key}="([^"]*)"`, "u").exec(attrs!)?.[1];
      const id = attr("id") ?? name!;
      for (const [key, value, fallback] of table) {
        parts.push(
          `${encodeURIComponent(`${id}.${key}`)}=${encodeURIComponent(attr(key) === value ? fallback : value)}`,
        );
      }
    }
    const query = parts.join("&");
    await gotoReady(page, withQuery(path, query));
    const cdp = await page.context().newCDPSession(page);
    const other = await described(page, cdp);
    expect(other.length, "widgets on the page").toBeGreaterThan(0);
    for (const w of other) expect(OTHER_STATE[w.name], `a second state for ${w.name}`).toBeDefined();
    // Back to the lesson's state: each widget's own Reset, as a student would.
    for (let i = 0; i < other.length; i++) {
      await page.locator(".widget").nth(i).locator(":scope > .widget-controls .widget-reset").click();
    }
    const lesson = await described(page, cdp);
    expect(lesson.map((w) => w.id)).toEqual(other.map((w) => w.id));
    for (const [i, w] of lesson.entries()) {
      expect(w.role, `${w.id}'s role`).toBe("group");
      expect(w.label, `${w.id}'s name`).not.toBe("");
      // The description is the summary, and a summary is words, not only numbers.
      for (const state of [w, other[i]!]) {
        expect(squeeze(state.description), `${w.id}'s description`).toBe(squeeze(state.summary));
        expect(
          state.description.match(/\p{L}{3,}/gu)?.length ?? 0,
          `${w.id}: "${state.description}"`,
        ).toBeGreaterThan(4);
        for (const s of state.stages)
          expect(squeeze(s), `${w.id}'s 3D view is described by the summary`).toContain(
            squeeze(state.description),
          );
      }
      expect(w.description, `${w.id}'s description changes with its state (${query})`).not.toBe(
        other[i]!.description,
      );
      // The closing note quotes these: each widget's description in two states.
      console.log(
        `described: ${w.id} (${w.name})\n  lesson's state: ${w.description}\n  another state: ${other[i]!.description}`,
      );
    }
    await cdp.detach();
    expect(open.errors()).toEqual([]);
  });

  it("says Play on slerp-sphere in at most one message every 2 s, sounds it when asked, and says a keyboard turn of the view as the new viewpoint", async () => {
    const { page } = open;
    await gotoReady(page, requirePage("lessons/07-interpolation.html"));
    const widget = page.locator("slerp-sphere").first();
    await widget.scrollIntoViewIfNeeded();
    await page.evaluate(() => {
      // Each message timed as it is set, by a setter on the live element itself: an observer's
      // callback waits for the task that set the text to end, and would time it late.
      const live = document.querySelector("slerp-sphere .widget-live")!;
      const log: { at: number; text: string }[] = [];
      (window as unknown as { liveLog: typeof log }).liveLog = log;
      const own = Object.getOwnPropertyDescriptor(Node.prototype, "textContent")!;
      Object.defineProperty(live, "textContent", {
        get: () => own.get!.call(live) as string,
        set: (text: string) => {
          log.push({ at: Date.now(), text });
          own.set!.call(live, text);
        },
      });
    });
    // Sound: off by default; once on (and kept in the progress store), the same Play holds slerp's note
    // while nlerp's follows its speed, higher in the middle of the path.
    const sound = widget.locator(".kit-sound input");
    expect(await sound.isChecked(), "sound is off by default").toBe(false);
    await sound.check();
    expect(
      await page.evaluate(
        () =>
          (JSON.parse(localStorage.getItem("rotations.progress.v1") ?? "{}") as { sound?: unknown }).sound,
      ),
    ).toBe(true);
    await page.evaluate(() => {
      const notes = new Map<AudioParam, number[]>();
      (window as unknown as { notes: typeof notes }).notes = notes;
      const set = Object.getOwnPropertyDescriptor(AudioParam.prototype, "setTargetAtTime")!
        .value as AudioParam["setTargetAtTime"];
      AudioParam.prototype.setTargetAtTime = function (value, time, constant) {
        if (value > 20) notes.set(this, [...(notes.get(this) ?? []), value]);
        return set.call(this, value, time, constant);
      };
    });
    await widget.locator("button", { hasText: /^Play/u }).first().click();
    await page.waitForTimeout(6000);
    const log = await page.evaluate(
      () => (window as unknown as { liveLog: { at: number; text: string }[] }).liveLog,
    );
    console.log(
      `described: Play on slerp-sphere for 6 s gave ${log.length} messages, ${log
        .slice(1)
        .map((m, i) => `${m.at - log[i]!.at} ms`)
        .join(", ")} apart: ${log.map((m) => JSON.stringify(m.text)).join(" / ")}`,
    );
    expect(log.length, "something was said while playing").toBeGreaterThan(0);
    // The live status waits 2 s from its last message by Date.now(), as this log does: a loaded
    // machine can only make the gaps longer. (10 ms: a timer may fire a millisecond early.)
    for (let i = 1; i < log.length; i++)
      expect(log[i]!.at - log[i - 1]!.at, `gap before "${log[i]!.text}"`).toBeGreaterThanOrEqual(1990);
    expect(log.length, "messages in 6 s of Play (it was 7)").toBeLessThanOrEqual(4);

    const notes = await page.evaluate(() =>
      [...(window as unknown as { notes: Map<AudioParam, number[]> }).notes.values()].map((v) => [
        Math.min(...v),
        Math.max(...v),
        v.length,
      ]),
    );
    expect(notes.length, "two voices: slerp's and nlerp's").toBeGreaterThanOrEqual(2);
    const steady = notes.filter(([lo, hi]) => hi! - lo! < 1);
    const moving = notes.filter(([lo, hi]) => hi! - lo! > 30);
    expect(steady.length, `slerp holds one note (${JSON.stringify(notes)})`).toBeGreaterThan(0);
    expect(moving.length, `nlerp's note moves with its speed (${JSON.stringify(notes)})`).toBeGreaterThan(0);
    await sound.uncheck();

    // A keyboard turn of a 3D view: the new viewpoint, in words.
    const stage = page.locator("gimbal-lock [role=application], slerp-sphere [role=application]").first();
    await stage.focus();
    for (let i = 0; i < 8; i++) await page.keyboard.press("Shift+ArrowLeft");
    await expect
      .poll(() => page.locator("slerp-sphere .widget-live").first().textContent(), { timeout: 6000 })
      .toMatch(/Seen from [a-z]/u);
  });

  it("opens the keyboard help on ?, with the focused demo's keys, and gives the focus back on Escape", async () => {
    const { page } = open;
    await gotoReady(page, requirePage("lessons/06-gimbal-lock.html"));
    const stage = page.locator("gimbal-lock [role=application]").first();
    await stage.scrollIntoViewIfNeeded();
    await stage.focus();
    await page.keyboard.press("?");
    const dialog = page.locator("dialog#key-help");
    await expect.poll(() => dialog.isVisible()).toBe(true);
    const text = await dialog.innerText();
    expect(text).toContain("Keyboard help");
    expect(text).toMatch(/In Gimbal lock/u);
    expect(text).toMatch(/\bN\b[\s\S]*numbers/u);
    await page.keyboard.press("Escape");
    await expect.poll(() => dialog.count()).toBe(0);
    expect(await page.evaluate(() => document.activeElement?.getAttribute("role"))).toBe("application");
    // The toolbar's Keys button opens the same help, with no demo focused: the page's keys.
    await page.locator(".toolbar-keys").click();
    await expect.poll(() => dialog.isVisible()).toBe(true);
    expect(await dialog.innerText()).toMatch(/Present this lesson as slides/u);
    await page.keyboard.press("Escape");
    expect(open.errors()).toEqual([]);
  });
});

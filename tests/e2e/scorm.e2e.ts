/**
 * The SCORM 1.2 package in Chromium, under a real SCORM run-time: scorm-again's Scorm12API
 * on a host page (tests/e2e/scorm-lms/), set up as Moodle's player is by default (mastery
 * score overrides status, the manifest's mastery score, commits lost during unload), with the
 * package's launch page in a frame, served from the zip itself, unpacked here. What the LMS
 * records is what the last successful commit sent; the next launch is made from it as
 * Moodle makes it (`relaunch`). One session does exercises in two lessons and ends;
 * the test reads what the LMS recorded, then starts a second session in a fresh browser
 * (empty localStorage) from that record and checks that the student resumes where they
 * left off. Also: no API (the plain course, no error) and an LMS whose commits fail (said
 * in words, progress kept in localStorage until the course is closed).
 *
 * The zip is dist-scorm/rotations-in-3d.zip (or $E2E_SCORM_ZIP), built by
 * `npm run package:scorm` when it is missing.
 */
import { AxeBuilder } from "@axe-core/playwright";
import { execFileSync } from "node:child_process";
import {
  copyFileSync,
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  rmSync,
  writeFileSync,
} from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { chromium } from "playwright-core";
import type { BrowserContext, Frame, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { readZip } from "../../scripts/zip.mjs";
import { decodeSuspendData, encodeSuspendData } from "../../src/lms/suspend-data";
import { serveStatic, type StaticServer } from "./setup/server";
import { getBrowser, LAUNCH_ARGS } from "./support/browser";

const ROOT = resolve(import.meta.dirname, "../..");
const ZIP = resolve(ROOT, process.env.E2E_SCORM_ZIP ?? "dist-scorm/rotations-in-3d.zip");
/** An LMS serves a package a few folders down, as Moodle's pluginfile.php does. */
const MOUNT = "/lms/mod/scorm/7/";
const PROGRESS_KEY = "rotations.progress.v1";
const LESSON_1 = "lessons/01-complex-numbers.html";
const LESSON_2 = "lessons/02-quaternion-algebra.html";
const EXERCISE_1 = "02-quaternion-algebra/exercise-1";
const AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"];
/** SCORM 1.2's CMITimespan. */
const CMI_TIMESPAN = /^\d{2,4}:\d\d:\d\d(\.\d{1,2})?$/u;

interface LaunchData {
  masteryScore: number;
  lessons: string[];
  exercises: string[];
  pages: string[];
}

let server: StaticServer | undefined;
/** The unpacked package and the test LMS, as served. */
let servedDir = "";
let site = "";
let launchData: LaunchData;
let fileCount = 0;
const started = performance.now();

beforeAll(() => {
  if (!existsSync(ZIP)) {
    execFileSync("npm", ["run", "package:scorm"], { cwd: ROOT, stdio: "inherit", timeout: 300_000 });
  }
  const dir = mkdtempSync(join(tmpdir(), "scorm-lms-"));
  servedDir = dir;
  for (const { name, data } of readZip(readFileSync(ZIP))) {
    const to = join(dir, "course", name);
    mkdirSync(dirname(to), { recursive: true });
    writeFileSync(to, data);
    fileCount++;
  }
  cpSync(resolve(import.meta.dirname, "scorm-lms"), dir, { recursive: true });
  // scorm-again's own build, from node_modules: it is a dev dependency, never in the package.
  copyFileSync(resolve(ROOT, "node_modules/scorm-again/dist/scorm12.min.js"), join(dir, "scorm12.min.js"));
  const html = readFileSync(join(dir, "course", "scorm.html"), "utf8");
  const json = /<script type="application\/json" id="scorm-data">([^<]*)<\/script>/u.exec(html)?.[1];
  launchData = JSON.parse(json ?? "{}") as LaunchData;
  return serveStatic(dir, MOUNT).then((s) => {
    server = s;
    site = s.baseURL;
    return () => {
      rmSync(dir, { recursive: true, force: true });
    };
  });
});

afterAll(async () => {
  await server?.close();
  console.log(`scorm.e2e: ${((performance.now() - started) / 1000).toFixed(1)} s in all`);
});

interface Session {
  context: BrowserContext;
  page: Page;
  /** Page errors, console errors, and requests that left the test LMS (all aborted). */
  problems: string[];
}

/** A browser profile: one lab computer. Requests that leave the test LMS are aborted. */
async function openContext(problems: string[]): Promise<BrowserContext> {
  const browser = await getBrowser();
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.route("**/*", async (route) => {
    const url = route.request().url();
    if (url.startsWith(site) || url === "about:blank") {
      await route.continue();
    } else {
      problems.push(`request outside the LMS: ${url}`);
      await route.abort("blockedbyclient");
    }
  });
  return context;
}

/** The LMS's page for one launch of the activity, handing over `start` as the learner's cmi. */
async function launch(
  context: BrowserContext,
  query: string,
  problems: string[],
  start?: unknown,
): Promise<Page> {
  const page = await context.newPage();
  if (start !== undefined) {
    await page.addInitScript((cmi) => {
      if (window === window.top) (window as unknown as { lmsStart: unknown }).lmsStart = cmi;
    }, start);
  }
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console error: ${m.text()}`);
  });
  await page.goto(`${site}host.html${query}`);
  return page;
}

async function openSession(query: string, start?: unknown): Promise<Session> {
  const problems: string[] = [];
  const context = await openContext(problems);
  const page = await launch(context, query, problems, start);
  return { context, page, problems };
}

/** The frame the lesson pages load in, once it has loaded `path`. */
async function courseFrame(page: Page, path: string): Promise<Frame> {
  let frame: Frame | undefined;
  await expect
    .poll(
      () => {
        frame = page
          .frames()
          .find((f) => f.parentFrame()?.url().endsWith("/scorm.html") === true && f.url().includes(path));
        return frame?.url() ?? "";
      },
      { timeout: 15_000 },
    )
    .toContain(path);
  // Widgets are waited for where they are used: 3D ones load only near the viewport.
  await frame!.waitForLoadState("load");
  return frame!;
}

function launchFrame(page: Page): Frame {
  const f = page.frames().find((x) => x.url().endsWith("/scorm.html"));
  if (!f)
    throw new Error(
      `no launch page among ${page
        .frames()
        .map((x) => x.url())
        .join(", ")}`,
    );
  return f;
}

type LogEntry = [string, ...string[]];
const lmsLog = (page: Page): Promise<LogEntry[]> =>
  page.evaluate(() => (window as unknown as { lmsLog: LogEntry[] }).lmsLog);
const commits = async (page: Page): Promise<number> =>
  (await lmsLog(page)).filter(([m]) => m === "LMSCommit").length;
/** The last value the SCO set for `element` (session_time and exit are write-only in the API). */
const lastSet = async (page: Page, element: string): Promise<string | undefined> =>
  (await lmsLog(page)).filter(([m, el]) => m === "LMSSetValue" && el === element).at(-1)?.[2];

interface Recorded {
  lesson_status: string;
  raw: string;
  min: string;
  max: string;
  lesson_location: string;
  exit: string;
  suspend_data: string;
}

/** The cmi as scorm-again serializes it (Scorm12API's cmi.toJSON). */
interface CmiJson {
  core: {
    student_id: string;
    lesson_status: string;
    lesson_location: string;
    exit: string;
    score: { raw: string; min: string; max: string };
  };
  suspend_data: string;
}

/** What the LMS keeps: what the last successful commit sent (tests/e2e/scorm-lms/host.js). */
const record = (page: Page): Promise<CmiJson> =>
  page.evaluate(() => (window as unknown as { lmsRecord: CmiJson }).lmsRecord);

const recorded = async (page: Page): Promise<Recorded> => {
  const r = await record(page);
  return {
    lesson_status: r.core.lesson_status,
    raw: r.core.score.raw,
    min: r.core.score.min,
    max: r.core.score.max,
    lesson_location: r.core.lesson_location,
    exit: r.core.exit,
    suspend_data: r.suspend_data,
  };
};

/**
 * The cmi Moodle hands over on the next launch of the attempt (mod/scorm: scorm_12.js.php
 * and scorm_check_mode, default settings): entry "resume" after exit "suspend", "" after any
 * other exit, "ab-initio" when nothing is recorded; review mode, no credit, once the status
 * is completed, passed or failed.
 */
function relaunch(r: CmiJson): Record<string, unknown> {
  const status = r.core.lesson_status;
  const started = status !== "" && status !== "not attempted";
  const done = ["completed", "passed", "failed"].includes(status);
  return {
    core: {
      student_id: r.core.student_id,
      student_name: "Student, Test",
      entry: !started ? "ab-initio" : r.core.exit === "suspend" ? "resume" : "",
      credit: done ? "no-credit" : "credit",
      lesson_mode: done ? "review" : "normal",
      lesson_status: status,
      lesson_location: r.core.lesson_location,
      score: r.core.score,
    },
    suspend_data: r.suspend_data,
  };
}

/** A first launch: a new attempt of learner `id`. */
const firstLaunch = (id: string): Record<string, unknown> => ({
  core: {
    student_id: id,
    student_name: "Student, Test",
    entry: "ab-initio",
    credit: "credit",
    lesson_mode: "normal",
  },
});

async function localProgress(frame: Frame): Promise<{
  visited: Record<string, string>;
  exercises: Record<string, { score: number; max: number }>;
}> {
  // The store this frame's pages use: the learner's, as the launch page names it.
  return frame.evaluate((plain) => {
    let k = plain;
    try {
      k = window.parent.document.body.dataset.progressKey ?? plain;
    } catch {
      // Not in our launch page: the plain store.
    }
    return JSON.parse(localStorage.getItem(k) ?? '{"visited":{},"exercises":{}}') as never;
  }, PROGRESS_KEY);
}

/** Exercise 1 of lesson 2, both products right (tests/e2e/exercise-product.e2e.ts). */
async function solveExercise1(frame: Frame): Promise<void> {
  const widget = frame.locator('[id="exercise-1-check"]');
  await widget.scrollIntoViewIfNeeded();
  await widget.getByRole("textbox", { name: /^q1q2 =/u }).fill("1/2 - 1/2i + 1/2j + 1/2k");
  await widget.getByRole("textbox", { name: /^q2q1 =/u }).fill("(1/2, 1/2, 1/2, 1/2)");
  await widget.getByRole("button", { name: "Check" }).click();
}

/**
 * Another lesson's checked exercise, answered with the identity: parsed, checked, and (for
 * any of them) wrong, so it records 0 of its maximum. Which one exists is up to the lessons.
 */
async function tryOtherExercise(frame: Frame, id: string): Promise<void> {
  const section = id.split("/")[1]!;
  const widget = frame
    .locator(`xpath=//section[@id="${section}"]//*[starts-with(local-name(), "exercise-")]`)
    .first();
  await widget.scrollIntoViewIfNeeded();
  await expect.poll(() => widget.evaluate((e) => e.matches(":defined")), { timeout: 10_000 }).toBe(true);
  await widget.getByRole("textbox").first().fill("1");
  await widget.getByRole("button", { name: "Check" }).click();
}

/** The score the SCO must report: the mean of the best fraction of each course exercise, on 0–100. */
function expectedScore(best: Record<string, { score: number; max: number }>): number {
  const sum = launchData.exercises.reduce((s, id) => s + (best[id] ? best[id].score / best[id].max : 0), 0);
  return Math.round((10000 * sum) / launchData.exercises.length) / 100;
}

describe("the SCORM 1.2 package under scorm-again", () => {
  let resumeFrom: Record<string, unknown> | undefined;
  let endedAt = "";
  let bestAfterSession: Record<string, { score: number; max: number }> = {};

  it("the manifest is well-formed XML that lists every file of the zip, with the version and the mastery score", async () => {
    const s = await openSession("?lms=none");
    const manifest = await s.page.evaluate(async () => {
      const text = await (await fetch("course/imsmanifest.xml")).text();
      const doc = new DOMParser().parseFromString(text, "application/xml");
      const ns = "http://www.adlnet.org/xsd/adlcp_rootv1p2";
      return {
        error: doc.querySelector("parsererror")?.textContent ?? "",
        version: doc.documentElement.getAttribute("version"),
        mastery: doc.getElementsByTagNameNS(ns, "masteryscore")[0]?.textContent,
        scormtype: doc.querySelector("resource")?.getAttributeNS(ns, "scormtype"),
        launch: doc.querySelector("resource")?.getAttribute("href"),
        files: [...doc.querySelectorAll("resource > file")].map((f) => f.getAttribute("href") ?? ""),
        items: doc.querySelectorAll("organization > item").length,
      };
    });
    const pkg = JSON.parse(readFileSync(resolve(ROOT, "package.json"), "utf8")) as { version: string };
    expect(manifest.error).toBe("");
    expect(manifest.version).toBe(pkg.version);
    expect(manifest.mastery).toBe(String(launchData.masteryScore));
    expect(manifest).toMatchObject({ scormtype: "sco", launch: "scorm.html", items: 1 });
    expect(manifest.files).toContain("scorm.html");
    // Every file but the manifest itself, each relative.
    expect(manifest.files).toHaveLength(fileCount - 1);
    expect(manifest.files.filter((f) => f.startsWith("/") || f.includes(".."))).toEqual([]);
    // No service worker in the package.
    expect(manifest.files.filter((f) => /(?:^|\/)(?:sw|workbox-[\w-]+)\.js$/u.test(f))).toEqual([]);
    // The whole course done, every exercise at 2 of 3: what suspend_data then carries.
    const full = encodeSuspendData({
      visited: new Set(launchData.lessons),
      best: new Map(launchData.exercises.map((id) => [id, { score: 2, max: 3 }])),
    });
    expect(full.dropped).toBe(0);
    expect(full.text.length).toBeLessThan(4096);
    console.log(
      `scorm.e2e: ${fileCount} files in the zip, ${launchData.exercises.length} exercises counted, ` +
        `suspend_data for the whole course ${full.text.length} characters`,
    );
    await s.context.close();
  });

  it("every exercise the launch page counts is one a widget records: its lesson's page, its section, an exercise-… widget", async () => {
    const s = await openSession("?lms=none");
    expect(launchData.exercises.length).toBeGreaterThan(0);
    const found = await s.page.evaluate(async (ids) => {
      const out: string[] = [];
      for (const id of ids) {
        const [slug, section] = id.split("/") as [string, string];
        const html = await (await fetch(`course/lessons/${slug}.html`)).text();
        const doc = new DOMParser().parseFromString(html, "text/html");
        const el = doc.getElementById(section);
        // What exercise-kit.ts's exerciseId reads: the body's data-page, the closest lesson section.
        const widget = el?.matches("section.lesson-section")
          ? [...el.querySelectorAll("*")].find((e) => e.localName.startsWith("exercise-"))
          : undefined;
        const owner = widget?.closest("section.lesson-section")?.id;
        out.push(`${doc.body.dataset.page ?? ""}/${owner ?? ""}`);
      }
      return out;
    }, launchData.exercises);
    expect(found).toEqual(launchData.exercises);
    await s.context.close();
  });

  it("a session: initialize, exercises in two lessons, a commit after each result and each page, none on a slider, then suspend and finish", async () => {
    const s = await openSession("");
    const { page } = s;
    const map = await courseFrame(page, "index.html");
    expect(await lmsLog(page).then((l) => l[0]?.[0])).toBe("LMSInitialize");
    expect(await recorded(page)).toMatchObject({
      lesson_status: "incomplete",
      lesson_location: "index.html",
    });
    await expect
      .poll(() => launchFrame(page).locator("#lms-summary").textContent())
      .toMatch(/^Connected to your LMS/u);

    // Lesson 1, from the course map's own link.
    let before = await commits(page);
    await map.locator(`a[href="${LESSON_1}"]`).first().click();
    const lesson1 = await courseFrame(page, LESSON_1);
    await expect
      .poll(() => recorded(page).then((r) => r.lesson_location))
      .toMatch(/^lessons\/01-complex-numbers\.html/u);
    expect(await commits(page)).toBeGreaterThan(before);

    // A slider moved many times: state in the URL, nothing for the LMS.
    const slider = lesson1.locator('input[type="range"]:visible').first();
    if ((await slider.count()) > 0) {
      await slider.scrollIntoViewIfNeeded();
      before = await commits(page);
      await slider.focus();
      for (let i = 0; i < 10; i++) await slider.press("ArrowRight");
      await lesson1.waitForTimeout(600);
      expect(await commits(page)).toBe(before);
    }

    const other = launchData.exercises.find((id) => id.startsWith("01-"));
    if (other) {
      before = await commits(page);
      await tryOtherExercise(lesson1, other);
      await expect
        .poll(() => localProgress(lesson1).then((p) => p.exercises[other] !== undefined))
        .toBe(true);
      await expect.poll(() => commits(page)).toBeGreaterThan(before);
    }

    // Lesson 2 by the pager, then Exercise 1, both products right.
    before = await commits(page);
    await lesson1.locator("a.pager-next").click();
    const lesson2 = await courseFrame(page, LESSON_2);
    await expect.poll(() => commits(page)).toBeGreaterThan(before);
    // To the exercise by the table of contents, as a student would: the section is the place.
    await lesson2.locator('nav.toc a[href="#exercise-1"]').click();
    // Set at once, committed with the next commit (the exercise's result).
    await expect.poll(() => lastSet(page, "cmi.core.lesson_location")).toBe(`${LESSON_2}#exercise-1`);
    before = await commits(page);
    await solveExercise1(lesson2);
    await expect
      .poll(() => localProgress(lesson2).then((p) => p.exercises[EXERCISE_1]))
      .toMatchObject({
        score: 2,
        max: 2,
      });
    await expect.poll(() => commits(page)).toBeGreaterThan(before);
    bestAfterSession = (await localProgress(lesson2)).exercises;
    const score = expectedScore(bestAfterSession);
    // One exercise of eight tried: no score for the LMS yet (src/lms/README.md).
    expect(score).toBeLessThan(launchData.masteryScore);
    await expect
      .poll(() => recorded(page).then((r) => decodeSuspendData(r.suspend_data).best.size))
      .toBe(Object.keys(bestAfterSession).length);
    expect((await recorded(page)).raw).toBe("");
    const summary = await launchFrame(page).locator("#lms-summary").textContent();
    expect(summary).toBe("Connected to your LMS: incomplete.");
    expect(await launchFrame(page).locator("#lms-error").textContent()).toBe("");

    // Leaving: the launch page unloads, the session ends.
    await page.evaluate(() => {
      (window as unknown as { endSession: () => void }).endSession();
    });
    await expect.poll(() => lmsLog(page).then((l) => l.at(-1)?.[0])).toBe("LMSFinish");
    const r = await recorded(page);
    expect(r).toMatchObject({ lesson_status: "incomplete", raw: "", exit: "suspend" });
    expect(r.lesson_location).toBe(`${LESSON_2}#exercise-1`);
    expect(await lastSet(page, "cmi.core.exit")).toBe("suspend");
    expect(await lastSet(page, "cmi.core.session_time")).toMatch(CMI_TIMESPAN);
    expect(r.suspend_data.length).toBeLessThanOrEqual(4096);
    const saved = decodeSuspendData(r.suspend_data);
    expect(saved.best.get(EXERCISE_1)).toEqual({ score: 2, max: 2 });
    if (other) expect(saved.best.has(other)).toBe(true);
    // Nobody but the launch page finishes: exactly one LMSFinish, one LMSInitialize.
    const log = await lmsLog(page);
    expect(log.filter(([m]) => m === "LMSFinish")).toHaveLength(1);
    expect(log.filter(([m]) => m === "LMSInitialize")).toHaveLength(1);
    console.log(
      `scorm.e2e: recorded ${r.lesson_status}, score ${r.raw}, location ${r.lesson_location}, ` +
        `suspend_data ${r.suspend_data.length} characters, session_time ${await lastSet(page, "cmi.core.session_time")}, ` +
        `${log.filter(([m]) => m === "LMSCommit").length} commits`,
    );
    expect(s.problems).toEqual([]);
    endedAt = r.lesson_location;
    // What an LMS hands back on the next launch after exit "suspend".
    // What Moodle hands back on the next launch.
    resumeFrom = relaunch(await record(page));
    expect(resumeFrom).toMatchObject({ core: { entry: "resume", credit: "credit", lesson_mode: "normal" } });
    await s.context.close();
  });

  it("resumed in a fresh browser, the student is back in the same lesson and section, with their progress", async () => {
    expect(resumeFrom, "the session test must run first").toBeDefined();
    const s = await openSession("", resumeFrom);
    const { page } = s;
    const lesson2 = await courseFrame(page, LESSON_2);
    expect(new URL(lesson2.url()).hash).toBe(`#${endedAt.split("#")[1]}`);
    await expect
      .poll(() =>
        lesson2.locator("#exercise-1").evaluate((e) => Math.abs(e.getBoundingClientRect().top) < 200),
      )
      .toBe(true);
    // The progress came from suspend_data: this browser had none.
    const local = await localProgress(lesson2);
    expect(local.exercises[EXERCISE_1]).toMatchObject({ score: 2, max: 2 });
    for (const id of Object.keys(bestAfterSession)) expect(local.exercises[id]).toBeDefined();
    // The course map shows it, and the LMS still has no score: the exercises are not all tried.
    await lesson2.locator('a[href="../index.html"]').first().click();
    const map = await courseFrame(page, "index.html");
    await expect
      .poll(() => map.locator('[data-progress-for="02-quaternion-algebra"]').textContent())
      // "Exercise 1: 2 of 2", or with the exercise's own title after its number.
      .toMatch(/Exercise 1(?:: [^:]+)?: 2 of 2/u);
    expect((await recorded(page)).raw).toBe("");
    expect(
      await lmsLog(page).then((l) => l.filter(([m, el]) => m === "LMSGetValue" && el === "cmi.suspend_data")),
    ).toHaveLength(1);
    expect(s.problems).toEqual([]);
    await s.context.close();
  });

  it("without an API the launch page shows the course map, no status line, no error", async () => {
    const s = await openSession("?lms=none");
    const map = await courseFrame(s.page, "index.html");
    expect(await map.locator("h1").first().textContent()).toBe("Rotations in 3D");
    expect(await launchFrame(s.page).locator("#lms-status").isHidden()).toBe(true);
    // Not the launch page's frame name: the pages run as the plain site, no reporter.
    expect(await map.evaluate(() => window.name)).toBe("");
    expect(s.problems).toEqual([]);
    await s.context.close();
  });

  it("an LMS whose commits fail: the error is said in words, and the progress is kept until the course is closed", async () => {
    const s = await openSession("?lms=errors");
    await courseFrame(s.page, "index.html");
    const launch = launchFrame(s.page);
    await expect
      .poll(() => launch.locator("#lms-error").textContent())
      .toBe(
        "The LMS could not save your progress: General Exception (error 101). Your progress is kept only until you close the course.",
      );
    expect(await launch.locator("#lms-status").isVisible()).toBe(true);
    // The launch page with its status line, and the course map in its frame: WCAG 2.2 AA.
    const axe = await new AxeBuilder({ page: s.page }).withTags(AXE_TAGS).analyze();
    expect(
      axe.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(" ")).join(" | ")})`),
    ).toEqual([]);
    await launch.locator("#course-frame").evaluate((f: HTMLIFrameElement) => {
      f.contentWindow!.location.href = "lessons/02-quaternion-algebra.html#exercise-1";
    });
    const lesson2 = await courseFrame(s.page, LESSON_2);
    await solveExercise1(lesson2);
    await expect
      .poll(() => localProgress(lesson2).then((p) => p.exercises[EXERCISE_1]))
      .toMatchObject({
        score: 2,
        max: 2,
      });
    mkdirSync(resolve(ROOT, "test-results", "screenshots"), { recursive: true });
    await s.page.screenshot({ path: resolve(ROOT, "test-results", "screenshots", "scorm-lms-error.png") });
    // As the message says: closed, the course keeps nothing of the learner on this computer.
    await s.page.evaluate(() => {
      (window as unknown as { endSession: () => void }).endSession();
    });
    await expect.poll(() => lmsLog(s.page).then((l) => l.at(-1)?.[0])).toBe("LMSFinish");
    expect(await progressStores(s.page)).toEqual({});
    expect(s.problems).toEqual([]);
    await s.context.close();
  });
});

/** Every localStorage entry of this browser profile that holds course progress, by key. */
const progressStores = (page: Page): Promise<Record<string, string>> =>
  page.evaluate((prefix) => {
    const out: Record<string, string> = {};
    for (let i = 0; i < localStorage.length; i++) {
      const k = localStorage.key(i)!;
      if (k.startsWith(prefix) && !k.endsWith(".probe")) out[k] = localStorage.getItem(k)!;
    }
    return out;
  }, PROGRESS_KEY);

/** The student closes the activity: the launch page unloads, the LMS's record is what it kept. */
async function leave(page: Page): Promise<CmiJson> {
  await page.evaluate(() => {
    (window as unknown as { endSession: () => void }).endSession();
  });
  await expect.poll(() => lmsLog(page).then((l) => l.at(-1)?.[0])).toBe("LMSFinish");
  return record(page);
}

/** Solved Exercise 1 on lesson 2 (the frame opened there), and the LMS has it recorded. */
async function solveAndWait(page: Page, lesson2: Frame): Promise<void> {
  await solveExercise1(lesson2);
  await expect
    .poll(() => recorded(page).then((r) => decodeSuspendData(r.suspend_data).best.get(EXERCISE_1)))
    .toEqual({ score: 2, max: 2 });
}

async function toLesson2(page: Page): Promise<Frame> {
  await launchFrame(page)
    .locator("#course-frame")
    .evaluate((f: HTMLIFrameElement) => {
      f.contentWindow!.location.href = "lessons/02-quaternion-algebra.html#exercise-1";
    });
  return courseFrame(page, LESSON_2);
}

/**
 * The LMS's record of an attempt whose earlier sessions ended without their exit reaching
 * the LMS (entry ""), as today's package leaves it under Moodle: every exercise but Exercise 1
 * tried, each at `fraction` of its maximum but one, at `last`.
 */
function earlierSessions(id: string, fraction: number, last: number): Record<string, unknown> {
  const others = launchData.exercises.filter((e) => e !== EXERCISE_1);
  const best = new Map(others.map((e, i) => [e, { score: i === 0 ? last : fraction, max: 1 }]));
  return {
    core: {
      student_id: id,
      student_name: "Student, Test",
      entry: "",
      credit: "credit",
      lesson_mode: "normal",
      lesson_status: "incomplete",
      lesson_location: `${LESSON_2}#exercise-1`,
    },
    suspend_data: encodeSuspendData({ visited: new Set(launchData.lessons), best }).text,
  };
}

/** Moodle's defaults, and the two settings of "Mastery score overrides status" with a delivered finish. */
const SETTINGS = [
  { name: "Moodle's defaults (override on, unload commits lost)", query: "" },
  { name: "override on, finish delivered", query: "?unload=kept" },
  { name: "override off, finish delivered", query: "?override=off&unload=kept" },
] as const;

/** For the closing note: what scorm-again recorded, per setting and story. */
const table: string[] = [];

describe("what the LMS records, played as Moodle by default", () => {
  afterAll(() => {
    if (table.length > 0) console.log(`scorm.e2e: recorded\n${table.join("\n")}`);
  });

  it("two students on one browser: the second starts from the LMS's word about them only, nothing of the first reaches their record", async () => {
    const problems: string[] = [];
    const context = await openContext(problems);
    // Student A works and leaves.
    const a = await launch(context, "", problems, firstLaunch("student-a"));
    await courseFrame(a, "index.html");
    await solveAndWait(a, await toLesson2(a));
    const recordA = await leave(a);
    expect(decodeSuspendData(recordA.suspend_data).best.has(EXERCISE_1)).toBe(true);
    // A's store (their username, their scores) leaves the lab computer with them.
    expect(await progressStores(a)).toEqual({});
    // A store a crashed session left behind (its end never ran): the next launch clears it.
    await a.evaluate((key) => {
      localStorage.setItem(
        key,
        '{"visited":{"01-complex-numbers":"2026-01-01T00:00:00.000Z"},"exercises":{}}',
      );
    }, `${PROGRESS_KEY}.lms.student-x`);
    await a.close();

    // Student B, same browser, a new attempt.
    const b = await launch(context, "", problems, firstLaunch("student-b"));
    const mapB = await courseFrame(b, "index.html");
    await expect
      .poll(() => lmsLog(b).then((l) => l.filter(([m]) => m === "LMSCommit").length))
      .toBeGreaterThan(0);
    const first = await recorded(b);
    expect(first.raw).toBe("");
    expect(Object.keys(await progressStores(b))).toEqual([`${PROGRESS_KEY}.lms.student-b`]);
    expect(decodeSuspendData(first.suspend_data).best.size).toBe(0);
    expect(decodeSuspendData(first.suspend_data).visited.size).toBe(0);
    expect(await mapB.locator('[data-progress-for="02-quaternion-algebra"]').textContent()).not.toContain(
      "2 of 2",
    );
    // B tries lesson 1's exercise: their record has that and nothing of A's.
    const other = launchData.exercises.find((id) => id.startsWith("01-"))!;
    await mapB.locator(`a[href="${LESSON_1}"]`).first().click();
    await tryOtherExercise(await courseFrame(b, LESSON_1), other);
    await expect
      .poll(() => recorded(b).then((r) => [...decodeSuspendData(r.suspend_data).best.keys()]))
      .toEqual([other]);
    const recordB = await leave(b);
    expect([...decodeSuspendData(recordB.suspend_data).best.keys()]).toEqual([other]);
    expect(recordB.core.score.raw).toBe("");
    // Nothing of B, A or anyone else is left, under a learner's key or the plain site's.
    expect(await progressStores(b)).toEqual({});
    await b.close();

    // A again, on a new attempt (ab-initio): clean, though this browser kept their last one.
    const a2 = await launch(context, "", problems, firstLaunch("student-a"));
    await courseFrame(a2, "index.html");
    await expect.poll(() => lmsLog(a2).then((l) => l.some(([m]) => m === "LMSCommit"))).toBe(true);
    expect(decodeSuspendData((await recorded(a2)).suspend_data).best.size).toBe(0);
    await a2.close();
    expect(problems).toEqual([]);
    await context.close();
  });

  for (const setting of SETTINGS) {
    it(`a partial first attempt stays incomplete, and re-entry is in normal mode, resumed (${setting.name})`, async () => {
      const s = await openSession(setting.query, firstLaunch("s-partial"));
      await courseFrame(s.page, "index.html");
      const lesson2 = await toLesson2(s.page);
      await solveAndWait(s.page, lesson2);
      const r = await leave(s.page);
      const next = relaunch(r) as { core: Record<string, string> };
      table.push(
        `| partial | ${setting.name} | ${r.core.lesson_status} | "${r.core.score.raw}" | ${next.core.entry} | ${next.core.lesson_mode} |`,
      );
      expect(r.core.lesson_status).toBe("incomplete");
      expect(r.core.score.raw).toBe("");
      expect(next.core).toMatchObject({ entry: "resume", lesson_mode: "normal", credit: "credit" });
      await s.context.close();
      // The next launch, on another computer: where the student was, with their progress.
      const again = await openSession(setting.query, next);
      const back = await courseFrame(again.page, LESSON_2);
      expect(new URL(back.url()).hash).toBe("#exercise-1");
      expect((await localProgress(back)).exercises[EXERCISE_1]).toMatchObject({ score: 2, max: 2 });
      expect(s.problems.concat(again.problems)).toEqual([]);
      await again.context.close();
    });

    for (const story of [
      { name: "full pass", fraction: 1, last: 0.5, status: "passed", exit: "", entry: "" },
      { name: "full fail", fraction: 0.5, last: 0, status: "failed", exit: "suspend", entry: "resume" },
    ] as const) {
      it(`a ${story.name}: every exercise tried, ${story.status} with the final score (${setting.name})`, async () => {
        const s = await openSession(
          setting.query,
          earlierSessions(`s-${story.status}`, story.fraction, story.last),
        );
        const lesson2 = await courseFrame(s.page, LESSON_2);
        await solveAndWait(s.page, lesson2);
        const best = Object.fromEntries(
          [...decodeSuspendData((await recorded(s.page)).suspend_data).best].map(([k, v]) => [k, v]),
        );
        const score = expectedScore(best);
        await expect.poll(() => recorded(s.page).then((r) => r.lesson_status)).toBe(story.status);
        const r = await leave(s.page);
        const next = relaunch(r) as { core: Record<string, string> };
        table.push(
          `| ${story.name} | ${setting.name} | ${r.core.lesson_status} | "${r.core.score.raw}" | ${next.core.entry} | ${next.core.lesson_mode} |`,
        );
        expect(r.core.lesson_status).toBe(story.status);
        expect(Number(r.core.score.raw)).toBe(score);
        expect(score >= launchData.masteryScore).toBe(story.status === "passed");
        expect(r.core.exit).toBe(story.exit);
        expect(next.core.entry).toBe(story.entry);
        expect(s.problems).toEqual([]);
        await s.context.close();
      });
    }
  }

  it("a review (Moodle's next launch after failed): the student may work, nothing is set or committed, the status line says so", async () => {
    const failed = earlierSessions("s-review", 1, 0) as {
      core: Record<string, unknown>;
      suspend_data: string;
    };
    const start = {
      ...failed,
      core: {
        ...failed.core,
        entry: "resume",
        lesson_status: "failed",
        lesson_mode: "review",
        credit: "no-credit",
        score: { raw: "40", min: "0", max: "100" },
      },
    };
    const s = await openSession("", start);
    const lesson2 = await courseFrame(s.page, LESSON_2);
    await solveExercise1(lesson2);
    await expect
      .poll(() => localProgress(lesson2).then((p) => p.exercises[EXERCISE_1]))
      .toMatchObject({
        score: 2,
        max: 2,
      });
    // Every exercise now tried, well above 80: in normal mode this would be "passed".
    await expect
      .poll(() => launchFrame(s.page).locator("#lms-summary").textContent())
      .toBe("Connected to your LMS: a review, this attempt is not recorded.");
    const r = await leave(s.page);
    const log = await lmsLog(s.page);
    expect(log.filter(([m]) => m === "LMSSetValue" || m === "LMSCommit")).toEqual([]);
    expect(r.core).toMatchObject({ lesson_status: "failed", score: { raw: "40" } });
    expect(s.problems).toEqual([]);
    await s.context.close();
  });

  it("a lost final commit: the next launch still resumes where the student was", async () => {
    const s = await openSession("", firstLaunch("s-lost"));
    await courseFrame(s.page, "index.html");
    const lesson2 = await toLesson2(s.page);
    await solveAndWait(s.page, lesson2);
    // On to lesson 3 by the pager: a page change, committed while the student works.
    await lesson2.locator("a.pager-next").click();
    await courseFrame(s.page, "lessons/03-");
    await expect.poll(() => recorded(s.page).then((r) => r.lesson_location)).toMatch(/^lessons\/03-/u);
    const r = await leave(s.page);
    // The finish (exit, session time) never reached the LMS.
    expect(await s.page.evaluate(() => (window as unknown as { lmsLost: number }).lmsLost)).toBeGreaterThan(
      0,
    );
    const next = relaunch(r) as { core: Record<string, string> };
    expect(next.core.entry).toBe("resume");
    await s.context.close();
    const again = await openSession("", next);
    const back = await courseFrame(again.page, "lessons/03-");
    expect(back.url()).toContain(r.core.lesson_location.split("#")[0]);
    expect((await localProgress(back)).exercises[EXERCISE_1]).toMatchObject({ score: 2, max: 2 });
    expect(s.problems.concat(again.problems)).toEqual([]);
    await again.context.close();
  });

  /**
   * A launch of learner `id`, away to another page of the LMS and back from the back/forward
   * cache; `beforeAway` runs on the host page just before it is left.
   */
  async function throughBfcache(
    id: string,
    beforeAway: (page: Page) => Promise<void>,
    after: (page: Page, problems: string[]) => Promise<void>,
  ): Promise<void> {
    // Playwright turns the back/forward cache off by default: a browser of its own with it on.
    const browser = await chromium.launch({
      executablePath: inject("chromePath"),
      args: LAUNCH_ARGS,
      ignoreDefaultArgs: ["--disable-back-forward-cache"],
      timeout: 60_000,
    });
    // Served again, cacheable: Chromium keeps no "no-store" page in the back/forward cache.
    const cacheable = await serveStatic(servedDir, MOUNT, "no-cache");
    const lms = cacheable.baseURL;
    try {
      // No request routing here: a page whose requests are intercepted is not cached.
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      const page = await context.newPage();
      const problems: string[] = [];
      page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
      page.on("request", (r) => {
        if (!r.url().startsWith(lms) && r.url() !== "about:blank")
          problems.push(`request outside the LMS: ${r.url()}`);
      });
      await page.addInitScript((cmi) => {
        if (window === window.top) (window as unknown as { lmsStart: unknown }).lmsStart = cmi;
      }, firstLaunch(id));
      await page.goto(`${lms}host.html`);
      await courseFrame(page, "index.html");
      await beforeAway(page);
      await page.evaluate(() => {
        (window as unknown as { kept: boolean }).kept = true;
      });
      // Away to another page of the LMS, and back.
      await page.goto(`${lms}course/imsmanifest.xml`);
      await page.goBack({ waitUntil: "commit" });
      await expect
        .poll(() => page.evaluate(() => (window as unknown as { kept?: boolean }).kept === true), {
          timeout: 10_000,
        })
        .toBe(true);
      await after(page, problems);
    } finally {
      await browser.close();
      await cacheable.close();
    }
  }

  const initsAndFinishes = (page: Page): Promise<string[]> =>
    lmsLog(page).then((l) => l.map(([m]) => m).filter((m) => m === "LMSInitialize" || m === "LMSFinish"));

  it("restored from the back/forward cache, the launch page connects again and goes on reporting", async () => {
    await throughBfcache(
      "s-bfcache",
      async () => {},
      async (page, problems) => {
        await expect
          .poll(() => initsAndFinishes(page))
          .toEqual(["LMSInitialize", "LMSFinish", "LMSInitialize"]);
        // Only the finish made while the page went into the cache was lost (Moodle's defaults):
        // the commit the reconnected session makes at once reached the LMS.
        const log = await lmsLog(page);
        const lostAt = await page.evaluate(() => (window as unknown as { lmsLostAt: number[] }).lmsLostAt);
        expect(lostAt).toEqual([log.findIndex(([m]) => m === "LMSFinish")]);
        // Playwright loses track of frames restored from the cache: through the DOM instead.
        // Another lesson in the course's frame: reported, and committed, to the new session.
        await page.evaluate(() => {
          const sco = (document.getElementById("sco") as HTMLIFrameElement).contentWindow!;
          const course = (sco.document.getElementById("course-frame") as HTMLIFrameElement).contentWindow!;
          course.location.href = new URL(
            "lessons/02-quaternion-algebra.html#exercise-1",
            course.location.href,
          ).href;
        });
        // A lesson page loads as slowly as courseFrame allows for.
        await expect
          .poll(() => recorded(page).then((r) => r.lesson_location), { timeout: 15_000 })
          .toBe(`${LESSON_2}#exercise-1`);
        const after = await lmsLog(page);
        const reinit = after.map(([m]) => m).lastIndexOf("LMSInitialize");
        expect(after.slice(reinit).filter(([m]) => m === "LMSCommit").length).toBeGreaterThan(0);
        expect(await recorded(page)).toMatchObject({ exit: "suspend", lesson_status: "incomplete" });
        expect(problems).toEqual([]);
      },
    );
  });

  it("restored from the back/forward cache with another learner in the LMS: their attempt is opened as theirs, not marked completed", async () => {
    await throughBfcache(
      "s-bfcache-a",
      async (page) => {
        // The LMS's session now belongs to someone else (a new login on this lab computer).
        await page.evaluate((cmi) => {
          (window as unknown as { lmsNextLearner: unknown }).lmsNextLearner = cmi;
        }, firstLaunch("s-bfcache-b"));
      },
      async (page, problems) => {
        // A's session ended at pagehide; B's was opened, closed, and opened again by the reload.
        await expect
          .poll(() => initsAndFinishes(page), { timeout: 15_000 })
          .toEqual(["LMSInitialize", "LMSFinish", "LMSInitialize", "LMSFinish", "LMSInitialize"]);
        await expect
          .poll(async () => {
            const log = await lmsLog(page);
            const last = log.map(([m]) => m).lastIndexOf("LMSInitialize");
            return log.slice(last).some(([m]) => m === "LMSCommit");
          })
          .toBe(true);
        const r = await record(page);
        expect(r.core.student_id).toBe("s-bfcache-b");
        // Moodle turns a status left "not attempted" at LMSFinish into "completed".
        expect(r.core.lesson_status).toBe("incomplete");
        expect(r.core.exit).toBe("suspend");
        expect(problems).toEqual([]);
      },
    );
  });
});

/**
 * The entry of scorm.html, the SCORM package's launch page (one SCO): it owns the single LMS
 * connection for the whole visit, hosts the course in a frame, and reports to the LMS what
 * the lesson pages report to it. The pages themselves never talk to the LMS.
 *
 * Without an LMS API it only shows the course. With one: LMSInitialize; the progress store
 * of this learner (cmi.core.student_id, src/lms/learner.ts) filled from what the LMS says
 * about them (their suspend_data, nothing on a new attempt), before the first page loads so
 * that the course map shows it, and every other learner's store removed; then status,
 * location, suspend_data and exit "suspend" as the student works, each with LMSCommit after
 * each exercise result, each visit and each change of page, so that a lost final commit
 * loses nothing resume needs; and on leaving, session time, exit and LMSFinish, and the
 * learner's store removed. A review, browse or no-credit session sets nothing. Restored from
 * the back/forward cache, it connects again.
 * Why the score waits until every exercise is tried: src/lms/README.md.
 */
import "./launch.css";
import { parseProgress, STORAGE_KEY } from "../core/progress";
import type { Progress } from "../core/progress";
import { LmsConnection } from "./connection";
import { findApi } from "./find-api";
import { isLearnerKey, KEY_ATTRIBUTE, learnerStorageKey } from "./learner";
import { encodeLocation, locationOf, parseLocation } from "./location";
import type { CourseLocation } from "./location";
import { FRAME_NAME, parseReport } from "./messages";
import type { FrameReport } from "./messages";
import {
  exitOf,
  finalScore,
  MASTERY_SCORE,
  masteryFrom,
  recordsAttempt,
  reportedScore,
  reportedStatus,
  statusBeforeEmptyFinish,
  statusOf,
} from "./rules";
import type { Course, LessonStatus } from "./rules";
import { formatSessionTime } from "./session-time";
import {
  decodeSuspendData,
  emptyState,
  encodeSuspendData,
  mergeStates,
  restrictTo,
  sameState,
} from "./suspend-data";
import type { CourseState } from "./suspend-data";

interface LaunchData extends Course {
  readonly masteryScore: number;
  /** Every page the frame may show, from the course's root: "index.html", "lessons/…". */
  readonly pages: readonly string[];
}

function readData(): LaunchData {
  let d: Partial<LaunchData> = {};
  try {
    d = JSON.parse(document.getElementById("scorm-data")?.textContent ?? "{}") as Partial<LaunchData>;
  } catch {
    // Written by the build; were it broken, the course still shows, with no score to report.
  }
  const strings = (v: unknown): string[] =>
    Array.isArray(v) ? v.filter((x): x is string => typeof x === "string") : [];
  return {
    lessons: strings(d.lessons),
    exercises: strings(d.exercises),
    pages: strings(d.pages),
    masteryScore: typeof d.masteryScore === "number" ? d.masteryScore : MASTERY_SCORE,
  };
}

function stateOf(p: Progress): CourseState {
  return {
    visited: new Set(Object.keys(p.visited)),
    best: new Map(Object.entries(p.exercises).map(([id, r]) => [id, { score: r.score, max: r.max }])),
  };
}

/**
 * Every learner's store this browser holds, removed: on a lab computer a store left behind
 * (a session whose end never ran) would keep that student's username and scores for any page
 * of the LMS's origin to read. The launch page rebuilds the current learner's at each launch.
 */
function removeLearnerStores(): void {
  try {
    const keys: string[] = [];
    for (let i = 0; i < localStorage.length; i++) {
      const k = localStorage.key(i);
      if (k !== null && isLearnerKey(k)) keys.push(k);
    }
    for (const k of keys) localStorage.removeItem(k);
  } catch {
    // Blocked storage holds nothing to remove.
  }
}

/**
 * The learner's store, made what the LMS says about them: the LMS is the source of truth, so
 * whatever this browser kept before (another attempt, a lost session, another learner) goes.
 */
function writeLocal(key: string, saved: CourseState, now: Date): void {
  removeLearnerStores();
  const at = now.toISOString();
  const visited = Object.fromEntries([...saved.visited].map((slug) => [slug, at]));
  const exercises = Object.fromEntries([...saved.best].map(([id, s]) => [id, { ...s, at }]));
  try {
    localStorage.setItem(key, JSON.stringify({ visited, exercises }));
  } catch {
    // Blocked storage: the LMS still has it all, only the course map will not show it.
  }
}

const data = readData();
const frame = document.createElement("iframe");
const bar = document.getElementById("lms-status") as HTMLElement;
const summary = document.getElementById("lms-summary") as HTMLElement;
const problem = document.getElementById("lms-error") as HTMLElement;
const root = new URL("./", location.href).href;

/** Whether this browser keeps the progress store (a sandboxed or private frame may refuse). */
function storageWorks(): boolean {
  try {
    localStorage.setItem(`${STORAGE_KEY}.probe`, "1");
    localStorage.removeItem(`${STORAGE_KEY}.probe`);
    return true;
  } catch {
    return false;
  }
}

function showError(message: string): void {
  bar.hidden = false;
  bar.classList.add("has-error");
  // textContent: the LMS's error text is not ours to trust as markup.
  problem.textContent = `${message} ${
    storageWorks()
      ? "Your progress is kept only until you close the course."
      : "This browser does not keep it either: it lasts until you close the course."
  }`;
}

/**
 * The course's frame, made here rather than in the HTML: a frame's name given before it is
 * first navigated stays its window.name for every page it shows, and with `reporting` the
 * lesson pages find that name and load their reporter.
 */
function open(loc: CourseLocation, reporting: boolean): void {
  frame.id = "course-frame";
  frame.className = "course-frame";
  frame.title = document.title;
  if (reporting) frame.name = FRAME_NAME;
  frame.src = loc.section === "" ? loc.page : `${loc.page}#${encodeURIComponent(loc.section)}`;
  document.body.prepend(frame);
}

/** One LMS session: from LMSInitialize to LMSFinish. */
interface Session {
  readonly lms: LmsConnection;
  readonly learner: string;
  /** The progress as reported, for a session that follows this one on the same page. */
  state(): CourseState;
  receive(msg: FrameReport): void;
  end(): void;
}

let session: Session | undefined;

function start(): void {
  const api = findApi(window);
  const lms = api ? new LmsConnection(api, showError) : undefined;
  if (!lms?.initialize()) {
    // No LMS (or one that refused to start): the course, as the plain site.
    open({ page: "index.html", section: "" }, false);
    return;
  }
  const s = connect(lms);
  session = s.session;
  open(s.place, true);
}

/** Where the frame is now, if it is a page of the course. */
function frameLocation(): CourseLocation | undefined {
  try {
    const href = frame.contentWindow?.location.href;
    const loc = href === undefined ? undefined : locationOf(href, root);
    return loc && data.pages.includes(loc.page) ? loc : undefined;
  } catch {
    // A frame gone to another site cannot be read.
    return undefined;
  }
}

/**
 * The session again, on a page the back/forward cache restored after its LMSFinish: the
 * frame shows what it showed, the same learner carries on; another learner gets a fresh page.
 */
function reconnect(): void {
  const before = session;
  if (before === undefined || before.lms.connected) return;
  const api = findApi(window);
  const lms = api ? new LmsConnection(api, showError) : undefined;
  if (!lms?.initialize()) return;
  if (lms.get("cmi.core.student_id") !== before.learner) {
    // Another learner's attempt: closed at once, but not as "completed", which Moodle makes of
    // a status left "not attempted" at LMSFinish; the reloaded page then opens it properly.
    const open = statusBeforeEmptyFinish(
      lms.get("cmi.core.lesson_status"),
      lms.get("cmi.core.lesson_mode", true),
    );
    if (open !== undefined) lms.set("cmi.core.lesson_status", open);
    lms.finish();
    location.reload();
    return;
  }
  session = connect(lms, { state: before.state(), place: frameLocation() }).session;
}

/** What a reconnected session carries over from the one before on this page. */
interface Carried {
  readonly state: CourseState;
  readonly place: CourseLocation | undefined;
}

function connect(lms: LmsConnection, carried?: Carried): { session: Session; place: CourseLocation } {
  const started = performance.now();
  const learner = lms.get("cmi.core.student_id");
  const key = learnerStorageKey(learner);
  // Anything but a new attempt ("resume", or "" after a session whose exit never arrived)
  // continues the LMS's record of this attempt.
  const fresh = lms.get("cmi.core.entry") === "ab-initio";
  const saved = fresh ? emptyState() : decodeSuspendData(lms.get("cmi.suspend_data"));
  const place = carried?.place ??
    (fresh ? undefined : parseLocation(lms.get("cmi.core.lesson_location"), data.pages)) ?? {
      page: "index.html",
      section: "",
    };
  let state = restrictTo(
    carried === undefined ? saved : mergeStates(saved, carried.state),
    data.lessons,
    data.exercises,
  );
  // Also on a reconnect: the store went with the session's end.
  writeLocal(key, state, new Date());
  document.body.dataset[KEY_ATTRIBUTE] = key;
  // Review (Moodle's next launch of a finished attempt), browse or no credit: the student
  // may work, the LMS keeps what it has, and nothing is set or committed.
  const recording = recordsAttempt(lms.get("cmi.core.lesson_mode", true), lms.get("cmi.core.credit", true));
  const mastery = masteryFrom(lms.get("cmi.student_data.mastery_score", true), data.masteryScore);
  const previousStatus = lms.get("cmi.core.lesson_status");
  const previousScore = lms.get("cmi.core.score.raw");
  let status: LessonStatus = "incomplete";
  let sentLocation = "";
  let sentExit: string | undefined;
  bar.hidden = false;

  const report = (): void => {
    if (!recording) {
      summary.textContent = "Connected to your LMS: a review, this attempt is not recorded.";
      return;
    }
    status = reportedStatus(statusOf(data, state, mastery), previousStatus);
    const score = reportedScore(finalScore(data, state), previousScore);
    if (score !== undefined) {
      lms.set("cmi.core.score.min", "0");
      lms.set("cmi.core.score.max", "100");
      lms.set("cmi.core.score.raw", String(score));
    }
    lms.set("cmi.core.lesson_status", status);
    lms.set("cmi.suspend_data", encodeSuspendData(state).text);
    // With every commit, not only at unload: a finish commit the browser drops during page
    // dismissal must not cost the student their resume.
    const exit = exitOf(data, status);
    if (exit !== sentExit && lms.set("cmi.core.exit", exit)) sentExit = exit;
    summary.textContent = `Connected to your LMS: ${
      score === undefined ? "" : `score ${score} of 100, `
    }${status}.`;
  };
  const setLocation = (loc: CourseLocation): boolean => {
    if (!recording) return false;
    const text = encodeLocation(loc);
    if (text === sentLocation) return false;
    sentLocation = text;
    return lms.set("cmi.core.lesson_location", text);
  };

  const commit = (): void => {
    if (recording) lms.commit();
  };

  report();
  setLocation(place);
  commit();
  let page = place.page;
  let lastProgress: string | undefined;

  const receive = (msg: FrameReport): void => {
    if (!lms.connected) return;
    if (msg.title !== "") frame.title = msg.title;
    let changed = false;
    const loc = locationOf(msg.href, root);
    if (loc && data.pages.includes(loc.page)) {
      setLocation(loc);
      // A new page is a lesson change; a new section within it waits for the next commit.
      if (loc.page !== page) changed = true;
      page = loc.page;
    }
    if (msg.progress !== undefined && msg.progress !== lastProgress) {
      // A new record in the store (an exercise checked, a lesson visited): commit, even when
      // the best scores stay as they were. A page that loads only repeats the last one.
      const first = lastProgress === undefined;
      lastProgress = msg.progress;
      const next = restrictTo(
        mergeStates(state, stateOf(parseProgress(msg.progress))),
        data.lessons,
        data.exercises,
      );
      if (!sameState(next, state)) {
        state = next;
        report();
        changed = true;
      }
      if (!first) changed = true;
    }
    if (changed) commit();
  };

  const end = (): void => {
    if (!lms.connected) return;
    if (recording) {
      // The frame's own address is the latest word on where the student is.
      const here = frameLocation();
      if (here) setLocation(here);
      lms.set("cmi.core.session_time", formatSessionTime(performance.now() - started));
      lms.set("cmi.core.exit", exitOf(data, status));
    } else {
      const open = statusBeforeEmptyFinish(previousStatus, lms.get("cmi.core.lesson_mode", true));
      if (open !== undefined) lms.set("cmi.core.lesson_status", open);
    }
    lms.finish();
    // The LMS has it all: nothing of this learner stays on the computer (a page back from the
    // back/forward cache writes it again from what this session reported).
    removeLearnerStores();
  };

  return { session: { lms, learner, state: () => state, receive, end }, place };
}

window.addEventListener("message", (e: MessageEvent<unknown>) => {
  if (e.origin !== location.origin || e.source !== frame.contentWindow) return;
  const msg = parseReport(e.data);
  if (msg) session?.receive(msg);
});
// Every pagehide ends the session, also one into the back/forward cache: a page kept there
// may never come back, and then only LMSFinish had closed the attempt.
window.addEventListener("pagehide", () => {
  session?.end();
});
window.addEventListener("pageshow", (e) => {
  if (e.persisted) reconnect();
});

start();

/*
 * The LMS side of the SCORM end-to-end test (tests/e2e/scorm.e2e.ts), as an LMS page would
 * be: scorm-again's Scorm12API as window.API, set up as Moodle's SCORM 1.2 player is with the
 * activity's default settings, every call logged, and the package's launch page in a frame.
 *
 * Like Moodle (mod/scorm/datamodels/scorm_12.js, request.js):
 *   - "Mastery score overrides status" on: scorm-again's mastery_override, which at LMSFinish
 *     turns the status into passed or failed whenever a score.raw is present;
 *   - cmi.student_data.mastery_score is the manifest's adlcp:masteryscore;
 *   - at LMSFinish a status still "not attempted" becomes "completed";
 *   - what the LMS keeps (window.lmsRecord) is what each successful commit sent; a commit
 *     or a finish made while the launch page unloads is lost, as the synchronous request of
 *     Moodle's older layouts is when the browser refuses it during page dismissal;
 *   - after LMSFinish the API may be initialized again (Moodle only resets a flag).
 *
 *   ?lms=none      no API at all (the course must run as the plain site)
 *   ?lms=errors    every LMSCommit fails with error 101, as an LMS whose server is down
 *   ?override=off  "Mastery score overrides status" off
 *   ?unload=kept   the commits made during unload reach the LMS (a beacon, another LMS)
 * window.lmsStart (set by the test before the page loads) is the cmi to start from, as the
 * LMS hands over the learner's attempt; window.lmsNextLearner, if set, the cmi of another
 * learner whose API replaces window.API after the next LMSFinish (a new login in the LMS).
 */
/* global Scorm12API */
"use strict";

const params = new URLSearchParams(location.search);
const mode = params.get("lms") ?? "api";
const override = params.get("override") !== "off";
const unloadKept = params.get("unload") === "kept";
/** [method, ...arguments, result], in call order. */
const lmsLog = [];
window.lmsLog = lmsLog;

/** The manifest's mastery score, as Moodle reads it at upload. */
function manifestMasteryScore() {
  const xhr = new XMLHttpRequest();
  xhr.open("GET", "course/imsmanifest.xml", false);
  xhr.send();
  const doc = new DOMParser().parseFromString(xhr.responseText, "application/xml");
  const el = doc.getElementsByTagNameNS("http://www.adlnet.org/xsd/adlcp_rootv1p2", "masteryscore")[0];
  return el ? el.textContent.trim() : "";
}

/** Whether the launch page is being dismissed: its requests would be refused. */
let unloading = false;

if (mode !== "none") {
  // Synchronous, no server: what the LMS keeps is window.lmsRecord.
  const settings = {
    autocommit: false,
    lmsCommitUrl: false,
    mastery_override: override,
    logLevel: 5,
  };
  const mastery = manifestMasteryScore();
  window.lmsLost = 0;
  /** Where in lmsLog each lost commit or finish is. */
  window.lmsLostAt = [];
  let fakeError = "0";

  /** The API as the LMS hands it over with learner `cmi`'s attempt. */
  const makeApi = (cmi) => {
    const api = new Scorm12API(settings);
    api.loadFromJSON({
      ...cmi,
      student_data: { ...(cmi.student_data ?? {}), ...(mastery === "" ? {} : { mastery_score: mastery }) },
    });
    window.lmsRecord = JSON.parse(JSON.stringify(api.cmi));
    const keep = () => {
      if (unloading && !unloadKept) {
        window.lmsLost++;
        window.lmsLostAt.push(lmsLog.length);
        return;
      }
      window.lmsRecord = JSON.parse(JSON.stringify(api.cmi));
    };
    for (const name of [
      "LMSInitialize",
      "LMSFinish",
      "LMSGetValue",
      "LMSSetValue",
      "LMSCommit",
      "LMSGetLastError",
      "LMSGetErrorString",
      "LMSGetDiagnostic",
    ]) {
      const real = api[name].bind(api);
      api[name] = (...args) => {
        let result;
        if (name === "LMSCommit" && mode === "errors") {
          fakeError = "101";
          result = "false";
        } else if (name === "LMSGetLastError" && fakeError !== "0") {
          result = fakeError;
          fakeError = "0";
        } else {
          if (name !== "LMSGetLastError") fakeError = "0";
          // A page that initializes (the launch page reloaded) is not the one being dismissed.
          if (name === "LMSInitialize") unloading = false;
          // Moodle's API starts again after LMSFinish; scorm-again's would refuse.
          if (name === "LMSInitialize" && api.isTerminated()) api.currentState = 0;
          // Moodle's StoreData at LMSFinish: a status still "not attempted" becomes
          // "completed". (scorm-again's autoCompleteLessonStatus never applies: it counts the
          // default "not attempted" as a status the SCO set.)
          if (name === "LMSFinish" && api.isInitialized() && api.cmi.core.lesson_status === "not attempted")
            api.cmi.core.lesson_status = "completed";
          result = real(...args);
          if ((name === "LMSCommit" || name === "LMSFinish") && String(result) === "true") keep();
          // Another learner logged in once this session is over: the LMS's API is now theirs.
          if (name === "LMSFinish" && window.lmsNextLearner) {
            const next = window.lmsNextLearner;
            window.lmsNextLearner = undefined;
            window.API = makeApi(next);
          }
        }
        if (name !== "LMSGetLastError" && name !== "LMSGetErrorString") lmsLog.push([name, ...args, result]);
        return result;
      };
    }
    return api;
  };

  window.API = makeApi(
    window.lmsStart ?? {
      core: {
        student_id: "s-1",
        student_name: "Student, Test",
        entry: "ab-initio",
        credit: "credit",
        lesson_mode: "normal",
      },
    },
  );
}

/** Ends the session as a student closing the activity does: the launch page unloads. */
window.endSession = () => {
  unloading = true;
  document.getElementById("sco").src = "about:blank";
};

addEventListener("DOMContentLoaded", () => {
  const frame = document.createElement("iframe");
  frame.id = "sco";
  frame.title = "SCORM activity";
  frame.src = "course/scorm.html";
  frame.addEventListener("load", () => {
    const win = frame.contentWindow;
    if (!win || win.location.href === "about:blank") return;
    // The launch page's own navigation (a reload): from its pagehide on, requests are refused.
    win.addEventListener(
      "pagehide",
      () => {
        unloading = true;
      },
      { capture: true },
    );
  });
  document.body.append(frame);
});

// Into the back/forward cache and back. On this window, not the launch page's: Chromium runs
// a listener the host adds to the launch page's window after the page's own (capture or
// not), so the launch page's finish at pagehide would arrive, and the commit it makes at
// pageshow would be lost. A parent gets pagehide and pageshow before its frames.
addEventListener(
  "pagehide",
  () => {
    unloading = true;
  },
  { capture: true },
);
addEventListener(
  "pageshow",
  (e) => {
    if (e.persisted) unloading = false;
  },
  { capture: true },
);

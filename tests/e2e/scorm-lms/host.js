/*
 * The LMS side of the SCORM end-to-end test (tests/e2e/scorm.e2e.ts), as an LMS page would
 * be: scorm-again's Scorm12API as window.API, set up as Moodle's SCORM 1.2 player is with the
 * activity's default settings, every call logged, and the package's launch page in a frame.
 *
 * Like Moodle (mod/scorm/datamodels/scorm_12.js, request.js):
 *   - "Mastery score overrides status" on: scorm-again's mastery_override, which at LMSFinish
 *     turns the status into passed or failed whenever a score.raw is present;
 *   - cmi.student_data.mastery_score is the manifest's adlcp:masteryscore;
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
 * LMS hands over the learner's attempt.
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
  const api = new Scorm12API({
    autocommit: false,
    lmsCommitUrl: false,
    mastery_override: override,
    logLevel: 5,
  });
  const start = window.lmsStart ?? {
    core: {
      student_id: "s-1",
      student_name: "Student, Test",
      entry: "ab-initio",
      credit: "credit",
      lesson_mode: "normal",
    },
  };
  const mastery = manifestMasteryScore();
  api.loadFromJSON({
    ...start,
    student_data: { ...(start.student_data ?? {}), ...(mastery === "" ? {} : { mastery_score: mastery }) },
  });
  window.lmsRecord = JSON.parse(JSON.stringify(api.cmi));
  window.lmsLost = 0;
  const keep = () => {
    if (unloading && !unloadKept) {
      window.lmsLost++;
      return;
    }
    window.lmsRecord = JSON.parse(JSON.stringify(api.cmi));
  };
  let fakeError = "0";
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
        // Moodle's API starts again after LMSFinish; scorm-again's would refuse.
        if (name === "LMSInitialize" && api.isTerminated()) api.currentState = 0;
        result = real(...args);
        if ((name === "LMSCommit" || name === "LMSFinish") && String(result) === "true") keep();
      }
      if (name !== "LMSGetLastError" && name !== "LMSGetErrorString") lmsLog.push([name, ...args, result]);
      return result;
    };
  }
  window.API = api;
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
    // Capture: at the window itself, before the launch page's own pagehide listener.
    win.addEventListener(
      "pagehide",
      () => {
        unloading = true;
      },
      { capture: true },
    );
    win.addEventListener("pageshow", (e) => {
      if (e.persisted) unloading = false;
    });
  });
  document.body.append(frame);
});

/**
 * Loaded by a lesson page only inside the SCORM launch page's frame: tells the launch page
 * where the student is and what the progress store holds, which it reports to the LMS. The
 * page never talks to the LMS itself (one SCO, one connection, held by the launch page).
 */
import { onUserScroll } from "../core/user-scroll";
import { read, subscribe } from "../core/progress";
import type { Progress } from "../core/progress";
import { CHANNEL, FRAME_NAME } from "./messages";
import type { FrameReport } from "./messages";

/** Inside the launch page's frame, and that page is ours (same origin, its marker). */
export function inLaunchFrame(): boolean {
  if (window.name !== FRAME_NAME || window.parent === window) return false;
  try {
    return window.parent.document.body.dataset.page === "scorm";
  } catch {
    // A parent of another origin is not our launch page.
    return false;
  }
}

export function startReporting(): void {
  let lastHref = "";
  const post = (progress?: Progress): void => {
    lastHref = location.href;
    const report: FrameReport = {
      channel: CHANNEL,
      href: location.href,
      title: document.title,
      ...(progress === undefined ? {} : { progress: JSON.stringify(progress) }),
    };
    window.parent.postMessage(report, location.origin);
  };
  post(read());
  subscribe((p) => {
    post(p);
  });
  const moved = (): void => {
    if (location.href !== lastHref) post();
  };
  window.addEventListener("hashchange", moved);
  // The section follows the reader's scrolling by replaceState, which fires no event: look
  // once the scroll has settled (after follow.ts, which registered first, has set the hash).
  onUserScroll(() => {
    setTimeout(moved, 0);
  });
  window.addEventListener("pagehide", moved);
}

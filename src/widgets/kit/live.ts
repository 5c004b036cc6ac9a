/**
 * A widget's live status: what a screen reader hears without moving its focus. Two kinds of
 * message go through it. An answer to what the reader did (a checked exercise, a refused
 * value) is said at once, throttled to one per ANNOUNCE_INTERVAL. A change of state is said
 * once it settles, as only the sentences of the summary that changed, and never closer than
 * CHANGE_INTERVAL to the message before: a drag is one message, Play one every 2 s, not a
 * pile of numbers the reader cannot keep up with.
 */

/** At most one answer per this many ms, the last one always said. */
const ANNOUNCE_INTERVAL = 500;
/** A change is said this long after the last change (a drag, a key held down, typing). */
const SETTLE_MS = 700;
/** While the state keeps changing (Play), at most one message this often. */
const CHANGE_INTERVAL = 2000;
/** After a release (drag end, key up), the pause before the settled state is said. */
const RELEASE_MS = 150;

export class LiveStatus {
  readonly element: HTMLParagraphElement;
  private answerTimer: ReturnType<typeof setTimeout> | undefined;
  private lastAnswer = -Infinity;
  private pendingAnswer = "";
  /** The summary's sentences when the status last spoke of the state. */
  private said: readonly string[] = [];
  private settleTimer: ReturnType<typeof setTimeout> | undefined;
  /** When the change waiting to be said began (undefined: none waiting). */
  private changeSince: number | undefined;
  /** When the status last spoke, any message. */
  private lastSpoken = -Infinity;

  /** `summary` gives the state's sentences as they are now. */
  constructor(private readonly summary: () => readonly string[]) {
    this.element = document.createElement("p");
    this.element.className = "widget-live";
    this.element.setAttribute("aria-live", "polite");
    this.element.setAttribute("aria-atomic", "true");
  }

  /** Says an answer to what the reader did; the state it leaves is then counted as said. */
  announce(message: string): void {
    this.pendingAnswer = message;
    if (this.answerTimer !== undefined) return;
    const wait = Math.max(0, this.lastAnswer + ANNOUNCE_INTERVAL - Date.now());
    const say = (): void => {
      this.answerTimer = undefined;
      this.lastAnswer = Date.now();
      this.speak(this.pendingAnswer);
      this.said = this.summary();
    };
    if (wait === 0) say();
    else this.answerTimer = setTimeout(say, wait);
  }

  /** The state as it is now counts as said: the reader found it in the description (at load). */
  heard(): void {
    this.said = this.summary();
  }

  /** Says `message` now, outside both throttles: the reader asked for it (the N key). */
  speak(message: string): void {
    this.lastSpoken = Date.now();
    this.element.textContent = message;
  }

  /** The state changed: what changed in its summary is said once the change settles. */
  changed(): void {
    const now = Date.now();
    this.changeSince ??= now;
    this.sayAt(Math.min(now + SETTLE_MS, this.changeSince + CHANGE_INTERVAL));
  }

  /** A pointer or key was released: a change waiting to be said is said shortly. */
  released(): void {
    if (this.settleTimer !== undefined) this.sayAt(Date.now() + RELEASE_MS);
  }

  private sayAt(time: number): void {
    if (this.settleTimer !== undefined) clearTimeout(this.settleTimer);
    const at = Math.max(time, this.lastSpoken + CHANGE_INTERVAL);
    this.settleTimer = setTimeout(
      () => {
        this.sayChanges();
      },
      Math.max(0, at - Date.now()),
    );
  }

  private sayChanges(): void {
    this.settleTimer = undefined;
    this.changeSince = undefined;
    const now = this.summary();
    const fresh = now.filter((c) => !this.said.includes(c));
    this.said = now;
    if (fresh.length > 0) this.speak(fresh.join(" "));
  }
}

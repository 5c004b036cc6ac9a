/**
 * The throttle on a widget's URL writes: at most one replaceState per URL_WRITE_INTERVAL
 * (Safari is slow at one per pointer move), the latest state always written, and every
 * write still waiting done at once when the page asks (FLUSH_URL_EVENT: before a reload, a
 * copied link). The widget says what to write; this only says when.
 */
import { FLUSH_URL_EVENT } from "../core/url-state";

const URL_WRITE_INTERVAL = 250;

/** Writers with a write waiting: one window listener serves them all. */
const pending = new Set<UrlWriter>();
let listening = false;

function listenForFlush(): void {
  if (listening) return;
  listening = true;
  window.addEventListener(FLUSH_URL_EVENT, () => {
    for (const writer of [...pending]) writer.flush();
  });
}

export class UrlWriter {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private last = 0;

  constructor(private readonly write: () => void) {}

  /** A write soon: now if the last was long enough ago, else when the interval is up. */
  schedule(): void {
    if (this.timer !== undefined) return;
    const wait = Math.max(0, this.last + URL_WRITE_INTERVAL - Date.now());
    listenForFlush();
    pending.add(this);
    this.timer = setTimeout(() => {
      this.timer = undefined;
      pending.delete(this);
      this.run();
    }, wait);
  }

  /** The waiting write, now (nothing if none waits). */
  flush(): void {
    if (this.timer === undefined) return;
    this.cancel();
    this.run();
  }

  /** Drops the waiting write: the state it would write is gone (a Reset). */
  cancel(): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    pending.delete(this);
  }

  private run(): void {
    this.last = Date.now();
    this.write();
  }
}

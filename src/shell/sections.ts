/** The lesson's sections (`section.lesson-section`), shared by presentation and presenter view. */

export function lessonSections(root: ParentNode = document): HTMLElement[] {
  return [...root.querySelectorAll<HTMLElement>("section.lesson-section")].filter((s) => s.id !== "");
}

export function sectionTitle(section: HTMLElement | undefined): string {
  const h = section?.querySelector("h1, h2");
  return h?.textContent.trim() ?? "";
}

export function indexOfSection(sections: readonly HTMLElement[], id: string | undefined): number {
  const i = id === undefined ? -1 : sections.findIndex((s) => s.id === id);
  return Math.max(0, i);
}

/** Shows only `sections[index]` (class is-current, the others hidden). */
export function showOnly(sections: readonly HTMLElement[], index: number): void {
  sections.forEach((s, i) => {
    const current = i === index;
    s.classList.toggle("is-current", current);
    s.hidden = !current;
  });
}

export function showAll(sections: readonly HTMLElement[]): void {
  for (const s of sections) {
    s.classList.remove("is-current");
    s.hidden = false;
  }
}

export function pageSlug(): string {
  return document.body.dataset.page ?? "";
}

export const CHANNEL_NAME = "rotations-present";

export interface GotoMessage {
  readonly type: "goto";
  readonly page: string;
  /** The slide's id (`why`, `why.2`): the name kept for the presenter views already open. */
  readonly section: string;
  /** The slide's steps as "at/of" ("" when it has none): what the presenter view counts. */
  readonly steps: string;
}

/** A message from the channel, if it is a well-formed goto; anything else is dropped. */
export function parseGoto(data: unknown): GotoMessage | undefined {
  if (typeof data !== "object" || data === null) return undefined;
  const { type, page, section, steps } = data as Record<string, unknown>;
  if (type !== "goto" || typeof page !== "string" || typeof section !== "string") return undefined;
  return {
    type,
    page,
    section,
    steps: typeof steps === "string" && /^\d{1,4}\/\d{1,4}$/u.test(steps) ? steps : "",
  };
}

/**
 * `{ type: "move", page, direction }`: the presenter view's Next or Previous, sent to the
 * projected window, which takes it as a PageDown or PageUp. Returns the direction, if any.
 */
export function isMoveMessage(data: unknown, page: string): 1 | -1 | undefined {
  if (typeof data !== "object" || data === null) return undefined;
  const { type, page: p, direction } = data as Record<string, unknown>;
  if (type !== "move" || p !== page) return undefined;
  return direction === 1 || direction === -1 ? direction : undefined;
}

/**
 * `{ type: "where", page }`: sent by a presenter view as it opens, so that it follows the
 * projected window rather than dragging it back to the section in its own URL.
 */
export function isWhereMessage(data: unknown, page: string): boolean {
  if (typeof data !== "object" || data === null) return false;
  const { type, page: p } = data as Record<string, unknown>;
  return type === "where" && p === page;
}

export function openChannel(): BroadcastChannel | undefined {
  try {
    return typeof BroadcastChannel === "function" ? new BroadcastChannel(CHANNEL_NAME) : undefined;
  } catch {
    return undefined;
  }
}

/**
 * How a handout (the deck's PDF, src/shell/handout.ts) asks a 3D view for a still of its
 * picture: a `scene-still` CustomEvent dispatched on the view's canvas, whose `detail.url`
 * the view fills in with a PNG data URL before dispatchEvent returns. A module of its own,
 * without three.js, so that the shell can ask without loading it.
 */
export const STILL_EVENT = "scene-still";

export interface StillRequest {
  url: string;
}

export function isStillRequest(detail: unknown): detail is StillRequest {
  return typeof detail === "object" && detail !== null && "url" in detail;
}

/** The still of one canvas, or "" when it has no picture (not a 3D view, no context now). */
export function requestStill(canvas: HTMLCanvasElement): string {
  const detail: StillRequest = { url: "" };
  canvas.dispatchEvent(new CustomEvent(STILL_EVENT, { detail }));
  return detail.url;
}

/**
 * Embed mode (`?embed`, `html.embedded`): no site chrome, and the page's height posted to
 * the parent frame in the message Canvas understands, so the LMS sizes the iframe to fit.
 */

export function frameResizeMessage(height: number): string {
  return JSON.stringify({ subject: "lti.frameResize", height: Math.ceil(height) });
}

export interface BodyBox {
  /** The body's border-box height (getBoundingClientRect().height). */
  readonly height: number;
  readonly marginTop: number;
  readonly marginBottom: number;
}

/**
 * The height the content needs: the body's own box and margins. Not the root's
 * scrollHeight, which is never less than the frame itself, so a frame could grow but never
 * shrink back (900 px of frame around a 555 px widget reported 900).
 */
export function contentHeight(box: BodyBox): number {
  const parts = [box.height, box.marginTop, box.marginBottom].map((n) =>
    Number.isFinite(n) ? Math.max(0, n) : 0,
  );
  return Math.ceil(parts.reduce((a, b) => a + b, 0));
}

/** Worth a message: a change of a pixel or more (sub-pixel jitter would echo between frame and page). */
export function heightChanged(last: number | undefined, next: number): boolean {
  return last === undefined || Math.abs(next - last) >= 1;
}

function measure(): number {
  const body = document.body;
  const style = getComputedStyle(body);
  return contentHeight({
    height: body.getBoundingClientRect().height,
    marginTop: parseFloat(style.marginTop),
    marginBottom: parseFloat(style.marginBottom),
  });
}

export function setupEmbed(): void {
  document.documentElement.classList.add("embedded");
  // Only inside a frame: a page opened on its own has nobody to tell.
  if (window.parent === window) return;
  let last: number | undefined;
  const post = (): void => {
    const height = measure();
    if (!heightChanged(last, height)) return;
    last = height;
    // The height is all it says, so any parent may read it: the LMS's origin is not known here.
    window.parent.postMessage(frameResizeMessage(height), "*");
  };
  if (document.readyState === "complete") post();
  else window.addEventListener("load", post, { once: true });
  // The body is as tall as its content in embed mode (base.css), so its size is the signal.
  if (typeof ResizeObserver === "function") new ResizeObserver(post).observe(document.body);
  else window.addEventListener("resize", post);
}

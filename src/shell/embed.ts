/**
 * Embed mode (`?embed`, `html.embedded`): no site chrome, and the page's height posted to
 * the parent frame in the message Canvas understands, so the LMS sizes the iframe to fit.
 */

export function frameResizeMessage(height: number): string {
  return JSON.stringify({ subject: "lti.frameResize", height: Math.ceil(height) });
}

export function setupEmbed(): void {
  document.documentElement.classList.add("embedded");
  // Only inside a frame: a page opened on its own has nobody to tell.
  if (window.parent === window) return;
  let last = -1;
  const post = (): void => {
    const height = document.documentElement.scrollHeight;
    if (height === last) return;
    last = height;
    // The height is all it says, so any parent may read it: the LMS's origin is not known here.
    window.parent.postMessage(frameResizeMessage(height), "*");
  };
  if (document.readyState === "complete") post();
  else window.addEventListener("load", post, { once: true });
  if (typeof ResizeObserver === "function") new ResizeObserver(post).observe(document.body);
  else window.addEventListener("resize", post);
}

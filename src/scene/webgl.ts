/**
 * Whether this browser can draw with WebGL 2, asked before three.js is given a canvas: a
 * renderer that fails to start throws, and a lesson should say in words what is missing.
 * three.js (since r163) needs WebGL 2; WebGL 1 alone is reported as such.
 */
export type WebGLSupport =
  | { readonly ok: true; readonly context: WebGL2RenderingContext }
  | { readonly ok: false; readonly reason: string };

export function webglContext(canvas: HTMLCanvasElement): WebGLSupport {
  const gl2 = attempt(() => canvas.getContext("webgl2", { antialias: true, alpha: true }));
  if (gl2) return { ok: true, context: gl2 };
  // Asked on another canvas: a canvas keeps the first kind of context it was given.
  const gl1 = attempt(() => document.createElement("canvas").getContext("webgl")) !== null;
  return {
    ok: false,
    reason: gl1
      ? "This 3D view needs WebGL 2, and this browser offers only WebGL 1."
      : "This 3D view needs WebGL, which this browser does not offer or has switched off.",
  };
}

/** getContext may throw in a locked-down browser instead of returning null: both mean no. */
function attempt<T>(get: () => T | null): T | null {
  try {
    return get();
  } catch {
    return null;
  }
}

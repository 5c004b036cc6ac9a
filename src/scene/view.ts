/**
 * The 3D view a widget draws in: a three.js renderer that draws only when asked
 * (`requestRender()`, at most once per animation frame, never in a loop while idle),
 * resized by a ResizeObserver with the device pixel ratio capped, disposed with every
 * geometry and material when the widget leaves the page, and a fallback in words when
 * WebGL is missing.
 *
 * A page may hold only so many live WebGL contexts (Chromium keeps 16, across its tabs, and
 * evicts the oldest beyond that, for good: an evicted context never gets
 * `webglcontextrestored`). So a view holds one only while it is near the screen: far off it
 * (or hidden, as the other sections in presentation mode) it frees its context, and makes a
 * new canvas and renderer when it comes back. A context lost for any other reason (forced,
 * evicted, a GPU reset) is waited for briefly, then replaced the same way once the view is
 * on screen. The scene, its objects and the widget's state live on across renderers.
 * Each frame's JS time goes into the page's bounded frame log (frame-log.ts).
 */
import {
  AmbientLight,
  BufferGeometry,
  DirectionalLight,
  Material,
  Mesh,
  type Object3D,
  OrthographicCamera,
  Scene,
  Texture,
  WebGLRenderer,
  Line,
  LineSegments,
  Points,
  Sprite,
} from "three";
import { frameLog } from "./frame-log";
import { isStillRequest, STILL_EVENT } from "./still";
import { webglContext } from "./webgl";

/** More pixels than twice the CSS size cost fill rate and look no sharper. */
const MAX_PIXEL_RATIO = 2;

/**
 * A view holds a context while within this much of the viewport: two screens above and
 * below, so that ordinary scrolling never meets a view that is still starting, while a long
 * lesson keeps only the few views around the reader alive.
 */
const KEEP_MARGIN = "200% 0px";

/**
 * A view must have been far off for this long before it frees its context: scrolling past
 * and back, or a quick look elsewhere, costs nothing.
 */
const RELEASE_DELAY_MS = 10_000;

/** A lost context gets this long to come back by itself before the view makes a new one. */
const RESTORE_WAIT_MS = 1000;
/** A new context lost again this soon makes the next wait twice as long, up to RETRY_MAX_MS. */
const UNSTABLE_MS = 5000;
const RETRY_MAX_MS = 30_000;

export const LOST_TEXT =
  "The 3D view lost its WebGL context (the graphics driver was reset, or too many views are open). It starts again by itself while it is on screen; the values below still follow every change.";

export interface SceneViewOptions {
  /** The name in the `frame:<name>` records of the frame log. */
  readonly name: string;
  /** Half the height of what the camera sees, in scene units. */
  readonly halfHeight: number;
  /** Called inside each frame, before drawing: the widget moves its objects here. */
  readonly beforeRender?: () => void;
  /** The canvas's accessible name. */
  readonly label: string;
  /**
   * Draws the frame in place of the one `renderer.render(scene, camera)`: for a widget that
   * shows several views in one canvas (viewports and scissor), since a page may hold only a
   * few WebGL contexts. Given the canvas's CSS size.
   */
  readonly draw?: (renderer: WebGLRenderer, width: number, height: number) => void;
  /** Told when the picture comes and goes (a lost context, a new one): for overlays on it. */
  readonly onDrawingChange?: (drawing: boolean) => void;
}

/** One observer for every view of the page, each host mapped to its view. */
const nearViews = new Map<Element, SceneView>();
let nearObserver: IntersectionObserver | undefined;

function watchNear(view: SceneView): void {
  if (typeof IntersectionObserver !== "function") return;
  nearObserver ??= new IntersectionObserver(
    (entries) => {
      for (const entry of entries) nearViews.get(entry.target)?.setNear(entry.isIntersecting);
    },
    { rootMargin: KEEP_MARGIN },
  );
  nearViews.set(view.host, view);
  nearObserver.observe(view.host);
}

function unwatchNear(view: SceneView): void {
  if (nearViews.get(view.host) !== view) return;
  nearViews.delete(view.host);
  nearObserver?.unobserve(view.host);
}

/** Tells the renderer that had them uploaded to free its copies; the objects stay usable. */
function freeGpuCopies(root: Object3D): void {
  root.traverse((o: Object3D) => {
    if (!(
      o instanceof Mesh ||
      o instanceof Line ||
      o instanceof LineSegments ||
      o instanceof Points ||
      o instanceof Sprite
    ))
      return;
    const g: unknown = o.geometry;
    if (g instanceof BufferGeometry) g.dispose();
    const m: unknown = o.material;
    for (const mat of Array.isArray(m) ? m : [m]) {
      if (!(mat instanceof Material)) continue;
      for (const value of Object.values(mat)) if (value instanceof Texture) value.dispose();
      mat.dispose();
    }
  });
}

export class SceneView {
  readonly scene = new Scene();
  readonly camera: OrthographicCamera;
  /** The words shown instead of the picture when there is no WebGL. */
  readonly notice: HTMLParagraphElement = document.createElement("p");
  private current: HTMLCanvasElement;
  private renderer: WebGLRenderer | undefined;
  private frame: number | undefined;
  private observer: ResizeObserver | undefined;
  private lost = false;
  private disposed = false;
  /** No WebGL at all here: the words stay, and nothing is tried again. */
  private unsupported = false;
  /** Whether the view is within KEEP_MARGIN of the viewport (true until the observer says). */
  private near = true;
  /** Whether `current` has had a context: a canvas keeps its first one, lost or not. */
  private used = false;
  private retry: ReturnType<typeof setTimeout> | undefined;
  private releaseTimer: ReturnType<typeof setTimeout> | undefined;
  /**
   * Set while the view has given its context back on purpose (far off screen): the canvas
   * stays, and WEBGL_lose_context gives the same canvas a context again on return.
   */
  private released: WEBGL_lose_context | undefined;
  /** A render asked for while released: drawn once the context is back. */
  private renderWanted = false;
  private retryDelay = RESTORE_WAIT_MS;
  private startedAt = 0;
  private width = 0;
  private height = 0;
  private pixelRatio = 0;
  /** "frame:<name>", made once: a frame allocates no string. */
  private readonly logName: string;

  constructor(
    readonly host: HTMLElement,
    private readonly options: SceneViewOptions,
  ) {
    this.logName = `frame:${options.name}`;
    const h = options.halfHeight;
    this.camera = new OrthographicCamera(-h, h, h, -h, 0.1, 50);
    this.camera.position.set(0, 0, 10);
    this.camera.lookAt(0, 0, 0);
    this.notice.className = "scene-notice";
    this.notice.hidden = true;
    this.current = this.makeCanvas();
    host.append(this.current, this.notice);

    const support = webglContext(this.current);
    this.used = true;
    if (!support.ok) {
      this.unsupported = true;
      this.fail(`${support.reason} The values below still follow every change.`);
      return;
    }
    if (!this.startRenderer(support.context)) {
      this.unsupported = true;
      this.fail("This 3D view could not start WebGL. The values below still follow every change.");
      return;
    }
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(2, 4, 5);
    this.scene.add(sun);

    if (typeof ResizeObserver === "function") {
      this.observer = new ResizeObserver(() => {
        this.resize();
      });
      this.observer.observe(host);
    }
    // A scaled ancestor (the deck's stage) changes the size on screen, not the layout size.
    window.addEventListener("resize", this.onWindowResize);
    this.resize();
    watchNear(this);
  }

  /** The canvas drawn in now: a new one replaces it whenever the context is made anew. */
  get canvas(): HTMLCanvasElement {
    return this.current;
  }

  /** True when there is a picture to draw (WebGL started and its context is not lost). */
  get drawing(): boolean {
    // Released on purpose is still "drawing" to the widget: its input keeps working, and the
    // picture is drawn as soon as the view is back near the screen.
    return (this.renderer !== undefined || this.released !== undefined) && !this.lost && !this.disposed;
  }

  /** The camera-plane point under a pointer event (x right, y up, scene units). */
  cameraPoint(clientX: number, clientY: number): { x: number; y: number } {
    const r = this.current.getBoundingClientRect();
    const h = this.options.halfHeight;
    const scale = r.height > 0 ? (2 * h) / r.height : 0;
    return { x: (clientX - (r.left + r.width / 2)) * scale, y: (r.top + r.height / 2 - clientY) * scale };
  }

  /** Draws once, on the next animation frame; calls in between are merged into that one. */
  requestRender(): void {
    if (this.released) {
      this.renderWanted = true;
      return;
    }
    if (!this.drawing || this.frame !== undefined) return;
    this.frame = requestAnimationFrame(this.onFrame);
  }

  /** Called by the page's IntersectionObserver: near the viewport, or far from it (or hidden). */
  setNear(near: boolean): void {
    if (this.disposed || this.unsupported || near === this.near) return;
    this.near = near;
    if (this.releaseTimer !== undefined) clearTimeout(this.releaseTimer);
    this.releaseTimer = undefined;
    if (!near) {
      // Far away: the context goes back to the browser, for the views the reader is at.
      this.releaseTimer = setTimeout(() => {
        this.releaseTimer = undefined;
        this.release();
      }, RELEASE_DELAY_MS);
      return;
    }
    if (this.released) this.reacquire();
    else if (!this.renderer && this.retry === undefined) this.restart();
  }

  /** Gives the context back (the view is far off); the canvas and the scene stay. */
  private release(): void {
    const renderer = this.renderer;
    if (!renderer || this.lost || this.disposed) return;
    const ext = renderer.getContext().getExtension("WEBGL_lose_context");
    if (!ext) {
      this.dropRenderer();
      return;
    }
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    this.frame = undefined;
    freeGpuCopies(this.scene);
    renderer.dispose();
    this.renderer = undefined;
    this.released = ext;
    this.renderWanted = true;
    ext.loseContext();
  }

  /** Asks for the released context again; a new canvas if the browser does not give it back. */
  private reacquire(): void {
    const ext = this.released;
    if (!ext) return;
    ext.restoreContext();
    if (this.retry !== undefined) clearTimeout(this.retry);
    this.retry = setTimeout(() => {
      this.retry = undefined;
      if (!this.released || this.disposed) return;
      this.released = undefined;
      if (this.near) this.restart();
    }, RESTORE_WAIT_MS);
  }

  // One function for every frame: requestRender allocates no closure per frame.
  private readonly onFrame = (): void => {
    this.frame = undefined;
    this.render();
  };

  private render(): void {
    if (!this.drawing || !this.renderer || this.width === 0 || this.height === 0) return;
    const start = performance.now();
    this.options.beforeRender?.();
    if (this.options.draw) this.options.draw(this.renderer, this.width, this.height);
    else this.renderer.render(this.scene, this.camera);
    frameLog().record(this.logName, start, performance.now());
  }

  private makeCanvas(): HTMLCanvasElement {
    const canvas = document.createElement("canvas");
    canvas.className = "scene-canvas";
    canvas.setAttribute("role", "img");
    canvas.setAttribute("aria-label", this.options.label);
    canvas.addEventListener(STILL_EVENT, this.onStill);
    return canvas;
  }

  /**
   * A still of the picture for a handout (the deck's PDF): drawn now and read in the same
   * task, before the browser may clear the drawing buffer, so no context needs
   * preserveDrawingBuffer (and its cost on every frame). Empty when there is no picture.
   */
  private readonly onStill = (e: Event): void => {
    if (!(e instanceof CustomEvent) || !isStillRequest(e.detail)) return;
    this.render();
    if (!this.renderer || this.width === 0 || this.height === 0) return;
    try {
      e.detail.url = this.current.toDataURL("image/png");
    } catch {
      // A canvas that cannot be read (it never can here: no cross-origin textures) has no still.
    }
  };

  private startRenderer(context: WebGL2RenderingContext): boolean {
    try {
      this.renderer = new WebGLRenderer({ canvas: this.current, context, antialias: true });
    } catch {
      return false;
    }
    this.renderer.setClearColor(0x000000, 0);
    this.current.addEventListener("webglcontextlost", this.onLost);
    this.current.addEventListener("webglcontextrestored", this.onRestored);
    this.startedAt = performance.now();
    return true;
  }

  /** A new canvas, context and renderer for the same scene; false when WebGL refuses one now. */
  private restart(): boolean {
    if (this.disposed || this.unsupported) return false;
    this.released = undefined;
    if (this.renderer) this.dropRenderer();
    if (this.used) {
      const fresh = this.makeCanvas();
      fresh.hidden = this.current.hidden;
      this.current.replaceWith(fresh);
      this.current = fresh;
    }
    const support = webglContext(this.current);
    this.used = true;
    if (!support.ok || !this.startRenderer(support.context)) {
      // Refused for now (the browser may block WebGL for a while after resets): said, and
      // tried again when the view next comes on screen.
      this.lost = true;
      this.showNotice(LOST_TEXT);
      return false;
    }
    this.lost = false;
    this.notice.hidden = true;
    this.current.hidden = false;
    this.width = 0;
    this.height = 0;
    this.resize();
    this.requestRender();
    this.options.onDrawingChange?.(true);
    return true;
  }

  private readonly onLost = (e: Event): void => {
    if (e.target !== this.current || this.disposed) return;
    if (this.released) {
      // The view's own release: asked for back with restoreContext, so not a loss to report.
      e.preventDefault();
      return;
    }
    // preventDefault asks the browser to give the context back when it can; if it does not
    // within RESTORE_WAIT_MS (an evicted context never comes back), the view makes a new one.
    e.preventDefault();
    this.lost = true;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    this.frame = undefined;
    this.showNotice(LOST_TEXT);
    this.options.onDrawingChange?.(false);
    // A context that keeps being taken (more views on screen than the browser allows) is
    // retried less and less often, so that views never take turns evicting each other.
    this.retryDelay =
      performance.now() - this.startedAt < UNSTABLE_MS
        ? Math.min(this.retryDelay * 2, RETRY_MAX_MS)
        : RESTORE_WAIT_MS;
    this.scheduleRetry();
  };

  private readonly onRestored = (e: Event): void => {
    if (e.target !== this.current || this.disposed) return;
    if (this.released) {
      this.released = undefined;
      if (this.retry !== undefined) clearTimeout(this.retry);
      this.retry = undefined;
      const context = this.current.getContext("webgl2");
      if (!context || !this.startRenderer(context)) {
        this.restart();
        return;
      }
      this.width = 0;
      this.height = 0;
      this.resize();
      if (this.renderWanted) this.requestRender();
      this.renderWanted = false;
      return;
    }
    if (!this.lost) return;
    if (this.retry !== undefined) clearTimeout(this.retry);
    this.retry = undefined;
    this.lost = false;
    this.notice.hidden = true;
    this.current.hidden = false;
    this.requestRender();
    this.options.onDrawingChange?.(true);
  };

  private scheduleRetry(): void {
    if (this.retry !== undefined) clearTimeout(this.retry);
    this.retry = setTimeout(() => {
      this.retry = undefined;
      if (!this.lost || this.disposed) return;
      // Off screen, the dead renderer goes now and the new one waits for the view's return.
      if (this.near) this.restart();
      else if (this.renderer) this.dropRenderer();
    }, this.retryDelay);
  }

  /** Frees the renderer and its context; the scene and the canvas stay. */
  private dropRenderer(): void {
    const renderer = this.renderer;
    if (!renderer) return;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    this.frame = undefined;
    // Before the loss that follows: the view's own release is not a loss to report.
    this.current.removeEventListener("webglcontextlost", this.onLost);
    this.current.removeEventListener("webglcontextrestored", this.onRestored);
    // The renderer listens on every geometry, material and texture it uploaded: told to
    // free them, it lets go of them, and they of it, so no old renderer stays reachable.
    freeGpuCopies(this.scene);
    renderer.dispose();
    renderer.forceContextLoss();
    this.renderer = undefined;
  }

  private readonly onWindowResize = (): void => {
    this.resize();
  };

  private resize(): void {
    if (!this.renderer) return;
    const w = Math.round(this.host.clientWidth);
    const h = Math.round(this.host.clientHeight);
    // Drawn at the size on screen: the deck scales its 1280×720 stage by 1.5 at 1920×1080,
    // and a canvas drawn at its layout size would be blown up, blurred, by the scale.
    const onScreen = this.host.getBoundingClientRect().width;
    const scale = w > 0 && onScreen > 0 ? onScreen / w : 1;
    const ratio = Math.min((window.devicePixelRatio || 1) * scale, MAX_PIXEL_RATIO);
    if (w === this.width && h === this.height && ratio === this.pixelRatio) return;
    this.width = w;
    this.height = h;
    this.pixelRatio = ratio;
    if (w === 0 || h === 0) return;
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(w, h, false);
    const half = this.options.halfHeight;
    const aspect = w / h;
    this.camera.left = -half * aspect;
    this.camera.right = half * aspect;
    this.camera.top = half;
    this.camera.bottom = -half;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  private showNotice(text: string): void {
    this.notice.textContent = text;
    this.notice.hidden = false;
    this.current.hidden = true;
  }

  private fail(text: string): void {
    this.showNotice(text);
    this.host.classList.add("scene-unavailable");
  }

  /** Frees the GPU's copies of every geometry and material, and the context itself. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    unwatchNear(this);
    if (this.retry !== undefined) clearTimeout(this.retry);
    this.retry = undefined;
    if (this.releaseTimer !== undefined) clearTimeout(this.releaseTimer);
    this.releaseTimer = undefined;
    this.released = undefined;
    this.observer?.disconnect();
    window.removeEventListener("resize", this.onWindowResize);
    if (this.renderer) this.dropRenderer();
    else freeGpuCopies(this.scene);
    this.current.remove();
    this.notice.remove();
  }
}

/**
 * <complex-plane z="1,2,0" w="3,-1,0" theta="30" snap mode="product">: the complex plane in
 * SVG. In "product" mode z and w are dragged (pointer, touch, arrow keys) and zw, z + w and
 * z* follow, with arcs showing the arguments adding up; "euler" runs e^{iθ} round the unit
 * circle; "rotate" and "scale" multiply a letter F by e^{iθ} or by z. The geometry is
 * ./plane, the words ./readout, the picture ./figure and the controls ./panel; this file
 * ties them to the state and handles input.
 */
import "./complex-plane.css";
import type { Complex } from "../../math/complex";
import { complex } from "../../math/complex";
import { vec3 } from "../../math/vec3";
import type { KeyHelp, StepPosition } from "../base";
import { WidgetElement, defineWidget } from "../base";
import { Motion } from "../kit/motion";
import { complexPlaneKeys, summarizeComplexPlane } from "../kit/summaries/complex-plane";
import { LiveTex } from "../live-tex";
import type { Handle } from "./figure";
import { PlaneFigure } from "./figure";
import type { Panel } from "./panel";
import { buildPanel } from "./panel";
import type { Mode, PlaneState, ViewPoint } from "./plane";
import {
  SHAPE,
  SNAP_ANGLE,
  THETA_STEP,
  fitExtent,
  fromView,
  isMode,
  keyStep,
  pick,
  place,
  stateOf,
  stepTheta,
  thetaStepPosition,
  toView,
  transformShape,
} from "./plane";
import { describeState, readoutLines, readoutTex, showAngle } from "./readout";

/** One turn of e^{iθ} takes this long when playing: slow enough to follow the projections. */
const TURN_MS = 8000;
/** With reduced motion, playing jumps by one 30° step this often instead of moving smoothly. */
const REDUCED_STEP_MS = 1200;

class ComplexPlane extends WidgetElement<"complex-plane"> {
  private readonly figure = new PlaneFigure((name, e) => {
    this.onKey(name, e);
  });
  private readonly motion = new Motion({
    advance: (dt) => {
      let theta = this.state.theta + (360 * dt) / TURN_MS;
      if (theta >= 360) theta -= 360;
      this.setValues({ theta: Math.round(theta * 10) / 10 });
      return true;
    },
    // Jumps, not motion: the same stops as the clicker's.
    jump: () => {
      const next = stepTheta(this.state.theta, 1) ?? THETA_STEP;
      this.setValues({ theta: next >= 360 ? 0 : next });
      return true;
    },
    jumpMs: REDUCED_STEP_MS,
    start: () => {
      if (this.state.theta >= 360) this.setValues({ theta: 0 });
    },
    changed: (playing) => {
      // Whole degrees once it stops: a shared link should not say θ = 123.4.
      if (playing) this.update();
      else this.setValues({ theta: Math.round(this.state.theta) });
    },
  });
  private panel: Panel | undefined;
  private extent = 2;
  private dragging: { handle: Handle; pointer: number } | undefined;
  private liveTex: LiveTex | undefined;

  constructor() {
    super("complex-plane");
  }

  private get mode(): Mode {
    const m = this.state.mode;
    return isMode(m) ? m : "product";
  }

  private point(name: Handle): Complex {
    const v = this.state[name];
    return complex(v.x, v.y);
  }

  private get planeState(): PlaneState {
    return {
      z: this.point("z"),
      w: this.point("w"),
      theta: this.state.theta,
      snap: this.state.snap,
      mode: this.mode,
    };
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    const svg = this.figure.svg;
    const panel = buildPanel(
      {
        id: this.widgetId,
        motion: this.motion,
        thetaWords: () => showAngle(this.state.theta).text,
        mode: (m) => {
          this.motion.pause();
          this.setValues({ mode: m });
          this.refit();
        },
        snap: (on) => {
          this.toggleSnap(on);
        },
        theta: (degrees) => {
          this.motion.pause();
          this.setValues({ theta: degrees });
        },
      },
      svg,
    );
    this.panel = panel;
    this.liveTex = new LiveTex(panel.tex, this, () => ({
      tex: readoutTex(this.planeState),
      text: readoutLines(this.planeState)
        .map((l) => l.text)
        .join("; "),
    }));
    this.listen(svg);
    this.body.append(panel.controls, panel.layout);
    this.keepsArrowKeys(
      svg as unknown as HTMLElement,
      "Arrow keys move the focused point by 0.1, Shift+arrows by 0.5; with snapping, ←/→ turn it by 15° and ↑/↓ change its length.",
    );
    this.refit();
  }

  private listen(svg: SVGSVGElement): void {
    svg.setAttribute("role", "group");
    // Chromium makes a clipping box without focusable content a tab stop, as in the euler and
    // rotate modes, which have no point: the points are the tab stops, never the plane itself.
    svg.setAttribute("tabindex", "-1");
    svg.setAttribute("aria-label", "The complex plane: real axis across, imaginary axis up");
    svg.addEventListener("pointerdown", (e) => {
      this.onPointerDown(e);
    });
    svg.addEventListener("pointermove", (e) => {
      this.onPointerMove(e);
    });
    const end = (e: PointerEvent): void => {
      this.onPointerUp(e);
    };
    svg.addEventListener("pointerup", end);
    svg.addEventListener("pointercancel", end);
    svg.addEventListener("lostpointercapture", end);
    // Chromium reads touch-action only on the root <svg>, not on a handle inside it, so the
    // page would scroll under a dragged point. A touch that starts a drag (pointerdown came
    // first and set `dragging`) or lands on a handle keeps the finger; any other swipe scrolls.
    const keepFinger = (e: TouchEvent): void => {
      const onHandle = e.target instanceof Element && e.target.closest(".cp-handle") !== null;
      if (this.dragging !== undefined || (e.type === "touchstart" && onHandle)) e.preventDefault();
    };
    svg.addEventListener("touchstart", keepFinger, { passive: false });
    svg.addEventListener("touchmove", keepFinger, { passive: false });
  }

  /** The extent that shows what the mode draws; kept still during a drag so the pointer stays on its point. */
  private refit(): void {
    const s = this.planeState;
    const { zw, sum, conjugate } = stateOf(s);
    const points: Complex[] =
      s.mode === "product"
        ? [s.z, s.w, zw, sum, conjugate]
        : s.mode === "scale"
          ? [s.z, ...transformShape(SHAPE, s.z), complex(1.2, 1.2)]
          : [complex(1.2, 1.2)];
    const next = fitExtent(points);
    if (next !== this.extent || !this.figure.hasGrid) {
      this.extent = next;
      this.figure.drawGrid(next);
      this.figure.draw(s, next);
    }
  }

  /* ------------------------------------------------------------ drawing */

  protected update(): void {
    const panel = this.panel;
    if (!panel) return;
    const s = this.planeState;
    panel.mode.set(s.mode);
    panel.snap.checked = s.snap;
    panel.theta.row.hidden = !(s.mode === "euler" || s.mode === "rotate");
    panel.theta.input.step = s.snap ? String(SNAP_ANGLE) : "1";
    // The slider runs over one turn; a θ of −90° is shown where 270° is, the same rotation.
    const onTurn = ((s.theta % 360) + 360) % 360;
    panel.theta.set(s.theta === 360 ? 360 : onTurn);
    panel.play.refresh();
    if (!this.dragging) this.refit();
    this.figure.draw(s, this.extent);

    const lines = readoutLines(s);
    panel.textReadout.replaceChildren(
      ...lines.map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.scheduleTex();
  }

  private scheduleTex(): void {
    this.liveTex?.update(this.dragging !== undefined || this.motion.playing);
  }

  protected describe(): string {
    return describeState(this.planeState);
  }

  protected override summary(): readonly string[] {
    return summarizeComplexPlane(this.planeState);
  }

  override keyHelp(): readonly KeyHelp[] {
    return complexPlaneKeys(this.mode, this.state.snap);
  }

  protected override announce(message: string): void {
    // A running animation would speak twice a second; its state is said when it stops.
    if (this.motion.playing) return;
    super.announce(message);
  }

  /* ------------------------------------------------------------ input */

  private toggleSnap(on: boolean): void {
    if (!on) {
      this.setValues({ snap: false });
      return;
    }
    const z = place(this.point("z"), true);
    const w = place(this.point("w"), true);
    this.setValues({
      snap: true,
      z: vec3(z.re, z.im, 0),
      w: vec3(w.re, w.im, 0),
      theta: Math.round(this.state.theta / SNAP_ANGLE) * SNAP_ANGLE,
    });
  }

  private movePoint(name: Handle, c: Complex): void {
    this.setValues({ [name]: vec3(c.re, c.im, 0) });
  }

  private onKey(name: Handle, e: KeyboardEvent): void {
    const next = keyStep(this.point(name), e.key, e.shiftKey, this.state.snap);
    if (!next) return;
    e.preventDefault();
    this.movePoint(name, next);
  }

  private viewPoint(e: PointerEvent): ViewPoint | undefined {
    const ctm = this.figure.svg.getScreenCTM();
    if (!ctm) return undefined;
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(ctm.inverse());
    return { x: p.x, y: p.y };
  }

  private onPointerDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    const p = this.viewPoint(e);
    if (!p) return;
    const s = this.planeState;
    const candidates: Handle[] = s.mode === "product" ? ["z", "w"] : s.mode === "scale" ? ["z"] : [];
    const name = pick(
      p,
      candidates.map((n) => ({ name: n, at: toView(this.point(n), this.extent) })),
    );
    if (!name) return;
    e.preventDefault();
    this.dragging = { handle: name, pointer: e.pointerId };
    try {
      this.figure.svg.setPointerCapture(e.pointerId);
    } catch {
      // A pointer that is already gone: the drag simply ends with it.
    }
    this.figure.handles.get(name)?.control.focus({ preventScroll: true });
    this.classList.add("is-dragging");
  }

  private onPointerMove(e: PointerEvent): void {
    if (this.dragging?.pointer !== e.pointerId) return;
    const p = this.viewPoint(e);
    if (!p) return;
    e.preventDefault();
    this.movePoint(this.dragging.handle, place(fromView(p, this.extent), this.state.snap));
  }

  private onPointerUp(e: PointerEvent): void {
    if (this.dragging?.pointer !== e.pointerId) return;
    this.dragging = undefined;
    this.classList.remove("is-dragging");
    this.refit();
    this.scheduleTex();
  }

  /* ------------------------------------------------------------ θ: steps and play */

  /** θ's steps are only shown, and taken, where θ is: in the euler and rotate modes. */
  private get stepsTheta(): boolean {
    return this.mode === "euler" || this.mode === "rotate";
  }

  override stepPosition(): StepPosition | undefined {
    return this.stepsTheta ? thetaStepPosition(this.state.theta) : undefined;
  }

  override step(direction: 1 | -1): boolean {
    if (!this.stepsTheta) return false;
    const next = stepTheta(this.state.theta, direction);
    if (next === undefined) return false;
    this.motion.pause();
    this.setValues({ theta: next });
    return true;
  }

  override reset(): void {
    this.motion.pause();
    super.reset();
  }

  override disconnectedCallback(): void {
    this.motion.pause();
    super.disconnectedCallback();
  }
}

defineWidget("complex-plane", ComplexPlane);

/**
 * <complex-plane z="1,2,0" w="3,-1,0" theta="30" snap mode="product">: the complex plane in
 * SVG. In "product" mode z and w are dragged (pointer, touch, arrow keys) and zw, z + w and
 * z* follow, with arcs showing the arguments adding up; "euler" runs e^{iθ} round the unit
 * circle; "rotate" and "scale" multiply a letter F by e^{iθ} or by z. The geometry and the
 * words are plane.ts; this file draws them and handles input.
 */
import "./complex-plane.css";
import type { Complex } from "../../math/complex";
import { complex } from "../../math/complex";
import { vec3 } from "../../math/vec3";
import { WidgetElement, defineWidget } from "../base";
import { LiveTex } from "../live-tex";
import type { AttrValue } from "../../core/schema";
import type { Arc, Mode, PlaneState, ViewPoint } from "./plane";
import {
  DEG,
  HIT_RADIUS,
  MODES,
  SHAPE,
  SNAP_ANGLE,
  THETA_STEP,
  VIEW,
  arcPath,
  argumentArcs,
  describeState,
  fitExtent,
  fromView,
  isMode,
  keyStep,
  pick,
  place,
  readoutLines,
  readoutTex,
  shapePath,
  showAngle,
  showCartesian,
  showModulus,
  stateOf,
  stepTheta,
  toView,
  transformShape,
} from "./plane";

const SVG = "http://www.w3.org/2000/svg";
/** How far (view units) a length label wants to be from the labels drawn before it: about a label's width. */
const CLEAR_LABEL = 28;
/** Below this length (as a part of the unit circle's radius) a cos θ or sin θ segment is too short to name. */
const SHORT_SEGMENT = 0.12;
/** While dragging, KaTeX typesets at most this often: each render is a few ms, a pointer move is 8. */
/** One turn of e^{iθ} takes this long when playing: slow enough to follow the projections. */
const TURN_MS = 8000;
/** With reduced motion, playing jumps by one 30° step this often instead of moving smoothly. */
const REDUCED_STEP_MS = 1200;
/** Arc radii in view units: z's and w's arcs share one circle (they continue each other), zw's lies outside. */
const ARC_RADIUS = 34;
const ARC_RADIUS_ZW = 50;

type Handle = "z" | "w";

function el<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Readonly<Record<string, string>> = {},
  cls = "",
): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (cls !== "") e.setAttribute("class", cls);
  return e;
}

function setLine(line: SVGLineElement, a: ViewPoint, b: ViewPoint): void {
  line.setAttribute("x1", a.x.toFixed(2));
  line.setAttribute("y1", a.y.toFixed(2));
  line.setAttribute("x2", b.x.toFixed(2));
  line.setAttribute("y2", b.y.toFixed(2));
}

function show(e: SVGElement, on: boolean): void {
  e.style.display = on ? "" : "none";
}

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

interface VectorParts {
  readonly group: SVGGElement;
  readonly line: SVGLineElement;
  readonly dot: SVGCircleElement;
  readonly label: SVGTextElement;
}

interface HandleParts extends VectorParts {
  readonly hit: SVGCircleElement;
}

class ComplexPlane extends WidgetElement<"complex-plane"> {
  private readonly svg = el("svg", { viewBox: `0 0 ${VIEW} ${VIEW}` }, "cp-svg");
  private readonly grid = el("g", { "aria-hidden": "true" }, "cp-grid");
  private readonly unitCircle = el("circle", {}, "cp-unit");
  private readonly figures = el("g", { "aria-hidden": "true" });
  private readonly vectors = new Map<string, VectorParts>();
  private readonly handles = new Map<Handle, HandleParts>();
  private readonly arcs = new Map<string, SVGPathElement>();
  private readonly moduli = new Map<string, SVGTextElement>();
  private readonly shape = el("path", {}, "cp-shape cp-shape-original");
  private readonly shapeMoved = el("path", {}, "cp-shape cp-shape-moved");
  private readonly cosLine = el("line", {}, "cp-projection");
  private readonly sinLine = el("line", {}, "cp-projection");
  private readonly cosLabel = el("text", {}, "cp-label cp-label-muted");
  private readonly sinLabel = el("text", {}, "cp-label cp-label-muted");
  private readonly thetaArc = el("path", {}, "cp-arc cp-arc-theta");
  private readonly thetaLabel = el("text", {}, "cp-label cp-label-accent");

  private readonly modeSelect = document.createElement("select");
  private readonly snapBox = document.createElement("input");
  private readonly thetaWrap = document.createElement("div");
  private readonly thetaInput = document.createElement("input");
  private readonly thetaOut = document.createElement("output");
  private readonly playButton = document.createElement("button");
  private readonly tex = document.createElement("div");
  private readonly textReadout = document.createElement("ul");

  private extent = 2;
  private dragging: { handle: Handle; pointer: number } | undefined;
  private liveTex: LiveTex | undefined;
  private playing = false;
  private frame: number | undefined;
  private stepTimer: ReturnType<typeof setInterval> | undefined;
  private lastFrame = 0;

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

  private vector(name: string, label: string, cls: string): VectorParts {
    const group = el("g", {}, `cp-vector ${cls}`);
    const line = el("line", {}, "cp-vector-line");
    const dot = el("circle", { r: "6" }, "cp-dot");
    const text = el("text", {}, "cp-label");
    // "e^iθ" and "z*" with a real superscript: the lesson's notation, not a programmer's.
    const sup = /^(\w+)\^(.+)$/u.exec(label) ?? /^(z)(\*)$/u.exec(label);
    if (sup) {
      const up = el("tspan", { dy: "-7" }, "cp-sup");
      up.textContent = sup[2] ?? "";
      text.append(sup[1] ?? "", up);
    } else {
      text.textContent = label;
    }
    group.append(line, dot, text);
    const parts = { group, line, dot, label: text };
    this.vectors.set(name, parts);
    return parts;
  }

  private handle(name: Handle, cls: string): SVGGElement {
    const v = this.vector(name, name, cls);
    this.vectors.delete(name);
    v.group.setAttribute("aria-hidden", "true");
    // The focusable part is its own group beside the drawing, so that aria-hidden on the
    // drawing does not hide the control.
    const control = el("g", { tabindex: "0", role: "slider" }, `cp-handle ${cls}`);
    control.setAttribute("aria-label", `${name}, a point you can move`);
    control.setAttribute("aria-valuemin", "0");
    control.setAttribute("aria-valuemax", "4");
    const ring = el("circle", { r: "14" }, "cp-focus-ring");
    const hit = el("circle", { r: String(HIT_RADIUS) }, "cp-hit");
    control.append(ring, hit);
    control.addEventListener("keydown", (e) => {
      this.onKey(name, e);
    });
    this.handles.set(name, { ...v, hit });
    this.figures.append(v.group);
    return control;
  }

  private arc(name: string, cls: string): SVGPathElement {
    const p = el("path", {}, `cp-arc ${cls}`);
    this.arcs.set(name, p);
    return p;
  }

  private modulusLabel(name: string, cls: string): SVGTextElement {
    const t = el("text", {}, `cp-label cp-modulus ${cls}`);
    this.moduli.set(name, t);
    return t;
  }

  protected setup(): void {
    this.liveTex = new LiveTex(this.tex, this, () => ({
      tex: readoutTex(this.planeState),
      text: readoutLines(this.planeState)
        .map((l) => l.text)
        .join("; "),
    }));
    const id = this.widgetId;

    const controls = document.createElement("div");
    controls.className = "cp-controls";
    const modeLabel = document.createElement("label");
    modeLabel.className = "cp-mode";
    modeLabel.append("Show ");
    for (const m of MODES) {
      const o = document.createElement("option");
      o.value = m.value;
      o.textContent = m.label;
      this.modeSelect.append(o);
    }
    this.modeSelect.addEventListener("change", () => {
      if (isMode(this.modeSelect.value)) {
        this.pause();
        this.setValues({ mode: this.modeSelect.value });
        this.refit();
      }
    });
    modeLabel.append(this.modeSelect);

    const snapLabel = document.createElement("label");
    snapLabel.className = "cp-check";
    this.snapBox.type = "checkbox";
    this.snapBox.addEventListener("change", () => {
      this.toggleSnap(this.snapBox.checked);
    });
    snapLabel.append(this.snapBox, " Snap to the unit circle and to 15°");

    this.thetaWrap.className = "cp-theta";
    const thetaLabel = document.createElement("label");
    thetaLabel.htmlFor = `${id}-theta`;
    thetaLabel.textContent = "θ";
    this.thetaInput.type = "range";
    this.thetaInput.id = `${id}-theta`;
    this.thetaInput.min = "0";
    this.thetaInput.max = "360";
    this.thetaInput.addEventListener("input", () => {
      this.pause();
      this.setValues({ theta: Number(this.thetaInput.value) });
    });
    this.thetaOut.htmlFor.add(this.thetaInput.id);
    this.thetaOut.className = "cp-theta-out";
    this.playButton.type = "button";
    this.playButton.className = "cp-play";
    this.playButton.addEventListener("click", () => {
      if (this.playing) this.pause();
      else this.play();
    });
    this.thetaWrap.append(thetaLabel, this.thetaInput, this.thetaOut, this.playButton);
    controls.append(modeLabel, snapLabel, this.thetaWrap);

    this.buildSvg();

    this.tex.className = "cp-tex";
    // The list below says the same in text; the typeset formula is for the eye.
    this.tex.setAttribute("aria-hidden", "true");
    this.textReadout.className = "cp-text visually-hidden";
    this.textReadout.setAttribute("aria-label", "Values");

    const layout = document.createElement("div");
    layout.className = "cp-layout";
    const figure = document.createElement("div");
    figure.className = "cp-figure";
    figure.append(this.svg);
    const readouts = document.createElement("div");
    readouts.className = "cp-readouts";
    readouts.append(this.tex, this.textReadout);
    layout.append(figure, readouts);
    this.body.append(controls, layout);

    this.keepsArrowKeys(
      this.svg as unknown as HTMLElement,
      "Arrow keys move the focused point by 0.1, Shift+arrows by 0.5; with snapping, ←/→ turn it by 15° and ↑/↓ change its length.",
    );
    this.refit();
  }

  private buildSvg(): void {
    this.svg.setAttribute("role", "group");
    // Chromium makes a clipping box without focusable content a tab stop, as in the euler and
    // rotate modes, which have no point: the points are the tab stops, never the plane itself.
    this.svg.setAttribute("tabindex", "-1");
    this.svg.setAttribute("aria-label", "The complex plane: real axis across, imaginary axis up");
    this.svg.addEventListener("pointerdown", (e) => {
      this.onPointerDown(e);
    });
    this.svg.addEventListener("pointermove", (e) => {
      this.onPointerMove(e);
    });
    const end = (e: PointerEvent): void => {
      this.onPointerUp(e);
    };
    this.svg.addEventListener("pointerup", end);
    this.svg.addEventListener("pointercancel", end);
    this.svg.addEventListener("lostpointercapture", end);
    // Chromium reads touch-action only on the root <svg>, not on a handle inside it, so the
    // page would scroll under a dragged point. A touch that starts a drag (pointerdown came
    // first and set `dragging`) or lands on a handle keeps the finger; any other swipe scrolls.
    const keepFinger = (e: TouchEvent): void => {
      const onHandle = e.target instanceof Element && e.target.closest(".cp-handle") !== null;
      if (this.dragging !== undefined || (e.type === "touchstart" && onHandle)) e.preventDefault();
    };
    this.svg.addEventListener("touchstart", keepFinger, { passive: false });
    this.svg.addEventListener("touchmove", keepFinger, { passive: false });

    const arcsGroup = el("g", {}, "cp-arcs");
    arcsGroup.append(
      this.arc("zw", "cp-arc-zw"),
      this.arc("z", "cp-arc-z"),
      this.arc("w", "cp-arc-w"),
      this.thetaArc,
    );
    const projections = el("g");
    projections.append(this.cosLine, this.sinLine, this.cosLabel, this.sinLabel);
    this.figures.append(
      this.shape,
      this.shapeMoved,
      arcsGroup,
      projections,
      this.vector("sum", "z + w", "cp-sum").group,
      this.vector("conjugate", "z*", "cp-conj").group,
      this.vector("zw", "zw", "cp-zw").group,
      this.vector("eitheta", "e^iθ", "cp-eitheta").group,
      this.modulusLabel("z", "cp-label-z"),
      this.modulusLabel("w", "cp-label-w"),
      this.modulusLabel("zw", "cp-label-zw"),
      this.thetaLabel,
    );
    const controlsGroup = el("g");
    controlsGroup.append(this.handle("z", "cp-z"), this.handle("w", "cp-w"));
    this.svg.append(this.grid, this.figures, controlsGroup);
  }

  private drawGrid(): void {
    const e = this.extent;
    const parts: SVGElement[] = [];
    const step = e <= 3 ? 0.5 : e <= 6 ? 1 : e <= 12 ? 2 : 4;
    const labelEvery = e <= 3 ? 1 : step;
    for (let v = -Math.floor(e / step) * step; v <= e + 1e-9; v += step) {
      if (Math.abs(v) < 1e-9) continue;
      const a = toView(complex(v, -e), e);
      const b = toView(complex(v, e), e);
      const c = toView(complex(-e, v), e);
      const d = toView(complex(e, v), e);
      const gx = el("line", {}, "cp-gridline");
      setLine(gx, a, b);
      const gy = el("line", {}, "cp-gridline");
      setLine(gy, c, d);
      parts.push(gx, gy);
      // The outermost line's number would be cut in half by the view's edge.
      const inside = Math.abs(v) < e * 0.95;
      if (inside && Math.abs(v / labelEvery - Math.round(v / labelEvery)) < 1e-9) {
        const n = showCartesian(complex(v, 0)).text;
        const tx = el("text", {}, "cp-tick");
        const at = toView(complex(v, 0), e);
        tx.setAttribute("x", at.x.toFixed(1));
        tx.setAttribute("y", (at.y + 18).toFixed(1));
        tx.textContent = n;
        const ty = el("text", {}, "cp-tick cp-tick-y");
        const up = toView(complex(0, v), e);
        ty.setAttribute("x", (up.x - 6).toFixed(1));
        ty.setAttribute("y", (up.y + 5).toFixed(1));
        ty.textContent = `${n}i`;
        parts.push(tx, ty);
      }
    }
    const re = el("line", {}, "cp-axis");
    setLine(re, toView(complex(-e, 0), e), toView(complex(e, 0), e));
    const im = el("line", {}, "cp-axis");
    setLine(im, toView(complex(0, -e), e), toView(complex(0, e), e));
    const reName = el("text", { x: String(VIEW - 8), y: String(VIEW / 2 - 8) }, "cp-tick cp-axis-name");
    reName.textContent = "Re";
    const imName = el("text", { x: String(VIEW / 2 + 8), y: "18" }, "cp-tick cp-axis-name cp-tick-start");
    imName.textContent = "Im";
    const o = toView(complex(0, 0), e);
    this.unitCircle.setAttribute("cx", String(o.x));
    this.unitCircle.setAttribute("cy", String(o.y));
    this.unitCircle.setAttribute("r", (VIEW / 2 / e).toFixed(2));
    this.grid.replaceChildren(...parts, re, im, reName, imName, this.unitCircle);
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
    if (next !== this.extent || this.grid.childNodes.length === 0) {
      this.extent = next;
      this.drawGrid();
      this.draw();
    }
  }

  /* ------------------------------------------------------------ drawing */

  /** Where the labels drawn so far in this frame sit (their middles), for the ones after to keep clear of. */
  private taken: ViewPoint[] = [];

  private placeVector(parts: VectorParts, c: Complex, on: boolean): void {
    show(parts.group, on);
    if (!on) return;
    const o = toView(complex(0, 0), this.extent);
    const p = toView(c, this.extent);
    setLine(parts.line, o, p);
    parts.dot.setAttribute("cx", p.x.toFixed(2));
    parts.dot.setAttribute("cy", p.y.toFixed(2));
    // The label sits beyond the tip, away from the origin, so it never covers its own line.
    const len = Math.hypot(p.x - o.x, p.y - o.y);
    const ux = len > 1 ? (p.x - o.x) / len : 1;
    const uy = len > 1 ? (p.y - o.y) / len : 0;
    let x = p.x + ux * 20;
    let anchor = ux > 0.3 ? "start" : ux < -0.3 ? "end" : "middle";
    // Near the view's edge the label goes inside, or it would be cut off.
    if (anchor === "start" && x > VIEW - 48) [x, anchor] = [p.x - 12, "end"];
    if (anchor === "end" && x < 48) [x, anchor] = [p.x + 12, "start"];
    // Along the real axis the label would sit on the axis and what is drawn there: above it.
    const flat = Math.abs(uy) < 0.3 && parts === this.vectors.get("eitheta");
    const y = Math.min(VIEW - 8, Math.max(18, p.y + uy * 20 + 6 - (flat ? 16 : 0)));
    this.taken.push({ x: anchor === "start" ? x + 12 : anchor === "end" ? x - 12 : x, y: y - 5 });
    parts.label.setAttribute("x", x.toFixed(2));
    parts.label.setAttribute("y", y.toFixed(2));
    parts.label.setAttribute("text-anchor", anchor);
  }

  private placeModulus(name: string, c: Complex, on: boolean): void {
    const t = this.moduli.get(name);
    if (!t) return;
    show(t, on);
    if (!on) return;
    const o = toView(complex(0, 0), this.extent);
    const p = toView(c, this.extent);
    const len = Math.hypot(p.x - o.x, p.y - o.y);
    // Beside the middle of the segment, on its clockwise side, unless a label drawn before
    // (a point's name, another length) is nearer there than on the other side.
    const nx = len > 1 ? (p.y - o.y) / len : 0;
    const ny = len > 1 ? -(p.x - o.x) / len : 1;
    const side = (k: number): ViewPoint => ({
      x: (o.x + p.x) / 2 - k * nx * 16,
      y: (o.y + p.y) / 2 - k * ny * 16,
    });
    const clearance = (q: ViewPoint): number =>
      Math.min(Infinity, ...this.taken.map((a) => Math.hypot(a.x - q.x, a.y - q.y)));
    const cw = side(1);
    const ccw = side(-1);
    const at = clearance(cw) >= Math.min(CLEAR_LABEL, clearance(ccw)) ? cw : ccw;
    this.taken.push(at);
    t.setAttribute("x", at.x.toFixed(2));
    t.setAttribute("y", (at.y + 5).toFixed(2));
    t.textContent = showModulus(c).text;
  }

  private placeArc(path: SVGPathElement, arc: Arc, radius: number, on: boolean): void {
    show(path, on);
    if (on) path.setAttribute("d", arcPath(arc, radius));
  }

  private draw(): void {
    const s = this.planeState;
    const e = this.extent;
    const { zw, sum, conjugate, eitheta } = stateOf(s);
    const product = s.mode === "product";
    const turning = s.mode === "euler" || s.mode === "rotate";
    this.taken = [];

    for (const name of ["z", "w"] as const) {
      const h = this.handles.get(name);
      if (!h) continue;
      const visible = product || (s.mode === "scale" && name === "z");
      this.placeVector(h, this.point(name), visible);
      const control = h.hit.parentElement as unknown as SVGGElement;
      show(control, visible);
      const at = toView(this.point(name), e);
      for (const c of control.querySelectorAll("circle")) {
        c.setAttribute("cx", at.x.toFixed(2));
        c.setAttribute("cy", at.y.toFixed(2));
      }
      const line = readoutLines({ ...s, mode: "product" }).find((l) => l.name === name);
      control.setAttribute("aria-valuenow", showModulus(this.point(name)).text);
      control.setAttribute("aria-valuetext", line?.text ?? name);
    }
    const vec = (name: string): VectorParts | undefined => this.vectors.get(name);
    const place = (name: string, c: Complex, on: boolean): void => {
      const v = vec(name);
      if (v) this.placeVector(v, c, on);
    };
    place("zw", zw, product);
    place("sum", sum, product);
    place("conjugate", conjugate, product);
    place("eitheta", eitheta, turning);
    this.placeModulus("z", s.z, product || s.mode === "scale");
    this.placeModulus("w", s.w, product);
    this.placeModulus("zw", zw, product);

    const arcs = argumentArcs(s.z, s.w);
    this.placeArc(this.arcs.get("z")!, arcs.z, ARC_RADIUS, product || s.mode === "scale");
    this.placeArc(this.arcs.get("w")!, arcs.w, ARC_RADIUS, product);
    this.placeArc(this.arcs.get("zw")!, arcs.zw, ARC_RADIUS_ZW, product);

    // θ in the view as in the math: the angle of e^{iθ}, from the real axis, as far as θ says.
    const th = s.theta * DEG;
    const thetaArc: Arc = { from: 0, sweep: th };
    this.placeArc(this.thetaArc, thetaArc, ARC_RADIUS_ZW * 0.6, turning);
    show(this.thetaLabel, turning);
    if (turning) {
      const mid = th / 2;
      const r = ARC_RADIUS_ZW * 0.6 + 14;
      this.thetaLabel.setAttribute("x", (VIEW / 2 + r * Math.cos(mid)).toFixed(2));
      // Never on the real axis (θ near 0), where cos θ and e^{iθ} are drawn.
      this.thetaLabel.setAttribute("y", Math.min(VIEW / 2 - r * Math.sin(mid) + 5, VIEW / 2 - 8).toFixed(2));
      this.thetaLabel.textContent = "θ";
    }
    const euler = s.mode === "euler";
    for (const x of [this.cosLine, this.sinLine, this.cosLabel, this.sinLabel]) show(x, euler);
    if (euler) {
      // A segment shorter than its name gets no name: it would sit on e^{iθ}'s dot and label.
      show(this.sinLabel, Math.abs(eitheta.im) > SHORT_SEGMENT);
      show(this.cosLabel, Math.abs(eitheta.re) > SHORT_SEGMENT * 2);
      const p = toView(eitheta, e);
      const foot = toView(complex(eitheta.re, 0), e);
      setLine(this.cosLine, toView(complex(0, 0), e), foot);
      setLine(this.sinLine, foot, p);
      this.cosLabel.setAttribute("x", ((VIEW / 2 + foot.x) / 2).toFixed(2));
      this.cosLabel.setAttribute("y", (foot.y + (eitheta.im >= 0 ? 20 : -10)).toFixed(2));
      this.cosLabel.textContent = "cos θ";
      this.sinLabel.setAttribute("x", (foot.x + (eitheta.re >= 0 ? 8 : -8)).toFixed(2));
      this.sinLabel.setAttribute("y", ((foot.y + p.y) / 2 + 5).toFixed(2));
      this.sinLabel.setAttribute("text-anchor", eitheta.re >= 0 ? "start" : "end");
      this.sinLabel.textContent = "sin θ";
    }

    const shaped = s.mode === "rotate" || s.mode === "scale";
    show(this.shape, shaped);
    show(this.shapeMoved, shaped);
    if (shaped) {
      const by = s.mode === "rotate" ? eitheta : s.z;
      this.shape.setAttribute("d", shapePath(SHAPE, e));
      this.shapeMoved.setAttribute("d", shapePath(transformShape(SHAPE, by), e));
    }
  }

  protected update(): void {
    const s = this.planeState;
    if (this.modeSelect.value !== s.mode) this.modeSelect.value = s.mode;
    this.snapBox.checked = s.snap;
    this.thetaWrap.hidden = !(s.mode === "euler" || s.mode === "rotate");
    this.thetaInput.step = s.snap ? String(SNAP_ANGLE) : "1";
    // The slider runs over one turn; a θ of −90° is shown where 270° is, the same rotation.
    const onTurn = ((s.theta % 360) + 360) % 360;
    const sliderValue = s.theta === 360 ? 360 : onTurn;
    if (Number(this.thetaInput.value) !== sliderValue) this.thetaInput.value = String(sliderValue);
    this.thetaInput.setAttribute("aria-valuetext", showAngle(s.theta).text);
    this.thetaOut.textContent = showAngle(s.theta).text;
    this.playButton.textContent = this.playing ? "Pause" : reducedMotion() ? "Play (in 30° steps)" : "Play";
    if (!this.dragging) this.refit();
    this.draw();

    const lines = readoutLines(s);
    this.textReadout.replaceChildren(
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
    this.liveTex?.update(this.dragging !== undefined || this.playing);
  }

  protected describe(): string {
    return describeState(this.planeState);
  }

  protected override announce(message: string): void {
    // A running animation would speak twice a second; its state is said when it stops.
    if (this.playing) return;
    super.announce(message);
  }

  /* ------------------------------------------------------------ input */

  private toggleSnap(on: boolean): void {
    const values: Record<string, AttrValue> = { snap: on };
    if (on) {
      for (const name of ["z", "w"] as const) {
        const c = place(this.point(name), true);
        values[name] = vec3(c.re, c.im, 0);
      }
      values.theta = Math.round(this.state.theta / SNAP_ANGLE) * SNAP_ANGLE;
    }
    this.setValues(values);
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
    const ctm = this.svg.getScreenCTM();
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
      this.svg.setPointerCapture(e.pointerId);
    } catch {
      // A pointer that is already gone: the drag simply ends with it.
    }
    (this.handles.get(name)?.hit.parentElement as unknown as SVGGElement | null)?.focus({
      preventScroll: true,
    });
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

  override step(direction: 1 | -1): boolean {
    const m = this.mode;
    if (m !== "euler" && m !== "rotate") return false;
    const next = stepTheta(this.state.theta, direction);
    if (next === undefined) return false;
    this.pause();
    this.setValues({ theta: next });
    return true;
  }

  private play(): void {
    if (this.playing) return;
    this.playing = true;
    if (this.state.theta >= 360) this.setValues({ theta: 0 });
    if (reducedMotion()) {
      // Jumps, not motion: the same stops as the clicker's.
      this.stepTimer = setInterval(() => {
        const next = stepTheta(this.state.theta, 1) ?? THETA_STEP;
        this.setValues({ theta: next >= 360 ? 0 : next });
      }, REDUCED_STEP_MS);
      this.update();
      return;
    }
    this.lastFrame = performance.now();
    const tick = (now: number): void => {
      if (!this.playing) return;
      const dt = Math.min(100, now - this.lastFrame);
      this.lastFrame = now;
      let theta = this.state.theta + (360 * dt) / TURN_MS;
      if (theta >= 360) theta -= 360;
      this.setValues({ theta: Math.round(theta * 10) / 10 });
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
    this.update();
  }

  private pause(): void {
    if (!this.playing) return;
    this.playing = false;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    if (this.stepTimer !== undefined) clearInterval(this.stepTimer);
    this.frame = undefined;
    this.stepTimer = undefined;
    // Whole degrees once it stops: a shared link should not say θ = 123.4.
    this.setValues({ theta: Math.round(this.state.theta) });
  }

  override reset(): void {
    this.pause();
    super.reset();
  }

  override disconnectedCallback(): void {
    this.pause();
    super.disconnectedCallback();
  }
}

defineWidget("complex-plane", ComplexPlane);

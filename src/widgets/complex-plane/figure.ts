/**
 * The SVG picture of <complex-plane>: the grid and the unit circle for an extent, and for
 * a state the vectors with their labels, the handles z and w, the arcs of the arguments,
 * e^{iθ} with its projections, and the letter F turned. Labels keep clear of each other
 * and of the view's edge. The element (index.ts) decides the extent and takes the input.
 */
import type { Complex } from "../../math/complex";
import { complex } from "../../math/complex";
import { setSvg, svg } from "../kit/dom";
import { RAD_PER_DEG } from "../kit/format";
import type { Arc, PlaneState, ViewPoint } from "./plane";
import {
  HIT_RADIUS,
  SHAPE,
  VIEW,
  arcPath,
  argumentArcs,
  shapePath,
  stateOf,
  toView,
  transformShape,
} from "./plane";
import { readoutLines, showCartesian, showModulus } from "./readout";

/** How far (view units) a length label wants to be from the labels drawn before it: about a label's width. */
const CLEAR_LABEL = 28;
/** Below this length (as a part of the unit circle's radius) a cos θ or sin θ segment is too short to name. */
const SHORT_SEGMENT = 0.12;
/** Arc radii in view units: z's and w's arcs share one circle (they continue each other), zw's lies outside. */
const ARC_RADIUS = 34;
const ARC_RADIUS_ZW = 50;

export type Handle = "z" | "w";

function setLine(line: SVGLineElement, a: ViewPoint, b: ViewPoint): void {
  setSvg(line, { x1: a.x.toFixed(2), y1: a.y.toFixed(2), x2: b.x.toFixed(2), y2: b.y.toFixed(2) });
}

function show(e: SVGElement, on: boolean): void {
  e.style.display = on ? "" : "none";
}

interface VectorParts {
  readonly group: SVGGElement;
  readonly line: SVGLineElement;
  readonly dot: SVGCircleElement;
  readonly label: SVGTextElement;
}

interface HandleParts extends VectorParts {
  /** The focusable slider the student moves the point with. */
  readonly control: SVGGElement;
}

/** A vector from the origin with its dot and its name; "e^iθ" and "z*" get a real superscript. */
function vector(name: string, className: string): VectorParts {
  const text = svg("text", { class: "cp-label" });
  // The lesson's notation, not a programmer's.
  const sup = /^(\w+)\^(.+)$/u.exec(name) ?? /^(z)(\*)$/u.exec(name);
  if (sup) text.append(sup[1] ?? "", svg("tspan", { dy: "-7", class: "cp-sup" }, sup[2] ?? ""));
  else text.textContent = name;
  const line = svg("line", { class: "cp-vector-line" });
  const dot = svg("circle", { r: "6", class: "cp-dot" });
  return { group: svg("g", { class: `cp-vector ${className}` }, line, dot, text), line, dot, label: text };
}

export class PlaneFigure {
  readonly svg = svg("svg", { viewBox: `0 0 ${VIEW} ${VIEW}`, class: "cp-svg" });
  private readonly grid = svg("g", { "aria-hidden": "true", class: "cp-grid" });
  private readonly unitCircle = svg("circle", { class: "cp-unit" });
  private readonly figures = svg("g", { "aria-hidden": "true" });
  readonly handles: ReadonlyMap<Handle, HandleParts>;
  private readonly vectors = {
    sum: vector("z + w", "cp-sum"),
    conjugate: vector("z*", "cp-conj"),
    zw: vector("zw", "cp-zw"),
    eitheta: vector("e^iθ", "cp-eitheta"),
  };
  private readonly arcs = {
    zw: svg("path", { class: "cp-arc cp-arc-zw" }),
    z: svg("path", { class: "cp-arc cp-arc-z" }),
    w: svg("path", { class: "cp-arc cp-arc-w" }),
  };
  private readonly moduli = {
    z: svg("text", { class: "cp-label cp-modulus cp-label-z" }),
    w: svg("text", { class: "cp-label cp-modulus cp-label-w" }),
    zw: svg("text", { class: "cp-label cp-modulus cp-label-zw" }),
  };
  private readonly shape = svg("path", { class: "cp-shape cp-shape-original" });
  private readonly shapeMoved = svg("path", { class: "cp-shape cp-shape-moved" });
  private readonly cosLine = svg("line", { class: "cp-projection" });
  private readonly sinLine = svg("line", { class: "cp-projection" });
  private readonly cosLabel = svg("text", { class: "cp-label cp-label-muted" });
  private readonly sinLabel = svg("text", { class: "cp-label cp-label-muted" });
  private readonly thetaArc = svg("path", { class: "cp-arc cp-arc-theta" });
  private readonly thetaLabel = svg("text", { class: "cp-label cp-label-accent" });
  /** Where the labels drawn so far in this frame sit (their middles), for the ones after to keep clear of. */
  private taken: ViewPoint[] = [];

  /** `onKey` gets the keys pressed on a handle. */
  constructor(onKey: (name: Handle, e: KeyboardEvent) => void) {
    const handles = new Map<Handle, HandleParts>();
    for (const [name, className] of [
      ["z", "cp-z"],
      ["w", "cp-w"],
    ] as const) {
      const v = vector(name, className);
      v.group.setAttribute("aria-hidden", "true");
      // The focusable part is its own group beside the drawing, so that aria-hidden on the
      // drawing does not hide the control.
      const control = svg(
        "g",
        {
          tabindex: "0",
          role: "slider",
          class: `cp-handle ${className}`,
          "aria-label": `${name}, a point you can move`,
          "aria-valuemin": "0",
          "aria-valuemax": "4",
        },
        svg("circle", { r: "14", class: "cp-focus-ring" }),
        svg("circle", { r: String(HIT_RADIUS), class: "cp-hit" }),
      );
      control.addEventListener("keydown", (e) => {
        onKey(name, e);
      });
      handles.set(name, { ...v, control });
    }
    this.handles = handles;
    const v = this.vectors;
    this.figures.append(
      this.shape,
      this.shapeMoved,
      svg("g", { class: "cp-arcs" }, this.arcs.zw, this.arcs.z, this.arcs.w, this.thetaArc),
      svg("g", {}, this.cosLine, this.sinLine, this.cosLabel, this.sinLabel),
      v.sum.group,
      v.conjugate.group,
      v.zw.group,
      v.eitheta.group,
      this.moduli.z,
      this.moduli.w,
      this.moduli.zw,
      this.thetaLabel,
      // z and w last: drawn over the rest.
      ...[...handles.values()].map((h) => h.group),
    );
    const controls = [...handles.values()].map((h) => h.control);
    this.svg.append(this.grid, this.figures, svg("g", {}, ...controls));
  }

  get hasGrid(): boolean {
    return this.grid.childNodes.length > 0;
  }

  drawGrid(e: number): void {
    const parts: SVGElement[] = [];
    const step = e <= 3 ? 0.5 : e <= 6 ? 1 : e <= 12 ? 2 : 4;
    const labelEvery = e <= 3 ? 1 : step;
    for (let v = -Math.floor(e / step) * step; v <= e + 1e-9; v += step) {
      if (Math.abs(v) < 1e-9) continue;
      const gx = svg("line", { class: "cp-gridline" });
      setLine(gx, toView(complex(v, -e), e), toView(complex(v, e), e));
      const gy = svg("line", { class: "cp-gridline" });
      setLine(gy, toView(complex(-e, v), e), toView(complex(e, v), e));
      parts.push(gx, gy);
      // The outermost line's number would be cut in half by the view's edge.
      const inside = Math.abs(v) < e * 0.95;
      if (inside && Math.abs(v / labelEvery - Math.round(v / labelEvery)) < 1e-9) {
        const n = showCartesian(complex(v, 0)).text;
        const at = toView(complex(v, 0), e);
        const up = toView(complex(0, v), e);
        parts.push(
          svg("text", { class: "cp-tick", x: at.x.toFixed(1), y: (at.y + 18).toFixed(1) }, n),
          svg(
            "text",
            { class: "cp-tick cp-tick-y", x: (up.x - 6).toFixed(1), y: (up.y + 5).toFixed(1) },
            `${n}i`,
          ),
        );
      }
    }
    const re = svg("line", { class: "cp-axis" });
    setLine(re, toView(complex(-e, 0), e), toView(complex(e, 0), e));
    const im = svg("line", { class: "cp-axis" });
    setLine(im, toView(complex(0, -e), e), toView(complex(0, e), e));
    const reName = svg("text", { x: VIEW - 8, y: VIEW / 2 - 8, class: "cp-tick cp-axis-name" }, "Re");
    const imName = svg("text", { x: VIEW / 2 + 8, y: 18, class: "cp-tick cp-axis-name cp-tick-start" }, "Im");
    const o = toView(complex(0, 0), e);
    setSvg(this.unitCircle, { cx: o.x, cy: o.y, r: (VIEW / 2 / e).toFixed(2) });
    this.grid.replaceChildren(...parts, re, im, reName, imName, this.unitCircle);
  }

  private placeVector(parts: VectorParts, c: Complex, on: boolean, extent: number): void {
    show(parts.group, on);
    if (!on) return;
    const o = toView(complex(0, 0), extent);
    const p = toView(c, extent);
    setLine(parts.line, o, p);
    setSvg(parts.dot, { cx: p.x.toFixed(2), cy: p.y.toFixed(2) });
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
    const flat = Math.abs(uy) < 0.3 && parts === this.vectors.eitheta;
    const y = Math.min(VIEW - 8, Math.max(18, p.y + uy * 20 + 6 - (flat ? 16 : 0)));
    this.taken.push({ x: anchor === "start" ? x + 12 : anchor === "end" ? x - 12 : x, y: y - 5 });
    setSvg(parts.label, { x: x.toFixed(2), y: y.toFixed(2), "text-anchor": anchor });
  }

  private placeModulus(t: SVGTextElement, c: Complex, on: boolean, extent: number): void {
    show(t, on);
    if (!on) return;
    const o = toView(complex(0, 0), extent);
    const p = toView(c, extent);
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
    setSvg(t, { x: at.x.toFixed(2), y: (at.y + 5).toFixed(2) });
    t.textContent = showModulus(c).text;
  }

  private placeArc(path: SVGPathElement, arc: Arc, radius: number, on: boolean): void {
    show(path, on);
    if (on) path.setAttribute("d", arcPath(arc, radius));
  }

  draw(s: PlaneState, e: number): void {
    const { zw, sum, conjugate, eitheta } = stateOf(s);
    const product = s.mode === "product";
    const turning = s.mode === "euler" || s.mode === "rotate";
    this.taken = [];

    for (const [name, h] of this.handles) {
      const point = s[name];
      const visible = product || (s.mode === "scale" && name === "z");
      this.placeVector(h, point, visible, e);
      show(h.control, visible);
      const at = toView(point, e);
      for (const c of h.control.querySelectorAll("circle"))
        setSvg(c, { cx: at.x.toFixed(2), cy: at.y.toFixed(2) });
      const line = readoutLines({ ...s, mode: "product" }).find((l) => l.name === name);
      setSvg(h.control, { "aria-valuenow": showModulus(point).text, "aria-valuetext": line?.text ?? name });
    }
    const v = this.vectors;
    this.placeVector(v.zw, zw, product, e);
    this.placeVector(v.sum, sum, product, e);
    this.placeVector(v.conjugate, conjugate, product, e);
    this.placeVector(v.eitheta, eitheta, turning, e);
    this.placeModulus(this.moduli.z, s.z, product || s.mode === "scale", e);
    this.placeModulus(this.moduli.w, s.w, product, e);
    this.placeModulus(this.moduli.zw, zw, product, e);

    const arcs = argumentArcs(s.z, s.w);
    this.placeArc(this.arcs.z, arcs.z, ARC_RADIUS, product || s.mode === "scale");
    this.placeArc(this.arcs.w, arcs.w, ARC_RADIUS, product);
    this.placeArc(this.arcs.zw, arcs.zw, ARC_RADIUS_ZW, product);

    // θ in the view as in the math: the angle of e^{iθ}, from the real axis, as far as θ says.
    const th = s.theta * RAD_PER_DEG;
    this.placeArc(this.thetaArc, { from: 0, sweep: th }, ARC_RADIUS_ZW * 0.6, turning);
    show(this.thetaLabel, turning);
    if (turning) {
      const mid = th / 2;
      const r = ARC_RADIUS_ZW * 0.6 + 14;
      setSvg(this.thetaLabel, {
        x: (VIEW / 2 + r * Math.cos(mid)).toFixed(2),
        // Never on the real axis (θ near 0), where cos θ and e^{iθ} are drawn.
        y: Math.min(VIEW / 2 - r * Math.sin(mid) + 5, VIEW / 2 - 8).toFixed(2),
      });
      this.thetaLabel.textContent = "θ";
    }
    const euler = s.mode === "euler";
    for (const x of [this.cosLine, this.sinLine, this.cosLabel, this.sinLabel]) show(x, euler);
    if (euler) this.drawProjections(eitheta, e);

    const shaped = s.mode === "rotate" || s.mode === "scale";
    show(this.shape, shaped);
    show(this.shapeMoved, shaped);
    if (shaped) {
      const by = s.mode === "rotate" ? eitheta : s.z;
      this.shape.setAttribute("d", shapePath(SHAPE, e));
      this.shapeMoved.setAttribute("d", shapePath(transformShape(SHAPE, by), e));
    }
  }

  /** cos θ along the real axis and sin θ up to e^{iθ}, each named when it is long enough. */
  private drawProjections(eitheta: Complex, e: number): void {
    // A segment shorter than its name gets no name: it would sit on e^{iθ}'s dot and label.
    show(this.sinLabel, Math.abs(eitheta.im) > SHORT_SEGMENT);
    show(this.cosLabel, Math.abs(eitheta.re) > SHORT_SEGMENT * 2);
    const p = toView(eitheta, e);
    const foot = toView(complex(eitheta.re, 0), e);
    setLine(this.cosLine, toView(complex(0, 0), e), foot);
    setLine(this.sinLine, foot, p);
    setSvg(this.cosLabel, {
      x: ((VIEW / 2 + foot.x) / 2).toFixed(2),
      y: (foot.y + (eitheta.im >= 0 ? 20 : -10)).toFixed(2),
    });
    this.cosLabel.textContent = "cos θ";
    setSvg(this.sinLabel, {
      x: (foot.x + (eitheta.re >= 0 ? 8 : -8)).toFixed(2),
      y: ((foot.y + p.y) / 2 + 5).toFixed(2),
      "text-anchor": eitheta.re >= 0 ? "start" : "end",
    });
    this.sinLabel.textContent = "sin θ";
  }
}

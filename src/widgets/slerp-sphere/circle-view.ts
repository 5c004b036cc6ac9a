/**
 * The quaternion circle as SVG: the great circle through p and q (see ./circle.ts), lerp's
 * chord with its points, nlerp's points where the rays from 0 through them meet the circle,
 * slerp's arc with its ticks outside it and fast slerp's inside, each method's marker at the
 * current t, −q on the other side, and the way not taken, faint. The nodes are made once
 * and moved on each update.
 */
import type { Method } from "../../math/interp-series";
import { METHODS } from "../../math/interp-series";
import type { CircleFigure, Point2 } from "./circle";
import type { MarkerShape } from "./palette";
import { METHOD_COLOURS, METHOD_DASH, METHOD_MARKERS } from "./palette";
import { setSvg, svg } from "../kit/dom";

/** The circle's radius in the figure's units (the viewBox is ±VIEW). */
const R = 100;
const VIEW = 150;
/** Radial lanes for the methods that share the circle: slerp's ticks outside, fast slerp's inside. */
const LANE: Readonly<Record<Method, number>> = { lerp: 1, nlerp: 1, slerp: 1.11, fast: 0.89 };
/** The nominal line width the lerp chord's dashes are scaled by (CSS sets the width, from the theme's --line). */
const LINE = 2.5;

/** SVG coordinates to two decimals: short markup, an ASCII minus (not a shown number's). */
const f = (n: number): string => n.toFixed(2);

/** Figure coordinates of a point of the plane (y up in the plane, down in SVG). */
function at(p: Point2, scale = 1): { x: number; y: number } {
  return { x: p.x * R * scale, y: -p.y * R * scale };
}

/** Radial scale that puts a point of the circle into a method's lane. */
function laneScale(m: Method, p: Point2): number {
  const r = Math.hypot(p.x, p.y);
  return r > 1e-9 ? LANE[m] / r : 1;
}

/** The path data of a marker shape of half-size s at (x, y). */
export function markerPath(shape: MarkerShape, x: number, y: number, s: number): string {
  switch (shape) {
    case "circle":
      return `M${f(x - s)},${f(y)}a${f(s)},${f(s)} 0 1,0 ${f(2 * s)},0a${f(s)},${f(s)} 0 1,0 ${f(-2 * s)},0Z`;
    case "square":
      return `M${f(x - s * 0.85)},${f(y - s * 0.85)}h${f(1.7 * s)}v${f(1.7 * s)}h${f(-1.7 * s)}Z`;
    case "triangle":
      return `M${f(x)},${f(y - s * 1.1)}L${f(x + s)},${f(y + s * 0.75)}L${f(x - s)},${f(y + s * 0.75)}Z`;
    case "diamond":
      return `M${f(x)},${f(y - s * 1.15)}L${f(x + s)},${f(y)}L${f(x)},${f(y + s * 1.15)}L${f(x - s)},${f(y)}Z`;
  }
}

function polyline(points: readonly Point2[]): string {
  return points.map((p, i) => `${i === 0 ? "M" : "L"}${f(p.x * R)},${f(-p.y * R)}`).join("");
}

interface WayNodes {
  readonly group: SVGGElement;
  readonly chord: SVGLineElement;
  readonly arc: SVGPathElement;
}

export class CircleView {
  readonly svg: SVGSVGElement;
  private readonly title: SVGTitleElement;
  private readonly other: WayNodes;
  private readonly taken: WayNodes;
  private readonly rays: SVGPathElement;
  private readonly ticks: Record<Method, SVGPathElement>;
  private readonly markers: Record<Method, SVGPathElement>;
  private readonly points: Record<"p" | "q" | "minusQ", { dot: SVGCircleElement; label: SVGTextElement }>;
  private readonly usedRing: SVGCircleElement;

  constructor() {
    this.svg = svg("svg", {
      viewBox: `${-VIEW} ${-VIEW} ${2 * VIEW} ${2 * VIEW}`,
      class: "ss-circle",
      role: "img",
    });
    this.title = svg("title");
    this.svg.append(this.title);
    this.svg.append(
      svg("line", { x1: f(-R * 1.25), y1: "0", x2: f(R * 1.25), y2: "0", class: "ss-c-axis" }),
      svg("line", { x1: "0", y1: f(-R * 1.25), x2: "0", y2: f(R * 1.25), class: "ss-c-axis" }),
      svg("circle", { cx: "0", cy: "0", r: f(R), class: "ss-c-circle" }),
      svg("circle", { cx: "0", cy: "0", r: "2.5", class: "ss-c-origin" }),
    );
    const way = (cls: string): WayNodes => {
      const group = svg("g", { class: cls });
      const chord = svg("line", {
        class: "ss-c-chord",
        stroke: METHOD_COLOURS.lerp,
        "stroke-dasharray": METHOD_DASH.lerp.map((d) => f(d * LINE)).join(" "),
      });
      const arc = svg("path", { class: "ss-c-arc", fill: "none", stroke: METHOD_COLOURS.slerp });
      group.append(arc, chord);
      this.svg.append(group);
      return { group, chord, arc };
    };
    this.other = way("ss-c-other");
    this.rays = svg("path", { class: "ss-c-rays", stroke: METHOD_COLOURS.nlerp, fill: "none" });
    this.svg.append(this.rays);
    this.taken = way("ss-c-taken");
    this.ticks = {} as Record<Method, SVGPathElement>;
    for (const m of METHODS) {
      // lerp's and nlerp's points are dots (drawn as zero-length round-capped strokes); slerp's and fast slerp's radial bars.
      const dots = m === "lerp" || m === "nlerp";
      this.ticks[m] = svg("path", {
        class: `ss-c-ticks ${dots ? "ss-c-dots" : "ss-c-bars"}`,
        stroke: METHOD_COLOURS[m],
        "stroke-linecap": dots ? "round" : "butt",
        fill: "none",
      });
      this.svg.append(this.ticks[m]);
    }
    const point = (cls: string): { dot: SVGCircleElement; label: SVGTextElement } => {
      const dot = svg("circle", { r: "4.5", class: `ss-c-point ${cls}` });
      const label = svg("text", {
        class: "ss-c-label",
        "text-anchor": "middle",
        "dominant-baseline": "central",
      });
      this.svg.append(dot, label);
      return { dot, label };
    };
    this.usedRing = svg("circle", { r: "9", class: "ss-c-used" });
    this.svg.append(this.usedRing);
    this.points = { p: point("ss-c-p"), q: point("ss-c-q"), minusQ: point("ss-c-mq") };
    this.points.p.label.textContent = "p";
    this.points.q.label.textContent = "q";
    this.points.minusQ.label.textContent = "\u2212q";
    this.markers = {} as Record<Method, SVGPathElement>;
    for (const m of METHODS) {
      this.markers[m] = svg("path", { fill: METHOD_COLOURS[m], class: "ss-c-marker" });
      this.svg.append(this.markers[m]);
    }
  }

  update(fig: CircleFigure, description: string): void {
    this.title.textContent = description;
    this.drawWay(this.other, fig.other, fig.p);
    this.drawWay(this.taken, fig.taken, fig.p);
    const w = fig.taken;
    this.rays.setAttribute(
      "d",
      w.ticks.nlerp
        .map((n, k) => {
          const l = w.ticks.lerp[k]!;
          // From the centre out through lerp's point to nlerp's: the normalization seen.
          return Math.hypot(l.x, l.y) > 1e-9 || Math.hypot(n.x, n.y) > 1e-9
            ? `M0,0L${f(n.x * R)},${f(-n.y * R)}`
            : "";
        })
        .join(""),
    );
    for (const m of METHODS) {
      const pts = w.ticks[m];
      let d = "";
      for (const p of pts) {
        if (m === "lerp" || m === "nlerp") {
          const a = at(p);
          d += `M${f(a.x)},${f(a.y)}h0.01`;
        } else {
          const r = Math.hypot(p.x, p.y);
          if (r < 1e-9) continue;
          const inner = m === "slerp" ? 1 : LANE.fast;
          const outer = m === "slerp" ? LANE.slerp : 1;
          d += `M${f((p.x / r) * inner * R)},${f((-p.y / r) * inner * R)}L${f((p.x / r) * outer * R)},${f((-p.y / r) * outer * R)}`;
        }
      }
      this.ticks[m].setAttribute("d", d);
      const here = w.at[m];
      const a = at(here, m === "lerp" ? 1 : laneScale(m, here));
      this.markers[m].setAttribute("d", markerPath(METHOD_MARKERS[m], a.x, a.y, 7));
    }
    const place = (key: "p" | "q" | "minusQ", p: Point2): void => {
      const a = at(p);
      const { dot, label } = this.points[key];
      setSvg(dot, { cx: f(a.x), cy: f(a.y) });
      const r = Math.hypot(a.x, a.y) || 1;
      // Labels outside the circle, beyond slerp's lane of ticks.
      setSvg(label, { x: f((a.x / r) * R * 1.27), y: f((a.y / r) * R * 1.27) });
    };
    place("p", fig.p);
    place("q", fig.q);
    place("minusQ", fig.minusQ);
    // q = ±p puts two points on one spot: one label says both.
    const same = (a: Point2, b: Point2): boolean => Math.hypot(a.x - b.x, a.y - b.y) < 0.12;
    const onP = same(fig.q, fig.p) ? "q" : same(fig.minusQ, fig.p) ? "minusQ" : undefined;
    this.points.p.label.textContent = onP === "q" ? "p = q" : onP === "minusQ" ? "p = \u2212q" : "p";
    this.points.q.label.style.display = onP === "q" ? "none" : "";
    this.points.minusQ.label.style.display = onP === "minusQ" ? "none" : "";
    if (onP !== undefined) {
      // The longer label goes above p, inside the figure's right edge.
      setSvg(this.points.p.label, { x: f(R * 1.02), y: f(-R * 0.2) });
    }
    const used = at(fig.negated ? fig.minusQ : fig.q);
    setSvg(this.usedRing, { cx: f(used.x), cy: f(used.y) });
  }

  private drawWay(nodes: WayNodes, way: CircleFigure["taken"], p: Point2): void {
    const a = at(p);
    const b = at(way.ticks.lerp[way.ticks.lerp.length - 1] ?? p);
    setSvg(nodes.chord, { x1: f(a.x), y1: f(a.y), x2: f(b.x), y2: f(b.y) });
    nodes.arc.setAttribute("d", polyline(way.arc));
  }
}

/** A legend swatch: the method's line, with its dash, and its marker. */
export function legendSwatch(m: Method): SVGSVGElement {
  const swatch = svg("svg", {
    viewBox: "0 0 36 14",
    width: "36",
    height: "14",
    "aria-hidden": "true",
    class: "ss-swatch",
  });
  const dash = METHOD_DASH[m].map((d) => f(d * 2)).join(" ");
  swatch.append(
    svg("line", {
      x1: "1",
      y1: "7",
      x2: "35",
      y2: "7",
      stroke: METHOD_COLOURS[m],
      "stroke-width": "3",
      ...(dash === "" ? {} : { "stroke-dasharray": dash }),
    }),
    svg("path", {
      d: markerPath(METHOD_MARKERS[m], 18, 7, 5),
      fill: METHOD_COLOURS[m],
      class: "ss-c-marker",
    }),
  );
  return swatch;
}

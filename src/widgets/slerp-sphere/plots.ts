/**
 * The three analysis plots of <slerp-sphere>, against t: (a) how fast each method turns,
 * (b) how far lerp's point falls inside the sphere, (c) how far nlerp and fast slerp stray
 * from slerp, with their maxima printed. A marker at the current t on each.
 *
 * Cost: `setPair` (p, q or the way changed) samples the series, ~1 ms, and redraws the paths;
 * `setT` only moves the markers, a few attribute writes. Usable alone:
 *
 *   const plots = new SeriesPlots();
 *   parent.append(plots.element);
 *   plots.setPair(p, q, true);
 *   plots.setT(0.25);
 */
import "./analysis.css";
import type { ApproxMethod, HemisphereMax, Series } from "../../math/interp-series";
import { maxErrorOverHemisphere, sampleSeries } from "../../math/interp-series";
import type { Quat } from "../../math/quat";
import type { Method } from "../../math/interp-series";
import { METHOD_COLOURS, METHOD_DASH, METHOD_LABELS, METHOD_MARKERS } from "./palette";
import type { Scale, Summaries } from "./plot-geometry";
import { el, setSvg, svg } from "../kit/dom";
import { showNumber } from "../kit/format";
import {
  BOX,
  PLOT_BOTTOM,
  PLOT_LEFT,
  PLOT_RIGHT,
  PLOT_TOP,
  SPEED_LABELS,
  T_TICKS,
  errorScale,
  markerPath,
  maxLabel,
  normScale,
  sampleAt,
  seriesPath,
  speedDeg,
  speedScale,
  summaries,
  tickLabel,
  xOfT,
  yOf,
} from "./plot-geometry";

/** The nominal line width the dash patterns are scaled by (CSS may thicken the line). */
const LINE = 2;
const MARK = 4.5;

type Attrs = Readonly<Record<string, string | number>>;

/**
 * A legend's sample of a curve in a 30 × 12 box: its line, painted and dashed by `line`, and
 * its marker (`marker` gives the path and its paint). The float32 panel's legend uses it too.
 */
export function curveSwatch(line: Attrs, marker: Attrs, box: Attrs = {}): SVGSVGElement {
  return svg(
    "svg",
    { viewBox: "0 0 30 12", class: "ssa-swatch", "aria-hidden": "true", ...box },
    svg("line", { class: "ssa-curve", x1: 1, x2: 29, y1: 6, y2: 6, ...line }),
    svg("path", { class: "ssa-marker", ...marker }),
  );
}

/**
 * A plot's two axes, as one path, with their titles: under the x axis, and up the y axis at
 * `yAt`. The float32 panel's plot has them too.
 */
export function axes(
  f: {
    readonly left: number;
    readonly right: number;
    readonly top: number;
    readonly bottom: number;
    readonly height: number;
  },
  titles: { readonly x: string; readonly y: string; readonly yAt: number },
): SVGElement[] {
  return [
    svg("path", { class: "ssa-axis", d: `M${f.left} ${f.top}V${f.bottom}H${f.right}`, fill: "none" }),
    svg(
      "text",
      { class: "ssa-axis-title", x: (f.left + f.right) / 2, y: f.height - 6, "text-anchor": "middle" },
      titles.x,
    ),
    svg(
      "text",
      {
        class: "ssa-axis-title",
        transform: `translate(${titles.yAt} ${(f.top + f.bottom) / 2}) rotate(-90)`,
        "text-anchor": "middle",
      },
      titles.y,
    ),
  ];
}

const dash = (m: Method): string => METHOD_DASH[m].map((d) => String(d * LINE)).join(" ");

interface Curve {
  readonly method: Method;
  readonly path: SVGPathElement;
  readonly marker: SVGPathElement;
  readonly values: (s: Series) => ArrayLike<number>;
}

/** One plot: axes and ticks redrawn per series, curves, a cursor and markers at t. */
class Plot {
  readonly figure: HTMLElement;
  readonly svg: SVGSVGElement;
  readonly summary: HTMLParagraphElement;
  private readonly axes: SVGGElement;
  private readonly curves: Curve[] = [];
  private readonly cursor: SVGLineElement;
  readonly extras: SVGGElement;
  scale: Scale = { lo: 0, hi: 1, ticks: [0, 1] };

  constructor(
    readonly name: string,
    title: string,
    private readonly yTitle: string,
    private readonly scaleOf: (s: Series) => Scale,
  ) {
    this.summary = el("p", { className: "ssa-plot-summary visually-hidden" });
    this.axes = svg("g", { class: "ssa-axes" });
    this.extras = svg("g");
    this.cursor = svg("line", { class: "ssa-cursor", y1: PLOT_TOP, y2: PLOT_BOTTOM });
    this.svg = svg(
      "svg",
      {
        viewBox: `0 0 ${BOX.width} ${BOX.height}`,
        class: "ssa-plot-svg",
        "aria-hidden": "true",
        focusable: "false",
      },
      this.axes,
      this.extras,
      this.cursor,
    );
    this.figure = el(
      "figure",
      { className: "ssa-plot", attrs: { "data-plot": name } },
      el(
        "figcaption",
        { className: "ssa-plot-caption" },
        el("span", { className: "ssa-plot-title", text: title }),
        this.summary,
      ),
      this.svg,
    );
  }

  addCurve(method: Method, values: (s: Series) => ArrayLike<number>): void {
    const path = svg("path", {
      class: "ssa-curve",
      stroke: METHOD_COLOURS[method],
      "stroke-dasharray": dash(method),
      fill: "none",
      "data-method": method,
    });
    this.svg.append(path);
    this.curves.push({ method, path, marker: svg("path"), values });
  }

  /** Markers go on top of every curve, so they are added once all curves are. */
  finishCurves(): void {
    for (const c of this.curves) {
      setSvg(c.marker, { class: "ssa-marker", fill: METHOD_COLOURS[c.method], "data-method": c.method });
      this.svg.append(c.marker);
    }
  }

  /** The legend, in HTML under the plot: it takes the page's type size and never hides a curve. */
  legend(entries: readonly { method: Method; label: string }[]): void {
    const swatch = (m: Method): SVGSVGElement =>
      curveSwatch(
        { stroke: METHOD_COLOURS[m], "stroke-dasharray": dash(m) },
        { d: markerPath(METHOD_MARKERS[m], 15, 6, 3.6), fill: METHOD_COLOURS[m] },
        { focusable: "false" },
      );
    this.svg.after(
      el("ul", { className: "ssa-legend" }, ...entries.map((e) => el("li", {}, swatch(e.method), e.label))),
    );
  }

  draw(series: Series): void {
    this.scale = this.scaleOf(series);
    this.axes.replaceChildren();
    const s = this.scale;
    const step = s.ticks.length > 1 ? s.ticks[1]! - s.ticks[0]! : 1;
    for (const v of s.ticks) {
      const y = yOf(v, s);
      this.axes.append(
        svg("line", { class: "ssa-grid", x1: PLOT_LEFT, x2: PLOT_RIGHT, y1: y, y2: y }),
        svg(
          "text",
          { class: "ssa-tick", x: PLOT_LEFT - 4, y: y + 3.5, "text-anchor": "end" },
          tickLabel(v, step),
        ),
      );
    }
    for (const t of T_TICKS) {
      const x = xOfT(t);
      this.axes.append(
        svg("line", { class: "ssa-tickmark", x1: x, x2: x, y1: PLOT_BOTTOM, y2: PLOT_BOTTOM + 4 }),
        svg("text", { class: "ssa-tick", x, y: PLOT_BOTTOM + 14, "text-anchor": "middle" }, showNumber(t, 2)),
      );
    }
    this.axes.append(
      ...axes(
        { left: PLOT_LEFT, right: PLOT_RIGHT, top: PLOT_TOP, bottom: PLOT_BOTTOM, height: BOX.height },
        { x: "t", y: this.yTitle, yAt: 11 },
      ),
    );
    for (const c of this.curves) c.path.setAttribute("d", seriesPath(series.t, c.values(series), s));
  }

  setT(series: Series, t: number): void {
    const x = xOfT(t);
    setSvg(this.cursor, { x1: x, x2: x });
    for (const c of this.curves) {
      const v = sampleAt(c.values(series), t);
      if (Number.isFinite(v))
        c.marker.setAttribute("d", markerPath(METHOD_MARKERS[c.method], x, yOf(v, this.scale), MARK));
      else c.marker.removeAttribute("d");
    }
  }
}

let worstKnown: Readonly<Record<ApproxMethod, HemisphereMax>> | null = null;
let worstPending: Promise<Readonly<Record<ApproxMethod, HemisphereMax>>> | null = null;

/**
 * The worst errors over the whole short hemisphere, for the error plot's sentence: ~30 ms of
 * scanning each, so each in a task of its own after the plots are drawn, once per page.
 */
function worstOverHemisphere(): Promise<Readonly<Record<ApproxMethod, HemisphereMax>>> {
  worstPending ??= new Promise((resolve) => {
    setTimeout(() => {
      const nlerp = maxErrorOverHemisphere("nlerp");
      setTimeout(() => {
        worstKnown = { nlerp, fast: maxErrorOverHemisphere("fast") };
        resolve(worstKnown);
      }, 0);
    }, 0);
  });
  return worstPending;
}

export interface SeriesPlotsOptions {
  /** Intervals in t for the series; default 64. */
  readonly n?: number;
  /** Also say the worst over all short-way pairs (8.15°, 1.06°) in the error plot's text. */
  readonly hemisphere?: boolean;
}

/** The three plots, side by side where there is room. */
export class SeriesPlots {
  readonly element: HTMLDivElement;
  private readonly speed: Plot;
  private readonly norm: Plot;
  private readonly error: Plot;
  private readonly maxTexts: Record<ApproxMethod, HTMLLIElement>;
  private readonly maxRings: Record<ApproxMethod, SVGPathElement>;
  private readonly normText: SVGTextElement;
  private readonly unitLine: SVGLineElement;
  private readonly n: number;
  private readonly hemisphere: boolean;
  private current: Series | null = null;
  private t = 0;
  private said: Summaries | null = null;

  constructor({ n = 64, hemisphere = true }: SeriesPlotsOptions = {}) {
    this.n = n;
    this.hemisphere = hemisphere;
    this.element = el("div", { className: "ssa-plots" });
    this.speed = new Plot("speed", "How fast each turns", "degrees per unit t", speedScale);
    this.speed.addCurve("nlerp", (s) => speedDeg(s, "nlerp"));
    this.speed.addCurve("fast", (s) => speedDeg(s, "fast"));
    this.speed.addCurve("slerp", (s) => speedDeg(s, "slerp"));
    this.speed.finishCurves();
    this.speed.legend([
      { method: "slerp", label: SPEED_LABELS.slerp },
      { method: "nlerp", label: SPEED_LABELS.nlerp },
      { method: "fast", label: SPEED_LABELS.fast },
    ]);

    this.norm = new Plot("norm", "Length of lerp's point", "|lerp(t)|", normScale);
    this.unitLine = svg("line", { class: "ssa-unit", x1: PLOT_LEFT, x2: PLOT_RIGHT });
    this.normText = svg("text", { class: "ssa-note", x: xOfT(0.5), "text-anchor": "middle" });
    this.norm.extras.append(this.unitLine, this.normText);
    this.norm.addCurve("lerp", (s) => s.norm);
    this.norm.finishCurves();
    this.norm.legend([{ method: "lerp", label: `${METHOD_LABELS.lerp}: √(1 − 2t(1 − t)(1 − cos α))` }]);

    this.error = new Plot("error", "Angle error against slerp", "degrees", errorScale);
    this.error.addCurve("nlerp", (s) => s.errorDeg.nlerp);
    this.error.addCurve("fast", (s) => s.errorDeg.fast);
    this.error.finishCurves();
    this.error.legend([
      { method: "nlerp", label: METHOD_LABELS.nlerp },
      { method: "fast", label: METHOD_LABELS.fast },
    ]);
    const maxList = el("ul", { className: "ssa-maxima" });
    this.error.figure.append(maxList);
    const mk = (m: ApproxMethod): [HTMLLIElement, SVGPathElement] => {
      const ring = svg("path", { class: "ssa-max-ring", stroke: METHOD_COLOURS[m], fill: "none" });
      const li = el("li", { attrs: { "data-max": m } });
      this.error.extras.append(ring);
      maxList.append(li);
      return [li, ring];
    };
    const [tn, rn] = mk("nlerp");
    const [tf, rf] = mk("fast");
    this.maxTexts = { nlerp: tn, fast: tf };
    this.maxRings = { nlerp: rn, fast: rf };

    this.element.append(this.speed.figure, this.norm.figure, this.error.figure);
  }

  /** The series on show, or null before the first setPair/update. */
  get series(): Series | null {
    return this.current;
  }

  /** What each plot says, for a screen reader (also in each figure's caption). */
  get summaries(): Summaries | null {
    return this.said;
  }

  /** p, q or the way changed: sample the series again and redraw everything. */
  setPair(p: Quat, q: Quat, shortest: boolean): Series {
    const series = sampleSeries(p, q, { shortest, n: this.n });
    this.update(series, this.t);
    return series;
  }

  /** Draw `series` (redrawn only when it is not the one on show) with the markers at t. */
  update(series: Series, t: number): void {
    if (series !== this.current) this.draw(series);
    this.setT(t);
  }

  /** Only the markers move. */
  setT(t: number): void {
    this.t = Math.min(1, Math.max(0, t));
    const s = this.current;
    if (!s) return;
    for (const plot of [this.speed, this.norm, this.error]) plot.setT(s, this.t);
  }

  private draw(series: Series): void {
    this.current = series;
    for (const plot of [this.speed, this.norm, this.error]) plot.draw(series);
    const ns = this.norm.scale;
    const y1 = yOf(1, ns);
    setSvg(this.unitLine, { y1, y2: y1 });
    // Inside the U, under the line of 1: the one place the curve never is.
    setSvg(this.normText, { y: y1 + 16 });
    this.normText.textContent = `min ${showNumber(series.normMin.value)} = cos(α/2)`;
    for (const m of ["nlerp", "fast"] as const) {
      const e = series.maxErrorDeg[m];
      const text = this.maxTexts[m];
      text.textContent = `${METHOD_LABELS[m]}: ${maxLabel(e)}`;
      text.dataset.value = String(e.value);
      text.dataset.t = String(e.t);
      this.maxRings[m].setAttribute("d", markerPath("circle", xOfT(e.t), yOf(e.value, this.error.scale), 6));
    }
    this.said = summaries(series, worstKnown ?? undefined);
    this.speed.summary.textContent = this.said.speed;
    this.norm.summary.textContent = this.said.norm;
    this.error.summary.textContent = this.said.error;
    if (this.hemisphere && worstKnown === null) {
      void worstOverHemisphere().then((worst) => {
        if (this.current !== series) return;
        this.said = summaries(series, worst);
        this.error.summary.textContent = this.said.error;
      });
    }
  }
}

/**
 * "The instability of the textbook formula": the slide's slerp formula in float32 as α → 0,
 * against the guarded version that falls back to nlerp (src/math/float32-slerp), as a log–log
 * plot and in words. The sweep (~150 ms of arithmetic) runs only once the panel comes near
 * the viewport, in slices of a few ms between which the page keeps responding.
 *
 *   const panel = new Float32Panel();
 *   parent.append(panel.element);
 *   await panel.ready; // the plot and the sentences are there
 */
import "./analysis.css";
import type { SweepFindings, SweepPoint } from "../../math/float32-slerp";
import {
  FLOAT32_GUARD_ALPHA,
  SWEEP_PAIRS,
  SWEEP_SEED,
  sweepAlphas,
  sweepFindings,
  sweepPoint,
} from "../../math/float32-slerp";
import { mulberry32 } from "../../math/random";
import type { F32Series } from "./float32-plot";
import {
  COS_ROUNDS_TO_ONE,
  F32_BOX,
  F32_PLOT_BOTTOM,
  F32_PLOT_LEFT,
  F32_PLOT_RIGHT,
  F32_PLOT_TOP,
  FAIL_BAND,
  X_MAX_EXP,
  X_MIN_EXP,
  Y_MAX_EXP,
  Y_MIN_EXP,
  decadeLabel,
  f32Path,
  f32Words,
  failBars,
  xOfAlpha,
  yOfError,
} from "./float32-plot";
import { METHOD_COLOURS } from "./palette";
import { markerPath } from "./plot-geometry";
import { axes, curveSwatch } from "./plots";
import { el, svg } from "../kit/dom";
/** A slice of the sweep gets this long before the page is given a turn: far under a 50 ms long task. */
const SLICE_MS = 8;

/**
 * The three series: the textbook formula in vermillion (lerp's colour, the warning one), the
 * guarded version in slerp's blue, the formula's own α in the muted text colour.
 */
const STYLE: Readonly<
  Record<
    F32Series,
    { colour: string; dash: string; marker: "circle" | "diamond" | "triangle"; label: string }
  >
> = {
  plainDeg: { colour: METHOD_COLOURS.lerp, dash: "", marker: "circle", label: "textbook formula" },
  guardedDeg: {
    colour: METHOD_COLOURS.slerp,
    dash: "7 3",
    marker: "diamond",
    label: "guarded (nlerp below the line)",
  },
  alphaErrorDeg: {
    colour: "var(--muted)",
    dash: "2 3",
    marker: "triangle",
    label: "its own angle 2·acos(p·q)",
  },
};

type Attrs = Readonly<Record<string, string | number>>;

function text(parent: Element, attrs: Attrs, words: string): void {
  parent.append(svg("text", attrs, words));
}

function line(parent: Element, attrs: Attrs): void {
  parent.append(svg("line", attrs));
}

let panels = 0;

export interface Float32PanelOptions {
  /** The heading's level inside the widget; default 3. */
  readonly headingLevel?: 2 | 3 | 4 | 5 | 6;
  /** Start at once rather than when the panel comes near the viewport (tests). */
  readonly eager?: boolean;
}

export class Float32Panel {
  readonly element: HTMLElement;
  /** Settles with what the sweep showed once the plot and words are drawn. */
  readonly ready: Promise<SweepFindings>;
  private readonly svg: SVGSVGElement;
  private readonly status: HTMLParagraphElement;
  private readonly plain: HTMLParagraphElement;
  private readonly guard: HTMLParagraphElement;
  private resolve!: (f: SweepFindings) => void;
  private started = false;

  constructor({ headingLevel = 3, eager = false }: Float32PanelOptions = {}) {
    const id = `ssa-f32-${++panels}`;
    const h = el(`h${headingLevel}`, { id: `${id}-h`, text: "The instability of the textbook formula" });
    const method = el("p");
    this.status = el("p", {
      className: "ssa-f32-status",
      attrs: { role: "status" },
      text: "The float32 measurement runs when this panel comes into view.",
    });
    this.svg = svg(
      "svg",
      {
        viewBox: `0 0 ${F32_BOX.width} ${F32_BOX.height}`,
        class: "ssa-f32-svg",
        role: "img",
        "aria-labelledby": `${id}-t`,
      },
      svg(
        "title",
        { id: `${id}-t` },
        "Log–log plot of the error of slerp in float32 against the angle α: the textbook formula and the guarded version; the sentences below say what it shows.",
      ),
    );
    this.plain = el("p", { className: "ssa-f32-plain" });
    this.guard = el("p", { className: "ssa-f32-guard" });
    const legend = el(
      "ul",
      { className: "ssa-legend" },
      ...(["plainDeg", "guardedDeg", "alphaErrorDeg"] as const).map((key) => {
        const st = STYLE[key];
        // Colours as style, not attributes: presentation attributes take no var().
        const sw = curveSwatch(
          { style: `stroke:${st.colour}`, "stroke-dasharray": st.dash },
          { d: markerPath(st.marker, 15, 6, 3.4), style: `fill:${st.colour}` },
        );
        return el("li", {}, sw, st.label);
      }),
    );
    const words = f32Words({
      plainWorstDeg: 0,
      firstFailureAlpha: 0,
      failureShareBelow: 0,
      alphaRelWorst: 0,
      alphaRelWorstAt: 0,
      guardedWorstDeg: 0,
      guardedFailures: 0,
    });
    method.textContent = words.method;
    this.element = el(
      "section",
      { className: "ssa-panel ssa-f32", attrs: { "aria-labelledby": `${id}-h`, "data-state": "waiting" } },
      h,
      method,
      this.status,
      this.svg,
      legend,
      this.plain,
      this.guard,
    );
    this.drawFrame();
    this.ready = new Promise((r) => {
      this.resolve = r;
    });
    if (eager || typeof IntersectionObserver !== "function") {
      queueMicrotask(() => {
        this.start();
      });
    } else {
      const io = new IntersectionObserver(
        (entries) => {
          if (entries.some((e) => e.isIntersecting)) {
            io.disconnect();
            this.start();
          }
        },
        { rootMargin: "50% 0px" },
      );
      io.observe(this.element);
    }
  }

  /** Run the sweep now (idempotent). */
  start(): void {
    if (this.started) return;
    this.started = true;
    this.element.dataset.state = "running";
    this.status.textContent = "Measuring float32 slerp…";
    const alphas = sweepAlphas();
    const rand = mulberry32(SWEEP_SEED);
    const points: SweepPoint[] = [];
    const slice = (): void => {
      const end = performance.now() + SLICE_MS;
      while (points.length < alphas.length && performance.now() < end) {
        points.push(sweepPoint(alphas[points.length]!, SWEEP_PAIRS, rand));
      }
      if (points.length < alphas.length) {
        setTimeout(slice, 0);
        return;
      }
      this.finish(points);
    };
    setTimeout(slice, 0);
  }

  private finish(points: readonly SweepPoint[]): void {
    const found = sweepFindings(points);
    const words = f32Words(found);
    this.plain.textContent = words.plain;
    this.guard.textContent = words.guard;
    this.drawData(points);
    this.status.textContent = "";
    this.element.dataset.state = "ready";
    this.element.dataset.firstFailure = String(found.firstFailureAlpha);
    this.element.dataset.failureShare = String(found.failureShareBelow);
    this.element.dataset.plainWorst = String(found.plainWorstDeg);
    this.element.dataset.guardedWorst = String(found.guardedWorstDeg);
    this.element.dataset.guardedFailures = String(found.guardedFailures);
    this.resolve(found);
  }

  private drawFrame(): void {
    const g = svg("g", { class: "ssa-axes" });
    this.svg.append(g);
    for (let e = Y_MIN_EXP; e <= Y_MAX_EXP; e++) {
      const y = yOfError(10 ** e);
      line(g, { class: "ssa-grid", x1: F32_PLOT_LEFT, x2: F32_PLOT_RIGHT, y1: y, y2: y });
      text(g, { class: "ssa-tick", x: F32_PLOT_LEFT - 4, y: y + 3.5, "text-anchor": "end" }, decadeLabel(e));
    }
    for (let e = X_MIN_EXP; e <= X_MAX_EXP; e++) {
      const x = xOfAlpha(10 ** e);
      line(g, { class: "ssa-tickmark", x1: x, x2: x, y1: F32_PLOT_BOTTOM, y2: F32_PLOT_BOTTOM + 4 });
      text(g, { class: "ssa-tick", x, y: F32_PLOT_BOTTOM + 15, "text-anchor": "middle" }, decadeLabel(e));
    }
    g.append(
      ...axes(
        {
          left: F32_PLOT_LEFT,
          right: F32_PLOT_RIGHT,
          top: F32_PLOT_TOP,
          bottom: F32_PLOT_BOTTOM,
          height: F32_BOX.height,
        },
        {
          x: "α between p and q on the sphere, radians (log scale)",
          y: "error, degrees of rotation",
          yAt: 12,
        },
      ),
    );
    // The band where failures are counted, and the two α that explain them.
    g.append(
      svg("rect", {
        class: "ssa-fail-band",
        x: F32_PLOT_LEFT,
        y: FAIL_BAND.top,
        width: F32_PLOT_RIGHT - F32_PLOT_LEFT,
        height: FAIL_BAND.bottom - FAIL_BAND.top,
      }),
    );
    text(
      g,
      { class: "ssa-fail-text", x: F32_PLOT_LEFT - 4, y: FAIL_BAND.bottom - 6, "text-anchor": "end" },
      "NaN",
    );
    for (const [alpha, words] of [
      [FLOAT32_GUARD_ALPHA, "guard"],
      [COS_ROUNDS_TO_ONE, "cos α ≈ 1"],
    ] as const) {
      const x = xOfAlpha(alpha);
      line(g, { class: "ssa-threshold", x1: x, x2: x, y1: FAIL_BAND.top, y2: F32_PLOT_BOTTOM });
      text(g, { class: "ssa-note", x: x - 4, y: F32_PLOT_TOP + 12, "text-anchor": "end" }, words);
    }
  }

  private drawData(points: readonly SweepPoint[]): void {
    const g = svg("g", { class: "ssa-f32-data" });
    this.svg.append(g);
    for (const b of failBars(points)) {
      g.append(svg("rect", { class: "ssa-fail-bar", x: b.x - 2.5, y: b.y, width: 5, height: b.height }));
    }
    for (const key of ["alphaErrorDeg", "guardedDeg", "plainDeg"] as const) {
      const st = STYLE[key];
      g.append(
        svg("path", {
          class: "ssa-curve",
          d: f32Path(points, key),
          style: `stroke:${st.colour}`,
          "stroke-dasharray": st.dash,
          "data-series": key,
        }),
      );
      let d = "";
      // A marker every other point: the line says where, the shape says which.
      points.forEach((p, i) => {
        const v = p[key];
        if (i % 2 === 0 && Number.isFinite(v)) d += markerPath(st.marker, xOfAlpha(p.alpha), yOfError(v), 3);
      });
      g.append(svg("path", { class: "ssa-marker", d, style: `fill:${st.colour}` }));
    }
  }
}

/** The panel alone, started when it comes near the viewport. */
export function float32Panel(options?: Float32PanelOptions): HTMLElement {
  return new Float32Panel(options).element;
}

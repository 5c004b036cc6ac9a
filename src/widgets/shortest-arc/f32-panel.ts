/**
 * The float32 panel of <shortest-arc>: the current pair's q in float32 both ways, the two
 * log–log plots of each method's error near parallel and near antiparallel (with the
 * current pair marked), their findings in words and the plotted values as a table. The
 * geometry and the words are plot.ts's; this file only builds and updates the markup.
 */
import { el, setSvg, svg } from "../kit/dom";
import { titledFold } from "../kit/fold";
import type { End, Method, SweepPoint } from "./float32";
import { sweep } from "./float32";
import {
  FAIL_Y,
  PANEL,
  findings,
  pairMark,
  seriesMarks,
  seriesPath,
  showDegShort,
  showError,
  summary,
  tableRows,
  xTicks,
  yTicks,
} from "./plot";
import type { ShortestArcState } from "./readout";
import { show32, showQuat32, showSci } from "./readout";

/** The plot's series are the same for every widget on the page: computed once, when first needed. */
let series: { parallel: SweepPoint[]; antiparallel: SweepPoint[] } | undefined;
function plotSeries(): { parallel: SweepPoint[]; antiparallel: SweepPoint[] } {
  if (!series) {
    const start = performance.now();
    series = { parallel: sweep("parallel"), antiparallel: sweep("antiparallel") };
    // Its cost is paid once per page, in the widget's setup: measured, so that it stays small.
    performance.measure("sweep:shortest-arc", { start, end: performance.now() });
  }
  return series;
}

interface PanelParts {
  readonly svg: SVGSVGElement;
  readonly line: SVGLineElement;
  readonly marks: Record<Method, SVGElement>;
}

const METHODS = [
  ["arccos", "The arccos way"],
  ["melax", "Melax's trick"],
] as const;

/** A list whose items each start with a swatch: `[class, text]` per item. */
export function legend(
  className: string,
  swatch: string,
  items: readonly (readonly [string, string])[],
): HTMLUListElement {
  return el(
    "ul",
    { className },
    ...items.map(([cls, text]) => el("li", { className: cls }, el("span", { className: swatch }), text)),
  );
}

export class Float32Panel {
  readonly section: HTMLDetailsElement;
  private readonly cells = new Map<string, HTMLTableCellElement>();
  private readonly panels = new Map<End, PanelParts>();
  private readonly pairNote = el("p", { className: "sa-pair-note" });

  constructor(private readonly widgetId: string) {
    // Methods across, quantities down: two columns of wrapped components fit a phone.
    const head = el(
      "thead",
      {},
      el(
        "tr",
        {},
        el("td"),
        ...METHODS.map(([method, name]) =>
          el("th", { className: `sa-col-${method}`, text: name, attrs: { scope: "col" } }),
        ),
      ),
    );
    const body = el("tbody");
    for (const [row, name] of [
      ["q", "q₃₂"],
      ["norm", "|q₃₂|"],
      ["error", "error"],
    ] as const) {
      const tr = el("tr", {}, el("th", { text: name, attrs: { scope: "row" } }));
      for (const [method] of METHODS) {
        const td = el("td");
        this.cells.set(`${method}.${row}`, td);
        tr.append(td);
      }
      body.append(tr);
    }
    const table = el(
      "table",
      { className: "sa-table32" },
      el("caption", { text: "This pair, in float32" }),
      head,
      body,
    );

    const { parallel, antiparallel } = plotSeries();
    const said = summary(findings(parallel, antiparallel));
    const panels = el(
      "div",
      { className: "sa-panels" },
      this.plotPanel("parallel", parallel, "Near parallel: θ → 0°", "θ, degrees (log scale)"),
      this.plotPanel(
        "antiparallel",
        antiparallel,
        "Near antiparallel: θ → 180°",
        "180° − θ, degrees (log scale)",
      ),
    );
    const plotLegend = legend("sa-plot-legend", "sa-leg-swatch", [
      ["sa-leg-arccos", "the arccos way (solid line, circles)"],
      ["sa-leg-melax", "Melax's trick (dashed line, squares)"],
      ["sa-leg-pair", "this pair (the open marks on the dotted line)"],
    ]);
    const caption = el(
      "figcaption",
      {},
      el("p", {
        className: "sa-plot-how",
        text: "Each point is the median error over 15 pairs in random directions at that angle; errors above the plot's top say the method gave no number at all (∞ or NaN).",
      }),
      el("p", { className: "sa-finding", text: said.parallel }),
      el("p", { className: "sa-finding", text: said.antiparallel }),
    );
    const figure = el(
      "figure",
      { className: "sa-plot" },
      panels,
      plotLegend,
      this.pairNote,
      caption,
      seriesTable(parallel, antiparallel),
    );
    // Its title is the summary of the disclosure a phone folds it into (kit/fold.ts): there
    // the study alone was 2,200 px, more than two screens.
    this.section = titledFold(
      "Float32: the arccos way against Melax's trick",
      "sa-f32",
      el("p", {
        className: "sa-f32-intro",
        text: "Both formulas as a float32 program runs them, rounded to float32 after every operation (Math.fround after each product, sum, quotient, square root, acos, sin and cos). The error is how far the practical formula q â q* then puts â from b̂, |q₃₂ â q₃₂* − b̂|, computed exactly: it counts a wrong direction (in radians) and a wrong length (a non-unit q stretches).",
      }),
      table,
      figure,
    );
  }

  private plotPanel(end: End, points: readonly SweepPoint[], title: string, xLabel: string): HTMLElement {
    const heading = el("p", { className: "sa-panel-title", id: `${this.widgetId}-plot-${end}`, text: title });
    const root = svg("svg", {
      viewBox: `0 0 ${PANEL.width} ${PANEL.height}`,
      role: "img",
      class: "sa-svg",
      "aria-label": `${title}. The error of each method against the angle, both on log scales; the summary and the table below give the values.`,
    });
    const right = PANEL.width - PANEL.right;
    const bottom = PANEL.height - PANEL.bottom;
    const tick = (x: number, y: number, anchor: string, text: string): SVGTextElement =>
      svg("text", { x, y, "text-anchor": anchor, class: "sa-tick" }, text);
    const grid = svg("g", { class: "sa-grid" });
    for (const t of xTicks()) {
      grid.append(svg("line", { x1: t.at, x2: t.at, y1: PANEL.top, y2: bottom }));
      if (t.label !== "") grid.append(tick(t.at, bottom + 14, "middle", t.label));
    }
    for (const t of yTicks()) {
      grid.append(svg("line", { x1: PANEL.left, x2: right, y1: t.at, y2: t.at }));
      if (t.label !== "") grid.append(tick(PANEL.left - 5, t.at + 4, "end", t.label));
    }
    const frame = svg("rect", {
      x: PANEL.left,
      y: PANEL.top,
      width: right - PANEL.left,
      height: bottom - PANEL.top,
      class: "sa-frame",
    });
    const failLabel = tick(PANEL.left - 5, FAIL_Y + 4, "end", "fails");
    const failLine = svg("line", {
      x1: PANEL.left,
      x2: right,
      y1: FAIL_Y,
      y2: FAIL_Y,
      class: "sa-fail-line",
    });
    const title2 = (x: number, y: number, text: string, transform?: string): SVGTextElement =>
      svg(
        "text",
        {
          x,
          y,
          "text-anchor": "middle",
          ...(transform === undefined ? {} : { transform }),
          class: "sa-axis-title",
        },
        text,
      );
    const xTitle = title2((PANEL.left + right) / 2, PANEL.height - 6, xLabel);
    const midY = (PANEL.top + bottom) / 2;
    const yTitle = title2(11, midY, "error", `rotate(-90 11 ${midY})`);

    const layers = svg("g");
    for (const [method] of METHODS) {
      const g = svg(
        "g",
        { class: `sa-series sa-series-${method}` },
        svg("path", { d: seriesPath(points, method) }),
      );
      for (const m of seriesMarks(points, method)) {
        g.append(
          m.fail
            ? svg("path", {
                d: `M${m.x - 3} ${m.y - 3}L${m.x + 3} ${m.y + 3}M${m.x - 3} ${m.y + 3}L${m.x + 3} ${m.y - 3}`,
                class: "sa-x",
              })
            : method === "arccos"
              ? svg("circle", { cx: m.x, cy: m.y, r: 2.2 })
              : svg("rect", { x: m.x - 2, y: m.y - 2, width: 4, height: 4 }),
        );
      }
      layers.append(g);
    }
    const line = svg("line", { y1: FAIL_Y - 8, y2: bottom, class: "sa-pair-line" });
    const marks: Record<Method, SVGElement> = {
      arccos: svg("circle", { r: 5.5, class: "sa-pair sa-pair-arccos" }),
      melax: svg("rect", { width: 10, height: 10, class: "sa-pair sa-pair-melax" }),
    };
    const pair = svg("g", { class: "sa-pair-group" }, line, marks.arccos, marks.melax);
    root.append(grid, frame, failLine, failLabel, xTitle, yTitle, layers, pair);
    this.panels.set(end, { svg: root, line, marks });
    return el("div", { className: "sa-panel" }, heading, root);
  }

  /** Shows the current pair: its float32 q both ways, and its marks on the plot it falls in. */
  update(s: ShortestArcState): void {
    for (const row of [s.arccos32, s.melax32]) {
      const set = (col: string, text: string): void => {
        const cell = this.cells.get(`${row.method}.${col}`);
        if (cell && cell.textContent !== text) cell.textContent = text;
      };
      const q = row.q;
      set("q", showQuat32(q));
      set("norm", show32(Math.hypot(q.w, q.x, q.y, q.z)));
      const failed = !Number.isFinite(row.error);
      set(
        "error",
        failed
          ? row.method === "melax" && row.s === 0
            ? "fails: s = 0, r/s = ∞"
            : "fails: not a number"
          : `${showSci(row.error)}${row.branch === "formula" ? "" : " (collinearity check)"}`,
      );
    }
    const mark = pairMark(s);
    for (const [end, parts] of this.panels) {
      const here = end === mark.end;
      parts.svg.classList.toggle("sa-has-pair", here);
      if (!here) continue;
      setSvg(parts.line, { x1: mark.x, x2: mark.x });
      setSvg(parts.marks.arccos, { cx: mark.x, cy: mark.arccos.y });
      setSvg(parts.marks.melax, { x: mark.x - 5, y: mark.melax.y - 5 });
    }
    const where =
      mark.end === "parallel"
        ? `θ = ${showDegShort(mark.fromEndDeg)}`
        : `180° − θ = ${showDegShort(mark.fromEndDeg)}`;
    const edge = mark.clampedX
      ? mark.fromEndDeg === 0
        ? mark.end === "parallel"
          ? " (exactly parallel: drawn at the left edge)"
          : " (exactly antiparallel: drawn at the left edge)"
        : " (beyond the plot's range: drawn at its edge)"
      : "";
    this.pairNote.textContent = `This pair is in the ${mark.end === "parallel" ? "near-parallel" : "near-antiparallel"} plot at ${where}${edge}: the arccos way ${showError(s.arccos32.error)}, Melax's trick ${showError(s.melax32.error)}.`;
  }
}

function seriesTable(
  parallel: readonly SweepPoint[],
  antiparallel: readonly SweepPoint[],
): HTMLDetailsElement {
  const details = el(
    "details",
    { className: "sa-series-table" },
    el("summary", { text: "The plotted errors as a table" }),
  );
  for (const [end, points, head] of [
    ["parallel", parallel, "θ"],
    ["antiparallel", antiparallel, "180° − θ"],
  ] as const) {
    const col = (text: string): HTMLTableCellElement => el("th", { text, attrs: { scope: "col" } });
    const rows = tableRows(points).map((p) =>
      el(
        "tr",
        {},
        el("th", { text: showDegShort(p.fromEndDeg), attrs: { scope: "row" } }),
        el("td", { text: showError(p.arccos) }),
        el("td", { text: showError(p.melax) }),
      ),
    );
    details.append(
      el(
        "table",
        {},
        el("caption", { text: end === "parallel" ? "Near parallel" : "Near antiparallel" }),
        el("thead", {}, el("tr", {}, col(head), col("the arccos way"), col("Melax's trick"))),
        el("tbody", {}, ...rows),
      ),
    );
  }
  return details;
}

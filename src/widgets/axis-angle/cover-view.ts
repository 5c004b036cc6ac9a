/**
 * The double-cover panel of <axis-angle sweep>: a Play button, the plot of w = cos θ/2 over
 * 0…720° with a marker at the current angle, and the sentence that says where θ is.
 */
import { el, setSvg, svg } from "../kit/dom";
import type { PlayButton } from "../kit/motion";
import { COVER_MAX, COVER_STEP, coverPlot, coverSentence } from "./cover";

const PLOT_LABEL =
  "Plot of w = cos θ/2 against θ from 0 to 720°: 1 at 0°, 0 at 180°, −1 at 360° where the plane is back at its start, 0 at 540°, 1 again at 720°.";

export interface CoverView {
  readonly box: HTMLDivElement;
  show(angle: number): void;
}

export function coverView(play: PlayButton): CoverView {
  const plot = coverPlot(0);
  const line = (x1: number, y1: number, x2: number, y2: number, cls: string): SVGLineElement =>
    svg("line", {
      x1: x1.toFixed(1),
      y1: y1.toFixed(1),
      x2: x2.toFixed(1),
      y2: y2.toFixed(1),
      class: cls,
    });
  const text = (x: number, y: number, t: string, anchor = "middle"): SVGTextElement =>
    svg("text", { x: x.toFixed(1), y: y.toFixed(1), "text-anchor": anchor }, t);
  const figure = svg("svg", {
    viewBox: `0 0 ${plot.width} ${plot.height}`,
    class: "aa-cover-plot",
    role: "img",
    "aria-label": PLOT_LABEL,
  });
  figure.append(line(plot.x(0), plot.y(0), plot.x(COVER_MAX), plot.y(0), "aa-cover-axis"));
  for (let deg = 0; deg <= COVER_MAX; deg += COVER_STEP * 2) {
    figure.append(
      line(plot.x(deg), plot.y(1), plot.x(deg), plot.y(-1), deg === 360 ? "aa-cover-turn" : "aa-cover-grid"),
      text(plot.x(deg), plot.height - 1, `${deg}°`),
    );
  }
  for (const w of [1, -1]) figure.append(text(plot.x(0) - 4, plot.y(w) + 4, w > 0 ? "1" : "\u22121", "end"));
  figure.append(text(plot.x(0) - 4, plot.y(0) + 4, "w", "end"));
  const marker = svg("circle", { r: "5", class: "aa-cover-marker" });
  figure.append(svg("path", { d: plot.curve, class: "aa-cover-curve" }), marker);
  const sentence = el("p", { className: "aa-cover-sentence" });
  return {
    box: el("div", { className: "aa-cover" }, play.button, figure, sentence),
    show(angle) {
      play.refresh();
      const m = coverPlot(angle).marker;
      marker.style.display = m ? "" : "none";
      if (m) setSvg(marker, { cx: m.x.toFixed(1), cy: m.y.toFixed(1) });
      sentence.textContent = coverSentence(angle);
    },
  };
}

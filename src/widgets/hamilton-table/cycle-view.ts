/**
 * The cycle diagram beside the table, drawn: i, j, k on a circle with the cycle's arrows,
 * the step the chosen product takes lit (with the cycle) or drawn inside the circle (against
 * it), and the result's sign in the middle. Its sentence below says the same in words.
 */
import { el, setSvg, svg } from "../kit/dom";
import { MINUS } from "../kit/format";
import type { CycleUnit, Direction } from "./cycle";
import { CYCLE, INNER_RADIUS, NODE_RADIUS, RADIUS, arc, cycleText, direction, nodeCenter } from "./cycle";

export interface CycleView {
  readonly figure: HTMLElement;
  /** Shows the product row × column; returns which way it goes around the cycle. */
  show(row: string, col: string): Direction["kind"];
}

/** What a unit's disc is in the product shown: its first factor, its second, or the result. */
function nodeRole(d: Direction, u: CycleUnit): string {
  if (d.kind === "with" || d.kind === "against") {
    return u === d.from ? "from" : u === d.to ? "to" : "third";
  }
  return d.kind === "square" && u === d.unit ? "from" : "";
}

/** The result in the middle of the circle: +k with the cycle, −k against it, −1 for a square. */
function signOf(d: Direction): string {
  switch (d.kind) {
    case "with":
      return `+${d.third}`;
    case "against":
      return `${MINUS}${d.third}`;
    case "square":
      return `${MINUS}1`;
    case "identity":
      return "";
  }
}

export function cycleView(): CycleView {
  const size = RADIUS + NODE_RADIUS + 8;
  const arrows = new Map<CycleUnit, SVGGElement>();
  CYCLE.forEach((u, n) => {
    const to = CYCLE[(n + 1) % 3] ?? "i";
    const { path, head } = arc(u, to, RADIUS, true);
    arrows.set(
      u,
      svg(
        "g",
        { class: "cycle-arrow", "data-from": u, "data-to": to },
        svg("path", { d: path }),
        svg("polygon", { points: head }),
      ),
    );
  });
  const againstPath = svg("path");
  const againstHead = svg("polygon");
  const against = svg("g", { class: "cycle-against" }, againstPath, againstHead);
  const nodes = new Map<CycleUnit, SVGGElement>();
  for (const u of CYCLE) {
    const c = nodeCenter(u);
    nodes.set(
      u,
      svg(
        "g",
        { class: "cycle-node", "data-unit": u, transform: `translate(${c.x.toFixed(2)} ${c.y.toFixed(2)})` },
        svg("circle", { r: NODE_RADIUS }),
        svg("text", { "text-anchor": "middle", "dominant-baseline": "central" }, u),
      ),
    );
  }
  const sign = svg("text", {
    class: "cycle-sign",
    "text-anchor": "middle",
    "dominant-baseline": "central",
    x: 0,
    y: 0,
  });
  const drawing = svg(
    "svg",
    {
      viewBox: `${-size} ${-size} ${2 * size} ${2 * size}`,
      class: "hamilton-cycle-svg",
      // The sentence below is the diagram's meaning; the drawing repeats it for the eye.
      "aria-hidden": "true",
      focusable: "false",
    },
    svg("circle", { class: "cycle-ring", r: RADIUS, cx: 0, cy: 0 }),
    ...arrows.values(),
    against,
    ...nodes.values(),
    sign,
  );
  const text = el("p", { className: "hamilton-cycle-text" });
  return {
    figure: el("figure", { className: "hamilton-cycle" }, drawing, text),
    show(row, col) {
      const d = direction(row, col);
      text.textContent = cycleText(row, col);
      for (const [from, g] of arrows) {
        g.classList.toggle("is-on", d.kind === "with" && d.from === from);
      }
      against.classList.toggle("is-on", d.kind === "against");
      if (d.kind === "against") {
        const { path, head } = arc(d.from, d.to, INNER_RADIUS, false);
        setSvg(againstPath, { d: path });
        setSvg(againstHead, { points: head });
      }
      for (const [u, g] of nodes) {
        const role = nodeRole(d, u);
        setSvg(g, { class: `cycle-node${role === "" ? "" : ` is-${role}`}` });
      }
      sign.textContent = signOf(d);
      setSvg(sign, { class: `cycle-sign${d.kind === "against" || d.kind === "square" ? " is-minus" : ""}` });
      return d.kind;
    },
  };
}

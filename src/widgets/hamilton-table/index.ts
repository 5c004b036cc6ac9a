/**
 * <hamilton-table row="i" col="j">: the products of 1, i, j, k, row times column, as a
 * grid the arrow keys walk through. The highlighted product and the rule it follows are
 * shown and announced, and the cyclic diagram i → j → k beside the grid shows whether the
 * chosen row × column goes with the cycle (+) or against it (−). Products come from
 * src/math/quat.ts, not from a table typed here.
 */
import "./hamilton-table.css";
import { mul, quat } from "../../math/quat";
import type { Quat } from "../../math/quat";
import { WidgetElement, defineWidget } from "../base";
import type { CycleUnit } from "./cycle";
import { CYCLE, INNER_RADIUS, NODE_RADIUS, RADIUS, arc, cycleText, direction, nodeCenter } from "./cycle";

const SVG = "http://www.w3.org/2000/svg";

function svg<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Readonly<Record<string, string>> = {},
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  return el;
}

/** The cycle diagram's parts that change with the selected cell. */
interface CycleView {
  readonly arrows: Map<CycleUnit, SVGGElement>;
  readonly against: SVGGElement;
  readonly againstPath: SVGPathElement;
  readonly againstHead: SVGPolygonElement;
  readonly nodes: Map<CycleUnit, SVGGElement>;
  readonly sign: SVGTextElement;
  readonly text: HTMLParagraphElement;
}

const UNITS = ["1", "i", "j", "k"] as const;
type Unit = (typeof UNITS)[number];

const AS_QUAT: Record<Unit, Quat> = {
  "1": quat(1, 0, 0, 0),
  i: quat(0, 1, 0, 0),
  j: quat(0, 0, 1, 0),
  k: quat(0, 0, 0, 1),
};

/** A product of two units is ± a unit; its name, e.g. "−k". */
export function unitName(q: Quat): string {
  const parts: [number, string][] = [
    [q.w, "1"],
    [q.x, "i"],
    [q.y, "j"],
    [q.z, "k"],
  ];
  const found = parts.find(([c]) => c !== 0);
  if (!found) return "0";
  const [c, name] = found;
  return c < 0 ? `−${name}` : name;
}

export function product(a: Unit, b: Unit): string {
  return unitName(mul(AS_QUAT[a], AS_QUAT[b]));
}

/** Why a × b is what it is, in the words of the slides. */
export function ruleFor(a: Unit, b: Unit): string {
  if (a === "1" || b === "1") return "1 is the identity: 1x = x1 = x.";
  if (a === b) return "i² = j² = k² = −1.";
  const cycle = "ijk";
  const forward = cycle[(cycle.indexOf(a) + 1) % 3] === b;
  return forward
    ? "Forward in the cycle i → j → k → i gives the third unit: ij = k, jk = i, ki = j."
    : "Backward in the cycle gives minus the third unit: ji = −k, kj = −i, ik = −j.";
}

function isUnit(v: string): v is Unit {
  return (UNITS as readonly string[]).includes(v);
}

/** How a product is spoken: "−k" as "minus k", so a screen reader does not drop the sign. */
function spoken(name: string): string {
  return name.startsWith("−") ? `minus ${name.slice(1)}` : name;
}

class HamiltonTable extends WidgetElement<"hamilton-table"> {
  private cells: HTMLTableCellElement[][] = [];
  private rowHeads: HTMLTableCellElement[] = [];
  private colHeads: HTMLTableCellElement[] = [];
  private readonly equation = document.createElement("p");
  private readonly rule = document.createElement("p");
  private cycle: CycleView | undefined;

  constructor() {
    super("hamilton-table");
  }

  private get row(): Unit {
    const r = this.state.row;
    return isUnit(r) ? r : "i";
  }

  private get col(): Unit {
    const c = this.state.col;
    return isUnit(c) ? c : "j";
  }

  protected setup(): void {
    const table = document.createElement("table");
    table.className = "hamilton-grid";
    table.setAttribute("role", "grid");
    table.setAttribute("aria-label", "Hamilton's table: row times column");
    const caption = document.createElement("caption");
    caption.textContent = "Row × column";
    const head = document.createElement("tr");
    const corner = document.createElement("th");
    corner.scope = "col";
    corner.textContent = "×";
    corner.className = "hamilton-corner";
    head.append(corner);
    for (const c of UNITS) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = c;
      this.colHeads.push(th);
      head.append(th);
    }
    const thead = document.createElement("thead");
    thead.append(head);
    const tbody = document.createElement("tbody");
    for (const r of UNITS) {
      const tr = document.createElement("tr");
      const th = document.createElement("th");
      th.scope = "row";
      th.textContent = r;
      this.rowHeads.push(th);
      tr.append(th);
      const rowCells: HTMLTableCellElement[] = [];
      for (const c of UNITS) {
        const td = document.createElement("td");
        td.setAttribute("role", "gridcell");
        td.textContent = product(r, c);
        td.tabIndex = -1;
        td.setAttribute("aria-label", `${r} times ${c} is ${spoken(product(r, c))}`);
        td.addEventListener("click", () => {
          this.select(r, c, true);
        });
        rowCells.push(td);
        tr.append(td);
      }
      this.cells.push(rowCells);
      tbody.append(tr);
    }
    table.append(caption, thead, tbody);
    table.addEventListener("keydown", (e) => {
      this.onKey(e);
    });

    const readout = document.createElement("div");
    readout.className = "hamilton-readout";
    this.equation.className = "hamilton-equation";
    this.rule.className = "hamilton-rule";
    readout.append(this.equation, this.rule);
    // The cells shrink to fit a phone (the CSS); this box scrolls if even that is not enough,
    // so that the table never widens the page.
    const scroller = document.createElement("div");
    scroller.className = "hamilton-scroll";
    scroller.append(table);
    const layout = document.createElement("div");
    layout.className = "hamilton-layout";
    layout.append(scroller, this.buildCycle());
    this.body.append(layout, readout);
    this.keepsArrowKeys(
      table,
      "Arrow keys move through the table; Home and End go to the row's ends, Ctrl+Home and Ctrl+End to the first and last cell; Tab leaves.",
    );
  }

  /** The diagram: i, j, k on a circle with the cycle's arrows; its sentence says the same in words. */
  private buildCycle(): HTMLElement {
    const figure = document.createElement("figure");
    figure.className = "hamilton-cycle";
    const size = RADIUS + NODE_RADIUS + 8;
    const drawing = svg("svg", {
      viewBox: `${-size} ${-size} ${2 * size} ${2 * size}`,
      class: "hamilton-cycle-svg",
      // The sentence below is the diagram's meaning; the drawing repeats it for the eye.
      "aria-hidden": "true",
      focusable: "false",
    });
    drawing.append(svg("circle", { class: "cycle-ring", r: String(RADIUS), cx: "0", cy: "0" }));
    const arrows = new Map<CycleUnit, SVGGElement>();
    CYCLE.forEach((u, n) => {
      const to = CYCLE[(n + 1) % 3] ?? "i";
      const { path, head } = arc(u, to, RADIUS, true);
      const g = svg("g", { class: "cycle-arrow", "data-from": u, "data-to": to });
      g.append(svg("path", { d: path }), svg("polygon", { points: head }));
      arrows.set(u, g);
      drawing.append(g);
    });
    const against = svg("g", { class: "cycle-against" });
    const againstPath = svg("path");
    const againstHead = svg("polygon");
    against.append(againstPath, againstHead);
    drawing.append(against);
    const nodes = new Map<CycleUnit, SVGGElement>();
    for (const u of CYCLE) {
      const c = nodeCenter(u);
      const g = svg("g", {
        class: "cycle-node",
        "data-unit": u,
        transform: `translate(${c.x.toFixed(2)} ${c.y.toFixed(2)})`,
      });
      const label = svg("text", { "text-anchor": "middle", "dominant-baseline": "central" });
      label.textContent = u;
      g.append(svg("circle", { r: String(NODE_RADIUS) }), label);
      nodes.set(u, g);
      drawing.append(g);
    }
    const sign = svg("text", {
      class: "cycle-sign",
      "text-anchor": "middle",
      "dominant-baseline": "central",
      x: "0",
      y: "0",
    });
    drawing.append(sign);
    const text = document.createElement("p");
    text.className = "hamilton-cycle-text";
    figure.append(drawing, text);
    this.cycle = { arrows, against, againstPath, againstHead, nodes, sign, text };
    return figure;
  }

  private updateCycle(): void {
    const view = this.cycle;
    if (!view) return;
    const d = direction(this.row, this.col);
    view.text.textContent = cycleText(this.row, this.col);
    for (const [from, g] of view.arrows) {
      g.classList.toggle("is-on", d.kind === "with" && d.from === from);
    }
    view.against.classList.toggle("is-on", d.kind === "against");
    if (d.kind === "against") {
      const { path, head } = arc(d.from, d.to, INNER_RADIUS, false);
      view.againstPath.setAttribute("d", path);
      view.againstHead.setAttribute("points", head);
    }
    for (const [u, g] of view.nodes) {
      const role =
        d.kind === "with" || d.kind === "against"
          ? u === d.from
            ? "from"
            : u === d.to
              ? "to"
              : "third"
          : d.kind === "square" && u === d.unit
            ? "from"
            : "";
      g.setAttribute("class", `cycle-node${role === "" ? "" : ` is-${role}`}`);
    }
    // The result sits in the middle of the circle: +k with the cycle, −k against it.
    view.sign.textContent =
      d.kind === "with"
        ? `+${d.third}`
        : d.kind === "against"
          ? `−${d.third}`
          : d.kind === "square"
            ? "−1"
            : "";
    view.sign.setAttribute(
      "class",
      `cycle-sign${d.kind === "against" || d.kind === "square" ? " is-minus" : ""}`,
    );
    this.dataset.cycle = d.kind;
  }

  private select(r: Unit, c: Unit, focus: boolean): void {
    if (r !== this.row || c !== this.col) this.setValues({ row: r, col: c });
    if (focus) this.cells[UNITS.indexOf(r)]?.[UNITS.indexOf(c)]?.focus();
  }

  private onKey(e: KeyboardEvent): void {
    if (e.altKey || e.metaKey) return;
    let r = UNITS.indexOf(this.row);
    let c = UNITS.indexOf(this.col);
    // As in an ARIA grid: Ctrl+Home is the first cell (1×1), Ctrl+End the last (k×k).
    if (e.ctrlKey) {
      if (e.key !== "Home" && e.key !== "End") return;
      r = c = e.key === "Home" ? 0 : 3;
      e.preventDefault();
      this.select(UNITS[r] ?? "1", UNITS[c] ?? "1", true);
      return;
    }
    switch (e.key) {
      case "ArrowUp":
        r = Math.max(0, r - 1);
        break;
      case "ArrowDown":
        r = Math.min(3, r + 1);
        break;
      case "ArrowLeft":
        c = Math.max(0, c - 1);
        break;
      case "ArrowRight":
        c = Math.min(3, c + 1);
        break;
      case "Home":
        c = 0;
        break;
      case "End":
        c = 3;
        break;
      default:
        return;
    }
    e.preventDefault();
    this.select(UNITS[r] ?? "1", UNITS[c] ?? "1", true);
  }

  protected update(): void {
    const r = UNITS.indexOf(this.row);
    const c = UNITS.indexOf(this.col);
    this.cells.forEach((rowCells, i) => {
      rowCells.forEach((td, j) => {
        const on = i === r && j === c;
        td.classList.toggle("is-selected", on);
        td.classList.toggle("in-line", !on && (i === r || j === c));
        td.setAttribute("aria-selected", String(on));
        // One tab stop for the whole grid, on the highlighted cell.
        td.tabIndex = on ? 0 : -1;
      });
    });
    this.rowHeads.forEach((th, i) => th.classList.toggle("is-selected", i === r));
    this.colHeads.forEach((th, j) => th.classList.toggle("is-selected", j === c));
    this.equation.textContent = `${this.row} × ${this.col} = ${product(this.row, this.col)}`;
    this.rule.textContent = ruleFor(this.row, this.col);
    this.updateCycle();
  }

  protected describe(): string {
    return `${this.row} times ${this.col} is ${spoken(product(this.row, this.col))}. ${ruleFor(this.row, this.col)} ${cycleText(this.row, this.col).replace(/−/gu, "minus ")}`;
  }
}

defineWidget("hamilton-table", HamiltonTable);

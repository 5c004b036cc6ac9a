/**
 * <hamilton-table row="i" col="j">: the products of 1, i, j, k, row times column, as a
 * grid the arrow keys walk through. The highlighted product and the rule it follows are
 * shown and announced. Products come from src/math/quat.ts, not from a table typed here.
 */
import "./hamilton-table.css";
import { mul, quat } from "../../math/quat";
import type { Quat } from "../../math/quat";
import { WidgetElement, defineWidget } from "../base";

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

class HamiltonTable extends WidgetElement {
  private cells: HTMLTableCellElement[][] = [];
  private rowHeads: HTMLTableCellElement[] = [];
  private colHeads: HTMLTableCellElement[] = [];
  private readonly equation = document.createElement("p");
  private readonly rule = document.createElement("p");

  constructor() {
    super("hamilton-table");
  }

  private get row(): Unit {
    const r = this.getString("row");
    return isUnit(r) ? r : "i";
  }

  private get col(): Unit {
    const c = this.getString("col");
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
    this.body.append(scroller, readout);
    this.keepsArrowKeys(
      table,
      "Arrow keys move through the table; Home and End go to the row's ends; Tab leaves.",
    );
  }

  private select(r: Unit, c: Unit, focus: boolean): void {
    if (r !== this.row || c !== this.col) this.setValues({ row: r, col: c });
    if (focus) this.cells[UNITS.indexOf(r)]?.[UNITS.indexOf(c)]?.focus();
  }

  private onKey(e: KeyboardEvent): void {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    let r = UNITS.indexOf(this.row);
    let c = UNITS.indexOf(this.col);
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
  }

  protected describe(): string {
    return `${this.row} times ${this.col} is ${spoken(product(this.row, this.col))}. ${ruleFor(this.row, this.col)}`;
  }
}

defineWidget("hamilton-table", HamiltonTable);

/**
 * Hamilton's table as an ARIA grid: a header row and column of the units, the sixteen
 * products as cells (one tab stop, on the highlighted cell), each named in words for a
 * screen reader; and how the highlighted row and column are shown.
 */
import { el } from "../kit/dom";
import { UNITS, product, spoken } from "./units";
import type { Cell, Unit } from "./units";

export interface Grid {
  readonly table: HTMLTableElement;
  /** Shows `at` highlighted, its row and column marked. */
  show(at: Cell): void;
  /** Moves the keyboard focus to the cell `at`. */
  focus(at: Cell): void;
}

/** The table; `onPick` hears a click on a cell. */
export function grid(onPick: (row: Unit, col: Unit) => void): Grid {
  const colHeads = UNITS.map((c) => el("th", { text: c, attrs: { scope: "col" } }));
  const corner = el("th", { className: "hamilton-corner", text: "×", attrs: { scope: "col" } });
  const rowHeads: HTMLTableCellElement[] = [];
  const cells: HTMLTableCellElement[][] = [];
  const rows = UNITS.map((r) => {
    const th = el("th", { text: r, attrs: { scope: "row" } });
    rowHeads.push(th);
    const rowCells = UNITS.map((c) => {
      const td = el("td", {
        text: product(r, c),
        attrs: { role: "gridcell", "aria-label": `${r} times ${c} is ${spoken(product(r, c))}` },
      });
      td.tabIndex = -1;
      td.addEventListener("click", () => {
        onPick(r, c);
      });
      return td;
    });
    cells.push(rowCells);
    return el("tr", {}, th, ...rowCells);
  });
  const table = el(
    "table",
    {
      className: "hamilton-grid",
      attrs: { role: "grid", "aria-label": "Hamilton's table: row times column" },
    },
    el("caption", { text: "Row × column" }),
    el("thead", {}, el("tr", {}, corner, ...colHeads)),
    el("tbody", {}, ...rows),
  );
  return {
    table,
    show({ r, c }) {
      cells.forEach((rowCells, i) => {
        rowCells.forEach((td, j) => {
          const on = i === r && j === c;
          td.classList.toggle("is-selected", on);
          td.classList.toggle("in-line", !on && (i === r || j === c));
          td.setAttribute("aria-selected", String(on));
          // One tab stop for the whole grid, on the highlighted cell.
          td.tabIndex = on ? 0 : -1;
        });
      });
      rowHeads.forEach((th, i) => th.classList.toggle("is-selected", i === r));
      colHeads.forEach((th, j) => th.classList.toggle("is-selected", j === c));
    },
    focus({ r, c }) {
      cells[r]?.[c]?.focus();
    },
  };
}

/**
 * <hamilton-table row="i" col="j">: the products of 1, i, j, k, row times column, as a
 * grid the arrow keys walk through (grid.ts). The highlighted product and the rule it
 * follows (units.ts) are shown and announced, and the cyclic diagram i → j → k beside the
 * grid (cycle-view.ts) shows whether the chosen row × column goes with the cycle (+) or
 * against it (−). Products come from src/math/quat.ts, not from a table typed here.
 */
import "./hamilton-table.css";
import type { KeyHelp } from "../base";
import { WidgetElement, defineWidget } from "../base";
import { el } from "../kit/dom";
import { HAMILTON_TABLE_KEYS, summarizeHamiltonTable } from "../kit/summaries/hamilton-table";
import { cycleText } from "./cycle";
import { cycleView } from "./cycle-view";
import type { CycleView } from "./cycle-view";
import { grid } from "./grid";
import type { Grid } from "./grid";
import { UNITS, asUnit, nextCell, product, ruleFor, spoken } from "./units";
import type { Cell, Unit } from "./units";

class HamiltonTable extends WidgetElement<"hamilton-table"> {
  private grid: Grid | undefined;
  private cycle: CycleView | undefined;
  private readonly equation = el("p", { className: "hamilton-equation" });
  private readonly rule = el("p", { className: "hamilton-rule" });

  constructor() {
    super("hamilton-table");
  }

  private get row(): Unit {
    return asUnit(this.state.row, "i");
  }

  private get col(): Unit {
    return asUnit(this.state.col, "j");
  }

  private get cell(): Cell {
    return { r: UNITS.indexOf(this.row), c: UNITS.indexOf(this.col) };
  }

  protected setup(): void {
    const g = grid((r, c) => {
      this.select({ r: UNITS.indexOf(r), c: UNITS.indexOf(c) });
    });
    this.grid = g;
    g.table.addEventListener("keydown", (e) => {
      const to = nextCell(e.key, { ctrl: e.ctrlKey, alt: e.altKey, meta: e.metaKey }, this.cell);
      if (!to) return;
      e.preventDefault();
      this.select(to);
    });
    this.cycle = cycleView();
    // The cells shrink to fit a phone (the CSS); this box scrolls if even that is not enough,
    // so that the table never widens the page.
    const scroller = el("div", { className: "hamilton-scroll" }, g.table);
    this.body.append(
      el("div", { className: "hamilton-layout" }, scroller, this.cycle.figure),
      el("div", { className: "hamilton-readout" }, this.equation, this.rule),
    );
    this.keepsArrowKeys(
      g.table,
      "Arrow keys move through the table; Home and End go to the row's ends, Ctrl+Home and Ctrl+End to the first and last cell; Tab leaves.",
    );
  }

  /** Highlights the cell `at` (a click or a key) and gives it the focus. */
  private select(at: Cell): void {
    const row = UNITS[at.r] ?? "1";
    const col = UNITS[at.c] ?? "1";
    if (row !== this.row || col !== this.col) this.setValues({ row, col });
    this.grid?.focus(at);
  }

  protected update(): void {
    this.grid?.show(this.cell);
    this.equation.textContent = `${this.row} × ${this.col} = ${product(this.row, this.col)}`;
    this.rule.textContent = ruleFor(this.row, this.col);
    if (this.cycle) this.dataset.cycle = this.cycle.show(this.row, this.col);
  }

  protected override summary(): readonly string[] {
    return summarizeHamiltonTable({ row: this.row, col: this.col, product: product(this.row, this.col) });
  }

  override keyHelp(): readonly KeyHelp[] {
    return HAMILTON_TABLE_KEYS;
  }

  protected describe(): string {
    return `${this.row} times ${this.col} is ${spoken(product(this.row, this.col))}. ${ruleFor(this.row, this.col)} ${cycleText(this.row, this.col).replace(/−/gu, "minus ")}`;
  }
}

defineWidget("hamilton-table", HamiltonTable);

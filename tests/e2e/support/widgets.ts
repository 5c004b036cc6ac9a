/**
 * How the tests read and drive the algebra widgets: through what a user sees (labelled
 * fields, cells), so that a test breaks when the interface does, not when the code moves.
 */
import type { Locator, Page } from "playwright-core";

export function calculatorField(page: Page, id: string, name: "p" | "q"): Locator {
  return page.locator(`[id="${id}"]`).getByRole("textbox", { name: new RegExp(`^${name}\\b`) });
}

export async function readCalculator(page: Page, id: string): Promise<{ p: string; q: string }> {
  return {
    p: await calculatorField(page, id, "p").inputValue(),
    q: await calculatorField(page, id, "q").inputValue(),
  };
}

/** The operation the calculator shows, as its select's value (add, mul, conj, norm, inverse). */
export function readCalculatorOp(page: Page, id: string): Promise<string> {
  return page.locator(`[id="${id}"] select`).first().inputValue();
}

/** The highlighted cell (aria-selected), as the units of its row header and column header. */
export async function readTable(page: Page, id: string): Promise<{ row: string; col: string }> {
  return page.locator(`[id="${id}"]`).evaluate((host) => {
    const selected = [...host.querySelectorAll('[role="gridcell"][aria-selected="true"]')];
    if (selected.length !== 1) return { row: `${selected.length} cells selected`, col: "" };
    const cell = selected[0] as HTMLTableCellElement;
    const tr = cell.parentElement as HTMLTableRowElement;
    const table = cell.closest("table")!;
    const row = tr.querySelector("th")?.textContent.trim() ?? "?";
    const col = table.tHead?.rows[0]?.cells[cell.cellIndex]?.textContent.trim() ?? "?";
    return { row, col };
  });
}

/** Clicks the cell for row × col, as a student does. */
export async function setTable(page: Page, id: string, row: string, col: string): Promise<void> {
  await page
    .locator(`[id="${id}"]`)
    .getByRole("gridcell", { name: new RegExp(`^${row} times ${col} is`) })
    .click();
}

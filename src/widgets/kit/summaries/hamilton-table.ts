/**
 * <hamilton-table>'s state in words: the cell chosen, its product said as a person reads it
 * ("j times i is minus k", never a dropped "−"), and why, by the cycle i, j, k. The arrows of
 * the drawn cycle are said as "in the order i, j, k": a screen reader reads "→" as a symbol.
 */
import type { KeyHelp } from "../../base";
import { MINUS } from "../format";
import { KEY_HELP } from "../strings";

export interface HamiltonTableFacts {
  readonly row: string;
  readonly col: string;
  /** The product as the table shows it: "k", "−k", "−1". */
  readonly product: string;
}

const CYCLE = ["i", "j", "k"];

/** "−k" as "minus k". */
function spoken(name: string): string {
  return name.startsWith(MINUS) || name.startsWith("-") ? `minus ${name.slice(1)}` : name;
}

export function summarizeHamiltonTable({ row, col, product }: HamiltonTableFacts): string[] {
  const said = [`Row ${row}, column ${col}: ${row} times ${col} is ${spoken(product)}.`];
  if (row === "1" || col === "1") {
    said.push("1 is the identity: it leaves the other factor as it is.");
  } else if (row === col) {
    said.push(`${row} times itself is minus 1, as is every one of i, j and k squared.`);
  } else {
    const forward = CYCLE[(CYCLE.indexOf(row) + 1) % 3] === col;
    const third = CYCLE.find((u) => u !== row && u !== col) ?? "k";
    said.push(
      forward
        ? `${row} then ${col} goes with the cycle i, j, k, so the sign is plus.`
        : `${row} then ${col} goes against the cycle i, j, k, so the sign is minus: the other order, ${col} times ${row}, is plus ${third}.`,
    );
  }
  return said;
}

export const HAMILTON_TABLE_KEYS: readonly KeyHelp[] = [
  { keys: "Arrow keys", does: "Move to the next cell of the table." },
  { keys: "Home, End", does: "Go to the first or last cell of the row." },
  { keys: "Ctrl+Home, Ctrl+End", does: "Go to the first cell (1 × 1) or the last (k × k)." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

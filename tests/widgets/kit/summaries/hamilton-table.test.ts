import { describe, expect, it } from "vitest";
import { summarizeHamiltonTable } from "../../../../src/widgets/kit/summaries/hamilton-table";
import { product } from "../../../../src/widgets/hamilton-table/units";
import type { Unit } from "../../../../src/widgets/hamilton-table/units";

const said = (row: Unit, col: Unit): string[] =>
  summarizeHamiltonTable({ row, col, product: product(row, col) });

describe("summarizeHamiltonTable", () => {
  it("says ij = k goes with the cycle", () => {
    expect(said("i", "j")).toEqual([
      "Row i, column j: i times j is k.",
      "i then j goes with the cycle i, j, k, so the sign is plus.",
    ]);
  });

  it("says ji = −k as minus k, against the cycle, and the other order", () => {
    expect(said("j", "i")).toEqual([
      "Row j, column i: j times i is minus k.",
      "j then i goes against the cycle i, j, k, so the sign is minus: the other order, i times j, is plus k.",
    ]);
  });

  it("says ki = j goes with the cycle round its end", () => {
    expect(said("k", "i")[1]).toBe("k then i goes with the cycle i, j, k, so the sign is plus.");
  });

  it("says a unit squared is minus 1", () => {
    expect(said("k", "k")).toEqual([
      "Row k, column k: k times k is minus 1.",
      "k times itself is minus 1, as is every one of i, j and k squared.",
    ]);
  });

  it("says 1 is the identity", () => {
    expect(said("1", "j")).toEqual([
      "Row 1, column j: 1 times j is j.",
      "1 is the identity: it leaves the other factor as it is.",
    ]);
    expect(said("1", "1")[0]).toBe("Row 1, column 1: 1 times 1 is 1.");
  });
});

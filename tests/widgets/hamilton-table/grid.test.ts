// @vitest-environment happy-dom
import { describe, expect, it, vi } from "vitest";
import { grid } from "../../../src/widgets/hamilton-table/grid";

describe("the table as an ARIA grid", () => {
  it("names each product in words, and a click hands over its row and column", () => {
    const onPick = vi.fn();
    const g = grid(onPick);
    expect(g.table.getAttribute("role")).toBe("grid");
    const cells = [...g.table.querySelectorAll("td")];
    expect(cells).toHaveLength(16);
    const ji = cells[2 * 4 + 1];
    expect(ji?.textContent).toBe("−k");
    expect(ji?.getAttribute("aria-label")).toBe("j times i is minus k");
    ji?.click();
    expect(onPick).toHaveBeenCalledWith("j", "i");
  });

  it("shows one cell highlighted, the one tab stop, its row and column marked", () => {
    const g = grid(() => {});
    g.show({ r: 2, c: 1 });
    const cells = [...g.table.querySelectorAll("td")];
    const selected = cells.filter((td) => td.getAttribute("aria-selected") === "true");
    expect(selected.map((td) => td.getAttribute("aria-label"))).toEqual(["j times i is minus k"]);
    expect(cells.filter((td) => td.tabIndex === 0)).toEqual(selected);
    expect(cells.filter((td) => td.classList.contains("in-line"))).toHaveLength(6);
    const heads = [...g.table.querySelectorAll("th.is-selected")].map((th) => th.textContent);
    expect(heads.sort()).toEqual(["i", "j"]);
  });
});

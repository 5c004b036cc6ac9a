/**
 * The table of <convention-table>: one row a convention (its name and axes), its quaternion in
 * its own order and axes, its Euler angles in its own order. A real <table> (caption, th scope), so
 * that a screen reader can read it cell by cell with each cell's row and column named. The
 * row of the convention in use is marked in words too (not by its colour alone).
 */
import { isExtrinsic } from "../../math/convention";
import { el } from "../kit/dom";
import { showNumber, showRounded } from "../kit/format";
import { CONVENTION } from "../kit/strings";
import { CONVENTION_TABLE } from "../kit/summaries/convention-table";
import type { ConventionRow } from "./facts";

export interface ConventionTable {
  readonly table: HTMLTableElement;
  show(caption: string, rows: readonly ConventionRow[]): void;
}

const deg = (d: number): string => `${showRounded(d, 1).text}°`;

function rowName(r: ConventionRow): string {
  return r.id === "custom" ? CONVENTION.custom : CONVENTION.presets[r.id];
}

function rowOf(r: ConventionRow): HTMLTableRowElement {
  const name = el("th", { attrs: { scope: "row" } }, rowName(r));
  if (r.active) name.append(" ", el("span", { className: "ct-badge", text: CONVENTION_TABLE.active }));
  name.append(" ", el("span", { className: "ct-axes", text: CONVENTION.axes[r.convention.axes] }));
  const quat = el(
    "td",
    { className: "ct-quat", attrs: { "data-value": "quaternion" } },
    el("span", { className: "ct-names", text: `(${r.names.join(", ")})` }),
    " ",
    el("span", { className: "ct-numbers", text: `(${r.components.map((n) => showNumber(n)).join(", ")})` }),
  );
  const euler = el(
    "td",
    { className: "ct-euler", attrs: { "data-value": "euler" } },
    el(
      "span",
      { className: "ct-angles" },
      // Each angle kept whole on a narrow screen: "X −30°", never "X" and "−30°" on two lines.
      ...r.euler.flatMap((t, k) => [
        ...(k > 0 ? [", "] : []),
        el("span", { className: "ct-angle", text: `${t.axis.toUpperCase()} ${deg(t.degrees)}` }),
      ]),
    ),
    " ",
    isExtrinsic(r.convention.euler)
      ? el("span", { className: "ct-order ct-order-extrinsic", text: CONVENTION_TABLE.extrinsic })
      : el("span", { className: "ct-order", text: CONVENTION_TABLE.intrinsic }),
  );
  if (r.locked) euler.append(" ", el("span", { className: "ct-lock", text: CONVENTION_TABLE.locked }));
  const tr = el("tr", { attrs: { "data-convention": r.id } }, name, quat, euler);
  if (r.active) {
    tr.classList.add("ct-active");
    tr.setAttribute("aria-current", "true");
  }
  return tr;
}

export function conventionTable(): ConventionTable {
  const caption = el("caption");
  const c = CONVENTION_TABLE.columns;
  const head = el(
    "thead",
    {},
    el(
      "tr",
      {},
      el(
        "th",
        { attrs: { scope: "col" } },
        c.convention,
        el("span", { className: "ct-axes-head", text: CONVENTION_TABLE.andAxes }),
      ),
      ...[c.quaternion, c.euler].map((text) => el("th", { text, attrs: { scope: "col" } })),
    ),
  );
  const body = el("tbody");
  const table = el("table", { className: "ct-table" }, caption, head, body);
  return {
    table,
    show(text, rows) {
      if (caption.textContent !== text) caption.textContent = text;
      body.replaceChildren(...rows.map(rowOf));
    },
  };
}

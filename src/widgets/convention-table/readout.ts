/**
 * The table of <convention-table> as TeX, for the build's fallback (src/widgets/prerender.ts):
 * a reader whose script has not run yet, or never runs, still sees the rotation in all five
 * conventions. Pure; the live widget replaces it with the real <table>.
 */
import { COURSE } from "../../math/convention";
import { showNumber, showRounded } from "../kit/format";
import { CONVENTION } from "../kit/strings";
import { CONVENTION_TABLE } from "../kit/summaries/convention-table";
import type { Angles } from "./facts";
import { conventionRows, meant } from "./facts";

const tex = (s: string): string => s.replace("\u2212", "-");
const text = (s: string): string => `\\text{${s}}`;

export function readoutTex(a: Angles): string {
  const c = CONVENTION_TABLE.columns;
  // At build time no convention is chosen yet: the course's row stands first, none highlighted.
  const rows = conventionRows(meant(a), COURSE).map((r) => {
    const name = r.id === "custom" ? CONVENTION.custom : CONVENTION.presets[r.id];
    const quat = `(${r.names.join(", ")}) = (${r.components.map((n) => tex(showNumber(n))).join(", ")})`;
    const euler = r.euler.map(
      (t) => `${t.axis.toUpperCase()}\\;${tex(showRounded(t.degrees, 1).text)}^\\circ`,
    );
    return `${text(name)} & ${quat} & ${euler.join(",\\ ")}`;
  });
  return `\\begin{array}{lll}${[c.convention, c.quaternion, c.euler].map(text).join(" & ")} \\\\ \\hline ${rows.join(" \\\\ ")}\\end{array}`;
}

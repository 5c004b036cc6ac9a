/**
 * Live readouts typeset at build time: for each widget with one, the TeX of its starting
 * state from its attributes. The build renders it into the page (`.widget-prerendered`,
 * with the TeX in data-tex); the widget adopts it when its state still matches, so KaTeX's
 * script loads only the first time a readout must change. Pure: the build runs it in Node.
 */
import { parseAttr, WIDGETS } from "./schema";
import type { WidgetName } from "./schema";
import type { Quat } from "../math/quat";
import { isOp, readout } from "./quat-calculator/readout";

type Attrs = ReadonlyMap<string, string>;

function attr(name: WidgetName, attrs: Attrs, key: string): unknown {
  const spec = (WIDGETS[name].attributes as Readonly<Record<string, Parameters<typeof parseAttr>[0]>>)[key];
  if (!spec) throw new Error(`${name} has no attribute ${key}`);
  return parseAttr(spec, attrs.get(key) ?? spec.default);
}

export const PRERENDER: Partial<Record<WidgetName, (attrs: Attrs) => string>> = {
  "quat-calculator": (attrs) => {
    const op = String(attr("quat-calculator", attrs, "op"));
    if (!isOp(op)) throw new Error(`unknown op ${op}`);
    return readout(
      attr("quat-calculator", attrs, "p") as Quat,
      attr("quat-calculator", attrs, "q") as Quat,
      op,
    ).tex;
  },
};

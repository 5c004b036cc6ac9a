/**
 * The controls of <shortest-arc>, built with the kit: the typed a and b, the choice of the
 * arrow the keys move, the aeroplane's checkbox, the presets for b and the key to the
 * picture's colours. No state here: index.ts wires these to the widget's state.
 */
import { parseVecIn } from "../kit/convention";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { fromAxisAngle, rotate } from "../../math/quat";
import { RAD_PER_DEG } from "../kit/format";
import type { Field } from "../kit/controls";
import { field } from "../kit/controls";
import { button, el } from "../kit/dom";
import { legend } from "./f32-panel";
import type { Which } from "./scene";

/** A typed direction: three numbers, not all zero. */
export function parseDirection(text: string): Vec3 {
  const v = parseVecIn(text);
  if (V.lengthSq(v) === 0) throw new RangeError("the zero vector has no direction: give a non-zero vector");
  return v;
}

/** The field of a or b: a text that is not a direction is refused, the previous one kept. */
export function directionField(
  widgetId: string,
  which: Which,
  current: () => string,
  commit: (v: Vec3, text: string) => void,
): Field {
  return field({
    id: `${widgetId}-${which}`,
    label: `${which} = x, y, z`,
    className: "sa-field",
    errorClass: "sa-error",
    parse: parseDirection,
    commit,
    refused: (reason) => `Not a direction: ${reason}. ${which} is still ${current()}.`,
    fallbackReason: "give three numbers x, y, z",
  });
}

/**
 * Which arrow the keys move. Each radio sits inside its label (" a", " b"), as the lessons'
 * CSS and the browser tests know it: not the kit's radio group, whose labels stand beside.
 */
export function pickGroup(
  widgetId: string,
  selected: Which,
  onPick: (which: Which) => void,
): { readonly fieldset: HTMLFieldSetElement; readonly radios: ReadonlyMap<Which, HTMLInputElement> } {
  const fieldset = el("fieldset", { className: "sa-pick" }, el("legend", { text: "Arrow keys move" }));
  const radios = new Map<Which, HTMLInputElement>();
  for (const which of ["a", "b"] as const) {
    const radio = el("input", { attrs: { type: "radio", name: `${widgetId}-pick`, value: which } });
    radio.checked = which === selected;
    radio.addEventListener("change", () => {
      if (radio.checked) onPick(which);
    });
    fieldset.append(el("label", {}, radio, ` ${which}`));
    radios.set(which, radio);
  }
  return { fieldset, radios };
}

/** The checkbox that shows the aeroplane turned by q. */
export function planeToggle(onChange: (checked: boolean) => void): {
  readonly label: HTMLLabelElement;
  readonly box: HTMLInputElement;
} {
  const box = el("input", { attrs: { type: "checkbox" } });
  box.addEventListener("change", () => {
    onChange(box.checked);
  });
  return { label: el("label", { className: "sa-check" }, box, " Aeroplane turned by q"), box };
}

/** The presets' small angles: 0.005° ≈ 8.7 × 10⁻⁵ rad, where float32 rounds â·b̂ to exactly ±1. */
export const NEAR_DEG = 0.005;

/** â turned by `deg` towards perpendicular(â): the presets' near-parallel and near-antiparallel b. */
export function turnedFrom(a: Vec3, deg: number): Vec3 {
  const ah = V.normalize(a);
  const axis = V.normalize(V.cross(ah, V.perpendicular(ah)));
  return rotate(fromAxisAngle(axis, deg * RAD_PER_DEG), ah);
}

/** The presets for b, each a function of the current a; `go` sets b to the one pressed. */
export function presets(go: (target: (a: Vec3) => Vec3) => void): HTMLDivElement {
  const preset = (text: string, title: string, target: (a: Vec3) => Vec3): HTMLButtonElement => {
    const b = button(text, "sa-preset", () => {
      go(target);
    });
    b.setAttribute("aria-label", `${text}: ${title}`);
    return b;
  };
  return el(
    "div",
    { className: "sa-presets", attrs: { role: "group", "aria-label": "Presets for b, from the current a" } },
    preset("Perpendicular", "b at 90° from a", V.perpendicular),
    preset(`Near parallel (${NEAR_DEG}°)`, `b at ${NEAR_DEG}° from a`, (a) => turnedFrom(a, NEAR_DEG)),
    preset("Antiparallel (180°)", "b exactly opposite a", V.neg),
    preset(
      `Near antiparallel (180° \u2212 ${NEAR_DEG}°)`,
      `b at ${NEAR_DEG}° from the direction opposite a`,
      (a) => turnedFrom(a, 180 - NEAR_DEG),
    ),
  );
}

/** The key to the picture's colours and shapes. */
export function viewLegend(): HTMLUListElement {
  const list = legend("sa-legend", "sa-swatch", [
    ["sa-key-a", "a: blue arrow"],
    ["sa-key-b", "b: orange arrow with a collar"],
    ["sa-key-arc", "the arc from â to b̂: green"],
    ["sa-key-axis", "the axis r̂: purple rod"],
  ]);
  list.setAttribute("aria-label", "What the 3D view shows");
  return list;
}

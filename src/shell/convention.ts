/**
 * The convention switch in the toolbar: the course's own convention, a tool's (three.js,
 * Unity, Blender, ROS), or three choices of one's own. `?convention=` wins for this visit (a
 * shared link says what its numbers are in), then the choice kept in the progress store.
 * Choosing one stores it, makes it the active convention of every widget (they rewrite their
 * readouts, fields and URL values), and keeps `?convention=` in the address in step: the
 * address names the convention whenever it is not the course's, so a link always reads back
 * into the numbers it was copied with.
 */
import type { Convention } from "../math/convention";
import {
  AXES,
  COMPONENT_ORDERS,
  COURSE,
  EULER_ORDERS,
  formatConvention,
  parseConvention,
  presetOf,
  PRESET_IDS,
  PRESETS,
  sameConvention,
} from "../math/convention";
import { notify } from "../core/notice";
import { read, setConvention, subscribe } from "../core/progress";
import { quoteForNotice, replaceSearch, withShellParam } from "../core/url-state";
import {
  activeConvention,
  conventionName,
  onConventionChange,
  setActiveConvention,
  setUrlConvention,
} from "../widgets/kit/convention";
import { CONVENTION } from "../widgets/kit/strings";

export const CONVENTION_KEY = "convention";

export interface ResolvedConvention {
  readonly convention: Convention;
  /** What the URL's values are written in: its ?convention=, or the course's without one. */
  readonly inUrl: Convention;
  readonly problem?: string;
}

/** The convention to show and the one the URL's values are in. Invalid values count as absent. */
export function resolveConvention(
  fromUrl: string | undefined,
  stored: string | undefined,
): ResolvedConvention {
  const url = fromUrl === undefined ? undefined : parseConvention(fromUrl);
  const problem =
    fromUrl !== undefined && url === undefined
      ? CONVENTION.problem(quoteForNotice(fromUrl), PRESET_IDS.join(", "))
      : undefined;
  const kept = stored === undefined ? undefined : parseConvention(stored);
  const convention = url ?? kept ?? COURSE;
  return { convention, inUrl: url ?? COURSE, ...(problem === undefined ? {} : { problem }) };
}

/** The query once `c` is the page's convention: ?convention= names it, or is gone for the course's. */
export function searchWithConvention(search: string, c: Convention): string {
  return withShellParam(search, CONVENTION_KEY, sameConvention(c, COURSE) ? null : formatConvention(c));
}

/* ------------------------------------------------------------------ DOM */

function option(value: string, text: string): HTMLOptionElement {
  const o = document.createElement("option");
  o.value = value;
  o.textContent = text;
  return o;
}

function choice<T extends string>(
  name: string,
  legend: string,
  values: readonly T[],
  labels: Readonly<Record<T, string>>,
): { label: HTMLLabelElement; select: HTMLSelectElement } {
  const label = document.createElement("label");
  label.className = "convention-choice";
  const select = document.createElement("select");
  select.name = name;
  for (const v of values) select.append(option(v, labels[v]));
  label.append(`${legend} `, select);
  return { label, select };
}

export function setupConvention(fromUrl: string | undefined, toolbar: HTMLElement | null): void {
  const resolved = resolveConvention(fromUrl, read().convention);
  if (resolved.problem !== undefined) notify(resolved.problem, { ignored: `?${CONVENTION_KEY}` });
  setUrlConvention(resolved.inUrl);
  setActiveConvention(resolved.convention);
  const inAddress = searchWithConvention(location.search, resolved.convention);
  // A stored convention with no ?convention= in a link: the widgets rewrite the link's values
  // in it (from the course's), and the address says so.
  if (inAddress !== location.search && !sameConvention(resolved.convention, resolved.inUrl)) {
    replaceSearch(inAddress);
  }
  if (!toolbar) return;

  const box = document.createElement("div");
  box.className = "toolbar-convention";
  const label = document.createElement("label");
  label.title = CONVENTION.title;
  const select = document.createElement("select");
  select.name = CONVENTION_KEY;
  for (const id of PRESET_IDS) select.append(option(id, CONVENTION.presets[id]));
  select.append(option("custom", `${CONVENTION.custom}…`));
  label.append(`${CONVENTION.label} `, select);

  // The three choices, for a convention that is no tool's: a small panel under the switch.
  const panel = document.createElement("div");
  panel.className = "convention-panel";
  panel.hidden = true;
  panel.setAttribute("role", "group");
  panel.setAttribute("aria-label", CONVENTION.choices);
  const order = choice("convention-order", CONVENTION.order.legend, COMPONENT_ORDERS, CONVENTION.order);
  const axes = choice("convention-axes", CONVENTION.axes.legend, AXES, CONVENTION.axes);
  const euler = choice("convention-euler", CONVENTION.euler.legend, EULER_ORDERS, CONVENTION.euler);
  panel.append(order.label, axes.label, euler.label);

  const status = document.createElement("span");
  status.className = "visually-hidden";
  status.setAttribute("aria-live", "polite");
  box.append(label, panel, status);
  toolbar.append(box);

  const show = (c: Convention): void => {
    const preset = presetOf(c);
    select.value = preset ?? "custom";
    order.select.value = c.order;
    axes.select.value = c.axes;
    euler.select.value = c.euler;
    if (preset === undefined) panel.hidden = false;
  };
  show(activeConvention());

  const choose = (c: Convention): void => {
    if (sameConvention(c, activeConvention())) return;
    setConvention(c);
    replaceSearch(searchWithConvention(location.search, c));
    setActiveConvention(c);
    status.textContent = CONVENTION.changed(conventionName(c));
  };
  select.addEventListener("change", () => {
    if (select.value === "custom") {
      panel.hidden = false;
      order.select.focus();
      return;
    }
    panel.hidden = true;
    const preset = PRESET_IDS.find((id) => id === select.value);
    if (preset) choose(PRESETS[preset]);
  });
  for (const part of [order.select, axes.select, euler.select]) {
    part.addEventListener("change", () => {
      const c = parseConvention(`${order.select.value},${axes.select.value},${euler.select.value}`);
      if (c) choose(c);
      show(activeConvention());
      panel.hidden = false;
    });
  }
  onConventionChange(show);
  // Another tab chose a convention: follow it, unless this page's address names its own.
  subscribe((p) => {
    if (fromUrl !== undefined && parseConvention(fromUrl)) return;
    const c = p.convention === undefined ? COURSE : parseConvention(p.convention);
    if (c && !sameConvention(c, activeConvention())) {
      replaceSearch(searchWithConvention(location.search, c));
      setActiveConvention(c);
    }
  });
}

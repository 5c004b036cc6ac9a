/**
 * The controls and the frame of <slerp-sphere>, built from the kit: the three toggles and
 * the short-way box, t with its Play button, the stage of the four 3D views and the
 * quaternion circle, the legend, the p and q fields with the negate button and the presets,
 * the notes, the plots and the values, and the folded analysis panels. What they do is the
 * element's (index.ts): this file only says how they look and where they sit.
 */
import { METHODS } from "../../math/interp-series";
import type { Quat } from "../../math/quat";
import type { Field, RadioGroup, Range } from "../kit/controls";
import { field, radioGroup, range } from "../kit/controls";
import { button, el } from "../kit/dom";
import { fold } from "../kit/fold";
import { showNumber } from "../kit/format";
import { FOLD } from "../kit/strings";
import type { Motion, PlayButton } from "../kit/motion";
import { playButton } from "../kit/motion";
import { benchPanel } from "./bench-panel";
import { CircleView, legendSwatch } from "./circle-view";
import { float32Panel } from "./float32-panel";
import type { Preset, ViewMode } from "./layout";
import { PRESETS, SIDE_ORDER } from "./layout";
import { METHOD_LABELS } from "./palette";
import type { Rotation } from "./paths";
import { SeriesPlots } from "./plots";
import { readQuatInput } from "./readout";

export type QName = "p" | "q";
export type DragTarget = "view" | QName;

export interface PanelHost {
  readonly id: string;
  readonly motion: Motion;
  readonly view: (mode: ViewMode) => void;
  readonly rotate: (rotation: Rotation) => void;
  readonly drag: (target: DragTarget) => void;
  shortest(on: boolean): void;
  /** The slider moved. */
  t(t: number): void;
  /** A typed p or q was read (not yet normalized), from `text`. */
  typed(name: QName, q: Quat, text: string): void;
  /** The sentence that ends a refused entry: "q is still (…)". */
  kept(name: QName): string;
  negate(): void;
  preset(preset: Preset): void;
}

export interface Panel {
  readonly views: RadioGroup<ViewMode>;
  readonly rotations: RadioGroup<Rotation>;
  readonly drags: RadioGroup<DragTarget>;
  readonly shortBox: HTMLInputElement;
  readonly t: Range;
  readonly play: PlayButton;
  readonly stage: HTMLDivElement;
  /** The names of the four views, over the canvas. */
  readonly labels: HTMLDivElement;
  readonly circle: CircleView;
  readonly fields: ReadonlyMap<QName, Field>;
  readonly rotationNote: HTMLParagraphElement;
  readonly choiceNote: HTMLParagraphElement;
  readonly plots: SeriesPlots;
  readonly textReadout: HTMLUListElement;
  /** Everything, in the order it goes in the widget's body. */
  readonly nodes: readonly HTMLElement[];
}

function quatField(host: PanelHost, name: QName): Field {
  const f = field<Quat>({
    id: `${host.id}-${name}`,
    label: name,
    className: "ss-field",
    errorClass: "ss-message",
    parse: readQuatInput,
    commit: (q, text) => {
      f.error.classList.remove("is-error");
      host.typed(name, q, text);
    },
    // The previous value stays: a typo loses nothing.
    refused: (reason) => {
      f.error.classList.add("is-error");
      return `${reason} ${host.kept(name)}`;
    },
    fallbackReason: "Not a quaternion: give four numbers w, x, y, z.",
  });
  // The lesson's tests and links know the message by this id.
  f.error.id = `${f.input.id}-message`;
  f.input.setAttribute("aria-describedby", f.error.id);
  return f;
}

function toggles(host: PanelHost): Pick<Panel, "views" | "rotations" | "drags" | "shortBox"> & {
  readonly box: HTMLDivElement;
} {
  /** One of the three toggles: its name (after the widget's id), legend and [value, label] pairs. */
  const group = <V extends string>(
    name: string,
    legendText: string,
    choices: readonly (readonly [V, string])[],
    onChange: (value: V) => void,
  ): RadioGroup<V> =>
    radioGroup<V>({
      name: `${host.id}-${name}`,
      legend: legendText,
      className: "ss-radios",
      choices: choices.map(([value, label]) => ({ value, label })),
      onChange,
    });
  const views = group<ViewMode>(
    "view",
    "The four paths",
    [
      ["side", "side by side"],
      ["overlay", "overlaid"],
    ],
    host.view,
  );
  const rotations = group<Rotation>(
    "rotate",
    "Turn the nose by",
    [
      ["inverse", "q v q⁻¹"],
      ["conjugate", "q v q* (the slides)"],
    ],
    host.rotate,
  );
  const drags = group<DragTarget>(
    "drag",
    "Dragging turns",
    [
      ["view", "the view"],
      ["p", "p"],
      ["q", "q"],
    ],
    host.drag,
  );
  const shortBox = el("input", { id: `${host.id}-shortest` });
  shortBox.type = "checkbox";
  shortBox.addEventListener("change", () => {
    host.shortest(shortBox.checked);
  });
  const shortLabel = el("label", { text: "Short way: use −q when p·q < 0" });
  shortLabel.htmlFor = shortBox.id;
  const box = el(
    "div",
    { className: "kit-controls ss-toggles" },
    views.fieldset,
    rotations.fieldset,
    drags.fieldset,
    el("span", { className: "ss-short" }, shortBox, shortLabel),
  );
  return { views, rotations, drags, shortBox, box };
}

function legend(): HTMLUListElement {
  return el(
    "ul",
    { className: "ss-legend", attrs: { "aria-label": "Legend" } },
    ...METHODS.map((m) => el("li", {}, legendSwatch(m), el("span", { text: METHOD_LABELS[m] }))),
    el("li", {
      className: "ss-legend-note",
      text: "faint: the way not taken · ticks at every 0.1 of t, longer at ½",
    }),
  );
}

/** The values list's name, and the summary of the disclosure it folds into on a phone. */
const VALUES_AT_T = "Values at t";

export function buildPanel(host: PanelHost): Panel {
  const { box, ...radios } = toggles(host);

  const t = range({
    id: `${host.id}-t`,
    label: "t",
    className: "ss-t",
    outputClass: "ss-t-out",
    min: 0,
    max: 1,
    step: 0.01,
    show: (v) => showNumber(v, 2),
    onInput: (v) => {
      host.t(v);
    },
  });
  const play = playButton(host.motion, {
    className: "ss-play",
    play: "Play",
    playReduced: "Play (in steps)",
  });
  t.row.append(play.button);

  // scene-stage: what every 3D stage shares (src/scene/stage.css); kit-stage-square: its look.
  const labels = el("div", { className: "ss-labels", attrs: { "aria-hidden": "true" } });
  const stage = el("div", { className: "ss-stage kit-stage-square scene-stage" }, labels);
  const circle = new CircleView();
  const circleBox = el(
    "figure",
    { className: "ss-circle-box" },
    circle.svg,
    el("figcaption", {
      text: "The quaternion circle: the plane through p and q in 4D cuts the unit sphere of quaternions in this great circle.",
    }),
  );

  const fields = new Map<QName, Field>([
    ["p", quatField(host, "p")],
    ["q", quatField(host, "q")],
  ]);
  const inputs = el(
    "div",
    { className: "ss-inputs" },
    ...[...fields.values()].map((f) => f.row),
    button("q → −q", "ss-negate", () => {
      host.negate();
    }),
  );
  const presets = el(
    "div",
    { className: "ss-presets", attrs: { role: "group", "aria-label": "Preset pairs p, q" } },
    ...PRESETS.map((pr) => {
      const b = button(pr.label, "ss-preset", () => {
        host.preset(pr);
      });
      b.dataset.preset = pr.id;
      return b;
    }),
  );

  const rotationNote = el("p", { className: "ss-note" });
  const choiceNote = el("p", { className: "ss-note ss-choice" });
  const plots = new SeriesPlots();
  const textReadout = el("ul", { className: "kit-values ss-values", attrs: { "aria-label": VALUES_AT_T } });

  // The float32 measurement and the benchmark are about the formulas, not this pair: folded
  // away, so that three of these widgets on a page cost nothing until a reader asks.
  const more = el(
    "details",
    { className: "ss-more" },
    el("summary", { text: "Under the hood: slerp in float32, and timing the four yourself" }),
    float32Panel(),
    benchPanel(),
  );

  return {
    ...radios,
    t,
    play,
    stage,
    labels,
    circle,
    fields,
    rotationNote,
    choiceNote,
    plots,
    textReadout,
    nodes: [
      box,
      // t just above the views: on a slide, both fit on the screen together.
      t.row,
      // On a phone the widget was ~3,500 px tall: what is beside the 2 × 2 views (the circle,
      // the notes, the plots, the values in words) starts folded there (kit/fold.ts).
      el("div", { className: "ss-views" }, stage, fold(FOLD.circle, "ss-fold-circle", circleBox)),
      legend(),
      inputs,
      presets,
      fold(FOLD.notes, "ss-fold-notes", rotationNote, choiceNote),
      fold(FOLD.plots, "ss-fold-plots", plots.element),
      fold(VALUES_AT_T, "ss-fold-values", textReadout),
      more,
    ],
  };
}

/** The names over the four views (or the one overlaid), rewritten only when the mode changes. */
export function showLabels(labels: HTMLElement, mode: ViewMode): void {
  if (labels.dataset.mode === mode) return;
  labels.dataset.mode = mode;
  labels.replaceChildren(
    ...(mode === "side"
      ? SIDE_ORDER.map((m) => el("span", { className: `ss-label ss-label-${m}`, text: METHOD_LABELS[m] }))
      : [
          el("span", {
            className: "ss-label ss-label-all",
            text: "Overlaid, in lanes from the sphere out: lerp, nlerp, slerp, fast slerp",
          }),
        ]),
  );
}

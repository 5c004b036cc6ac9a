/**
 * The controls and fixed texts of <gimbal-lock>, built with the kit: the convention line,
 * the mode radios, one row per angle (slider, typed degrees, its error), the lock buttons,
 * the stage's floating labels, and the comparison panel's controls and stage. No state here:
 * index.ts wires these to the widget's state. Every name follows the Euler order of the
 * page's convention (GimbalWords); index.ts builds them again when it changes.
 */
import type { Convention } from "../../math/convention";
import { COURSE, intrinsicAxes, isExtrinsic } from "../../math/convention";
import { CONVENTION } from "../kit/strings";
import type { GimbalWords } from "../kit/summaries/gimbal-lock";
import { gimbalWords } from "../kit/summaries/gimbal-lock";
import type { Field, Range, RadioGroup, Select } from "../kit/controls";
import { field, radioGroup, range, select } from "../kit/controls";
import { button, el } from "../kit/dom";
import type { AngleName, Mode } from "./gimbal";
import { ANGLE_NAMES, RANGE, capital, exactDegrees, fieldText, parseTypedAngle } from "./gimbal";
import type { PresetId } from "./interp";
import { PRESETS, PRESET_IDS } from "./interp";
import { RING_CSS } from "./layout";

/** q = q_Y(ψ) q_X(ϑ) q_Z(φ), with real subscripts (no KaTeX needed for one line). */
function formula(w: GimbalWords): HTMLElement {
  const f = el("span", { className: "gl-formula" }, "q = ");
  for (const name of ANGLE_NAMES) {
    f.append("q", el("sub", { text: w.axis[name] }), `(${w.symbol[name]})`);
    if (name !== "roll") f.append("\u2009");
  }
  return f;
}

/** What the axes are, when they are not the course's: "Axes: left-handed, y up, z forward." */
function axesNote(c: Convention): string {
  return c.axes === COURSE.axes ? "" : ` Axes: ${CONVENTION.axes[c.axes]}.`;
}

/**
 * The order of the turns and the formula. In the course's order the
 * lesson's words; in another, the axis letters; Unity's extrinsic z, x, y is said to be the
 * same gimbal as intrinsic Y, X, Z.
 */
export function conventionLine(c: Convention = COURSE): HTMLParagraphElement {
  const w = gimbalWords(c);
  const line = el("p", { className: "gl-convention" });
  if (w.course) {
    line.append(
      "Intrinsic turns, in this order: yaw ψ about Y, then pitch ϑ about the turned X, then roll φ about the new Z (the nose): ",
      formula(w),
      " (three.js order ",
      el("code", { text: "'YXZ'" }),
      ").",
    );
  } else if (isExtrinsic(c.euler)) {
    line.append(
      "Unity's Quaternion.Euler(x, y, z) turns z, then x, then y about the world's axes: the same gimbal as intrinsic turns y about Y, then x about the turned X, then z about the new Z (y outer, x middle, z inner): ",
      formula(w),
      ".",
    );
  } else {
    const [a, b, d] = intrinsicAxes(c.euler).map((i) => "XYZ".charAt(i));
    line.append(
      `Intrinsic turns, in this order: ${w.label.yaw} about ${a ?? ""}, then ${w.label.pitch} about the turned ${b ?? ""}, then ${w.label.roll} about the new ${d ?? ""}: `,
      formula(w),
      " (three.js order ",
      el("code", { text: `'${c.euler}'` }),
      ").",
    );
  }
  // Where the lock is and what merges there is said by the readout and the summary, so that
  // the line stays short on a phone (a widget of about two screens at most).
  const note = axesNote(c);
  if (note !== "") line.append(note);
  return line;
}

export function modeGroup(widgetId: string, onChange: (m: Mode) => void): RadioGroup<Mode> {
  return radioGroup<Mode>({
    name: `${widgetId}-mode`,
    legend: "The plane is driven by",
    className: "gl-mode",
    choices: [
      { value: "euler", label: "Euler angles: the three sliders" },
      { value: "quaternion", label: "a quaternion: drag the plane" },
    ],
    onChange,
  });
}

export interface AngleRow {
  readonly row: HTMLDivElement;
  readonly slider: Range;
  readonly typed: Field;
}

export interface AngleHandlers {
  /** The slider moved. */
  readonly slide: (name: AngleName, deg: number) => void;
  /** A typed angle was read. */
  readonly type: (name: AngleName, deg: number) => void;
  /** The angle the widget holds now: what a refused entry keeps, what Escape goes back to. */
  readonly current: (name: AngleName) => number;
}

/**
 * Label, slider, typed degrees and the degree sign, with the error under them: the four
 * cells of one row of the .gl-angles grid, so that the three sliders start and end together.
 */
function angleRow(widgetId: string, name: AngleName, h: AngleHandlers, w: GimbalWords): AngleRow {
  const id = `${widgetId}-${name}`;
  // The course's rows say "Yaw"; another order's "x (outer)".
  const title = w.course ? capital(name) : w.label[name];
  const slider = range({
    id,
    label: title,
    className: "",
    min: RANGE[name].min,
    max: RANGE[name].max,
    step: 1,
    show: exactDegrees,
    onInput: (v) => {
      h.slide(name, v);
    },
  });
  // No inputmode="decimal": iOS's decimal keypad has no minus sign, and angles go negative.
  const typed = field<number>({
    id: `${id}-typed`,
    label: title,
    className: "",
    errorClass: "gl-error",
    parse: (text) => parseTypedAngle(name, text, w),
    commit: (v) => {
      h.type(name, v);
    },
    // The angle stays as it was: a typo loses nothing.
    refused: (why) =>
      w.course
        ? `Not a ${name}: ${why}. ${capital(name)} is still ${exactDegrees(h.current(name))}.`
        : `Not an angle ${w.label[name]}: ${why}. ${w.label[name]} is still ${exactDegrees(h.current(name))}.`,
    fallbackReason: "type a number of degrees",
  });
  typed.input.className = "gl-typed";
  typed.input.setAttribute("aria-label", `${w.title[name]} in degrees, typed`);
  // The row's error is named after the angle, not the typed field: the lesson's links and tests know it.
  typed.error.id = `${id}-error`;
  typed.input.setAttribute("aria-describedby", typed.error.id);
  typed.input.addEventListener("keydown", (e) => {
    if (e.key !== "Escape") return;
    // Back to the value the widget holds: the typo goes, nothing else does.
    typed.clearError();
    typed.input.value = fieldText(h.current(name));
  });

  const label = el(
    "label",
    { className: "gl-angle-label" },
    el("span", { className: "gl-swatch", attrs: { "aria-hidden": "true" } }),
    `${w.title[name]} `,
    el("small", { text: `about ${w.axis[name]}` }),
  );
  label.htmlFor = id;
  const unit = el("span", { className: "gl-unit", text: "°", attrs: { "aria-hidden": "true" } });
  const row = el(
    "div",
    { className: `gl-angle gl-angle-${name}` },
    label,
    slider.input,
    typed.input,
    unit,
    typed.error,
  );
  row.style.setProperty("--ring", RING_CSS[name]);
  return { row, slider, typed };
}

export interface AnglesPanel {
  readonly element: HTMLDivElement;
  readonly rows: Readonly<Record<AngleName, AngleRow>>;
}

/** The three angle rows and the buttons that pitch straight into (or out of) the lock. */
export function anglesPanel(
  widgetId: string,
  h: AngleHandlers,
  pitchTo: (deg: number) => void,
  w: GimbalWords = gimbalWords(),
): AnglesPanel {
  const rows = {
    yaw: angleRow(widgetId, "yaw", h, w),
    pitch: angleRow(widgetId, "pitch", h, w),
    roll: angleRow(widgetId, "roll", h, w),
  };
  // The letter alone, so that two buttons fit a phone's row; the slider above names its ring.
  const middle = w.course ? "Pitch" : w.name.pitch;
  const lockButtons = el(
    "div",
    { className: "gl-lock-buttons" },
    ...(
      [
        [90, `${middle} to +90° (lock)`],
        [-90, `${middle} to −90° (lock)`],
        [0, `${middle} to 0°`],
      ] as const
    ).map(([pitch, text]) =>
      button(text, "", () => {
        pitchTo(pitch);
      }),
    ),
  );
  const element = el("div", { className: "gl-angles" }, ...ANGLE_NAMES.map((n) => rows[n].row), lockButtons);
  return { element, rows };
}

/** One line of a readout: its name and full-precision value in data-* for the tests. */
export function readoutItem(name: string, exact: string, text: string, className = ""): HTMLLIElement {
  const li = el("li", { text, className });
  li.dataset.value = name;
  li.dataset.exact = exact;
  return li;
}

/** The ring names floating at each ring's bead, placed by the widget inside a frame. */
export function ringLabels(w: GimbalWords = gimbalWords()): Record<AngleName, HTMLSpanElement> {
  const label = (name: AngleName): HTMLSpanElement => {
    const l = el("span", {
      className: `gl-ring-label gl-ring-${name}`,
      text: w.label[name],
      attrs: { "aria-hidden": "true" },
    });
    l.style.setProperty("--ring", RING_CSS[name]);
    return l;
  };
  return { yaw: label("yaw"), pitch: label("pitch"), roll: label("roll") };
}

export const NOTE =
  "No rings needed: an aircraft or a camera has no gimbals, yet software that keeps its orientation as yaw, pitch and roll locks at pitch ±90° all the same (a heading that spins, a camera that cannot look past straight up). The lock belongs to the angles, not to the body: in quaternion mode the same plane turns freely through it.";

export const MODE_NOTE: Readonly<Record<Mode, string>> = {
  quaternion:
    "Quaternion mode: drag the plane (or use the arrow keys on the picture). q turns freely in every direction; the sliders and the rings show toEuler(q), and near pitch ±90° they jump.",
  euler: "Euler mode: each slider turns its ring. Drag the picture to look from elsewhere.",
};

/** The mode's note in the order's words: near the middle angle's ±90° the rings jump. */
export function modeNote(mode: Mode, w: GimbalWords = gimbalWords()): string {
  if (mode === "euler" || w.course) return MODE_NOTE[mode];
  return `Quaternion mode: drag the plane (or use the arrow keys on the picture). q turns freely in every direction; the sliders and the rings show its angles in this order, and near ${w.label.pitch} ±90° they jump.`;
}

export interface ComparePanel {
  readonly details: HTMLDetailsElement;
  readonly preset: Select<PresetId>;
  readonly play: HTMLButtonElement;
  readonly t: Range;
  readonly stage: HTMLDivElement;
  readonly readout: HTMLUListElement;
}

export interface CompareHandlers {
  readonly preset: (id: PresetId) => void;
  readonly play: () => void;
  readonly scrub: (t: number) => void;
}

/** The folded panel that plays Euler-angle interpolation and slerp side by side. */
export function comparePanel(widgetId: string, h: CompareHandlers): ComparePanel {
  const preset = select<PresetId>({
    id: `${widgetId}-path`,
    label: "A and B",
    className: "gl-preset",
    choices: PRESET_IDS.map((p) => ({ value: p, label: PRESETS[p].label })),
    onChange: h.preset,
  });
  const play = button("", "gl-play", h.play);
  const t = range({
    id: `${widgetId}-t`,
    label: "t",
    className: "gl-t",
    min: 0,
    max: 1,
    step: 0.01,
    show: (v) => v.toFixed(2),
    onInput: h.scrub,
  });
  const stage = el(
    "div",
    {
      className: "gl-compare-stage",
      attrs: {
        role: "img",
        "aria-label":
          "Two aeroplanes side by side: on the left interpolated through the Euler angles, on the right by slerp, each with the path of its nose tip",
      },
    },
    ...(
      [
        ["gl-caption-euler", "Euler angles, each lerped"],
        ["gl-caption-slerp", "Quaternions: slerp"],
      ] as const
    ).map(([cls, text]) =>
      el("span", { className: `gl-caption ${cls}`, text, attrs: { "aria-hidden": "true" } }),
    ),
  );
  const readout = el("ul", {
    className: "gl-readout gl-compare-readout",
    attrs: { "aria-label": "The two interpolations" },
  });
  const details = el(
    "details",
    { className: "gl-compare" },
    el("summary", { text: "Interpolate from A to B: through the Euler angles, and by slerp" }),
    el("div", { className: "gl-compare-controls" }, preset.row, play, t.row),
    stage,
    el("p", {
      className: "gl-compare-legend",
      text: "Each sphere shows where the nose points. Grey dots: the nose at A and at B; the thick line is this way's path, the faint one the other way's.",
    }),
    readout,
  );
  return { details, preset, play, t, stage, readout };
}

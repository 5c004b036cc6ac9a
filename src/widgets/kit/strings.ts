/**
 * The words the kit itself puts on screen, in one place: the controls every widget shares
 * (Reset, Play and Pause, a refused entry) speak through these, so a second language is one
 * file here and the widgets' own texts, not twelve copies of each phrase.
 */

export const RESET = "Reset";
export const PAUSE = "Pause";

/** A lesson or an embed wrote an attribute this widget does not have. */
export function unknownAttributeText(title: string, name: string, known: readonly string[]): string {
  const shown = name.length > 40 ? `${name.slice(0, 40)}…` : name;
  return `${title}: ignored the attribute ${shown}, which this widget does not have (it has ${known.join(", ")}).`;
}

/** The reason a typed value was refused, from the Error the parser threw. */
export function reasonOf(e: unknown, fallback: string): string {
  return e instanceof Error && e.message !== "" ? e.message : fallback;
}

// The deck (src/shell/present.ts, overview.ts, presenter.ts): kept here so that the shell's
// new words wait for the translations in the same file as the kit's.

export const DECK_QR = "QR";
export const DECK_QR_LABEL = "QR code of this slide";
export const DECK_OVERVIEW = "All slides of this lesson";
export const DECK_PRINT = "Print";
export const DECK_PRINT_TITLE = "Print the slides, one per page, or save them as a PDF";
export const DECK_OVERVIEW_CLOSE = "Close";

/** The presenter view's own words (presenter.ts). */
export const PRESENTER = {
  label: "Presenter view",
  notes: "Notes",
  next: "Next",
  previousButton: "← Previous",
  nextButton: "Next →",
  noNotes: "No notes for this slide.",
  end: "End of the lesson.",
} as const;

/** The slide number in the deck's corner. */
export function deckPositionText(n: number, total: number): string {
  return `${n} / ${total}`;
}

/** A slide's step counter: how many of its clicker steps have been taken. */
export function deckStepText(at: number, of: number): string {
  return `Step ${at} / ${of}`;
}

/** What a Reset says: the word, then the state it went back to. */
export function resetSaid(summary: string): string {
  return `Reset. ${summary}`;
}

/** The keyboard help (`?`): its dialog's words, and the keys every page and widget shares. */
export const KEY_HELP = {
  button: "Keys",
  buttonTitle: "Keyboard help: the keys of this page (?)",
  title: "Keyboard help",
  close: "Close",
  page: "On this page",
  widget: (title: string) => `In ${title}`,
  noWidget: "Move the focus into a demo (Tab) to see its keys here too.",
  arrows: "Arrow keys",
  numbersKey: "N",
  numbers: "Say the numbers of what the demo shows now (a screen reader reads them).",
  /** The reading view's keys. */
  reading: [
    { keys: "?", does: "Open this keyboard help." },
    { keys: "Tab, Shift+Tab", does: "Move to the next or the previous control, demo or link." },
    { keys: "P", does: "Present this lesson as slides." },
  ],
  /** The deck's keys (present-keys.ts), as reveal.js has them. */
  deck: [
    { keys: "?", does: "Open this keyboard help." },
    { keys: "PageDown, →, Space", does: "The next step or slide (a clicker's forward button)." },
    { keys: "PageUp, ←", does: "The step or slide before." },
    { keys: "O", does: "All the slides of the lesson, to pick one." },
    { keys: "S", does: "The presenter view with the notes, in a window of its own." },
    { keys: "F", does: "Full screen." },
    { keys: "B, .", does: "Black out the screen; the same key brings it back." },
    { keys: "Q", does: "A QR code of this slide for the room." },
    { keys: "Esc", does: "Leave the slides." },
  ],
} as const;

/**
 * On a touch screen a 3D view rests until tapped, so that a swipe over it scrolls the page
 * (src/scene/stage.ts): the hint over a resting view.
 */
export const STAGE_TAP_HINT = "Tap to turn";

/** The demos' sound switch (kit/sound.ts): off unless the reader turns it on. */
export const SOUND = {
  label: "Sound",
  title: "Hear the demo: kept for every lesson (off unless you turn it on)",
} as const;

/** The summaries of the panels a phone folds away (kit/fold.ts) that had no heading of their own. */
export const FOLD = {
  circle: "The quaternion circle",
  plots: "Plots: speed, length and error along t",
  notes: "What this pair does",
  arcSteps: "How q is computed, step by step",
  products: "The two products, computed",
} as const;

/**
 * The convention switch (src/shell/convention.ts) and the convention every readout states
 * (kit/convention.ts): the names of the tools and of each choice.
 */
export const CONVENTION = {
  label: "Convention",
  title: "How quaternions, axes and Euler angles are written: the course's, or a tool's",
  custom: "Custom",
  choices: "Choose each part",
  presets: {
    course: "This course",
    three: "three.js",
    unity: "Unity",
    blender: "Blender",
    ros: "ROS",
  },
  order: { legend: "Components", wxyz: "w first (w, x, y, z)", xyzw: "w last (x, y, z, w)" },
  axes: {
    legend: "Axes",
    course: "right-handed, y up, z toward you",
    unity: "left-handed, y up, z forward",
    zup: "right-handed, z up, y forward",
  },
  euler: {
    legend: "Euler angles",
    YXZ: "yaw Y, pitch X, roll Z (intrinsic YXZ)",
    unity: "Unity: z, x, y about the world axes",
    XYZ: "three.js default: intrinsic XYZ",
    ZYX: "aerospace: intrinsic Z, Y, X",
  },
  /** Said when the switch changes, and shown in the notice. */
  changed: (name: string) => `Every quaternion, vector and angle is now written in the convention: ${name}.`,
  problem: (text: string, known: string) =>
    `Ignored ?convention=${text}: not a convention (${known}, or three choices such as xyzw,zup,YXZ)`,
  eulerLockedCourse: "gimbal lock: only yaw minus or plus roll is defined; roll shown as 0",
  eulerLocked:
    "gimbal lock: only the first and last angle's sum or difference is defined; the last shown as 0",
  /** A widget's note of the convention its numbers are in. */
  note: (tag: string) => `In ${tag}`,
  /** The algebra has no axes: only the order of its components follows the convention. */
  noteAlgebra: (order: string) => `Written ${order}; the algebra has no axes`,
} as const;

/**
 * "Copy as code" (kit/copy-code.ts) and the words inside its snippets (kit/code.ts): the
 * comments are part of what a student pastes, so they are the course's words too.
 */
export const CODE = {
  button: "Copy as code",
  title: "This rotation as code for three.js, Unity, R, gl-matrix or SciPy",
  legend: "Code for",
  targets: {
    three: "three.js",
    unity: "Unity C#",
    r: "R (rotations)",
    "gl-matrix": "gl-matrix",
    scipy: "SciPy",
  },
  snippet: (target: string) => `The rotation as ${target} code`,
  copy: "Copy",
  copied: (target: string) => `Copied the ${target} code.`,
  /** The clipboard was refused (an LMS frame often refuses it): the snippet is selected instead. */
  pressCtrlC: "The snippet is selected: press Ctrl+C to copy (⌘C on a Mac).",
  convention: {
    three: "three.js: Quaternion(x, y, z, w), w last; right-handed, y up, the same axes as this course",
    unity:
      "Unity: Quaternion(x, y, z, w), w last; left-handed, y up, z forward: this course's axes with z flipped",
    r: "R, package rotations: as.Q4(c(w, x, y, z)), w first; right-handed, the same axes as this course",
    glMatrix:
      "gl-matrix: quat.fromValues(x, y, z, w), w last; right-handed, y up, the same axes as this course",
    scipy: "SciPy: from_quat([x, y, z, w]), scalar last; right-handed, y up, the same axes as this course",
  },
  eulerThree: "As Euler angles: radians, by axis (x, y, z), turned in the intrinsic order 'YXZ'",
  eulerUnity:
    "As Euler angles: Quaternion.Euler(x, y, z) in degrees turns z about z, then x about x, then y about y (world axes)",
  eulerGlMatrix:
    "As Euler angles: fromEuler in degrees, by axis (x, y, z), turned in the intrinsic order 'yxz'",
  eulerScipy: "As Euler angles: 'YXZ' (uppercase: intrinsic), the angles in that order (y, x, z), in degrees",
  misR: "Each rotation's angle (radians, 0 to pi) and axis, as mis.angle and mis.axis print them",
  float32: "gl-matrix stores float32 unless glMatrix.setMatrixArrayType(Array) is called first",
  productR: (left: string, right: string) => `${right} first, then ${left}: the product ${left} ${right}`,
  slerpAt: (t: string) => `slerp at t = ${t}, computed: the package has no slerp`,
} as const;

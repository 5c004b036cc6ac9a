/**
 * The controls and the frame of <compose-order>, built from the kit: the two quaternion
 * fields and the swap button, the reading (world or body axes), the scrubber with its Play
 * button, the two views with their captions, and the readouts. What they do is the
 * element's (index.ts): this file only says how they look and where they sit.
 */
import type { Quat } from "../../math/quat";
import type { Field, RadioGroup, Range } from "../kit/controls";
import { field, radioGroup, range } from "../kit/controls";
import { button, el } from "../kit/dom";
import { fold } from "../kit/fold";
import type { Motion, PlayButton } from "../kit/motion";
import { playButton } from "../kit/motion";
import { FOLD } from "../kit/strings";
import type { Frame } from "./compose";
import { FRAMES, S_MAX } from "./compose";
import type { Side } from "./readout";
import { frameWords, readQuatInput, showS } from "./readout";

export type QName = "q1" | "q2";

export function label(name: QName): string {
  return name === "q1" ? "q₁" : "q₂";
}

export interface PanelHost {
  readonly id: string;
  readonly motion: Motion;
  /** The text q1 or q2 has now: a refused entry says it is kept. */
  text(name: QName): string;
  typed(name: QName, q: Quat, text: string): void;
  swap(): void;
  frame(frame: Frame): void;
  scrub(s: number): void;
  /** The scrubber's thumb is held (true) or let go (false). */
  scrubbing(held: boolean): void;
}

export interface ViewFrame {
  readonly side: Side;
  readonly figure: HTMLDivElement;
  readonly caption: HTMLParagraphElement;
  readonly stage: HTMLDivElement;
}

export interface Panel {
  readonly fields: ReadonlyMap<QName, Field>;
  readonly frames: RadioGroup<Frame>;
  readonly scrubber: Range;
  readonly play: PlayButton;
  readonly viewsBox: HTMLDivElement;
  readonly views: readonly [ViewFrame, ViewFrame];
  readonly tex: HTMLDivElement;
  readonly textReadout: HTMLUListElement;
  /** Everything, in the order it goes in the widget's body. */
  readonly nodes: readonly HTMLElement[];
}

function quatField(host: PanelHost, name: QName): Field {
  const f = field<Quat>({
    id: `${host.id}-${name}`,
    label: label(name),
    className: "co-field",
    errorClass: "co-message",
    placeholder: "w, x, y, z",
    parse: (text) => {
      const read = readQuatInput(label(name), text);
      if (!read.ok) throw new Error(read.message);
      return read.q;
    },
    commit: (q, text) => {
      host.typed(name, q, text);
    },
    // The previous value stays: a typo loses nothing. Said by the field's own live message.
    refused: (reason) => {
      f.error.classList.add("is-error");
      return `${reason} ${label(name)} is still ${host.text(name)}.`;
    },
    fallbackReason: "",
  });
  f.label.append(el("span", { className: "visually-hidden", text: ", w first: w, x, y, z" }));
  // The lesson's tests and links know the message by this id.
  f.error.id = `${f.input.id}-message`;
  f.input.setAttribute("aria-describedby", f.error.id);
  return f;
}

function viewFrame(side: Side): ViewFrame {
  const caption = el("p", { className: "co-caption" });
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  const stage = el("div", { className: "co-stage kit-stage-square scene-stage" });
  const figure = el("div", { className: `co-view co-view-${side}` }, caption, stage);
  return { side, figure, caption, stage };
}

function swatch(className: string): HTMLSpanElement {
  return el("span", { className: `co-swatch ${className}`, attrs: { "aria-hidden": "true" } });
}

export function buildPanel(host: PanelHost): Panel {
  const fields = new Map<QName, Field>([
    ["q1", quatField(host, "q1")],
    ["q2", quatField(host, "q2")],
  ]);
  const inputs = el(
    "div",
    { className: "co-inputs" },
    ...[...fields.values()].map((f) => f.row),
    button("Swap q₁ and q₂", "co-swap", () => {
      host.swap();
    }),
  );

  const frames = radioGroup<Frame>({
    name: `${host.id}-frame`,
    legend: "Read each product as",
    className: "co-frames",
    choices: FRAMES.map((f) => ({ value: f, label: frameWords(f) })),
    onChange: (f) => {
      host.frame(f);
    },
  });
  for (const radio of frames.radios.values()) {
    if (radio.parentElement) radio.parentElement.className = "co-frame";
  }

  // Play comes first in the scrubber's row: what it runs is the slider after it.
  const play = playButton(host.motion, {
    className: "co-play",
    play: "Play",
    playReduced: "Play (in steps)",
  });
  const scrubber = range({
    id: `${host.id}-s`,
    label: "Progress s",
    className: "co-scrub",
    outputClass: "co-s-out",
    min: 0,
    max: S_MAX,
    step: 0.01,
    show: (s) => `s = ${showS(s)}`,
    onInput: (s) => {
      host.scrub(s);
    },
  });
  const input = scrubber.input;
  input.addEventListener("pointerdown", () => {
    host.scrubbing(true);
  });
  // change comes as the thumb is let go: the readout is typeset at once then.
  input.addEventListener("change", () => {
    host.scrubbing(false);
  });
  input.addEventListener("pointerup", () => {
    host.scrubbing(false);
  });
  scrubber.row.prepend(play.button);

  const explain = el("p", {
    className: "co-explain",
    text: "q₂ q₁ means “q₁ about the world axes, then q₂ about the world axes”, which is the same as “q₂ first, then q₁ about the plane's own, turned axes”.",
  });
  const legendLine = el(
    "p",
    { className: "co-legend" },
    swatch("co-swatch-q1"),
    "q₁'s axis ",
    swatch("co-swatch-q2"),
    "q₂'s axis. The arcs show how far each has turned; faded: not turning now.",
  );

  const views = [viewFrame("left"), viewFrame("right")] as const;
  const viewsBox = el(
    "div",
    // Keys and drags, its role and its name: given by the widget (SceneWidget.takeInput).
    { className: "co-views" },
    ...views.map((v) => v.figure),
  );

  const tex = el("div", { className: "co-tex" });
  const powerNote = el("p", {
    className: "co-power",
    text: "qᵗ is the first fraction t of q's turn: slerp(1, q; t).",
  });
  // The same values in words; the typeset formula beside it is for the eye.
  const textReadout = el("ul", {
    className: "co-text kit-values visually-hidden",
    attrs: { "aria-label": "Values" },
  });

  return {
    fields,
    frames,
    scrubber,
    play,
    viewsBox,
    views,
    tex,
    textReadout,
    nodes: [
      inputs,
      frames.fieldset,
      scrubber.row,
      explain,
      legendLine,
      viewsBox,
      // Folded on a phone (kit/fold.ts), where the widget was over 1,700 px tall; the values
      // stay in words for a screen reader in textReadout.
      fold(FOLD.products, "co-fold-tex", tex, powerNote),
      textReadout,
    ],
  };
}

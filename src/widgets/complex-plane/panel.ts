/**
 * The controls and the layout of <complex-plane>, built from the kit: what to show (the
 * mode), snapping, and θ with its Play button; beside the plane, the typeset readout and
 * the same values in words. What they do is the element's (index.ts).
 */
import type { Range, Select } from "../kit/controls";
import { range, select } from "../kit/controls";
import { el } from "../kit/dom";
import type { Motion, PlayButton } from "../kit/motion";
import { playButton } from "../kit/motion";
import type { Mode } from "./plane";
import { MODES } from "./plane";

export interface PanelHost {
  readonly id: string;
  readonly motion: Motion;
  /** θ in words, as the state has it: the slider shows −90° where 270° is. */
  thetaWords(): string;
  mode(mode: Mode): void;
  snap(on: boolean): void;
  theta(degrees: number): void;
}

export interface Panel {
  readonly mode: Select<Mode>;
  readonly snap: HTMLInputElement;
  readonly theta: Range;
  readonly play: PlayButton;
  readonly tex: HTMLDivElement;
  readonly textReadout: HTMLUListElement;
  readonly controls: HTMLDivElement;
  readonly layout: HTMLDivElement;
}

export function buildPanel(host: PanelHost, picture: SVGSVGElement): Panel {
  const mode = select<Mode>({
    id: `${host.id}-mode`,
    label: "Show ",
    className: "cp-mode",
    choices: MODES,
    onChange: (m) => {
      host.mode(m);
    },
  });

  const snap = el("input");
  snap.type = "checkbox";
  snap.addEventListener("change", () => {
    host.snap(snap.checked);
  });
  const snapLabel = el("label", { className: "cp-check" }, snap, " Snap to the unit circle and to 15°");

  const theta = range({
    id: `${host.id}-theta`,
    label: "θ",
    className: "cp-theta",
    outputClass: "cp-theta-out",
    min: 0,
    max: 360,
    step: 1,
    show: () => host.thetaWords(),
    onInput: (degrees) => {
      host.theta(degrees);
    },
  });
  const play = playButton(host.motion, {
    className: "cp-play",
    play: "Play",
    playReduced: "Play (in 30° steps)",
  });
  theta.row.append(play.button);

  const controls = el("div", { className: "cp-controls kit-controls" }, mode.row, snapLabel, theta.row);

  // The list below says the same in text; the typeset formula is for the eye.
  const tex = el("div", { className: "cp-tex", attrs: { "aria-hidden": "true" } });
  const textReadout = el("ul", {
    className: "cp-text kit-values visually-hidden",
    attrs: { "aria-label": "Values" },
  });
  const layout = el(
    "div",
    { className: "cp-layout" },
    el("div", { className: "cp-figure" }, picture),
    el("div", { className: "cp-readouts" }, tex, textReadout),
  );
  return { mode, snap, theta, play, tex, textReadout, controls, layout };
}

/**
 * <slerp-sphere p="…" q="…" t="0.5" shortest>: lesson 7's four interpolations between two
 * orientations, seen twice. In 3D, the path of the aeroplane's nose as each method's
 * quaternion turns it, with ticks at every 0.1 of t: four small views side by side, or one
 * with the four overlaid. On the quaternion circle (the plane through p and q in 4D), where
 * lerp cuts across and the others go round. The short-way test picks q or −q; both ways are
 * drawn. One WebGL context draws all four views (viewports), since a page holds three of
 * these widgets. The math is src/math (interpolate, interp-series) through ./readout,
 * ./paths and ./circle.
 */
import "./slerp-sphere.css";
import { OrthographicCamera, type WebGLRenderer } from "three";
import { METHODS } from "../../math/interp-series";
import type { Quat } from "../../math/quat";
import { IDENTITY, conj, mul, neg, norm, normalize, rotate } from "../../math/quat";
import { Z_AXIS } from "../../math/vec3";
import { parseQuat } from "../../math/parse";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { RAD_PER_DEG, showNumber, showQuat, spacedList } from "../kit/format";
import { circleFigure } from "./circle";
import { CircleView, legendSwatch } from "./circle-view";
import type { Cell, ViewMode } from "./layout";
import {
  ARCBALL_RADIUS,
  PRESETS,
  SIDE_ORDER,
  START_VIEW,
  cellAt,
  cellPoint,
  cells,
  halfHeight,
  nextStop,
} from "./layout";
import { METHOD_LABELS } from "./palette";
import type { Rotation } from "./paths";
import type { SlerpState } from "./readout";
import {
  choiceSentence,
  describeState,
  quatText,
  readoutLines,
  rotationSentence,
  stateOf,
  unitOrUndefined,
} from "./readout";
import { buildSlerpScene, orientTicks, placeScene, showOnly, type SlerpScene } from "./scene";
import { benchPanel } from "./bench-panel";
import { float32Panel } from "./float32-panel";
import { SeriesPlots } from "./plots";

/** t from 0 to 1 when played: slow enough to watch the ticks go by. */
const PLAY_MS = 4000;
/** With reduced motion, Play jumps from stop to stop this often instead. */
const REDUCED_STEP_MS = 900;
/** One arrow key turns the view (or p, or q) by this much; with Shift, three times as much. */
const KEY_STEP = 5 * RAD_PER_DEG;

type DragTarget = "view" | "p" | "q";
type QName = "p" | "q";

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

interface Drag {
  readonly pointer: number;
  readonly cell: Cell;
  readonly from: { x: number; y: number };
  readonly view: Quat;
  readonly target: DragTarget;
  readonly start: Quat;
}

class SlerpSphere extends WidgetElement<"slerp-sphere"> {
  private view: SceneView | undefined;
  private scene: SlerpScene | undefined;
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0.1, 50);
  private readonly stage = document.createElement("div");
  private readonly labels = document.createElement("div");
  private readonly circle = new CircleView();
  private readonly tInput = document.createElement("input");
  private readonly tOut = document.createElement("output");
  private readonly playButton = document.createElement("button");
  private readonly radios = new Map<string, HTMLInputElement>();
  private readonly shortBox = document.createElement("input");
  private readonly fields = new Map<QName, { input: HTMLInputElement; message: HTMLParagraphElement }>();
  private readonly rotationNote = document.createElement("p");
  private readonly choiceNote = document.createElement("p");
  private readonly textReadout = document.createElement("ul");
  private dragTarget: DragTarget = "view";
  private viewQuat: Quat = START_VIEW;
  private sceneDirty = true;
  private playing = false;
  private frame: number | undefined;
  private stepTimer: ReturnType<typeof setInterval> | undefined;
  private shown: SlerpState | undefined;
  private readonly plots = new SeriesPlots();
  /** The pair the plots were last sampled for: t alone only moves their markers. */
  private plotted = "";
  private thickness = 1;
  private themeWatch: MutationObserver | undefined;

  constructor() {
    super("slerp-sphere");
  }

  private get mode(): ViewMode {
    return this.state.view === "overlay" ? "overlay" : "side";
  }

  private get rotation(): Rotation {
    return this.state.rotate === "conjugate" ? "conjugate" : "inverse";
  }

  /** p or q as a unit quaternion; a zero one (only from a hand-made URL) is shown as 1 and said. */
  private unit(name: QName): Quat {
    return unitOrUndefined(this.state[name]) ?? IDENTITY;
  }

  private current(): SlerpState {
    return stateOf(this.unit("p"), this.unit("q"), this.state.t, this.state.shortest, this.rotation);
  }

  override connectedCallback(): void {
    super.connectedCallback();
    // Moved in the DOM after being disposed: build the picture again.
    if (this.view === undefined && this.stage.isConnected) this.buildScene();
  }

  override disconnectedCallback(): void {
    this.pause();
    super.disconnectedCallback();
    disposeWhenGone(this, () => {
      this.view?.dispose();
      this.view = undefined;
      this.themeWatch?.disconnect();
      this.themeWatch = undefined;
      this.scene = undefined;
    });
  }

  /* ------------------------------------------------------------------ building */

  protected setup(): void {
    const id = this.widgetId;

    // t and Play.
    const tRow = document.createElement("div");
    tRow.className = "ss-t";
    const tLabel = document.createElement("label");
    tLabel.htmlFor = `${id}-t`;
    tLabel.textContent = "t";
    this.tInput.type = "range";
    this.tInput.id = `${id}-t`;
    this.tInput.min = "0";
    this.tInput.max = "1";
    this.tInput.step = "0.01";
    this.tInput.addEventListener("input", () => {
      this.pause();
      this.setValues({ t: Number(this.tInput.value) });
    });
    this.tOut.htmlFor.add(this.tInput.id);
    this.tOut.className = "ss-t-out";
    this.playButton.type = "button";
    this.playButton.className = "ss-play";
    this.playButton.addEventListener("click", () => {
      if (this.playing) this.pause();
      else this.play();
    });
    tRow.append(tLabel, this.tInput, this.tOut, this.playButton);

    // The toggles.
    const toggles = document.createElement("div");
    toggles.className = "ss-toggles";
    toggles.append(
      this.radioSet("view", "The four paths", [
        ["side", "side by side"],
        ["overlay", "overlaid"],
      ]),
      this.radioSet("rotate", "Turn the nose by", [
        ["inverse", "q v q⁻¹"],
        ["conjugate", "q v q* (the slides)"],
      ]),
      this.radioSet("drag", "Dragging turns", [
        ["view", "the view"],
        ["p", "p"],
        ["q", "q"],
      ]),
    );
    const shortWrap = document.createElement("span");
    shortWrap.className = "ss-short";
    this.shortBox.type = "checkbox";
    this.shortBox.id = `${id}-shortest`;
    this.shortBox.addEventListener("change", () => {
      this.setValues({ shortest: this.shortBox.checked });
    });
    const shortLabel = document.createElement("label");
    shortLabel.htmlFor = this.shortBox.id;
    shortLabel.textContent = "Short way: use −q when p·q < 0";
    shortWrap.append(this.shortBox, shortLabel);
    toggles.append(shortWrap);

    // The 3D views and the quaternion circle.
    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "ss-stage scene-stage";
    this.labels.className = "ss-labels";
    this.labels.setAttribute("aria-hidden", "true");
    this.stage.append(this.labels);
    wireStage<Drag>(this.stage, {
      label: "The path of the aeroplane's nose for lerp, nlerp, slerp and fast slerp, on the unit sphere",
      key: (e) => {
        this.onKey(e);
      },
      press: (e) => this.onPointerDown(e),
      move: (e, d) => {
        this.onPointerMove(e, d);
      },
      end: (d) => {
        if (d.target !== "view") this.commitUrl([d.target]);
      },
    });

    const circleBox = document.createElement("figure");
    circleBox.className = "ss-circle-box";
    const caption = document.createElement("figcaption");
    caption.textContent =
      "The quaternion circle: the plane through p and q in 4D cuts the unit sphere of quaternions in this great circle.";
    circleBox.append(this.circle.svg, caption);

    const views = document.createElement("div");
    views.className = "ss-views";
    views.append(this.stage, circleBox);

    const legend = document.createElement("ul");
    legend.className = "ss-legend";
    legend.setAttribute("aria-label", "Legend");
    for (const m of METHODS) {
      const li = document.createElement("li");
      const name = document.createElement("span");
      name.textContent = METHOD_LABELS[m];
      li.append(legendSwatch(m), name);
      legend.append(li);
    }
    const faint = document.createElement("li");
    faint.className = "ss-legend-note";
    faint.textContent = "faint: the way not taken · ticks at every 0.1 of t, longer at ½";
    legend.append(faint);

    this.rotationNote.className = "ss-note";
    this.choiceNote.className = "ss-note ss-choice";

    // p and q: typed, or a preset.
    const inputs = document.createElement("div");
    inputs.className = "ss-inputs";
    inputs.append(this.field("p"), this.field("q"));
    const negate = document.createElement("button");
    negate.type = "button";
    negate.className = "ss-negate";
    negate.textContent = "q → −q";
    negate.addEventListener("click", () => {
      const q = this.state.q;
      this.setValues({ q: neg(q) }, { q: quatText(neg(q)) });
    });
    inputs.append(negate);
    const presets = document.createElement("div");
    presets.className = "ss-presets";
    presets.setAttribute("role", "group");
    presets.setAttribute("aria-label", "Preset pairs p, q");
    for (const pr of PRESETS) {
      const b = document.createElement("button");
      b.type = "button";
      b.className = "ss-preset";
      b.dataset.preset = pr.id;
      b.textContent = pr.label;
      b.addEventListener("click", () => {
        this.pause();
        this.clearMessages();
        this.setValues({ p: parseQuat(pr.p), q: parseQuat(pr.q) }, { p: pr.p, q: pr.q });
      });
      presets.append(b);
    }

    this.textReadout.className = "ss-values";
    this.textReadout.setAttribute("aria-label", "Values at t");

    // The float32 measurement and the benchmark are about the formulas, not this pair: folded
    // away, so that three of these widgets on a page cost nothing until a reader asks.
    const more = document.createElement("details");
    more.className = "ss-more";
    const summary = document.createElement("summary");
    summary.textContent = "Under the hood: slerp in float32, and timing the four yourself";
    more.append(summary, float32Panel(), benchPanel());

    this.body.append(
      toggles,
      // t just above the views: on a slide, both fit on the screen together.
      tRow,
      views,
      legend,
      inputs,
      presets,
      this.rotationNote,
      this.choiceNote,
      this.plots.element,
      this.textReadout,
      more,
    );
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the view (or p, or q, as chosen under “Dragging turns”) by 5°, with Shift by 15°; so does dragging in any of the views.",
    );
    this.buildScene();
  }

  private radioSet(
    name: "view" | "rotate" | "drag",
    legendText: string,
    options: [string, string][],
  ): HTMLFieldSetElement {
    const set = document.createElement("fieldset");
    set.className = "ss-radios";
    const legend = document.createElement("legend");
    legend.textContent = legendText;
    set.append(legend);
    for (const [value, text] of options) {
      const radio = document.createElement("input");
      radio.type = "radio";
      radio.name = `${this.widgetId}-${name}`;
      radio.id = `${this.widgetId}-${name}-${value}`;
      radio.value = value;
      radio.addEventListener("change", () => {
        if (!radio.checked) return;
        if (name === "drag") {
          this.dragTarget = value === "p" || value === "q" ? value : "view";
          return;
        }
        this.setValues({ [name]: value });
      });
      const l = document.createElement("label");
      l.htmlFor = radio.id;
      l.textContent = text;
      const wrap = document.createElement("span");
      wrap.append(radio, l);
      set.append(wrap);
      this.radios.set(`${name}:${value}`, radio);
    }
    return set;
  }

  private field(name: QName): HTMLElement {
    const wrap = document.createElement("div");
    wrap.className = "ss-field";
    const label = document.createElement("label");
    const input = document.createElement("input");
    const message = document.createElement("p");
    input.type = "text";
    input.id = `${this.widgetId}-${name}`;
    input.spellcheck = false;
    input.autocomplete = "off";
    label.htmlFor = input.id;
    label.textContent = name;
    message.className = "ss-message";
    message.id = `${input.id}-message`;
    message.setAttribute("aria-live", "polite");
    input.setAttribute("aria-describedby", message.id);
    const commit = (): void => {
      this.typeQuat(name, input.value);
    };
    input.addEventListener("change", commit);
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
    });
    wrap.append(label, input, message);
    this.fields.set(name, { input, message });
    return wrap;
  }

  private buildScene(): void {
    this.scene = buildSlerpScene();
    this.sceneDirty = true;
    this.view = new SceneView(this.stage, {
      name: "slerp-sphere",
      halfHeight: halfHeight(this.mode),
      label:
        "Four views of the unit sphere: the path of the aeroplane's nose from p to q for lerp, nlerp, slerp and fast slerp, with ticks at equal steps of t",
      beforeRender: () => {
        this.place();
      },
      draw: (renderer, width, height) => {
        this.draw(renderer, width, height);
      },
    });
    this.view.scene.add(this.scene.world);
    // The theme can change under the widget (the toolbar): the tubes follow its line width.
    this.readThickness();
    this.themeWatch?.disconnect();
    this.themeWatch = new MutationObserver(() => {
      this.readThickness();
      this.sceneDirty = true;
      this.view?.requestRender();
    });
    this.themeWatch.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });
    // The labels sit over the canvas, so they go after it.
    this.stage.append(this.labels);
    this.view.requestRender();
  }

  /* ------------------------------------------------------------------ drawing */

  /** Inside a frame: the world turned by the view, and the paths refilled only when the state changed. */
  private place(): void {
    if (!this.scene) return;
    toThree(this.viewQuat, this.scene.world.quaternion);
    if (this.sceneDirty) {
      this.sceneDirty = false;
      placeScene(this.scene, this.shown ?? this.current(), this.mode, this.thickness);
    }
    orientTicks(this.scene, rotate(conj(this.viewQuat), Z_AXIS), this.mode === "overlay");
  }

  private draw(renderer: WebGLRenderer, width: number, height: number): void {
    if (!this.view || !this.scene) return;
    const mode = this.mode;
    const half = halfHeight(mode);
    const scene = this.view.scene;
    // One pass over the matrices for all four views: showing or hiding a group moves nothing.
    scene.updateMatrixWorld();
    scene.matrixWorldAutoUpdate = false;
    renderer.setScissorTest(true);
    for (const cell of cells(mode, width, height)) {
      if (cell.width <= 0 || cell.height <= 0) continue;
      showOnly(this.scene, cell.methods);
      // three.js counts viewport rows from the bottom, the layout from the top.
      const y = height - cell.y - cell.height;
      renderer.setViewport(cell.x, y, cell.width, cell.height);
      renderer.setScissor(cell.x, y, cell.width, cell.height);
      const aspect = cell.width / cell.height;
      this.camera.left = -half * aspect;
      this.camera.right = half * aspect;
      this.camera.top = half;
      this.camera.bottom = -half;
      this.camera.position.set(0, 0, 10);
      this.camera.updateProjectionMatrix();
      renderer.render(scene, this.camera);
    }
    scene.matrixWorldAutoUpdate = true;
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, width, height);
  }

  /** Line thickness the theme asks for: the projector's --line is 3px, the others' 1px. */
  private readThickness(): void {
    const line = parseFloat(getComputedStyle(this).getPropertyValue("--line"));
    // Half again as thick per extra pixel of --line: 2 on the projector.
    this.thickness = Number.isFinite(line) && line > 1 ? 1 + (line - 1) / 2 : 1;
  }

  protected update(): void {
    const s = this.current();
    this.shown = s;
    this.sceneDirty = true;
    if (Number(this.tInput.value) !== s.t) this.tInput.value = String(s.t);
    const tText = showNumber(s.t, 2);
    this.tInput.setAttribute("aria-valuetext", `t = ${tText}`);
    this.tOut.textContent = tText;
    this.updatePlayButton();
    for (const [key, radio] of this.radios) {
      const [name, value] = key.split(":") as [string, string];
      radio.checked =
        name === "drag"
          ? value === this.dragTarget
          : (name === "view" || name === "rotate") && this.state[name] === value;
    }
    this.shortBox.checked = s.shortest;
    for (const name of ["p", "q"] as const) {
      const f = this.fields.get(name);
      if (f && document.activeElement !== f.input) f.input.value = spacedList(this.text(name));
      // Only a hand-made link can set 0 (typing it is refused): say what is shown instead.
      if (f && unitOrUndefined(this.state[name]) === undefined) {
        f.message.textContent = `${name} = 0 is no rotation: the views use ${name} = 1 until you give another.`;
        f.message.classList.add("is-error");
      }
    }
    this.textReadout.replaceChildren(
      ...readoutLines(s).map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.rotationNote.textContent = rotationSentence(s);
    this.choiceNote.textContent = choiceSentence(s);
    this.circle.update(circleFigure(s.p, s.q, s.t, s.shortest), this.circleDescription(s));
    const pair = `${quatText(s.p)}|${quatText(s.q)}|${s.shortest}`;
    if (pair !== this.plotted) {
      this.plotted = pair;
      this.plots.setPair(s.p, s.q, s.shortest);
    }
    this.plots.setT(s.t);
    this.updateLabels();
    this.stage.classList.toggle("is-overlay", this.mode === "overlay");
    this.view?.requestRender();
  }

  private circleDescription(s: SlerpState): string {
    const to = s.negated ? "−q" : "q";
    return (
      `The great circle through p and q. lerp's chord runs straight from p to ${to}, inside the circle; ` +
      `nlerp's points are lerp's pushed out to the circle, closer together near the ends; ` +
      `slerp's ticks are evenly spaced round the arc, fast slerp's nearly so. ` +
      `The faint chord and arc go the other way, to ${s.negated ? "q" : "−q"}.`
    );
  }

  private updateLabels(): void {
    const mode = this.mode;
    if (this.labels.dataset.mode === mode) return;
    this.labels.dataset.mode = mode;
    const spans =
      mode === "side"
        ? SIDE_ORDER.map((m) => {
            const span = document.createElement("span");
            span.className = `ss-label ss-label-${m}`;
            span.textContent = METHOD_LABELS[m];
            return span;
          })
        : [
            Object.assign(document.createElement("span"), {
              className: "ss-label ss-label-all",
              textContent: "Overlaid, in lanes from the sphere out: lerp, nlerp, slerp, fast slerp",
            }),
          ];
    this.labels.replaceChildren(...spans);
  }

  protected describe(): string {
    return describeState(this.shown ?? this.current());
  }

  /* ------------------------------------------------------------------ input */

  private clearMessages(): void {
    for (const f of this.fields.values()) {
      f.message.textContent = "";
      f.message.classList.remove("is-error");
      f.input.removeAttribute("aria-invalid");
    }
  }

  private typeQuat(name: QName, text: string): void {
    const f = this.fields.get(name);
    if (!f) return;
    let raw: Quat;
    try {
      raw = parseQuat(text);
    } catch (e) {
      this.fieldError(
        name,
        `Not a quaternion: ${e instanceof Error ? e.message : "give four numbers w, x, y, z"}.`,
      );
      return;
    }
    const length = norm(raw);
    if (!(length > 0)) {
      this.fieldError(name, "The zero quaternion is no rotation: give four numbers, not all zero.");
      return;
    }
    const unit = normalize(raw);
    f.input.removeAttribute("aria-invalid");
    f.message.classList.remove("is-error");
    // 1e-9: "√2/2" typed exactly is unit to rounding, and keeps its text in the URL.
    if (Math.abs(length - 1) > 1e-9) {
      f.message.textContent = `Normalized: |${name}| was ${showNumber(length)}, so ${name} is now ${showQuat(unit)}.`;
      this.setValues({ [name]: unit }, { [name]: quatText(unit) });
    } else {
      f.message.textContent = "";
      this.setValues({ [name]: raw }, { [name]: text.trim() });
    }
  }

  private fieldError(name: QName, message: string): void {
    const f = this.fields.get(name);
    if (!f) return;
    // The previous value stays: a typo loses nothing.
    f.message.textContent = `${message} ${name} is still ${showQuat(this.unit(name))}.`;
    f.message.classList.add("is-error");
    f.input.setAttribute("aria-invalid", "true");
  }

  /** Turns the view, or p or q, by a camera-space turn. */
  private turnTarget(target: DragTarget, turn: Quat, startView: Quat, start: Quat, draft: boolean): void {
    if (target === "view") {
      this.viewQuat = dragView(startView, turn);
      this.view?.requestRender();
      return;
    }
    // The turn as seen on the screen, in world space: view⁻¹ · turn · view, applied after the orientation.
    const world = mul(mul(conj(this.viewQuat), turn), this.viewQuat);
    const next = normalize(mul(world, start));
    this.setValues({ [target]: next }, { [target]: quatText(next) }, { draft });
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    const turn = keyTurn(e.key, e.shiftKey ? 3 * KEY_STEP : KEY_STEP);
    const target = this.dragTarget;
    this.pause();
    this.turnTarget(
      target,
      turn,
      this.viewQuat,
      target === "view" ? this.viewQuat : this.unit(target),
      false,
    );
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const r = this.view.canvas.getBoundingClientRect();
    const list = cells(this.mode, r.width, r.height);
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    const cell = list[cellAt(list, x, y)];
    if (!cell) return undefined;
    const target = this.dragTarget;
    this.pause();
    return {
      pointer: e.pointerId,
      cell,
      from: cellPoint(cell, this.mode, x, y),
      view: this.viewQuat,
      target,
      start: target === "view" ? this.viewQuat : this.unit(target),
    };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const r = this.view.canvas.getBoundingClientRect();
    const to = cellPoint(d.cell, this.mode, e.clientX - r.left, e.clientY - r.top);
    this.turnTarget(d.target, arcballTurn(d.from, to, ARCBALL_RADIUS), d.view, d.start, true);
  }

  /* ------------------------------------------------------------------ t: play and steps */

  private updatePlayButton(): void {
    this.playButton.textContent = this.playing ? "Pause" : reducedMotion() ? "Play (in steps)" : "Play";
  }

  override step(direction: 1 | -1): boolean {
    const next = nextStop(this.state.t, direction);
    if (next === undefined) return false;
    this.pause();
    this.setValues({ t: next });
    return true;
  }

  private play(): void {
    if (this.playing) return;
    this.playing = true;
    if (this.state.t >= 1) this.setValues({ t: 0 });
    if (reducedMotion()) {
      // Jumps, not motion: the same stops as the clicker's.
      this.stepTimer = setInterval(() => {
        const next = nextStop(this.state.t, 1);
        if (next === undefined) this.pause();
        else this.setValues({ t: next });
        if (next === 1) this.pause();
      }, REDUCED_STEP_MS);
      this.updatePlayButton();
      return;
    }
    let last = performance.now();
    const tick = (now: number): void => {
      if (!this.playing) return;
      const dt = Math.min(100, now - last);
      last = now;
      const t = Math.min(1, this.state.t + dt / PLAY_MS);
      // Thousandths: a shared link should not say t = 0.4372918.
      this.setValues({ t: Math.round(t * 1000) / 1000 });
      if (t >= 1) this.pause();
      else this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
    this.updatePlayButton();
  }

  private pause(): void {
    if (!this.playing) return;
    this.playing = false;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    if (this.stepTimer !== undefined) clearInterval(this.stepTimer);
    this.frame = undefined;
    this.stepTimer = undefined;
    // Hundredths once it stops, as the slider has them.
    this.setValues({ t: Math.round(this.state.t * 100) / 100 });
  }

  override reset(): void {
    this.pause();
    this.clearMessages();
    this.viewQuat = START_VIEW;
    super.reset();
  }
}

defineWidget("slerp-sphere", SlerpSphere);

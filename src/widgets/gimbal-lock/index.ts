/**
 * <gimbal-lock yaw="30" pitch="20" roll="10">: three nested rings (yaw about Y outermost,
 * pitch about the turned X, roll about the nose innermost) carry the aeroplane, set by
 * sliders or typed angles. At pitch ±90° the yaw and roll rings lie in one plane and turn
 * it about one axis: the widget says so (data-locked, the readout, the rings' halos). In
 * quaternion mode the plane is dragged freely (an arcball on q) and the rings follow
 * toEuler(q), jumping near the lock. A panel plays Euler-angle interpolation and slerp
 * side by side.
 */
import "./gimbal-lock.css";
import type { Quat } from "../../math/quat";
import { rotate } from "../../math/quat";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { WIDGETS, parseAttr } from "../../core/schema";
import type { AngleName, Angles, Jump, Mode } from "./gimbal";
import {
  ANGLE_NAMES,
  AXIS_NAME,
  DEG,
  RANGE,
  SYMBOL,
  anglesOf,
  canonical,
  describeState,
  fieldText,
  isLocked,
  isNearLock,
  jumpSentence,
  orientation,
  parseTypedAngle,
  readoutLines,
  ringFrames,
  ringJump,
  showDegrees,
  stateOf,
  stepPitch,
  turnSeenThrough,
} from "./gimbal";
import type { PathSummary, PresetId } from "./interp";
import {
  PRESETS,
  PRESET_IDS,
  compareLines,
  compareSentence,
  eulerAt,
  isPresetId,
  slerpAt,
  summarize,
} from "./interp";
import { ARCBALL_RADIUS, COMPARE_HALF_HEIGHT, HALF_HEIGHT, RADIUS, RING_CSS, START_VIEW } from "./layout";
import type { RingAssembly } from "./rings";
import { BEAD, buildRings, placeRings, showLock } from "./rings";
import type { CompareScene } from "./compare-scene";
import { buildCompare, placeCompare, setPaths } from "./compare-scene";

/** One arrow key turns the plane (or the view) by 5°: 18 presses make a quarter turn. */
const KEY_STEP = 5 * DEG;
/** Play runs from A to B in this many ms: slow enough to follow the Euler path's swing. */
const PLAY_MS = 4000;
/** With reduced motion, Play jumps t by a tenth this often instead of moving smoothly. */
const REDUCED_STEP_MS = 600;
const REDUCED_STEP = 0.1;

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

function sameAngles(a: Angles, b: Angles): boolean {
  return a.yaw === b.yaw && a.pitch === b.pitch && a.roll === b.roll;
}

interface Drag {
  readonly pointer: number;
  readonly kind: "plane" | "view";
  readonly from: { x: number; y: number };
  readonly startView: Quat;
  readonly startQ: Quat;
}

class GimbalLock extends WidgetElement<"gimbal-lock"> {
  private view: SceneView | undefined;
  private compareView: SceneView | undefined;
  private rings: RingAssembly | undefined;
  private compare: CompareScene | undefined;
  private summary: { id: PresetId; paths: PathSummary } | undefined;

  private viewQuat: Quat = START_VIEW;
  /** The orientation in quaternion mode, at full precision (the angles in the state are rounded). */
  private q: Quat = orientation({ yaw: 0, pitch: 0, roll: 0 });
  /** The angles last written from `q`: while the state still holds them, `q` is the truth. */
  private qAngles: Angles | undefined;
  private lastJump: Jump | undefined;

  /** True while the comparison's state is being set, so that describe() speaks of it. */
  private speakingCompare = false;
  private playing = false;
  private playFrame: number | undefined;
  private playTimer: ReturnType<typeof setInterval> | undefined;
  private lastTick = 0;

  private readonly sliders = {} as Record<AngleName, HTMLInputElement>;
  private readonly fields = {} as Record<AngleName, HTMLInputElement>;
  private readonly fieldErrors = {} as Record<AngleName, HTMLParagraphElement>;
  private readonly modeInputs = {} as Record<Mode, HTMLInputElement>;
  private readonly stage = document.createElement("div");
  private readonly labels = {} as Record<AngleName, HTMLSpanElement>;
  private readonly badge = document.createElement("p");
  private readonly modeNote = document.createElement("p");
  private readonly textReadout = document.createElement("ul");
  private readonly details = document.createElement("details");
  private readonly presetSelect = document.createElement("select");
  private readonly playButton = document.createElement("button");
  private readonly tInput = document.createElement("input");
  private readonly tOut = document.createElement("output");
  private readonly compareStage = document.createElement("div");
  private readonly compareReadout = document.createElement("ul");
  private stageSize = { width: 0, height: 0 };

  constructor() {
    super("gimbal-lock");
  }

  /* ------------------------------------------------------------ state */

  private get angles(): Angles {
    return canonical({
      yaw: this.state.yaw,
      pitch: this.state.pitch,
      roll: this.state.roll,
    });
  }

  private get mode(): Mode {
    return this.state.mode === "quaternion" ? "quaternion" : "euler";
  }

  private get preset(): PresetId {
    const p = this.state.path;
    return isPresetId(p) ? p : "pole";
  }

  /** The pitch the lesson wrote in the attribute: where stepping back stops. */
  private get lessonPitch(): number {
    const text = this.getAttribute("pitch");
    if (text === null) return 0;
    try {
      const p = parseAttr(WIDGETS["gimbal-lock"].attributes.pitch, text) as number;
      return Math.min(90, Math.max(-90, p));
    } catch {
      return 0;
    }
  }

  private get t(): number {
    return Math.min(1, Math.max(0, this.state.t));
  }

  /** The orientation shown: fromEuler of the angles, or in quaternion mode the dragged q. */
  private get orientationNow(): Quat {
    return this.mode === "quaternion" ? this.q : orientation(this.angles);
  }

  private paths(): PathSummary {
    const id = this.preset;
    if (this.summary?.id !== id) this.summary = { id, paths: summarize(PRESETS[id]) };
    return this.summary.paths;
  }

  /* ------------------------------------------------------------ life cycle */

  override connectedCallback(): void {
    super.connectedCallback();
    // Moved in the DOM after being disposed: build the pictures again.
    if (this.view === undefined && this.stage.isConnected) this.buildScene();
    if (this.compareView === undefined && this.details.open && this.compareStage.isConnected)
      this.buildCompareScene();
  }

  override disconnectedCallback(): void {
    this.pause();
    super.disconnectedCallback();
    disposeWhenGone(this, () => {
      this.view?.dispose();
      this.view = undefined;
      this.compareView?.dispose();
      this.compareView = undefined;
    });
  }

  override reset(): void {
    this.pause();
    this.lastJump = undefined;
    this.qAngles = undefined;
    super.reset();
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    const id = this.widgetId;

    const convention = document.createElement("p");
    convention.className = "gl-convention";
    convention.append(
      "Intrinsic turns, in this order: yaw ψ about Y, then pitch ϑ about the turned X, then roll φ about the new Z (the nose): ",
      formula(),
      " (three.js order ",
      code("'YXZ'"),
      ").",
    );

    const modeSet = document.createElement("fieldset");
    modeSet.className = "gl-mode";
    const legend = document.createElement("legend");
    legend.textContent = "The plane is driven by";
    modeSet.append(legend);
    const modeText: Record<Mode, string> = {
      euler: "Euler angles: the three sliders",
      quaternion: "a quaternion: drag the plane",
    };
    for (const m of ["euler", "quaternion"] as const) {
      const input = document.createElement("input");
      input.type = "radio";
      input.name = `${id}-mode`;
      input.id = `${id}-mode-${m}`;
      input.value = m;
      input.addEventListener("change", () => {
        if (input.checked) this.setMode(m);
      });
      const label = document.createElement("label");
      label.htmlFor = input.id;
      label.textContent = modeText[m];
      const item = document.createElement("span");
      item.className = "gl-mode-item";
      item.append(input, label);
      modeSet.append(item);
      this.modeInputs[m] = input;
    }

    const angles = document.createElement("div");
    angles.className = "gl-angles";
    for (const name of ANGLE_NAMES) angles.append(this.angleRow(name));

    const lockButtons = document.createElement("div");
    lockButtons.className = "gl-lock-buttons";
    for (const [pitch, text] of [
      [90, "Pitch to +90° (lock)"],
      [-90, "Pitch to −90° (lock)"],
      [0, "Pitch to 0°"],
    ] as const) {
      const b = document.createElement("button");
      b.type = "button";
      b.textContent = text;
      b.addEventListener("click", () => {
        this.clearFieldError("pitch");
        this.setValues({ pitch });
      });
      lockButtons.append(b);
    }
    angles.append(lockButtons);

    this.stage.className = "gl-stage";
    wireStage<Drag>(this.stage, {
      label: "The gimbal: three rings and the aeroplane they carry",
      key: (e) => {
        this.onKey(e);
      },
      press: (e) => this.onPointerDown(e),
      move: (e, d) => {
        this.onPointerMove(e, d);
      },
    });
    for (const name of ANGLE_NAMES) {
      const label = document.createElement("span");
      label.className = `gl-ring-label gl-ring-${name}`;
      label.setAttribute("aria-hidden", "true");
      label.textContent = `${name} ${SYMBOL[name]}`;
      label.style.setProperty("--ring", RING_CSS[name]);
      this.labels[name] = label;
      this.stage.append(label);
    }
    this.badge.className = "gl-badge";
    this.badge.setAttribute("aria-hidden", "true");
    this.stage.append(this.badge);
    if (typeof ResizeObserver === "function") {
      // Cached so that placing the labels inside a frame never reads layout.
      new ResizeObserver(() => {
        this.stageSize = { width: this.stage.clientWidth, height: this.stage.clientHeight };
        this.view?.requestRender();
      }).observe(this.stage);
    }

    this.textReadout.className = "gl-readout gl-state";
    this.textReadout.setAttribute("aria-label", "Values");
    this.modeNote.className = "gl-mode-note";
    const readouts = document.createElement("div");
    readouts.className = "gl-readouts";
    readouts.append(this.textReadout, this.modeNote);

    const layout = document.createElement("div");
    layout.className = "gl-layout";
    layout.append(this.stage, readouts);

    const note = document.createElement("p");
    note.className = "gl-note";
    note.textContent =
      "No rings needed: an aircraft or a camera has no gimbals, yet software that keeps its orientation as yaw, pitch and roll locks at pitch ±90° all the same (a heading that spins, a camera that cannot look past straight up). The lock belongs to the angles, not to the body: in quaternion mode the same plane turns freely through it.";

    this.body.append(convention, modeSet, angles, layout, note, this.buildComparePanel());
    this.keepsArrowKeys(
      this.stage,
      "In quaternion mode, arrow keys turn the plane by 5° about the screen's axes (and dragging turns it); otherwise they turn the view. Shift+arrows (or Shift+drag) always turn the view.",
    );
    this.buildScene();
    if (this.state.compare) this.details.open = true;
  }

  private angleRow(name: AngleName): HTMLElement {
    const id = `${this.widgetId}-${name}`;
    const row = document.createElement("div");
    row.className = `gl-angle gl-angle-${name}`;
    row.style.setProperty("--ring", RING_CSS[name]);

    const label = document.createElement("label");
    label.htmlFor = id;
    label.className = "gl-angle-label";
    const swatch = document.createElement("span");
    swatch.className = "gl-swatch";
    swatch.setAttribute("aria-hidden", "true");
    label.append(swatch, `${capital(name)} ${SYMBOL[name]} `, small(`about ${AXIS_NAME[name]}`));

    const slider = document.createElement("input");
    slider.type = "range";
    slider.id = id;
    slider.min = String(RANGE[name].min);
    slider.max = String(RANGE[name].max);
    slider.step = "1";
    slider.addEventListener("input", () => {
      this.clearFieldError(name);
      this.setValues({ [name]: Number(slider.value) });
    });

    const field = document.createElement("input");
    field.type = "text";
    // No inputmode="decimal": iOS's decimal keypad has no minus sign, and angles go negative.
    field.id = `${id}-typed`;
    field.className = "gl-typed";
    field.spellcheck = false;
    field.autocomplete = "off";
    field.setAttribute("aria-label", `${capital(name)} ${SYMBOL[name]} in degrees, typed`);
    const error = document.createElement("p");
    error.className = "gl-error";
    error.id = `${id}-error`;
    error.setAttribute("aria-live", "polite");
    field.setAttribute("aria-describedby", error.id);
    const commit = (): void => {
      this.typeAngle(name, field.value);
    };
    field.addEventListener("change", commit);
    field.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
      if (e.key === "Escape") {
        // Back to the value the widget holds: the typo goes, nothing else does.
        this.clearFieldError(name);
        field.value = fieldText(this.angles[name]);
      }
    });
    const unit = document.createElement("span");
    unit.className = "gl-unit";
    unit.setAttribute("aria-hidden", "true");
    unit.textContent = "°";

    this.sliders[name] = slider;
    this.fields[name] = field;
    this.fieldErrors[name] = error;
    row.append(label, slider, field, unit, error);
    return row;
  }

  private buildComparePanel(): HTMLElement {
    const id = this.widgetId;
    this.details.className = "gl-compare";
    const summary = document.createElement("summary");
    summary.textContent = "Interpolate from A to B: through the Euler angles, and by slerp";
    this.details.append(summary);
    this.details.addEventListener("toggle", () => {
      if (this.details.open && this.compareView === undefined) this.buildCompareScene();
      if (!this.details.open) this.pause();
      if (this.details.open !== this.state.compare) this.setCompareValues({ compare: this.details.open });
    });

    const controls = document.createElement("div");
    controls.className = "gl-compare-controls";
    const presetLabel = document.createElement("label");
    presetLabel.htmlFor = `${id}-path`;
    presetLabel.textContent = "A and B";
    this.presetSelect.id = `${id}-path`;
    for (const p of PRESET_IDS) {
      const o = document.createElement("option");
      o.value = p;
      o.textContent = PRESETS[p].label;
      this.presetSelect.append(o);
    }
    this.presetSelect.addEventListener("change", () => {
      this.pause();
      if (isPresetId(this.presetSelect.value)) this.setCompareValues({ path: this.presetSelect.value });
    });
    this.playButton.type = "button";
    this.playButton.className = "gl-play";
    this.playButton.addEventListener("click", () => {
      if (this.playing) this.pause();
      else this.play();
    });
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
      this.setCompareValues({ t: Number(this.tInput.value) });
    });
    this.tOut.htmlFor.add(this.tInput.id);
    const tRow = document.createElement("div");
    tRow.className = "gl-t";
    tRow.append(tLabel, this.tInput, this.tOut);
    const presetRow = document.createElement("div");
    presetRow.className = "gl-preset";
    presetRow.append(presetLabel, this.presetSelect);
    controls.append(presetRow, this.playButton, tRow);

    this.compareStage.className = "gl-compare-stage";
    this.compareStage.setAttribute("role", "img");
    this.compareStage.setAttribute(
      "aria-label",
      "Two aeroplanes side by side: on the left interpolated through the Euler angles, on the right by slerp, each with the path of its nose tip",
    );
    for (const [cls, text] of [
      ["gl-caption-euler", "Euler angles, each lerped"],
      ["gl-caption-slerp", "Quaternions: slerp"],
    ] as const) {
      const c = document.createElement("span");
      c.className = `gl-caption ${cls}`;
      c.setAttribute("aria-hidden", "true");
      c.textContent = text;
      this.compareStage.append(c);
    }

    const legend = document.createElement("p");
    legend.className = "gl-compare-legend";
    legend.textContent =
      "Each sphere shows where the nose points. Grey dots: the nose at A and at B; the thick line is this way's path, the faint one the other way's.";

    this.compareReadout.className = "gl-readout gl-compare-readout";
    this.compareReadout.setAttribute("aria-label", "The two interpolations");
    this.details.append(controls, this.compareStage, legend, this.compareReadout);
    return this.details;
  }

  private buildScene(): void {
    const { assembly } = buildRings();
    this.rings = assembly;
    this.view = new SceneView(this.stage, {
      name: "gimbal-lock",
      halfHeight: HALF_HEIGHT,
      label:
        "Three nested rings, yaw outermost, pitch, then roll, carrying an aeroplane; its grey ghost at the reference orientation",
      beforeRender: () => {
        this.place();
      },
    });
    this.view.scene.add(assembly.root);
    // The labels and badge float over the canvas: keep them after it in the stage.
    this.stage.append(...Object.values(this.labels), this.badge);
    this.view.requestRender();
  }

  private buildCompareScene(): void {
    this.compare = buildCompare();
    setPaths(this.compare, this.paths());
    this.compareView = new SceneView(this.compareStage, {
      name: "gimbal-lock-compare",
      halfHeight: COMPARE_HALF_HEIGHT,
      label: "Euler-angle interpolation and slerp, side by side",
      beforeRender: () => {
        this.placeCompare();
      },
    });
    this.compareView.scene.add(this.compare.root);
    this.compareView.requestRender();
  }

  /* ------------------------------------------------------------ drawing (inside a frame) */

  private place(): void {
    const rings = this.rings;
    if (!rings) return;
    const angles = this.angles;
    toThree(this.viewQuat, rings.root.quaternion);
    placeRings(rings, angles);
    showLock(rings, isLocked(angles.pitch) ? "locked" : isNearLock(angles.pitch) ? "near" : "free");
    const { width, height } = this.stageSize;
    if (height === 0) return;
    const s = height / (2 * HALF_HEIGHT);
    const frames = ringFrames(angles);
    for (const name of ANGLE_NAMES) {
      const b = BEAD[name];
      const local = { x: b.x * RADIUS[name], y: b.y * RADIUS[name], z: b.z * RADIUS[name] };
      const p = rotate(this.viewQuat, rotate(frames[name], local));
      this.labels[name].style.transform =
        `translate(${(width / 2 + p.x * s).toFixed(1)}px, ${(height / 2 - p.y * s).toFixed(1)}px)`;
    }
  }

  private placeCompare(): void {
    const c = this.compare;
    if (!c) return;
    if (this.summary && this.summary.id !== this.preset) setPaths(c, this.paths());
    const preset = PRESETS[this.preset];
    placeCompare(c, { euler: eulerAt(preset, this.t), slerp: slerpAt(preset, this.t) });
  }

  /* ------------------------------------------------------------ state → view */

  protected update(): void {
    const angles = this.angles;
    const mode = this.mode;
    if (mode === "quaternion") {
      if (this.qAngles === undefined || !sameAngles(this.qAngles, angles)) {
        this.q = orientation(angles);
        this.qAngles = angles;
      }
    } else {
      this.qAngles = undefined;
      this.lastJump = undefined;
    }
    const locked = isLocked(angles.pitch);
    const near = isNearLock(angles.pitch);
    this.dataset.locked = String(locked);
    this.dataset.nearLock = String(near);
    this.dataset.mode = mode;

    for (const name of ANGLE_NAMES) {
      const slider = this.sliders[name];
      const v = angles[name];
      if (Number(slider.value) !== v) slider.value = String(v);
      slider.setAttribute("aria-valuetext", showDegrees(v));
      const field = this.fields[name];
      if (document.activeElement !== field) field.value = fieldText(v);
    }
    this.modeInputs.euler.checked = mode === "euler";
    this.modeInputs.quaternion.checked = mode === "quaternion";

    const lines = readoutLines(stateOf(angles, mode, this.orientationNow));
    const items = lines.map((l) => {
      const li = document.createElement("li");
      li.dataset.value = l.name;
      li.dataset.exact = l.exact;
      li.textContent = l.text;
      if (l.name === "locked") li.className = locked ? "is-locked" : near ? "is-near" : "";
      return li;
    });
    if (mode === "quaternion" && this.lastJump) {
      const li = document.createElement("li");
      li.dataset.value = "jump";
      li.className = "is-near";
      li.textContent = jumpSentence(this.lastJump);
      items.push(li);
    }
    this.textReadout.replaceChildren(...items);
    this.stage.classList.toggle("is-locked", locked);
    this.stage.classList.toggle("is-near", near);
    this.badge.textContent = locked
      ? mode === "quaternion"
        ? "Euler reading singular"
        : "Gimbal lock"
      : near
        ? "Near gimbal lock"
        : "";
    this.badge.hidden = !locked && !near;
    this.modeNote.textContent =
      mode === "quaternion"
        ? "Quaternion mode: drag the plane (or use the arrow keys on the picture). q turns freely in every direction; the sliders and the rings show toEuler(q), and near pitch ±90° they jump."
        : "Euler mode: each slider turns its ring. Drag the picture to look from elsewhere.";
    this.stage.classList.toggle("is-quaternion", mode === "quaternion");

    this.updateCompare();
    this.view?.requestRender();
  }

  private updateCompare(): void {
    if (this.details.open !== this.state.compare) this.details.open = this.state.compare;
    const t = this.t;
    if (this.presetSelect.value !== this.preset) this.presetSelect.value = this.preset;
    if (Number(this.tInput.value) !== t) this.tInput.value = String(t);
    this.tInput.setAttribute("aria-valuetext", t.toFixed(2));
    this.tOut.textContent = t.toFixed(2);
    this.playButton.textContent = this.playing ? "Pause" : t >= 1 ? "Play again" : "Play";
    this.playButton.setAttribute("aria-pressed", String(this.playing));
    if (!this.details.open) return;
    const preset = PRESETS[this.preset];
    const lines = compareLines(preset, t, this.paths());
    this.compareReadout.replaceChildren(
      ...lines.map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.dataset.exact = l.exact;
        li.textContent = l.text;
        return li;
      }),
    );
    this.compareView?.requestRender();
  }

  protected describe(): string {
    if (this.speakingCompare) return compareSentence(PRESETS[this.preset], this.t);
    return describeState(stateOf(this.angles, this.mode, this.orientationNow));
  }

  /** Sets the comparison's state: the announcement is then about the comparison, not the gimbal. */
  private setCompareValues(values: Readonly<Record<string, number | boolean | string>>): void {
    this.speakingCompare = true;
    try {
      this.setValues(values);
    } finally {
      this.speakingCompare = false;
    }
  }

  /* ------------------------------------------------------------ input */

  private setMode(m: Mode): void {
    if (m === this.mode) return;
    // Into quaternion mode at the orientation the sliders built; out of it, the sliders keep toEuler(q).
    this.q = orientation(this.angles);
    this.qAngles = this.angles;
    this.lastJump = undefined;
    this.setValues({ mode: m });
  }

  private typeAngle(name: AngleName, text: string): void {
    const field = this.fields[name];
    try {
      const n = parseTypedAngle(name, text);
      this.clearFieldError(name);
      this.setValues({ [name]: n });
    } catch (e) {
      // The angle stays as it was: a typo loses nothing.
      const why = e instanceof Error ? e.message : "type a number of degrees";
      this.fieldErrors[name].textContent =
        `Not a ${name}: ${why}. ${capital(name)} is still ${showDegrees(this.angles[name])}.`;
      field.setAttribute("aria-invalid", "true");
    }
  }

  private clearFieldError(name: AngleName): void {
    this.fieldErrors[name].textContent = "";
    this.fields[name].removeAttribute("aria-invalid");
  }

  /** Sets the orientation from a quaternion (quaternion mode): the angles follow toEuler(q). */
  private setQuat(q: Quat): void {
    const before = this.angles;
    const qBefore = this.q;
    const { yaw, pitch, roll } = anglesOf(q);
    const after = { yaw, pitch, roll };
    this.lastJump = ringJump(before, after, qBefore, q) ?? this.lastJump;
    this.q = q;
    this.qAngles = after;
    for (const name of ANGLE_NAMES) this.clearFieldError(name);
    this.setValues(after);
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    if (e.shiftKey || this.mode === "euler") {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 3 * KEY_STEP));
      this.view?.requestRender();
      return;
    }
    this.setQuat(turnSeenThrough(this.viewQuat, keyTurn(e.key, KEY_STEP), this.q));
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const from = this.view.cameraPoint(e.clientX, e.clientY);
    const kind = this.mode === "quaternion" && !e.shiftKey ? "plane" : "view";
    return { pointer: e.pointerId, kind, from, startView: this.viewQuat, startQ: this.q };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const turn = arcballTurn(d.from, this.view.cameraPoint(e.clientX, e.clientY), ARCBALL_RADIUS);
    if (d.kind === "plane") {
      this.setQuat(turnSeenThrough(d.startView, turn, d.startQ));
    } else {
      this.viewQuat = dragView(d.startView, turn);
      this.view.requestRender();
    }
  }

  /* ------------------------------------------------------------ presentation steps */

  /** → walks the pitch towards the lock (0°, 30°, 60°, 80°, 89°, 90°), ← back to the lesson's pitch. */
  override step(direction: 1 | -1): boolean {
    const next = stepPitch(this.angles.pitch, direction, this.lessonPitch);
    if (next === undefined) return false;
    this.clearFieldError("pitch");
    this.setValues({ pitch: next });
    return true;
  }

  /* ------------------------------------------------------------ play */

  private play(): void {
    if (this.playing) return;
    this.playing = true;
    if (this.t >= 1) this.setCompareValues({ t: 0 });
    if (reducedMotion()) {
      // Jumps, not motion: the same path in tenths.
      this.playTimer = setInterval(() => {
        const next = Math.min(1, Math.round((this.t + REDUCED_STEP) * 100) / 100);
        if (next >= 1) this.finish();
        else this.setCompareValues({ t: next });
      }, REDUCED_STEP_MS);
      this.updateCompare();
      return;
    }
    this.lastTick = performance.now();
    const tick = (now: number): void => {
      this.playFrame = undefined;
      if (!this.playing) return;
      const dt = Math.min(100, now - this.lastTick);
      this.lastTick = now;
      const next = this.t + dt / PLAY_MS;
      if (next >= 1) {
        this.finish();
        return;
      }
      this.setCompareValues({ t: Math.round(next * 1000) / 1000 });
      this.playFrame = requestAnimationFrame(tick);
    };
    this.playFrame = requestAnimationFrame(tick);
    this.updateCompare();
  }

  /** The end of a play: t = 1, and nothing scheduled any more, so the idle page draws nothing. */
  private finish(): void {
    this.stopTimers();
    this.playing = false;
    this.setCompareValues({ t: 1 });
  }

  private pause(): void {
    if (!this.playing) return;
    this.stopTimers();
    this.playing = false;
    this.setCompareValues({ t: Math.round(this.t * 100) / 100 });
  }

  private stopTimers(): void {
    if (this.playFrame !== undefined) cancelAnimationFrame(this.playFrame);
    if (this.playTimer !== undefined) clearInterval(this.playTimer);
    this.playFrame = undefined;
    this.playTimer = undefined;
  }
}

function capital(s: string): string {
  return s.charAt(0).toUpperCase() + s.slice(1);
}

function small(text: string): HTMLElement {
  const s = document.createElement("small");
  s.textContent = text;
  return s;
}

function code(text: string): HTMLElement {
  const c = document.createElement("code");
  c.textContent = text;
  return c;
}

/** q = q_Y(ψ) q_X(ϑ) q_Z(φ), with real subscripts (no KaTeX needed for one fixed line). */
function formula(): HTMLElement {
  const f = document.createElement("span");
  f.className = "gl-formula";
  f.append("q = ");
  for (const [axis, symbol] of [
    ["Y", "ψ"],
    ["X", "ϑ"],
    ["Z", "φ"],
  ] as const) {
    const sub = document.createElement("sub");
    sub.textContent = axis;
    f.append("q", sub, `(${symbol})`);
    if (axis !== "Z") f.append("\u2009");
  }
  return f;
}

defineWidget("gimbal-lock", GimbalLock);

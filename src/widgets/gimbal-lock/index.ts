/**
 * <gimbal-lock yaw="30" pitch="20" roll="10">: three nested rings (yaw about Y outermost,
 * pitch about the turned X, roll about the nose innermost) carry the aeroplane, set by
 * sliders or typed angles. At pitch ±90° the yaw and roll rings lie in one plane and turn
 * it about one axis: the widget says so (data-locked, the readout, the rings' halos). In
 * quaternion mode the plane is dragged freely (an arcball on q) and the rings follow
 * toEuler(q), jumping near the lock. A panel plays Euler-angle interpolation and slerp
 * side by side. The controls are built in ./panel, the objects in ./rings and
 * ./compare-scene, the words in ./gimbal and ./interp.
 */
import { WIDGETS, parseAttr } from "../../core/schema";
import type { Quat } from "../../math/quat";
import { angleBetween, rotate } from "../../math/quat";
import { arcballTurn, dragView, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { defineWidget, type KeyHelp, type StepPosition } from "../base";
import { el, onResize } from "../kit/dom";
import { RAD_PER_DEG } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import { gimbalLockKeys, summarizeGimbalLock } from "../kit/summaries/gimbal-lock";
import type { AnglesPanel } from "./panel";
import { MODE_NOTE, NOTE, anglesPanel, conventionLine, modeGroup, readoutItem, ringLabels } from "./panel";
import { Comparison } from "./compare";
import "./gimbal-lock.css";
import { cue, soundSwitch } from "../kit/sound";
import type { AngleName, Angles, Jump, Mode } from "./gimbal";
import {
  ANGLE_NAMES,
  anglesOf,
  canonical,
  describeState,
  fieldText,
  isLocked,
  isNearLock,
  jumpSentence,
  lockReading,
  orientation,
  readoutLines,
  ringFrames,
  pitchStepPosition,
  ringJump,
  stateOf,
  stepPitch,
  turnSeenThrough,
} from "./gimbal";
import type { PresetId } from "./interp";
import { PRESETS, eulerLerp, isPresetId, slerpAt } from "./interp";
import { ARCBALL_RADIUS, HALF_HEIGHT, RADIUS, START_VIEW } from "./layout";
import type { RingAssembly } from "./rings";
import { BEAD, buildRings, placeRings, showLock } from "./rings";

/** One arrow key turns the plane (or the view) by 5°: 18 presses make a quarter turn. */
const KEY_STEP = 5 * RAD_PER_DEG;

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

/** Three falling notes: the gimbal losing a degree of freedom. */
const LOCK_CUE = [880, 660, 440];

class GimbalLock extends SceneWidget<"gimbal-lock", Drag> {
  private rings: RingAssembly | undefined;

  protected override viewQuat: Quat = START_VIEW;
  /** The orientation in quaternion mode, at full precision (the angles in the state are rounded). */
  private q: Quat = orientation({ yaw: 0, pitch: 0, roll: 0 });
  /** The angles last written from `q`: while the state still holds them, `q` is the truth. */
  private qAngles: Angles | undefined;
  private lastJump: Jump | undefined;

  /** True while the comparison's state is being set, so that describe() speaks of it. */
  private speakingCompare = false;

  private readonly stage = el("div", { className: "gl-stage" });
  private readonly labels = ringLabels();
  private readonly badge = el("p", { className: "gl-badge", attrs: { "aria-hidden": "true" } });
  private readonly modeNote = el("p", { className: "gl-mode-note" });
  private readonly textReadout = el("ul", {
    className: "gl-readout gl-state",
    attrs: { "aria-label": "Values" },
  });
  private panel: AnglesPanel | undefined;
  private modes: ReturnType<typeof modeGroup> | undefined;
  private comparison: Comparison | undefined;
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

  /* ------------------------------------------------------------ life cycle */

  protected override leave(): void {
    this.comparison?.pause();
  }

  override reset(): void {
    this.comparison?.pause();
    this.lastJump = undefined;
    this.qAngles = undefined;
    super.reset();
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    const id = this.widgetId;
    this.bar.prepend(soundSwitch(`${id}-sound`, () => undefined));
    this.modes = modeGroup(id, (m) => {
      this.setMode(m);
    });
    this.panel = anglesPanel(
      id,
      {
        slide: (name, v) => {
          this.clearFieldError(name);
          this.setValues({ [name]: v });
        },
        type: (name, v) => {
          this.setValues({ [name]: v });
        },
        current: (name) => this.angles[name],
      },
      (pitch) => {
        this.clearFieldError("pitch");
        this.setValues({ pitch });
      },
    );

    this.takeInput(this.stage, "The gimbal: three rings and the aeroplane they carry");
    this.stage.append(...Object.values(this.labels), this.badge);
    // Cached so that placing the labels inside a frame never reads layout.
    onResize(this.stage, () => {
      this.stageSize = { width: this.stage.clientWidth, height: this.stage.clientHeight };
      this.view?.requestRender();
    });

    const readouts = el("div", { className: "gl-readouts" }, this.textReadout, this.modeNote);
    const layout = el("div", { className: "kit-layout gl-layout" }, this.stage, readouts);
    const note = el("p", { className: "gl-note", text: NOTE });
    this.comparison = new Comparison(id, {
      open: () => this.state.compare,
      preset: () => this.preset,
      t: () => this.t,
      set: (values) => {
        this.speakingCompare = true;
        try {
          this.setValues(values);
        } finally {
          this.speakingCompare = false;
        }
      },
      addScene: (stage, options, build) => {
        this.addScene(stage, options, build);
      },
      view: () => this.viewAt(1),
    });
    const details = this.comparison.panel.details;

    this.body.append(conventionLine(), this.modes.fieldset, this.panel.element, layout, note, details);
    this.keepsArrowKeys(
      this.stage,
      "In quaternion mode, arrow keys turn the plane by 5° about the screen's axes (and dragging turns it); otherwise they turn the view. Shift+arrows (or Shift+drag) always turn the view.",
    );
    this.addScene(
      this.stage,
      {
        name: "gimbal-lock",
        halfHeight: HALF_HEIGHT,
        label:
          "Three nested rings, yaw outermost, pitch, then roll, carrying an aeroplane; its grey ghost at the reference orientation",
        beforeRender: () => {
          this.place();
        },
      },
      (view) => {
        const { assembly } = buildRings();
        this.rings = assembly;
        view.scene.add(assembly.root);
        // The labels and badge float over the canvas: keep them after it in the stage.
        this.stage.append(...Object.values(this.labels), this.badge);
      },
    );
    if (this.state.compare) details.open = true;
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
    // A cue as the rings lock (with the sound on): heard the moment two axes line up.
    if (locked && this.dataset.locked === "false") cue(LOCK_CUE);
    this.dataset.locked = String(locked);
    this.dataset.nearLock = String(near);
    this.dataset.mode = mode;

    for (const name of ANGLE_NAMES) {
      const row = this.panel?.rows[name];
      row?.slider.set(angles[name]);
      row?.typed.show(fieldText(angles[name]));
    }
    this.modes?.set(mode);

    const lines = readoutLines(stateOf(angles, mode, this.orientationNow));
    const items = lines.map((l) =>
      readoutItem(
        l.name,
        l.exact,
        l.text,
        l.name === "locked" ? (locked ? "is-locked" : near ? "is-near" : "") : "",
      ),
    );
    if (mode === "quaternion" && this.lastJump) {
      const li = el("li", { className: "is-near", text: jumpSentence(this.lastJump) });
      li.dataset.value = "jump";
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
    this.modeNote.textContent = MODE_NOTE[mode];
    this.stage.classList.toggle("is-quaternion", mode === "quaternion");

    this.comparison?.update();
    this.view?.requestRender();
  }

  protected describe(): string {
    if (this.speakingCompare && this.comparison) return this.comparison.describe();
    return describeState(stateOf(this.angles, this.mode, this.orientationNow));
  }

  protected override summary(): readonly string[] {
    const angles = this.angles;
    const preset = PRESETS[this.preset];
    const t = this.t;
    return summarizeGimbalLock({
      q: this.orientationNow,
      pitch: angles.pitch,
      locked: isLocked(angles.pitch),
      near: isNearLock(angles.pitch),
      mode: this.mode,
      lock: lockReading(angles),
      compare: this.state.compare
        ? {
            t,
            apart:
              angleBetween(orientation(eulerLerp(preset.a, preset.b, t)), slerpAt(preset, t)) / RAD_PER_DEG,
          }
        : undefined,
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return gimbalLockKeys(this.mode);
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

  private clearFieldError(name: AngleName): void {
    this.panel?.rows[name].typed.clearError();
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

  protected override stageKey(e: KeyboardEvent): void {
    // In Euler mode the angles are set on the sliders: the arrows only turn the view.
    const key = this.arrowKey(e, 3 * KEY_STEP, this.mode === "euler");
    if (key) this.setQuat(turnSeenThrough(this.viewQuat, keyTurn(key, KEY_STEP), this.q));
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const from = this.view.cameraPoint(e.clientX, e.clientY);
    const kind = this.mode === "quaternion" && !e.shiftKey ? "plane" : "view";
    return { pointer: e.pointerId, kind, from, startView: this.viewQuat, startQ: this.q };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    const view = this.view;
    if (!view) return;
    const turn = arcballTurn(d.from, view.cameraPoint(e.clientX, e.clientY), ARCBALL_RADIUS);
    if (d.kind === "plane") {
      this.setQuat(turnSeenThrough(d.startView, turn, d.startQ));
    } else {
      this.viewQuat = dragView(d.startView, turn);
      view.requestRender();
      // What is seen from here changes the summary: said once the drag ends.
      this.changed();
    }
  }

  /* ------------------------------------------------------------ presentation steps */

  /** → walks the pitch towards the lock (0°, 30°, 60°, 80°, 89°, 90°), ← back to the lesson's pitch. */
  override stepPosition(): StepPosition | undefined {
    return pitchStepPosition(this.angles.pitch, this.lessonPitch);
  }

  override step(direction: 1 | -1): boolean {
    const next = stepPitch(this.angles.pitch, direction, this.lessonPitch);
    if (next === undefined) return false;
    this.clearFieldError("pitch");
    this.setValues({ pitch: next });
    return true;
  }

  /** Copy as code: the orientation shown (the angles', or the dragged q). */
  override codeRotations(): readonly { readonly name: string; readonly q: Quat }[] {
    return [{ name: "q", q: this.orientationNow }];
  }
}

defineWidget("gimbal-lock", GimbalLock);

/**
 * <gimbal-lock yaw="30" pitch="20" roll="10">: three nested rings (yaw about Y outermost,
 * pitch about the turned X, roll about the nose innermost) carry the aeroplane, set by
 * sliders or typed angles. At pitch ±90° the yaw and roll rings lie in one plane and turn
 * it about one axis: the widget says so (data-locked, the readout, the rings' halos). In
 * quaternion mode the plane is dragged freely (an arcball on q) and the rings follow
 * toEuler(q), jumping near the lock. A panel plays Euler-angle interpolation and slerp
 * side by side. The controls are built in ./panel, the objects in ./rings and
 * ./compare-scene, the words in ./gimbal and ./interp.
 *
 * The gimbal is the one of the page's convention (the toolbar's switch): its rings nest in
 * the convention's Euler order, and yaw, pitch and roll (the attributes, the URL, the
 * sliders) are the order's first, middle and last angle. The lesson's attributes are the
 * course's angles; a link's are in the convention it was written in; a switch keeps the
 * rotation and reads its angles again in the new order.
 */
import { WIDGETS, parseAttr } from "../../core/schema";
import { currentEntries, formatValue, readWidgetParams } from "../../core/url-state";
import type { Convention } from "../../math/convention";
import { COURSE, sameConvention } from "../../math/convention";
import { activeConvention, onConventionChange, urlConvention } from "../kit/convention";
import type { GimbalWords } from "../kit/summaries/gimbal-lock";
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
import { NOTE, anglesPanel, conventionLine, modeGroup, modeNote, readoutItem, ringLabels } from "./panel";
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
  isCourseGimbal,
  isLocked,
  isNearLock,
  jumpSentence,
  lockReading,
  orientation,
  readoutLines,
  ringFrames,
  pitchStepPosition,
  ringJump,
  sameGimbal,
  stateOf,
  stepPitch,
  turnSeenThrough,
  wordsOf,
} from "./gimbal";
import type { PresetId } from "./interp";
import { PRESETS, eulerLerp, isPresetId, presetIn, slerpAt } from "./interp";
import { ARCBALL_RADIUS, HALF_HEIGHT, RADIUS, START_VIEW } from "./layout";
import type { RingAssembly } from "./rings";
import { beads, buildRings, orientRings, placeRings, showLock } from "./rings";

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

  /** The page's convention, as this widget last drew it. */
  private convention: Convention = COURSE;
  private words: GimbalWords = wordsOf(COURSE);
  private beadDirs = beads(COURSE);
  /**
   * The convention the state's three numbers are written in: the course's while they are
   * the lesson's attributes (at the start, after Reset), a link's own, and the page's once
   * anything has set them. `angles` reads them in the page's convention.
   */
  private statedIn: Convention = COURSE;
  private unsubscribe: (() => void) | undefined;
  private line: HTMLParagraphElement | undefined;

  protected override viewQuat: Quat = START_VIEW;
  /** The orientation in quaternion mode, at full precision (the angles in the state are rounded). */
  private q: Quat = orientation({ yaw: 0, pitch: 0, roll: 0 });
  /** The angles last written from `q`: while the state still holds them, `q` is the truth. */
  private qAngles: Angles | undefined;
  private lastJump: Jump | undefined;

  /** True while the comparison's state is being set, so that describe() speaks of it. */
  private speakingCompare = false;

  private readonly stage = el("div", { className: "gl-stage" });
  private labels = ringLabels();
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
  /** Each ring label's width with its margin, read with the stage's size (never inside a frame). */
  private labelWidths: Record<AngleName, number> = { yaw: 0, pitch: 0, roll: 0 };

  constructor() {
    super("gimbal-lock");
  }

  /* ------------------------------------------------------------ state */

  /** The three angles in the page's convention: first (yaw), middle (pitch) and last (roll) of its order. */
  private get angles(): Angles {
    const raw = { yaw: this.state.yaw, pitch: this.state.pitch, roll: this.state.roll };
    if (sameGimbal(this.statedIn, this.convention)) return canonical(raw, this.convention);
    const { yaw, pitch, roll } = anglesOf(orientation(raw, this.statedIn), this.convention);
    return { yaw, pitch, roll };
  }

  /** The lesson's own angle `name`, as its attribute says (the course's), or the default. */
  private attrAngle(name: AngleName): number {
    const text = this.getAttribute(name);
    if (text === null) return 0;
    try {
      return parseAttr(WIDGETS["gimbal-lock"].attributes[name], text) as number;
    } catch {
      return 0;
    }
  }

  /** The text the base compares a URL value with: the attribute's, or the schema's default. */
  private attrText(name: AngleName): string {
    const spec = WIDGETS["gimbal-lock"].attributes[name];
    const text = this.getAttribute(name);
    if (text === null) return spec.default;
    try {
      parseAttr(spec, text);
      return text;
    } catch {
      return spec.default;
    }
  }

  /**
   * Sets angles in the page's convention (the others kept as they read now): from here the
   * state is in that convention. A link leaves out a value equal to the lesson's text; if all
   * three were left out, a reload would take them for the lesson's own (the course's) angles,
   * so in another order one is written ("20.0" for "20") to say they are not.
   */
  private setAngles(values: Partial<Angles>): void {
    const next = { ...this.angles, ...values };
    this.statedIn = this.convention;
    const texts: Partial<Record<AngleName, string>> = {};
    if (!isCourseGimbal(this.convention)) {
      const spec = WIDGETS["gimbal-lock"].attributes;
      const shown = (n: AngleName): string => formatValue(spec[n], next[n]);
      if (ANGLE_NAMES.every((n) => shown(n) === this.attrText(n))) {
        const t = shown("pitch");
        texts.pitch = t.includes(".") ? `${t}0` : `${t}.0`;
      }
    }
    this.setValues(next, texts);
  }

  private get mode(): Mode {
    return this.state.mode === "quaternion" ? "quaternion" : "euler";
  }

  private get preset(): PresetId {
    const p = this.state.path;
    return isPresetId(p) ? p : "pole";
  }

  /** The pitch (middle angle) of the lesson's own orientation: where stepping back stops. */
  private get lessonPitch(): number {
    const p = this.attrAngle("pitch");
    if (isCourseGimbal(this.convention)) return Math.min(90, Math.max(-90, p));
    const lesson = { yaw: this.attrAngle("yaw"), pitch: p, roll: this.attrAngle("roll") };
    return anglesOf(orientation(lesson), this.convention).pitch;
  }

  private get t(): number {
    return Math.min(1, Math.max(0, this.state.t));
  }

  /** The orientation shown: fromEuler of the angles, or in quaternion mode the dragged q. */
  private get orientationNow(): Quat {
    return this.mode === "quaternion" ? this.q : orientation(this.angles, this.convention);
  }

  /* ------------------------------------------------------------ life cycle */

  protected override leave(): void {
    this.comparison?.pause();
  }

  override reset(): void {
    this.comparison?.pause();
    this.lastJump = undefined;
    this.qAngles = undefined;
    // The lesson's attributes again: the course's angles, read in the page's order.
    this.statedIn = COURSE;
    super.reset();
  }

  override connectedCallback(): void {
    super.connectedCallback();
    this.unsubscribe ??= onConventionChange((c) => {
      this.switchConvention(c);
    });
    // A switch made while the widget was away from the page.
    this.switchConvention(activeConvention());
  }

  override disconnectedCallback(): void {
    this.unsubscribe?.();
    this.unsubscribe = undefined;
    super.disconnectedCallback();
  }

  /**
   * The toolbar's convention changed: the same rotation, its angles read again in the new
   * order (toEulerOrder) and set, so that the fields and the URL follow; the rings are built
   * again in the new order, and every name with them.
   */
  private switchConvention(c: Convention): void {
    if (sameConvention(c, this.convention)) return;
    if (sameGimbal(c, this.convention)) {
      // Only the component order changed: the same angles, q written in the new order.
      this.convention = c;
      this.update();
      return;
    }
    const q = this.orientationNow;
    const { yaw, pitch, roll } = anglesOf(q, c);
    const angles = { yaw, pitch, roll };
    this.convention = c;
    this.words = wordsOf(c);
    this.beadDirs = beads(c);
    this.rebuild();
    this.lastJump = undefined;
    if (this.mode === "quaternion") {
      this.q = q;
      this.qAngles = angles;
    }
    for (const name of ANGLE_NAMES) this.clearFieldError(name);
    this.statedIn = c;
    this.setAngles(angles);
  }

  /** Everything that names the rings or nests them, built again for the convention's order. */
  private rebuild(): void {
    const panel = this.buildPanel();
    if (this.panel) this.panel.element.replaceWith(panel.element);
    this.panel = panel;
    const line = conventionLine(this.convention);
    this.line?.replaceWith(line);
    this.line = line;
    const labels = ringLabels(this.words);
    for (const name of ANGLE_NAMES) this.labels[name].replaceWith(labels[name]);
    this.labels = labels;
    this.measureLabels();
    this.stage.querySelector("canvas")?.setAttribute("aria-label", this.sceneLabel());
    if (this.rings) orientRings(this.rings, this.convention);
  }

  private sceneLabel(): string {
    const w = this.words;
    return w.course
      ? "Three nested rings, yaw outermost, pitch, then roll, carrying an aeroplane; its grey ghost at the reference orientation"
      : `Three nested rings, ${w.label.yaw} outermost, then ${w.label.pitch}, then ${w.label.roll}, carrying an aeroplane; its grey ghost at the reference orientation`;
  }

  private buildPanel(): AnglesPanel {
    return anglesPanel(
      this.widgetId,
      {
        slide: (name, v) => {
          this.clearFieldError(name);
          this.setAngles({ [name]: v });
        },
        type: (name, v) => {
          this.setAngles({ [name]: v });
        },
        current: (name) => this.angles[name],
      },
      (pitch) => {
        this.clearFieldError("pitch");
        this.setAngles({ pitch });
      },
      this.words,
    );
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    const id = this.widgetId;
    this.convention = activeConvention();
    this.words = wordsOf(this.convention);
    this.beadDirs = beads(this.convention);
    this.labels = ringLabels(this.words);
    // A link's angles are in the convention it was written in; the lesson's, the course's.
    const linked = readWidgetParams(currentEntries(), `${id}.`, this.spec).values;
    const fromLink = ANGLE_NAMES.some((n) => linked.has(n));
    this.statedIn = fromLink ? urlConvention() : COURSE;
    this.bar.prepend(soundSwitch(`${id}-sound`, () => undefined));
    this.modes = modeGroup(id, (m) => {
      this.setMode(m);
    });
    this.panel = this.buildPanel();

    this.takeInput(this.stage, "The gimbal: three rings and the aeroplane they carry");
    this.stage.append(...Object.values(this.labels), this.badge);
    // Cached so that placing the labels inside a frame never reads layout.
    onResize(this.stage, () => {
      this.stageSize = { width: this.stage.clientWidth, height: this.stage.clientHeight };
      this.measureLabels();
      this.view?.requestRender();
    });

    const readouts = el("div", { className: "gl-readouts" }, this.textReadout, this.modeNote);
    const layout = el("div", { className: "kit-layout gl-layout" }, this.stage, readouts);
    const note = el("p", { className: "gl-note", text: NOTE });
    this.comparison = new Comparison(id, {
      open: () => this.state.compare,
      preset: () => this.preset,
      t: () => this.t,
      convention: () => this.convention,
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

    this.line = conventionLine(this.convention);
    this.body.append(this.line, this.modes.fieldset, this.panel.element, layout, note, details);
    this.keepsArrowKeys(
      this.stage,
      "In quaternion mode, arrow keys turn the plane by 5° about the screen's axes (and dragging turns it); otherwise they turn the view. Shift+arrows (or Shift+drag) always turn the view.",
    );
    // The label is read when a view is made: after a switch and a return to the page, the new order's.
    const sceneLabel = (): string => this.sceneLabel();
    this.addScene(
      this.stage,
      {
        name: "gimbal-lock",
        halfHeight: HALF_HEIGHT,
        get label() {
          return sceneLabel();
        },
        beforeRender: () => {
          this.place();
        },
      },
      (view) => {
        const { assembly } = buildRings(this.convention);
        this.rings = assembly;
        view.scene.add(assembly.root);
        // The labels and badge float over the canvas: keep them after it in the stage.
        this.stage.append(...Object.values(this.labels), this.badge);
      },
    );
    if (this.state.compare) details.open = true;
    // A link written in another convention: its angles, read in the page's, go back into the link.
    if (fromLink && !sameGimbal(this.statedIn, this.convention)) this.setAngles({});
  }

  /* ------------------------------------------------------------ drawing (inside a frame) */

  /** Another order's names are longer ("y (middle)"): a label near the right edge is kept inside the stage. */
  private measureLabels(): void {
    for (const name of ANGLE_NAMES) this.labelWidths[name] = this.labels[name].offsetWidth + 8;
  }

  private place(): void {
    const rings = this.rings;
    if (!rings) return;
    const angles = this.angles;
    toThree(this.viewQuat, rings.root.quaternion);
    placeRings(rings, angles, this.convention);
    showLock(rings, isLocked(angles.pitch) ? "locked" : isNearLock(angles.pitch) ? "near" : "free");
    const { width, height } = this.stageSize;
    if (height === 0) return;
    const s = height / (2 * HALF_HEIGHT);
    const frames = ringFrames(angles, this.convention);
    for (const name of ANGLE_NAMES) {
      const b = this.beadDirs[name];
      const local = { x: b.x * RADIUS[name], y: b.y * RADIUS[name], z: b.z * RADIUS[name] };
      const p = rotate(this.viewQuat, rotate(frames[name], local));
      const x = Math.min(width / 2 + p.x * s, width - this.labelWidths[name]);
      this.labels[name].style.transform =
        `translate(${x.toFixed(1)}px, ${(height / 2 - p.y * s).toFixed(1)}px)`;
    }
  }

  /* ------------------------------------------------------------ state → view */

  protected update(): void {
    const angles = this.angles;
    const mode = this.mode;
    if (mode === "quaternion") {
      if (this.qAngles === undefined || !sameAngles(this.qAngles, angles)) {
        this.q = orientation(angles, this.convention);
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

    const lines = readoutLines(stateOf(angles, mode, this.orientationNow, this.convention));
    const items = lines.map((l) =>
      readoutItem(
        l.name,
        l.exact,
        l.text,
        l.name === "locked" ? (locked ? "is-locked" : near ? "is-near" : "") : "",
      ),
    );
    if (mode === "quaternion" && this.lastJump) {
      const li = el("li", { className: "is-near", text: jumpSentence(this.lastJump, this.words) });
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
    this.modeNote.textContent = modeNote(mode, this.words);
    this.stage.classList.toggle("is-quaternion", mode === "quaternion");

    this.comparison?.update();
    this.view?.requestRender();
  }

  protected describe(): string {
    if (this.speakingCompare && this.comparison) return this.comparison.describe();
    return describeState(stateOf(this.angles, this.mode, this.orientationNow, this.convention));
  }

  protected override summary(): readonly string[] {
    const angles = this.angles;
    const preset = presetIn(PRESETS[this.preset], this.convention);
    const t = this.t;
    return summarizeGimbalLock({
      q: this.orientationNow,
      pitch: angles.pitch,
      locked: isLocked(angles.pitch),
      near: isNearLock(angles.pitch),
      mode: this.mode,
      lock: lockReading(angles, this.convention),
      compare: this.state.compare
        ? {
            t,
            apart:
              angleBetween(
                orientation(eulerLerp(preset.a, preset.b, t), this.convention),
                slerpAt(preset, t, this.convention),
              ) / RAD_PER_DEG,
          }
        : undefined,
      view: this.viewQuat,
      words: this.words,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return gimbalLockKeys(this.mode);
  }

  /* ------------------------------------------------------------ input */

  private setMode(m: Mode): void {
    if (m === this.mode) return;
    // Into quaternion mode at the orientation the sliders built; out of it, the sliders keep toEuler(q).
    this.q = orientation(this.angles, this.convention);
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
    const { yaw, pitch, roll } = anglesOf(q, this.convention);
    const after = { yaw, pitch, roll };
    this.lastJump = ringJump(before, after, qBefore, q) ?? this.lastJump;
    this.q = q;
    this.qAngles = after;
    for (const name of ANGLE_NAMES) this.clearFieldError(name);
    this.setAngles(after);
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
    this.setAngles({ pitch: next });
    return true;
  }

  /** Copy as code: the orientation shown (the angles', or the dragged q). */
  override codeRotations(): readonly { readonly name: string; readonly q: Quat }[] {
    return [{ name: "q", q: this.orientationNow }];
  }
}

defineWidget("gimbal-lock", GimbalLock);

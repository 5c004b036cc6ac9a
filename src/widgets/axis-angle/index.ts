/**
 * <axis-angle axis="0,0,1" angle="90">: q = (cos θ/2, sin θ/2 · r̂), a modified axis-angle.
 * The axis is dragged on a sphere (or turned with the arrow keys), the angle set on a
 * slider; the aeroplane turns about the drawn axis, an arc shows θ, and the readouts give
 * q and its matrix. Dragging away from the axis turns the view (an arcball).
 */
import "./axis-angle.css";
import type { Quat } from "../../math/quat";
import { rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { parseAxisIn } from "../kit/convention";
import { arcballTurn, dragView, keyTurn, turnInView, worldDirectionAt } from "../../scene/arcball";
import type { KeyHelp, StepPosition } from "../base";
import { defineWidget } from "../base";
import type { CodeRotation } from "../kit/code";
import { field, range } from "../kit/controls";
import { button, el } from "../kit/dom";
import { RAD_PER_DEG, showAngle, spacedList } from "../kit/format";
import { Motion, playButton } from "../kit/motion";
import { SceneWidget } from "../kit/scene-widget";
import { AXIS_ANGLE_KEYS, summarizeAxisAngle } from "../kit/summaries/axis-angle";
import { LiveTex } from "../live-tex";
import { COVER_MAX, coverSentence, coverStep, coverStepPosition } from "./cover";
import { coverView } from "./cover-view";
import type { CoverView } from "./cover-view";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "./layout";
import { describeState, readoutLines, readoutTex, roundAxis, shownIn, stateOf } from "./readout";
import { AxisAngleScene } from "./scene";

/** A press this close to the axis tip (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.35;
/** One arrow key turns the axis by this much: 5°, so 18 presses make a quarter turn. */
const KEY_STEP = 5 * RAD_PER_DEG;
/** The 0→720° turn of the double-cover demo takes this long: a turn of the plane in 6 s. */
const SWEEP_MS = 12_000;
/** With reduced motion, the turn jumps by 90° this often instead. */
const REDUCED_STEP_MS = 900;

interface Drag {
  readonly pointer: number;
  readonly kind: "axis" | "view";
  readonly from: { x: number; y: number };
  readonly start: Quat;
}

class AxisAngle extends SceneWidget<"axis-angle", Drag> {
  private readonly stage = el("div", { className: "aa-stage kit-stage scene-stage" });
  private readonly tex = el("div", { className: "aa-tex", attrs: { "aria-hidden": "true" } });
  // The same values in words; the typeset formula beside it is for the eye.
  private readonly textReadout = el("ul", {
    className: "aa-text kit-values visually-hidden",
    attrs: { "aria-label": "Values" },
  });
  private liveTex: LiveTex | undefined;
  private angleRange: ReturnType<typeof range> | undefined;
  private axisField: ReturnType<typeof field> | undefined;
  private cover: CoverView | undefined;
  private objects: AxisAngleScene | undefined;
  protected override viewQuat: Quat = START_VIEW;

  private readonly motion = new Motion({
    advance: (dt) => {
      const angle = Math.min(COVER_MAX, this.state.angle + (COVER_MAX * dt) / SWEEP_MS);
      this.setValues({ angle: Math.round(angle * 10) / 10 });
      return angle < COVER_MAX;
    },
    // Jumps, not motion: the same stops as the clicker's.
    jump: () => {
      const next = coverStep(this.state.angle, 1);
      if (next !== undefined) this.setValues({ angle: next });
      return next !== undefined;
    },
    jumpMs: REDUCED_STEP_MS,
    start: () => {
      if (this.state.angle < 0 || this.state.angle >= COVER_MAX) this.setValues({ angle: 0 });
    },
    changed: (playing) => {
      // Whole degrees once it stops: a shared link should not say θ = 123.4.
      if (playing) this.update();
      else this.setValues({ angle: Math.round(this.state.angle) });
    },
  });

  private readonly input = this.takeInput(this.stage, "The axis on its sphere and the aeroplane it turns");

  constructor() {
    super("axis-angle");
  }

  protected setup(): void {
    const current = (): ReturnType<typeof stateOf> => stateOf(this.state.axis, this.state.angle);
    this.liveTex = new LiveTex(this.tex, this, () => ({
      tex: readoutTex(shownIn(current()), current().q),
      text: readoutLines(shownIn(current()), current().q)
        .map((l) => l.text)
        .join("; "),
    }));
    const id = this.widgetId;
    this.angleRange = range({
      id: `${id}-angle`,
      label: "Angle θ",
      className: "aa-angle",
      outputClass: "aa-angle-out",
      min: -360,
      max: 720,
      step: 1,
      show: showAngle,
      onInput: (angle) => {
        this.motion.pause();
        this.setValues({ angle });
      },
    });
    this.axisField = field({
      id: `${id}-axis`,
      label: "Axis x, y, z",
      className: "aa-axis",
      errorClass: "aa-error",
      parse: (text) => {
        const v = parseAxisIn(text);
        if (V.lengthSq(v) === 0)
          throw new RangeError("the zero vector has no direction: give a non-zero vector");
        return v;
      },
      commit: (axis, text) => {
        this.setValues({ axis }, { axis: text });
      },
      // The previous axis stays: a typo loses nothing.
      refused: (reason) => `Not an axis: ${reason}. The axis is still ${this.text("axis")}.`,
      fallbackReason: "give three numbers x, y, z",
    });
    const preset = button("90° about z", "aa-preset", () => {
      this.motion.pause();
      this.setValues({ axis: V.Z_AXIS, angle: 90 });
    });
    const controls = el(
      "div",
      { className: "aa-controls kit-controls" },
      this.angleRange.row,
      this.axisField.row,
      preset,
    );
    const readouts = el("div", { className: "aa-readouts" }, this.tex, this.textReadout);
    this.body.append(controls, el("div", { className: "aa-layout kit-layout" }, this.stage, readouts));
    if (this.state.sweep) {
      const play = playButton(this.motion, {
        className: "aa-cover-play",
        play: "Turn 0° → 720°",
        playReduced: "Turn 0° → 720° (in 90° steps)",
      });
      this.cover = coverView(play);
      this.body.append(this.cover.box);
    }
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the axis by 5° about the screen's axes; Shift+arrows turn the view. Drag the axis's tip to move it, drag elsewhere to turn the view.",
    );
    this.addScene(
      this.stage,
      {
        name: "axis-angle",
        halfHeight: HALF_HEIGHT,
        label: "An aeroplane turned about the drawn axis, its grey ghost at the reference orientation",
        beforeRender: () => {
          this.objects?.place(this.viewQuat, current());
        },
      },
      (view) => {
        this.objects = new AxisAngleScene();
        view.scene.add(this.objects.world);
      },
    );
  }

  protected update(): void {
    const s = stateOf(this.state.axis, this.state.angle);
    this.angleRange?.set(s.angle);
    this.axisField?.show(spacedList(this.text("axis")));
    this.textReadout.replaceChildren(
      ...readoutLines(shownIn(s), s.q).map((l) =>
        el("li", { text: l.text, attrs: { "data-value": l.name } }),
      ),
    );
    this.cover?.show(s.angle);
    this.liveTex?.update(this.input.drag !== undefined || this.motion.playing);
    this.requestRender();
  }

  protected describe(): string {
    const s = stateOf(this.state.axis, this.state.angle);
    const said = describeState(shownIn(s), s.q);
    return this.cover ? `${said} ${coverSentence(this.state.angle)}` : said;
  }

  protected override summary(): readonly string[] {
    return summarizeAxisAngle({
      axis: this.state.axis,
      angle: this.state.angle,
      view: this.viewQuat,
      cover: this.cover ? coverSentence(Math.round(this.state.angle)) : undefined,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return AXIS_ANGLE_KEYS;
  }

  private setAxis(v: Vec3): void {
    const a = roundAxis(V.normalize(v));
    if (V.lengthSq(a) === 0) return;
    this.setValues({ axis: a });
  }

  protected override stageKey(e: KeyboardEvent): void {
    const key = this.arrowKey(e, 3 * KEY_STEP);
    if (key) this.setAxis(turnInView(this.viewQuat, keyTurn(key, KEY_STEP), V.normalize(this.state.axis)));
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    const view = this.view;
    if (!view?.drawing) return undefined;
    const p = view.cameraPoint(e.clientX, e.clientY);
    const tip = rotate(this.viewQuat, V.scale(V.normalize(this.state.axis), SPHERE));
    const nearTip = Math.hypot(tip.x - p.x, tip.y - p.y) < GRAB && tip.z >= -0.2;
    return { pointer: e.pointerId, kind: nearTip ? "axis" : "view", from: p, start: this.viewQuat };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    const view = this.view;
    if (!view) return;
    const p = view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "axis") {
      this.setAxis(worldDirectionAt(this.viewQuat, p.x, p.y, SPHERE));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, SPHERE));
      this.requestRender();
      // What is seen from here changes the summary: said once the drag ends.
      this.changed();
    }
  }

  override stepPosition(): StepPosition | undefined {
    return this.cover ? coverStepPosition(this.state.angle) : undefined;
  }

  override step(direction: 1 | -1): boolean {
    if (!this.cover) return false;
    const next = coverStep(this.state.angle, direction);
    if (next === undefined) return false;
    this.motion.pause();
    this.setValues({ angle: next });
    return true;
  }

  protected override leave(): void {
    this.motion.pause();
  }

  override reset(): void {
    this.motion.pause();
    super.reset();
  }

  /** Copy as code: the rotation shown, θ about the axis. */
  override codeRotations(): readonly CodeRotation[] {
    return [{ name: "q", q: stateOf(this.state.axis, this.state.angle).q }];
  }
}

defineWidget("axis-angle", AxisAngle);

/**
 * <rotate-vector q="(√2/2, 0, 0, √2/2)" p="1,0,0">: p′ = q p q⁻¹, p taken as the pure
 * quaternion (0, p). The vector p is dragged on its sphere (or turned with the arrow keys);
 * p′, the axis of q and the arc from p to p′ follow. A stepper shows the two products one
 * at a time, with the w of each marked: q p has w ≠ 0 unless p is perpendicular to the
 * axis (the slides' "into the 4th dimension"), and (q p) q⁻¹ comes back to w = 0. For a
 * non-unit q the slides' q p q* is drawn too, |q|² times longer.
 *
 * This file wires the state to the view: panel.ts builds the controls, scene.ts the
 * picture, labels.ts the names over it, readout.ts says it all in words and TeX.
 */
// The kit's rules first: this widget's own, later in the cascade, override them.
import "../kit/kit.css";
import "./rotate-vector.css";
import type { Quat } from "../../math/quat";
import { parseQuat, parseVec3 } from "../../math/parse";
import type { Axes } from "../../math/convention";
import { quatToAxes, vecToAxes } from "../../math/convention";
import { activeConvention } from "../kit/convention";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { arcballTurn, dragView, keyTurn, turnInView, worldDirectionAt } from "../../scene/arcball";
import type { SceneView } from "../../scene/view";
import { notify } from "../../core/notice";
import { WIDGETS } from "../../core/schema";
import { defineWidget, type KeyHelp, type StepPosition } from "../base";
import type { CodeRotation } from "../kit/code";
import type { Field } from "../kit/controls";
import { el, onResize } from "../kit/dom";
import { RAD_PER_DEG } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import { ROTATE_VECTOR_KEYS, summarizeRotateVector } from "../kit/summaries/rotate-vector";
import { LiveTex } from "../live-tex";
import { Labels } from "./labels";
import { FIT, HALF_HEIGHT, START_VIEW, cameraOf, sceneScale, sphereRadius } from "./layout";
import type { Readouts, Typed } from "./panel";
import { presetButton, readouts, stepButtons, typedField } from "./panel";
import type { RotateVectorState, Step } from "./readout";
import {
  compareText,
  describeState,
  nextStep,
  isZeroW,
  rotated,
  stepShownPosition,
  parseUsableQuat,
  parseUsableVec,
  quatProblem,
  readoutLines,
  roundVec,
  showScale,
  stateOf,
  stepNote,
  stepReadout,
  vectorProblem,
} from "./readout";
import { RotateVectorScene, watchTheme } from "./scene";

/** A press this close to the tip of p (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.3;
/** One arrow key turns p by this much: 5°, so 18 presses make a quarter turn. */
const KEY_STEP = 5 * RAD_PER_DEG;

/** What a drag on the stage remembers. */
type Drag = {
  pointer: number;
  kind: "p" | "view";
  from: { x: number; y: number };
  start: Quat;
  radius: number;
  scale: number;
};

class RotateVector extends SceneWidget<"rotate-vector", Drag> {
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = el("div", { className: "kit-stage rv-stage scene-stage" });
  private readonly labels = new Labels();
  private scene: RotateVectorScene | undefined;
  private fields: Readonly<Record<Typed, Field>> | undefined;
  private stepButtons: ReadonlyMap<Step, HTMLButtonElement> = new Map();
  private out: Readouts | undefined;
  private liveTex: LiveTex | undefined;

  private stepShown: Step = 0;
  protected override viewQuat: Quat = START_VIEW;
  private readonly input = this.takeInput(this.stage, "The vector p, its image p′ and the axis of q, in 3D");
  private stageSize = { width: 0, height: 0 };
  /** The objects need placing again: the state or the step changed since the last frame. */
  private sceneDirty = true;
  private cached: { q: Quat; p: Vec3; state: RotateVectorState } | undefined;

  constructor() {
    super("rotate-vector");
  }

  /** The state as computed by src/math, recomputed only when q or p changed. */
  private get s(): RotateVectorState {
    // A q or p that cannot be used is replaced in setup(); until then the identity stands in.
    const rawQ = this.state.q;
    const rawP = this.state.p;
    if (this.cached?.q !== rawQ || this.cached.p !== rawP) {
      const q = quatProblem(rawQ) === undefined ? rawQ : { w: 1, x: 0, y: 0, z: 0 };
      const p = vectorProblem(rawP) === undefined ? rawP : V.ZERO;
      this.cached = { q: rawQ, p: rawP, state: stateOf(q, p) };
    }
    return this.cached.state;
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    const steps = stepButtons((step) => {
      this.showStep(step);
    });
    this.stepButtons = steps.buttons;
    const out = readouts(this.s, steps.group);
    this.out = out;
    this.liveTex = new LiveTex(out.tex, this, () => stepReadout(this.shown, this.stepShown));

    const shown = (name: Typed) => (): string => this.shownText(name);
    // The same text again changes nothing: the URL and the announcement stay as they are.
    const q = typedField(this.widgetId, "q", parseUsableQuat, shown("q"), (v, text) => {
      if (text !== this.text("q")) this.setValues({ q: v }, { q: text });
    });
    const p = typedField(this.widgetId, "p", parseUsableVec, shown("p"), (v, text) => {
      if (text !== this.text("p")) this.setValues({ p: v }, { p: text });
    });
    p.row.insertBefore(
      presetButton(() => {
        p.clearError();
        this.setValues({ p: V.vec3(1, 0, 1) });
      }),
      p.error,
    );
    this.fields = { q, p };
    const controls = el("div", { className: "kit-controls rv-controls" }, q.row, p.row);

    // Cached so that placing the labels inside a frame never reads layout.
    onResize(this.stage, () => {
      this.stageSize = { width: this.stage.clientWidth, height: this.stage.clientHeight };
      this.view?.requestRender();
    });

    const layout = el("div", { className: "kit-layout rv-layout" }, this.stage, out.column);
    this.body.append(controls, layout);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn p by 5° about the screen's axes; Shift+arrows turn the view. Drag the tip of p to move it, drag elsewhere to turn the view.",
    );
    let stopWatching: (() => void) | undefined;
    this.addScene(
      this.stage,
      {
        name: "rotate-vector",
        halfHeight: HALF_HEIGHT,
        label: "The vector p, its image p′ = q p q⁻¹ and the axis of q, with an arc from p to p′",
        beforeRender: () => {
          this.place();
        },
        // The labels name what the picture shows: without one (no WebGL, a lost context) they go too.
        onDrawingChange: (drawing) => {
          this.labels.layer.hidden = !drawing;
        },
      },
      (view) => {
        this.build(view);
        stopWatching?.();
        stopWatching = watchTheme(() => {
          this.scene?.colour(this);
          this.view?.requestRender();
        });
      },
      () => {
        stopWatching?.();
        stopWatching = undefined;
      },
    );
    this.replaceUnusable();
  }

  /** A new picture for `view`: disposal freed the materials of the last one. */
  private build(view: SceneView): void {
    const scene = new RotateVectorScene();
    this.scene = scene;
    // After the canvas: the labels lie over it.
    this.stage.append(this.labels.layer);
    this.labels.layer.hidden = !view.drawing;
    view.scene.add(scene.world);
    scene.colour(this);
    this.sceneDirty = true;
  }

  /** A q or p from the URL or the attributes that parses but cannot be used: say so, and use a good one. */
  private replaceUnusable(): void {
    const qProblem = quatProblem(this.state.q);
    const pProblem = vectorProblem(this.state.p);
    if (qProblem === undefined && pProblem === undefined) return;
    const values: { q?: Quat; p?: Vec3 } = {};
    const texts: { q?: string; p?: string } = {};
    if (qProblem !== undefined) {
      const text = this.usableText("q");
      values.q = parseQuat(text);
      texts.q = text;
      notify(
        `${this.spec.title}: q = ${this.text("q").slice(0, 40)} cannot be used (${qProblem}); using ${text}.`,
      );
    }
    if (pProblem !== undefined) {
      const text = this.usableText("p");
      values.p = parseVec3(text);
      texts.p = text;
      notify(
        `${this.spec.title}: p = ${this.text("p").slice(0, 40)} cannot be used (${pProblem}); using ${text}.`,
      );
    }
    this.setValues(values, texts);
  }

  /** The lesson's own value when it is usable, else the schema's default. */
  private usableText(name: Typed): string {
    const own = this.getAttribute(name);
    if (own !== null) {
      try {
        if (name === "q") parseUsableQuat(own);
        else parseUsableVec(own);
        return own;
      } catch {
        // The build checks the attributes; a bad one falls back on the default below.
      }
    }
    return WIDGETS["rotate-vector"].attributes[name].default;
  }

  /* ------------------------------------------------------------ drawing */

  /** Moves the objects to the current state: runs inside a frame, only when one is drawn. */
  private place(): void {
    const scene = this.scene;
    if (!scene) return;
    const s = this.s;
    const k = sceneScale(s);
    scene.turn(this.viewQuat);
    if (this.sceneDirty) {
      this.sceneDirty = false;
      scene.place(s, k, this.stepShown === 1);
    }
    const { width, height } = this.stageSize;
    this.labels.place(s, k, this.viewQuat, scene.shown, width, height);
  }

  /* ------------------------------------------------------------ state */

  /**
   * The state as the active convention computes it: q and p in its axes, then the same two
   * products. The numbers of each step are what a student of that engine would get, where
   * converting the course's products one by one would not be (a pure quaternion (0, p) turns
   * as a vector under a mirror, q as an axis).
   */
  private get shown(): RotateVectorState {
    const { axes } = activeConvention();
    if (axes === "course") return this.s;
    if (this.shownCache?.s !== this.s || this.shownCache.axes !== axes) {
      const s = this.s;
      this.shownCache = { s, axes, shown: stateOf(quatToAxes(s.q, axes), vecToAxes(s.p, axes)) };
    }
    return this.shownCache.shown;
  }

  private shownCache: { s: RotateVectorState; axes: Axes; shown: RotateVectorState } | undefined;

  protected update(): void {
    const s = this.shown;
    if (this.fields) for (const name of ["q", "p"] as const) this.fields[name].show(this.shownText(name));
    const out = this.out;
    if (out) {
      for (const line of readoutLines(s)) {
        const li = out.lines.get(line.name);
        if (li && li.textContent !== line.text) li.textContent = line.text;
      }
      out.note.textContent = stepNote(s, this.stepShown);
      out.compare.textContent = compareText(s);
      out.compare.classList.toggle("is-scaling", !s.unit);
    }
    for (const [step, b] of this.stepButtons) b.setAttribute("aria-pressed", String(step === this.stepShown));
    this.labels.name(this.s.unit, showScale(this.s.normSq));
    this.liveTex?.update(this.input.drag !== undefined);
    this.sceneDirty = true;
    this.requestRender();
  }

  protected describe(): string {
    return describeState(this.shown, this.stepShown);
  }

  protected override summary(): readonly string[] {
    const s = this.s;
    return summarizeRotateVector({
      p: s.p,
      rotated: rotated(s),
      axis: s.axis,
      angle: s.angle / RAD_PER_DEG,
      unit: s.unit,
      scale: showScale(s.normSq),
      step: this.stepShown,
      middlePure: isZeroW(s, s.qp.w),
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return ROTATE_VECTOR_KEYS;
  }

  override stepPosition(): StepPosition {
    return stepShownPosition(this.stepShown);
  }

  override step(direction: 1 | -1): boolean {
    const next = nextStep(this.stepShown, direction);
    if (next === undefined) return false;
    this.showStep(next);
    return true;
  }

  private showStep(step: Step): void {
    this.stepShown = step;
    this.update();
    // The step's sentence of the summary is what changed: said once it settles (N gives the numbers).
    this.changed();
  }

  override reset(): void {
    this.stepShown = 0;
    this.fields?.q.clearError();
    this.fields?.p.clearError();
    super.reset();
  }

  /** The value as typed or linked, spaced after its commas: "1, 0, 0". */
  private shownText(name: Typed): string {
    return this.text(name).replace(/,\s*/gu, ", ");
  }

  /* ------------------------------------------------------------ input */

  private setP(v: Vec3): void {
    this.fields?.p.clearError();
    this.setValues({ p: roundVec(v) });
  }

  protected override stageEnd(): void {
    this.classList.remove("is-dragging");
    // The last typesetting of a drag may have been held back: the readout ends exact.
    this.liveTex?.update(false);
  }

  protected override stageKey(e: KeyboardEvent): void {
    const key = this.arrowKey(e, 3 * KEY_STEP);
    if (!key) return;
    const p = this.s.p;
    if (V.lengthSq(p) === 0) {
      this.announce("p is the zero vector: it has no direction to turn. Type a p first.");
      return;
    }
    this.setP(turnInView(this.viewQuat, keyTurn(key, KEY_STEP), p));
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const s = this.s;
    const k = sceneScale(s);
    const radius = sphereRadius(s.p);
    const at = this.view.cameraPoint(e.clientX, e.clientY);
    const tip = cameraOf(this.viewQuat, k, s.p);
    // A tip far behind the sphere is hidden by its front: turn the view to bring it round.
    const nearTip = Math.hypot(tip.x - at.x, tip.y - at.y) < GRAB && tip.z >= -0.25 * radius * k;
    if (nearTip) this.classList.add("is-dragging");
    return {
      pointer: e.pointerId,
      kind: nearTip ? "p" : "view",
      from: at,
      start: this.viewQuat,
      radius,
      scale: k,
    };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const at = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "p") {
      // On the sphere of p's own length: dragging turns p, it never stretches it.
      const dir = worldDirectionAt(this.viewQuat, at.x / d.scale, at.y / d.scale, d.radius);
      this.setP(V.scale(dir, d.radius));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, at, FIT));
      this.view.requestRender();
      // What is seen from here changes the summary: said once the drag ends.
      this.changed();
    }
  }

  /** Copy as code: the rotation q p q⁻¹ performs, which is that of q/|q| (none for q = 0). */
  override codeRotations(): readonly CodeRotation[] {
    const q = this.s.q;
    const n = Math.hypot(q.w, q.x, q.y, q.z);
    if (!(n > 0) || !Number.isFinite(n)) return [];
    // A unit q as typed, not divided by a norm of 1 ± ε, which would change its last digit.
    if (Math.abs(n - 1) <= 4 * Number.EPSILON) return [{ name: "q", q }];
    return [{ name: "q", q: { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n } }];
  }
}

defineWidget("rotate-vector", RotateVector);

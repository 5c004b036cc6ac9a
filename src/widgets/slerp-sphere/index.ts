/**
 * <slerp-sphere p="…" q="…" t="0.5" shortest>: lesson 7's four interpolations between two
 * orientations, seen twice. In 3D, the path of the aeroplane's nose as each method's
 * quaternion turns it, with ticks at every 0.1 of t: four small views side by side, or one
 * with the four overlaid. On the quaternion circle (the plane through p and q in 4D), where
 * lerp cuts across and the others go round. The short-way test picks q or −q; both ways are
 * drawn. One WebGL context draws all four views (viewports), since a page holds three of
 * these widgets. The math is src/math (interpolate, interp-series) through ./readout,
 * ./paths and ./circle; the controls are ./panel, the 3D objects ./scene.
 */
import "./slerp-sphere.css";
import { OrthographicCamera } from "three";
import type { Quat } from "../../math/quat";
import { IDENTITY, conj, mul, neg, norm, normalize, rotate } from "../../math/quat";
import { Z_AXIS } from "../../math/vec3";
import { parseQuat } from "../../math/parse";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { defineWidget, type KeyHelp, type StepPosition } from "../base";
import type { CodeRotation } from "../kit/code";
import { el } from "../kit/dom";
import { RAD_PER_DEG, showNumber, spacedList } from "../kit/format";
import { showQuatIn } from "../kit/convention";
import { Motion } from "../kit/motion";
import { Voice, soundSwitch } from "../kit/sound";
import { speedRatio } from "../../math/interp-speed";
import { SceneWidget } from "../kit/scene-widget";
import { SLERP_SPHERE_KEYS, summarizeSlerpSphere } from "../kit/summaries/slerp-sphere";
import { circleFigure } from "./circle";
import type { Cell, ViewMode } from "./layout";
import {
  ARCBALL_RADIUS,
  START_VIEW,
  cellAt,
  cellPoint,
  cells,
  halfHeight,
  nextStop,
  tStepPosition,
} from "./layout";
import type { DragTarget, Panel, QName } from "./panel";
import { buildPanel, showLabels } from "./panel";
import type { Rotation } from "./paths";
import type { SlerpState } from "./readout";
import {
  choiceSentence,
  circleDescription,
  describeState,
  quatText,
  readoutLines,
  rotationSentence,
  stateOf,
  unitOrUndefined,
} from "./readout";
import { buildSlerpScene, drawCells, orientTicks, placeScene, type SlerpScene } from "./scene";

/** slerp's note while playing: nlerp's moves about it as its speed does. */
const BASE_HZ = 330;
/**
 * The note for a speed ratio: the cube of it, because nlerp's speed strays from slerp's by
 * only 4 to 8% on the lesson's quarter turn, under a semitone and a half; cubed, it is a
 * clear rise in the middle. Monotonic, so faster is always higher.
 */
function pitchOf(ratio: number): number {
  return BASE_HZ * ratio ** 3;
}

/** t from 0 to 1 when played: slow enough to watch the ticks go by. */
const PLAY_MS = 4000;
/** With reduced motion, Play jumps from stop to stop this often instead. */
const REDUCED_STEP_MS = 900;
/** One arrow key turns the view (or p, or q) by this much; with Shift, three times as much. */
const KEY_STEP = 5 * RAD_PER_DEG;

interface Drag {
  readonly pointer: number;
  readonly cell: Cell;
  readonly from: { x: number; y: number };
  readonly view: Quat;
  readonly target: DragTarget;
  readonly start: Quat;
}

class SlerpSphere extends SceneWidget<"slerp-sphere", Drag> {
  private scene: SlerpScene | undefined;
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0.1, 50);
  private panel: Panel | undefined;
  private readonly motion = new Motion({
    advance: (dt) => {
      const t = Math.min(1, this.state.t + dt / PLAY_MS);
      // Thousandths: a shared link should not say t = 0.4372918.
      this.setValues({ t: Math.round(t * 1000) / 1000 });
      return t < 1;
    },
    // Jumps, not motion: the same stops as the clicker's.
    jump: () => {
      const next = nextStop(this.state.t, 1);
      if (next === undefined) return false;
      this.setValues({ t: next });
      return next < 1;
    },
    jumpMs: REDUCED_STEP_MS,
    start: () => {
      if (this.state.t >= 1) this.setValues({ t: 0 });
    },
    changed: (playing) => {
      // Hundredths once it stops, as the slider has them.
      if (!playing) this.setValues({ t: Math.round(this.state.t * 100) / 100 });
      this.panel?.play.refresh();
      this.sound();
    },
  });
  /** slerp's steady note on the left, nlerp's (lerp's: the same orientations) on the right. */
  private readonly voices = { slerp: new Voice(-0.7), nlerp: new Voice(0.7) };
  private dragTarget: DragTarget = "view";
  protected override viewQuat: Quat = START_VIEW;
  private sceneDirty = true;
  private shown: SlerpState | undefined;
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

  /* ------------------------------------------------------------------ building */

  protected setup(): void {
    const panel = buildPanel({
      id: this.widgetId,
      motion: this.motion,
      view: (mode) => {
        this.setValues({ view: mode });
      },
      rotate: (rotation) => {
        this.setValues({ rotate: rotation });
      },
      drag: (target) => {
        this.dragTarget = target;
      },
      shortest: (on) => {
        this.setValues({ shortest: on });
      },
      t: (t) => {
        this.motion.pause();
        this.setValues({ t });
      },
      typed: (name, q, text) => {
        this.typed(name, q, text);
      },
      kept: (name) => `${name} is still ${showQuatIn(this.unit(name))}.`,
      negate: () => {
        const q = this.state.q;
        this.setValues({ q: neg(q) }, { q: quatText(neg(q)) });
      },
      preset: (pr) => {
        this.motion.pause();
        this.clearMessages();
        // The presets are written in the course's convention; the fields show them in the active one.
        const p = parseQuat(pr.p);
        const q = parseQuat(pr.q);
        this.setValues({ p, q }, { p: quatText(p), q: quatText(q) });
      },
    });
    this.panel = panel;
    this.takeInput(
      panel.stage,
      "The path of the aeroplane's nose for lerp, nlerp, slerp and fast slerp, on the unit sphere",
    );
    this.body.append(...panel.nodes);
    this.bar.prepend(
      soundSwitch(`${this.widgetId}-sound`, () => {
        this.sound();
      }),
    );
    this.keepsArrowKeys(
      panel.stage,
      "Arrow keys turn the view (or p, or q, as chosen under “Dragging turns”) by 5°, with Shift by 15°; so does dragging in any of the views.",
    );
    this.addScene(
      panel.stage,
      {
        name: "slerp-sphere",
        halfHeight: halfHeight(this.mode),
        label:
          "Four views of the unit sphere: the path of the aeroplane's nose from p to q for lerp, nlerp, slerp and fast slerp, with ticks at equal steps of t",
        beforeRender: () => {
          this.place();
        },
        draw: (renderer, width, height) => {
          const view = this.view;
          if (view && this.scene)
            drawCells(renderer, view.scene, this.scene, this.camera, this.mode, width, height);
        },
      },
      (view) => {
        this.scene = buildSlerpScene();
        this.sceneDirty = true;
        view.scene.add(this.scene.world);
        // The theme can change under the widget (the toolbar): the tubes follow its line width.
        this.readThickness();
        this.themeWatch?.disconnect();
        this.themeWatch = new MutationObserver(() => {
          this.readThickness();
          this.sceneDirty = true;
          this.requestRender();
        });
        this.themeWatch.observe(document.documentElement, {
          attributes: true,
          attributeFilter: ["data-theme"],
        });
        // The labels sit over the canvas, so they go after it.
        panel.stage.append(panel.labels);
      },
      () => {
        this.themeWatch?.disconnect();
        this.themeWatch = undefined;
        this.scene = undefined;
      },
    );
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

  /** Line thickness the theme asks for: the projector's --line is 3px, the others' 1px. */
  private readThickness(): void {
    const line = parseFloat(getComputedStyle(this).getPropertyValue("--line"));
    // Half again as thick per extra pixel of --line: 2 on the projector.
    this.thickness = Number.isFinite(line) && line > 1 ? 1 + (line - 1) / 2 : 1;
  }

  protected update(): void {
    const panel = this.panel;
    if (!panel) return;
    const s = this.current();
    this.shown = s;
    this.sceneDirty = true;
    panel.t.set(s.t);
    panel.t.input.setAttribute("aria-valuetext", `t = ${showNumber(s.t, 2)}`);
    panel.play.refresh();
    panel.views.set(this.mode);
    this.sound();
    panel.rotations.set(this.rotation);
    panel.drags.set(this.dragTarget);
    panel.shortBox.checked = s.shortest;
    for (const [name, f] of panel.fields) {
      f.show(spacedList(this.text(name)));
      // Only a hand-made link can set 0 (typing it is refused): say what is shown instead.
      if (unitOrUndefined(this.state[name]) === undefined) {
        f.error.textContent = `${name} = 0 is no rotation: the views use ${name} = 1 until you give another.`;
        f.error.classList.add("is-error");
      }
    }
    panel.textReadout.replaceChildren(
      ...readoutLines(s).map((l) => {
        const li = el("li", { text: l.text });
        li.dataset.value = l.name;
        return li;
      }),
    );
    panel.rotationNote.textContent = rotationSentence(s);
    panel.choiceNote.textContent = choiceSentence(s);
    panel.circle.update(circleFigure(s.p, s.q, s.t, s.shortest), circleDescription(s));
    const pair = `${quatText(s.p)}|${quatText(s.q)}|${s.shortest}`;
    if (pair !== this.plotted) {
      this.plotted = pair;
      panel.plots.setPair(s.p, s.q, s.shortest);
    }
    panel.plots.setT(s.t);
    showLabels(panel.labels, this.mode);
    panel.stage.classList.toggle("is-overlay", this.mode === "overlay");
    this.requestRender();
  }

  protected describe(): string {
    return describeState(this.shown ?? this.current());
  }

  protected override summary(): readonly string[] {
    const s = this.shown ?? this.current();
    return summarizeSlerpSphere({
      p: s.p,
      t: s.t,
      negated: s.negated,
      dot: s.dot,
      alpha: s.alpha,
      values: s.values,
      slerpTip: s.tips.slerp,
      rotation: s.rotation,
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return SLERP_SPHERE_KEYS;
  }

  /* ------------------------------------------------------------------ input */

  private clearMessages(): void {
    for (const f of this.panel?.fields.values() ?? []) {
      f.clearError();
      f.error.classList.remove("is-error");
    }
  }

  /** A typed p or q the field has read: normalized if it is not of length 1, and said so. */
  private typed(name: QName, raw: Quat, text: string): void {
    const f = this.panel?.fields.get(name);
    if (!f) return;
    const length = norm(raw);
    const unit = normalize(raw);
    // 1e-9: "√2/2" typed exactly is unit to rounding, and keeps its text in the URL.
    if (Math.abs(length - 1) > 1e-9) {
      f.error.textContent = `Normalized: |${name}| was ${showNumber(length)}, so ${name} is now ${showQuatIn(unit)}.`;
      this.setValues({ [name]: unit }, { [name]: quatText(unit) });
    } else {
      f.error.textContent = "";
      this.setValues({ [name]: raw }, { [name]: text });
    }
  }

  /** Turns the view, or p or q, by a camera-space turn. */
  private turnTarget(target: DragTarget, turn: Quat, startView: Quat, start: Quat, draft: boolean): void {
    if (target === "view") {
      this.viewQuat = dragView(startView, turn);
      this.requestRender();
      // What is seen from here changes the summary: said once the keys or the drag are released.
      this.changed();
      return;
    }
    // The turn as seen on the screen, in world space: view⁻¹ · turn · view, applied after the orientation.
    const world = mul(mul(conj(this.viewQuat), turn), this.viewQuat);
    const next = normalize(mul(world, start));
    this.setValues({ [target]: next }, { [target]: quatText(next) }, { draft });
  }

  protected override stageEnd(d: Drag): void {
    if (d.target !== "view") this.commitUrl([d.target]);
  }

  // Not the kit's arrowKey: here the radios choose what the arrows turn (the view, p or q),
  // and Shift makes the step larger instead of turning the view.
  protected override stageKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    const turn = keyTurn(e.key, e.shiftKey ? 3 * KEY_STEP : KEY_STEP);
    const target = this.dragTarget;
    this.motion.pause();
    this.turnTarget(
      target,
      turn,
      this.viewQuat,
      target === "view" ? this.viewQuat : this.unit(target),
      false,
    );
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    const view = this.view;
    if (!view?.drawing) return undefined;
    const r = view.canvas.getBoundingClientRect();
    const list = cells(this.mode, r.width, r.height);
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    const cell = list[cellAt(list, x, y)];
    if (!cell) return undefined;
    const target = this.dragTarget;
    this.motion.pause();
    return {
      pointer: e.pointerId,
      cell,
      from: cellPoint(cell, this.mode, x, y),
      view: this.viewQuat,
      target,
      start: target === "view" ? this.viewQuat : this.unit(target),
    };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    const view = this.view;
    if (!view) return;
    const r = view.canvas.getBoundingClientRect();
    const to = cellPoint(d.cell, this.mode, e.clientX - r.left, e.clientY - r.top);
    this.turnTarget(d.target, arcballTurn(d.from, to, ARCBALL_RADIUS), d.view, d.start, true);
  }

  /* ------------------------------------------------------------------ t: play and steps */

  override stepPosition(): StepPosition | undefined {
    return tStepPosition(this.state.t);
  }

  override step(direction: 1 | -1): boolean {
    const next = nextStop(this.state.t, direction);
    if (next === undefined) return false;
    this.motion.pause();
    this.setValues({ t: next });
    return true;
  }

  protected override leave(): void {
    this.motion.pause();
    this.sound();
  }

  /**
   * While Play runs with the sound on, each voice's pitch follows its method's angular speed
   * against slerp's (src/math/interp-speed): slerp holds one note, nlerp rises in the middle
   * of the path and falls at the ends. Silent otherwise.
   */
  private sound(): void {
    const s = this.shown;
    if (!this.motion.playing || !s || !this.isConnected) {
      this.voices.slerp.stop();
      this.voices.nlerp.stop();
      return;
    }
    const opts = { shortest: s.shortest };
    this.voices.slerp.play(pitchOf(speedRatio("slerp", s.p, s.q, s.t, opts)));
    this.voices.nlerp.play(pitchOf(speedRatio("nlerp", s.p, s.q, s.t, opts)));
  }

  override reset(): void {
    this.motion.pause();
    this.clearMessages();
    this.viewQuat = START_VIEW;
    super.reset();
  }

  /**
   * Copy as code: p, q and slerp at t. Every tool's slerp goes the short way; the lesson's
   * long way (p·q < 0 with the short-way test off) is written as its value at t instead.
   */
  override codeRotations(): readonly CodeRotation[] {
    const s = this.current();
    const short = s.shortest || s.dot >= 0;
    return [
      { name: "p", q: s.p },
      { name: "q", q: s.q },
      short ? { name: "s", q: s.p, slerp: { to: s.q, t: s.t } } : { name: "s", q: s.values.slerp },
    ];
  }
}

defineWidget("slerp-sphere", SlerpSphere);

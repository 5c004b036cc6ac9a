/**
 * <shortest-arc a="1,0,0" b="0,1,0">: the shortest-arc quaternion that turns â onto b̂
 * (src/math's fromTo). The two directions are dragged on a sphere (or turned with the arrow
 * keys, or typed); the great-circle arc, the axis r̂ and optionally an aeroplane show q, the
 * readouts give q both ways of lesson 5, and a float32 panel compares the arccos way with
 * Melax's trick near parallel and near antiparallel. Dragging away from the tips turns the
 * view (an arcball).
 *
 * This file wires the state to the view: panel.ts builds the controls, scene.ts the
 * picture, f32-panel.ts the float32 comparison, readout.ts says it all in words and TeX.
 */
// The kit's rules first: this widget's own, later in the cascade, override them.
import "../kit/kit.css";
import "./shortest-arc.css";
import type { Quat } from "../../math/quat";
import { fromTo, mul, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { arcballTurn, dragView, keyTurn, turnInView, worldDirectionAt } from "../../scene/arcball";
import { frameLog } from "../../scene/frame-log";
import { defineWidget, type KeyHelp } from "../base";
import type { CodeRotation } from "../kit/code";
import type { Field } from "../kit/controls";
import { el } from "../kit/dom";
import { fold } from "../kit/fold";
import { RAD_PER_DEG, spacedList } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import { FOLD } from "../kit/strings";
import { SHORTEST_ARC_KEYS, summarizeShortestArc } from "../kit/summaries/shortest-arc";
import { LiveTex } from "../live-tex";
import { Float32Panel } from "./f32-panel";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "./layout";
import { directionField, pickGroup, planeToggle, presets, viewLegend } from "./panel";
import type { ReadoutLine, ShortestArcState } from "./readout";
import { vecToAxes } from "../../math/convention";
import { activeConvention } from "../kit/convention";
import { caseSentence, describeState, readoutLines, readoutTex, roundDirection, stateOf } from "./readout";
import type { Which } from "./scene";
import { ShortestArcScene } from "./scene";

/** A press this close to an arrow tip (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.35;
/** One arrow key turns the selected direction by this much: 5°, 18 presses a quarter turn. */
const KEY_STEP = 5 * RAD_PER_DEG;

/**
 * SceneView.cameraPoint for a box read once: the readouts change on every move, and asking
 * the canvas for its box again after them would make the browser lay the page out each time.
 */
function cameraPointIn(box: DOMRect, clientX: number, clientY: number): { x: number; y: number } {
  const scale = box.height > 0 ? (2 * HALF_HEIGHT) / box.height : 0;
  return {
    x: (clientX - (box.left + box.width / 2)) * scale,
    y: (box.top + box.height / 2 - clientY) * scale,
  };
}

/** What a drag on the stage remembers. */
type Drag = {
  pointer: number;
  kind: Which | "view";
  from: { x: number; y: number };
  start: Quat;
  /** The canvas's box when the drag began: reading it on every move would force a layout. */
  box: DOMRect;
};

class ShortestArc extends SceneWidget<"shortest-arc", Drag> {
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = el("div", { className: "sa-stage kit-stage-square scene-stage" });
  private fields: Readonly<Record<Which, Field>> | undefined;
  private pick: ReadonlyMap<Which, HTMLInputElement> = new Map();
  private planeBox: HTMLInputElement | undefined;
  private readonly tex = el("div", { className: "sa-tex" });
  private readonly caseText = el("p", { className: "sa-case" });
  private readonly textReadout = el("ul", {
    className: "kit-values sa-text visually-hidden",
    attrs: { "aria-label": "Values" },
  });
  private f32: Float32Panel | undefined;
  private liveTex: LiveTex | undefined;
  private selected: Which = "b";
  private scene: ShortestArcScene | undefined;

  protected override viewQuat: Quat = START_VIEW;
  private readonly input = this.takeInput(
    this.stage,
    "The directions a and b on their sphere, the arc between them and its axis",
  );

  constructor() {
    super("shortest-arc");
  }

  private get a(): Vec3 {
    return this.state.a;
  }

  private get b(): Vec3 {
    return this.state.b;
  }

  private arcState(): ShortestArcState {
    return stateOf(this.a, this.b);
  }

  /**
   * The arc as the active convention computes it: a and b in its axes, then fromTo. Its
   * axis a × b comes out as an axis should (flipped by Unity's mirror), so every step of the
   * readout is what a student of that engine would get. The picture draws arcState().
   */
  private shownState(): ShortestArcState {
    const { axes } = activeConvention();
    if (axes === "course") return this.arcState();
    return stateOf(vecToAxes(this.a, axes), vecToAxes(this.b, axes));
  }

  /* ------------------------------------------------------------------ setup */

  protected setup(): void {
    this.liveTex = new LiveTex(this.tex, this, () => {
      const s = this.shownState();
      return {
        tex: readoutTex(s),
        text: readoutLines(s)
          .map((l) => l.text)
          .join("; "),
      };
    });

    const shown = (which: Which) => (): string => spacedList(this.text(which));
    const a = directionField(this.widgetId, "a", shown("a"), (v, text) => {
      this.setValues({ a: v }, { a: text });
    });
    const b = directionField(this.widgetId, "b", shown("b"), (v, text) => {
      this.setValues({ b: v }, { b: text });
    });
    this.fields = { a, b };
    const pick = pickGroup(this.widgetId, this.selected, (which) => {
      this.select(which);
    });
    this.pick = pick.radios;
    const plane = planeToggle((checked) => {
      this.setValues({ plane: checked });
    });
    this.planeBox = plane.box;
    const controls = el(
      "div",
      { className: "kit-controls sa-controls" },
      a.row,
      b.row,
      pick.fieldset,
      plane.label,
    );

    const presetRow = presets((target) => {
      this.setB(target(this.a));
    });

    // The steps in TeX fold on a phone (kit/fold.ts): the case in words stays in sight.
    const readouts = el(
      "div",
      { className: "sa-readouts" },
      fold(FOLD.arcSteps, "sa-fold-tex", this.tex),
      this.caseText,
      this.textReadout,
    );
    const figure3d = el("div", { className: "sa-view" }, this.stage, viewLegend());
    const layout = el("div", { className: "sa-layout" }, figure3d, readouts);
    this.f32 = new Float32Panel(this.widgetId);

    this.body.append(controls, presetRow, layout, this.f32.section);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the selected direction (a or b; Space switches) by 5° about the screen's axes; Shift+arrows turn the view. Drag a tip to move it, drag elsewhere to turn the view.",
    );
    this.addScene(
      this.stage,
      {
        name: "shortest-arc",
        halfHeight: HALF_HEIGHT,
        label: "The directions a and b as arrows on a sphere, the shortest arc between them and its axis",
        beforeRender: () => {
          this.scene?.place(this.arcState(), this.viewQuat, this.selected, this.state.plane);
        },
      },
      (view) => {
        this.scene = new ShortestArcScene();
        view.scene.add(this.scene.world);
      },
    );
  }

  /** b as the presets give it: full precision, since 0.005° lives in the ninth decimal. */
  private setB(v: Vec3): void {
    this.setValues({ b: v });
    this.fields?.b.clearError();
  }

  /* ----------------------------------------------------------------- update */

  protected update(): void {
    const s = this.shownState();
    for (const which of ["a", "b"] as const) {
      const field = this.fields?.[which];
      if (!field || document.activeElement === field.input) continue;
      // The field shows the state again (a drag, a preset, Reset): a message about what was typed there no longer applies.
      field.show(spacedList(this.text(which)));
      field.clearError();
    }
    if (this.planeBox) this.planeBox.checked = this.state.plane;
    this.showLines(readoutLines(s));
    const sentence = caseSentence(s);
    this.caseText.textContent = sentence;
    this.caseText.hidden = sentence === "";
    this.caseText.dataset.case = s.case;
    this.f32?.update(s);
    this.liveTex?.update(this.input.drag !== undefined);
    this.requestRender();
  }

  /** The text readout, its items rewritten only where they changed: a drag changes a few. */
  private showLines(lines: readonly ReadoutLine[]): void {
    const items = [...this.textReadout.children] as HTMLLIElement[];
    const same = items.length === lines.length && items.every((li, i) => li.dataset.value === lines[i]?.name);
    if (!same) {
      this.textReadout.replaceChildren(
        ...lines.map((l) => el("li", { text: l.text, attrs: { "data-value": l.name } })),
      );
      return;
    }
    lines.forEach((l, i) => {
      const li = items[i];
      if (li && li.textContent !== l.text) li.textContent = l.text;
    });
  }

  protected describe(): string {
    return describeState(this.shownState());
  }

  protected override summary(): readonly string[] {
    const s = this.arcState();
    return summarizeShortestArc({
      a: s.ah,
      b: s.bh,
      theta: s.theta / RAD_PER_DEG,
      axis: s.axis,
      kind: s.case,
      // As the scene draws it: the ghost's nose along â, q turning it onto b̂.
      plane: this.state.plane ? mul(s.q, fromTo(V.Z_AXIS, s.ah)) : undefined,
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return SHORTEST_ARC_KEYS;
  }

  /* ------------------------------------------------------------------ input */

  private select(which: Which): void {
    this.selected = which;
    const radio = this.pick.get(which);
    if (radio && !radio.checked) radio.checked = true;
    this.requestRender();
  }

  private setDirection(which: Which, v: Vec3): void {
    const d = roundDirection(V.normalize(v));
    if (V.lengthSq(d) === 0) return;
    this.fields?.[which].clearError();
    if (which === "a") this.setValues({ a: d });
    else this.setValues({ b: d });
  }

  protected override stageEnd(): void {
    // The last typesetting of a drag may have been skipped by the throttle.
    this.liveTex?.update(false);
  }

  protected override stageKey(e: KeyboardEvent): void {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === " ") {
      e.preventDefault();
      this.select(this.selected === "a" ? "b" : "a");
      this.announce(`The arrow keys now move ${this.selected}.`);
      return;
    }
    const key = this.arrowKey(e, 3 * KEY_STEP);
    if (!key) return;
    const which = this.selected;
    const v = V.normalize(which === "a" ? this.a : this.b);
    this.setDirection(which, turnInView(this.viewQuat, keyTurn(key, KEY_STEP), v));
  }

  /** The tip of `which` as the camera sees it: x, y in the camera plane, z towards the viewer. */
  private tipInView(which: Which): Vec3 {
    return rotate(this.viewQuat, V.scale(V.normalize(which === "a" ? this.a : this.b), SPHERE));
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    let kind: Which | "view" = "view";
    let best = GRAB;
    for (const which of ["a", "b"] as const) {
      const tip = this.tipInView(which);
      const d = Math.hypot(tip.x - p.x, tip.y - p.y);
      // Only a tip on the near half: one behind the sphere would jump to the front when dragged.
      if (d < best && tip.z >= -0.2) {
        best = d;
        kind = which;
      }
    }
    if (kind !== "view") this.select(kind);
    const box = this.view.canvas.getBoundingClientRect();
    return { pointer: e.pointerId, kind, from: p, start: this.viewQuat, box };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const start = performance.now();
    const p = cameraPointIn(d.box, e.clientX, e.clientY);
    if (d.kind === "view") {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, SPHERE));
      this.view.requestRender();
      // What is seen from here changes the summary: said once the drag ends.
      this.changed();
    } else {
      this.setDirection(d.kind, worldDirectionAt(this.viewQuat, p.x, p.y, SPHERE));
    }
    // The readouts' share of a drag, beside the frame's own "frame:shortest-arc", in the
    // page's bounded frame log: a measure per pointer move would be kept for the page's life.
    frameLog().record("input:shortest-arc", start, performance.now());
  }

  /** Copy as code: the shortest arc q = fromTo(a, b). */
  override codeRotations(): readonly CodeRotation[] {
    return [{ name: "q", q: this.arcState().q }];
  }
}

defineWidget("shortest-arc", ShortestArc);

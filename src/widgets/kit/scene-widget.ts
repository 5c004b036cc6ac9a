/**
 * SceneWidget: a widget that draws with WebGL. It owns the lifecycle every 3D widget had
 * written out for itself: the SceneView of each stage (render on request, context loss and
 * recovery live in src/scene/view.ts), disposal when the widget leaves the page for good (a
 * page may hold only a few WebGL contexts), and a new view when it comes back. A move in the
 * DOM is a disconnect and a connect in one task: the view survives it.
 */
import type { WidgetName } from "../../core/schema";
import type { Quat } from "../../math/quat";
import { IDENTITY } from "../../math/quat";
import type { ArrowKey } from "../../scene/arcball";
import { dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import type { StageDrag, StageInput } from "../../scene/stage";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import type { SceneViewOptions } from "../../scene/view";
import { SceneView } from "../../scene/view";
import { WidgetElement } from "../base";
import { STAGE_TAP_HINT } from "./strings";
import { viewpointWords } from "./words";

interface Slot {
  readonly stage: HTMLElement;
  readonly options: SceneViewOptions;
  readonly build: (view: SceneView) => void;
  readonly release: (() => void) | undefined;
  view: SceneView | undefined;
}

/**
 * `D` is what the widget remembers while a drag on its stage lasts (see takeInput).
 */
export abstract class SceneWidget<
  N extends WidgetName,
  D extends StageDrag = StageDrag,
> extends WidgetElement<N> {
  private readonly slots: Slot[] = [];
  /** Where the camera looks from; Shift+arrows and a drag off the handles turn it (an arcball). */
  protected viewQuat: Quat = IDENTITY;

  /**
   * Draws a 3D view in `stage` (call from setup). `build` puts the objects in `view.scene`;
   * it runs now, and again for the new view when the widget returns to the page after its
   * view was disposed. `release` frees what the widget made beside the scene (textures).
   */
  protected addScene(
    stage: HTMLElement,
    options: SceneViewOptions,
    build: (view: SceneView) => void,
    release?: () => void,
  ): void {
    this.describedBySummary(stage);
    const slot: Slot = { stage, options, build, release, view: undefined };
    this.slots.push(slot);
    this.open(slot);
  }

  /** The first (usually the only) view; undefined while the widget is away from the page. */
  protected get view(): SceneView | undefined {
    return this.slots[0]?.view;
  }

  /** The view of the `index`th addScene. */
  protected viewAt(index: number): SceneView | undefined {
    return this.slots[index]?.view;
  }

  /** Asks every view for one frame: the widget's state changed. Frames are never drawn idle. */
  protected requestRender(): void {
    for (const slot of this.slots) slot.view?.requestRender();
  }

  /**
   * An arrow key on a stage. With Shift, or always when `viewOnly`, it turns the view by
   * `viewStep` radians and the key is used up; otherwise the key is handed back for the
   * widget's own object. Keys with Alt, Ctrl or Meta are the browser's and are left alone.
   */
  protected arrowKey(e: KeyboardEvent, viewStep: number, viewOnly = false): ArrowKey | undefined {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return undefined;
    e.preventDefault();
    if (!e.shiftKey && !viewOnly) return e.key;
    this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, viewStep));
    this.requestRender();
    // The new viewpoint is said when the keys are released: the turn is a change of what is seen.
    this.changed();
    return undefined;
  }

  /** Where the viewer stands, after the widget's own summary: turning the view changes it. */
  protected override contextSummary(): readonly string[] {
    return [viewpointWords(this.viewQuat)];
  }

  /**
   * Makes `stage` take the keyboard and the pointer (src/scene/stage.ts), named `label` for a
   * screen reader. Keys go to stageKey; a press to stagePress, which begins a drag or lets the
   * press pass; the drag's moves to stageMove, its end to stageEnd. The widget overrides them.
   */
  protected takeInput(stage: HTMLElement, label: string): StageInput<D> {
    this.describedBySummary(stage);
    return wireStage<D>(stage, {
      label,
      hint: STAGE_TAP_HINT,
      key: (e) => {
        this.stageKey?.(e);
      },
      press: (e) => this.stagePress?.(e),
      move: (e, d) => {
        this.stageMove?.(e, d);
      },
      end: (d) => {
        this.stageEnd?.(d);
      },
    });
  }

  /** A key on the stage. */
  protected stageKey?(e: KeyboardEvent): void;
  /** A press on the stage: the drag it begins, or undefined to let it pass (nothing to grab). */
  protected stagePress?(e: PointerEvent): D | undefined;
  /** A move of the pointer that began `drag`. */
  protected stageMove?(e: PointerEvent, drag: D): void;
  /** The drag is over: released, cancelled, or the capture lost. */
  protected stageEnd?(drag: D): void;

  /** Stops what moves (an animation, a timer) when the widget leaves the page. */
  protected leave(): void {
    // Nothing moves by default.
  }

  override connectedCallback(): void {
    super.connectedCallback();
    for (const slot of this.slots) if (slot.view === undefined && slot.stage.isConnected) this.open(slot);
  }

  override disconnectedCallback(): void {
    this.leave();
    super.disconnectedCallback();
    disposeWhenGone(this, () => {
      for (const slot of this.slots) {
        slot.release?.();
        slot.view?.dispose();
        slot.view = undefined;
      }
    });
  }

  private open(slot: Slot): void {
    const view = new SceneView(slot.stage, slot.options);
    slot.view = view;
    slot.build(view);
    view.requestRender();
  }
}

/**
 * <fk-chain j1="30" j2="40" j3="-60">: forward kinematics of three links. Each joint is a
 * quaternion about its own axis (a slider each); link k's orientation is q1 … qk and the
 * end effector is the sum of the rotated offsets, computed by src/math/chain.ts.
 * Dragging the stage turns the view (an arcball), the arrow keys too.
 */
import "./fk-chain.css";
import { chainPoses } from "../../math/chain";
import type { Quat } from "../../math/quat";
import { arcballTurn, dragView } from "../../scene/arcball";
import { ArmMeshes } from "../../scene/arm";
import { ARM_OFFSETS, HALF_HEIGHT, START_VIEW } from "../../scene/arm-layout";
import { length } from "../../math/vec3";
import type { KeyHelp } from "../base";
import { defineWidget } from "../base";
import type { CodeRotation } from "../kit/code";
import { mul } from "../../math/quat";
import type { Range } from "../kit/controls";
import { range } from "../kit/controls";
import { el } from "../kit/dom";
import { RAD_PER_DEG, showAngle } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import { FK_CHAIN_KEYS, summarizeFkChain } from "../kit/summaries/fk-chain";
import { AXIS_NAMES, fkState } from "./joints";
import { describeFk, readoutLines } from "./readout";

const JOINTS = ["j1", "j2", "j3"] as const;
/** Shift+arrow turns the view by 15°. */
const VIEW_STEP = 15 * RAD_PER_DEG;

interface Drag {
  readonly pointer: number;
  readonly from: { x: number; y: number };
  readonly start: Quat;
}

class FkChain extends SceneWidget<"fk-chain", Drag> {
  /** One slider a joint, j1 to j3. */
  private readonly sliders: Range[] = [];
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = el("div", { className: "kin-stage kit-stage scene-stage" });
  private readonly readout = el("ul", {
    className: "kin-readout kit-values",
    attrs: { "aria-label": "Values" },
  });
  protected override viewQuat: Quat = START_VIEW;
  private arm: ArmMeshes | undefined;

  constructor() {
    super("fk-chain");
    this.takeInput(this.stage, "The chain of three links, its end effector's axes at the tip");
  }

  // The joints are set on the sliders: the arrows only turn the view, and so does a drag.
  protected override stageKey(e: KeyboardEvent): void {
    this.arrowKey(e, VIEW_STEP, true);
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    return this.view?.drawing
      ? { pointer: e.pointerId, from: this.view.cameraPoint(e.clientX, e.clientY), start: this.viewQuat }
      : undefined;
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    this.viewQuat = dragView(
      d.start,
      arcballTurn(d.from, this.view.cameraPoint(e.clientX, e.clientY), HALF_HEIGHT),
    );
    this.requestRender();
    // Where things point on the screen, and the viewpoint, changed: said once the drag ends.
    this.changed();
  }

  private angles(): number[] {
    return JOINTS.map((j) => this.state[j]);
  }

  protected setup(): void {
    const id = this.widgetId;
    const controls = el("div", { className: "kin-controls kit-controls" });
    JOINTS.forEach((name, k) => {
      const slider = range({
        id: `${id}-${name}`,
        label: `Joint ${k + 1} (about ${AXIS_NAMES[k] ?? "Y"})`,
        className: "kin-slider",
        min: -180,
        max: 180,
        step: 1,
        show: showAngle,
        onInput: (angle) => {
          this.setValues({ [name]: angle });
        },
      });
      this.sliders.push(slider);
      controls.append(slider.row);
    });
    this.body.append(controls, el("div", { className: "kin-layout kit-layout" }, this.stage, this.readout));
    this.keepsArrowKeys(this.stage, "Arrow keys turn the view by 15°; drag to turn it freely.");
    this.addScene(
      this.stage,
      {
        name: "fk-chain",
        halfHeight: HALF_HEIGHT,
        label: "A chain of three links on a floor grid, with red, green and blue axes at its tip",
        beforeRender: () => {
          this.arm?.place(this.viewQuat, chainPoses(fkState(this.angles()).locals, ARM_OFFSETS));
        },
      },
      (view) => {
        this.arm = new ArmMeshes(JOINTS.length);
        view.scene.add(this.arm.group);
      },
    );
  }

  protected update(): void {
    const s = fkState(this.angles());
    s.angles.forEach((a, k) => this.sliders[k]?.set(a));
    this.readout.replaceChildren(
      ...readoutLines(s).map((l) => el("li", { text: l.text, attrs: { "data-value": l.name } })),
    );
    this.requestRender();
  }

  protected describe(): string {
    return describeFk(fkState(this.angles()));
  }

  protected override summary(): readonly string[] {
    const s = fkState(this.angles());
    return summarizeFkChain({
      angles: s.angles,
      position: s.position,
      orientation: s.orientation,
      reach: ARM_OFFSETS.reduce((sum, o) => sum + length(o), 0),
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return FK_CHAIN_KEYS;
  }

  /** Copy as code: each joint's rotation, and the end effector's q1 q2 q3 as products. */
  override codeRotations(): readonly CodeRotation[] {
    const [q1, q2, q3] = fkState(this.angles()).locals;
    if (!q1 || !q2 || !q3) return [];
    return [
      { name: "q1", q: q1 },
      { name: "q2", q: q2 },
      { name: "q3", q: q3 },
      { name: "q12", q: q1, product: { by: q2 } },
      { name: "q123", q: mul(q1, q2), product: { by: q3 } },
    ];
  }
}

defineWidget("fk-chain", FkChain);

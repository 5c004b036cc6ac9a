/**
 * <fk-chain j1="30" j2="40" j3="-60">: forward kinematics of three links. Each joint is a
 * quaternion about its own axis (a slider each); link k's orientation is q1 … qk and the
 * end effector is the sum of the rotated offsets, computed by chain.ts with src/math.
 * Dragging the stage turns the view (an arcball), the arrow keys too.
 */
import "./fk-chain.css";
import { Group } from "three";
import type { Quat } from "../../math/quat";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { ArmMeshes } from "./arm";
import { DEG, FK_OFFSETS, chainPoses } from "./chain";
import { AXIS_NAMES, describeFk, fkState, readoutLines, showAngle } from "./readout";
import { HALF_HEIGHT, LIFT, START_VIEW } from "./layout";

const JOINTS = ["j1", "j2", "j3"] as const;
/** Shift+arrow turns the view by 15°. */
const VIEW_STEP = 15 * DEG;

class FkChain extends WidgetElement<"fk-chain"> {
  private view: SceneView | undefined;
  private readonly stage = document.createElement("div");
  private readonly readout = document.createElement("ul");
  private readonly sliders: HTMLInputElement[] = [];
  private readonly outputs: HTMLOutputElement[] = [];
  private viewQuat: Quat = START_VIEW;
  private arm: ArmMeshes | undefined;
  private world = new Group();

  constructor() {
    super("fk-chain");
  }

  private angles(): number[] {
    return JOINTS.map((j) => this.state[j]);
  }

  override connectedCallback(): void {
    super.connectedCallback();
    if (this.view === undefined && this.stage.isConnected) this.buildScene();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    disposeWhenGone(this, () => {
      this.view?.dispose();
      this.view = undefined;
    });
  }

  protected setup(): void {
    const id = this.widgetId;
    const controls = document.createElement("div");
    controls.className = "kin-controls";
    JOINTS.forEach((name, k) => {
      const row = document.createElement("div");
      row.className = "kin-slider";
      const label = document.createElement("label");
      const input = document.createElement("input");
      input.type = "range";
      input.id = `${id}-${name}`;
      input.min = "-180";
      input.max = "180";
      input.step = "1";
      label.htmlFor = input.id;
      label.textContent = `Joint ${k + 1} (about ${AXIS_NAMES[k] ?? "Y"})`;
      input.addEventListener("input", () => {
        this.setValues({ [name]: Number(input.value) });
      });
      const out = document.createElement("output");
      out.htmlFor.add(input.id);
      row.append(label, input, out);
      this.sliders.push(input);
      this.outputs.push(out);
      controls.append(row);
    });

    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "kin-stage scene-stage";
    wireStage(this.stage, {
      label: "The chain of three links, its end effector's axes at the tip",
      key: (e) => {
        if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
        e.preventDefault();
        this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, VIEW_STEP));
        this.view?.requestRender();
      },
      press: (e) =>
        this.view?.drawing
          ? { pointer: e.pointerId, from: this.view.cameraPoint(e.clientX, e.clientY), start: this.viewQuat }
          : undefined,
      move: (e, d) => {
        if (!this.view) return;
        this.viewQuat = dragView(
          d.start,
          arcballTurn(d.from, this.view.cameraPoint(e.clientX, e.clientY), HALF_HEIGHT),
        );
        this.view.requestRender();
      },
    });

    this.readout.className = "kin-readout";
    this.readout.setAttribute("aria-label", "Values");
    const layout = document.createElement("div");
    layout.className = "kin-layout";
    layout.append(this.stage, this.readout);
    this.body.append(controls, layout);
    this.keepsArrowKeys(this.stage, "Arrow keys turn the view by 15°; drag to turn it freely.");
    this.buildScene();
  }

  private buildScene(): void {
    this.world = new Group();
    this.arm = new ArmMeshes(JOINTS.length);
    this.world.add(this.arm.group);
    this.view = new SceneView(this.stage, {
      name: "fk-chain",
      halfHeight: HALF_HEIGHT,
      label: "A chain of three links on a floor grid, with red, green and blue axes at its tip",
      beforeRender: () => {
        toThree(this.viewQuat, this.world.quaternion);
        this.world.position.set(0, -LIFT, 0);
        this.arm?.set(chainPoses(fkState(this.angles()).locals, FK_OFFSETS));
      },
    });
    this.view.scene.add(this.world);
    this.view.requestRender();
  }

  protected update(): void {
    const s = fkState(this.angles());
    s.angles.forEach((a, k) => {
      const input = this.sliders[k];
      const out = this.outputs[k];
      if (input && Number(input.value) !== a) input.value = String(a);
      input?.setAttribute("aria-valuetext", showAngle(a));
      if (out) out.textContent = showAngle(a);
    });
    this.readout.replaceChildren(
      ...readoutLines(s).map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.view?.requestRender();
  }

  protected describe(): string {
    return describeFk(fkState(this.angles()));
  }
}

defineWidget("fk-chain", FkChain);

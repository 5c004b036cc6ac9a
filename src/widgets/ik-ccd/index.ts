/**
 * <ik-ccd target="1.2,1.6,0.8" steps="0">: a three-link arm reaching for a target by CCD,
 * one joint per iteration (Step, Back, Play). The target is dragged in the plane of the
 * screen at its own depth, moved with the arrow keys, or typed; the arm after N iterations
 * is recomputed from the starting pose (ccd.ts), so the same link shows the same arm.
 */
import "../fk-chain/fk-chain.css";
import { Group, Mesh, MeshLambertMaterial, SphereGeometry } from "three";
import { parseVec3 } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { conj, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { ArmMeshes } from "../fk-chain/arm";
import { HALF_HEIGHT, LIFT, START_VIEW } from "../fk-chain/layout";
import { showVec } from "../fk-chain/readout";
import { OFFSETS, solve } from "./ccd";
import { readoutLines, status } from "./readout";

const DEG = Math.PI / 180;
/** The schema's limit: far more than CCD needs here (about 30 to reach, to 1e-8). */
const MAX_STEPS = 300;
/** One iteration per this many ms while playing: slow enough to follow which joint turns. */
const PLAY_MS = 250;
/** With reduced motion the arm still jumps once per iteration, only less often. */
const REDUCED_PLAY_MS = 700;
/** A pass that brings the end effector less than this much closer means CCD has stopped moving. */
const STALLED = 1e-7;
/** An arrow key moves the target by a tenth of a unit in the plane of the screen. */
const KEY_MOVE = 0.1;
/** A press this close to the target's centre (scene units) grabs it. */
const GRAB = 0.4;

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

/** Two decimals for a dragged target: a shared link should not carry fifteen. */
function round2(v: Vec3): Vec3 {
  const r = (n: number): number => Math.round(n * 100) / 100 + 0;
  return V.vec3(r(v.x), r(v.y), r(v.z));
}

/** What a drag on the stage remembers. */
type Drag = {
  pointer: number;
  kind: "target" | "view";
  from: { x: number; y: number };
  start: Quat;
  depth: number;
};

class IkCcd extends WidgetElement<"ik-ccd"> {
  private view: SceneView | undefined;
  private readonly stage = document.createElement("div");
  private readonly readout = document.createElement("ul");
  private readonly statusLine = document.createElement("p");
  private readonly targetInput = document.createElement("input");
  private readonly targetError = document.createElement("p");
  private readonly playButton = document.createElement("button");
  private viewQuat: Quat = START_VIEW;
  private arm: ArmMeshes | undefined;
  private world = new Group();
  private targetMesh: Mesh | undefined;
  private timer: ReturnType<typeof setInterval> | undefined;

  constructor() {
    super("ik-ccd");
  }

  private get target(): Vec3 {
    return this.state.target;
  }

  private get steps(): number {
    return Math.round(this.state.steps);
  }

  override connectedCallback(): void {
    super.connectedCallback();
    if (this.view === undefined && this.stage.isConnected) this.buildScene();
  }

  override disconnectedCallback(): void {
    this.pause();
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
    const button = (text: string, cls: string, act: () => void): HTMLButtonElement => {
      const b = document.createElement("button");
      b.type = "button";
      b.className = cls;
      b.textContent = text;
      b.addEventListener("click", act);
      return b;
    };
    const back = button("Back", "ik-back", () => {
      this.pause();
      this.setValues({ steps: Math.max(0, this.steps - 1) });
    });
    const stepButton = button("Step", "ik-step", () => {
      this.pause();
      this.setValues({ steps: Math.min(MAX_STEPS, this.steps + 1) });
    });
    this.playButton.type = "button";
    this.playButton.className = "ik-play";
    this.playButton.addEventListener("click", () => {
      if (this.timer === undefined) this.play();
      else this.pause();
    });
    const restart = button("Start over", "ik-restart", () => {
      this.pause();
      this.setValues({ steps: 0 });
    });

    const targetBox = document.createElement("div");
    targetBox.className = "kin-target";
    const label = document.createElement("label");
    label.htmlFor = `${id}-target`;
    label.textContent = "Target x, y, z";
    this.targetInput.id = `${id}-target`;
    this.targetInput.type = "text";
    this.targetInput.spellcheck = false;
    this.targetInput.autocomplete = "off";
    this.targetError.className = "kin-error";
    this.targetError.id = `${id}-target-error`;
    this.targetError.setAttribute("aria-live", "polite");
    this.targetInput.setAttribute("aria-describedby", this.targetError.id);
    const commit = (): void => {
      this.typeTarget(this.targetInput.value);
    };
    this.targetInput.addEventListener("change", commit);
    this.targetInput.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
    });
    targetBox.append(label, this.targetInput, this.targetError);
    controls.append(back, stepButton, this.playButton, restart, targetBox);

    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "kin-stage scene-stage";
    wireStage<Drag>(this.stage, {
      label: "The three-link arm and its target",
      key: (e) => {
        this.onKey(e);
      },
      press: (e) => this.onPointerDown(e),
      move: (e, d) => {
        this.onPointerMove(e, d);
      },
    });

    this.statusLine.className = "kin-status";
    this.statusLine.setAttribute("role", "status");
    this.readout.className = "kin-readout";
    this.readout.setAttribute("aria-label", "Values");
    const side = document.createElement("div");
    side.append(this.readout, this.statusLine);
    const layout = document.createElement("div");
    layout.className = "kin-layout";
    layout.append(this.stage, side);
    this.body.append(controls, layout);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys move the target in the plane of the screen; Shift+arrows turn the view. Drag the red target to move it, drag elsewhere to turn the view.",
    );
    this.buildScene();
  }

  private buildScene(): void {
    this.world = new Group();
    this.arm = new ArmMeshes(OFFSETS.length);
    this.targetMesh = new Mesh(
      new SphereGeometry(0.14, 16, 12),
      new MeshLambertMaterial({ color: 0xd62828 }),
    );
    this.world.add(this.arm.group, this.targetMesh);
    this.view = new SceneView(this.stage, {
      name: "ik-ccd",
      halfHeight: HALF_HEIGHT,
      label: "A three-link arm on a floor grid reaching for a red ball, the target",
      beforeRender: () => {
        toThree(this.viewQuat, this.world.quaternion);
        this.world.position.set(0, -LIFT, 0);
        const t = this.target;
        this.arm?.set(solve(t, this.steps).poses);
        this.targetMesh?.position.set(t.x, t.y, t.z);
      },
    });
    this.view.scene.add(this.world);
    this.view.requestRender();
  }

  protected update(): void {
    const t = this.target;
    const s = solve(t, this.steps);
    this.readout.replaceChildren(
      ...readoutLines(s, t, this.steps).map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.statusLine.textContent = status(s, t);
    this.playButton.textContent = this.timer === undefined ? "Play" : "Pause";
    if (document.activeElement !== this.targetInput)
      this.targetInput.value = this.text("target").replaceAll(",", ", ");
    this.view?.requestRender();
  }

  protected describe(): string {
    const t = this.target;
    const s = solve(t, this.steps);
    return `${this.steps} iterations, distance ${s.distance.toFixed(4)}. ${status(s, t)}`;
  }

  override step(direction: 1 | -1): boolean {
    const next = this.steps + direction;
    if (next < 0 || next > MAX_STEPS) return false;
    if (direction === 1 && this.finished(this.steps)) return false;
    this.pause();
    this.setValues({ steps: next });
    return true;
  }

  /** Reached, or one more pass would not bring the end effector measurably closer. */
  private finished(steps: number): boolean {
    const t = this.target;
    const now = solve(t, steps);
    if (now.reached || steps >= MAX_STEPS) return true;
    const pass = OFFSETS.length;
    return steps >= pass && solve(t, steps - pass).distance - now.distance < STALLED;
  }

  private play(): void {
    if (this.timer !== undefined) return;
    if (this.finished(this.steps)) this.setValues({ steps: 0 });
    this.timer = setInterval(
      () => {
        if (this.finished(this.steps)) this.pause();
        else this.setValues({ steps: this.steps + 1 });
      },
      reducedMotion() ? REDUCED_PLAY_MS : PLAY_MS,
    );
    this.update();
  }

  private pause(): void {
    if (this.timer === undefined) return;
    clearInterval(this.timer);
    this.timer = undefined;
    this.update();
  }

  override reset(): void {
    this.pause();
    super.reset();
  }

  private typeTarget(text: string): void {
    try {
      const v = parseVec3(text);
      this.targetError.textContent = "";
      this.targetInput.removeAttribute("aria-invalid");
      this.setValues({ target: v }, { target: text.trim() });
    } catch (e) {
      // The previous target stays: a typo loses nothing.
      this.targetError.textContent = `Not a target: ${e instanceof Error ? e.message : "give three numbers x, y, z"}. The target is still ${showVec(this.target)}.`;
      this.targetInput.setAttribute("aria-invalid", "true");
    }
  }

  /** The camera-space position of a world point: turned by the view, then lowered with the world. */
  private toCamera(p: Vec3): Vec3 {
    return V.add(rotate(this.viewQuat, p), V.vec3(0, -LIFT, 0));
  }

  private fromCamera(c: Vec3): Vec3 {
    return rotate(conj(this.viewQuat), V.sub(c, V.vec3(0, -LIFT, 0)));
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    if (e.shiftKey) {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 15 * DEG));
      this.view?.requestRender();
      return;
    }
    const c = this.toCamera(this.target);
    const dx = e.key === "ArrowLeft" ? -KEY_MOVE : e.key === "ArrowRight" ? KEY_MOVE : 0;
    const dy = e.key === "ArrowDown" ? -KEY_MOVE : e.key === "ArrowUp" ? KEY_MOVE : 0;
    this.setValues({ target: round2(this.fromCamera(V.vec3(c.x + dx, c.y + dy, c.z))) });
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    const c = this.toCamera(this.target);
    const near = Math.hypot(c.x - p.x, c.y - p.y) < GRAB;
    return {
      pointer: e.pointerId,
      kind: near ? "target" : "view",
      from: p,
      start: this.viewQuat,
      depth: c.z,
    };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "target") {
      this.setValues({ target: round2(this.fromCamera(V.vec3(p.x, p.y, d.depth))) });
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, HALF_HEIGHT));
      this.view.requestRender();
    }
  }
}

defineWidget("ik-ccd", IkCcd);

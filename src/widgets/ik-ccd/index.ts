/**
 * <ik-ccd target="1.2,1.6,0.8" steps="0">: a three-link arm reaching for a target by CCD,
 * one joint per iteration (Step, Back, Play). The target is dragged in the plane of the
 * screen at its own depth, moved with the arrow keys, or typed; the arm after N iterations
 * is recomputed from the starting pose (ccd.ts), so the same link shows the same arm.
 */
import { parseVecIn, showVecIn } from "../kit/convention";
import "./ik-ccd.css";
import { Mesh, MeshLambertMaterial, SphereGeometry } from "three";
import type { Quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { arcballTurn, dragView } from "../../scene/arcball";
import { ArmMeshes } from "../../scene/arm";
import { ARM_OFFSETS, HALF_HEIGHT, START_VIEW } from "../../scene/arm-layout";
import { defineWidget, type KeyHelp, type StepPosition } from "../base";
import type { CodeRotation } from "../kit/code";
import { mul } from "../../math/quat";
import type { Field } from "../kit/controls";
import { field } from "../kit/controls";
import { button, el } from "../kit/dom";
import { RAD_PER_DEG, spacedList } from "../kit/format";
import { Motion, playButton } from "../kit/motion";
import { SceneWidget } from "../kit/scene-widget";
import { IK_CCD_KEYS, summarizeIkCcd } from "../kit/summaries/ik-ccd";
import { REACH, solve } from "./ccd";
import { readoutLines, status } from "./readout";
import { MAX_STEPS, iterationPosition, iterationsNeeded } from "./stops";
import { fromCamera, keyMoved, round2, toCamera } from "./target";

/** One iteration per this many ms while playing: slow enough to follow which joint turns. */
const PLAY_MS = 250;
/** With reduced motion the arm still jumps once per iteration, only less often. */
const REDUCED_PLAY_MS = 700;
/** A press this close to the target's centre (scene units) grabs it. */
const GRAB = 0.4;
/** Shift+arrow turns the view by 15°. */
const VIEW_STEP = 15 * RAD_PER_DEG;

/** What a drag on the stage remembers. */
interface Drag {
  readonly pointer: number;
  readonly kind: "target" | "view";
  readonly from: { x: number; y: number };
  readonly start: Quat;
  readonly depth: number;
}

class IkCcd extends SceneWidget<"ik-ccd", Drag> {
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = el("div", { className: "kin-stage kit-stage scene-stage" });
  private readonly readout = el("ul", {
    className: "kin-readout kit-values",
    attrs: { "aria-label": "Values" },
  });
  private readonly statusLine = el("p", { className: "kin-status", attrs: { role: "status" } });
  private targetField: Field | undefined;
  protected override viewQuat: Quat = START_VIEW;
  private arm: ArmMeshes | undefined;
  private targetMesh: Mesh | undefined;
  /** Time played since the last iteration, in ms. */
  private elapsed = 0;
  private neededFor: { readonly target: Vec3; readonly n: number } | undefined;

  private readonly motion = new Motion({
    advance: (dt) => {
      this.elapsed += dt;
      if (this.elapsed < PLAY_MS) return true;
      this.elapsed -= PLAY_MS;
      return this.iterate();
    },
    // With reduced motion the same iterations, one per jump.
    jump: () => this.iterate(),
    jumpMs: REDUCED_PLAY_MS,
    start: () => {
      this.elapsed = 0;
      if (this.finished(this.steps)) this.setValues({ steps: 0 });
    },
    changed: () => {
      this.update();
    },
  });

  private readonly play = playButton(this.motion, { className: "ik-play", play: "Play" });

  constructor() {
    super("ik-ccd");
  }

  private get target(): Vec3 {
    return this.state.target;
  }

  private get steps(): number {
    return Math.round(this.state.steps);
  }

  protected setup(): void {
    const id = this.widgetId;
    const stepTo = (steps: number): void => {
      this.motion.pause();
      this.setValues({ steps });
    };
    this.targetField = field({
      id: `${id}-target`,
      label: "Target x, y, z",
      className: "kin-target",
      errorClass: "kin-error",
      parse: (text) => parseVecIn(text),
      commit: (target, text) => {
        this.setValues({ target }, { target: text });
      },
      // The previous target stays: a typo loses nothing.
      refused: (reason) => `Not a target: ${reason}. The target is still ${showVecIn(this.target)}.`,
      fallbackReason: "give three numbers x, y, z",
    });
    const controls = el(
      "div",
      { className: "kin-controls kit-controls" },
      button("Back", "ik-back", () => {
        stepTo(Math.max(0, this.steps - 1));
      }),
      button("Step", "ik-step", () => {
        stepTo(Math.min(MAX_STEPS, this.steps + 1));
      }),
      this.play.button,
      button("Start over", "ik-restart", () => {
        stepTo(0);
      }),
      this.targetField.row,
    );
    const side = el("div", {}, this.readout, this.statusLine);
    this.body.append(controls, el("div", { className: "kin-layout kit-layout" }, this.stage, side));
    this.takeInput(this.stage, "The three-link arm and its target");
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys move the target in the plane of the screen; Shift+arrows turn the view. Drag the red target to move it, drag elsewhere to turn the view.",
    );
    this.addScene(
      this.stage,
      {
        name: "ik-ccd",
        halfHeight: HALF_HEIGHT,
        label: "A three-link arm on a floor grid reaching for a red ball, the target",
        beforeRender: () => {
          const t = this.target;
          this.arm?.place(this.viewQuat, solve(t, this.steps).poses);
          this.targetMesh?.position.set(t.x, t.y, t.z);
        },
      },
      (view) => {
        this.arm = new ArmMeshes(ARM_OFFSETS.length);
        this.targetMesh = new Mesh(
          new SphereGeometry(0.14, 16, 12),
          new MeshLambertMaterial({ color: 0xd62828 }),
        );
        // In the arm's group, so that the view turns the target with the arm.
        this.arm.group.add(this.targetMesh);
        view.scene.add(this.arm.group);
      },
    );
  }

  protected update(): void {
    const t = this.target;
    const s = solve(t, this.steps);
    this.readout.replaceChildren(
      ...readoutLines(s, t, this.steps).map((l) =>
        el("li", { text: l.text, attrs: { "data-value": l.name } }),
      ),
    );
    this.statusLine.textContent = status(s, t);
    this.play.refresh();
    this.targetField?.show(spacedList(this.text("target")));
    this.requestRender();
  }

  protected describe(): string {
    const t = this.target;
    const s = solve(t, this.steps);
    return `${this.steps} iterations, distance ${s.distance.toFixed(4)}. ${status(s, t)}`;
  }

  protected override summary(): readonly string[] {
    const t = this.target;
    const s = solve(t, this.steps);
    return summarizeIkCcd({
      target: t,
      view: this.viewQuat,
      steps: this.steps,
      needed: this.needed,
      distance: s.distance,
      reached: s.reached,
      outOfReach: s.outOfReach,
      atBase: s.atBase,
      nextJoint: s.nextJoint,
      reach: REACH,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return IK_CCD_KEYS;
  }

  override stepPosition(): StepPosition | undefined {
    return iterationPosition(this.needed, this.steps);
  }

  override step(direction: 1 | -1): boolean {
    const p = this.stepPosition();
    const next = p && p.at + direction;
    if (p === undefined || next === undefined || next < 0 || next > p.of) return false;
    this.motion.pause();
    this.setValues({ steps: next });
    return true;
  }

  /** One more iteration while playing; false (the motion stops) once there is nothing left to gain. */
  private iterate(): boolean {
    if (this.finished(this.steps)) return false;
    this.setValues({ steps: this.steps + 1 });
    return true;
  }

  /** Reached, or one more pass would not bring the end effector measurably closer. */
  private finished(steps: number): boolean {
    return steps >= this.needed;
  }

  /** iterationsNeeded for the target, kept until the target changes: update() asks on every drag frame. */
  private get needed(): number {
    const t = this.target;
    if (this.neededFor?.target !== t) this.neededFor = { target: t, n: iterationsNeeded(t) };
    return this.neededFor.n;
  }

  protected override leave(): void {
    this.motion.pause();
  }

  override reset(): void {
    this.motion.pause();
    super.reset();
  }

  protected override stageKey(e: KeyboardEvent): void {
    const key = this.arrowKey(e, VIEW_STEP);
    if (key) this.setValues({ target: keyMoved(this.viewQuat, this.target, key) });
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    const c = toCamera(this.viewQuat, this.target);
    const near = Math.hypot(c.x - p.x, c.y - p.y) < GRAB;
    return {
      pointer: e.pointerId,
      kind: near ? "target" : "view",
      from: p,
      start: this.viewQuat,
      depth: c.z,
    };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "target") {
      this.setValues({ target: round2(fromCamera(this.viewQuat, V.vec3(p.x, p.y, d.depth))) });
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, HALF_HEIGHT));
      this.requestRender();
      // Where the target is on the screen, and the viewpoint, changed: said once the drag ends.
      this.changed();
    }
  }

  /** Copy as code: each joint's rotation after the CCD steps taken, and the last link's q1 q2 q3. */
  override codeRotations(): readonly CodeRotation[] {
    const [q1, q2, q3] = solve(this.target, this.steps).locals;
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

defineWidget("ik-ccd", IkCcd);

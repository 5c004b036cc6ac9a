/**
 * <rotation-average preset="tight">: six orientations, each turned by its own arcball, and
 * their mean two ways: Markley's eigenvector mean, blind to the sign each member is stored
 * with, and the naive normalized sum of components, which breaks when the members straddle
 * q and −q. Both means are drawn side by side in the middle of the ring, in their own
 * colours, with the angle between them in the readout.
 */
import "./rotation-average.css";
import { Group, Mesh, MeshLambertMaterial } from "three";
import type { Quat } from "../../math/quat";
import { conj, mul, neg, normalize, quat } from "../../math/quat";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import type { Preset } from "./cluster";
import { DEG, MEMBERS, PRESETS, countOtherSide, describe, meansOf, memberOf, readoutLines } from "./cluster";
import {
  HALF_HEIGHT,
  MARKLEY_AT,
  MEAN_SCALE,
  MEMBER_AT,
  MEMBER_BALL,
  MEMBER_SCALE,
  NAIVE_AT,
  START_VIEW,
  memberAt,
} from "./layout";
import type { Point } from "./layout";
import { aeroplaneGeometry } from "./merged";

/** One arrow key turns the selected member by 5°: 18 presses make a quarter turn. */
const KEY_STEP = 5 * DEG;
const ZERO: Quat = quat(0, 0, 0, 0);
/** Markley's mean in teal, the naive one in magenta: apart in hue for every common colour vision. */
const MARKLEY_COLOUR = 0x0f8b8d;
const NAIVE_COLOUR = 0xc2185b;
const PRESET_LABELS: Readonly<Record<Preset, string>> = {
  tight: "Tight cluster",
  wide: "Wide cluster",
  straddle: "Straddling q and −q",
};

/** What a drag on the stage remembers. */
type Drag = { pointer: number; member: number | undefined; from: Point; start: Quat; centre: Point };

/** The attribute that stores member i (from 0): q1 … q6. */
const MEMBER_NAMES = ["q1", "q2", "q3", "q4", "q5", "q6"] as const;
type MemberName = (typeof MEMBER_NAMES)[number];

function memberName(i: number): MemberName {
  const name = MEMBER_NAMES[i];
  if (name === undefined) throw new RangeError(`no member ${i + 1}: the cluster has ${MEMBERS}`);
  return name;
}

class RotationAverage extends WidgetElement<"rotation-average"> {
  private view: SceneView | undefined;
  private readonly stage = document.createElement("div");
  private readonly readout = document.createElement("ul");
  private readonly labels: HTMLSpanElement[] = [];
  private readonly radios: HTMLInputElement[] = [];
  private readonly presetButtons = new Map<Preset, HTMLButtonElement>();
  private readonly naiveLabel = document.createElement("span");
  private selected = 0;
  private viewQuat: Quat = START_VIEW;
  private planes: Mesh[] = [];
  private markleyPlane: Mesh | undefined;
  private naivePlane: Mesh | undefined;

  constructor() {
    super("rotation-average");
  }

  private get preset(): Preset {
    const p = this.state.preset;
    return (PRESETS as readonly string[]).includes(p) ? (p) : "tight";
  }

  private members(): Quat[] {
    return Array.from({ length: MEMBERS }, (_, i) => memberOf(this.preset, this.state[memberName(i)], i));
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
    controls.className = "ra-controls";
    const presets = document.createElement("div");
    presets.className = "ra-presets";
    presets.setAttribute("role", "group");
    presets.setAttribute("aria-label", "Preset clusters");
    for (const p of PRESETS) {
      const b = document.createElement("button");
      b.type = "button";
      b.textContent = PRESET_LABELS[p];
      b.dataset.preset = p;
      b.addEventListener("click", () => {
        this.choosePreset(p);
      });
      this.presetButtons.set(p, b);
      presets.append(b);
    }

    const pick = document.createElement("fieldset");
    pick.className = "ra-pick";
    const legend = document.createElement("legend");
    legend.textContent = "Member to turn";
    pick.append(legend);
    for (let i = 0; i < MEMBERS; i++) {
      const label = document.createElement("label");
      const radio = document.createElement("input");
      radio.type = "radio";
      radio.name = `${id}-member`;
      radio.value = String(i);
      radio.checked = i === this.selected;
      radio.addEventListener("change", () => {
        if (radio.checked) this.select(i);
      });
      this.radios.push(radio);
      label.append(radio, ` ${i + 1}`);
      pick.append(label);
    }
    const negate = document.createElement("button");
    negate.type = "button";
    negate.className = "ra-negate";
    negate.textContent = "Store it as −q";
    negate.addEventListener("click", () => {
      const i = this.selected;
      const q = this.members()[i];
      if (q) this.setValues({ [memberName(i)]: neg(q) });
    });
    pick.append(negate);
    controls.append(presets, pick);

    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "ra-stage scene-stage";
    for (let i = 0; i < MEMBERS; i++) {
      const label = document.createElement("span");
      label.className = "ra-label";
      label.setAttribute("aria-hidden", "true");
      label.textContent = String(i + 1);
      place(label, MEMBER_AT[i] ?? { x: 0, y: 0 }, -0.62);
      this.labels.push(label);
      this.stage.append(label);
    }
    const markleyLabel = document.createElement("span");
    markleyLabel.className = "ra-label ra-label-markley";
    markleyLabel.setAttribute("aria-hidden", "true");
    markleyLabel.textContent = "Markley";
    place(markleyLabel, MARKLEY_AT, -0.8);
    this.naiveLabel.className = "ra-label ra-label-naive";
    this.naiveLabel.setAttribute("aria-hidden", "true");
    place(this.naiveLabel, NAIVE_AT, -0.8);
    this.stage.append(markleyLabel, this.naiveLabel);

    wireStage<Drag>(this.stage, {
      label: "Six aeroplanes on a ring and their two means in the middle",
      key: (e) => {
        this.onKey(e);
      },
      press: (e) => this.onPointerDown(e),
      move: (e, d) => {
        this.onPointerMove(e, d);
      },
    });

    this.readout.className = "ra-readout";
    this.readout.setAttribute("aria-label", "Values");
    const layout = document.createElement("div");
    layout.className = "ra-layout";
    layout.append(this.stage, this.readout);
    this.body.append(controls, layout);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the chosen member by 5°; Shift+arrows turn the view. Drag a plane to turn it, drag elsewhere to turn the view.",
    );
    this.buildScene();
  }

  private buildScene(): void {
    const geometry = aeroplaneGeometry();
    const world = new Group();
    const coloured = new MeshLambertMaterial({ vertexColors: true });
    this.planes = MEMBER_AT.map((at) => {
      const m = new Mesh(geometry, coloured);
      m.position.set(at.x, at.y, 0);
      m.scale.setScalar(MEMBER_SCALE);
      world.add(m);
      return m;
    });
    this.markleyPlane = new Mesh(geometry, new MeshLambertMaterial({ color: MARKLEY_COLOUR }));
    this.markleyPlane.position.set(MARKLEY_AT.x, MARKLEY_AT.y, 0);
    this.markleyPlane.scale.setScalar(MEAN_SCALE);
    this.naivePlane = new Mesh(geometry, new MeshLambertMaterial({ color: NAIVE_COLOUR }));
    this.naivePlane.position.set(NAIVE_AT.x, NAIVE_AT.y, 0);
    this.naivePlane.scale.setScalar(MEAN_SCALE);
    world.add(this.markleyPlane, this.naivePlane);
    this.view = new SceneView(this.stage, {
      name: "rotation-average",
      halfHeight: HALF_HEIGHT,
      label:
        "Six aeroplanes, the members of the cluster, on a ring; in the middle Markley's mean in teal and the naive mean in magenta",
      beforeRender: () => {
        this.place();
      },
    });
    this.view.scene.add(world);
    this.view.requestRender();
  }

  /** Turns the planes to the current state: runs inside a frame, only when one is drawn. */
  private place(): void {
    const members = this.members();
    const m = meansOf(members);
    members.forEach((q, i) => {
      const plane = this.planes[i];
      if (plane) toThree(mul(this.viewQuat, q), plane.quaternion);
    });
    if (this.markleyPlane) toThree(mul(this.viewQuat, m.markley), this.markleyPlane.quaternion);
    if (this.naivePlane) {
      this.naivePlane.visible = m.naive !== undefined;
      if (m.naive) toThree(mul(this.viewQuat, m.naive), this.naivePlane.quaternion);
    }
  }

  protected update(): void {
    const members = this.members();
    const m = meansOf(members);
    this.readout.replaceChildren(
      ...readoutLines(members, m).map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.labels.forEach((l, i) => l.classList.toggle("is-selected", i === this.selected));
    this.naiveLabel.textContent = m.naive === undefined ? "naive: none" : "naive";
    for (const [p, b] of this.presetButtons) {
      const fromPreset = this.preset === p && members.every((_, i) => this.text(memberName(i)) === "0");
      b.setAttribute("aria-pressed", String(fromPreset));
    }
    this.view?.requestRender();
  }

  protected describe(): string {
    const members = this.members();
    const m = meansOf(members);
    return describe(m, countOtherSide(members, m.markley));
  }

  private choosePreset(p: Preset): void {
    const zeros = Object.fromEntries(MEMBER_NAMES.map((name) => [name, ZERO]));
    const texts = Object.fromEntries(MEMBER_NAMES.map((name) => [name, "0"]));
    this.setValues({ ...zeros, preset: p }, texts);
  }

  private select(i: number): void {
    this.selected = i;
    const radio = this.radios[i];
    if (radio && !radio.checked) radio.checked = true;
    this.labels.forEach((l, k) => l.classList.toggle("is-selected", k === i));
  }

  /** Turns member i by a camera-space turn: seen through the view, conj(view) · turn · view. */
  private turnMember(i: number, start: Quat, turn: Quat): void {
    const world = mul(conj(this.viewQuat), mul(turn, this.viewQuat));
    this.setValues({ [memberName(i)]: normalize(mul(world, start)) });
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    if (e.shiftKey) {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 3 * KEY_STEP));
      this.view?.requestRender();
      return;
    }
    const q = this.members()[this.selected];
    if (q) this.turnMember(this.selected, q, keyTurn(e.key, KEY_STEP));
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    const member = memberAt(p);
    if (member !== undefined) {
      this.select(member);
      const start = this.members()[member] ?? START_VIEW;
      return { pointer: e.pointerId, member, from: p, start, centre: MEMBER_AT[member] ?? p };
    }
    return { pointer: e.pointerId, member, from: p, start: this.viewQuat, centre: { x: 0, y: 0 } };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.member !== undefined) {
      const rel = (q: Point): Point => ({ x: q.x - d.centre.x, y: q.y - d.centre.y });
      this.turnMember(d.member, d.start, arcballTurn(rel(d.from), rel(p), MEMBER_BALL));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, HALF_HEIGHT));
      this.view.requestRender();
    }
  }
}

/** Puts an overlay label at camera point `at`, `dy` units below it, in units of the stage's height. */
function place(el: HTMLElement, at: Point, dy: number): void {
  const unit = 100 / (2 * HALF_HEIGHT);
  el.style.left = `calc(50% + ${(at.x * unit).toFixed(3)}cqh)`;
  el.style.top = `calc(50% - ${((at.y + dy) * unit).toFixed(3)}cqh)`;
}

defineWidget("rotation-average", RotationAverage);

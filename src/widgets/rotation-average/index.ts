/**
 * <rotation-average preset="tight">: six orientations, each turned by its own arcball, and
 * their mean two ways: Markley's eigenvector mean, blind to the sign each member is stored
 * with, and the naive normalized sum of components, which breaks when the members straddle
 * q and −q. Both means are drawn side by side in the middle of the ring, in their own
 * colours, with the angle between them in the readout.
 */
import "./rotation-average.css";
import type { Quat } from "../../math/quat";
import { conj, mul, neg, normalize, quat } from "../../math/quat";
import { arcballTurn, dragView, keyTurn } from "../../scene/arcball";
import type { KeyHelp } from "../base";
import { defineWidget } from "../base";
import type { CodeRotation } from "../kit/code";
import type { RadioGroup } from "../kit/controls";
import { radioGroup } from "../kit/controls";
import { button, el } from "../kit/dom";
import { RAD_PER_DEG } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import { ROTATION_AVERAGE_KEYS, summarizeRotationAverage } from "../kit/summaries/rotation-average";
import type { Preset } from "./cluster";
import { MEMBERS, PRESETS, countOtherSide, describe, meansOf, memberOf, readoutLines } from "./cluster";
import type { Point } from "./layout";
import { HALF_HEIGHT, MARKLEY_AT, MEMBER_AT, MEMBER_BALL, NAIVE_AT, START_VIEW, memberAt } from "./layout";
import { ClusterScene } from "./scene";

/** One arrow key turns the selected member by 5°: 18 presses make a quarter turn. */
const KEY_STEP = 5 * RAD_PER_DEG;
const ZERO: Quat = quat(0, 0, 0, 0);
const PRESET_LABELS: Readonly<Record<Preset, string>> = {
  tight: "Tight cluster",
  wide: "Wide cluster",
  straddle: "Straddling q and −q",
};

/** What a drag on the stage remembers. */
interface Drag {
  readonly pointer: number;
  readonly member: number | undefined;
  readonly from: Point;
  readonly start: Quat;
  readonly centre: Point;
}

/** The attribute that stores member i (from 0): q1 … q6. */
const MEMBER_NAMES = ["q1", "q2", "q3", "q4", "q5", "q6"] as const;
type MemberName = (typeof MEMBER_NAMES)[number];

function memberName(i: number): MemberName {
  const name = MEMBER_NAMES[i];
  if (name === undefined) throw new RangeError(`no member ${i + 1}: the cluster has ${MEMBERS}`);
  return name;
}

/** A label over the picture, for the eye: the readout says the same in words. */
function overlay(className: string, text: string, at: Point, dy: number): HTMLSpanElement {
  const label = el("span", { className, text, attrs: { "aria-hidden": "true" } });
  // Placed in units of the stage's height (cqh), as the camera's scene units are.
  const unit = 100 / (2 * HALF_HEIGHT);
  label.style.left = `calc(50% + ${(at.x * unit).toFixed(3)}cqh)`;
  label.style.top = `calc(50% - ${((at.y + dy) * unit).toFixed(3)}cqh)`;
  return label;
}

class RotationAverage extends SceneWidget<"rotation-average", Drag> {
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = el("div", { className: "ra-stage kit-stage scene-stage" });
  private readonly readout = el("ul", {
    className: "ra-readout kit-values",
    attrs: { "aria-label": "Values" },
  });
  private readonly labels = MEMBER_AT.map((at, i) => overlay("ra-label", String(i + 1), at, -0.62));
  private readonly naiveLabel = overlay("ra-label ra-label-naive", "", NAIVE_AT, -0.8);
  private readonly presetButtons = new Map<Preset, HTMLButtonElement>();
  private pick: RadioGroup<string> | undefined;
  private selected = 0;
  protected override viewQuat: Quat = START_VIEW;
  private objects: ClusterScene | undefined;

  constructor() {
    super("rotation-average");
  }

  private get preset(): Preset {
    const p = this.state.preset;
    return (PRESETS as readonly string[]).includes(p) ? p : "tight";
  }

  private members(): Quat[] {
    return Array.from({ length: MEMBERS }, (_, i) => memberOf(this.preset, this.state[memberName(i)], i));
  }

  protected setup(): void {
    const presets = el("div", {
      className: "ra-presets",
      attrs: { role: "group", "aria-label": "Preset clusters" },
    });
    for (const p of PRESETS) {
      const b = button(PRESET_LABELS[p], "", () => {
        this.choosePreset(p);
      });
      b.dataset.preset = p;
      this.presetButtons.set(p, b);
      presets.append(b);
    }
    this.pick = radioGroup({
      name: `${this.widgetId}-member`,
      legend: "Member to turn",
      className: "ra-pick",
      choices: MEMBER_AT.map((_, i) => ({ value: String(i), label: String(i + 1) })),
      onChange: (value) => {
        this.select(Number(value));
      },
    });
    this.pick.set(String(this.selected));
    this.pick.fieldset.append(
      button("Store it as −q", "ra-negate", () => {
        const i = this.selected;
        const q = this.members()[i];
        if (q) this.setValues({ [memberName(i)]: neg(q) });
      }),
    );
    const controls = el("div", { className: "ra-controls kit-controls" }, presets, this.pick.fieldset);
    this.stage.append(
      ...this.labels,
      overlay("ra-label ra-label-markley", "Markley", MARKLEY_AT, -0.8),
      this.naiveLabel,
    );
    this.body.append(controls, el("div", { className: "ra-layout" }, this.stage, this.readout));
    this.takeInput(this.stage, "Six aeroplanes on a ring and their two means in the middle");
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the chosen member by 5°; Shift+arrows turn the view. Drag a plane to turn it, drag elsewhere to turn the view.",
    );
    this.addScene(
      this.stage,
      {
        name: "rotation-average",
        halfHeight: HALF_HEIGHT,
        label:
          "Six aeroplanes, the members of the cluster, on a ring; in the middle Markley's mean in teal and the naive mean in magenta",
        beforeRender: () => {
          const members = this.members();
          this.objects?.place(this.viewQuat, members, meansOf(members));
        },
      },
      (view) => {
        this.objects = new ClusterScene();
        view.scene.add(this.objects.world);
      },
    );
  }

  protected update(): void {
    const members = this.members();
    const m = meansOf(members);
    this.readout.replaceChildren(
      ...readoutLines(members, m).map((l) => el("li", { text: l.text, attrs: { "data-value": l.name } })),
    );
    this.labels.forEach((l, i) => l.classList.toggle("is-selected", i === this.selected));
    this.naiveLabel.textContent = m.naive === undefined ? "naive: none" : "naive";
    for (const [p, b] of this.presetButtons) {
      const fromPreset = this.preset === p && members.every((_, i) => this.text(memberName(i)) === "0");
      b.setAttribute("aria-pressed", String(fromPreset));
    }
    this.requestRender();
  }

  protected describe(): string {
    const members = this.members();
    const m = meansOf(members);
    return describe(m, countOtherSide(members, m.markley));
  }

  protected override summary(): readonly string[] {
    const members = this.members();
    const m = meansOf(members);
    return summarizeRotationAverage({
      markley: m.markley,
      between: m.between,
      spread: m.spread,
      otherSide: countOtherSide(members, m.markley),
      members: members.length,
      selected: this.selected,
      selectedQuat: members[this.selected] ?? m.markley,
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return ROTATION_AVERAGE_KEYS;
  }

  private choosePreset(p: Preset): void {
    const zeros = Object.fromEntries(MEMBER_NAMES.map((name) => [name, ZERO]));
    const texts = Object.fromEntries(MEMBER_NAMES.map((name) => [name, "0"]));
    this.setValues({ ...zeros, preset: p }, texts);
  }

  private select(i: number): void {
    this.selected = i;
    this.pick?.set(String(i));
    this.labels.forEach((l, k) => l.classList.toggle("is-selected", k === i));
    // The summary says which member the arrows turn.
    this.changed();
  }

  /** Turns member i by a camera-space turn: seen through the view, conj(view) · turn · view. */
  private turnMember(i: number, start: Quat, turn: Quat): void {
    const world = mul(conj(this.viewQuat), mul(turn, this.viewQuat));
    this.setValues({ [memberName(i)]: normalize(mul(world, start)) });
  }

  protected override stageKey(e: KeyboardEvent): void {
    const key = this.arrowKey(e, 3 * KEY_STEP);
    const q = this.members()[this.selected];
    if (key && q) this.turnMember(this.selected, q, keyTurn(key, KEY_STEP));
  }

  protected override stagePress(e: PointerEvent): Drag | undefined {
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

  protected override stageMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.member !== undefined) {
      const rel = (q: Point): Point => ({ x: q.x - d.centre.x, y: q.y - d.centre.y });
      this.turnMember(d.member, d.start, arcballTurn(rel(d.from), rel(p), MEMBER_BALL));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, HALF_HEIGHT));
      this.requestRender();
      // Where the planes point on the screen, and the viewpoint, changed: said once the drag ends.
      this.changed();
    }
  }

  /** Copy as code: Markley's mean of the cluster. */
  override codeRotations(): readonly CodeRotation[] {
    return [{ name: "mean", q: meansOf(this.members()).markley }];
  }
}

defineWidget("rotation-average", RotationAverage);

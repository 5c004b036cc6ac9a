/**
 * <convention-table yaw="60" pitch="30" roll="45">: one rotation, set as the course's yaw,
 * pitch and roll, written in every preset convention side by side (this course, three.js,
 * Unity, Blender, ROS), the row of the toolbar's convention highlighted; and the three
 * classic mistakes, each as an aeroplane beside the pose meant and in words. The numbers
 * are src/math's (facts.ts); the words kit/summaries/convention-table.ts's.
 */
import "./convention-table.css";
import { PRESETS } from "../../math/convention";
import type { Quat } from "../../math/quat";
import { arcballTurn, dragView } from "../../scene/arcball";
import type { KeyHelp, StepPosition } from "../base";
import { defineWidget } from "../base";
import type { Range } from "../kit/controls";
import { range } from "../kit/controls";
import type { CodeRotation } from "../kit/code";
import { activeConvention, conventionName } from "../kit/convention";
import { el } from "../kit/dom";
import { titledFold } from "../kit/fold";
import { RAD_PER_DEG, showAngle, showQuat } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";
import type { ConventionTableFacts, MistakeFacts } from "../kit/summaries/convention-table";
import {
  CONVENTION_TABLE,
  CONVENTION_TABLE_KEYS,
  mistakeLabel,
  mistakeText,
  offLabel,
  summarizeConventionTable,
  tableCaption,
} from "../kit/summaries/convention-table";
import type { Angles } from "./facts";
import { MISTAKE_IDS, conventionRows, meant, mistakes } from "./facts";
import { quatToConvention } from "../../math/convention";
import type { GridParts } from "./scene";
import { HALF_HEIGHT, START_VIEW, buildGrid, placeGrid } from "./scene";
import { conventionTable } from "./table";

const ANGLES = ["yaw", "pitch", "roll"] as const;
const ANGLE_LABELS = { yaw: "Yaw", pitch: "Pitch", roll: "Roll" } as const;
/** Shift+arrow (or any arrow on the view) turns the view by 15°. */
const VIEW_STEP = 15 * RAD_PER_DEG;

interface Drag {
  readonly pointer: number;
  readonly from: { x: number; y: number };
  readonly start: Quat;
}

class ConventionTableWidget extends SceneWidget<"convention-table", Drag> {
  private readonly sliders = new Map<(typeof ANGLES)[number], Range>();
  private readonly table = conventionTable();
  private readonly stage = el("div", { className: "ct-stage kit-stage-square scene-stage" });
  private readonly labels = el("div", { className: "ct-labels", attrs: { "aria-hidden": "true" } });
  private readonly items = el("ol", { className: "ct-mistake-list" });
  protected override viewQuat: Quat = START_VIEW;
  private grid: GridParts | undefined;
  /**
   * The clicker's part of the widget on a slide, where the table and the aeroplanes do not fit
   * together at 24 px: 0 the table, 1 the aeroplanes. Not state: the reading view shows both.
   */
  private slidePart: 0 | 1 = 0;

  constructor() {
    super("convention-table");
    this.takeInput(this.stage, CONVENTION_TABLE.viewLabel);
  }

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
    this.changed();
  }

  private angles(): Angles {
    return { yaw: this.state.yaw, pitch: this.state.pitch, roll: this.state.roll };
  }

  protected setup(): void {
    // The build's TeX of the table (prerender.ts), for before the script: the real table replaces it.
    this.querySelector(":scope > .widget-prerendered")?.remove();
    const controls = el("div", { className: "ct-controls kit-controls" });
    for (const name of ANGLES) {
      const slider = range({
        id: `${this.widgetId}-${name}`,
        label: ANGLE_LABELS[name],
        className: "ct-slider",
        min: -180,
        max: 180,
        step: 1,
        show: showAngle,
        onInput: (value) => {
          this.setValues({ [name]: value });
        },
      });
      this.sliders.set(name, slider);
      controls.append(slider.row);
    }
    const meantCell = el(
      "span",
      { className: "ct-label" },
      el("span", { className: "ct-label-name", text: CONVENTION_TABLE.meantTitle }),
    );
    // A slide shows only "1." and "off by 91°": the names are on the next slide, at 24 px.
    const cells = MISTAKE_IDS.map((id) => {
      const [number, title] = mistakeLabel(id);
      return el(
        "span",
        { className: "ct-label" },
        el(
          "span",
          { className: "ct-label-name" },
          number,
          el("span", { className: "ct-label-title", text: title }),
        ),
        el("span", { className: "ct-label-off" }),
      );
    });
    this.labels.append(meantCell, ...cells);
    const mistakesPanel = titledFold(CONVENTION_TABLE.mistakesTitle, "ct-mistakes", this.items);
    this.body.append(
      el("div", { className: "ct-table-wrap" }, this.table.table),
      controls,
      el("div", { className: "ct-layout kit-layout" }, this.stage, mistakesPanel),
    );
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the view of the four aeroplanes by 15°; drag to turn it freely.",
    );
    this.addScene(
      this.stage,
      {
        name: "convention-table",
        halfHeight: HALF_HEIGHT,
        label: CONVENTION_TABLE.viewLabel,
        beforeRender: () => {
          if (this.grid && this.view) placeGrid(this.grid, this.poses(), this.viewQuat, this.view.camera);
        },
      },
      (view) => {
        this.grid = buildGrid(view);
        // The names sit over the canvas, so they go after it.
        this.stage.append(this.labels);
      },
    );
  }

  private poses(): Quat[] {
    const a = this.angles();
    return [meant(a), ...mistakes(a).map((m) => m.pose)];
  }

  private mistakeFacts(): MistakeFacts[] {
    const q = meant(this.angles());
    return mistakes(this.angles()).map((m) => ({ ...m, meant: q, view: this.viewQuat }));
  }

  protected update(): void {
    this.dataset.slidePart = this.slidePart === 0 ? "table" : "mistakes";
    const a = this.angles();
    for (const name of ANGLES) this.sliders.get(name)?.set(a[name]);
    const q = meant(a);
    // The base redraws after every switch of the toolbar's convention: the highlight follows it.
    this.table.show(tableCaption(a), conventionRows(q, activeConvention()));
    const facts = this.mistakeFacts();
    const wLast = quatToConvention(q, PRESETS.three);
    this.items.replaceChildren(
      ...facts.map((m) =>
        el(
          "li",
          { attrs: { "data-mistake": m.id } },
          el("strong", { text: CONVENTION_TABLE.titles[m.id] }),
          " ",
          mistakeText(m, a, wLast),
        ),
      ),
    );
    facts.forEach((m, k) => {
      const off = this.labels.children[k + 1]?.querySelector(".ct-label-off");
      if (off) off.textContent = offLabel(m.off);
    });
    this.requestRender();
  }

  protected describe(): string {
    const a = this.angles();
    const q = meant(a);
    const off = mistakes(a).map((m) => `${mistakeLabel(m.id).join("")}: ${offLabel(m.off)}`);
    return `Yaw ${showAngle(a.yaw)}, pitch ${showAngle(a.pitch)}, roll ${showAngle(a.roll)}: q = ${showQuat(q)} (w, x, y, z). ${off.join("; ")}.`;
  }

  protected override summary(): readonly string[] {
    const a = this.angles();
    const facts: ConventionTableFacts = {
      angles: a,
      meant: meant(a),
      activeName: conventionName(activeConvention()),
      mistakes: this.mistakeFacts(),
      view: this.viewQuat,
    };
    return summarizeConventionTable(facts);
  }

  override stepPosition(): StepPosition {
    return { at: this.slidePart, of: 1 };
  }

  override step(direction: 1 | -1): boolean {
    const next = this.slidePart + direction;
    if (next !== 0 && next !== 1) return false;
    this.slidePart = next;
    this.update();
    return true;
  }

  /** The rotation meant: "Copy as code" writes it for each tool, converted as the table does. */
  override codeRotations(): readonly CodeRotation[] {
    return [{ name: "q", q: meant(this.angles()) }];
  }

  override keyHelp(): readonly KeyHelp[] {
    return CONVENTION_TABLE_KEYS;
  }
}

defineWidget("convention-table", ConventionTableWidget);

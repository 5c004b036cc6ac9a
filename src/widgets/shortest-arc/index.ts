/**
 * <shortest-arc a="1,0,0" b="0,1,0">: the shortest-arc quaternion that turns â onto b̂
 * (src/math's fromTo). The two directions are dragged on a sphere (or turned with the arrow
 * keys, or typed); the great-circle arc, the axis r̂ and optionally an aeroplane show q, the
 * readouts give q both ways of lesson 5, and a float32 panel compares the arccos way with
 * Melax's trick near parallel and near antiparallel. Dragging away from the tips turns the
 * view (an arcball).
 */
import "./shortest-arc.css";
import {
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  TorusGeometry,
  WireframeGeometry,
} from "three";
import { parseVec3 } from "../../math/parse";
import type { Quat } from "../../math/quat";
import { fromAxisAngle, fromTo, mul, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import {
  arcballTurn,
  dragView,
  isArrowKey,
  keyTurn,
  turnInView,
  worldDirectionAt,
} from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { disposeWhenGone, wireStage } from "../../scene/stage";
import { frameLog } from "../../scene/frame-log";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { LiveTex } from "../live-tex";
import type { End, Method, SweepPoint } from "./float32";
import { sweep } from "./float32";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "./layout";
import {
  FAIL_Y,
  PANEL,
  findings,
  pairMark,
  seriesMarks,
  seriesPath,
  showDegShort,
  showError,
  summary,
  tableRows,
  xTicks,
  yTicks,
} from "./plot";
import type { ReadoutLine, ShortestArcState } from "./readout";
import {
  DEG,
  caseSentence,
  describeState,
  readoutLines,
  readoutTex,
  roundDirection,
  show32,
  showSci,
  stateOf,
} from "./readout";

/** A press this close to an arrow tip (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.35;
/** One arrow key turns the selected direction by this much: 5°, 18 presses a quarter turn. */
const KEY_STEP = 5 * DEG;
const ARC_POINTS = 97;
/** The presets' small angles: 0.005° ≈ 8.7 × 10⁻⁵ rad, where float32 rounds â·b̂ to exactly ±1. */
const NEAR_DEG = 0.005;
const SVG = "http://www.w3.org/2000/svg";

const COLOUR = { a: 0x1f6fd0, b: 0xc2410c, arc: 0x2a9d4b, axis: 0x7b2cbf } as const;

type Which = "a" | "b";

/** The plot's series are the same for every widget on the page: computed once, when first needed. */
let series: { parallel: SweepPoint[]; antiparallel: SweepPoint[] } | undefined;
function plotSeries(): { parallel: SweepPoint[]; antiparallel: SweepPoint[] } {
  if (!series) {
    const start = performance.now();
    series = { parallel: sweep("parallel"), antiparallel: sweep("antiparallel") };
    // Its cost is paid once per page, in the widget's setup: measured, so that it stays small.
    performance.measure("sweep:shortest-arc", { start, end: performance.now() });
  }
  return series;
}

function svg<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Readonly<Record<string, string | number>> = {},
  cls?: string,
): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (cls !== undefined) e.setAttribute("class", cls);
  return e;
}

function html<K extends keyof HTMLElementTagNameMap>(
  name: K,
  cls?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(name);
  if (cls !== undefined) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** An arrow from the origin along +Y, of length SPHERE; turned onto its direction each frame. */
function buildArrow(colour: number, ring: boolean): Group {
  const material = new MeshBasicMaterial({ color: colour });
  const head = 0.22;
  const shaft = new Mesh(new CylinderGeometry(0.03, 0.03, SPHERE - head, 10), material);
  shaft.position.y = (SPHERE - head) / 2;
  const cone = new Mesh(new ConeGeometry(0.085, head, 18), material);
  cone.position.y = SPHERE - head / 2;
  const arrow = new Group();
  arrow.add(shaft, cone);
  if (ring) {
    // b's collar: the two arrows differ in shape as well as colour.
    const collar = new Mesh(new TorusGeometry(0.11, 0.022, 8, 24), material);
    collar.rotation.x = Math.PI / 2;
    collar.position.y = SPHERE - head - 0.03;
    arrow.add(collar);
  }
  return arrow;
}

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

interface Field {
  readonly input: HTMLInputElement;
  readonly error: HTMLParagraphElement;
}

interface PanelParts {
  readonly svg: SVGSVGElement;
  readonly line: SVGLineElement;
  readonly marks: Record<Method, SVGElement>;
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

class ShortestArc extends WidgetElement<"shortest-arc"> {
  private view: SceneView | undefined;
  // scene-stage: the look every 3D stage shares (src/scene/stage.css).
  private readonly stage = html("div", "sa-stage scene-stage");
  private readonly fields = new Map<Which, Field>();
  private readonly pick = new Map<Which, HTMLInputElement>();
  private readonly planeBox = html("input");
  private readonly tex = html("div", "sa-tex");
  private readonly caseText = html("p", "sa-case");
  private readonly textReadout = html("ul", "sa-text visually-hidden");
  private readonly table32 = html("table", "sa-table32");
  private readonly cells32 = new Map<string, HTMLTableCellElement>();
  private readonly panels = new Map<End, PanelParts>();
  private readonly pairNote = html("p", "sa-pair-note");
  private liveTex: LiveTex | undefined;
  private selected: Which = "b";

  private viewQuat: Quat = START_VIEW;
  private readonly input = wireStage<Drag>(this.stage, {
    label: "The directions a and b on their sphere, the arc between them and its axis",
    key: (e) => {
      this.onKey(e);
    },
    press: (e) => this.onPointerDown(e),
    move: (e, d) => {
      this.onPointerMove(e, d);
    },
    end: () => {
      // The last typesetting of a drag may have been skipped by the throttle.
      this.liveTex?.update(false);
    },
  });

  private world = new Group();
  private arrows: Record<Which, Group> = { a: new Group(), b: new Group() };
  private axisGroup = new Group();
  private plane = new Group();
  private ghost = new Group();
  private arc = new Line(new BufferGeometry(), new LineBasicMaterial({ color: COLOUR.arc }));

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

  override connectedCallback(): void {
    super.connectedCallback();
    // Moved in the DOM after being disposed: build the picture again.
    if (this.view === undefined && this.stage.isConnected) this.buildScene();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    disposeWhenGone(this, () => {
      this.view?.dispose();
      this.view = undefined;
    });
  }

  /* ------------------------------------------------------------------ setup */

  protected setup(): void {
    this.liveTex = new LiveTex(this.tex, this, () => {
      const s = this.arcState();
      return {
        tex: readoutTex(s),
        text: readoutLines(s)
          .map((l) => l.text)
          .join("; "),
      };
    });

    const controls = html("div", "sa-controls");
    controls.append(this.vectorField("a"), this.vectorField("b"), this.pickGroup(), this.planeToggle());

    const presets = html("div", "sa-presets");
    presets.setAttribute("role", "group");
    presets.setAttribute("aria-label", "Presets for b, from the current a");
    presets.append(
      this.preset("Perpendicular", "b at 90° from a", () => V.perpendicular(this.a)),
      this.preset(`Near parallel (${NEAR_DEG}°)`, `b at ${NEAR_DEG}° from a`, () =>
        this.turnedFromA(NEAR_DEG),
      ),
      this.preset("Antiparallel (180°)", "b exactly opposite a", () => V.neg(this.a)),
      this.preset(
        `Near antiparallel (180° \u2212 ${NEAR_DEG}°)`,
        `b at ${NEAR_DEG}° from the direction opposite a`,
        () => this.turnedFromA(180 - NEAR_DEG),
      ),
    );

    const legend = html("ul", "sa-legend");
    legend.setAttribute("aria-label", "What the 3D view shows");
    for (const [cls, text] of [
      ["sa-key-a", "a: blue arrow"],
      ["sa-key-b", "b: orange arrow with a collar"],
      ["sa-key-arc", "the arc from â to b̂: green"],
      ["sa-key-axis", "the axis r̂: purple rod"],
    ] as const) {
      const li = html("li", cls);
      li.append(html("span", "sa-swatch"), document.createTextNode(text));
      legend.append(li);
    }

    this.textReadout.setAttribute("aria-label", "Values");
    const readouts = html("div", "sa-readouts");
    readouts.append(this.tex, this.caseText, this.textReadout);
    const figure3d = html("div", "sa-view");
    figure3d.append(this.stage, legend);
    const layout = html("div", "sa-layout");
    layout.append(figure3d, readouts);

    this.body.append(controls, presets, layout, this.float32Panel());
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the selected direction (a or b; Space switches) by 5° about the screen's axes; Shift+arrows turn the view. Drag a tip to move it, drag elsewhere to turn the view.",
    );
    this.buildScene();
  }

  private vectorField(which: Which): HTMLDivElement {
    const id = `${this.widgetId}-${which}`;
    const wrap = html("div", "sa-field");
    const label = html("label", undefined, `${which} = x, y, z`);
    label.htmlFor = id;
    const input = html("input");
    input.id = id;
    input.type = "text";
    input.spellcheck = false;
    input.autocomplete = "off";
    const error = html("p", "sa-error");
    error.id = `${id}-error`;
    error.setAttribute("aria-live", "polite");
    input.setAttribute("aria-describedby", error.id);
    const commit = (): void => {
      this.typeVector(which, input.value);
    };
    input.addEventListener("change", commit);
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
    });
    wrap.append(label, input, error);
    this.fields.set(which, { input, error });
    return wrap;
  }

  private pickGroup(): HTMLFieldSetElement {
    const set = html("fieldset", "sa-pick");
    set.append(html("legend", undefined, "Arrow keys move"));
    for (const which of ["a", "b"] as const) {
      const label = html("label");
      const radio = html("input");
      radio.type = "radio";
      radio.name = `${this.widgetId}-pick`;
      radio.value = which;
      radio.checked = which === this.selected;
      radio.addEventListener("change", () => {
        if (radio.checked) this.select(which);
      });
      label.append(radio, document.createTextNode(` ${which}`));
      set.append(label);
      this.pick.set(which, radio);
    }
    return set;
  }

  private planeToggle(): HTMLLabelElement {
    const label = html("label", "sa-check");
    this.planeBox.type = "checkbox";
    this.planeBox.addEventListener("change", () => {
      this.setValues({ plane: this.planeBox.checked });
    });
    label.append(this.planeBox, document.createTextNode(" Aeroplane turned by q"));
    return label;
  }

  private preset(text: string, title: string, target: () => Vec3): HTMLButtonElement {
    const button = html("button", "sa-preset", text);
    button.type = "button";
    button.setAttribute("aria-label", `${text}: ${title}`);
    button.addEventListener("click", () => {
      this.setB(target());
    });
    return button;
  }

  /** â turned by `deg` towards perpendicular(â): the presets' near-parallel and near-antiparallel b. */
  private turnedFromA(deg: number): Vec3 {
    const ah = V.normalize(this.a);
    const axis = V.normalize(V.cross(ah, V.perpendicular(ah)));
    return rotate(fromAxisAngle(axis, deg * DEG), ah);
  }

  /** b as the presets give it: full precision, since 0.005° lives in the ninth decimal. */
  private setB(v: Vec3): void {
    this.setValues({ b: v });
    this.clearError("b");
  }

  private float32Panel(): HTMLElement {
    const section = html("div", "sa-f32");
    section.append(
      html("p", "sa-f32-title", "Float32: the arccos way against Melax's trick"),
      html(
        "p",
        "sa-f32-intro",
        "Both formulas as a float32 program runs them, rounded to float32 after every operation (Math.fround after each product, sum, quotient, square root, acos, sin and cos). The error is how far the practical formula q â q* then puts â from b̂, |q₃₂ â q₃₂* − b̂|, computed exactly: it counts a wrong direction (in radians) and a wrong length (a non-unit q stretches).",
      ),
    );

    const caption = html("caption", undefined, "This pair, in float32");
    // Methods across, quantities down: two columns of wrapped components fit a phone.
    const head = html("thead");
    const hr = html("tr");
    hr.append(html("td"));
    for (const [method, name] of [
      ["arccos", "The arccos way"],
      ["melax", "Melax's trick"],
    ] as const) {
      const th = html("th", `sa-col-${method}`, name);
      th.scope = "col";
      hr.append(th);
    }
    head.append(hr);
    const bodyRows = html("tbody");
    for (const [row, name] of [
      ["q", "q₃₂"],
      ["norm", "|q₃₂|"],
      ["error", "error"],
    ] as const) {
      const tr = html("tr");
      const th = html("th", undefined, name);
      th.scope = "row";
      tr.append(th);
      for (const method of ["arccos", "melax"] as const) {
        const td = html("td");
        this.cells32.set(`${method}.${row}`, td);
        tr.append(td);
      }
      bodyRows.append(tr);
    }
    this.table32.append(caption, head, bodyRows);

    const { parallel, antiparallel } = plotSeries();
    const said = summary(findings(parallel, antiparallel));
    const figure = html("figure", "sa-plot");
    const panels = html("div", "sa-panels");
    panels.append(
      this.plotPanel("parallel", parallel, "Near parallel: θ → 0°", "θ, degrees (log scale)"),
      this.plotPanel(
        "antiparallel",
        antiparallel,
        "Near antiparallel: θ → 180°",
        "180° − θ, degrees (log scale)",
      ),
    );
    const legend = html("ul", "sa-plot-legend");
    for (const [cls, text] of [
      ["sa-leg-arccos", "the arccos way (solid line, circles)"],
      ["sa-leg-melax", "Melax's trick (dashed line, squares)"],
      ["sa-leg-pair", "this pair (the open marks on the dotted line)"],
    ] as const) {
      const li = html("li", cls);
      li.append(html("span", "sa-leg-swatch"), document.createTextNode(text));
      legend.append(li);
    }
    const caption2 = html("figcaption");
    caption2.append(
      html(
        "p",
        "sa-plot-how",
        "Each point is the median error over 15 pairs in random directions at that angle; errors above the plot's top say the method gave no number at all (∞ or NaN).",
      ),
      html("p", "sa-finding", said.parallel),
      html("p", "sa-finding", said.antiparallel),
    );
    figure.append(panels, legend, this.pairNote, caption2, this.seriesTable(parallel, antiparallel));
    section.append(this.table32, figure);
    return section;
  }

  private plotPanel(end: End, points: readonly SweepPoint[], title: string, xLabel: string): HTMLElement {
    const wrap = html("div", "sa-panel");
    const titleId = `${this.widgetId}-plot-${end}`;
    const heading = html("p", "sa-panel-title", title);
    heading.id = titleId;
    const root = svg("svg", { viewBox: `0 0 ${PANEL.width} ${PANEL.height}`, role: "img" }, "sa-svg");
    root.setAttribute(
      "aria-label",
      `${title}. The error of each method against the angle, both on log scales; the summary and the table below give the values.`,
    );
    const right = PANEL.width - PANEL.right;
    const bottom = PANEL.height - PANEL.bottom;
    const grid = svg("g", {}, "sa-grid");
    for (const t of xTicks()) {
      grid.append(svg("line", { x1: t.at, x2: t.at, y1: PANEL.top, y2: bottom }));
      if (t.label !== "") {
        const label = svg("text", { x: t.at, y: bottom + 14, "text-anchor": "middle" }, "sa-tick");
        label.textContent = t.label;
        grid.append(label);
      }
    }
    for (const t of yTicks()) {
      grid.append(svg("line", { x1: PANEL.left, x2: right, y1: t.at, y2: t.at }));
      if (t.label !== "") {
        const label = svg("text", { x: PANEL.left - 5, y: t.at + 4, "text-anchor": "end" }, "sa-tick");
        label.textContent = t.label;
        grid.append(label);
      }
    }
    const frame = svg(
      "rect",
      { x: PANEL.left, y: PANEL.top, width: right - PANEL.left, height: bottom - PANEL.top },
      "sa-frame",
    );
    const failLabel = svg("text", { x: PANEL.left - 5, y: FAIL_Y + 4, "text-anchor": "end" }, "sa-tick");
    failLabel.textContent = "fails";
    const failLine = svg("line", { x1: PANEL.left, x2: right, y1: FAIL_Y, y2: FAIL_Y }, "sa-fail-line");
    const xTitle = svg(
      "text",
      { x: (PANEL.left + right) / 2, y: PANEL.height - 6, "text-anchor": "middle" },
      "sa-axis-title",
    );
    xTitle.textContent = xLabel;
    const midY = (PANEL.top + bottom) / 2;
    const yTitle = svg(
      "text",
      { x: 11, y: midY, "text-anchor": "middle", transform: `rotate(-90 11 ${midY})` },
      "sa-axis-title",
    );
    yTitle.textContent = "error";

    const layers = svg("g");
    for (const method of ["arccos", "melax"] as const) {
      const g = svg("g", {}, `sa-series sa-series-${method}`);
      g.append(svg("path", { d: seriesPath(points, method) }));
      for (const m of seriesMarks(points, method)) {
        g.append(
          m.fail
            ? svg(
                "path",
                {
                  d: `M${m.x - 3} ${m.y - 3}L${m.x + 3} ${m.y + 3}M${m.x - 3} ${m.y + 3}L${m.x + 3} ${m.y - 3}`,
                },
                "sa-x",
              )
            : method === "arccos"
              ? svg("circle", { cx: m.x, cy: m.y, r: 2.2 })
              : svg("rect", { x: m.x - 2, y: m.y - 2, width: 4, height: 4 }),
        );
      }
      layers.append(g);
    }
    const line = svg("line", { y1: FAIL_Y - 8, y2: bottom }, "sa-pair-line");
    const marks: Record<Method, SVGElement> = {
      arccos: svg("circle", { r: 5.5 }, "sa-pair sa-pair-arccos"),
      melax: svg("rect", { width: 10, height: 10 }, "sa-pair sa-pair-melax"),
    };
    const pair = svg("g", {}, "sa-pair-group");
    pair.append(line, marks.arccos, marks.melax);
    root.append(grid, frame, failLine, failLabel, xTitle, yTitle, layers, pair);
    this.panels.set(end, { svg: root, line, marks });
    wrap.append(heading, root);
    return wrap;
  }

  private seriesTable(
    parallel: readonly SweepPoint[],
    antiparallel: readonly SweepPoint[],
  ): HTMLDetailsElement {
    const details = html("details", "sa-series-table");
    details.append(html("summary", undefined, "The plotted errors as a table"));
    for (const [end, points, head] of [
      ["parallel", parallel, "θ"],
      ["antiparallel", antiparallel, "180° − θ"],
    ] as const) {
      const table = html("table");
      table.append(html("caption", undefined, end === "parallel" ? "Near parallel" : "Near antiparallel"));
      const thead = html("thead");
      const tr = html("tr");
      for (const t of [head, "the arccos way", "Melax's trick"]) {
        const th = html("th", undefined, t);
        th.scope = "col";
        tr.append(th);
      }
      thead.append(tr);
      const tbody = html("tbody");
      for (const p of tableRows(points)) {
        const row = html("tr");
        const th = html("th", undefined, showDegShort(p.fromEndDeg));
        th.scope = "row";
        row.append(th, html("td", undefined, showError(p.arccos)), html("td", undefined, showError(p.melax)));
        tbody.append(row);
      }
      table.append(thead, tbody);
      details.append(table);
    }
    return details;
  }

  /* ------------------------------------------------------------------ scene */

  private buildScene(): void {
    this.world = new Group();
    const sphere = new LineSegments(
      new WireframeGeometry(new SphereGeometry(SPHERE, 16, 10)),
      new LineBasicMaterial({ color: 0x8a8f98, transparent: true, opacity: 0.25 }),
    );
    this.arrows = { a: buildArrow(COLOUR.a, false), b: buildArrow(COLOUR.b, true) };
    this.axisGroup = new Group();
    const axisMaterial = new MeshBasicMaterial({ color: COLOUR.axis });
    const rod = new Mesh(new CylinderGeometry(0.018, 0.018, 2.3 * SPHERE, 8), axisMaterial);
    const tip = new Mesh(new SphereGeometry(0.07, 14, 10), axisMaterial);
    tip.position.y = 1.15 * SPHERE;
    this.axisGroup.add(rod, tip);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(ARC_POINTS * 3), 3));
    this.arc = new Line(geometry, new LineBasicMaterial({ color: COLOUR.arc }));
    this.plane = buildAeroplane();
    this.ghost = buildAeroplane({ ghost: true });
    for (const p of [this.plane, this.ghost]) p.scale.setScalar(0.55);
    this.world.add(sphere, this.ghost, this.plane, this.arrows.a, this.arrows.b, this.axisGroup, this.arc);
    this.view = new SceneView(this.stage, {
      name: "shortest-arc",
      halfHeight: HALF_HEIGHT,
      label: "The directions a and b as arrows on a sphere, the shortest arc between them and its axis",
      beforeRender: () => {
        this.place();
      },
    });
    this.view.scene.add(this.world);
    this.view.requestRender();
  }

  /** Moves the objects to the current state: runs inside a frame, only when one is drawn. */
  private place(): void {
    const s = this.arcState();
    toThree(this.viewQuat, this.world.quaternion);
    for (const which of ["a", "b"] as const) {
      const arrow = this.arrows[which];
      toThree(fromTo(V.Y_AXIS, which === "a" ? s.ah : s.bh), arrow.quaternion);
      // The selected arrow is drawn a little larger: the keys move it.
      arrow.scale.setScalar(which === this.selected ? 1.06 : 1);
    }
    this.axisGroup.visible = s.axis !== undefined;
    if (s.axis) toThree(fromTo(V.Y_AXIS, s.axis), this.axisGroup.quaternion);
    // The arc: â turned about r̂ through 0…θ, on the sphere (for the identity, a point at â).
    const attr = this.arc.geometry.getAttribute("position") as BufferAttribute;
    const start = V.scale(s.ah, SPHERE);
    for (let i = 0; i < ARC_POINTS; i++) {
      const p = s.axis ? rotate(fromAxisAngle(s.axis, (s.theta * i) / (ARC_POINTS - 1)), start) : start;
      attr.setXYZ(i, p.x, p.y, p.z);
    }
    attr.needsUpdate = true;
    this.arc.geometry.computeBoundingSphere();
    const showPlane = this.state.plane;
    this.plane.visible = showPlane;
    this.ghost.visible = showPlane;
    if (showPlane) {
      // The ghost's nose (+Z) along â; q turns it, nose and all, onto b̂.
      const nose = fromTo(V.Z_AXIS, s.ah);
      toThree(nose, this.ghost.quaternion);
      toThree(mul(s.q, nose), this.plane.quaternion);
    }
  }

  /* ----------------------------------------------------------------- update */

  protected update(): void {
    const s = this.arcState();
    for (const which of ["a", "b"] as const) {
      const field = this.fields.get(which);
      if (!field || document.activeElement === field.input) continue;
      // The field shows the state again (a drag, a preset, Reset): a message about what was typed there no longer applies.
      field.input.value = this.text(which).replaceAll(",", ", ");
      this.clearError(which);
    }
    this.planeBox.checked = this.state.plane;
    this.showLines(readoutLines(s));
    const sentence = caseSentence(s);
    this.caseText.textContent = sentence;
    this.caseText.hidden = sentence === "";
    this.caseText.dataset.case = s.case;
    this.update32(s);
    this.liveTex?.update(this.input.drag !== undefined);
    this.view?.requestRender();
  }

  /** The text readout, its items rewritten only where they changed: a drag changes a few. */
  private showLines(lines: readonly ReadoutLine[]): void {
    const items = [...this.textReadout.children] as HTMLLIElement[];
    const same = items.length === lines.length && items.every((li, i) => li.dataset.value === lines[i]?.name);
    if (!same) {
      this.textReadout.replaceChildren(
        ...lines.map((l) => {
          const li = html("li", undefined, l.text);
          li.dataset.value = l.name;
          return li;
        }),
      );
      return;
    }
    lines.forEach((l, i) => {
      const li = items[i];
      if (li && li.textContent !== l.text) li.textContent = l.text;
    });
  }

  private update32(s: ShortestArcState): void {
    for (const row of [s.arccos32, s.melax32]) {
      const q = row.q;
      const set = (col: string, text: string): void => {
        const cell = this.cells32.get(`${row.method}.${col}`);
        if (cell && cell.textContent !== text) cell.textContent = text;
      };
      set("q", `(${[q.w, q.x, q.y, q.z].map(show32).join(", ")})`);
      const n = Math.hypot(q.w, q.x, q.y, q.z);
      set("norm", show32(n));
      const failed = !Number.isFinite(row.error);
      set(
        "error",
        failed
          ? row.method === "melax" && row.s === 0
            ? "fails: s = 0, r/s = ∞"
            : "fails: not a number"
          : `${showSci(row.error)}${row.branch === "formula" ? "" : " (collinearity check)"}`,
      );
    }
    const mark = pairMark(s);
    for (const [end, parts] of this.panels) {
      const here = end === mark.end;
      parts.svg.classList.toggle("sa-has-pair", here);
      if (!here) continue;
      const x = String(mark.x);
      parts.line.setAttribute("x1", x);
      parts.line.setAttribute("x2", x);
      parts.marks.arccos.setAttribute("cx", x);
      parts.marks.arccos.setAttribute("cy", String(mark.arccos.y));
      parts.marks.melax.setAttribute("x", String(mark.x - 5));
      parts.marks.melax.setAttribute("y", String(mark.melax.y - 5));
    }
    const where =
      mark.end === "parallel"
        ? `θ = ${showDegShort(mark.fromEndDeg)}`
        : `180° − θ = ${showDegShort(mark.fromEndDeg)}`;
    const edge = mark.clampedX
      ? mark.fromEndDeg === 0
        ? mark.end === "parallel"
          ? " (exactly parallel: drawn at the left edge)"
          : " (exactly antiparallel: drawn at the left edge)"
        : " (beyond the plot's range: drawn at its edge)"
      : "";
    this.pairNote.textContent = `This pair is in the ${mark.end === "parallel" ? "near-parallel" : "near-antiparallel"} plot at ${where}${edge}: the arccos way ${showError(s.arccos32.error)}, Melax's trick ${showError(s.melax32.error)}.`;
  }

  protected describe(): string {
    return describeState(this.arcState());
  }

  /* ------------------------------------------------------------------ input */

  private select(which: Which): void {
    this.selected = which;
    const radio = this.pick.get(which);
    if (radio && !radio.checked) radio.checked = true;
    this.view?.requestRender();
  }

  private clearError(which: Which): void {
    const field = this.fields.get(which);
    if (!field) return;
    field.error.textContent = "";
    field.input.removeAttribute("aria-invalid");
  }

  private typeVector(which: Which, text: string): void {
    const field = this.fields.get(which);
    if (!field) return;
    try {
      const v = parseVec3(text);
      if (V.lengthSq(v) === 0)
        throw new RangeError("the zero vector has no direction: give a non-zero vector");
      this.clearError(which);
      this.setValues({ [which]: v }, { [which]: text.trim() });
    } catch (e) {
      // The previous direction stays: a typo loses nothing.
      field.error.textContent = `Not a direction: ${e instanceof Error ? e.message : "give three numbers x, y, z"}. ${which} is still ${this.text(which).replaceAll(",", ", ")}.`;
      field.input.setAttribute("aria-invalid", "true");
    }
  }

  private setDirection(which: Which, v: Vec3): void {
    const d = roundDirection(V.normalize(v));
    if (V.lengthSq(d) === 0) return;
    this.clearError(which);
    this.setValues({ [which]: d });
  }

  private onKey(e: KeyboardEvent): void {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === " ") {
      e.preventDefault();
      this.select(this.selected === "a" ? "b" : "a");
      this.announce(`The arrow keys now move ${this.selected}.`);
      return;
    }
    if (!isArrowKey(e.key)) return;
    e.preventDefault();
    if (e.shiftKey) {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 3 * KEY_STEP));
      this.view?.requestRender();
      return;
    }
    const which = this.selected;
    const v = V.normalize(which === "a" ? this.a : this.b);
    this.setDirection(which, turnInView(this.viewQuat, keyTurn(e.key, KEY_STEP), v));
  }

  /** The tip of `which` as the camera sees it: x, y in the camera plane, z towards the viewer. */
  private tipInView(which: Which): Vec3 {
    return rotate(this.viewQuat, V.scale(V.normalize(which === "a" ? this.a : this.b), SPHERE));
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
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

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const start = performance.now();
    const p = cameraPointIn(d.box, e.clientX, e.clientY);
    if (d.kind === "view") {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, SPHERE));
      this.view.requestRender();
    } else {
      this.setDirection(d.kind, worldDirectionAt(this.viewQuat, p.x, p.y, SPHERE));
    }
    // The readouts' share of a drag, beside the frame's own "frame:shortest-arc", in the
    // page's bounded frame log: a measure per pointer move would be kept for the page's life.
    frameLog().record("input:shortest-arc", start, performance.now());
  }
}

defineWidget("shortest-arc", ShortestArc);

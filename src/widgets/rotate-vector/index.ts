/**
 * <rotate-vector q="(√2/2, 0, 0, √2/2)" p="1,0,0">: p′ = q p q⁻¹, p taken as the pure
 * quaternion (0, p). The vector p is dragged on its sphere (or turned with the arrow keys);
 * p′, the axis of q and the arc from p to p′ follow. A stepper shows the two products one
 * at a time, with the w of each marked: q p has w ≠ 0 unless p is perpendicular to the
 * axis (the slides' "into the 4th dimension"), and (q p) q⁻¹ comes back to w = 0. For a
 * non-unit q the slides' q p q* is drawn too, |q|² times longer.
 */
import "./rotate-vector.css";
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Vector3,
} from "three";
import type { Quat } from "../../math/quat";
import { fromAxisAngle, rotate, vectorPart } from "../../math/quat";
import { parseQuat, parseVec3 } from "../../math/parse";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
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
import { SceneView } from "../../scene/view";
import { notify } from "../../core/notice";
import { WidgetElement, defineWidget } from "../base";
import { LiveTex } from "../live-tex";
import { WIDGETS } from "../../core/schema";
import { FIT, HALF_HEIGHT, START_VIEW, cameraOf, sceneScale, sphereRadius } from "./layout";
import type { LineName, RotateVectorState, Step } from "./readout";
import {
  DEG,
  STEPS,
  compareText,
  describeState,
  nextStep,
  quatProblem,
  readoutLines,
  readoutTex,
  rotated,
  rotatedByConjugate,
  roundVec,
  showScale,
  stateOf,
  stepNote,
  vectorProblem,
} from "./readout";

/** A press this close to the tip of p (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.3;
/** One arrow key turns p by this much: 5°, so 18 presses make a quarter turn. */
const KEY_STEP = 5 * DEG;
const ARC_POINTS = 97;
/** The axis of q and the coordinate axes reach this far, in scene units: past the longest arrow. */
const AXIS_REACH = FIT * 1.18;
/** Labels keep this far (px) from the tip they name, and from the stage's edge. */
const LABEL_OFFSET = 16;
const LABEL_MARGIN = 10;

type Colour = "p" | "result" | "conj" | "mid" | "axis" | "grid";
/** The custom properties of rotate-vector.css that colour the picture, one per theme. */
const COLOUR_VARS: Readonly<Record<Colour, string>> = {
  p: "--rv-p",
  result: "--rv-result",
  conj: "--rv-conj",
  mid: "--rv-mid",
  axis: "--rv-axis",
  grid: "--rv-grid",
};

type LabelName = "p" | "result" | "conj" | "mid" | "axis" | "x" | "y" | "z";

/** An arrow from the origin of its group along +Y, turned and stretched onto a vector. */
class Arrow {
  readonly group = new Group();
  private readonly shaft: Mesh;
  private readonly head: Mesh;

  constructor(
    readonly material: MeshBasicMaterial,
    private readonly radius = 0.028,
  ) {
    // Unit shaft and head standing on the origin: set() scales them, no geometry per frame.
    const shaft = new CylinderGeometry(1, 1, 1, 12);
    shaft.translate(0, 0.5, 0);
    const head = new ConeGeometry(1, 1, 16);
    head.translate(0, 0.5, 0);
    this.shaft = new Mesh(shaft, material);
    this.head = new Mesh(head, material);
    this.group.add(this.shaft, this.head);
  }

  /** Points the arrow along `v` (scene units) from `from`; a zero vector hides it. */
  set(v: Vec3, from: Vec3 = V.ZERO): void {
    const length = V.length(v);
    this.group.visible = length > 1e-6;
    if (!this.group.visible) return;
    const d = V.scale(v, 1 / length);
    this.group.position.set(from.x, from.y, from.z);
    this.group.quaternion.setFromUnitVectors(UP, new Vector3(d.x, d.y, d.z));
    // The head is at most 40% of a short arrow, so that it still reads as an arrow.
    const headLength = Math.min(0.16, 0.4 * length);
    const headRadius = Math.min(this.radius * 2.8, headLength * 0.5);
    this.shaft.scale.set(this.radius, length - headLength, this.radius);
    this.head.position.y = length - headLength;
    this.head.scale.set(headRadius, headLength, headRadius);
  }
}

const UP = new Vector3(0, 1, 0);

/** Circles of latitude about +Y and meridians, every 30°, on the unit sphere: a globe without a mesh's diagonals. */
function sphereGeometry(): BufferGeometry {
  const segments = 64;
  const points: number[] = [];
  const circle = (at: (t: number) => [number, number, number]): void => {
    for (let i = 0; i < segments; i++) {
      points.push(...at((2 * Math.PI * i) / segments), ...at((2 * Math.PI * (i + 1)) / segments));
    }
  };
  for (const lat of [-60, -30, 0, 30, 60]) {
    const y = Math.sin(lat * DEG);
    const r = Math.cos(lat * DEG);
    circle((t) => [r * Math.cos(t), y, r * Math.sin(t)]);
  }
  for (let lon = 0; lon < 180; lon += 30) {
    const c = Math.cos(lon * DEG);
    const sn = Math.sin(lon * DEG);
    circle((t) => [Math.cos(t) * c, Math.sin(t), Math.cos(t) * sn]);
  }
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(new Float32Array(points), 3));
  return g;
}

/** What a drag on the stage remembers. */
type Drag = {
  pointer: number;
  kind: "p" | "view";
  from: { x: number; y: number };
  start: Quat;
  radius: number;
  scale: number;
};

class RotateVector extends WidgetElement<"rotate-vector"> {
  private view: SceneView | undefined;
  private readonly stage = document.createElement("div");
  private readonly labelLayer = document.createElement("div");
  private readonly labels = new Map<LabelName, HTMLSpanElement>();
  private readonly fields = new Map<"q" | "p", { input: HTMLInputElement; error: HTMLParagraphElement }>();
  private readonly stepButtons = new Map<Step, HTMLButtonElement>();
  private readonly tex = document.createElement("div");
  private readonly note = document.createElement("p");
  private readonly compare = document.createElement("p");
  private readonly textReadout = document.createElement("ul");
  private readonly lines = new Map<LineName, HTMLLIElement>();
  private liveTex: LiveTex | undefined;

  private stepShown: Step = 0;
  private viewQuat: Quat = START_VIEW;
  private readonly input = wireStage<Drag>(this.stage, {
    label: "The vector p, its image p′ and the axis of q, in 3D",
    key: (e) => {
      this.onKey(e);
    },
    press: (e) => this.onPointerDown(e),
    move: (e, d) => {
      this.onPointerMove(e, d);
    },
    end: () => {
      this.classList.remove("is-dragging");
      // The last typesetting of a drag may have been held back: the readout ends exact.
      this.liveTex?.update(false);
    },
  });
  private stageSize = { width: 0, height: 0 };
  /** The objects need placing again: the state or the step changed since the last frame. */
  private sceneDirty = true;
  private cached: { q: Quat; p: Vec3; state: RotateVectorState } | undefined;
  private themeWatch: (() => void) | undefined;

  private world = new Group();
  private readonly materials = {
    p: new MeshBasicMaterial(),
    result: new MeshBasicMaterial(),
    conj: new MeshBasicMaterial(),
    mid: new MeshBasicMaterial(),
    axis: new MeshBasicMaterial(),
  };
  private arrows = this.makeArrows();
  private arc = new Line();
  private sphere = new LineSegments();
  private axes = new LineSegments();

  constructor() {
    super("rotate-vector");
  }

  /** The state as computed by src/math, recomputed only when q or p changed. */
  private get s(): RotateVectorState {
    // A q or p that cannot be used is replaced in setup(); until then the identity stands in.
    const rawQ = this.state.q;
    const rawP = this.state.p;
    if (this.cached?.q !== rawQ || this.cached.p !== rawP) {
      const q = quatProblem(rawQ) === undefined ? rawQ : { w: 1, x: 0, y: 0, z: 0 };
      const p = vectorProblem(rawP) === undefined ? rawP : V.ZERO;
      this.cached = { q: rawQ, p: rawP, state: stateOf(q, p) };
    }
    return this.cached.state;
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
      this.themeWatch?.();
      this.themeWatch = undefined;
    });
  }

  /* ------------------------------------------------------------ building */

  protected setup(): void {
    this.liveTex = new LiveTex(this.tex, this, () => {
      const s = this.s;
      const shown: readonly LineName[] =
        this.stepShown === 0
          ? ["q", "p-quat"]
          : this.stepShown === 1
            ? ["q", "p-quat", "qp"]
            : ["q", "p-quat", "qp", "q-inverse", "second"];
      return {
        tex: readoutTex(s, this.stepShown),
        text: readoutLines(s)
          .filter((l) => shown.includes(l.name))
          .map((l) => l.text)
          .join("; "),
      };
    });

    const controls = document.createElement("div");
    controls.className = "rv-controls";
    const preset = document.createElement("button");
    preset.type = "button";
    preset.className = "rv-preset";
    preset.textContent = "p = (1, 0, 1)";
    preset.addEventListener("click", () => {
      this.clearError("p");
      this.setValues({ p: V.vec3(1, 0, 1) });
    });
    controls.append(
      this.field("q", "Quaternion q (w, x, y, z)"),
      this.field("p", "Vector p (x, y, z)", preset),
    );

    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "rv-stage scene-stage";
    this.labelLayer.className = "rv-labels";
    this.labelLayer.setAttribute("aria-hidden", "true");
    const labelTexts: Record<LabelName, string> = {
      p: "p",
      result: "p′ = q p q⁻¹",
      conj: "q p q*",
      mid: "vector part of q p",
      axis: "axis of q",
      x: "x",
      y: "y",
      z: "z",
    };
    for (const [name, text] of Object.entries(labelTexts) as [LabelName, string][]) {
      const span = document.createElement("span");
      span.className = `rv-label rv-label-${name}`;
      span.textContent = text;
      span.hidden = true;
      this.labels.set(name, span);
      this.labelLayer.append(span);
    }
    this.stage.append(this.labelLayer);
    if (typeof ResizeObserver === "function") {
      new ResizeObserver(() => {
        this.stageSize = { width: this.stage.clientWidth, height: this.stage.clientHeight };
        this.view?.requestRender();
      }).observe(this.stage);
    }

    const steps = document.createElement("div");
    steps.className = "rv-steps";
    steps.setAttribute("role", "group");
    steps.setAttribute("aria-label", "Steps of p′ = q p q⁻¹");
    for (const { step, label } of STEPS) {
      const b = document.createElement("button");
      b.type = "button";
      b.textContent = label;
      b.dataset.step = String(step);
      b.addEventListener("click", () => {
        this.showStep(step);
      });
      this.stepButtons.set(step, b);
      steps.append(b);
    }

    this.tex.className = "rv-tex";
    this.note.className = "rv-note";
    this.compare.className = "rv-compare";
    // The same values in words; the typeset formula beside it is for the eye.
    this.textReadout.className = "rv-text visually-hidden";
    this.textReadout.setAttribute("aria-label", "Values");
    for (const line of readoutLines(this.s)) {
      const li = document.createElement("li");
      li.dataset.value = line.name;
      this.lines.set(line.name, li);
      this.textReadout.append(li);
    }

    const layout = document.createElement("div");
    layout.className = "rv-layout";
    const readouts = document.createElement("div");
    readouts.className = "rv-readouts";
    readouts.append(steps, this.tex, this.note, this.compare, this.textReadout);
    layout.append(this.stage, readouts);
    this.body.append(controls, layout);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn p by 5° about the screen's axes; Shift+arrows turn the view. Drag the tip of p to move it, drag elsewhere to turn the view.",
    );
    this.buildScene();
    this.replaceUnusable();
  }

  private field(name: "q" | "p", labelText: string, extra?: HTMLElement): HTMLDivElement {
    const id = `${this.widgetId}-${name}`;
    const row = document.createElement("div");
    row.className = `rv-field rv-field-${name}`;
    const label = document.createElement("label");
    label.htmlFor = id;
    label.textContent = labelText;
    const input = document.createElement("input");
    input.id = id;
    input.type = "text";
    input.spellcheck = false;
    input.autocomplete = "off";
    const error = document.createElement("p");
    error.className = "rv-error";
    error.id = `${id}-error`;
    error.setAttribute("aria-live", "polite");
    input.setAttribute("aria-describedby", error.id);
    const commit = (): void => {
      this.typed(name, input.value);
    };
    // change fires on Enter in some browsers and on leaving the field in all.
    input.addEventListener("change", commit);
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
    });
    row.append(label, input);
    if (extra) row.append(extra);
    row.append(error);
    this.fields.set(name, { input, error });
    return row;
  }

  /** A q or p from the URL or the attributes that parses but cannot be used: say so, and use a good one. */
  private replaceUnusable(): void {
    const qProblem = quatProblem(this.state.q);
    const pProblem = vectorProblem(this.state.p);
    if (qProblem === undefined && pProblem === undefined) return;
    const values: Record<string, Quat | Vec3> = {};
    const texts: Record<string, string> = {};
    if (qProblem !== undefined) {
      const text = this.usableText("q");
      values.q = parseQuat(text);
      texts.q = text;
      notify(
        `${this.spec.title}: q = ${this.text("q").slice(0, 40)} cannot be used (${qProblem}); using ${text}.`,
      );
    }
    if (pProblem !== undefined) {
      const text = this.usableText("p");
      values.p = parseVec3(text);
      texts.p = text;
      notify(
        `${this.spec.title}: p = ${this.text("p").slice(0, 40)} cannot be used (${pProblem}); using ${text}.`,
      );
    }
    this.setValues(values, texts);
  }

  /** The lesson's own value when it is usable, else the schema's default. */
  private usableText(name: "q" | "p"): string {
    const own = this.getAttribute(name);
    if (own !== null) {
      try {
        const ok =
          name === "q"
            ? quatProblem(parseQuat(own)) === undefined
            : vectorProblem(parseVec3(own)) === undefined;
        if (ok) return own;
      } catch {
        // The build checks the attributes; a bad one falls back on the default below.
      }
    }
    return WIDGETS["rotate-vector"].attributes[name].default;
  }

  private makeArrows(): Record<"p" | "result" | "conj" | "mid" | "axis", Arrow> {
    return {
      p: new Arrow(this.materials.p),
      result: new Arrow(this.materials.result),
      conj: new Arrow(this.materials.conj),
      mid: new Arrow(this.materials.mid, 0.018),
      axis: new Arrow(this.materials.axis, 0.012),
    };
  }

  private buildScene(): void {
    this.world = new Group();
    const m = this.materials;
    // Disposal frees the materials with the scene: a rebuilt scene needs fresh ones.
    for (const key of Object.keys(m) as (keyof typeof m)[]) m[key] = new MeshBasicMaterial();
    this.arrows = this.makeArrows();
    this.sphere = new LineSegments(
      sphereGeometry(),
      new LineBasicMaterial({ transparent: true, opacity: 0.3 }),
    );
    const axesGeometry = new BufferGeometry();
    const r = AXIS_REACH;
    axesGeometry.setAttribute(
      "position",
      new BufferAttribute(new Float32Array([-r, 0, 0, r, 0, 0, 0, -r, 0, 0, r, 0, 0, 0, -r, 0, 0, r]), 3),
    );
    this.axes = new LineSegments(axesGeometry, new LineBasicMaterial({ transparent: true, opacity: 0.55 }));
    const arcGeometry = new BufferGeometry();
    arcGeometry.setAttribute("position", new BufferAttribute(new Float32Array(ARC_POINTS * 3), 3));
    this.arc = new Line(arcGeometry, new LineBasicMaterial());
    this.world.add(this.axes, this.sphere, this.arc, ...Object.values(this.arrows).map((a) => a.group));
    this.view = new SceneView(this.stage, {
      name: "rotate-vector",
      halfHeight: HALF_HEIGHT,
      label: "The vector p, its image p′ = q p q⁻¹ and the axis of q, with an arc from p to p′",
      beforeRender: () => {
        this.place();
      },
      // The labels name what the picture shows: without one (no WebGL, a lost context) they go too.
      onDrawingChange: (drawing) => {
        this.labelLayer.hidden = !drawing;
      },
    });
    this.stage.append(this.labelLayer);
    this.labelLayer.hidden = !this.view.drawing;
    this.view.scene.add(this.world);
    this.watchTheme();
    this.sceneDirty = true;
    this.view.requestRender();
  }

  /** Colours from the theme's custom properties, again whenever the theme changes. */
  private watchTheme(): void {
    this.themeWatch?.();
    const apply = (): void => {
      const style = getComputedStyle(this);
      const colour = (c: Colour): Color => {
        const value = style.getPropertyValue(COLOUR_VARS[c]).trim();
        return new Color(value === "" ? "#808080" : value);
      };
      for (const c of ["p", "result", "conj", "mid", "axis"] as const) this.materials[c].color = colour(c);
      (this.arc.material as LineBasicMaterial).color = colour("result");
      (this.sphere.material as LineBasicMaterial).color = colour("grid");
      (this.axes.material as LineBasicMaterial).color = colour("grid");
      this.view?.requestRender();
    };
    apply();
    const observer = new MutationObserver(apply);
    observer.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });
    const dark = typeof matchMedia === "function" ? matchMedia("(prefers-color-scheme: dark)") : undefined;
    dark?.addEventListener("change", apply);
    this.themeWatch = () => {
      observer.disconnect();
      dark?.removeEventListener("change", apply);
    };
  }

  /* ------------------------------------------------------------ drawing */

  /** Moves the objects to the current state: runs inside a frame, only when one is drawn. */
  private place(): void {
    const s = this.s;
    const k = sceneScale(s);
    toThree(this.viewQuat, this.world.quaternion);
    if (this.sceneDirty) {
      this.sceneDirty = false;
      const a = this.arrows;
      a.p.set(V.scale(s.p, k));
      a.result.set(V.scale(rotated(s), k));
      a.conj.group.visible = !s.unit;
      if (!s.unit) a.conj.set(V.scale(rotatedByConjugate(s), k));
      a.mid.set(V.scale(vectorPart(s.qp), k));
      a.mid.group.visible &&= this.stepShown === 1;
      if (s.axis) a.axis.set(V.scale(s.axis, 2 * AXIS_REACH), V.scale(s.axis, -AXIS_REACH));
      a.axis.group.visible = s.axis !== undefined;
      this.sphere.scale.setScalar(sphereRadius(s.p) * k);
      // Its circles of latitude around the axis of q: the paths q turns points along.
      const poles = s.axis ?? V.Y_AXIS;
      this.sphere.quaternion.setFromUnitVectors(UP, new Vector3(poles.x, poles.y, poles.z));
      this.placeArc(s, k);
    }
    this.placeLabels(s, k);
  }

  /** The path of the tip of p as q turns it: p turned through 0…θ about the axis. */
  private placeArc(s: RotateVectorState, k: number): void {
    const axis = s.axis;
    this.arc.visible = axis !== undefined && V.length(V.cross(axis, s.p)) > 1e-9;
    if (!axis || !this.arc.visible) return;
    const attr = this.arc.geometry.getAttribute("position") as BufferAttribute;
    for (let i = 0; i < ARC_POINTS; i++) {
      const t = rotate(fromAxisAngle(axis, (s.angle * i) / (ARC_POINTS - 1)), s.p);
      attr.setXYZ(i, t.x * k, t.y * k, t.z * k);
    }
    attr.needsUpdate = true;
    this.arc.geometry.computeBoundingSphere();
  }

  private placeLabels(s: RotateVectorState, k: number): void {
    const { width, height } = this.stageSize;
    const px = height / (2 * HALF_HEIGHT);
    const a = this.arrows;
    const tips: [LabelName, Vec3 | undefined][] = [
      ["p", a.p.group.visible ? s.p : undefined],
      ["result", a.result.group.visible ? rotated(s) : undefined],
      ["conj", a.conj.group.visible ? rotatedByConjugate(s) : undefined],
      ["mid", a.mid.group.visible ? vectorPart(s.qp) : undefined],
      ["axis", s.axis ? V.scale(s.axis, AXIS_REACH / k) : undefined],
      ["x", V.vec3(AXIS_REACH / k, 0, 0)],
      ["y", V.vec3(0, AXIS_REACH / k, 0)],
      ["z", V.vec3(0, 0, AXIS_REACH / k)],
    ];
    const placed: { x: number; y: number }[] = [];
    for (const [name, world] of tips) {
      const label = this.labels.get(name);
      if (!label) continue;
      label.hidden = world === undefined;
      if (world === undefined) continue;
      const c = cameraOf(this.viewQuat, k, world);
      const len = Math.hypot(c.x, c.y);
      // Pushed outwards from the centre, so the label sits beyond the tip, not on the arrow.
      let ox = len > 1e-9 ? (c.x / len) * LABEL_OFFSET : 0;
      let oy = len > 1e-9 ? (c.y / len) * LABEL_OFFSET : LABEL_OFFSET;
      let anchor: number | undefined;
      // p′ and q p q* point the same way: p′'s label goes beside its tip, off the longer arrow.
      if (name === "result" && a.conj.group.visible && len > 1e-9) {
        [ox, oy] = [oy * 0.75, -ox * 0.75];
        anchor = ox >= 0 ? 0 : 100;
      }
      let x = width / 2 + c.x * px + ox;
      let y = height / 2 - c.y * px - oy;
      // Two tips on one spot (p along the axis, so p′ = p): the later label goes below.
      while (placed.some((o) => Math.abs(o.x - x) < 40 && Math.abs(o.y - y) < 18)) y += 20;
      placed.push({ x, y });
      x = Math.min(Math.max(x, LABEL_MARGIN), width - LABEL_MARGIN);
      y = Math.min(Math.max(y, LABEL_MARGIN), height - LABEL_MARGIN);
      // The anchor moves with the side of the stage, so a label near an edge stays inside it.
      const ax = anchor ?? (x / Math.max(width, 1)) * 100;
      label.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-${ax.toFixed(0)}%, -50%)`;
    }
  }

  /* ------------------------------------------------------------ state */

  protected update(): void {
    const s = this.s;
    for (const [name, f] of this.fields) {
      if (document.activeElement !== f.input) f.input.value = this.shownText(name);
    }
    for (const line of readoutLines(s)) {
      const li = this.lines.get(line.name);
      if (li && li.textContent !== line.text) li.textContent = line.text;
    }
    for (const [step, b] of this.stepButtons) b.setAttribute("aria-pressed", String(step === this.stepShown));
    this.note.textContent = stepNote(s, this.stepShown);
    this.compare.textContent = compareText(s);
    this.compare.classList.toggle("is-scaling", !s.unit);
    const result = this.labels.get("result");
    if (result) result.textContent = s.unit ? "p′ = q p q⁻¹ = q p q*" : "p′ = q p q⁻¹";
    const conj = this.labels.get("conj");
    if (conj) conj.textContent = `q p q* = ${showScale(s.normSq)} p′`;
    this.liveTex?.update(this.input.drag !== undefined);
    this.sceneDirty = true;
    this.view?.requestRender();
  }

  protected describe(): string {
    return describeState(this.s, this.stepShown);
  }

  override step(direction: 1 | -1): boolean {
    const next = nextStep(this.stepShown, direction);
    if (next === undefined) return false;
    this.showStep(next);
    return true;
  }

  private showStep(step: Step): void {
    this.stepShown = step;
    this.update();
    this.announce(this.describe());
  }

  override reset(): void {
    this.stepShown = 0;
    this.clearError("q");
    this.clearError("p");
    super.reset();
  }

  /** The value as typed or linked, spaced after its commas: "1, 0, 0". */
  private shownText(name: "q" | "p"): string {
    return this.text(name).replace(/,\s*/gu, ", ");
  }

  private clearError(name: "q" | "p"): void {
    const f = this.fields.get(name);
    if (!f) return;
    f.error.textContent = "";
    f.input.removeAttribute("aria-invalid");
  }

  private typed(name: "q" | "p", text: string): void {
    const f = this.fields.get(name);
    if (!f) return;
    try {
      let value: Quat | Vec3;
      let problem: string | undefined;
      if (name === "q") {
        const q = parseQuat(text);
        value = q;
        problem = quatProblem(q);
      } else {
        const p = parseVec3(text);
        value = p;
        problem = vectorProblem(p);
      }
      if (problem !== undefined) throw new RangeError(problem);
      this.clearError(name);
      if (text.trim() === this.text(name)) return;
      this.setValues({ [name]: value }, { [name]: text.trim() });
    } catch (e) {
      // The previous value stays, and so does everything computed from it: a typo loses nothing.
      const what = name === "q" ? "Not a usable quaternion" : "Not a vector";
      f.error.textContent = `${what}: ${e instanceof Error ? e.message : "give its components"}. ${name} is still ${this.shownText(name)}.`;
      f.input.setAttribute("aria-invalid", "true");
    }
  }

  /* ------------------------------------------------------------ input */

  private setP(v: Vec3): void {
    this.clearError("p");
    this.setValues({ p: roundVec(v) });
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    if (e.shiftKey) {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 3 * KEY_STEP));
      this.view?.requestRender();
      return;
    }
    const p = this.s.p;
    if (V.lengthSq(p) === 0) {
      this.announce("p is the zero vector: it has no direction to turn. Type a p first.");
      return;
    }
    this.setP(turnInView(this.viewQuat, keyTurn(e.key, KEY_STEP), p));
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const s = this.s;
    const k = sceneScale(s);
    const radius = sphereRadius(s.p);
    const at = this.view.cameraPoint(e.clientX, e.clientY);
    const tip = cameraOf(this.viewQuat, k, s.p);
    // A tip far behind the sphere is hidden by its front: turn the view to bring it round.
    const nearTip = Math.hypot(tip.x - at.x, tip.y - at.y) < GRAB && tip.z >= -0.25 * radius * k;
    if (nearTip) this.classList.add("is-dragging");
    return {
      pointer: e.pointerId,
      kind: nearTip ? "p" : "view",
      from: at,
      start: this.viewQuat,
      radius,
      scale: k,
    };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const at = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "p") {
      // On the sphere of p's own length: dragging turns p, it never stretches it.
      const dir = worldDirectionAt(this.viewQuat, at.x / d.scale, at.y / d.scale, d.radius);
      this.setP(V.scale(dir, d.radius));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, at, FIT));
      this.view.requestRender();
    }
  }
}

defineWidget("rotate-vector", RotateVector);

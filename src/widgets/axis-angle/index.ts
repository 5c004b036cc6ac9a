/**
 * <axis-angle axis="0,0,1" angle="90">: q = (cos θ/2, sin θ/2 · r̂), a modified axis-angle.
 * The axis is dragged on a sphere (or turned with the arrow keys), the angle set on a
 * slider; the aeroplane turns about the drawn axis, an arc shows θ, and the readouts give
 * q and its matrix. Dragging away from the axis turns the view (an arcball).
 */
import "./axis-angle.css";
import {
  BufferAttribute,
  BufferGeometry,
  CylinderGeometry,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  Vector3,
  WireframeGeometry,
  LineSegments,
} from "three";
import type { Quat } from "../../math/quat";
import { fromAxisAngle, rotate } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { parseVec3 } from "../../math/parse";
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
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { LiveTex } from "../live-tex";
import { COVER_MAX, COVER_STEP, coverPlot, coverSentence, coverStep } from "./cover";
import { HALF_HEIGHT, SPHERE, START_VIEW } from "./layout";
import { DEG, describeState, readoutLines, readoutTex, roundAxis, showAngle, stateOf } from "./readout";

/** A press this close to the axis tip (scene units, about a fingertip at the usual size) grabs it. */
const GRAB = 0.35;
/** One arrow key turns the axis by this much: 5°, so 18 presses make a quarter turn. */
const KEY_STEP = 5 * DEG;
/** While dragging, KaTeX typesets at most this often: each render is a few ms. */
const ARC_POINTS = 97;
/** The 0→720° turn of the double-cover demo takes this long: a turn of the plane in 6 s. */
const SWEEP_MS = 12_000;
/** With reduced motion, the turn jumps by 90° this often instead. */
const REDUCED_STEP_MS = 900;
const SVG = "http://www.w3.org/2000/svg";

interface Drag {
  readonly pointer: number;
  readonly kind: "axis" | "view";
  readonly from: { x: number; y: number };
  readonly start: Quat;
}

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

class AxisAngle extends WidgetElement<"axis-angle"> {
  private view: SceneView | undefined;
  private readonly stage = document.createElement("div");
  private readonly angleInput = document.createElement("input");
  private readonly angleOut = document.createElement("output");
  private readonly axisInput = document.createElement("input");
  private readonly axisError = document.createElement("p");
  private readonly tex = document.createElement("div");
  private readonly textReadout = document.createElement("ul");
  private liveTex: LiveTex | undefined;
  private cover: { button: HTMLButtonElement; marker: SVGCircleElement; sentence: HTMLElement } | undefined;
  private playing = false;
  private frame: number | undefined;
  private stepTimer: ReturnType<typeof setInterval> | undefined;

  private viewQuat: Quat = START_VIEW;
  private readonly input = wireStage<Drag>(this.stage, {
    label: "The axis on its sphere and the aeroplane it turns",
    key: (e) => {
      this.onKey(e);
    },
    press: (e) => this.onPointerDown(e),
    move: (e, d) => {
      this.onPointerMove(e, d);
    },
  });

  private world = new Group();
  private plane = buildAeroplane();
  private axisGroup = new Group();
  private arc = new Line(new BufferGeometry(), new LineBasicMaterial({ color: 0xe07b00 }));

  constructor() {
    super("axis-angle");
  }

  private get axis(): Vec3 {
    return this.state.axis;
  }

  private get angle(): number {
    return this.state.angle;
  }

  override connectedCallback(): void {
    super.connectedCallback();
    // Moved in the DOM after being disposed: build the picture again.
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
    this.liveTex = new LiveTex(this.tex, this, () => ({
      tex: readoutTex(stateOf(this.axis, this.angle)),
      text: readoutLines(stateOf(this.axis, this.angle))
        .map((l) => l.text)
        .join("; "),
    }));
    const id = this.widgetId;

    const controls = document.createElement("div");
    controls.className = "aa-controls";
    const angleLabel = document.createElement("label");
    angleLabel.htmlFor = `${id}-angle`;
    angleLabel.textContent = "Angle θ";
    this.angleInput.type = "range";
    this.angleInput.id = `${id}-angle`;
    this.angleInput.min = "-360";
    this.angleInput.max = "720";
    this.angleInput.step = "1";
    this.angleInput.addEventListener("input", () => {
      this.pause();
      this.setValues({ angle: Number(this.angleInput.value) });
    });
    this.angleOut.htmlFor.add(this.angleInput.id);
    this.angleOut.className = "aa-angle-out";
    const angleRow = document.createElement("div");
    angleRow.className = "aa-angle";
    angleRow.append(angleLabel, this.angleInput, this.angleOut);

    const axisLabel = document.createElement("label");
    axisLabel.htmlFor = `${id}-axis`;
    axisLabel.textContent = "Axis x, y, z";
    this.axisInput.id = `${id}-axis`;
    this.axisInput.type = "text";
    this.axisInput.spellcheck = false;
    this.axisInput.autocomplete = "off";
    this.axisError.className = "aa-error";
    this.axisError.id = `${id}-axis-error`;
    this.axisError.setAttribute("aria-live", "polite");
    this.axisInput.setAttribute("aria-describedby", this.axisError.id);
    const commitAxis = (): void => {
      this.typeAxis(this.axisInput.value);
    };
    this.axisInput.addEventListener("change", commitAxis);
    this.axisInput.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commitAxis();
    });
    const axisRow = document.createElement("div");
    axisRow.className = "aa-axis";
    axisRow.append(axisLabel, this.axisInput, this.axisError);

    const preset = document.createElement("button");
    preset.type = "button";
    preset.className = "aa-preset";
    preset.textContent = "90° about z";
    preset.addEventListener("click", () => {
      this.pause();
      this.setValues({ axis: V.Z_AXIS, angle: 90 });
    });
    controls.append(angleRow, axisRow, preset);
    const cover = this.state.sweep ? this.buildCover() : undefined;

    // scene-stage: the look every 3D stage shares (src/scene/stage.css).
    this.stage.className = "aa-stage scene-stage";

    this.tex.className = "aa-tex";
    this.tex.setAttribute("aria-hidden", "true");
    // The same values in words; the typeset formula beside it is for the eye.
    this.textReadout.className = "aa-text visually-hidden";
    this.textReadout.setAttribute("aria-label", "Values");

    const layout = document.createElement("div");
    layout.className = "aa-layout";
    const readouts = document.createElement("div");
    readouts.className = "aa-readouts";
    readouts.append(this.tex, this.textReadout);
    layout.append(this.stage, readouts);
    this.body.append(controls, layout);
    if (cover) this.body.append(cover);
    this.keepsArrowKeys(
      this.stage,
      "Arrow keys turn the axis by 5° about the screen's axes; Shift+arrows turn the view. Drag the axis's tip to move it, drag elsewhere to turn the view.",
    );
    this.buildScene();
  }

  private buildScene(): void {
    this.world = new Group();
    this.plane = buildAeroplane();
    const ghost = buildAeroplane({ ghost: true });
    const sphere = new LineSegments(
      new WireframeGeometry(new SphereGeometry(SPHERE, 16, 10)),
      new LineBasicMaterial({ color: 0x8a8f98, transparent: true, opacity: 0.25 }),
    );
    this.axisGroup = new Group();
    const rod = new Mesh(
      new CylinderGeometry(0.025, 0.025, 2 * SPHERE, 8),
      new MeshBasicMaterial({ color: 0x7b2cbf }),
    );
    const tip = new Mesh(new SphereGeometry(0.09, 16, 12), new MeshBasicMaterial({ color: 0x7b2cbf }));
    tip.position.y = SPHERE;
    // The axis is modelled along +Y and turned onto r̂ each frame.
    this.axisGroup.add(rod, tip);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(ARC_POINTS * 3), 3));
    this.arc = new Line(geometry, new LineBasicMaterial({ color: 0xe07b00 }));
    this.world.add(ghost, this.plane, sphere, this.axisGroup, this.arc);
    this.view = new SceneView(this.stage, {
      name: "axis-angle",
      halfHeight: HALF_HEIGHT,
      label: "An aeroplane turned about the drawn axis, its grey ghost at the reference orientation",
      beforeRender: () => {
        this.place();
      },
    });
    this.view.scene.add(this.world);
    this.view.requestRender();
  }

  /** Moves the objects to the current state: runs inside a frame, only when one is drawn. */
  private place(): void {
    const s = stateOf(this.axis, this.angle);
    toThree(this.viewQuat, this.world.quaternion);
    toThree(s.q, this.plane.quaternion);
    const up = new Vector3(0, 1, 0);
    this.axisGroup.quaternion.setFromUnitVectors(up, new Vector3(s.axis.x, s.axis.y, s.axis.z));
    // The arc of θ: a point off the axis turned through 0…θ, near the axis's tip.
    const attr = this.arc.geometry.getAttribute("position") as BufferAttribute;
    const centre = V.scale(s.axis, SPHERE * 0.75);
    const start = V.scale(V.perpendicular(s.axis), 0.45);
    const theta = s.angle * DEG;
    for (let i = 0; i < ARC_POINTS; i++) {
      const p = rotate(fromAxisAngle(s.axis, (theta * i) / (ARC_POINTS - 1)), start);
      attr.setXYZ(i, centre.x + p.x, centre.y + p.y, centre.z + p.z);
    }
    attr.needsUpdate = true;
    this.arc.geometry.computeBoundingSphere();
  }

  protected update(): void {
    const s = stateOf(this.axis, this.angle);
    if (Number(this.angleInput.value) !== s.angle) this.angleInput.value = String(s.angle);
    this.angleInput.setAttribute("aria-valuetext", showAngle(s.angle));
    this.angleOut.textContent = showAngle(s.angle);
    if (document.activeElement !== this.axisInput)
      this.axisInput.value = this.text("axis").replaceAll(",", ", ");
    const lines = readoutLines(s);
    this.textReadout.replaceChildren(
      ...lines.map((l) => {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        li.textContent = l.text;
        return li;
      }),
    );
    this.updateCover(s.angle);
    this.scheduleTex();
    this.view?.requestRender();
  }

  protected describe(): string {
    const said = describeState(stateOf(this.axis, this.angle));
    return this.cover ? `${said} ${coverSentence(this.angle)}` : said;
  }

  private typeAxis(text: string): void {
    try {
      const v = parseVec3(text);
      if (V.lengthSq(v) === 0)
        throw new RangeError("the zero vector has no direction: give a non-zero vector");
      this.axisError.textContent = "";
      this.axisInput.removeAttribute("aria-invalid");
      this.setValues({ axis: v }, { axis: text.trim() });
    } catch (e) {
      // The previous axis stays: a typo loses nothing.
      this.axisError.textContent = `Not an axis: ${e instanceof Error ? e.message : "give three numbers x, y, z"}. The axis is still ${this.text("axis")}.`;
      this.axisInput.setAttribute("aria-invalid", "true");
    }
  }

  private setAxis(v: Vec3): void {
    const a = roundAxis(V.normalize(v));
    if (V.lengthSq(a) === 0) return;
    this.setValues({ axis: a });
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    if (e.shiftKey) {
      this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, 3 * KEY_STEP));
      this.view?.requestRender();
      return;
    }
    this.setAxis(turnInView(this.viewQuat, keyTurn(e.key, KEY_STEP), V.normalize(this.axis)));
  }

  private onPointerDown(e: PointerEvent): Drag | undefined {
    if (!this.view?.drawing) return undefined;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    const tip = rotate(this.viewQuat, V.scale(V.normalize(this.axis), SPHERE));
    const nearTip = Math.hypot(tip.x - p.x, tip.y - p.y) < GRAB && tip.z >= -0.2;
    return { pointer: e.pointerId, kind: nearTip ? "axis" : "view", from: p, start: this.viewQuat };
  }

  private onPointerMove(e: PointerEvent, d: Drag): void {
    if (!this.view) return;
    const p = this.view.cameraPoint(e.clientX, e.clientY);
    if (d.kind === "axis") {
      this.setAxis(worldDirectionAt(this.viewQuat, p.x, p.y, SPHERE));
    } else {
      this.viewQuat = dragView(d.start, arcballTurn(d.from, p, SPHERE));
      this.view.requestRender();
    }
  }

  private scheduleTex(): void {
    this.liveTex?.update(this.input.drag !== undefined || this.playing);
  }

  /* ------------------------------------------------------- the double cover, 0 → 720° */

  private buildCover(): HTMLElement {
    const box = document.createElement("div");
    box.className = "aa-cover";
    const button = document.createElement("button");
    button.type = "button";
    button.className = "aa-cover-play";
    button.addEventListener("click", () => {
      if (this.playing) this.pause();
      else this.play();
    });
    const plot = coverPlot(0);
    const svg = document.createElementNS(SVG, "svg");
    svg.setAttribute("viewBox", `0 0 ${plot.width} ${plot.height}`);
    svg.setAttribute("class", "aa-cover-plot");
    svg.setAttribute("role", "img");
    svg.setAttribute(
      "aria-label",
      "Plot of w = cos θ/2 against θ from 0 to 720°: 1 at 0°, 0 at 180°, −1 at 360° where the plane is back at its start, 0 at 540°, 1 again at 720°.",
    );
    const line = (x1: number, y1: number, x2: number, y2: number, cls: string): SVGLineElement => {
      const l = document.createElementNS(SVG, "line");
      for (const [k, v] of [
        ["x1", x1],
        ["y1", y1],
        ["x2", x2],
        ["y2", y2],
      ] as const)
        l.setAttribute(k, v.toFixed(1));
      l.setAttribute("class", cls);
      return l;
    };
    const text = (x: number, y: number, t: string, anchor = "middle"): SVGTextElement => {
      const el = document.createElementNS(SVG, "text");
      el.setAttribute("x", x.toFixed(1));
      el.setAttribute("y", y.toFixed(1));
      el.setAttribute("text-anchor", anchor);
      el.textContent = t;
      return el;
    };
    svg.append(line(plot.x(0), plot.y(0), plot.x(COVER_MAX), plot.y(0), "aa-cover-axis"));
    for (let deg = 0; deg <= COVER_MAX; deg += COVER_STEP * 2) {
      svg.append(
        line(
          plot.x(deg),
          plot.y(1),
          plot.x(deg),
          plot.y(-1),
          deg === 360 ? "aa-cover-turn" : "aa-cover-grid",
        ),
        text(plot.x(deg), plot.height - 1, `${deg}°`),
      );
    }
    for (const w of [1, -1]) svg.append(text(plot.x(0) - 4, plot.y(w) + 4, w > 0 ? "1" : "\u22121", "end"));
    svg.append(text(plot.x(0) - 4, plot.y(0) + 4, "w", "end"));
    const curve = document.createElementNS(SVG, "path");
    curve.setAttribute("d", plot.curve);
    curve.setAttribute("class", "aa-cover-curve");
    const marker = document.createElementNS(SVG, "circle");
    marker.setAttribute("r", "5");
    marker.setAttribute("class", "aa-cover-marker");
    svg.append(curve, marker);
    const sentence = document.createElement("p");
    sentence.className = "aa-cover-sentence";
    box.append(button, svg, sentence);
    this.cover = { button, marker, sentence };
    return box;
  }

  private updateCover(angle: number): void {
    if (!this.cover) return;
    const { button, marker, sentence } = this.cover;
    button.textContent = this.playing
      ? "Pause"
      : reducedMotion()
        ? "Turn 0° → 720° (in 90° steps)"
        : "Turn 0° → 720°";
    const m = coverPlot(angle).marker;
    marker.style.display = m ? "" : "none";
    if (m) {
      marker.setAttribute("cx", m.x.toFixed(1));
      marker.setAttribute("cy", m.y.toFixed(1));
    }
    sentence.textContent = coverSentence(angle);
  }

  override step(direction: 1 | -1): boolean {
    if (!this.cover) return false;
    const next = coverStep(this.angle, direction);
    if (next === undefined) return false;
    this.pause();
    this.setValues({ angle: next });
    return true;
  }

  private play(): void {
    if (this.playing) return;
    this.playing = true;
    if (this.angle < 0 || this.angle >= COVER_MAX) this.setValues({ angle: 0 });
    if (reducedMotion()) {
      // Jumps, not motion: the same stops as the clicker's.
      this.stepTimer = setInterval(() => {
        const next = coverStep(this.angle, 1);
        if (next === undefined) this.pause();
        else this.setValues({ angle: next });
      }, REDUCED_STEP_MS);
      this.update();
      return;
    }
    let last = performance.now();
    const tick = (now: number): void => {
      if (!this.playing) return;
      const dt = Math.min(100, now - last);
      last = now;
      const angle = Math.min(COVER_MAX, this.angle + (COVER_MAX * dt) / SWEEP_MS);
      this.setValues({ angle: Math.round(angle * 10) / 10 });
      if (angle >= COVER_MAX) this.pause();
      else this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
    this.update();
  }

  private pause(): void {
    if (!this.playing) return;
    this.playing = false;
    if (this.frame !== undefined) cancelAnimationFrame(this.frame);
    if (this.stepTimer !== undefined) clearInterval(this.stepTimer);
    this.frame = undefined;
    this.stepTimer = undefined;
    // Whole degrees once it stops: a shared link should not say θ = 123.4.
    this.setValues({ angle: Math.round(this.angle) });
  }

  override reset(): void {
    this.pause();
    super.reset();
  }
}

defineWidget("axis-angle", AxisAngle);

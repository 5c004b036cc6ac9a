/**
 * <compose-order q1="…" q2="…">: two aeroplanes side by side, the left turned by q2 q1 and
 * the right by q1 q2. A scrubber s ∈ [0, 2] builds each product in two stages (Play runs
 * it, the presentation clicker steps it 0 → 1 → 2), and a toggle reads the same product
 * as two turns about the world axes (right to left) or about the plane's own axes (left to
 * right). Each factor's axis is drawn as a rod in its colour, with an arc for how far it
 * has turned; about the body axes the second rod rides with the plane. Dragging either
 * view, or the arrow keys, turns both cameras together. The math is ./compose and src/math.
 */
import "./compose-order.css";
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Group,
  LatheGeometry,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Sprite,
  SpriteMaterial,
  Vector2,
  Vector3,
} from "three";
import type { Quat } from "../../math/quat";
import * as V from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { arcballTurn, dragView, isArrowKey, keyTurn } from "../../scene/arcball";
import { toThree } from "../../scene/convert";
import { SceneView } from "../../scene/view";
import { WidgetElement, defineWidget } from "../base";
import { LiveTex } from "../live-tex";
import { parseAttr, WIDGETS } from "../../core/schema";
import type { Frame } from "./compose";
import { S_MAX, clampS, isFrame, nextStop, previousStop } from "./compose";
import { buildTurnArc, showTurn, type TurnArc } from "./arc";
import { mergeByColour } from "./merge";
import {
  ARC_HEIGHT,
  ARC_RADIUS,
  ARC_TUBE,
  AXIS_LENGTH,
  FACTOR_AXIS_LENGTH,
  HALF_HEIGHT,
  Q1_COLOUR,
  Q2_COLOUR,
  START_VIEW,
  WORLD_AXIS_COLOUR,
} from "./layout";
import type { ComposeState, ReadoutLine, Side } from "./readout";
import {
  DEG,
  composeState,
  describeState,
  exactUnit,
  frameWords,
  judge,
  orderWords,
  readQuatInput,
  readoutLines,
  readoutTex,
  showS,
} from "./readout";

/** One unit of s (one whole rotation) takes this long when played: slow enough to follow. */
const STAGE_MS = 1600;
/** Play rests this long at s = 1, between the two turns, so that the stages read as two. */
const HOLD_MS = 500;
/** With reduced motion, Play jumps by half a turn this often instead of moving. */
const REDUCED_STEP_MS = 900;
const REDUCED_STEP = 0.5;
/** One arrow key turns both views by this much. */
const KEY_STEP = 8 * DEG;
/** The arcball's sphere: about the size of the drawn axes. */
const ARCBALL_RADIUS = AXIS_LENGTH;
/** The faded axis and arc of the factor not turning now. */
const IDLE_OPACITY = 0.3;

type QName = "q1" | "q2";

function reducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

/** s as the URL keeps it: two decimals, the scrubber's own step. */
function roundS(s: number): number {
  return Math.round(clampS(s) * 100) / 100;
}

interface AxisParts {
  /** The rod, its tip and the arc, modelled along +Y and turned onto the axis. */
  readonly group: Group;
  readonly material: MeshBasicMaterial;
  readonly arc: TurnArc;
}

interface ViewParts {
  readonly side: Side;
  readonly stage: HTMLDivElement;
  readonly caption: HTMLParagraphElement;
  view: SceneView | undefined;
  world: Group;
  plane: Group;
  /** By factor: the product's left factor and its right one. */
  axes: { left: AxisParts; right: AxisParts } | undefined;
  textures: CanvasTexture[];
}

interface Field {
  readonly input: HTMLInputElement;
  readonly message: HTMLParagraphElement;
  /** The last refused text's reason, shown until a good value or a reset replaces it. */
  error: string;
}

class ComposeOrder extends WidgetElement<"compose-order"> {
  private readonly views: readonly [ViewParts, ViewParts] = [this.viewParts("left"), this.viewParts("right")];
  private readonly viewsBox = document.createElement("div");
  private readonly fields = new Map<QName, Field>();
  private readonly radios = new Map<Frame, HTMLInputElement>();
  private readonly playButton = document.createElement("button");
  private readonly scrubber = document.createElement("input");
  private readonly sOut = document.createElement("output");
  private readonly tex = document.createElement("div");
  private readonly textReadout = document.createElement("ul");
  private readonly items = new Map<ReadoutLine["name"], HTMLLIElement>();
  private liveTex: LiveTex | undefined;

  private viewQuat: Quat = START_VIEW;
  private drag: { pointer: number; side: Side; from: { x: number; y: number }; start: Quat } | undefined;
  /** While playing: the s drawn, ahead of the state, which takes it when the motion stops. */
  private liveS: number | undefined;
  private motion:
    | { readonly kind: "frames"; target: number; hold: boolean; last: number; held: number; frame: number }
    | { readonly kind: "jumps"; timer: ReturnType<typeof setInterval> }
    | undefined;
  private cached: ComposeState | undefined;
  /** The scrubber's thumb is held: its input events come as fast as a drag's. */
  private scrubbing = false;

  constructor() {
    super("compose-order");
  }

  private viewParts(side: Side): ViewParts {
    return {
      side,
      stage: document.createElement("div"),
      caption: document.createElement("p"),
      view: undefined,
      world: new Group(),
      plane: new Group(),
      axes: undefined,
      textures: [],
    };
  }

  /* ---------------------------------------------------------- state */

  private get frame(): Frame {
    const f = this.state.frame;
    return isFrame(f) ? f : "world";
  }

  private get s(): number {
    return this.liveS ?? clampS(this.state.s);
  }

  /** The rotation a factor stands for: its unit multiple; the lesson's value if it is zero. */
  private unit(name: QName): Quat {
    const judged = judge(label(name), this.state[name]);
    if (judged.unit) return judged.unit;
    const spec = WIDGETS["compose-order"].attributes[name];
    return parseAttr(spec, spec.default) as Quat;
  }

  private current(): ComposeState {
    this.cached ??= composeState(this.unit("q1"), this.unit("q2"), this.frame, this.s, {
      q1: exactUnit(this.text("q1")),
      q2: exactUnit(this.text("q2")),
    });
    return this.cached;
  }

  /* ---------------------------------------------------------- building */

  override connectedCallback(): void {
    super.connectedCallback();
    // Moved in the DOM after being disposed: build the pictures again.
    if (this.views[0].view === undefined && this.viewsBox.isConnected) this.buildScenes();
  }

  override disconnectedCallback(): void {
    this.stop();
    super.disconnectedCallback();
    // A move is a disconnect then a connect in one task: dispose only if it stays away.
    setTimeout(() => {
      if (!this.isConnected) {
        for (const v of this.views) {
          v.view?.dispose();
          v.view = undefined;
          for (const t of v.textures) t.dispose();
          v.textures = [];
        }
      }
    }, 0);
  }

  protected setup(): void {
    this.liveTex = new LiveTex(this.tex, this, () => {
      const st = this.current();
      return {
        tex: readoutTex(st),
        text: readoutLines(st)
          .map((l) => l.text)
          .join("; "),
      };
    });
    const id = this.widgetId;

    const inputs = document.createElement("div");
    inputs.className = "co-inputs";
    const swap = document.createElement("button");
    swap.type = "button";
    swap.className = "co-swap";
    swap.textContent = "Swap q₁ and q₂";
    swap.addEventListener("click", () => {
      this.swap();
    });
    inputs.append(this.field("q1"), this.field("q2"), swap);

    const frames = document.createElement("fieldset");
    frames.className = "co-frames";
    const legend = document.createElement("legend");
    legend.textContent = "Read each product as";
    frames.append(legend);
    for (const f of ["world", "body"] as const) {
      const radio = document.createElement("input");
      radio.type = "radio";
      radio.name = `${id}-frame`;
      radio.id = `${id}-frame-${f}`;
      radio.value = f;
      radio.addEventListener("change", () => {
        if (radio.checked) this.setValues({ frame: f });
      });
      const l = document.createElement("label");
      l.htmlFor = radio.id;
      l.textContent = frameWords(f);
      const wrap = document.createElement("span");
      wrap.className = "co-frame";
      wrap.append(radio, l);
      frames.append(wrap);
      this.radios.set(f, radio);
    }

    const scrub = document.createElement("div");
    scrub.className = "co-scrub";
    this.playButton.type = "button";
    this.playButton.className = "co-play";
    this.playButton.addEventListener("click", () => {
      if (this.motion) this.pause();
      else this.play();
    });
    const sLabel = document.createElement("label");
    sLabel.htmlFor = `${id}-s`;
    sLabel.textContent = "Progress s";
    this.scrubber.type = "range";
    this.scrubber.id = `${id}-s`;
    this.scrubber.min = "0";
    this.scrubber.max = String(S_MAX);
    this.scrubber.step = "0.01";
    this.scrubber.addEventListener("input", () => {
      this.stop();
      this.setValues({ s: roundS(Number(this.scrubber.value)) });
    });
    this.scrubber.addEventListener("pointerdown", () => {
      this.scrubbing = true;
    });
    // change comes as the thumb is let go: the readout is typeset at once then.
    this.scrubber.addEventListener("change", () => {
      this.scrubbing = false;
      this.refresh(false);
    });
    this.scrubber.addEventListener("pointerup", () => {
      this.scrubbing = false;
    });
    this.sOut.htmlFor.add(this.scrubber.id);
    this.sOut.className = "co-s-out";
    scrub.append(this.playButton, sLabel, this.scrubber, this.sOut);

    const explain = document.createElement("p");
    explain.className = "co-explain";
    explain.textContent =
      "q₂ q₁ means “q₁ about the world axes, then q₂ about the world axes”, which is the same as “q₂ first, then q₁ about the plane's own, turned axes”.";

    const legendLine = document.createElement("p");
    legendLine.className = "co-legend";
    legendLine.append(
      swatch("co-swatch-q1"),
      "q₁'s axis ",
      swatch("co-swatch-q2"),
      "q₂'s axis. The arcs show how far each has turned; faded: not turning now.",
    );

    this.viewsBox.className = "co-views";
    this.viewsBox.tabIndex = 0;
    this.viewsBox.setAttribute("role", "application");
    this.viewsBox.setAttribute("aria-label", "The two aeroplanes, q₂ q₁ on the left and q₁ q₂ on the right");
    this.viewsBox.addEventListener("keydown", (e) => {
      this.onKey(e);
    });
    for (const v of this.views) {
      const figure = document.createElement("div");
      figure.className = `co-view co-view-${v.side}`;
      v.caption.className = "co-caption";
      v.stage.className = "co-stage";
      v.stage.addEventListener("pointerdown", (e) => {
        this.onPointerDown(e, v);
      });
      v.stage.addEventListener("pointermove", (e) => {
        this.onPointerMove(e);
      });
      const end = (e: PointerEvent): void => {
        if (this.drag?.pointer === e.pointerId) this.drag = undefined;
      };
      v.stage.addEventListener("pointerup", end);
      v.stage.addEventListener("pointercancel", end);
      figure.append(v.caption, v.stage);
      this.viewsBox.append(figure);
    }

    this.tex.className = "co-tex";
    const powerNote = document.createElement("p");
    powerNote.className = "co-power";
    powerNote.textContent = "qᵗ is the first fraction t of q's turn: slerp(1, q; t).";
    // The same values in words; the typeset formula beside it is for the eye.
    this.textReadout.className = "co-text visually-hidden";
    this.textReadout.setAttribute("aria-label", "Values");

    this.body.append(
      inputs,
      frames,
      scrub,
      explain,
      legendLine,
      this.viewsBox,
      this.tex,
      powerNote,
      this.textReadout,
    );
    this.keepsArrowKeys(this.viewsBox, "Arrow keys turn both views; so does dragging either of them.");
    this.buildScenes();
  }

  private field(name: QName): HTMLDivElement {
    const base = `${this.widgetId}-${name}`;
    const wrap = document.createElement("div");
    wrap.className = "co-field";
    const l = document.createElement("label");
    l.htmlFor = base;
    l.append(label(name), hidden(", w first: w, x, y, z"));
    const input = document.createElement("input");
    input.type = "text";
    input.id = base;
    input.autocomplete = "off";
    input.spellcheck = false;
    input.placeholder = "w, x, y, z";
    const message = document.createElement("p");
    message.id = `${base}-message`;
    message.className = "co-message";
    message.setAttribute("aria-live", "polite");
    input.setAttribute("aria-describedby", message.id);
    const commit = (): void => {
      this.typeQuat(name, input.value);
    };
    // change fires on Enter and on leaving the field: the student has stopped typing.
    input.addEventListener("change", commit);
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") commit();
    });
    wrap.append(l, input, message);
    this.fields.set(name, { input, message, error: "" });
    return wrap;
  }

  private buildScenes(): void {
    for (const v of this.views) this.buildScene(v);
  }

  private buildScene(v: ViewParts): void {
    v.world = new Group();
    v.plane = mergeByColour(buildAeroplane());
    v.textures = [];
    const ghost = mergeByColour(buildAeroplane({ ghost: true }));
    v.world.add(ghost, v.plane);
    this.addWorldAxes(v);
    // In the left view (q2 q1) the left factor is q2; in the right view (q1 q2) it is q1.
    const colourOf = (factor: "left" | "right"): number =>
      (v.side === "left") === (factor === "left") ? Q2_COLOUR : Q1_COLOUR;
    v.axes = { left: buildAxis(colourOf("left")), right: buildAxis(colourOf("right")) };
    v.world.add(v.axes.left.group, v.axes.right.group);
    v.view = new SceneView(v.stage, {
      name: "compose-order",
      halfHeight: HALF_HEIGHT,
      label:
        v.side === "left"
          ? "The aeroplane turned by q₂ q₁, its grey ghost at the start, with the world axes and the axes of q₁ and q₂"
          : "The aeroplane turned by q₁ q₂, its grey ghost at the start, with the world axes and the axes of q₁ and q₂",
      beforeRender: () => {
        this.place(v);
      },
    });
    v.view.scene.add(v.world);
    v.view.requestRender();
  }

  private addWorldAxes(v: ViewParts): void {
    // One LineSegments for the three axes: one draw call instead of three.
    const L = AXIS_LENGTH;
    const g = new BufferGeometry();
    g.setAttribute(
      "position",
      new BufferAttribute(new Float32Array([-L, 0, 0, L, 0, 0, 0, -L, 0, 0, L, 0, 0, 0, -L, 0, 0, L]), 3),
    );
    v.world.add(new LineSegments(g, new LineBasicMaterial({ color: WORLD_AXIS_COLOUR })));
    for (const [name, dir] of [
      ["x", V.X_AXIS],
      ["y", V.Y_AXIS],
      ["z", V.Z_AXIS],
    ] as const) {
      const texture = letterTexture(name);
      v.textures.push(texture);
      const sprite = new Sprite(new SpriteMaterial({ map: texture, depthWrite: false, transparent: true }));
      const at = V.scale(dir, L + 0.18);
      sprite.position.set(at.x, at.y, at.z);
      sprite.scale.set(0.3, 0.3, 1);
      v.world.add(sprite);
    }
  }

  /** Moves one view's objects to the current state: runs inside a frame, only when one is drawn. */
  private place(v: ViewParts): void {
    const st = this.current()[v.side];
    toThree(this.viewQuat, v.world.quaternion);
    toThree(st.now, v.plane.quaternion);
    if (!v.axes) return;
    for (const line of st.axes) {
      const parts = v.axes[line.factor];
      const dir = line.direction;
      parts.group.visible = dir !== undefined;
      if (!dir) continue;
      parts.group.quaternion.setFromUnitVectors(UP, TMP.set(dir.x, dir.y, dir.z));
      parts.material.opacity = line.active ? 1 : IDLE_OPACITY;
      showTurn(parts.arc, line.done, ARC_RADIUS, ARC_HEIGHT);
    }
  }

  /* ---------------------------------------------------------- drawing the state */

  protected update(): void {
    this.cached = undefined;
    const st = this.current();
    for (const [name, f] of this.fields) {
      if (document.activeElement !== f.input) f.input.value = this.text(name);
      // A zero q from a link is said too: the lesson's value stands in for it (unit()).
      const judged = judge(label(name), this.state[name]);
      f.message.textContent = f.error || judged.note;
      f.message.classList.toggle("is-error", f.error !== "" || judged.unit === undefined);
      if (f.error) f.input.setAttribute("aria-invalid", "true");
      else f.input.removeAttribute("aria-invalid");
    }
    for (const [f, radio] of this.radios) radio.checked = f === st.frame;
    this.playButton.textContent = this.motion ? "Pause" : reducedMotion() ? "Play (in steps)" : "Play";
    for (const v of this.views) {
      const view = st[v.side];
      v.caption.replaceChildren(
        strong(v.side === "left" ? "q₂ q₁" : "q₁ q₂"),
        `: ${orderWords(view, st.frame)}`,
      );
    }
    this.refresh(false);
  }

  /** What changes with s: cheap enough for every frame of Play. */
  private refresh(busy: boolean): void {
    this.cached = undefined;
    const st = this.current();
    const s = st.s;
    if (Math.abs(Number(this.scrubber.value) - s) > 1e-9) this.scrubber.value = String(roundS(s));
    const lines = readoutLines(st);
    const sLine = lines.find((l) => l.name === "s")?.text ?? "";
    this.scrubber.setAttribute("aria-valuetext", sLine);
    this.sOut.textContent = `s = ${showS(s)}`;
    if (this.items.size === 0) {
      for (const l of lines) {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        this.items.set(l.name, li);
        this.textReadout.append(li);
      }
    }
    for (const l of lines) {
      const li = this.items.get(l.name);
      if (li && li.textContent !== l.text) li.textContent = l.text;
    }
    this.liveTex?.update(busy || this.drag !== undefined || this.scrubbing);
    for (const v of this.views) v.view?.requestRender();
  }

  protected describe(): string {
    return describeState(this.current());
  }

  /* ---------------------------------------------------------- input */

  private typeQuat(name: QName, text: string): void {
    const f = this.fields.get(name);
    if (!f) return;
    const read = readQuatInput(label(name), text);
    if (!read.ok) {
      // The previous value stays: a typo loses nothing.
      // Said by the field's own live message, not the widget's status as well.
      f.error = `${read.message} ${label(name)} is still ${this.text(name)}.`;
      this.update();
      return;
    }
    f.error = "";
    if (text.trim() === this.text(name)) {
      this.update();
      return;
    }
    this.setValues({ [name]: read.q }, { [name]: text.trim() });
  }

  private swap(): void {
    for (const f of this.fields.values()) f.error = "";
    const a = this.state.q1;
    const b = this.state.q2;
    this.setValues({ q1: b, q2: a }, { q1: this.text("q2"), q2: this.text("q1") });
  }

  override reset(): void {
    this.stop();
    for (const f of this.fields.values()) f.error = "";
    super.reset();
  }

  /* ---------------------------------------------------------- the scrubber in motion */

  override step(direction: 1 | -1): boolean {
    // A step during a motion goes on from where that motion was heading.
    const from = this.motion?.kind === "frames" ? this.motion.target : this.s;
    const to = direction > 0 ? nextStop(from) : previousStop(from);
    if (to === undefined) return false;
    this.stop();
    if (direction > 0 && !reducedMotion()) this.runTo(to, false);
    else this.setValues({ s: to });
    return true;
  }

  private play(): void {
    if (this.motion) return;
    if (this.s >= S_MAX) this.setValues({ s: 0 });
    if (reducedMotion()) {
      // Jumps, not motion: half a turn at a time, the stops a reader can take in.
      const timer = setInterval(() => {
        const next = Math.min(S_MAX, Math.floor(this.s / REDUCED_STEP + 1e-9) * REDUCED_STEP + REDUCED_STEP);
        if (next >= S_MAX) this.stop();
        this.setValues({ s: next });
      }, REDUCED_STEP_MS);
      this.motion = { kind: "jumps", timer };
      this.update();
      return;
    }
    this.runTo(S_MAX, this.s < 1);
  }

  /** Moves s to `target` over frames; with `hold`, rests at s = 1 on the way. */
  private runTo(target: number, hold: boolean): void {
    this.liveS = this.s;
    const tick = (now: number): void => {
      const m = this.motion;
      if (m?.kind !== "frames") return;
      const dt = Math.min(100, now - m.last);
      m.last = now;
      const was = this.liveS ?? 0;
      let s = was;
      if (m.hold && was === 1) {
        m.held += dt;
        if (m.held >= HOLD_MS) m.hold = false;
      } else {
        s = Math.min(m.target, was + dt / STAGE_MS);
        if (m.hold && s >= 1) s = 1;
      }
      this.liveS = s;
      this.cached = undefined;
      // Said once, as the rest between the two turns begins: not a message per frame.
      if (m.hold && s === 1 && was < 1) this.announce(`The first turn is done. ${this.describe()}`);
      if (s >= m.target) {
        this.finish();
        return;
      }
      this.refresh(true);
      m.frame = requestAnimationFrame(tick);
    };
    this.motion = {
      kind: "frames",
      target,
      hold,
      last: performance.now(),
      held: 0,
      frame: requestAnimationFrame(tick),
    };
    this.update();
  }

  /** The motion reached its target: the state takes it, which writes the URL and says it. */
  private finish(): void {
    const target = this.motion?.kind === "frames" ? this.motion.target : this.s;
    this.stop();
    this.setValues({ s: roundS(target) });
  }

  private pause(): void {
    const s = this.s;
    this.stop();
    this.setValues({ s: roundS(s) });
  }

  /** Ends any motion where it is, without touching the state (the caller sets s). */
  private stop(): void {
    const m = this.motion;
    if (m?.kind === "frames") cancelAnimationFrame(m.frame);
    if (m?.kind === "jumps") clearInterval(m.timer);
    this.motion = undefined;
    this.liveS = undefined;
    this.cached = undefined;
    this.playButton.textContent = reducedMotion() ? "Play (in steps)" : "Play";
  }

  /* ---------------------------------------------------------- turning the views */

  private renderBoth(): void {
    for (const v of this.views) v.view?.requestRender();
  }

  private onKey(e: KeyboardEvent): void {
    if (!isArrowKey(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    this.viewQuat = dragView(this.viewQuat, keyTurn(e.key, e.shiftKey ? 3 * KEY_STEP : KEY_STEP));
    this.renderBoth();
  }

  private onPointerDown(e: PointerEvent, v: ViewParts): void {
    if (!v.view?.drawing || (e.pointerType === "mouse" && e.button !== 0)) return;
    const p = v.view.cameraPoint(e.clientX, e.clientY);
    this.drag = { pointer: e.pointerId, side: v.side, from: p, start: this.viewQuat };
    v.stage.setPointerCapture(e.pointerId);
    this.viewsBox.focus({ preventScroll: true });
    e.preventDefault();
  }

  private onPointerMove(e: PointerEvent): void {
    const d = this.drag;
    if (!d || d.pointer !== e.pointerId) return;
    const view = this.views[d.side === "left" ? 0 : 1].view;
    if (!view) return;
    const p = view.cameraPoint(e.clientX, e.clientY);
    this.viewQuat = dragView(d.start, arcballTurn(d.from, p, ARCBALL_RADIUS));
    this.renderBoth();
  }
}

function label(name: QName): string {
  return name === "q1" ? "q₁" : "q₂";
}

function hidden(text: string): HTMLSpanElement {
  const span = document.createElement("span");
  span.className = "visually-hidden";
  span.textContent = text;
  return span;
}

function strong(text: string): HTMLElement {
  const b = document.createElement("strong");
  b.textContent = text;
  return b;
}

function swatch(className: string): HTMLSpanElement {
  const s = document.createElement("span");
  s.className = `co-swatch ${className}`;
  s.setAttribute("aria-hidden", "true");
  return s;
}

const UP = new Vector3(0, 1, 0);
const TMP = new Vector3();

/** A factor's axis: a rod through the origin, a cone at its + end and the arc of its turn, along +Y. */
function buildAxis(colour: number): AxisParts {
  const material = new MeshBasicMaterial({ color: colour, transparent: true });
  // The rod and its arrowhead as one outline turned about +Y: one draw call, not two.
  const L = FACTOR_AXIS_LENGTH;
  const outline = [
    new Vector2(0, -L),
    new Vector2(0.025, -L),
    new Vector2(0.025, L),
    new Vector2(0.08, L),
    new Vector2(0, L + 0.22),
  ];
  const rod = new Mesh(new LatheGeometry(outline, 16), material);
  const arc = buildTurnArc(material, ARC_RADIUS, ARC_HEIGHT, ARC_TUBE);
  const group = new Group();
  group.add(rod, arc.ring, arc.head);
  return { group, material, arc };
}

/** An axis letter, drawn once into a small canvas: three.js has no text of its own. */
function letterTexture(letter: string): CanvasTexture {
  const canvas = document.createElement("canvas");
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext("2d");
  if (ctx) {
    ctx.font = "italic bold 44px serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillStyle = `#${WORLD_AXIS_COLOUR.toString(16).padStart(6, "0")}`;
    ctx.fillText(letter, 32, 34);
  }
  return new CanvasTexture(canvas);
}

defineWidget("compose-order", ComposeOrder);

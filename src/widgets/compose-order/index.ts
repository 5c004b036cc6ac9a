/**
 * <compose-order q1="…" q2="…">: two aeroplanes side by side, the left turned by q2 q1 and
 * the right by q1 q2. A scrubber s ∈ [0, 2] builds each product in two stages (Play runs
 * it, the presentation clicker steps it 0 → 1 → 2), and a toggle reads the same product
 * as two turns about the world axes (right to left) or about the plane's own axes (left to
 * right). Each factor's axis is drawn as a rod in its colour, with an arc for how far it
 * has turned; about the body axes the second rod rides with the plane. Dragging either
 * view, or the arrow keys, turns both cameras together. The math is ./compose and src/math;
 * the controls are ./panel, the pictures ./scene, the words ./readout.
 */
import "./compose-order.css";
import type { Quat } from "../../math/quat";
import type { ExactQuat } from "../../math/exact";
import { COURSE, quatToAxes, sameConvention } from "../../math/convention";
import { activeConvention } from "../kit/convention";
import { arcballTurn, dragView } from "../../scene/arcball";
import { parseAttr, WIDGETS } from "../../core/schema";
import { defineWidget, type KeyHelp, type StepPosition } from "../base";
import type { CodeRotation } from "../kit/code";
import type { StageInput } from "../../scene/stage";
import type { SceneView } from "../../scene/view";
import { el } from "../kit/dom";
import { RAD_PER_DEG } from "../kit/format";
import { Motion, reducedMotion } from "../kit/motion";
import { SceneWidget } from "../kit/scene-widget";
import { COMPOSE_ORDER_KEYS, summarizeComposeOrder } from "../kit/summaries/compose-order";
import { LiveTex } from "../live-tex";
import type { Frame } from "./compose";
import { S_MAX, clampS, isFrame, nextStop, previousStop, sStepPosition } from "./compose";
import { AXIS_LENGTH, HALF_HEIGHT, START_VIEW } from "./layout";
import type { Panel, QName } from "./panel";
import { buildPanel, label } from "./panel";
import type { ComposeState, ReadoutLine, Side } from "./readout";
import {
  composeState,
  describeState,
  exactUnit,
  judge,
  orderWords,
  readoutLines,
  readoutTex,
  showS,
} from "./readout";
import type { ViewParts } from "./scene";
import { buildView, placeView, viewLabel } from "./scene";

/** One unit of s (one whole rotation) takes this long when played: slow enough to follow. */
const STAGE_MS = 1600;
/** Play rests this long at s = 1, between the two turns, so that the stages read as two. */
const HOLD_MS = 500;
/** With reduced motion, Play jumps by half a turn this often instead of moving. */
const REDUCED_STEP_MS = 900;
const REDUCED_STEP = 0.5;
/** One arrow key turns both views by this much. */
const KEY_STEP = 8 * RAD_PER_DEG;
/** The arcball's sphere: about the size of the drawn axes. */
const ARCBALL_RADIUS = AXIS_LENGTH;

/** s as the URL keeps it: two decimals, the scrubber's own step. */
function roundS(s: number): number {
  return Math.round(clampS(s) * 100) / 100;
}

interface Drag {
  readonly pointer: number;
  readonly side: Side;
  readonly from: { x: number; y: number };
  readonly start: Quat;
}

class ComposeOrder extends SceneWidget<"compose-order", Drag> {
  private input: StageInput<Drag> | undefined;
  private readonly motion = new Motion({
    advance: (dt) => this.advance(dt),
    jump: () => this.jump(),
    jumpMs: REDUCED_STEP_MS,
    start: () => {
      this.start();
    },
    changed: (playing) => {
      if (playing) this.update();
      else this.stopped();
    },
  });
  private panel: Panel | undefined;
  private readonly items = new Map<ReadoutLine["name"], HTMLLIElement>();
  private readonly parts = new Map<Side, ViewParts>();
  private liveTex: LiveTex | undefined;

  protected override viewQuat: Quat = START_VIEW;
  /** While playing smoothly: the s drawn, ahead of the state. */
  private liveS: number | undefined;
  /** A clicker step's stop, for the motion about to start; Play runs to the end. */
  private stepTo: number | undefined;
  /** Where the smooth motion is heading, whether it rests at s = 1 on the way, and how long it has. */
  private target = S_MAX;
  private hold = false;
  private held = 0;
  /** The motion stops without the state taking its s: the caller sets s itself. */
  private quiet = false;
  private cached: ComposeState | undefined;
  /** The scrubber's thumb is held: its input events come as fast as a drag's. */
  private scrubbing = false;

  constructor() {
    super("compose-order");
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
      q1: this.exactText("q1"),
      q2: this.exactText("q2"),
    });
    return this.cached;
  }

  /** The exact form of a typed factor: its text is w first only in the course's convention. */
  private exactText(name: QName): ExactQuat | undefined {
    return sameConvention(activeConvention(), COURSE) ? exactUnit(this.text(name)) : undefined;
  }

  /**
   * The state as the active convention writes it: both factors in its axes, and everything
   * else (products, axes, the planes now) computed from them, as a student of that engine
   * would. The views draw current(), in the course's axes.
   */
  private shown(): ComposeState {
    const { axes } = activeConvention();
    if (axes === "course") return this.current();
    this.shownCache ??= composeState(
      quatToAxes(this.unit("q1"), axes),
      quatToAxes(this.unit("q2"), axes),
      this.frame,
      this.s,
    );
    return this.shownCache;
  }

  private shownCache: ComposeState | undefined;

  /* ---------------------------------------------------------- building */

  protected setup(): void {
    const panel = buildPanel({
      id: this.widgetId,
      motion: this.motion,
      text: (name) => this.text(name),
      typed: (name, q, text) => {
        if (text === this.text(name)) this.update();
        else this.setValues({ [name]: q }, { [name]: text });
      },
      swap: () => {
        this.swap();
      },
      frame: (f) => {
        this.setValues({ frame: f });
      },
      scrub: (s) => {
        this.stop();
        this.setValues({ s: roundS(s) });
      },
      scrubbing: (held) => {
        this.scrubbing = held;
        if (!held) this.refresh(false);
      },
    });
    this.panel = panel;
    this.liveTex = new LiveTex(panel.tex, this, () => {
      const st = this.shown();
      return {
        tex: readoutTex(st),
        text: readoutLines(st)
          .map((l) => l.text)
          .join("; "),
      };
    });
    this.input = this.takeInput(
      panel.viewsBox,
      "The two aeroplanes, q₂ q₁ on the left and q₁ q₂ on the right",
    );
    this.body.append(...panel.nodes);
    this.keepsArrowKeys(panel.viewsBox, "Arrow keys turn both views; so does dragging either of them.");
    for (const v of panel.views) {
      this.addScene(
        v.stage,
        {
          name: "compose-order",
          halfHeight: HALF_HEIGHT,
          label: viewLabel(v.side),
          beforeRender: () => {
            const parts = this.parts.get(v.side);
            if (parts) placeView(parts, this.current()[v.side], this.viewQuat);
          },
        },
        (view) => {
          this.parts.set(v.side, buildView(view, v.side));
        },
        () => {
          for (const t of this.parts.get(v.side)?.textures ?? []) t.dispose();
        },
      );
    }
  }

  /* ---------------------------------------------------------- drawing the state */

  protected update(): void {
    const panel = this.panel;
    if (!panel) return;
    this.cached = undefined;
    this.shownCache = undefined;
    const st = this.shown();
    for (const [name, f] of panel.fields) {
      f.show(this.text(name));
      // A zero q from a link is said too: the lesson's value stands in for it (unit()).
      const judged = judge(label(name), this.state[name]);
      const refused = f.input.getAttribute("aria-invalid") === "true";
      if (!refused) f.error.textContent = judged.note;
      f.error.classList.toggle("is-error", refused || judged.unit === undefined);
    }
    panel.frames.set(st.frame);
    panel.play.refresh();
    for (const v of panel.views) {
      v.caption.replaceChildren(
        el("strong", { text: v.side === "left" ? "q₂ q₁" : "q₁ q₂" }),
        `: ${orderWords(st[v.side], st.frame)}`,
      );
    }
    this.refresh(false);
  }

  /** What changes with s: cheap enough for every frame of Play. */
  private refresh(busy: boolean): void {
    const panel = this.panel;
    if (!panel) return;
    this.cached = undefined;
    this.shownCache = undefined;
    const st = this.shown();
    const lines = readoutLines(st);
    const { input, output } = panel.scrubber;
    panel.scrubber.set(roundS(st.s));
    // The slider speaks the whole line; its output shows s as Play has it (rounded down).
    input.setAttribute("aria-valuetext", lines.find((l) => l.name === "s")?.text ?? "");
    output.textContent = `s = ${showS(st.s)}`;
    if (this.items.size === 0) {
      for (const l of lines) {
        const li = document.createElement("li");
        li.dataset.value = l.name;
        this.items.set(l.name, li);
        panel.textReadout.append(li);
      }
    }
    for (const l of lines) {
      const li = this.items.get(l.name);
      if (li && li.textContent !== l.text) li.textContent = l.text;
    }
    this.liveTex?.update(busy || this.input?.drag !== undefined || this.scrubbing);
    this.requestRender();
  }

  protected describe(): string {
    return describeState(this.shown());
  }

  protected override summary(): readonly string[] {
    const st = this.current();
    return summarizeComposeOrder({
      frame: st.frame,
      s: st.s,
      leftNow: st.left.now,
      rightNow: st.right.now,
      left: st.left.result.q,
      right: st.right.result.q,
      view: this.viewQuat,
    });
  }

  override keyHelp(): readonly KeyHelp[] {
    return COMPOSE_ORDER_KEYS;
  }

  /* ---------------------------------------------------------- input */

  private swap(): void {
    for (const f of this.panel?.fields.values() ?? []) f.clearError();
    const a = this.state.q1;
    const b = this.state.q2;
    this.setValues({ q1: b, q2: a }, { q1: this.text("q2"), q2: this.text("q1") });
  }

  override reset(): void {
    this.stop();
    for (const f of this.panel?.fields.values() ?? []) f.clearError();
    super.reset();
  }

  /* ---------------------------------------------------------- the scrubber in motion */

  /** The s a step goes on from: during a smooth motion, where that motion is heading. */
  private get stepFrom(): number {
    return this.liveS !== undefined ? this.target : this.s;
  }

  override stepPosition(): StepPosition | undefined {
    return sStepPosition(this.stepFrom);
  }

  override step(direction: 1 | -1): boolean {
    const to = direction > 0 ? nextStop(this.stepFrom) : previousStop(this.stepFrom);
    if (to === undefined) return false;
    this.stop();
    if (direction > 0 && !reducedMotion()) {
      this.stepTo = to;
      this.motion.play();
    } else {
      this.setValues({ s: to });
    }
    return true;
  }

  /** Play runs s to the end, resting at s = 1 when it starts before it; a step runs to its stop. */
  private start(): void {
    const to = this.stepTo;
    this.stepTo = undefined;
    if (to === undefined && this.s >= S_MAX) this.setValues({ s: 0 });
    this.target = to ?? S_MAX;
    this.hold = to === undefined && this.s < 1;
    this.held = 0;
    // Smooth motion draws s ahead of the state, which takes it when the motion stops.
    this.liveS = reducedMotion() ? undefined : this.s;
  }

  /** Paused, or at its target: the state takes where it is, which writes the URL and says it. */
  private stopped(): void {
    const s = this.liveS;
    const quiet = this.quiet;
    this.liveS = undefined;
    this.quiet = false;
    this.cached = undefined;
    this.panel?.play.refresh();
    if (!quiet) this.setValues({ s: roundS(s ?? this.s) });
  }

  /** One frame of smooth motion; false once the target is reached. */
  private advance(dt: number): boolean {
    const was = this.liveS ?? 0;
    let s = was;
    if (this.hold && was === 1) {
      this.held += dt;
      if (this.held >= HOLD_MS) this.hold = false;
    } else {
      s = Math.min(this.target, was + dt / STAGE_MS);
      if (this.hold && s >= 1) s = 1;
    }
    this.liveS = s;
    this.cached = undefined;
    if (s >= this.target) return false;
    this.refresh(true);
    // Play's progress is a change like any other: the live status says what changed in the
    // summary at most once per 2 s (the numbers of describe() stay on N).
    this.changed();
    return true;
  }

  /** Reduced motion: jumps, not motion, half a turn at a time, the stops a reader can take in. */
  private jump(): boolean {
    const next = Math.min(S_MAX, Math.floor(this.s / REDUCED_STEP + 1e-9) * REDUCED_STEP + REDUCED_STEP);
    // The last jump is the end: the state has it, and stopping need not set it again.
    if (next >= S_MAX) this.quiet = true;
    this.setValues({ s: next });
    return next < S_MAX;
  }

  /** Ends any motion where it is, without touching the state (the caller sets s). */
  private stop(): void {
    this.liveS = undefined;
    this.quiet = true;
    this.motion.pause();
    this.quiet = false;
    this.cached = undefined;
  }

  protected override leave(): void {
    this.stop();
  }

  /* ---------------------------------------------------------- turning the views */

  protected override stageKey(e: KeyboardEvent): void {
    // Only the view turns here: the rotations are set in the panel.
    this.arrowKey(e, e.shiftKey ? 3 * KEY_STEP : KEY_STEP, true);
  }

  private viewOf(side: Side): SceneView | undefined {
    return this.viewAt(side === "left" ? 0 : 1);
  }

  /** A press on either view turns both: the drag remembers which view's camera it is read in. */
  protected override stagePress(e: PointerEvent): Drag | undefined {
    const v = this.panel?.views.find((f) => e.target instanceof Node && f.stage.contains(e.target));
    const view = v && this.viewOf(v.side);
    if (!v || !view?.drawing) return undefined;
    this.panel?.viewsBox.focus({ preventScroll: true });
    return {
      pointer: e.pointerId,
      side: v.side,
      from: view.cameraPoint(e.clientX, e.clientY),
      start: this.viewQuat,
    };
  }

  protected override stageMove(e: PointerEvent, d: Drag): void {
    const view = this.viewOf(d.side);
    if (!view) return;
    const p = view.cameraPoint(e.clientX, e.clientY);
    this.viewQuat = dragView(d.start, arcballTurn(d.from, p, ARCBALL_RADIUS));
    this.requestRender();
    // What is seen from here changes the summary: said once the drag ends.
    this.changed();
  }

  /** Copy as code: the two factors and both products, each tool's own product order. */
  override codeRotations(): readonly CodeRotation[] {
    const q1 = this.unit("q1");
    const q2 = this.unit("q2");
    return [
      { name: "q1", q: q1 },
      { name: "q2", q: q2 },
      { name: "q2q1", q: q2, product: { by: q1 } },
      { name: "q1q2", q: q1, product: { by: q2 } },
    ];
  }
}

defineWidget("compose-order", ComposeOrder);

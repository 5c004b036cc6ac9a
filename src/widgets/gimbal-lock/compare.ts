/**
 * The comparison panel of <gimbal-lock>, wired: from A to B through the Euler angles and by
 * slerp, scrubbed or played. Its state (compare, path, t) is the widget's; the widget hands
 * over reading and writing it, and the kit's scene slot for the panel's own view, which is
 * made only once the panel is first opened (a page holds only a few WebGL contexts).
 */
import type { WidgetState } from "../../core/schema";
import type { Convention } from "../../math/convention";
import type { SceneView, SceneViewOptions } from "../../scene/view";
import { Motion } from "../kit/motion";
import type { CompareScene } from "./compare-scene";
import { buildCompare, placeCompare, setPaths } from "./compare-scene";
import type { PathSummary, PresetId } from "./interp";
import type { Preset } from "./interp";
import {
  PRESETS,
  PRESET_IDS,
  SAMPLES,
  compareFrame,
  compareLines,
  compareSentence,
  eulerAt,
  presetIn,
  slerpAt,
  summarize,
} from "./interp";
import type { Quat } from "../../math/quat";
import { mul } from "../../math/quat";
import { sameGimbal } from "./gimbal";
import { COMPARE_HALF_HEIGHT } from "./layout";
import type { ComparePanel } from "./panel";
import { comparePanel, readoutItem } from "./panel";

/** Play runs from A to B in this many ms: slow enough to follow the Euler path's swing. */
const PLAY_MS = 4000;
/** With reduced motion, Play jumps t by a tenth this often instead of moving smoothly. */
const REDUCED_STEP_MS = 600;
const REDUCED_STEP = 0.1;

export interface CompareHost {
  /** The panel is open in the state. */
  readonly open: () => boolean;
  readonly preset: () => PresetId;
  /** t, within [0, 1]. */
  readonly t: () => number;
  /** The page's convention: the presets' angles are its order's. */
  readonly convention: () => Convention;
  /** Sets the comparison's state (the announcement then speaks of the comparison). */
  readonly set: (values: Partial<WidgetState<"gimbal-lock">>) => void;
  readonly addScene: (
    stage: HTMLElement,
    options: SceneViewOptions,
    build: (view: SceneView) => void,
  ) => void;
  /** The panel's view, once it has one. */
  readonly view: () => SceneView | undefined;
}

export class Comparison {
  readonly panel: ComparePanel;
  private scene: CompareScene | undefined;
  private summary: { id: PresetId; convention: Convention; paths: PathSummary } | undefined;
  /**
   * The paths the picture holds. The readout (update) may make the new ones before a frame
   * draws: the picture compares with what it drew, not with what was last computed.
   */
  private drawn: PathSummary | undefined;
  /** Set when a play reaches B: it stops at t = 1 exactly, not at t rounded to the slider. */
  private reachedEnd = false;

  private readonly motion = new Motion({
    start: () => {
      if (this.host.t() >= 1) this.host.set({ t: 0 });
    },
    advance: (dt) => {
      const next = this.host.t() + dt / PLAY_MS;
      if (next >= 1) return this.end();
      this.host.set({ t: Math.round(next * 1000) / 1000 });
      return true;
    },
    // Jumps, not motion: the same path in tenths.
    jump: () => {
      const next = Math.min(1, Math.round((this.host.t() + REDUCED_STEP) * 100) / 100);
      if (next >= 1) return this.end();
      this.host.set({ t: next });
      return true;
    },
    jumpMs: REDUCED_STEP_MS,
    changed: (playing) => {
      if (playing) {
        this.update();
        return;
      }
      // Nothing is scheduled any more, so the idle page draws nothing.
      const t = this.reachedEnd ? 1 : Math.round(this.host.t() * 100) / 100;
      this.reachedEnd = false;
      this.host.set({ t });
    },
  });

  constructor(
    widgetId: string,
    private readonly host: CompareHost,
  ) {
    this.panel = comparePanel(widgetId, {
      preset: (p) => {
        this.pause();
        host.set({ path: p });
      },
      play: () => {
        this.motion.toggle();
      },
      scrub: (t) => {
        this.pause();
        host.set({ t });
      },
    });
    const details = this.panel.details;
    details.addEventListener("toggle", () => {
      if (details.open && this.scene === undefined) this.buildScene();
      if (!details.open) this.pause();
      if (details.open !== host.open()) host.set({ compare: details.open });
    });
  }

  pause(): void {
    this.motion.pause();
  }

  /** The chosen preset, in the page's order. */
  private preset(): Preset {
    return presetIn(PRESETS[this.host.preset()], this.host.convention());
  }

  /** What a screen reader hears after the comparison's state changed. */
  describe(): string {
    return compareSentence(this.preset(), this.host.t(), this.host.convention());
  }

  /** State → panel: the controls, and while open the readout and the picture. */
  update(): void {
    const c = this.panel;
    const open = this.host.open();
    if (c.details.open !== open) c.details.open = open;
    const t = this.host.t();
    c.preset.set(this.host.preset());
    // The choices' A and B are written in the page's order.
    for (const option of c.preset.select.options) {
      const id = PRESET_IDS.find((p) => p === option.value);
      const text = id === undefined ? undefined : presetIn(PRESETS[id], this.host.convention()).label;
      if (text !== undefined && option.textContent !== text) option.textContent = text;
    }
    c.t.set(t);
    const playing = this.motion.playing;
    c.play.textContent = playing ? "Pause" : t >= 1 ? "Play again" : "Play";
    c.play.setAttribute("aria-pressed", String(playing));
    if (!c.details.open) return;
    const lines = compareLines(this.preset(), t, this.paths(), this.host.convention());
    c.readout.replaceChildren(...lines.map((l) => readoutItem(l.name, l.exact, l.text)));
    this.host.view()?.requestRender();
  }

  /** Whether the paths drawn are those of the preset and the order of now. */
  private fresh(): boolean {
    const s = this.summary;
    return s !== undefined && s.id === this.host.preset() && sameGimbal(s.convention, this.host.convention());
  }

  private paths(): PathSummary {
    const id = this.host.preset();
    const convention = this.host.convention();
    if (!this.summary || !this.fresh()) {
      this.summary = { id, convention, paths: summarize(this.preset(), SAMPLES, convention) };
    }
    return this.summary.paths;
  }

  private buildScene(): void {
    this.host.addScene(
      this.panel.stage,
      {
        name: "gimbal-lock-compare",
        halfHeight: COMPARE_HALF_HEIGHT,
        label: "Euler-angle interpolation and slerp, side by side",
        beforeRender: () => {
          this.place();
        },
      },
      (view) => {
        this.scene = buildCompare();
        this.drawPaths(this.scene);
        view.scene.add(this.scene.root);
      },
    );
  }

  /** Inside a frame. */
  private place(): void {
    const c = this.scene;
    if (!c) return;
    if (this.drawn !== this.paths()) this.drawPaths(c);
    const preset = this.preset();
    const t = this.host.t();
    const convention = this.host.convention();
    const f = compareFrame(convention);
    placeCompare(c, {
      euler: mul(f, eulerAt(preset, t, convention)),
      slerp: mul(f, slerpAt(preset, t, convention)),
    });
  }

  /** The paths as drawn: turned by compareFrame, so that they run where the camera looks. */
  private drawPaths(scene: CompareScene): void {
    setPaths(scene, this.framedPaths());
    this.drawn = this.paths();
  }

  private framedPaths(): PathSummary {
    const s = this.paths();
    const f = compareFrame(this.host.convention());
    const turn = (path: readonly Quat[]): Quat[] => path.map((q) => mul(f, q));
    return { ...s, euler: turn(s.euler), slerp: turn(s.slerp) };
  }

  /** A play reached B: false, so that the motion stops (and stops at t = 1). */
  private end(): false {
    this.reachedEnd = true;
    return false;
  }
}

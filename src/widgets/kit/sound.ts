/**
 * Sound for the demos that have something to hear (PhET's sonification): off unless the
 * reader turns it on, and the choice is kept in the progress store, so it holds for every
 * lesson and tab and a shared lab computer's next student gets the default back only if
 * the store is cleared. Web Audio, no files and no dependency: tones are made here.
 *
 * The audio context is made on the first sound, which always follows a press (the Sound
 * switch, Play, a drag): browsers let a page start audio only then.
 */
import "./sound.css";
import { read, setSound, subscribe } from "../../core/progress";
import { el } from "./dom";
import { SOUND } from "./strings";

let context: AudioContext | undefined;

function audio(): AudioContext | undefined {
  if (typeof AudioContext !== "function") return undefined;
  try {
    context ??= new AudioContext();
  } catch {
    return undefined;
  }
  if (context.state === "suspended") void context.resume().catch(() => undefined);
  return context;
}

export function soundOn(): boolean {
  return read().sound === true;
}

/** How quickly a held tone follows a new pitch or loudness (s): a glide, not clicks. */
const GLIDE = 0.03;
const LOUDNESS = 0.08;

/**
 * A held tone whose pitch can follow a value: one oscillator, one gain, one stereo pan.
 * `play(hz)` starts it or moves it there; `stop()` fades it out.
 */
export class Voice {
  private osc: OscillatorNode | undefined;
  private gain: GainNode | undefined;

  constructor(private readonly pan: number = 0) {}

  play(hz: number): void {
    if (!soundOn() || !Number.isFinite(hz) || hz <= 0) {
      this.stop();
      return;
    }
    const ctx = audio();
    if (!ctx) return;
    if (!this.osc || !this.gain) {
      this.osc = ctx.createOscillator();
      this.osc.type = "sine";
      this.gain = ctx.createGain();
      this.gain.gain.value = 0;
      const panner = ctx.createStereoPanner();
      panner.pan.value = this.pan;
      this.osc.connect(this.gain).connect(panner).connect(ctx.destination);
      this.osc.start();
    }
    this.osc.frequency.setTargetAtTime(hz, ctx.currentTime, GLIDE);
    this.gain.gain.setTargetAtTime(LOUDNESS, ctx.currentTime, GLIDE);
  }

  stop(): void {
    const { osc, gain } = this;
    if (!osc || !gain || !context) return;
    this.osc = undefined;
    this.gain = undefined;
    const now = context.currentTime;
    gain.gain.setTargetAtTime(0, now, GLIDE);
    osc.stop(now + 10 * GLIDE);
  }
}

/** A short cue of falling notes (the gimbal locking): each note `hz`, one after another. */
export function cue(notes: readonly number[]): void {
  if (!soundOn()) return;
  const ctx = audio();
  if (!ctx) return;
  const start = ctx.currentTime + 0.01;
  notes.forEach((hz, i) => {
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    osc.type = "triangle";
    osc.frequency.value = hz;
    const t = start + i * 0.14;
    gain.gain.setValueAtTime(0, t);
    gain.gain.linearRampToValueAtTime(LOUDNESS * 1.5, t + 0.01);
    gain.gain.exponentialRampToValueAtTime(1e-4, t + 0.13);
    osc.connect(gain).connect(ctx.destination);
    osc.start(t);
    osc.stop(t + 0.14);
  });
}

/**
 * The Sound switch: a checkbox, kept in step with the store (another widget's switch, another
 * tab). `onChange` hears the new choice (to stop a tone that is playing).
 */
export function soundSwitch(id: string, onChange: (on: boolean) => void): HTMLLabelElement {
  const box = el("input", { id });
  box.type = "checkbox";
  box.checked = soundOn();
  box.addEventListener("change", () => {
    setSound(box.checked);
    // Made inside the press: Safari starts audio only from a handler of one.
    if (box.checked) audio();
    onChange(box.checked);
  });
  subscribe((p) => {
    box.checked = p.sound === true;
  });
  const label = el("label", { className: "kit-sound" }, box, SOUND.label);
  label.title = SOUND.title;
  return label;
}

/**
 * The names beside the tips in <rotate-vector>'s picture: HTML over the canvas (crisp text
 * at any zoom, the theme's colours), placed each frame from the same camera numbers the
 * scene is drawn with, pushed outwards from the centre and kept apart and inside the stage.
 */
import type { Quat } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { el } from "../kit/dom";
import { HALF_HEIGHT, cameraOf } from "./layout";
import type { RotateVectorState } from "./readout";
import { rotated, rotatedByConjugate } from "./readout";
import type { Shown } from "./scene";
import { AXIS_REACH } from "./scene";
import { vectorPart } from "../../math/quat";
import { pointAxisNameIn } from "../kit/convention";

/** Labels keep this far (px) from the tip they name, and from the stage's edge. */
const LABEL_OFFSET = 16;
const LABEL_MARGIN = 10;

type LabelName = "p" | "result" | "conj" | "mid" | "axis" | "x" | "y" | "z";

const LABEL_TEXTS: Readonly<Record<LabelName, string>> = {
  p: "p",
  result: "p′ = q p q⁻¹",
  conj: "q p q*",
  mid: "vector part of q p",
  axis: "axis of q",
  x: "x",
  y: "y",
  z: "z",
};

export class Labels {
  readonly layer = el("div", { className: "rv-labels", attrs: { "aria-hidden": "true" } });
  private readonly labels = new Map<LabelName, HTMLSpanElement>();

  constructor() {
    for (const [name, text] of Object.entries(LABEL_TEXTS) as [LabelName, string][]) {
      const span = el("span", { className: `rv-label rv-label-${name}`, text, hidden: true });
      this.labels.set(name, span);
      this.layer.append(span);
    }
  }

  /** The texts that depend on q: for a non-unit q, q p q* is no longer the same as p′. */
  name(unit: boolean, scale: string): void {
    // The drawn axes are the course's; each is named as the active convention names it ("−z" in Unity).
    for (const letter of ["x", "y", "z"] as const) {
      const label = this.labels.get(letter);
      const text = pointAxisNameIn(letter);
      if (label && label.textContent !== text) label.textContent = text;
    }
    const result = this.labels.get("result");
    if (result) result.textContent = unit ? "p′ = q p q⁻¹ = q p q*" : "p′ = q p q⁻¹";
    const conj = this.labels.get("conj");
    if (conj) conj.textContent = `q p q* = ${scale} p′`;
  }

  /** Puts each label beside its tip, for a stage `width` × `height` px. */
  place(s: RotateVectorState, k: number, view: Quat, shown: Shown, width: number, height: number): void {
    const px = height / (2 * HALF_HEIGHT);
    const tips: [LabelName, Vec3 | undefined][] = [
      ["p", shown.p ? s.p : undefined],
      ["result", shown.result ? rotated(s) : undefined],
      ["conj", shown.conj ? rotatedByConjugate(s) : undefined],
      ["mid", shown.mid ? vectorPart(s.qp) : undefined],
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
      const c = cameraOf(view, k, world);
      const len = Math.hypot(c.x, c.y);
      // Pushed outwards from the centre, so the label sits beyond the tip, not on the arrow.
      let ox = len > 1e-9 ? (c.x / len) * LABEL_OFFSET : 0;
      let oy = len > 1e-9 ? (c.y / len) * LABEL_OFFSET : LABEL_OFFSET;
      let anchor: number | undefined;
      // p′ and q p q* point the same way: p′'s label goes beside its tip, off the longer arrow.
      if (name === "result" && shown.conj && len > 1e-9) {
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
}

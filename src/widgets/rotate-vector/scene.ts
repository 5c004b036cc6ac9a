/**
 * The three.js picture of <rotate-vector>: the arrows of p, p′, q p q* and the vector part
 * of q p, the axis of q, the sphere p is dragged on, the coordinate axes and the arc from p
 * to p′, coloured from the theme. Built anew for each SceneView (disposal frees what the
 * old one held) and placed from the state only inside a frame.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Vector3,
} from "three";
import type { Quat } from "../../math/quat";
import { vectorPart } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import * as V from "../../math/vec3";
import { toThree } from "../../scene/convert";
import { ARC_POINTS, lineGeometry, placeArc, pointLine } from "../../scene/parts";
import { RAD_PER_DEG } from "../kit/format";
import { FIT, sphereRadius } from "./layout";
import type { RotateVectorState } from "./readout";
import { rotated, rotatedByConjugate } from "./readout";

/** The axis of q and the coordinate axes reach this far, in scene units: past the longest arrow. */
export const AXIS_REACH = FIT * 1.18;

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

const UP = new Vector3(0, 1, 0);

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
    const y = Math.sin(lat * RAD_PER_DEG);
    const r = Math.cos(lat * RAD_PER_DEG);
    circle((t) => [r * Math.cos(t), y, r * Math.sin(t)]);
  }
  for (let lon = 0; lon < 180; lon += 30) {
    const c = Math.cos(lon * RAD_PER_DEG);
    const sn = Math.sin(lon * RAD_PER_DEG);
    circle((t) => [Math.cos(t) * c, Math.sin(t), Math.cos(t) * sn]);
  }
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(new Float32Array(points), 3));
  return g;
}

/** Which arrows a frame shows, for the labels that name their tips. */
export interface Shown {
  readonly p: boolean;
  readonly result: boolean;
  readonly conj: boolean;
  readonly mid: boolean;
}

export class RotateVectorScene {
  readonly world = new Group();
  private readonly materials: Record<Exclude<Colour, "grid">, MeshBasicMaterial> = {
    p: new MeshBasicMaterial(),
    result: new MeshBasicMaterial(),
    conj: new MeshBasicMaterial(),
    mid: new MeshBasicMaterial(),
    axis: new MeshBasicMaterial(),
  };
  private readonly arrows = {
    p: new Arrow(this.materials.p),
    result: new Arrow(this.materials.result),
    conj: new Arrow(this.materials.conj),
    mid: new Arrow(this.materials.mid, 0.018),
    axis: new Arrow(this.materials.axis, 0.012),
  };
  private readonly sphere = new LineSegments(
    sphereGeometry(),
    new LineBasicMaterial({ transparent: true, opacity: 0.3 }),
  );
  private readonly axes: LineSegments;
  private readonly arc = pointLine(ARC_POINTS);

  constructor() {
    const r = AXIS_REACH;
    this.axes = new LineSegments(
      lineGeometry(new Float32Array([-r, 0, 0, r, 0, 0, 0, -r, 0, 0, r, 0, 0, 0, -r, 0, 0, r])),
      new LineBasicMaterial({ transparent: true, opacity: 0.55 }),
    );
    this.world.add(this.axes, this.sphere, this.arc, ...Object.values(this.arrows).map((a) => a.group));
  }

  get shown(): Shown {
    const a = this.arrows;
    return {
      p: a.p.group.visible,
      result: a.result.group.visible,
      conj: a.conj.group.visible,
      mid: a.mid.group.visible,
    };
  }

  /** Colours from the theme's custom properties of `host`. */
  colour(host: Element): void {
    const style = getComputedStyle(host);
    const colour = (c: Colour): Color => {
      const value = style.getPropertyValue(COLOUR_VARS[c]).trim();
      return new Color(value === "" ? "#808080" : value);
    };
    for (const c of ["p", "result", "conj", "mid", "axis"] as const) this.materials[c].color = colour(c);
    this.arc.material.color = colour("result");
    this.sphere.material.color = colour("grid");
    (this.axes.material as LineBasicMaterial).color = colour("grid");
  }

  /** Turns the picture to the view. */
  turn(view: Quat): void {
    toThree(view, this.world.quaternion);
  }

  /** Moves the objects to `s`, drawn `k` scene units per world unit; the vector part of q p only at step 1. */
  place(s: RotateVectorState, k: number, midShown: boolean): void {
    const a = this.arrows;
    a.p.set(V.scale(s.p, k));
    a.result.set(V.scale(rotated(s), k));
    a.conj.group.visible = !s.unit;
    if (!s.unit) a.conj.set(V.scale(rotatedByConjugate(s), k));
    a.mid.set(V.scale(vectorPart(s.qp), k));
    a.mid.group.visible &&= midShown;
    if (s.axis) a.axis.set(V.scale(s.axis, 2 * AXIS_REACH), V.scale(s.axis, -AXIS_REACH));
    a.axis.group.visible = s.axis !== undefined;
    this.sphere.scale.setScalar(sphereRadius(s.p) * k);
    // Its circles of latitude around the axis of q: the paths q turns points along.
    const poles = s.axis ?? V.Y_AXIS;
    this.sphere.quaternion.setFromUnitVectors(UP, new Vector3(poles.x, poles.y, poles.z));
    this.placeArc(s, k);
  }

  /** The path of the tip of p as q turns it: p turned through 0…θ about the axis. */
  private placeArc(s: RotateVectorState, k: number): void {
    const axis = s.axis;
    this.arc.visible = axis !== undefined && V.length(V.cross(axis, s.p)) > 1e-9;
    if (!axis || !this.arc.visible) return;
    // Rotation is linear: turning k·p is scaling the turned p.
    placeArc(this.arc, axis, s.angle, V.scale(s.p, k));
  }
}

/** Calls `apply` whenever the theme changes (the page's switch or the system's); returns the stop. */
export function watchTheme(apply: () => void): () => void {
  const observer = new MutationObserver(apply);
  observer.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });
  const dark = typeof matchMedia === "function" ? matchMedia("(prefers-color-scheme: dark)") : undefined;
  dark?.addEventListener("change", apply);
  return () => {
    observer.disconnect();
    dark?.removeEventListener("change", apply);
  };
}

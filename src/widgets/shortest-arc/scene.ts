/**
 * The three.js picture of <shortest-arc>: the arrows of a and b on their sphere, the axis
 * r̂ as a rod, the great-circle arc from â to b̂ and, when asked for, an aeroplane turned
 * by q beside its ghost at â. Built anew for each SceneView (disposal frees what the old
 * one held) and placed from the state only inside a frame.
 */
import type { Line } from "three";
import {
  ConeGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  TorusGeometry,
} from "three";
import type { Quat } from "../../math/quat";
import { fromTo, mul } from "../../math/quat";
import * as V from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import { ARC_POINTS, placeArc, pointLine, wireSphere } from "../../scene/parts";
import { SPHERE } from "./layout";
import type { ShortestArcState } from "./readout";

const COLOUR = { a: 0x1f6fd0, b: 0xc2410c, arc: 0x2a9d4b, axis: 0x7b2cbf } as const;

export type Which = "a" | "b";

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

export class ShortestArcScene {
  readonly world = new Group();
  private readonly arrows: Record<Which, Group> = {
    a: buildArrow(COLOUR.a, false),
    b: buildArrow(COLOUR.b, true),
  };
  private readonly axisGroup = new Group();
  private readonly plane = buildAeroplane();
  private readonly ghost = buildAeroplane({ ghost: true });
  private readonly arc: Line;

  constructor() {
    const sphere = wireSphere(SPHERE);
    const axisMaterial = new MeshBasicMaterial({ color: COLOUR.axis });
    const rod = new Mesh(new CylinderGeometry(0.018, 0.018, 2.3 * SPHERE, 8), axisMaterial);
    const tip = new Mesh(new SphereGeometry(0.07, 14, 10), axisMaterial);
    tip.position.y = 1.15 * SPHERE;
    this.axisGroup.add(rod, tip);
    this.arc = pointLine(ARC_POINTS, COLOUR.arc);
    for (const p of [this.plane, this.ghost]) p.scale.setScalar(0.55);
    this.world.add(sphere, this.ghost, this.plane, this.arrows.a, this.arrows.b, this.axisGroup, this.arc);
  }

  /** Moves the objects to `s` seen from `view`; the `selected` arrow a little larger, the aeroplane if `showPlane`. */
  place(s: ShortestArcState, view: Quat, selected: Which, showPlane: boolean): void {
    toThree(view, this.world.quaternion);
    for (const which of ["a", "b"] as const) {
      const arrow = this.arrows[which];
      toThree(fromTo(V.Y_AXIS, which === "a" ? s.ah : s.bh), arrow.quaternion);
      // The selected arrow is drawn a little larger: the keys move it.
      arrow.scale.setScalar(which === selected ? 1.06 : 1);
    }
    this.axisGroup.visible = s.axis !== undefined;
    if (s.axis) toThree(fromTo(V.Y_AXIS, s.axis), this.axisGroup.quaternion);
    // The arc: â turned about r̂ through 0…θ, on the sphere (for the identity, a point at â).
    placeArc(this.arc, s.axis, s.theta, V.scale(s.ah, SPHERE));
    this.plane.visible = showPlane;
    this.ghost.visible = showPlane;
    if (showPlane) {
      // The ghost's nose (+Z) along â; q turns it, nose and all, onto b̂.
      const nose = fromTo(V.Z_AXIS, s.ah);
      toThree(nose, this.ghost.quaternion);
      toThree(mul(s.q, nose), this.plane.quaternion);
    }
  }
}

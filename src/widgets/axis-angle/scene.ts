/**
 * The three.js objects of <axis-angle>: the aeroplane and its grey ghost, the wire sphere
 * the axis is dragged on, the axis rod with its tip, and the arc of θ near the tip.
 */
import type { Line } from "three";
import { CylinderGeometry, Group, Mesh, MeshBasicMaterial, SphereGeometry, Vector3 } from "three";
import type { Quat } from "../../math/quat";
import * as V from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import { ARC_POINTS, placeArc, pointLine, wireSphere } from "../../scene/parts";
import { RAD_PER_DEG } from "../kit/format";
import { SPHERE } from "./layout";
import type { AxisAngleState } from "./readout";

const UP = new Vector3(0, 1, 0);

export class AxisAngleScene {
  readonly world = new Group();
  private readonly plane = buildAeroplane();
  private readonly axisGroup = new Group();
  private readonly arc: Line;

  constructor() {
    const ghost = buildAeroplane({ ghost: true });
    const sphere = wireSphere(SPHERE);
    const rod = new Mesh(
      new CylinderGeometry(0.025, 0.025, 2 * SPHERE, 8),
      new MeshBasicMaterial({ color: 0x7b2cbf }),
    );
    const tip = new Mesh(new SphereGeometry(0.09, 16, 12), new MeshBasicMaterial({ color: 0x7b2cbf }));
    tip.position.y = SPHERE;
    // The axis is modelled along +Y and turned onto r̂ each frame.
    this.axisGroup.add(rod, tip);
    this.arc = pointLine(ARC_POINTS, 0xe07b00);
    this.world.add(ghost, this.plane, sphere, this.axisGroup, this.arc);
  }

  /** Moves the objects to `s` seen from `viewQuat`: runs inside a frame, only when one is drawn. */
  place(viewQuat: Quat, s: AxisAngleState): void {
    toThree(viewQuat, this.world.quaternion);
    toThree(s.q, this.plane.quaternion);
    this.axisGroup.quaternion.setFromUnitVectors(UP, new Vector3(s.axis.x, s.axis.y, s.axis.z));
    // The arc of θ: a point off the axis turned through 0…θ, near the axis's tip.
    const start = V.scale(V.perpendicular(s.axis), 0.45);
    placeArc(this.arc, s.axis, s.angle * RAD_PER_DEG, start, V.scale(s.axis, SPHERE * 0.75));
  }
}

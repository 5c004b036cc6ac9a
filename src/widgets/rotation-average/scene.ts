/**
 * The three.js objects of <rotation-average>: the six members on their ring and the two
 * means in its middle, each an aeroplane of one merged geometry (merged.ts). The view turns
 * their orientations, never their places (layout.ts), so a member stays where it was.
 */
import { Group, Mesh, MeshLambertMaterial } from "three";
import type { Quat } from "../../math/quat";
import { mul } from "../../math/quat";
import { toThree } from "../../scene/convert";
import type { Means } from "./cluster";
import { MARKLEY_AT, MEAN_SCALE, MEMBER_AT, MEMBER_SCALE, NAIVE_AT } from "./layout";
import { aeroplaneGeometry } from "./merged";

/** Markley's mean in teal, the naive one in magenta: apart in hue for every common colour vision. */
const MARKLEY_COLOUR = 0x0f8b8d;
const NAIVE_COLOUR = 0xc2185b;

export class ClusterScene {
  readonly world = new Group();
  private readonly planes: Mesh[];
  private readonly markleyPlane: Mesh;
  private readonly naivePlane: Mesh;

  constructor() {
    const geometry = aeroplaneGeometry();
    const coloured = new MeshLambertMaterial({ vertexColors: true });
    this.planes = MEMBER_AT.map((at) => {
      const m = new Mesh(geometry, coloured);
      m.position.set(at.x, at.y, 0);
      m.scale.setScalar(MEMBER_SCALE);
      this.world.add(m);
      return m;
    });
    this.markleyPlane = new Mesh(geometry, new MeshLambertMaterial({ color: MARKLEY_COLOUR }));
    this.markleyPlane.position.set(MARKLEY_AT.x, MARKLEY_AT.y, 0);
    this.markleyPlane.scale.setScalar(MEAN_SCALE);
    this.naivePlane = new Mesh(geometry, new MeshLambertMaterial({ color: NAIVE_COLOUR }));
    this.naivePlane.position.set(NAIVE_AT.x, NAIVE_AT.y, 0);
    this.naivePlane.scale.setScalar(MEAN_SCALE);
    this.world.add(this.markleyPlane, this.naivePlane);
  }

  /** Turns the planes to the members and their means seen from `view`: runs inside a frame, only when one is drawn. */
  place(view: Quat, members: readonly Quat[], m: Means): void {
    members.forEach((q, i) => {
      const plane = this.planes[i];
      if (plane) toThree(mul(view, q), plane.quaternion);
    });
    toThree(mul(view, m.markley), this.markleyPlane.quaternion);
    this.naivePlane.visible = m.naive !== undefined;
    if (m.naive) toThree(mul(view, m.naive), this.naivePlane.quaternion);
  }
}

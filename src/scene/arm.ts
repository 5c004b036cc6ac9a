/**
 * The arm of <fk-chain> and <ik-ccd> in three.js: the links as one instanced cylinder, the
 * joints as one instanced sphere, the end effector's axes as one set of line segments, and
 * the floor as a grid: four draw calls however the arm is posed. The camera never moves:
 * the view turns the group (and whatever a widget adds to it, as <ik-ccd> its target).
 */
import {
  BufferGeometry,
  Color,
  CylinderGeometry,
  Float32BufferAttribute,
  GridHelper,
  Group,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
} from "three";
import type { LinkPose } from "../math/chain";
import type { Quat } from "../math/quat";
import type { Vec3 } from "../math/vec3";
import * as V from "../math/vec3";
import { LIFT } from "./arm-layout";
import { toThree } from "./convert";

/** One colour per link, dark enough on the light surface and light enough on the dark one. */
const LINK_COLOURS = [0x1f77d0, 0xe07b00, 0x2a9d4b, 0x7b2cbf];
const JOINT_COLOUR = 0x51565f;
/** The end effector's axes: x red, y green, z blue, the usual convention. */
const AXIS_LENGTH = 0.7;

export class ArmMeshes {
  readonly group = new Group();
  private readonly links: InstancedMesh;
  private readonly joints: InstancedMesh;
  private readonly frame: LineSegments;
  private readonly matrix = new Matrix4();
  private readonly q = new Quaternion();
  private readonly p = new Vector3();
  private readonly s = new Vector3();

  constructor(linkCount: number) {
    const cylinder = new CylinderGeometry(0.09, 0.09, 1, 12);
    // Stood on its base, so that a link's matrix places it from its joint along its +Y.
    cylinder.translate(0, 0.5, 0);
    this.links = new InstancedMesh(cylinder, new MeshLambertMaterial(), linkCount);
    const c = new Color();
    for (let k = 0; k < linkCount; k++)
      this.links.setColorAt(k, c.set(LINK_COLOURS[k % LINK_COLOURS.length] ?? 0));
    this.joints = new InstancedMesh(
      new SphereGeometry(0.12, 16, 12),
      new MeshLambertMaterial({ color: JOINT_COLOUR }),
      linkCount + 1,
    );
    const axes = new BufferGeometry();
    const L = AXIS_LENGTH;
    axes.setAttribute(
      "position",
      new Float32BufferAttribute([0, 0, 0, L, 0, 0, 0, 0, 0, 0, L, 0, 0, 0, 0, 0, 0, L], 3),
    );
    axes.setAttribute(
      "color",
      new Float32BufferAttribute(
        [0.85, 0.1, 0.1, 0.85, 0.1, 0.1, 0.1, 0.6, 0.1, 0.1, 0.6, 0.1, 0.1, 0.3, 0.9, 0.1, 0.3, 0.9],
        3,
      ),
    );
    this.frame = new LineSegments(axes, new LineBasicMaterial({ vertexColors: true, linewidth: 2 }));
    const floor = new GridHelper(4, 8, 0x8a8f98, 0x8a8f98);
    const floorMaterial: unknown = floor.material;
    if (floorMaterial instanceof LineBasicMaterial) {
      floorMaterial.transparent = true;
      floorMaterial.opacity = 0.35;
    }
    this.group.add(floor, this.links, this.joints, this.frame);
  }

  /** Turns everything by the view, lowered by LIFT so that the standing arm fills the picture, and poses the arm. */
  place(view: Quat, poses: readonly LinkPose[]): void {
    toThree(view, this.group.quaternion);
    this.group.position.set(0, -LIFT, 0);
    this.set(poses);
  }

  /** Poses the arm: each link from its joint along its own +Y, turned by its orientation. */
  private set(poses: readonly LinkPose[]): void {
    poses.forEach((pose, k) => {
      const length = V.distance(pose.start, pose.end);
      this.matrix.compose(
        this.p.set(pose.start.x, pose.start.y, pose.start.z),
        toThree(pose.orientation, this.q),
        this.s.set(1, length, 1),
      );
      this.links.setMatrixAt(k, this.matrix);
      this.joints.setMatrixAt(k, this.matrix.makeTranslation(pose.start.x, pose.start.y, pose.start.z));
    });
    const last = poses.at(-1);
    const tip: Vec3 = last ? last.end : V.ZERO;
    this.joints.setMatrixAt(poses.length, this.matrix.makeTranslation(tip.x, tip.y, tip.z));
    this.links.instanceMatrix.needsUpdate = true;
    this.joints.instanceMatrix.needsUpdate = true;
    // The bounds of an instanced mesh are its geometry's, not its instances': without this
    // a link swung away from the origin could be culled.
    this.links.computeBoundingSphere();
    this.joints.computeBoundingSphere();
    this.frame.position.set(tip.x, tip.y, tip.z);
    if (last) toThree(last.orientation, this.frame.quaternion);
  }
}

/**
 * Pieces several scenes draw the same way: the faint wire sphere a direction is dragged on,
 * and a line whose points a frame rewrites in place (an arc, a ray).
 */
import {
  BufferAttribute,
  BufferGeometry,
  Line,
  LineBasicMaterial,
  LineSegments,
  SphereGeometry,
  WireframeGeometry,
} from "three";
import { fromAxisAngle, rotate } from "../math/quat";
import type { Vec3 } from "../math/vec3";

/** The grey of the wire spheres: visible on the light and the dark theme alike. */
const WIRE_GREY = 0x8a8f98;

/**
 * A wire sphere of `radius`, faint (`opacity`) so that what moves on it stays in front. 16 by
 * 10 segments: round enough at the usual size, few enough lines to read a direction against.
 */
export function wireSphere(radius: number, opacity = 0.25): LineSegments {
  return new LineSegments(
    new WireframeGeometry(new SphereGeometry(radius, 16, 10)),
    new LineBasicMaterial({ color: WIRE_GREY, transparent: true, opacity }),
  );
}

/** A geometry over `points` (x, y, z after each other), which the caller may rewrite later. */
export function lineGeometry(points: Float32Array): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(points, 3));
  return g;
}

/** The points of an arc: smooth at any size a widget is drawn. */
export const ARC_POINTS = 97;

/** A line of `count` points, all at the origin until a frame writes them. */
export function pointLine(count: number, color?: number): Line<BufferGeometry, LineBasicMaterial> {
  return new Line(
    lineGeometry(new Float32Array(count * 3)),
    new LineBasicMaterial(color === undefined ? {} : { color }),
  );
}

/**
 * Writes into `line` (its points fixed in number) the arc that `start` sweeps when turned
 * about the unit `axis` through 0…`angle` radians, shifted by `centre`; with no axis, every
 * point at `start`. Marks the points for upload and refits the bounds, as culling needs.
 */
export function placeArc(
  line: Line,
  axis: Vec3 | undefined,
  angle: number,
  start: Vec3,
  centre: Vec3 = { x: 0, y: 0, z: 0 },
): void {
  const attr = line.geometry.getAttribute("position") as BufferAttribute;
  const last = attr.count - 1;
  for (let i = 0; i <= last; i++) {
    const p = axis ? rotate(fromAxisAngle(axis, (angle * i) / last), start) : start;
    attr.setXYZ(i, centre.x + p.x, centre.y + p.y, centre.z + p.z);
  }
  attr.needsUpdate = true;
  line.geometry.computeBoundingSphere();
}

/**
 * The three.js objects of <gimbal-lock>'s comparison panel: two stations side by side, the
 * Euler-angle interpolation on the left and slerp on the right, each with its aeroplane,
 * the sphere its nose tip runs on, the path of the nose tip from A to B, and, faintly, the
 * other way's path for comparison.
 */
import {
  BufferAttribute,
  BufferGeometry,
  CatmullRomCurve3,
  Group,
  Line,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
  TubeGeometry,
  Vector3,
} from "three";
import type { Quat } from "../../math/quat";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import { pointLine, wireSphere } from "../../scene/parts";
import type { PathSummary } from "./interp";
import { nose } from "./interp";
import { COMPARE_VIEW, EULER_PATH_COLOUR, NOSE_SPHERE, SLERP_PATH_COLOUR, STATION_X } from "./layout";

export type Way = "euler" | "slerp";

interface Station {
  readonly group: Group;
  readonly plane: Group;
  /** From the (scaled) nose tip out to the sphere: which way the nose points. */
  readonly ray: Line;
  readonly own: Mesh;
  readonly other: Mesh;
  readonly tip: Mesh;
  readonly ends: readonly [Mesh, Mesh];
}

export interface CompareScene {
  readonly root: Group;
  readonly stations: Readonly<Record<Way, Station>>;
}

/** The aeroplane's size in the comparison, and where its nose cone ends (aeroplane.ts: z = 1.2). */
const PLANE_SCALE = 0.6;
const NOSE_TIP = 1.2;

/** The tube radii of a station's own path and, fainter, of the other way's. */
const OWN_TUBE = 0.022;
const OTHER_TUBE = 0.012;

const COLOUR: Readonly<Record<Way, number>> = { euler: EULER_PATH_COLOUR, slerp: SLERP_PATH_COLOUR };

/** A path as a thin tube: WebGL draws lines one pixel wide, too thin for a projector. */
function pathTube(colour: number, opacity: number): Mesh {
  const material = new MeshBasicMaterial({
    color: colour,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
  return new Mesh(new BufferGeometry(), material);
}

function station(way: Way, x: number): Station {
  const group = new Group();
  group.position.x = x;
  toThree(COMPARE_VIEW, group.quaternion);
  const sphere = wireSphere(NOSE_SPHERE, 0.22);
  // Smaller than the sphere, so that the nose's path on it is never hidden behind the plane.
  const plane = buildAeroplane();
  plane.scale.setScalar(PLANE_SCALE);
  const ray = pointLine(2, COLOUR[way]);
  const own = pathTube(COLOUR[way], 1);
  const other = pathTube(COLOUR[way === "euler" ? "slerp" : "euler"], 0.4);
  const tip = new Mesh(new SphereGeometry(0.06, 14, 10), new MeshLambertMaterial({ color: COLOUR[way] }));
  const endMaterial = new MeshLambertMaterial({ color: 0x51565f });
  const ends: [Mesh, Mesh] = [
    new Mesh(new SphereGeometry(0.05, 12, 8), endMaterial),
    new Mesh(new SphereGeometry(0.05, 12, 8), endMaterial),
  ];
  group.add(sphere, other, own, plane, ray, tip, ...ends);
  return { group, plane, ray, own, other, tip, ends };
}

export function buildCompare(): CompareScene {
  const root = new Group();
  const stations = { euler: station("euler", -STATION_X), slerp: station("slerp", STATION_X) };
  root.add(stations.euler.group, stations.slerp.group);
  return { root, stations };
}

function setPath(tube: Mesh, path: readonly Quat[], radius: number): void {
  // A hair outside the wire sphere, so that the path is not hidden in its lines.
  const r = NOSE_SPHERE * 1.01;
  const points = path.map((q) => {
    const n = nose(q);
    return new Vector3(n.x * r, n.y * r, n.z * r);
  });
  tube.geometry.dispose();
  tube.geometry = new TubeGeometry(new CatmullRomCurve3(points), points.length - 1, radius, 6, false);
}

/** New end points: the paths are rebuilt (only when the preset changes, never per frame). */
export function setPaths(c: CompareScene, s: PathSummary): void {
  setPath(c.stations.euler.own, s.euler, OWN_TUBE);
  setPath(c.stations.euler.other, s.slerp, OTHER_TUBE);
  setPath(c.stations.slerp.own, s.slerp, OWN_TUBE);
  setPath(c.stations.slerp.other, s.euler, OTHER_TUBE);
  for (const st of [c.stations.euler, c.stations.slerp]) {
    const a = nose(s.euler[0]!);
    const b = nose(s.euler[s.euler.length - 1]!);
    st.ends[0].position.set(a.x * NOSE_SPHERE, a.y * NOSE_SPHERE, a.z * NOSE_SPHERE);
    st.ends[1].position.set(b.x * NOSE_SPHERE, b.y * NOSE_SPHERE, b.z * NOSE_SPHERE);
  }
}

/** Puts each aeroplane and its nose marker at the orientation of its way at the current t. */
export function placeCompare(c: CompareScene, at: Readonly<Record<Way, Quat>>): void {
  for (const way of ["euler", "slerp"] as const) {
    const st = c.stations[way];
    toThree(at[way], st.plane.quaternion);
    const n = nose(at[way]);
    const r = NOSE_SPHERE * 1.01;
    st.tip.position.set(n.x * r, n.y * r, n.z * r);
    const attr = st.ray.geometry.getAttribute("position") as BufferAttribute;
    const from = NOSE_TIP * PLANE_SCALE;
    attr.setXYZ(0, n.x * from, n.y * from, n.z * from);
    attr.setXYZ(1, n.x * r, n.y * r, n.z * r);
    attr.needsUpdate = true;
    st.ray.geometry.computeBoundingSphere();
  }
}

/**
 * The three.js objects of <gimbal-lock>'s gimbal: three nested groups (yaw, pitch inside it,
 * roll inside that) each with its ring, a bead that shows the ring's own turn, and stubs
 * along its axis; the aeroplane in the innermost, the grey ghost at the reference
 * orientation outside them all. Positions come from ./layout, turns from ./gimbal.
 *
 * The rings nest in the order of the page's convention: the outer ring turns about the
 * order's first axis, the middle about its second, the inner about its third, each axis the
 * convention's own as it lies in the scene (ringLocalAxes). The course's is yaw about Y,
 * pitch about X, roll about Z.
 */
import {
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
  TorusGeometry,
  Vector3,
} from "three";
import type { Convention } from "../../math/convention";
import { COURSE } from "../../math/convention";
import type { Vec3 } from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import type { AngleName, Angles } from "./gimbal";
import { ANGLE_NAMES, ringLocalAxes, ringTurns } from "./gimbal";
import { HALO_TUBE, RADIUS, RING_COLOUR, STUB, TUBE } from "./layout";

type Letter = "x" | "y" | "z";

/** Where a ring's bead (and its label) sits, in the ring's own frame, by the scene axis it turns about. */
const BEAD_ON: Readonly<Record<Letter, Vec3>> = {
  // In a horizontal ring (the course's yaw), towards the front right: it swings round as the ring turns.
  y: { x: Math.SQRT1_2, y: 0, z: Math.SQRT1_2 },
  // At the top of a ring about X (the course's pitch): it tips forward and back.
  x: { x: 0, y: 1, z: 0 },
  // Low on the left of a ring about Z (the course's roll): it goes round the nose as the plane banks.
  z: { x: -Math.SQRT1_2, y: -Math.SQRT1_2, z: 0 },
};

/** The scene axis a unit coordinate vector lies along (ringLocalAxes gives only ±x, ±y, ±z). */
function letterOf(v: Vec3): Letter {
  return Math.abs(v.x) > 0.5 ? "x" : Math.abs(v.y) > 0.5 ? "y" : "z";
}

/** Each ring's bead direction, in its own frame, for the convention's gimbal. */
export function beads(c: Convention = COURSE): Readonly<Record<AngleName, Vec3>> {
  const axes = ringLocalAxes(c);
  return {
    yaw: BEAD_ON[letterOf(axes.yaw)],
    pitch: BEAD_ON[letterOf(axes.pitch)],
    roll: BEAD_ON[letterOf(axes.roll)],
  };
}

/** The course's beads: the yaw ring's at the front right, the pitch ring's on top, the roll ring's low left. */
export const BEAD: Readonly<Record<AngleName, Vec3>> = beads(COURSE);

export interface RingAssembly {
  /** Holds the ghost and the rings; the view's turn is put on it. */
  readonly root: Group;
  readonly groups: Readonly<Record<AngleName, Group>>;
  /** Inside each group: the ring, its halo and stubs, built about +z and turned onto the ring's axis. */
  readonly frames: Readonly<Record<AngleName, Group>>;
  readonly rings: Readonly<Record<AngleName, Mesh>>;
  readonly halos: Readonly<Record<AngleName, Mesh>>;
  readonly beads: Readonly<Record<AngleName, Mesh>>;
  /** The world vertical, drawn at the lock: the one axis that yaw and roll both turn about. */
  readonly sharedAxis: Line;
}

const ALONG_Y = new Vector3(0, 1, 0);
/** Every ring's parts are built about +z; its frame turns that onto the convention's axis. */
const ALONG_Z = new Vector3(0, 0, 1);

function ring(name: AngleName, tube: number, material: MeshLambertMaterial | MeshBasicMaterial): Mesh {
  // A torus lies in the XY plane, about +z already.
  return new Mesh(new TorusGeometry(RADIUS[name], tube, 12, 120), material);
}

function stubs(name: AngleName, colour: number): Group {
  const g = new Group();
  const { inner, outer } = STUB[name];
  const length = outer - inner;
  const material = new MeshLambertMaterial({ color: colour });
  // Cylinders and cones are built along +y: laid onto +z.
  const alongZ = (mesh: Mesh, d: number): void => {
    mesh.quaternion.setFromUnitVectors(ALONG_Y, ALONG_Z);
    mesh.position.set(0, 0, d);
  };
  for (const sign of [1, -1]) {
    const rod = new Mesh(new CylinderGeometry(0.028, 0.028, length, 10), material);
    alongZ(rod, sign * (inner + length / 2));
    g.add(rod);
  }
  // An arrowhead on the + end of the convention's axis: which way a positive angle turns about
  // (right-handed, or left-handed in Unity's axes).
  const head = new Mesh(new ConeGeometry(0.075, 0.2, 14), material);
  alongZ(head, outer + 0.1);
  g.add(head);
  return g;
}

export function buildRings(c: Convention = COURSE): { assembly: RingAssembly; ghost: Group; plane: Group } {
  const root = new Group();
  const ghost = buildAeroplane({ ghost: true });
  const plane = buildAeroplane();
  const groups = {} as Record<AngleName, Group>;
  const frames = {} as Record<AngleName, Group>;
  const rings = {} as Record<AngleName, Mesh>;
  const halos = {} as Record<AngleName, Mesh>;
  const balls = {} as Record<AngleName, Mesh>;
  let parent: Group = root;
  for (const name of ANGLE_NAMES) {
    const g = new Group();
    g.name = `${name}-ring`;
    const colour = RING_COLOUR[name];
    rings[name] = ring(name, TUBE, new MeshLambertMaterial({ color: colour, transparent: true, opacity: 1 }));
    halos[name] = ring(
      name,
      HALO_TUBE,
      new MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.4, depthWrite: false }),
    );
    halos[name].visible = false;
    balls[name] = new Mesh(new SphereGeometry(0.085, 16, 12), new MeshLambertMaterial({ color: colour }));
    frames[name] = new Group();
    frames[name].add(rings[name], halos[name], stubs(name, colour));
    g.add(frames[name], balls[name]);
    parent.add(g);
    groups[name] = g;
    parent = g;
  }
  parent.add(plane);

  // The outer ring's axis, fixed in the world: at the lock the inner ring turns about it too.
  const axisGeometry = new BufferGeometry();
  axisGeometry.setAttribute("position", new Float32BufferAttribute([0, 0, 0, 0, 0, 0], 3));
  const sharedAxis = new Line(axisGeometry, new LineBasicMaterial({ color: 0xd62828 }));
  sharedAxis.visible = false;
  root.add(ghost, sharedAxis);
  const assembly = { root, groups, frames, rings, halos, beads: balls, sharedAxis };
  orientRings(assembly, c);
  return { assembly, ghost, plane };
}

/**
 * Lays each ring onto the convention's axis, its bead in its plane, and the shared axis along
 * the outer ring's. A switch of convention only turns these: nothing is built again (on a
 * software renderer a new shader program costs a second).
 */
export function orientRings(a: RingAssembly, c: Convention = COURSE): void {
  const axes = ringLocalAxes(c);
  const bead = beads(c);
  for (const name of ANGLE_NAMES) {
    const u = axes[name];
    a.frames[name].quaternion.setFromUnitVectors(ALONG_Z, new Vector3(u.x, u.y, u.z));
    const b = bead[name];
    a.beads[name].position.set(b.x * RADIUS[name], b.y * RADIUS[name], b.z * RADIUS[name]);
  }
  const top = STUB.yaw.outer + 0.2;
  const u = axes.yaw;
  const position = a.sharedAxis.geometry.getAttribute("position") as BufferAttribute;
  position.setXYZ(0, -u.x * top, -u.y * top, -u.z * top);
  position.setXYZ(1, u.x * top, u.y * top, u.z * top);
  position.needsUpdate = true;
  a.sharedAxis.geometry.computeBoundingSphere();
}

/** Turns each ring group by its own angle: nested, they compose to fromEuler (./gimbal). */
export function placeRings(a: RingAssembly, angles: Angles, c: Convention = COURSE): void {
  const t = ringTurns(angles, c);
  for (const name of ANGLE_NAMES) toThree(t[name], a.groups[name].quaternion);
}

export type LockLook = "free" | "near" | "locked";

/**
 * Near the lock the outer and inner rings (yaw and roll) get a faint halo; at the lock a
 * strong one, the middle ring fades, and the axis they share is drawn.
 */
export function showLock(a: RingAssembly, look: LockLook): void {
  for (const name of ["yaw", "roll"] as const) {
    const halo = a.halos[name];
    halo.visible = look !== "free";
    (halo.material as MeshBasicMaterial).opacity = look === "locked" ? 0.45 : 0.16;
  }
  (a.rings.pitch.material as MeshLambertMaterial).opacity = look === "locked" ? 0.45 : 1;
  a.sharedAxis.visible = look === "locked";
}

/**
 * The three.js objects of <slerp-sphere>: one world (the unit sphere, the nose's start and
 * end) and, per method, the tube of its path, the faint tube of the other way, the ticks at
 * every 0.1 of t, the turned vector and its tip at the current t, and the aeroplane there.
 * One scene, drawn into four viewports (each showing one method's group) or into one.
 */
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CylinderGeometry,
  Group,
  InstancedMesh,
  MeshLambertMaterial,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  type OrthographicCamera,
  type Scene,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from "three";
import type { Method } from "../../math/interp-series";
import { METHODS } from "../../math/interp-series";
import { normSq, normalize } from "../../math/quat";
import type { Vec3 } from "../../math/vec3";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import { RAD_PER_DEG } from "../kit/format";
import type { ViewMode } from "./layout";
import { LANE, PLANE_SCALE, TIP_VECTOR, cells, halfHeight } from "./layout";
import { METHOD_COLOUR_HEX } from "./palette";
import type { TickFrame } from "./paths";
import { PATH_STEPS, TICK_EVERY, sampleTips, tickFrames, tipOf } from "./paths";
import type { SlerpState } from "./readout";
import { fillTube, tubeIndices } from "./tube";

const SIDES = 8;
/** Tube radii in scene units (the sphere's radius is 1): the path taken, and the faint other way. */
const TUBE = 0.022;
const OTHER_TUBE = 0.011;
const TICKS = PATH_STEPS / TICK_EVERY + 1;
/** A tick's bar: its length across the path, and its thickness. */
const TICK_LENGTH = 0.13;
const TICK_THICK = 0.02;
/** Lanes are 0.07 apart (LANE): a bar this long stays clear of the next lane, even at ½. */
const OVERLAY_TICK_LENGTH = 0.042;
const TIP_RADIUS = 0.05;
const ROD_RADIUS = 0.014;

export interface MethodObjects {
  readonly group: Group;
  readonly path: Mesh;
  readonly other: Mesh;
  readonly ticks: InstancedMesh;
  readonly rod: Mesh;
  readonly tip: Mesh;
  readonly plane: Mesh;
  /** The ticks of the path as last placed, and its lane: the bars are turned to face the camera each frame. */
  frames: (TickFrame | null)[];
  lane: number;
  /** How much thicker than usual the theme wants lines (the projector's). */
  thickness: number;
}

export interface SlerpScene {
  readonly world: Group;
  readonly methods: Readonly<Record<Method, MethodObjects>>;
  readonly start: Mesh;
  readonly end: Mesh;
}

function tubeMesh(colour: number, opacity: number): Mesh {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(new Float32Array((PATH_STEPS + 1) * SIDES * 3), 3));
  geometry.setIndex(new BufferAttribute(tubeIndices(PATH_STEPS + 1, SIDES), 1));
  const material = new MeshBasicMaterial({
    color: colour,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
  const mesh = new Mesh(geometry, material);
  // Refilled in place each change: a bounding sphere would have to be recomputed each time.
  mesh.frustumCulled = false;
  return mesh;
}

/**
 * The course's aeroplane (src/scene/aeroplane.ts) baked into one mesh, its parts' colours as
 * vertex colours: it is drawn in four views a frame, and seven draw calls per view were a
 * third of the frame's time. Made once per widget, shared by its four views' planes.
 */
function bakeAeroplane(): { geometry: BufferGeometry; material: MeshLambertMaterial } {
  const source = buildAeroplane();
  source.updateMatrixWorld(true);
  const parts: BufferGeometry[] = [];
  source.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    const g = (o.geometry as BufferGeometry).clone().applyMatrix4(o.matrixWorld);
    const colour = (o.material as MeshLambertMaterial).color;
    const n = g.getAttribute("position").count;
    const rgb = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) rgb.set([colour.r, colour.g, colour.b], 3 * i);
    g.setAttribute("color", new BufferAttribute(rgb, 3));
    parts.push(g);
    (o.geometry as BufferGeometry).dispose();
    (o.material as MeshLambertMaterial).dispose();
  });
  const geometry = mergeGeometries(parts);
  for (const g of parts) g.dispose();
  return { geometry, material: new MeshLambertMaterial({ vertexColors: true }) };
}

function methodObjects(m: Method, aeroplane: ReturnType<typeof bakeAeroplane>): MethodObjects {
  const colour = METHOD_COLOUR_HEX[m];
  const group = new Group();
  group.name = m;
  const path = tubeMesh(colour, 1);
  const other = tubeMesh(colour, 0.4);
  const ticks = new InstancedMesh(new BoxGeometry(1, 1, 1), new MeshBasicMaterial({ color: colour }), TICKS);
  ticks.frustumCulled = false;
  // The rod stands along +Y, one unit long, from its middle: it is turned and stretched onto the tip.
  const rod = new Mesh(
    new CylinderGeometry(ROD_RADIUS, ROD_RADIUS, 1, 8),
    new MeshBasicMaterial({ color: colour }),
  );
  const tip = new Mesh(new SphereGeometry(TIP_RADIUS, 16, 12), new MeshBasicMaterial({ color: colour }));
  const plane = new Mesh(aeroplane.geometry, aeroplane.material);
  group.add(other, path, ticks, rod, tip, plane);
  return { group, path, other, ticks, rod, tip, plane, frames: [], lane: 1, thickness: 1 };
}

/**
 * The unit sphere as a globe: meridians every 30° and parallels every 30° about +Y. A
 * wireframe of triangles draws each cell's diagonal too, a mesh too dense to read paths on.
 */
function globe(): BufferGeometry {
  const STEPS = 72;
  const xyz: number[] = [];
  const circle = (point: (a: number) => [number, number, number]): void => {
    for (let i = 0; i < STEPS; i++) {
      xyz.push(...point((2 * Math.PI * i) / STEPS), ...point((2 * Math.PI * (i + 1)) / STEPS));
    }
  };
  for (let k = 0; k < 6; k++) {
    const lon = (k * Math.PI) / 6;
    circle((a) => [Math.cos(a) * Math.cos(lon), Math.sin(a), Math.cos(a) * Math.sin(lon)]);
  }
  for (const lat of [-60, -30, 0, 30, 60]) {
    const y = Math.sin(lat * RAD_PER_DEG);
    const r = Math.cos(lat * RAD_PER_DEG);
    circle((a) => [r * Math.cos(a), y, r * Math.sin(a)]);
  }
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(new Float32Array(xyz), 3));
  return g;
}

export function buildSlerpScene(): SlerpScene {
  const world = new Group();
  const sphere = new LineSegments(
    globe(),
    new LineBasicMaterial({ color: 0x8a8f98, transparent: true, opacity: 0.35 }),
  );
  const dot = (colour: number): Mesh =>
    new Mesh(new SphereGeometry(TIP_RADIUS * 0.8, 14, 10), new MeshBasicMaterial({ color: colour }));
  const start = dot(0x5b6170);
  const end = dot(0x5b6170);
  world.add(sphere, start, end);
  const methods = {} as Record<Method, MethodObjects>;
  const aeroplane = bakeAeroplane();
  for (const m of METHODS) {
    methods[m] = methodObjects(m, aeroplane);
    world.add(methods[m].group);
  }
  return { world, methods, start, end };
}

// Scratch for the buffers and matrices, reused every frame.
const centre = new Float64Array((PATH_STEPS + 1) * 3);
const basis = new Matrix4();
const scaling = new Matrix4();
const ax = new Vector3();
const ay = new Vector3();
const az = new Vector3();
const up = new Vector3(0, 1, 0);
const direction = new Vector3();

function fillPath(mesh: Mesh, points: Float64Array, radius: number, scale: number): void {
  const attr = mesh.geometry.getAttribute("position") as BufferAttribute;
  const index = mesh.geometry.getIndex()!;
  fillTube(
    attr.array as Float32Array,
    index.array as Uint16Array,
    points,
    PATH_STEPS + 1,
    radius,
    SIDES,
    scale,
  );
  attr.needsUpdate = true;
  index.needsUpdate = true;
}

/** Moves every object to the state: runs inside a frame, only when one is drawn. */
export function placeScene(scene: SlerpScene, s: SlerpState, mode: ViewMode, thickness = 1): void {
  const pStart = tipOf(s.p, TIP_VECTOR, "inverse");
  const pEnd = tipOf(s.used, TIP_VECTOR, "inverse");
  if (pStart) scene.start.position.set(pStart.x, pStart.y, pStart.z);
  if (pEnd) scene.end.position.set(pEnd.x, pEnd.y, pEnd.z);
  for (const m of METHODS) {
    const o = scene.methods[m];
    const lane = mode === "overlay" ? LANE[m] : 1;
    sampleTips(centre, m, s.p, s.other, TIP_VECTOR, s.rotation);
    fillPath(o.other, centre, OTHER_TUBE * thickness, lane);
    sampleTips(centre, m, s.p, s.used, TIP_VECTOR, s.rotation);
    fillPath(o.path, centre, TUBE * thickness, lane);

    o.frames = tickFrames(centre);
    o.lane = lane;
    o.thickness = thickness;

    const tip = s.tips[m];
    o.rod.visible = tip !== null;
    o.tip.visible = tip !== null;
    o.plane.visible = tip !== null && (mode === "side" || m === "slerp");
    if (!tip) continue;
    o.tip.position.set(tip.x * lane, tip.y * lane, tip.z * lane);
    direction.set(tip.x, tip.y, tip.z);
    const length = direction.length() * lane;
    if (length > 1e-6) {
      o.rod.quaternion.setFromUnitVectors(up, direction.normalize());
      o.rod.scale.set(1, length, 1);
      o.rod.position.set(tip.x * lane * 0.5, tip.y * lane * 0.5, tip.z * lane * 0.5);
    } else o.rod.visible = false;
    // The aeroplane as the method's quaternion turns it: by its unit direction, and, under
    // q v q*, scaled by |q|² as that formula scales every vector (only lerp's differs from 1).
    const r = s.values[m];
    const n2 = normSq(r);
    // Under q v q* a zero lerp still has a tip (the centre), but no direction to face.
    if (!(n2 > 1e-280)) {
      o.plane.visible = false;
      continue;
    }
    toThree(normalize(r), o.plane.quaternion);
    o.plane.scale.setScalar(PLANE_SCALE * (s.rotation === "conjugate" ? n2 : 1));
  }
}

/**
 * Turns every tick's bar across its path in the plane of the screen, so that it reads as a
 * tick from any view (a bar fixed on the sphere is seen end on where the path runs along the
 * sphere's outline). `towardViewer` is the camera's direction in world coordinates.
 */
export function orientTicks(scene: SlerpScene, towardViewer: Vec3, overlay: boolean): void {
  for (const m of METHODS) {
    const o = scene.methods[m];
    o.frames.forEach((f, k) => {
      if (!f) {
        // No tip here (lerp through 0): the tick shrinks to nothing.
        o.ticks.setMatrixAt(k, basis.makeScale(0, 0, 0));
        return;
      }
      ax.set(f.along.x, f.along.y, f.along.z);
      ay.set(towardViewer.x, towardViewer.y, towardViewer.z).cross(ax);
      // The path heads straight at the viewer here, so every bar across it will do.
      if (ay.lengthSq() < 1e-8) ay.set(f.across.x, f.across.y, f.across.z);
      ay.normalize();
      az.crossVectors(ax, ay);
      // The tick at t = ½ is longer: the middle is where the methods differ most.
      // In the overlay's lanes a bar must stay inside its own lane.
      const full = (overlay ? OVERLAY_TICK_LENGTH : TICK_LENGTH) * (1 + (o.thickness - 1) / 2);
      const length = k === (TICKS - 1) / 2 ? full * 1.6 : full;
      basis.makeBasis(ax, ay, az);
      basis.multiply(scaling.makeScale(TICK_THICK * o.thickness, length, TICK_THICK * o.thickness));
      basis.setPosition(f.at.x * o.lane, f.at.y * o.lane, f.at.z * o.lane);
      o.ticks.setMatrixAt(k, basis);
    });
    for (let k = o.frames.length; k < TICKS; k++) o.ticks.setMatrixAt(k, basis.makeScale(0, 0, 0));
    o.ticks.instanceMatrix.needsUpdate = true;
  }
}

/** Shows only the methods of one viewport. */
export function showOnly(scene: SlerpScene, methods: readonly Method[]): void {
  for (const m of METHODS) scene.methods[m].group.visible = methods.includes(m);
}

/**
 * One frame of the four views (or the one overlaid): each cell is a viewport of the same
 * scene showing only its methods' groups, seen through `camera` (orthographic, set here).
 */
export function drawCells(
  renderer: WebGLRenderer,
  scene: Scene,
  objects: SlerpScene,
  camera: OrthographicCamera,
  mode: ViewMode,
  width: number,
  height: number,
): void {
  const half = halfHeight(mode);
  // One pass over the matrices for all four views: showing or hiding a group moves nothing.
  scene.updateMatrixWorld();
  scene.matrixWorldAutoUpdate = false;
  renderer.setScissorTest(true);
  for (const cell of cells(mode, width, height)) {
    if (cell.width <= 0 || cell.height <= 0) continue;
    showOnly(objects, cell.methods);
    // three.js counts viewport rows from the bottom, the layout from the top.
    const y = height - cell.y - cell.height;
    renderer.setViewport(cell.x, y, cell.width, cell.height);
    renderer.setScissor(cell.x, y, cell.width, cell.height);
    const aspect = cell.width / cell.height;
    camera.left = -half * aspect;
    camera.right = half * aspect;
    camera.top = half;
    camera.bottom = -half;
    camera.position.set(0, 0, 10);
    camera.updateProjectionMatrix();
    renderer.render(scene, camera);
  }
  scene.matrixWorldAutoUpdate = true;
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, width, height);
}

/**
 * The three.js side of <compose-order>: what one of its two views holds (the aeroplane, its
 * ghost, the world axes with their letters, and each factor's axis with the arc of its
 * turn) and how a frame moves them to the state. Built again for a new view when the
 * widget returns to the page; the letters' textures are freed with the view.
 */
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Group,
  LatheGeometry,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Sprite,
  SpriteMaterial,
  Vector2,
  Vector3,
} from "three";
import type { Quat } from "../../math/quat";
import * as V from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import type { SceneView } from "../../scene/view";
import { buildTurnArc, showTurn, type TurnArc } from "./arc";
import {
  ARC_HEIGHT,
  ARC_RADIUS,
  ARC_TUBE,
  AXIS_LENGTH,
  FACTOR_AXIS_LENGTH,
  Q1_COLOUR,
  Q2_COLOUR,
  WORLD_AXIS_COLOUR,
} from "./layout";
import { mergeByColour } from "./merge";
import type { Side, ViewState } from "./readout";

/** The faded axis and arc of the factor not turning now. */
const IDLE_OPACITY = 0.3;

interface AxisParts {
  /** The rod, its tip and the arc, modelled along +Y and turned onto the axis. */
  readonly group: Group;
  readonly material: MeshBasicMaterial;
  readonly arc: TurnArc;
}

/** One view's objects: made by buildView, moved by placeView. */
export interface ViewParts {
  readonly world: Group;
  readonly plane: Group;
  /** By factor: the product's left factor and its right one. */
  readonly axes: { readonly left: AxisParts; readonly right: AxisParts };
  readonly textures: readonly CanvasTexture[];
}

export function viewLabel(side: Side): string {
  return side === "left"
    ? "The aeroplane turned by q₂ q₁, its grey ghost at the start, with the world axes and the axes of q₁ and q₂"
    : "The aeroplane turned by q₁ q₂, its grey ghost at the start, with the world axes and the axes of q₁ and q₂";
}

/** Puts one side's picture in `view.scene`. */
export function buildView(view: SceneView, side: Side): ViewParts {
  const world = new Group();
  const plane = mergeByColour(buildAeroplane());
  const ghost = mergeByColour(buildAeroplane({ ghost: true }));
  world.add(ghost, plane);
  const textures = addWorldAxes(world);
  // In the left view (q2 q1) the left factor is q2; in the right view (q1 q2) it is q1.
  const colourOf = (factor: "left" | "right"): number =>
    (side === "left") === (factor === "left") ? Q2_COLOUR : Q1_COLOUR;
  const axes = { left: buildAxis(colourOf("left")), right: buildAxis(colourOf("right")) };
  world.add(axes.left.group, axes.right.group);
  view.scene.add(world);
  return { world, plane, axes, textures };
}

/** Moves one view's objects to the state: runs inside a frame, only when one is drawn. */
export function placeView(parts: ViewParts, st: ViewState, viewQuat: Quat): void {
  toThree(viewQuat, parts.world.quaternion);
  toThree(st.now, parts.plane.quaternion);
  for (const line of st.axes) {
    const axis = parts.axes[line.factor];
    const dir = line.direction;
    axis.group.visible = dir !== undefined;
    if (!dir) continue;
    axis.group.quaternion.setFromUnitVectors(UP, TMP.set(dir.x, dir.y, dir.z));
    axis.material.opacity = line.active ? 1 : IDLE_OPACITY;
    showTurn(axis.arc, line.done, ARC_RADIUS, ARC_HEIGHT);
  }
}

/** The world axes as one LineSegments (one draw call instead of three) and their letters. */
function addWorldAxes(world: Group): CanvasTexture[] {
  const L = AXIS_LENGTH;
  const g = new BufferGeometry();
  g.setAttribute(
    "position",
    new BufferAttribute(new Float32Array([-L, 0, 0, L, 0, 0, 0, -L, 0, 0, L, 0, 0, 0, -L, 0, 0, L]), 3),
  );
  world.add(new LineSegments(g, new LineBasicMaterial({ color: WORLD_AXIS_COLOUR })));
  const textures: CanvasTexture[] = [];
  for (const [name, dir] of [
    ["x", V.X_AXIS],
    ["y", V.Y_AXIS],
    ["z", V.Z_AXIS],
  ] as const) {
    const texture = letterTexture(name);
    textures.push(texture);
    const sprite = new Sprite(new SpriteMaterial({ map: texture, depthWrite: false, transparent: true }));
    const at = V.scale(dir, L + 0.18);
    sprite.position.set(at.x, at.y, at.z);
    sprite.scale.set(0.3, 0.3, 1);
    world.add(sprite);
  }
  return textures;
}

const UP = new Vector3(0, 1, 0);
const TMP = new Vector3();

/** A factor's axis: a rod through the origin, a cone at its + end and the arc of its turn, along +Y. */
function buildAxis(colour: number): AxisParts {
  const material = new MeshBasicMaterial({ color: colour, transparent: true });
  // The rod and its arrowhead as one outline turned about +Y: one draw call, not two.
  const L = FACTOR_AXIS_LENGTH;
  const outline = [
    new Vector2(0, -L),
    new Vector2(0.025, -L),
    new Vector2(0.025, L),
    new Vector2(0.08, L),
    new Vector2(0, L + 0.22),
  ];
  const rod = new Mesh(new LatheGeometry(outline, 16), material);
  const arc = buildTurnArc(material, ARC_RADIUS, ARC_HEIGHT, ARC_TUBE);
  const group = new Group();
  group.add(rod, arc.ring, arc.head);
  return { group, material, arc };
}

/** An axis letter, drawn once into a small canvas: three.js has no text of its own. */
function letterTexture(letter: string): CanvasTexture {
  const canvas = document.createElement("canvas");
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext("2d");
  if (ctx) {
    ctx.font = "italic bold 44px serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillStyle = `#${WORLD_AXIS_COLOUR.toString(16).padStart(6, "0")}`;
    ctx.fillText(letter, 32, 34);
  }
  return new CanvasTexture(canvas);
}

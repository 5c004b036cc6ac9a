/**
 * The aeroplane every 3D lesson turns, built from primitives (no downloaded model). It is
 * asymmetric on purpose, so that its orientation reads at a glance, and its axes are those
 * of src/math/euler.ts: nose along +Z, wings along X, up along Y (the tail fin).
 */
import {
  BoxGeometry,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshLambertMaterial,
  type Material,
} from "three";

export interface AeroplaneColours {
  readonly body: number;
  readonly nose: number;
  /** The +X wing tip. */
  readonly tipPlusX: number;
  /** The −X wing tip. */
  readonly tipMinusX: number;
  readonly fin: number;
}

export const COLOURS: AeroplaneColours = {
  body: 0xd8dde6,
  nose: 0xd62828,
  tipPlusX: 0x1f77d0,
  tipMinusX: 0x2a9d4b,
  fin: 0xf2a20c,
};

function part(geometry: BoxGeometry | ConeGeometry | CylinderGeometry, material: Material): Mesh {
  return new Mesh(geometry, material);
}

/**
 * The aeroplane, about 2 units long. With `ghost`, every part is one translucent grey: the
 * reference orientation, drawn behind the turned one.
 */
export function buildAeroplane({ ghost = false }: { readonly ghost?: boolean } = {}): Group {
  const mat = (colour: number): Material =>
    ghost
      ? new MeshLambertMaterial({ color: 0x8a8f98, transparent: true, opacity: 0.28, depthWrite: false })
      : new MeshLambertMaterial({ color: colour });
  const plane = new Group();
  plane.name = ghost ? "ghost" : "aeroplane";

  // Cylinders and cones stand along Y in three.js: a quarter turn about X lays them along +Z.
  const fuselage = part(new CylinderGeometry(0.14, 0.1, 1.6, 16), mat(COLOURS.body));
  fuselage.rotation.x = Math.PI / 2;
  const nose = part(new ConeGeometry(0.14, 0.4, 16), mat(COLOURS.nose));
  nose.rotation.x = Math.PI / 2;
  nose.position.z = 1.0;

  const wing = part(new BoxGeometry(2.0, 0.04, 0.36), mat(COLOURS.body));
  wing.position.set(0, 0, 0.15);
  const tipPlus = part(new BoxGeometry(0.24, 0.06, 0.38), mat(COLOURS.tipPlusX));
  tipPlus.position.set(1.1, 0, 0.15);
  const tipMinus = part(new BoxGeometry(0.24, 0.06, 0.38), mat(COLOURS.tipMinusX));
  tipMinus.position.set(-1.1, 0, 0.15);

  const tailplane = part(new BoxGeometry(0.8, 0.03, 0.22), mat(COLOURS.body));
  tailplane.position.set(0, 0, -0.7);
  // The fin stands up (+Y) at the tail: it says which way is up, and which end is the back.
  const fin = part(new BoxGeometry(0.04, 0.42, 0.28), mat(COLOURS.fin));
  fin.position.set(0, 0.24, -0.7);

  plane.add(fuselage, nose, wing, tipPlus, tipMinus, tailplane, fin);
  if (ghost) plane.renderOrder = -1;
  return plane;
}

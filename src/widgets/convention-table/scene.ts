/**
 * The three.js side of <convention-table>: four aeroplanes in a 2 × 2 grid, the pose meant
 * (top left) and each mistake's pose, each mistake over a grey ghost of the pose meant so
 * that how far it is off shows at a glance. The view's turn turns each aeroplane about its
 * own centre (the camera is orthographic): all four are seen from the same side.
 */
import type { Group, OrthographicCamera } from "three";
import type { Quat } from "../../math/quat";
import { fromAxisAngle, mul } from "../../math/quat";
import { X_AXIS, Y_AXIS } from "../../math/vec3";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import type { SceneView } from "../../scene/view";

/** From the front, a little from above and the right: the wings, the fin and the nose all read. */
export const START_VIEW: Quat = mul(fromAxisAngle(X_AXIS, Math.PI / 9), fromAxisAngle(Y_AXIS, -Math.PI / 6));
/** Half the height the camera sees: two rows of aeroplanes about 2.2 units across, their names above. */
export const HALF_HEIGHT = 2.9;
/** Each aeroplane sits this far below its cell's centre, clear of the cell's name at its top. */
const BELOW_NAME = 0.2;
/** A little smaller than the lessons' aeroplane: four of them share one view. */
const PLANE_SCALE = 0.82;

export interface GridParts {
  /** Meant, then the three mistakes. */
  readonly planes: readonly Group[];
  /** Behind each mistake: the pose meant. */
  readonly ghosts: readonly Group[];
}

export function buildGrid(view: SceneView): GridParts {
  const planes = [0, 1, 2, 3].map(() => buildAeroplane());
  const ghosts = [1, 2, 3].map(() => buildAeroplane({ ghost: true }));
  for (const g of [...planes, ...ghosts]) {
    g.scale.setScalar(PLANE_SCALE);
    view.scene.add(g);
  }
  return { planes, ghosts };
}

/**
 * Moves the aeroplanes to `poses` (meant, then the mistakes), each in the middle of its
 * quarter of what the camera sees, whatever the stage's shape.
 */
export function placeGrid(
  parts: GridParts,
  poses: readonly Quat[],
  view: Quat,
  camera: OrthographicCamera,
): void {
  const dx = camera.right / 2;
  const dy = camera.top / 2;
  const at = (k: number): [number, number] => [k % 2 === 0 ? -dx : dx, (k < 2 ? dy : -dy) - BELOW_NAME];
  parts.planes.forEach((plane, k) => {
    const pose = poses[k];
    if (!pose) return;
    toThree(mul(view, pose), plane.quaternion);
    plane.position.set(...at(k), 0);
  });
  const first = poses[0];
  parts.ghosts.forEach((ghost, k) => {
    if (!first) return;
    toThree(mul(view, first), ghost.quaternion);
    ghost.position.set(...at(k + 1), -0.01);
  });
}

/** Where a point of a 3D view is on the screen, for drags that aim at something drawn. */
import type { Locator } from "playwright-core";

export interface ScreenPoint {
  readonly x: number;
  readonly y: number;
}

/**
 * The screen position of a camera-plane point (x right, y up, in scene units) in a canvas
 * whose orthographic camera sees `halfHeight` scene units above and below its centre.
 */
export async function screenOf(canvas: Locator, halfHeight: number, p: ScreenPoint): Promise<ScreenPoint> {
  const box = await canvas.boundingBox();
  if (!box) throw new Error("no canvas box");
  const s = box.height / (2 * halfHeight);
  return { x: box.x + box.width / 2 + p.x * s, y: box.y + box.height / 2 - p.y * s };
}

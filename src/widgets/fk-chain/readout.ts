/**
 * What <fk-chain> says about its state, without the DOM: each joint's quaternion, and the
 * end effector's orientation q1 q2 q3 and position, four decimals, a true minus sign.
 */
import { axisNameIn, showQuatIn, showVecIn } from "../kit/convention";
import { showAngle } from "../kit/format";
import type { FkState } from "./joints";
import { AXIS_NAMES } from "./joints";

export function readoutLines(s: FkState): { name: string; text: string }[] {
  const lines = s.locals.map((q, k) => ({
    name: `q${k + 1}`,
    text: `Joint ${k + 1}, ${showAngle(s.angles[k] ?? 0)} about its ${axisNameIn(AXIS_NAMES[k] ?? "Y")} axis: q${k + 1} = ${showQuatIn(q)}`,
  }));
  lines.push(
    { name: "orientation", text: `End effector orientation q1 q2 q3 = ${showQuatIn(s.orientation)}` },
    { name: "position", text: `End effector position = ${showVecIn(s.position)}` },
  );
  return lines;
}

export function describeFk(s: FkState): string {
  return `Joints ${s.angles.map(showAngle).join(", ")}. The end effector is at ${showVecIn(s.position)}, turned by ${showQuatIn(s.orientation)}.`;
}

/**
 * <compose-order>'s state in words: how the products are read (about the world axes or the
 * plane's own), how far the two turns have gone, where each plane's nose and top point
 * now, and how far apart the two orders end. The progress is said in tenths and the
 * directions in words, so a sentence changes only when what it says visibly does.
 */
import type { Quat } from "../../../math/quat";
import { angleBetween } from "../../../math/quat";
import type { KeyHelp } from "../../base";
import { planeShort } from "../rotation-words";
import { KEY_HELP } from "../strings";

export interface ComposeOrderFacts {
  readonly frame: "world" | "body";
  /** The scrubber: 0 to 1 the first turn, 1 to 2 the second. */
  readonly s: number;
  /** Each plane now: q₂ q₁ on the left, q₁ q₂ on the right, built up to s. */
  readonly leftNow: Quat;
  readonly rightNow: Quat;
  /** The two products, where each plane ends at s = 2. */
  readonly left: Quat;
  readonly right: Quat;
  readonly view: Quat;
}

/** How far one turn has gone, a fraction in [0, 1], in words: "just begun", "about 40% done". */
function progress(f: number): string {
  if (f < 0.05) return "has just begun";
  if (f > 0.95) return "is nearly done";
  return `is about ${String(Math.round(f * 10) * 10)}% done`;
}

function stageWords(s: number): string {
  // Hundredths, as the scrubber has them: 1.996 while playing is not yet "done".
  const h = Math.floor(s * 100 + 1e-6) / 100;
  if (h <= 0) return "nothing has turned yet";
  if (h < 1) return `the first turn ${progress(h)}`;
  if (h === 1) return "the first turn is done";
  if (h < 2) return `the first turn is done and the second ${progress(h - 1)}`;
  return "both turns are done";
}

export function summarizeComposeOrder(f: ComposeOrderFacts): string[] {
  const reading = f.frame === "world" ? "about the world axes" : "about the plane's own axes";
  const apart = Math.round((angleBetween(f.left, f.right) * 180) / Math.PI);
  const left = planeShort(f.leftNow, f.view);
  const right = planeShort(f.rightNow, f.view);
  // Until the orders part (at the start, or for turns that commute), one sentence says both.
  const planes =
    left === right ? [`Both planes: ${left}.`] : [`Left (q₂ q₁): ${left}.`, `Right (q₁ q₂): ${right}.`];
  return [
    `Read as turns ${reading}: ${stageWords(f.s)}.`,
    ...planes,
    apart === 0
      ? "The two orders end the same: these q₁ and q₂ commute."
      : `The two orders end ${String(apart)}° apart.`,
  ];
}

export const COMPOSE_ORDER_KEYS: readonly KeyHelp[] = [
  { keys: KEY_HELP.arrows, does: "Turn both views together." },
  { keys: "Shift+arrow keys", does: "Turn both views, by three times as much." },
  { keys: KEY_HELP.numbersKey, does: KEY_HELP.numbers },
];

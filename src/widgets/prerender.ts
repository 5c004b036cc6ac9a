/**
 * Live readouts typeset at build time: for each widget with one, the TeX of its starting
 * state from its attributes. The build renders it into the page (`.widget-prerendered`,
 * with the TeX in data-tex); the widget adopts it when its state still matches, so KaTeX's
 * script loads only the first time a readout must change. Pure: the build runs it in Node.
 */
import { parseAttr, WIDGETS } from "../core/schema";
import type { WidgetName } from "../core/schema";
import type { Quat } from "../math/quat";
import { exactOperands, isOp, readout } from "./quat-calculator/readout";
import type { Vec3 } from "../math/vec3";
import { complex } from "../math/complex";
import { isMode } from "./complex-plane/plane";
import { readoutTex } from "./complex-plane/readout";
import { readoutTex as axisAngleTex, stateOf as axisAngleState } from "./axis-angle/readout";
import { readoutTex as composeOrderTex, stateFromTexts as composeOrderState } from "./compose-order/readout";
import {
  quatProblem as rotateVectorQuatProblem,
  readoutTex as rotateVectorTex,
  stateOf as rotateVectorState,
  vectorProblem as rotateVectorVectorProblem,
} from "./rotate-vector/readout";
import { readoutTex as shortestArcTex, stateOf as shortestArcState } from "./shortest-arc/readout";
import { readoutTex as conventionTableTex } from "./convention-table/readout";

import { parseQuatExact } from "../math/parse";
import { solve, withExact } from "./exercise-product/solution";
import { variant as productVariant } from "./exercise-product/variants";
import { distinct as rotationDistinct } from "./exercise-rotation/checker";
import type { Kind as RotationKind } from "./exercise-rotation/problems";
import {
  KINDS as ROTATION_KINDS,
  LESSON_PROBLEMS,
  variant as rotationVariant,
} from "./exercise-rotation/problems";
import { steps as rotationSteps } from "./exercise-rotation/solution";
import { hints as interpHints } from "./exercise-interp/feedback";
import type { Kind as InterpKind } from "./exercise-interp/problems";
import { KINDS as INTERP_KINDS, problemFor as interpProblem } from "./exercise-interp/problems";
import { exerciseInterpPurpose } from "./kit/summaries/exercise-interp";
import { EXERCISE_PRODUCT_PURPOSE } from "./kit/summaries/exercise-product";
import { exerciseRotationPurpose } from "./kit/summaries/exercise-rotation";

type Attrs = ReadonlyMap<string, string>;

function attr(name: WidgetName, attrs: Attrs, key: string): unknown {
  const spec = (WIDGETS[name].attributes as Readonly<Record<string, Parameters<typeof parseAttr>[0]>>)[key];
  if (!spec) throw new Error(`${name} has no attribute ${key}`);
  return parseAttr(spec, attrs.get(key) ?? spec.default);
}

export const PRERENDER: Partial<Record<WidgetName, (attrs: Attrs) => string>> = {
  "shortest-arc": (attrs) =>
    shortestArcTex(
      shortestArcState(attr("shortest-arc", attrs, "a") as Vec3, attr("shortest-arc", attrs, "b") as Vec3),
    ),
  "axis-angle": (attrs) =>
    axisAngleTex(
      axisAngleState(attr("axis-angle", attrs, "axis") as Vec3, attr("axis-angle", attrs, "angle") as number),
    ),
  // The stepper starts at step 0, p as (0, p): the widget typesets that first.
  "rotate-vector": (attrs) => {
    const q = attr("rotate-vector", attrs, "q") as Quat;
    const p = attr("rotate-vector", attrs, "p") as Vec3;
    // q = 0 parses as a quaternion but has no inverse: a lesson that writes it should not build.
    const problem = rotateVectorQuatProblem(q) ?? rotateVectorVectorProblem(p);
    if (problem !== undefined) throw new RangeError(`<rotate-vector>: ${problem}`);
    return rotateVectorTex(rotateVectorState(q, p), 0);
  },
  // From the texts, not only the values: q written exactly (√2/2) is typeset exactly.
  "compose-order": (attrs) => {
    const spec = WIDGETS["compose-order"].attributes;
    const frame = String(attr("compose-order", attrs, "frame"));
    return composeOrderTex(
      composeOrderState(
        attrs.get("q1") ?? spec.q1.default,
        attrs.get("q2") ?? spec.q2.default,
        frame === "body" ? "body" : "world",
        attr("compose-order", attrs, "s") as number,
      ),
    );
  },
  "convention-table": (attrs) =>
    conventionTableTex({
      yaw: attr("convention-table", attrs, "yaw") as number,
      pitch: attr("convention-table", attrs, "pitch") as number,
      roll: attr("convention-table", attrs, "roll") as number,
    }),
  "complex-plane": (attrs) => {
    const point = (key: string) => {
      const v = attr("complex-plane", attrs, key) as Vec3;
      return complex(v.x, v.y);
    };
    const mode = String(attr("complex-plane", attrs, "mode"));
    if (!isMode(mode)) throw new Error(`unknown mode ${mode}`);
    return readoutTex({
      z: point("z"),
      w: point("w"),
      theta: attr("complex-plane", attrs, "theta") as number,
      snap: attr("complex-plane", attrs, "snap") === true,
      mode,
    });
  },
  "quat-calculator": (attrs) => {
    const op = String(attr("quat-calculator", attrs, "op"));
    if (!isOp(op)) throw new Error(`unknown op ${op}`);
    const text = (key: "p" | "q"): string =>
      attrs.get(key) ?? WIDGETS["quat-calculator"].attributes[key].default;
    // As the widget does: exact results when both operands were written exactly.
    return readout(
      attr("quat-calculator", attrs, "p") as Quat,
      attr("quat-calculator", attrs, "q") as Quat,
      op,
      exactOperands(text("p"), text("q")),
    ).tex;
  },
};

/** How a hint's TeX is set: prose with $…$ inline (rotation, interp), or one display formula (Exercise 1). */
export interface HintsTex {
  readonly mode: "prose" | "display";
  readonly steps: readonly string[];
}

function seedOf(name: WidgetName, attrs: Attrs): number {
  return Math.floor(attr(name, attrs, "variant") as number);
}

/**
 * The hints of a checked exercise's starting problem, typeset at build time: the build puts
 * them in the page (`.widget-prerendered-hints`, each with its TeX in data-tex), and the
 * widget adopts a step whose TeX still matches, so the lesson's own hints need no KaTeX script.
 */
export const PRERENDER_HINTS: Partial<Record<WidgetName, (attrs: Attrs) => HintsTex>> = {
  "exercise-rotation": (attrs) => {
    const kind = rotationKind(attrs);
    const seed = seedOf("exercise-rotation", attrs);
    const p = seed === 0 ? LESSON_PROBLEMS[kind] : rotationVariant(kind, seed, rotationDistinct);
    return { mode: "prose", steps: rotationSteps(p).map((step) => step.tex) };
  },
  "exercise-interp": (attrs) => {
    const kind = interpKind(attrs);
    return {
      mode: "prose",
      steps: interpHints(interpProblem(kind, seedOf("exercise-interp", attrs))).map((step) => step.tex),
    };
  },
  // As the widget builds its problem: exact when q1 and q2 are written exactly.
  "exercise-product": (attrs) => {
    const seed = seedOf("exercise-product", attrs);
    const spec = WIDGETS["exercise-product"].attributes;
    const text = (key: "q1" | "q2"): string => attrs.get(key) ?? spec[key].default;
    let problem;
    if (seed !== 0) problem = productVariant(seed);
    else {
      const q1 = attr("exercise-product", attrs, "q1") as Quat;
      const q2 = attr("exercise-product", attrs, "q2") as Quat;
      const e1 = parseQuatExact(text("q1"));
      const e2 = parseQuatExact(text("q2"));
      problem = e1 && e2 ? { q1, q2, exact: { q1: e1, q2: e2 } } : withExact({ q1, q2 });
    }
    return { mode: "display", steps: solve(problem).steps.map((step) => step.tex) };
  },
};

function rotationKind(attrs: Attrs): RotationKind {
  const k = String(attr("exercise-rotation", attrs, "kind"));
  return (ROTATION_KINDS as readonly string[]).includes(k) ? (k as RotationKind) : "complex-rotate";
}

function interpKind(attrs: Attrs): InterpKind {
  const k = String(attr("exercise-interp", attrs, "kind"));
  return (INTERP_KINDS as readonly string[]).includes(k) ? (k as InterpKind) : "shortest-arc";
}

/**
 * A widget's description for its attributes, where the schema's fits only some: an exercise
 * of several kinds says what its own kind asks (lesson 6's gimbal exercise spoke of all four),
 * and Exercise 1 does not name the lesson's pair, which a variant replaces. The build puts it
 * in the fallback, which the widget then reads as its description (as the widget itself does
 * for each new problem: kit/summaries/exercise-*.ts).
 */
export const PRERENDER_DESCRIPTION: Partial<Record<WidgetName, (attrs: Attrs) => string>> = {
  "exercise-rotation": (attrs) => exerciseRotationPurpose(rotationKind(attrs)),
  "exercise-interp": (attrs) => exerciseInterpPurpose(interpKind(attrs)),
  "exercise-product": () => EXERCISE_PRODUCT_PURPOSE,
};

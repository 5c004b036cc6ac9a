/**
 * Every widget a lesson may place, with the attributes it accepts: the one list that the
 * build checks lesson Markdown against, that embed.html checks ?widget= against, and that
 * widgets read their starting state and URL state through. Pure data and parsing, no DOM,
 * so that the build (Node) and the pages share it.
 *
 * One value format everywhere, in attributes and URLs alike: quaternions as parseQuat's
 * text (w first), vectors as x,y,z, angles in degrees, booleans as true/false (or, in an
 * attribute, present/absent).
 */
import { parseNumber, parseQuat, parseVec3 } from "../math/parse";
import type { Quat } from "../math/quat";
import type { Vec3 } from "../math/vec3";

export type AttrSpec =
  | {
      readonly type: "quat";
      readonly default: string;
      readonly doc: string;
      /**
       * What the convention switch changes in it: a rotation of the 3D views follows its
       * component order and its axes (the default); a quaternion of the algebra only its order.
       */
      readonly space?: "algebra";
    }
  | {
      readonly type: "vec3";
      readonly default: string;
      readonly doc: string;
      readonly nonZero?: boolean;
      /**
       * A point of the complex plane (re, im, 0) is in no 3D frame: no convention changes it. A
       * rotation's axis is an axial vector, which a mirror (Unity's axes) also flips.
       */
      readonly space?: "plane" | "axial";
    }
  | {
      readonly type: "angle" | "number";
      readonly default: string;
      readonly doc: string;
      readonly min?: number;
      readonly max?: number;
    }
  | { readonly type: "boolean"; readonly default: "true" | "false"; readonly doc: string }
  | {
      readonly type: "enum";
      readonly values: readonly string[];
      readonly default: string;
      readonly doc: string;
    };

export interface WidgetSpec {
  /** Shown as the widget's heading and in embed.html's list. */
  readonly title: string;
  /** What the widget shows, in words: the text a reader gets before (or without) the script. */
  readonly description: string;
  /** Draws with WebGL (three.js): the page then loads three.js, and needs a WebGL fallback. */
  readonly needs3d: boolean;
  readonly attributes: Readonly<Record<string, AttrSpec>>;
}

const angle = (
  def: number,
  doc: string,
  min = -360,
  max = 360,
): {
  readonly type: "angle";
  readonly default: string;
  readonly doc: string;
  readonly min: number;
  readonly max: number;
} => ({
  type: "angle",
  default: String(def),
  doc,
  min,
  max,
});

const quat = (
  def: string,
  doc: string,
  space?: "algebra",
): { readonly type: "quat"; readonly default: string; readonly doc: string; readonly space?: "algebra" } => ({
  type: "quat",
  default: def,
  doc,
  ...(space ? { space } : {}),
});

const vec = (
  def: string,
  doc: string,
  space?: "plane" | "axial",
): {
  readonly type: "vec3";
  readonly default: string;
  readonly doc: string;
  readonly space?: "plane" | "axial";
} => ({
  type: "vec3",
  default: def,
  doc,
  ...(space ? { space } : {}),
});

/** An exercise's "New numbers" seed: 0 is the lesson's own problem. */
const seed = (
  doc: string,
): {
  readonly type: "number";
  readonly default: "0";
  readonly doc: string;
  readonly min: 0;
  readonly max: 9999;
} => ({ type: "number", default: "0", doc, min: 0, max: 9999 });

export const WIDGETS = {
  "complex-plane": {
    title: "The complex plane",
    description:
      "Two complex numbers z and w that you can drag, with their sum, their product and the conjugate of z drawn live, and a shape turned by e^(iθ).",
    needs3d: false,
    attributes: {
      z: vec("1,0.5,0", "z as re,im,0 — the third component is ignored", "plane"),
      w: vec("0.6,0.8,0", "w as re,im,0", "plane"),
      theta: angle(30, "the angle θ of e^(iθ) that turns the shape, in degrees"),
      snap: { type: "boolean", default: "false", doc: "snap to the unit circle and to round angles" },
      mode: {
        type: "enum",
        values: ["product", "euler", "rotate", "scale"],
        default: "product",
        doc: "what the plane shows: z and w with zw, z + w and z* (product); e^(iθ) tracing the circle (euler); the shape times e^(iθ) (rotate); the shape times z (scale)",
      },
    },
  },
  "hamilton-table": {
    title: "Hamilton's multiplication table",
    description:
      "The products of 1, i, j and k, row times column, with the cyclic rule ij = k, jk = i, ki = j.",
    needs3d: false,
    attributes: {
      row: { type: "enum", values: ["1", "i", "j", "k"], default: "i", doc: "the highlighted row" },
      col: { type: "enum", values: ["1", "i", "j", "k"], default: "j", doc: "the highlighted column" },
    },
  },
  "quat-calculator": {
    title: "Quaternion calculator",
    description:
      "Type two quaternions p and q and see p + q, pq, qp, the conjugate, the norm and the inverse.",
    needs3d: false,
    attributes: {
      p: quat("(√2/2, 0, 0, √2/2)", "the first operand, w first", "algebra"),
      q: quat("(√2/2, 0, √2/2, 0)", "the second operand, w first", "algebra"),
      op: {
        type: "enum",
        values: ["add", "mul", "conj", "norm", "inverse"],
        default: "mul",
        doc: "the operation shown first",
      },
    },
  },
  "exercise-product": {
    title: "Exercise 1: q1 q2 and q2 q1",
    description:
      "Compute q1q2 and q2q1 for q1 = (√2/2, 0, 0, √2/2) and q2 = (√2/2, 0, √2/2, 0), then check your answers.",
    needs3d: false,
    attributes: {
      q1: quat("(√2/2, 0, 0, √2/2)", "q1, w first", "algebra"),
      q2: quat("(√2/2, 0, √2/2, 0)", "q2, w first", "algebra"),
      variant: seed('0: the pair q1, q2 above; 1 to 9999: the seed of a new pair drawn by "Try another"'),
      a1: quat("0", "the answer typed for q1q2 (0: none yet)", "algebra"),
      a2: quat("0", "the answer typed for q2q1 (0: none yet)", "algebra"),
    },
  },
  "exercise-rotation": {
    title: "Exercise: a rotation, checked",
    description:
      "A checked exercise: rotate a point by multiplying by a unit complex number (lesson 1), build the unit quaternion of an axis and an angle (lesson 3), say where a composition of two rotations sends a vector (lesson 4), or compute a cross product (the review in lesson 2). Type the answer, check it, and get a hint for each common mistake.",
    needs3d: false,
    attributes: {
      kind: {
        type: "enum",
        values: ["complex-rotate", "axis-angle", "compose", "cross"],
        default: "complex-rotate",
        doc: "the exercise: rotate z = a + bi by θ (complex-rotate); the quaternion of θ about an axis (axis-angle); where q2q1 sends p (compose); the cross product a × b (cross)",
      },
      variant: seed(
        '0: the lesson\'s own numbers; 1 to 9999: the seed of new numbers drawn by "New numbers"',
      ),
      answer: quat(
        "0",
        "the answer typed for complex-rotate (a + bi) or axis-angle (q, w first), checked on load (0: none yet)",
      ),
      vector: vec("0,0,0", "the answer typed for compose or cross, x,y,z, checked on load (0,0,0: none yet)"),
    },
  },
  "exercise-interp": {
    title: "Exercise: from two vectors to averages, checked",
    description:
      "A checked exercise: the shortest-arc quaternion from a to b (lesson 5), whether a yaw, pitch and roll are in gimbal lock and what is left (lesson 6), the short way and slerp's point at t (lesson 7), or the mean of three rotations given with mixed signs (lesson 8). Type the answer, check it, and get a hint for each common mistake.",
    needs3d: false,
    attributes: {
      kind: {
        type: "enum",
        values: ["shortest-arc", "gimbal", "short-way", "average"],
        default: "shortest-arc",
        doc: "the exercise: the quaternion turning a onto b (shortest-arc); locked or not, and the angle left (gimbal); the end slerp heads for and its point at t (short-way); the mean of three rotations (average)",
      },
      variant: seed(
        '0: the lesson\'s own numbers; 1 to 9999: the seed of new numbers drawn by "New numbers"',
      ),
      a1: quat(
        "0",
        "the quaternion typed: q (shortest-arc), the end slerp heads for (short-way), the mean (average); checked on load (0: none yet)",
      ),
      a2: quat("0", "short-way: the point at t typed, checked on load (0: none yet)"),
      locked: {
        type: "enum",
        values: ["unanswered", "yes", "no"],
        default: "unanswered",
        doc: "gimbal: the answer to “is it locked?”",
      },
      combination: {
        type: "enum",
        values: ["unanswered", "difference", "sum"],
        default: "unanswered",
        doc: "gimbal, when locked: the combination chosen, yaw − roll (difference) or yaw + roll (sum)",
      },
      deg: {
        type: "number",
        default: "0",
        doc: "gimbal: the angle typed in degrees, the combination's value or the distance to the lock (0: none yet; never the answer)",
        min: -3600,
        max: 3600,
      },
    },
  },
  "axis-angle": {
    title: "Axis and angle",
    description:
      "A rotation quaternion built from an axis and an angle, (cos θ/2, sin θ/2 · axis), applied to a model.",
    needs3d: true,
    attributes: {
      axis: {
        type: "vec3",
        default: "0,0,1",
        doc: "the rotation axis (normalized for you)",
        nonZero: true,
        space: "axial",
      },
      angle: angle(90, "the rotation angle θ, in degrees", -720, 720),
      sweep: {
        type: "boolean",
        default: "false",
        doc: "adds the double-cover demo: a 0→720° turn, with w = cos θ/2 plotted against θ",
      },
    },
  },
  "rotate-vector": {
    title: "Rotating a vector: p′ = q p q⁻¹",
    description: "A vector p turned by a quaternion q, step by step through the product q p q⁻¹.",
    needs3d: true,
    attributes: {
      q: quat("(√2/2, 0, 0, √2/2)", "the rotation, w first"),
      p: vec("1,0,0", "the vector to turn"),
    },
  },
  "compose-order": {
    title: "Composition order",
    description:
      "Two rotations applied one after the other, in both orders: q2 q1 first applies q1, then q2.",
    needs3d: true,
    attributes: {
      q1: quat("(√2/2, 0, 0, √2/2)", "the first rotation, w first"),
      q2: quat("(√2/2, 0, √2/2, 0)", "the second rotation, w first"),
      frame: {
        type: "enum",
        values: ["world", "body"],
        default: "world",
        doc: "how each product is read: two turns about the world axes, right factor first (world), or left factor first, then the right one about the plane's own axes (body)",
      },
      s: {
        type: "number",
        default: "2",
        doc: "how far the two turns have gone: 0 none, 1 the first done, 2 both (the whole product)",
        min: 0,
        max: 2,
      },
    },
  },
  "shortest-arc": {
    title: "The shortest arc between two vectors",
    description: "The unit quaternion that turns the direction of a onto that of b by the shortest arc.",
    needs3d: true,
    attributes: {
      a: { type: "vec3", default: "1,0,0", doc: "the start direction", nonZero: true },
      b: { type: "vec3", default: "0,1,0", doc: "the target direction", nonZero: true },
      plane: {
        type: "boolean",
        default: "false",
        doc: "also show the aeroplane turned by q, its nose from the direction of a to that of b",
      },
    },
  },
  "gimbal-lock": {
    title: "Gimbal lock",
    description:
      "Three nested gimbals (yaw about Y outermost, then pitch about X, then roll about Z). At pitch ±90° two rings line up and a degree of freedom is lost.",
    needs3d: true,
    attributes: {
      yaw: angle(0, "yaw about Y, in degrees"),
      pitch: angle(0, "pitch about X, in degrees"),
      roll: angle(0, "roll about Z, in degrees"),
      mode: {
        type: "enum",
        values: ["euler", "quaternion"],
        default: "euler",
        doc: "what drives the plane: the three sliders (euler), or a quaternion turned by dragging the plane, the sliders following toEuler (quaternion)",
      },
      compare: {
        type: "boolean",
        default: "false",
        doc: "open the panel that plays Euler-angle interpolation and slerp side by side",
      },
      path: {
        type: "enum",
        values: ["pole", "over", "far"],
        default: "pole",
        doc: "the two orientations compared: round the pole near the lock (pole), over the top through it (over), far from it (far)",
      },
      t: {
        type: "number",
        default: "0.5",
        doc: "the interpolation parameter of the comparison",
        min: 0,
        max: 1,
      },
    },
  },
  "slerp-sphere": {
    title: "lerp, slerp and fast slerp on the sphere",
    description: "The paths of lerp, slerp and fast slerp between two orientations, side by side, with t.",
    needs3d: true,
    attributes: {
      p: quat("1,0,0,0", "the start orientation, w first"),
      q: quat("(√2/2, √2/2, 0, 0)", "the end orientation, w first"),
      t: { type: "number", default: "0.5", doc: "the interpolation parameter", min: 0, max: 1 },
      shortest: { type: "boolean", default: "true", doc: "take the short way (negate q when p·q < 0)" },
      view: {
        type: "enum",
        values: ["side", "overlay"],
        default: "side",
        doc: "the four 3D paths as four small views side by side (side), or in one view, each in its own colour (overlay)",
      },
      rotate: {
        type: "enum",
        values: ["inverse", "conjugate"],
        default: "inverse",
        doc: "how the views turn the vector: by q v q⁻¹ (inverse), where lerp's shorter quaternion still rotates exactly; or by the slides' q v q* (conjugate), which also scales by |q|²",
      },
    },
  },
  "rotation-average": {
    title: "Averaging rotations",
    description:
      "Six orientations you can turn with the arcball, and their mean two ways: Markley's (the top eigenvector of the sum of q qᵀ, blind to the sign of each q) and the naive normalized average of the components, which breaks when some members are stored as −q.",
    needs3d: true,
    attributes: {
      preset: {
        type: "enum",
        values: ["tight", "wide", "straddle"],
        default: "tight",
        doc: "the starting cluster: six orientations within 10° of one (tight), up to 60° apart (wide), or the tight one with members 2, 4 and 6 stored as −q (straddle)",
      },
      q1: quat("0", "member 1, w first, as stored (its sign kept); 0: the preset's member 1"),
      q2: quat("0", "member 2, w first, as stored (its sign kept); 0: the preset's member 2"),
      q3: quat("0", "member 3, w first, as stored (its sign kept); 0: the preset's member 3"),
      q4: quat("0", "member 4, w first, as stored (its sign kept); 0: the preset's member 4"),
      q5: quat("0", "member 5, w first, as stored (its sign kept); 0: the preset's member 5"),
      q6: quat("0", "member 6, w first, as stored (its sign kept); 0: the preset's member 6"),
    },
  },
  "fk-chain": {
    title: "Forward kinematics of a chain of joints",
    description:
      "A chain of three links, each joint a quaternion turning about its own axis: the orientation of link k is q1 q2 … qk, its tip the sum of the rotated link offsets.",
    needs3d: true,
    attributes: {
      j1: angle(30, "joint 1, about the vertical axis (Y) at the base, in degrees", -180, 180),
      j2: angle(40, "joint 2, about its own X axis, in degrees", -180, 180),
      j3: angle(-60, "joint 3, about its own X axis, in degrees", -180, 180),
    },
  },
  "ik-ccd": {
    title: "Inverse kinematics by cyclic coordinate descent (CCD)",
    description:
      "A three-link arm reaching for a target: each CCD iteration turns one joint, last to first, by the shortest arc that points the end of the arm at the target.",
    needs3d: true,
    attributes: {
      target: vec("1.2,1.6,0.8", "the target the arm reaches for, x,y,z (the base is at 0,0,0)"),
      steps: {
        type: "number",
        default: "0",
        doc: "how many CCD iterations have run from the starting pose (each turns one joint)",
        min: 0,
        max: 300,
      },
    },
  },
  "convention-table": {
    title: "One rotation in every convention",
    description:
      "One rotation, set as this course's yaw, pitch and roll, written in the conventions of this course, three.js, Unity, Blender and ROS side by side (each quaternion in its own component order and axes, each set of Euler angles in its own order), with the three classic mistakes shown as aeroplanes: x, y, z, w read as w, x, y, z; a right-handed quaternion used in Unity; the wrong Euler order.",
    needs3d: true,
    attributes: {
      yaw: angle(60, "yaw about Y, in degrees (this course's convention)", -180, 180),
      pitch: angle(30, "pitch about X, in degrees", -180, 180),
      roll: angle(45, "roll about Z, in degrees", -180, 180),
    },
  },
} as const satisfies Readonly<Record<string, WidgetSpec>>;

export type WidgetName = keyof typeof WIDGETS;

export function isWidgetName(name: string): name is WidgetName {
  return Object.hasOwn(WIDGETS, name);
}

export type AttrValue = Quat | Vec3 | number | boolean | string;

/** The value an attribute of this spec holds once read: an enum holds one of its own values. */
export type ValueOf<S> = S extends { readonly type: "quat" }
  ? Quat
  : S extends { readonly type: "vec3" }
    ? Vec3
    : S extends { readonly type: "angle" | "number" }
      ? number
      : S extends { readonly type: "boolean" }
        ? boolean
        : S extends { readonly type: "enum"; readonly values: readonly (infer E)[] }
          ? E
          : never;

type AttributesOf<N extends WidgetName> = (typeof WIDGETS)[N]["attributes"];

/** A widget's whole state, one typed field per attribute of its schema entry. */
export type WidgetState<N extends WidgetName> = {
  readonly [K in keyof AttributesOf<N> & string]: ValueOf<AttributesOf<N>[K]>;
};

/** The names of a widget's attributes: a misspelt one does not compile. */
export type StateName<N extends WidgetName> = keyof WidgetState<N> & string;

/**
 * Reads one attribute or URL value by its spec. Throws an Error whose message says what is
 * wrong, in words a lesson author or a student can act on; never returns a non-finite number.
 * Angles are returned in degrees, as written: widgets convert to radians for the math.
 */
export function parseAttr(spec: AttrSpec, text: string): AttrValue {
  switch (spec.type) {
    case "quat":
      return parseQuat(text);
    case "vec3": {
      const v = parseVec3(text);
      if (spec.nonZero === true && v.x === 0 && v.y === 0 && v.z === 0) {
        throw new RangeError("the zero vector has no direction: give a non-zero vector");
      }
      return v;
    }
    case "angle":
    case "number": {
      // "90°" (or "90º") would be read as radians by parseNumber: an angle here is degrees already.
      if (spec.type === "angle" && /°|º|deg/u.test(text)) text = text.replace(/°|º|deg/gu, "");
      const n = parseNumber(text);
      const min = spec.min ?? -Infinity;
      const max = spec.max ?? Infinity;
      if (n < min || n > max) throw new RangeError(`${n} is outside ${min}…${max}`);
      return n;
    }
    case "boolean":
      if (text === "" || text === "true") return true;
      if (text === "false") return false;
      throw new SyntaxError(`"${text.slice(0, 40)}" is not true or false`);
    case "enum":
      if (spec.values.includes(text)) return text;
      throw new SyntaxError(`"${text.slice(0, 40)}" is not one of ${spec.values.join(", ")}`);
  }
}

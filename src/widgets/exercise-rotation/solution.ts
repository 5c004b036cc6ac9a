/**
 * What the rotation exercises say to the student: the question, the feedback on an answer
 * (one hint per recognised mistake), the hints one step at a time and the worked solution.
 * Pure. Values are shown exactly (src/math/exact.ts: √2/2, not 0.7071) because every
 * problem has round numbers; a test checks each exact value against the checker's doubles.
 */
import type { Exact, ExactQuat } from "../../math/exact";
import { E0, eNeg, eQuat, eToTex, eToText, eqToTex, eqToText, rational } from "../../math/exact";
import { coarseText } from "../../math/answer";
import { inOrder, orderWords, showAngle, showSurd } from "../kit/format";
import {
  cosOf,
  exactAxisAngle,
  exactComplexAnswer,
  exactComposite,
  exactTurn,
  sinOf,
  unitAxis,
} from "./exact";
import type { Mistake, Verdict } from "./checker";
import { rightAnswer, rotationOf, turnQuat } from "./checker";
import type { AxisAngleProblem, ComplexRotate, Compose, Cross, Problem, Turn } from "./problems";
import { rotate } from "../../math/quat";
import { cross, dot } from "../../math/vec3";

/**
 * Whether the active component order writes w last (three.js, Unity, ROS): then a quaternion is
 * typed and shown (x, y, z, w), and its formula (sin(θ/2) · r̂, cos(θ/2)). The problem itself
 * comes already in the convention's axes (problems.ts, problemIn).
 */
function wLast(): boolean {
  return inOrder({ w: 0, x: 1, y: 1, z: 1 })[0] !== 0;
}

/** "w first" or "w last": where the order puts the real part. */
function wPlace(): string {
  return wLast() ? "w last" : "w first";
}

/** The formula (cos(θ/2), sin(θ/2) · r̂) in the component order: `scalar` and `vector` as written. */
function pair(scalar: string, vector: string): string {
  return wLast() ? `(${vector}, ${scalar})` : `(${scalar}, ${vector})`;
}

function pairTex(scalar: string, vector: string): string {
  return wLast() ? `\\left(${vector},\\ ${scalar}\\right)` : `\\left(${scalar},\\ ${vector}\\right)`;
}

function complexText(re: Exact, im: Exact): string {
  return eqToText(eQuat(re, im, E0, E0));
}

function tuple(parts: readonly Exact[]): string {
  return `(${parts.map(eToText).join(", ")})`;
}

function qTuple(q: ExactQuat): string {
  return tuple(inOrder(q));
}

/** "1 + 2i", "−3 − i": the given point, from its integer parts. */
export function givenComplex(p: ComplexRotate): string {
  return complexText(rational(p.re), rational(p.im));
}

export function showVec(v: { readonly x: number; readonly y: number; readonly z: number }): string {
  return `(${[v.x, v.y, v.z].map((c) => showSurd(c).text).join(", ")})`;
}

/** The right answer as the student could type it. */
export function answerText(p: Problem): string {
  switch (p.kind) {
    case "complex-rotate": {
      const { re, im } = exactComplexAnswer(p);
      return complexText(re, im);
    }
    case "axis-angle":
      return qTuple(exactAxisAngle(p));
    case "compose":
    case "cross": {
      const [x, y, z] = rightAnswer(p) as [number, number, number];
      return showVec({ x, y, z });
    }
  }
}

function axisText(v: { readonly x: number; readonly y: number; readonly z: number }): string {
  return showVec(v);
}

function turnText(t: Turn): string {
  return `${showAngle(t.degrees)} about the ${t.axis} axis`;
}

/* ---------------------------------------------------------------- the question */

/** A tuple's spaces made non-breaking, so that "(1, 1, 0)" never wraps inside the question. */
function unbroken(text: string): string {
  return text.replace(/\(([^()]*)\)/gu, (m) => m.replace(/ /gu, "\u00a0"));
}

export function question(p: Problem): string {
  return unbroken(questionText(p));
}

function questionText(p: Problem): string {
  switch (p.kind) {
    case "complex-rotate":
      return `Rotate the point z = ${givenComplex(p)} by θ = ${showAngle(p.degrees)} about 0. Type the result as a complex number a + bi.`;
    case "axis-angle":
      return `Build the unit quaternion q for a rotation by θ = ${showAngle(p.degrees)} about the axis r = ${axisText(p.axis)}. Type q = ${orderWords()}, ${wPlace()}, or w + xi + yj + zk.`;
    case "compose":
      return `q1 is the rotation by ${turnText(p.q1)}, q2 the rotation by ${turnText(p.q2)}. Where does the composite q2q1 send p = ${showVec(p.p)}? Type the vector (x, y, z).`;
    case "cross":
      return `a = ${showVec(p.a)} and b = ${showVec(p.b)}. Compute the cross product a × b. Type the vector (x, y, z).`;
  }
}

/** The placeholder of the answer field: the form, never a value; a quaternion's in the active order. */
const PLACEHOLDERS: Readonly<Record<Problem["kind"], string>> = {
  "complex-rotate": "a + bi, e.g. √3/2 + 1/2 i",
  "axis-angle": "(w, x, y, z) or w + xi + yj + zk",
  compose: "(x, y, z)",
  cross: "(x, y, z)",
};

export function placeholder(p: Problem): string {
  return PLACEHOLDERS[p.kind].replace("(w, x, y, z)", orderWords());
}

const ANSWER_LABELS: Readonly<Record<Problem["kind"], string>> = {
  "complex-rotate": "z′ =",
  "axis-angle": "q =",
  compose: "p′ =",
  cross: "a × b =",
};

export function answerLabel(p: Problem): string {
  return ANSWER_LABELS[p.kind];
}

/* ---------------------------------------------------------------- feedback */

const PART_NAMES: Readonly<Record<Problem["kind"], readonly string[]>> = {
  "complex-rotate": ["real part", "imaginary part"],
  "axis-angle": ["w (the real part)", "x (the i part)", "y (the j part)", "z (the k part)"],
  compose: ["x component", "y component", "z component"],
  cross: ["x component", "y component", "z component"],
};

function fixed(v: number): string {
  return showSurd(Number(v.toFixed(3))).text;
}

/** The feedback on one answer, in words: right, or which mistake it looks like and what to do. */
/**
 * `leftHanded`: the problem is posed in a left-handed frame (Unity's axes), where the same
 * formula turns a positive angle clockwise seen from the axis's tip, by the left hand's rule.
 */
export function feedback(p: Problem, v: Verdict, leftHanded = false): string {
  switch (v.kind) {
    case "empty":
      return "Type your answer first.";
    case "syntax":
      return `I cannot read this: ${v.message}.`;
    case "correct":
      return p.kind === "axis-angle"
        ? `Right: q = ${answerText(p)}. Its length is 1, as a rotation quaternion's must be.`
        : `Right: ${answerLabel(p)} ${answerText(p)}.`;
    case "coarse":
      return coarseText(v);
    case "negated":
      return `Right, with a note: this is −q, and −q is the same rotation as q = ${answerText(p)} (lesson 3, "q and −q"): both count.`;
    case "scaled":
      return `The direction is right but the length is not: your vector is ${fixed(v.factor)} times as long as the answer. A rotation keeps lengths; q p q* with a non-unit q scales by |q|². Build each q as ${pair("cos(θ/2)", "sin(θ/2) · axis")}, which has length 1.`;
    case "length":
      return lengthFeedback(p, v.length, v.expected);
    case "wrong":
      return `The ${PART_NAMES[p.kind][v.component] ?? "answer"} is wrong. The hints below go through it step by step.`;
    case "mistake":
      return mistakeFeedback(p, v.mistake, leftHanded);
  }
}

function lengthFeedback(p: Problem, got: number, expected: number): string {
  switch (p.kind) {
    case "complex-rotate":
      return `Your answer has modulus ${fixed(got)}, but z has modulus ${fixed(expected)}: a rotation keeps the distance from 0. Multiply z by e^(iθ), whose modulus is 1.`;
    case "axis-angle":
      return `Your q has length ${fixed(got)}: a rotation quaternion has length 1. Check cos²(θ/2) + sin²(θ/2)|r̂|² = 1 — is the axis normalized?`;
    case "compose":
      return `Your vector has length ${fixed(got)}, but p has length ${fixed(expected)}: a rotation keeps lengths.`;
    case "cross":
      return `Your vector has length ${fixed(got)}, but |a × b| = |a| |b| sin θ = ${fixed(expected)}, the area of the parallelogram of a and b. Check each component: a × b = (a₂b₃ − a₃b₂, a₃b₁ − a₁b₃, a₁b₂ − a₂b₁).`;
  }
}

function mistakeFeedback(p: Problem, m: Mistake, leftHanded: boolean): string {
  switch (m) {
    case "wrong-way":
      return "This turns z the wrong way: by −θ, clockwise. A positive angle turns anticlockwise, so multiply by e^(iθ) = cos θ + i sin θ, not by its conjugate cos θ − i sin θ.";
    case "wrong-unit":
      return "This looks like cos and sin of θ taken in radians: θ is in degrees here. Switch the calculator to degrees, or use θ·π/180.";
    case "radians":
      return "This reads cos and sin in radians: cos(45) is the cosine of 45 radians. The angles here are in degrees: write cos(45°), with the degree sign, or use θ·π/180.";
    case "added":
      return "This is z + e^(iθ): adding moves the point, it does not turn it. A rotation is a multiplication, z·e^(iθ).";
    case "swapped-parts":
      return "The real and imaginary parts are swapped: the real part of (a + bi)(c + di) is ac − bd, the imaginary part ad + bc.";
    case "full-angle":
      return `This uses the full angle θ: ${pair("cos θ", "sin θ · r̂")}. A rotation quaternion uses half the angle, ${pair("cos(θ/2)", "sin(θ/2) · r̂")} — lesson 4 shows why.`;
    case "unnormalized":
      return p.kind === "axis-angle"
        ? `The axis was not normalized: r = ${axisText(p.axis)} has length ${eToText(unitAxis(p).length)}. Divide it by its length first, so that q has length 1.`
        : "The axis was not normalized.";
    case "xyzw":
      // The order mistake is the other order: w last typed where w comes first, or w first where it comes last.
      return wLast()
        ? "The components are in the order (w, x, y, z): in this convention w comes last, (x, y, z, w) = (sin(θ/2) · r̂, cos(θ/2)). Write w first only as a sum, w + xi + yj + zk."
        : "The components are in the order (x, y, z, w): here w comes first, as on the slides, (w, x, y, z) = (cos(θ/2), sin(θ/2) · r̂).";
    case "conjugate":
      return `This is the conjugate q*: the rotation by −θ, the opposite way. The vector part is +sin(θ/2) · r̂ for a rotation by +θ (${leftHanded ? "left hand, in these left-handed axes" : "right hand"}: thumb along r, fingers curl the positive way).`;
    case "order":
      return "This is where q1q2 sends p: the wrong order. q2q1 applies q1 first, then q2 — read the product from right to left.";
    case "no-inverse":
      return "This is the vector part of q p alone. The rotated vector is q p q*: without the q* on the right the result is not even a pure quaternion.";
    case "reversed":
      return "This is b × a = −(a × b): the factors are the other way round. Right hand: the fingers turn from a to b, the thumb points along a × b; swap a and b and it points the other way.";
    case "middle-sign":
      return "The y component has the wrong sign: it is a₃b₁ − a₁b₃, not a₁b₃ − a₃b₁. Each component follows the cycle x → y → z → x: the x component is a₂b₃ − a₃b₂, the y component a₃b₁ − a₁b₃, the z component a₁b₂ − a₂b₁.";
    case "componentwise":
      return "This multiplies the components pair by pair, (a₁b₁, a₂b₂, a₃b₃): those are the terms of the dot product a·b, which sums them to one number. The cross product pairs each component with the other two: (a₂b₃ − a₃b₂, a₃b₁ − a₁b₃, a₁b₂ − a₂b₁).";
    case "angle-sign":
      return `An angle has the wrong sign: this turns at least one of the two rotations the other way. A rotation by +θ about an axis is ${pair("cos(θ/2)", "+sin(θ/2) · axis")}, ${leftHanded ? "clockwise seen from the tip of the axis in these left-handed axes" : "counterclockwise seen from the tip of the axis"}.`;
  }
}

/* ---------------------------------------------------------------- hints */

export interface Step {
  readonly title: string;
  readonly text: string;
  /** The same as `text`, with its math between $…$ for KaTeX. */
  readonly tex: string;
}

export function steps(p: Problem): Step[] {
  switch (p.kind) {
    case "complex-rotate":
      return complexSteps(p);
    case "axis-angle":
      return axisAngleSteps(p);
    case "compose":
      return composeSteps(p);
    case "cross":
      return crossSteps(p);
  }
}

/* TeX of the shown values, the same values as the text forms above. */

function complexTex(re: Exact, im: Exact): string {
  return eqToTex(eQuat(re, im, E0, E0));
}

function tupleTex(parts: readonly Exact[]): string {
  return `\\left(${parts.map(eToTex).join(",\\ ")}\\right)`;
}

function qTupleTex(q: ExactQuat): string {
  return tupleTex(inOrder(q));
}

function vecTex(v: { readonly x: number; readonly y: number; readonly z: number }): string {
  return `\\left(${[v.x, v.y, v.z].map((c) => showSurd(c).tex).join(",\\ ")}\\right)`;
}

function degreesTex(d: number): string {
  return `${d < 0 ? "-" : ""}${Math.abs(d)}^\\circ`;
}

function turnTex(t: Turn): string {
  return `$${degreesTex(t.degrees)}$ about the $${t.axis}$ axis`;
}

function complexSteps(p: ComplexRotate): Step[] {
  const c = cosOf(p.degrees);
  const s = sinOf(p.degrees);
  const d = showAngle(p.degrees);
  const dt = degreesTex(p.degrees);
  const { re, im } = exactComplexAnswer(p);
  const approx = `${fixed(rightAnswer(p)[0] ?? 0)} + ${fixed(rightAnswer(p)[1] ?? 0)}i`.replace(
    /\+ −/gu,
    "− ",
  );
  return [
    {
      title: "Rotating is multiplying",
      text: `Turning by θ multiplies by the unit complex number e^(iθ) = cos θ + i sin θ. With θ = ${d} (degrees): cos ${d} = ${eToText(c)}, sin ${d} = ${eToText(s)}, so e^(iθ) = ${complexText(c, s)}.`,
      tex: `Turning by $\\theta$ multiplies by the unit complex number $e^{i\\theta} = \\cos\\theta + i\\sin\\theta$. With $\\theta = ${dt}$ (degrees): $\\cos ${dt} = ${eToTex(c)}$, $\\sin ${dt} = ${eToTex(s)}$, so $e^{i\\theta} = ${complexTex(c, s)}$.`,
    },
    {
      title: "Multiply out",
      text: `(a + bi)(c + di) = (ac − bd) + (ad + bc)i with a = ${p.re}, b = ${p.im}, c = ${eToText(c)}, d = ${eToText(s)}.`,
      tex: `$(a + bi)(c + di) = (ac - bd) + (ad + bc)i$ with $a = ${p.re}$, $b = ${p.im}$, $c = ${eToTex(c)}$, $d = ${eToTex(s)}$.`,
    },
    {
      title: "Worked solution",
      text: `z·e^(iθ) = (${givenComplex(p)})(${complexText(c, s)}) = ${complexText(re, im)} ≈ ${approx}.`,
      tex: `$z\\,e^{i\\theta} = \\left(${complexTex(rational(p.re), rational(p.im))}\\right)\\left(${complexTex(c, s)}\\right) = ${complexTex(re, im)} \\approx ${approx.replace(/−/gu, "-")}$.`,
    },
  ];
}

/** "√2", "√4 = 2", "√8 = 2√2": the root, and its simpler form when there is one. */
function lengthText(lengthSq: number, length: Exact): string {
  const simple = eToText(length);
  return simple === `√${lengthSq}` ? simple : `√${lengthSq} = ${simple}`;
}

function lengthTex(lengthSq: number, length: Exact): string {
  const simple = eToTex(length);
  return simple === `\\sqrt{${lengthSq}}` ? simple : `\\sqrt{${lengthSq}} = ${simple}`;
}

function axisAngleSteps(p: AxisAngleProblem): Step[] {
  const { lengthSq, length, unit } = unitAxis(p);
  const half = p.degrees / 2;
  const q = exactAxisAngle(p);
  const minus = eQuat(eNeg(q.w), eNeg(q.x), eNeg(q.y), eNeg(q.z));
  const normalize =
    lengthSq === 1
      ? `The axis r = ${axisText(p.axis)} already has length 1: r̂ = r.`
      : `Normalize the axis: |r| = ${lengthText(lengthSq, length)}, so r̂ = r/|r| = ${tuple(unit)}.`;
  const normalizeTex =
    lengthSq === 1
      ? `The axis $r = ${vecTex(p.axis)}$ already has length 1: $\\hat r = r$.`
      : `Normalize the axis: $|r| = ${lengthTex(lengthSq, length)}$, so $\\hat r = r/|r| = ${tupleTex(unit)}$.`;
  const h = showAngle(half);
  const ht = degreesTex(half);
  return [
    { title: "The unit axis", text: normalize, tex: normalizeTex },
    {
      title: "Half the angle",
      text: `q = ${pair("cos(θ/2)", "sin(θ/2) · r̂")} with θ/2 = ${h}: cos ${h} = ${eToText(cosOf(half))}, sin ${h} = ${eToText(sinOf(half))}.`,
      tex: `$q = ${pairTex("\\cos\\tfrac{\\theta}{2}", "\\sin\\tfrac{\\theta}{2}\\,\\hat r")}$ with $\\tfrac{\\theta}{2} = ${ht}$: $\\cos ${ht} = ${eToTex(cosOf(half))}$, $\\sin ${ht} = ${eToTex(sinOf(half))}$.`,
    },
    {
      title: "Worked solution",
      text: `q = ${qTuple(q)}, ${wPlace()}. −q = ${qTuple(minus)} is the same rotation and counts too.`,
      tex: `$q = ${qTupleTex(q)}$, $w$ ${wLast() ? "last" : "first"}. $-q = ${qTupleTex(minus)}$ is the same rotation and counts too.`,
    },
  ];
}

function composeSteps(p: Compose): Step[] {
  const q1 = exactTurn(p.q1);
  const q2 = exactTurn(p.q2);
  const after1 = rotate(turnQuat(p.q1), p.p);
  const after2 = rotate(rotationOf(p), p.p);
  return [
    {
      title: "The two quaternions",
      text: `q = ${pair("cos(θ/2)", "sin(θ/2) · axis")}: q1 = ${qTuple(q1)} (${turnText(p.q1)}), q2 = ${qTuple(q2)} (${turnText(p.q2)}).`,
      tex: `$q = ${pairTex("\\cos\\tfrac{\\theta}{2}", "\\sin\\tfrac{\\theta}{2}\\cdot\\text{axis}")}$: $q_1 = ${qTupleTex(q1)}$ (${turnTex(p.q1)}), $q_2 = ${qTupleTex(q2)}$ (${turnTex(p.q2)}).`,
    },
    {
      title: "Right to left",
      text: `q2q1 applies q1 first: p′ = q2 (q1 p q1*) q2*. First q1 p q1* = ${showVec(after1)}.`,
      tex: `$q_2 q_1$ applies $q_1$ first: $p' = q_2\\,(q_1\\, p\\, q_1^*)\\, q_2^*$. First $q_1\\, p\\, q_1^* = ${vecTex(after1)}$.`,
    },
    {
      title: "Worked solution",
      text: `Then q2 turns ${showVec(after1)} to ${showVec(after2)}. In one step: q2q1 = ${qTuple(exactComposite(p))}, and (q2q1) p (q2q1)* = ${showVec(after2)}.`,
      tex: `Then $q_2$ turns $${vecTex(after1)}$ to $${vecTex(after2)}$. In one step: $q_2 q_1 = ${qTupleTex(exactComposite(p))}$, and $(q_2 q_1)\\, p\\, (q_2 q_1)^* = ${vecTex(after2)}$.`,
    },
  ];
}

function crossSteps(p: Cross): Step[] {
  const { a, b } = p;
  const c = cross(a, b);
  const d = dot(a, b);
  const lengths = `|a| = √${dot(a, a)}, |b| = √${dot(b, b)}`;
  const lengthsTex = `$|a| = \\sqrt{${dot(a, a)}}$, $|b| = \\sqrt{${dot(b, b)}}$`;
  const area = dot(a, a) * dot(b, b) - d * d;
  return [
    {
      title: "Component by component",
      text: `a × b = (a₂b₃ − a₃b₂, a₃b₁ − a₁b₃, a₁b₂ − a₂b₁), with a = ${showVec(a)} and b = ${showVec(b)}: each component is made of the other two, in the cycle x → y → z → x.`,
      tex: `$a \\times b = (a_2 b_3 - a_3 b_2,\\ a_3 b_1 - a_1 b_3,\\ a_1 b_2 - a_2 b_1)$, with $a = ${vecTex(a)}$ and $b = ${vecTex(b)}$: each component is made of the other two, in the cycle $x \\to y \\to z \\to x$.`,
    },
    {
      title: "Check it",
      text: `a × b is perpendicular to a and to b, so (a × b)·a = (a × b)·b = 0. Its length is |a| |b| sin θ: with a·b = ${d} = |a| |b| cos θ and ${lengths}, |a × b|² = |a|²|b|² − (a·b)² = ${area}. Its direction is the right hand's thumb, the fingers turning from a to b.`,
      tex: `$a \\times b$ is perpendicular to $a$ and to $b$, so $(a \\times b)\\cdot a = (a \\times b)\\cdot b = 0$. Its length is $|a|\\,|b| \\sin\\theta$: with $a \\cdot b = ${d} = |a|\\,|b| \\cos\\theta$ and ${lengthsTex}, $|a \\times b|^2 = |a|^2 |b|^2 - (a \\cdot b)^2 = ${area}$. Its direction is the right hand's thumb, the fingers turning from $a$ to $b$.`,
    },
    {
      title: "Worked solution",
      text: `a × b = (${a.y}·${paren(b.z)} − ${paren(a.z)}·${paren(b.y)}, ${a.z}·${paren(b.x)} − ${paren(a.x)}·${paren(b.z)}, ${a.x}·${paren(b.y)} − ${paren(a.y)}·${paren(b.x)}) = ${showVec(c)}, and b × a = −(a × b).`.replace(
        /-/gu,
        "−",
      ),
      tex: `$a \\times b = (${a.y}\\cdot${paren(b.z)} - ${paren(a.z)}\\cdot${paren(b.y)},\\ ${a.z}\\cdot${paren(b.x)} - ${paren(a.x)}\\cdot${paren(b.z)},\\ ${a.x}\\cdot${paren(b.y)} - ${paren(a.y)}\\cdot${paren(b.x)}) = ${vecTex(c)}$, and $b \\times a = -(a \\times b)$.`,
    },
  ];
}

/** A negative factor in brackets, as in 2·(−3). */
function paren(v: number): string {
  return v < 0 ? `(${v})` : String(v);
}

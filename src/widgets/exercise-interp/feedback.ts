/**
 * What <exercise-interp> says: the question, the message on each verdict (one hint per
 * recognised mistake) and the hints, the last being the worked solution. Messages are plain
 * text with Unicode math; each hint also has a TeX form ($…$ inline), typeset when shown. Pure.
 */
import { coarseText } from "../../math/answer";
import type { Quat } from "../../math/quat";
import { dot } from "../../math/quat";
import * as V from "../../math/vec3";
import type { Vec3 } from "../../math/vec3";
import { DEG_PER_RAD, inOrder, showRounded, texNumber } from "../kit/format";
import type { Verdict } from "./checker";
import type { Kind, Problem } from "./problems";
import { averageAnswer, gimbalAnswer, shortWayAnswer, shortestArcAnswer, unitPair } from "./problems";

export function showQuat(q: Quat): string {
  return `(${inOrder(q)
    .map((c) => showRounded(c).text)
    .join(", ")})`;
}

function showVec(v: Vec3): string {
  return `(${[v.x, v.y, v.z].map((c) => showRounded(c).text).join(", ")})`;
}

function deg(v: number): string {
  return `${showRounded(v, 1).text}°`;
}

const T_NAMES: Record<string, string> = { "0.25": "¼", "0.5": "½", "0.75": "¾" };

export function showT(t: number): string {
  return (
    T_NAMES[String(t)] ??
    (Math.abs(t - 1 / 3) < 1e-12 ? "⅓" : Math.abs(t - 2 / 3) < 1e-12 ? "⅔" : showRounded(t).text)
  );
}

/** The question, in one or two sentences. */
export function question(p: Problem): string {
  switch (p.kind) {
    case "shortest-arc":
      return `Give the unit quaternion that turns a = ${showVec(p.a)} onto the direction of b = ${showVec(p.b)} by the shortest arc.`;
    case "gimbal":
      return `Yaw ${deg(p.yaw)}, pitch ${deg(p.pitch)}, roll ${deg(p.roll)}. Is this configuration in gimbal lock?`;
    case "short-way":
      return `p = ${showQuat(p.p)} and q = ${showQuat(p.q)}. Which quaternion does slerp from p head for, q or −q? And what is slerp at t = ${showT(p.t)}?`;
    case "average":
      return `Three measurements of one orientation: q1 = ${showQuat(p.qs[0])}, q2 = ${showQuat(p.qs[1])}, q3 = ${showQuat(p.qs[2])}. Give their mean rotation as a unit quaternion.`;
  }
}

/** The labels of the answer fields, by attribute. */
export function fieldLabels(kind: Kind, locked: "" | "yes" | "no"): Record<string, string> {
  switch (kind) {
    case "shortest-arc":
      return { a1: "q =" };
    case "average":
      return { a1: "mean =" };
    case "short-way":
      return { a1: "slerp heads for", a2: "slerp at t =" };
    case "gimbal":
      return {
        deg:
          locked === "no"
            ? "How many degrees is pitch from the nearest lock?"
            : "The value of that combination, in degrees",
      };
  }
}

/** Whether the active component order writes w last: then a formula's pair is (vector, scalar) too. */
function wLast(): boolean {
  return inOrder({ w: 0, x: 1, y: 1, z: 1 })[0] !== 0;
}

/** (scalar, vector) in the active component order, as its tuples are written. */
function pair(scalar: string, vector: string): string {
  return wLast() ? `(${vector}, ${scalar})` : `(${scalar}, ${vector})`;
}

function pairTex(scalar: string, vector: string): string {
  return wLast() ? `\\left(${vector},\\ ${scalar}\\right)` : `\\left(${scalar},\\ ${vector}\\right)`;
}

const MISTAKES: Record<string, (p: Problem) => string> = {
  "melax-slide": () =>
    "This is the slide's (2s, r/s): its scalar part 2s is four times too large. With s = √(2(1 + â·b̂)) = 2 cos(θ/2), the scalar part is s/2 (see the erratum on Melax's trick).",
  "axis-not-normalized": () =>
    `The angle is right, but the axis a × b was not normalized: |a × b| = |a| |b| sin θ, not 1. Divide it by its length before ${pair("cos θ/2", "sin θ/2 · r̂")}.`,
  reverse: () => "This turns b onto a: the axis must be a × b (a first), not b × a.",
  "full-angle": () =>
    `This uses the full angle θ. A rotation quaternion holds half of it: ${pair("cos θ/2", "sin θ/2 · r̂")}.`,
  "long-way": () =>
    "This goes the long way round: p·q < 0, so slerp should head for −q, which is the same rotation as q but closer to p on the sphere.",
  "needless-negation": () =>
    "p·q > 0 already: q is the near end, and negating it makes slerp take the long way.",
  "lerp-not-normalized": () =>
    "This is lerp's (1 − t)p + t q, which lies inside the sphere: it is not a unit quaternion. Normalize it, or use slerp's weights.",
  nlerp: () =>
    "This is nlerp: normalized lerp. It lands on the right arc but not at the same place, since nlerp runs faster in the middle. Use slerp's weights sin((1 − t)α)/sin α and sin(tα)/sin α.",
  "naive-mean": () =>
    "This is the average of the components as given. But q and −q are the same rotation: the signs must first be made to agree (all in one hemisphere, q·q1 > 0), else a flipped member pulls the mean away.",
  // The rotation exercises' words for the same slip (exercise-rotation/solution.ts).
  radians: () =>
    "This reads cos and sin in radians: cos(45) is the cosine of 45 radians. The angles here are in degrees: write cos(45°), with the degree sign, or use θ·π/180.",
  "naive-sum": () =>
    "This is (q1 + q2 + q3)/3 as given: neither are the signs aligned first (q and −q are the same rotation) nor is the result normalized.",
  "missed-lock": (p) =>
    `Pitch is exactly ${deg(p.kind === "gimbal" ? p.pitch : 90)}: the yaw ring and the roll ring turn about the same axis now. That is the lock.`,
  "near-lock": (p) =>
    `Close, but not locked: at ${deg(p.kind === "gimbal" ? p.pitch : 0)} yaw and roll still turn about different axes, ${deg(90 - Math.abs(p.kind === "gimbal" ? p.pitch : 0))} apart. Only exactly ±90° loses a degree of freedom (it gets hard to control near it, though).`,
  "not-near-lock": () => "The lock happens only at pitch ±90°, with yaw and roll about one axis.",
  combination: (p) =>
    `Yaw and roll turn about one axis, but in which sense? At pitch +90° the roll axis lines up with the yaw axis turned the other way, so only yaw − roll matters; at −90° it is yaw + roll. Here pitch is ${deg(p.kind === "gimbal" ? p.pitch : 0)}.`,
  sign: () =>
    "The size is right, the sign is not: work out the combination in the order it is asked (yaw first).",
  "distance-sign": () =>
    "The distance to the nearest lock is 90° − |pitch|, a positive number at most 90°: mind the sign of pitch.",
};

/** The message under an answer field, for its verdict. */
export function message(v: Verdict, p: Problem, field: string): string {
  switch (v.kind) {
    case "empty":
      if (p.kind === "gimbal" && field === "locked") return "Choose yes or no.";
      if (p.kind === "gimbal") return "Type a number of degrees (and, if locked, choose the combination).";
      return "Type a quaternion, such as (0.7071, 0, 0, 0.7071).";
    case "syntax":
      return `I cannot read this: ${v.message}.`;
    case "right":
      if (v.note === "negated")
        return "Right: this is −q of the answer shown in the solution, the same rotation.";
      if (v.note === "minus-p")
        return "Right, the slides' way: you kept q and went from −p instead. −p is the same rotation as p, and the path is the same rotations as slerp from p to −q.";
      return "Right.";
    case "coarse":
      return coarseText(v);
    case "mistake":
      return (MISTAKES[v.id] ?? (() => "Not quite."))(p);
    case "not-normalized":
      return `The direction is right, but |answer| = ${showRounded(v.norm).text}: a rotation needs a unit quaternion. Divide by the norm.`;
    case "wrong":
      return v.norm !== undefined
        ? `Not right, and not a unit quaternion either (|answer| = ${showRounded(v.norm).text}). The hints can help.`
        : "Not right. The hints can help.";
  }
}

export interface Step {
  readonly title: string;
  readonly text: string;
  /** The same as `text`, with its math between $…$ for KaTeX. */
  readonly tex: string;
}

/* TeX of the shown numbers: the same four decimals, with TeX's minus. */

function tupleTex(c: readonly number[]): string {
  return `\\left(${c.map((v) => texNumber(v)).join(",\\ ")}\\right)`;
}

function quatTex(q: Quat): string {
  return tupleTex(inOrder(q));
}

function vecTex(v: Vec3): string {
  return tupleTex([v.x, v.y, v.z]);
}

function degTex(v: number): string {
  return `${texNumber(v, 1)}^\\circ`;
}

const T_TEX: Record<string, string> = {
  "¼": "\\tfrac14",
  "½": "\\tfrac12",
  "¾": "\\tfrac34",
  "⅓": "\\tfrac13",
  "⅔": "\\tfrac23",
};

function tTex(t: number): string {
  const shown = showT(t);
  return T_TEX[shown] ?? shown;
}

/** The hints, one at a time; the last is the worked solution. */
export function hints(p: Problem): Step[] {
  switch (p.kind) {
    case "shortest-arc": {
      const ah = V.normalize(p.a);
      const bh = V.normalize(p.b);
      const c = V.cross(ah, bh);
      const d = V.dot(ah, bh);
      const q = shortestArcAnswer(p);
      const theta = Math.atan2(V.length(c), d);
      const thetaDeg = theta * DEG_PER_RAD;
      return [
        {
          title: "Normalize first",
          text: `â = ${showVec(ah)}, b̂ = ${showVec(bh)}.`,
          tex: `$\\hat a = ${vecTex(ah)}$, $\\hat b = ${vecTex(bh)}$.`,
        },
        {
          title: "Axis and angle",
          text: `The axis is â × b̂ = ${showVec(c)}, normalized; cos θ = â·b̂ = ${showRounded(d).text}, so θ = ${deg(thetaDeg)}. Or Melax: s = √(2(1 + â·b̂)), q = ${pair("s/2", "(â × b̂)/s")}.`,
          tex: `The axis is $\\hat a \\times \\hat b = ${vecTex(c)}$, normalized; $\\cos\\theta = \\hat a\\cdot\\hat b = ${texNumber(d)}$, so $\\theta = ${degTex(thetaDeg)}$. Or Melax: $s = \\sqrt{2(1 + \\hat a\\cdot\\hat b)}$, $q = ${pairTex("\\tfrac{s}{2}", "\\tfrac{\\hat a \\times \\hat b}{s}")}$.`,
        },
        {
          title: "Solution",
          text: `q = ${pair("cos θ/2", "sin θ/2 · r̂")} = ${showQuat(q)}. −q is the same rotation.`,
          tex: `$q = ${pairTex("\\cos\\tfrac{\\theta}{2}", "\\sin\\tfrac{\\theta}{2}\\,\\hat r")} = ${quatTex(q)}$. $-q$ is the same rotation.`,
        },
      ];
    }
    case "gimbal": {
      const a = gimbalAnswer(p);
      const combination = a.combination === "difference" ? "yaw − roll" : "yaw + roll";
      return [
        {
          title: "When is it locked?",
          text: "Exactly when pitch is ±90°: the roll axis (the nose) then lies along the yaw axis.",
          tex: "Exactly when pitch is $\\pm 90^\\circ$: the roll axis (the nose) then lies along the yaw axis.",
        },
        a.locked
          ? {
              title: "Which combination",
              text: "At pitch +90° roll turns the other way round the yaw axis: only yaw − roll matters. At −90° it is yaw + roll.",
              tex: "At pitch $+90^\\circ$ roll turns the other way round the yaw axis: only $\\text{yaw} - \\text{roll}$ matters. At $-90^\\circ$ it is $\\text{yaw} + \\text{roll}$.",
            }
          : {
              title: "How far",
              text: "The nearest lock is +90° or −90°: the distance is 90° − |pitch|.",
              tex: "The nearest lock is $+90^\\circ$ or $-90^\\circ$: the distance is $90^\\circ - |\\text{pitch}|$.",
            },
        {
          title: "Solution",
          text: a.locked
            ? `Locked. ${combination} = ${deg(a.value)}; toEuler reads it back as yaw ${deg(a.value)}, roll 0°.`
            : `Not locked. Pitch is ${deg(a.value)} from the nearest lock.`,
          tex: a.locked
            ? `Locked. $\\text{${combination.replace("−", "-")}} = ${degTex(a.value)}$; toEuler reads it back as yaw $${degTex(a.value)}$, roll $0^\\circ$.`
            : `Not locked. Pitch is $${degTex(a.value)}$ from the nearest lock.`,
        },
      ];
    }
    case "short-way": {
      const { p: from, q } = unitPair(p);
      const a = shortWayAnswer(p);
      const d = dot(from, q);
      const alpha = Math.acos(Math.min(1, Math.abs(d)));
      const alphaDeg = alpha * DEG_PER_RAD;
      return [
        {
          title: "Which end",
          text: `p·q = ${showRounded(d).text}. When it is negative, q is more than 90° away on the sphere and −q, the same rotation, is nearer.`,
          tex: `$p\\cdot q = ${texNumber(d)}$. When it is negative, $q$ is more than $90^\\circ$ away on the sphere and $-q$, the same rotation, is nearer.`,
        },
        {
          title: "slerp",
          text: `With the near end q′, cos α = |p·q| = ${showRounded(Math.abs(d)).text}, α = ${deg(alphaDeg)}; slerp = sin((1 − t)α)/sin α · p + sin(tα)/sin α · q′.`,
          tex: `With the near end $q'$, $\\cos\\alpha = |p\\cdot q| = ${texNumber(Math.abs(d))}$, $\\alpha = ${degTex(alphaDeg)}$; $\\operatorname{slerp} = \\frac{\\sin((1 - t)\\alpha)}{\\sin\\alpha}\\, p + \\frac{\\sin(t\\alpha)}{\\sin\\alpha}\\, q'$.`,
        },
        {
          title: "Solution",
          text: `slerp heads for ${showQuat(a.end)} (${d < 0 ? "−q" : "q"}); at t = ${showT(p.t)} it is ${showQuat(a.at)}.`,
          tex: `slerp heads for $${quatTex(a.end)}$ ($${d < 0 ? "-q" : "q"}$); at $t = ${tTex(p.t)}$ it is $${quatTex(a.at)}$.`,
        },
      ];
    }
    case "average": {
      const m = averageAnswer(p);
      return [
        {
          title: "Signs first",
          text: "q and −q are one rotation. Flip the members whose dot product with q1 is negative, so that all lie in one hemisphere.",
          tex: "$q$ and $-q$ are one rotation. Flip the members whose dot product with $q_1$ is negative, so that all lie in one hemisphere.",
        },
        {
          title: "Then average",
          text: "For a tight cluster, the sum of the aligned members, normalized, is the mean; Markley's method (the top eigenvector of Σ q qᵀ) gives it without choosing signs.",
          tex: "For a tight cluster, the sum of the aligned members, normalized, is the mean; Markley's method (the top eigenvector of $\\sum q\\, q^{\\mathsf T}$) gives it without choosing signs.",
        },
        {
          title: "Solution",
          text: `The mean is ${showQuat(m)} (or its negative).`,
          tex: `The mean is $${quatTex(m)}$ (or its negative).`,
        },
      ];
    }
  }
}

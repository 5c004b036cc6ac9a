/**
 * The mistakes found in the lecture's slides, each with its correction and the test that
 * pins the correct form numerically. Every erratum is placed in its lesson with
 * `:::erratum ID` (the build refuses an erratum that is not placed), and listed on
 * errata.html.
 *
 * `wrong`, `correct` and `reason` are one line of lesson Markdown each: math in `$…$`.
 * `slide` is the slide's title exactly as in the lecture text, so that a reader can find it.
 */
export interface Erratum {
  /** Used in `:::erratum ID` and as the anchor `#erratum-ID`. */
  readonly id: string;
  /** The lesson slug, e.g. "01-complex-numbers". */
  readonly lesson: string;
  readonly slide: string;
  readonly wrong: string;
  readonly correct: string;
  /** One or two sentences. */
  readonly reason: string;
  /** "FILE › TEST NAME": the test that fails if the correction is undone. */
  readonly test: string;
}

const ERRATA_TESTS = "tests/content/errata.test.ts";

export const ERRATA: readonly Erratum[] = [
  {
    id: "euler-identity-chain",
    lesson: "01-complex-numbers",
    slide: "Euler Identity",
    wrong: "$0 = e^{\\pi i} + 1 = \\cos \\pi + i \\sin \\pi + 1 = -1 + i(0) + 1 = 0$",
    correct: "$e^{i\\pi} = \\cos \\pi + i \\sin \\pi = -1 + i \\cdot 0 = -1$, hence $e^{\\pi i} + 1 = 0$",
    reason:
      "The slide's chain puts the identity it wants to prove first, $0 = e^{\\pi i} + 1$, and ends at $0 = 0$: read left to right, as a derivation from the claim, it is circular, since reaching a truth from a claim shows nothing about the claim. Its first link, $0 = e^{\\pi i} + 1$, is the only one not justified: it is the claim itself, and assumes what is to be shown. The remaining links each hold by themselves (Euler's formula at $\\theta = \\pi$, then $\\cos \\pi = -1$ and $\\sin \\pi = 0$), and equalities can be read either way: right to left, from $0 = -1 + i(0) + 1$ to $\\cos \\pi + i \\sin \\pi + 1 = e^{\\pi i} + 1$, they are a valid proof of the identity. The correction writes them in that direction, from Euler's formula forward.",
    test: `${ERRATA_TESTS} › Euler's identity follows forward from e^{iπ} = cos π + i sin π = −1`,
  },
  {
    id: "r-addition-order",
    lesson: "03-rotation-quaternions",
    slide: "Exercise 1 (solved in RStudio)",
    wrong: "`Q3 = Q1 + Q2 #this is a quaternion multiplication!`, read as $Q_3 = q_1 q_2$",
    correct:
      "In R's `rotations` package `Q1 + Q2` composes the rotations, $Q_1$ first: it is the Hamilton product $q_2 q_1$, $120^\\circ$ about $(1, 1, 1)$",
    reason:
      "The session's own output (axis $(1,1,1)$ for `Q1 + Q2`) matches $q_2 q_1 = (\\tfrac12, \\tfrac12, \\tfrac12, \\tfrac12)$, while $q_1 q_2$ has axis $(-1, 1, 1)$; the comment is also broken over two lines, and the second would not run as R.",
    test: `${ERRATA_TESTS} › R's Q1 + Q2 is the product q2 q1: 120° about (1, 1, 1)`,
  },
  {
    id: "q-minus-q-same-rotation",
    lesson: "03-rotation-quaternions",
    slide: "What is the inverse?",
    wrong: "If $|q| = 1$, $q$ and $-q$ represent the same rotation (or almost)",
    correct:
      "If $|q| = 1$, $q$ and $-q$ represent exactly the same rotation: $(-q)\\,p\\,(-q)^{-1} = q\\,p\\,q^{-1}$",
    reason:
      "The two signs cancel in the sandwich product, so every vector ends in the same place; what differs is only the path an interpolation takes towards $q$ or $-q$.",
    test: `${ERRATA_TESTS} › q and −q rotate every vector to exactly the same place`,
  },
  {
    id: "non-unit-scales",
    lesson: "04-rotating-vectors",
    slide: "What is a Rotation Quaternion?",
    wrong: "If not unitary, it is not a rotation (scaling) — with the rotation written as $q\\,p\\,q^*$",
    correct:
      "$q\\,p\\,q^* = |q|^2\\, q\\,p\\,q^{-1}$: only $q\\,p\\,q^*$ scales, by $|q|^2$; $q\\,p\\,q^{-1}$ is a rotation for every $q \\ne 0$",
    reason:
      "Since $q^* = |q|^2 q^{-1}$, the slides' $q\\,p\\,q^*$ equals $q\\,p\\,q^{-1}$ only for a unit $q$; use $q^{-1}$, or normalize first, when $|q| \\ne 1$.",
    test: `${ERRATA_TESTS} › q p q* scales by |q|² for a non-unit q, q p q⁻¹ does not`,
  },
  {
    id: "half-angle-x-prime",
    lesson: "04-rotating-vectors",
    slide: "Doubt: Why is the angle half?",
    wrong: "$x' = q \\times q^*$",
    correct: "$x' = q\\,x\\,q^*$",
    reason:
      "The vector $x$ to be rotated is missing from the sandwich, and the product is the quaternion product, not a cross product.",
    test: `${ERRATA_TESTS} › x′ = q x q* turns x by the full angle θ`,
  },
  {
    id: "arccos-normalize-axis",
    lesson: "05-shortest-arc",
    slide: "Quaternion as rotations",
    wrong:
      "$\\theta = \\arccos(\\hat{\\mathbf{v}}_1 \\cdot \\hat{\\mathbf{v}}_2)$, $\\mathbf{r} = \\mathbf{v}_1 \\times \\mathbf{v}_2$, plugged into $(\\cos\\frac\\theta2, \\sin\\frac\\theta2\\,\\mathbf{r})$",
    correct:
      "$\\hat{\\mathbf{r}} = \\dfrac{\\mathbf{v}_1 \\times \\mathbf{v}_2}{|\\mathbf{v}_1 \\times \\mathbf{v}_2|}$, $q = (\\cos\\frac\\theta2, \\sin\\frac\\theta2\\,\\hat{\\mathbf{r}})$",
    reason:
      "$|\\mathbf{v}_1 \\times \\mathbf{v}_2| = |\\mathbf{v}_1|\\,|\\mathbf{v}_2| \\sin\\theta$, not 1, and the axis–angle formula needs a unit axis; otherwise the quaternion is not a unit quaternion.",
    test: `${ERRATA_TESTS} › the arccos version needs the normalized axis r / |r|`,
  },
  {
    id: "melax-scalar-part",
    lesson: "05-shortest-arc",
    slide: "Quaternion as rotations",
    wrong: "$\\mathbf{q} = (2s, \\mathbf{r} / s)$",
    correct: "$\\mathbf{q} = (s/2, \\mathbf{r} / s)$",
    reason:
      "With $s = \\sqrt{2(1 + \\cos\\theta)} = 2\\cos\\frac\\theta2$ and $|\\mathbf{r}| = \\sin\\theta$, the scalar part $\\cos\\frac\\theta2$ is $s/2$; $2s$ is four times too large, and the result is not a unit quaternion.",
    test: `${ERRATA_TESTS} › Melax's trick gives a unit quaternion`,
  },
  {
    id: "q-minus-q-interpolation",
    lesson: "07-interpolation",
    slide: "Interpolation",
    wrong: "$\\mathbf{q}$ and $-\\mathbf{q}$ rotate vector to same place (almost)",
    correct:
      "$\\mathbf{q}$ and $-\\mathbf{q}$ rotate every vector to exactly the same place; the interpolations from $p$ to $q$ and from $p$ to $-q$ take different paths",
    reason:
      "The end orientation is the same without any approximation; the slide's own follow-up (“not in the same way”) is about the path, which is why it matters for interpolation.",
    test: `${ERRATA_TESTS} › slerp towards q and towards −q ends at the same rotation by different paths`,
  },
  {
    id: "fast-slerp-horner",
    lesson: "07-interpolation",
    slide: "Spherical Linear Interpolation (faster slerp)",
    wrong: "`t = t*(b*t + c) + d;`",
    correct: "`t = t*(t*(b*t + c) + d);`, that is $t' = 2k\\,t^3 - 3k\\,t^2 + (1 + k)\\,t$",
    reason:
      "The slide's line computes $2k\\,t^2 - 3k\\,t + 1 + k$, which is $1 + k$ at $t = 0$, so the interpolation would not start at $p$; the cubic must fix $t = 0$, $\\tfrac12$ and $1$.",
    test: `${ERRATA_TESTS} › Blow's corrected t fixes 0, ½ and 1, the slide's line does not`,
  },
  {
    id: "dot-negative-angle",
    lesson: "07-interpolation",
    slide: "Spherical Linear Interpolation (Conclusion)",
    wrong: "If the dot product is negative ($\\cos(\\alpha) < 0$), it means $\\alpha > 180$",
    correct:
      "$\\cos\\alpha < 0$ means $\\alpha > 90^\\circ$ on the quaternion sphere: the two rotations are more than $180^\\circ$ apart",
    reason:
      "The angle between two unit quaternions lies in $[0^\\circ, 180^\\circ]$ and its cosine is negative exactly above $90^\\circ$; the rotation between them turns by $2\\alpha$, so the long way turns by more than $180^\\circ$.",
    test: `${ERRATA_TESTS} › a negative dot product means α > 90°, a turn of more than 180°`,
  },
  {
    id: "collinearity-check",
    lesson: "08-conclusions",
    slide: "Implementation Advice",
    wrong: "Check collinearity (dot prod $= 0$) before performing cross prod (infinite)",
    correct:
      "Vectors are collinear when $|\\hat{\\mathbf{a}} \\cdot \\hat{\\mathbf{b}}| = 1$: then $\\hat{\\mathbf{a}} \\times \\hat{\\mathbf{b}} = 0$ and normalizing it divides by zero",
    reason:
      "A zero dot product means perpendicular vectors, whose cross product is as long as it can be; the cross product itself is never infinite, it is its normalization that fails at collinear vectors.",
    test: `${ERRATA_TESTS} › collinear means |â·b̂| = 1 and a zero cross product, not a zero dot product`,
  },
];

/**
 * The lecture text, the lessons, and the map from every formula of the slides to the lesson
 * TeX that carries it (or to the erratum that corrects it, or to the reason it is not a
 * formula). formulas.test.ts extracts the formulas mechanically and fails on any that this
 * map does not account for, so a formula added to the lecture cannot be missed.
 */
import { readdirSync, readFileSync } from "node:fs";

export const REPO_ROOT = new URL("../../", import.meta.url);
/**
 * A copy of the lecture kept with the tests, so that a clone anywhere can run them; the
 * shared original beside the project, where there is one, must still match it (see
 * formulas.test.ts), so that a change to the slides is not missed.
 */
export const LECTURE_DIR = new URL("lecture/", import.meta.url);
export const SHARED_LECTURE_DIR = new URL("../../../shared/lecture/", import.meta.url);
const LESSONS_DIR = new URL("lessons/", REPO_ROOT);

/** The lecture: the one .txt file, the slides in order. */
export function lectureText(dir: URL = LECTURE_DIR): string {
  const files = readdirSync(dir)
    .filter((f) => f.endsWith(".txt"))
    .sort();
  return files.map((f) => readFileSync(new URL(f, dir), "utf8")).join("\n");
}

export function lessonSlugs(): string[] {
  return readdirSync(LESSONS_DIR)
    .filter((f) => /^\d\d-.*\.md$/u.test(f))
    .map((f) => f.slice(0, -3))
    .sort();
}

export function lessonText(slug: string): string {
  return readFileSync(new URL(`${slug}.md`, LESSONS_DIR), "utf8");
}

export type FormulaKind = "display" | "inline" | "text" | "code";

/** One formula as it stands in the lecture: `$$…$$`, `$…$`, a line of code, or bare text. */
export interface LectureFormula {
  readonly kind: FormulaKind;
  readonly text: string;
  /** 1-based line in the lecture text, for the failure message. */
  readonly line: number;
}

/**
 * A character that makes a line outside `$…$` look like mathematics: relations and
 * operators, TeX, Greek letters, degrees, decimals, numeric tuples. Deliberately broad:
 * a false alarm costs one not-a-formula entry below, a miss would hide a formula.
 */
const MATH_SIGNAL = /[=<>^_\\*+×·√°θαπφψ]|\d\.\d|\(\s*-?\d+\s*,/u;

/** Markdown emphasis is not multiplication: `**word**` and `*Game Developer*`. */
function stripEmphasis(line: string): string {
  return line
    .replace(/\*\*([^*\n]+)\*\*/gu, "$1")
    .replace(/(^|[\s(])\*([A-Za-z][^*\n]*)\*(?=[\s.,;:)]|$)/gu, "$1$2");
}

/**
 * Every formula of the lecture, in order: each display and inline math span, every line of
 * every code block, and every other line that still shows a math signal once its math
 * spans are taken out.
 */
export function extractFormulas(lecture: string): LectureFormula[] {
  const found: LectureFormula[] = [];
  const lineAt = (offset: number): number => lecture.slice(0, offset).split("\n").length;
  // Blank out what has been taken, keeping offsets (and so line numbers) intact.
  const blank = (m: string): string => m.replace(/[^\n]/gu, " ");
  let rest = lecture.replace(/```[^\n]*\n([\s\S]*?)```/gu, (m: string, body: string, offset: number) => {
    const first = lineAt(offset) + 1;
    body.split("\n").forEach((l, n) => {
      if (l.trim() !== "") found.push({ kind: "code", text: l.trim(), line: first + n });
    });
    return blank(m);
  });
  rest = rest.replace(/\$\$([\s\S]+?)\$\$/gu, (m: string, tex: string, offset: number) => {
    found.push({ kind: "display", text: tex.trim(), line: lineAt(offset) });
    return blank(m);
  });
  rest.split("\n").forEach((raw, n) => {
    const bare = raw.replace(/(?<!\\)\$([^$\n]+?)\$/gu, (_m: string, tex: string) => {
      found.push({ kind: "inline", text: tex.trim(), line: n + 1 });
      return " ";
    });
    const text = stripEmphasis(bare).trim();
    if (MATH_SIGNAL.test(text)) found.push({ kind: "text", text, line: n + 1 });
  });
  return found;
}

/** Whitespace never matters for matching: TeX ignores it, and the slides' spacing is ragged. */
export function normalize(text: string): string {
  return text.replace(/\s+/gu, "");
}

/** The math of a lesson (`$…$` and `$$…$$`, outside code), each span normalized. */
export function lessonMath(markdown: string): string[] {
  const body = markdown.replace(/^---\n[\s\S]*?\n---\n/u, "").replace(/```[\s\S]*?```/gu, " ");
  const spans: string[] = [];
  const rest = body.replace(/\$\$([\s\S]+?)\$\$/gu, (_m: string, tex: string) => {
    spans.push(normalize(tex));
    return " ";
  });
  for (const m of rest.matchAll(/(?<!\\)\$([^$\n]+?)\$/gu)) spans.push(normalize(m[1]!));
  return spans;
}

/** The code blocks of a lesson, each normalized. */
export function lessonCode(markdown: string): string[] {
  return [...markdown.matchAll(/```[^\n]*\n([\s\S]*?)```/gu)].map((m) => normalize(m[1]!));
}

/**
 * What became of a lecture formula whose normalized text is not found verbatim in a
 * lesson's math or code (those need no entry):
 * - `tex`: the lesson writes it as this TeX (another spelling, or a fuller form);
 * - `code`: the lesson's code block carries it as this text;
 * - `erratum`: it is wrong on the slide; the erratum, placed in its lesson, corrects it, and
 *   `tex`, when given, is the corrected form as the lesson writes it;
 * - `not-a-formula`: prose that only names a symbol, a URL, R's console output, and so on.
 */
export type FormulaMapping =
  | { readonly lecture: string; readonly lesson: string; readonly tex: string }
  | { readonly lecture: string; readonly lesson: string; readonly code: string }
  | {
      readonly lecture: string;
      readonly erratum: string;
      /** The corrected form, found in the erratum's lesson. */
      readonly tex?: string;
      readonly code?: string;
    }
  | { readonly lecture: string; readonly notFormula: string };

const PROSE = "prose that names a symbol of the formulas around it; no formula of its own";
const URL_TEXT = "a URL (kept in lesson 8's references), not mathematics";
const ARROW =
  "an arrow between words (“3D rotation -> three degrees of freedom”); lesson 3's table carries the count";
const R_OUTPUT = "R console output, formatting only";

/**
 * Checked before the verbatim search: a formula that is wrong on the slide must map to its
 * erratum even where a lesson quotes the wrong form to discuss it.
 */
export const FORMULA_MAP: readonly FormulaMapping[] = [
  // Lesson 1
  {
    lecture:
      "\\begin{aligned} 0 &= e^{\\pi i} + 1 \\\\ &= \\cos \\pi + \\mathbf{i} \\sin \\pi + 1 \\\\ &= -1 + \\mathbf{i}(0) + 1 \\\\ &= 0 \\end{aligned}",
    erratum: "euler-identity-chain",
    tex: "e^{i\\pi} &= \\cos \\pi + i \\sin \\pi \\\\ &= -1 + i \\cdot 0 \\\\ &= -1,",
  },
  {
    lecture: "Ae^{i\\theta} * Be^{i\\varphi} = AB e^{i(\\theta+\\varphi)}",
    lesson: "01-complex-numbers",
    tex: "A e^{i\\theta} \\cdot B e^{i\\varphi} = AB\\, e^{i(\\theta+\\varphi)}",
  },
  // Lesson 3
  { lecture: "2D rotation ->", notFormula: ARROW },
  { lecture: "Normalized complex number ->", notFormula: ARROW },
  { lecture: "3D rotation ->", notFormula: ARROW },
  { lecture: "Normalized quaternion ->", notFormula: ARROW },
  { lecture: "w represents angle of rotation θ", notFormula: PROSE },
  { lecture: "x, y, z form normalized rotation axis \\mathbf{r}", notFormula: PROSE },
  {
    lecture: "To rotate 90° around z-axis:",
    notFormula: "the heading of the worked example whose formulas follow",
  },
  {
    lecture: "rm(list = ls())",
    notFormula: "R housekeeping (clears the workspace), left out of lesson 3's code",
  },
  { lecture: 'install.packages("rotations")', notFormula: "R housekeeping, left out of lesson 3's code" },
  {
    lecture: "library(ggplot2);",
    notFormula: "R housekeeping (the session never plots), left out of lesson 3's code",
  },
  { lecture: "library(rotations);", lesson: "03-rotation-quaternions", code: "library(rotations)" },
  {
    lecture: "##add rotations means multiply quaternions",
    lesson: "03-rotation-quaternions",
    code: "# composition of rotations: Q1 first, then Q2",
  },
  { lecture: "Q3 = Q1 + Q2 #this is a quaternion", erratum: "r-addition-order", code: "Q3 <- Q1 + Q2" },
  { lecture: "multiplication!", erratum: "r-addition-order" },
  { lecture: "Q4 =Q2 + Q1", lesson: "03-rotation-quaternions", code: "Q4 <- Q2 + Q1" },
  {
    lecture: "> mis.angle(Q3); mis.angle(Q4)",
    lesson: "03-rotation-quaternions",
    code: "mis.angle(Q3); mis.angle(Q4)",
  },
  {
    lecture: "[1] 2.094395",
    lesson: "03-rotation-quaternions",
    code: "# 2.094395 2.094395 (radians: 120 degrees)",
  },
  {
    lecture: "> mis.axis(Q3); mis.axis(Q4)",
    lesson: "03-rotation-quaternions",
    code: "mis.axis(Q3); mis.axis(Q4)",
  },
  { lecture: "[,1] [,2] [,3]", notFormula: R_OUTPUT },
  {
    lecture: "[1,] 0.5773503 0.5773503 0.5773503",
    lesson: "03-rotation-quaternions",
    tex: "\\tfrac{1}{\\sqrt3}(1, 1, 1)",
  },
  {
    lecture: "[1,] -0.5773503 0.5773503 0.5773503",
    lesson: "03-rotation-quaternions",
    tex: "\\tfrac{1}{\\sqrt3}(-1, 1, 1)",
  },
  { lecture: ">sqrt(sum(Q4^2))", lesson: "03-rotation-quaternions", code: "sqrt(sum(Q4^2))" },
  { lecture: "[1] 1", lesson: "03-rotation-quaternions", code: "sqrt(sum(Q4^2)) # 1" },
  {
    lecture: "Q3 corresponds to rotation of 120°",
    lesson: "03-rotation-quaternions",
    tex: "q_2 q_1 &: \\; 120^\\circ \\text{ about } \\tfrac{1}{\\sqrt3}(1, 1, 1)",
  },
  {
    lecture: "around axis (1,1,1)",
    lesson: "03-rotation-quaternions",
    tex: "q_2 q_1 &: \\; 120^\\circ \\text{ about } \\tfrac{1}{\\sqrt3}(1, 1, 1)",
  },
  {
    lecture: "Q4 corresponds to rotation of 120°",
    lesson: "03-rotation-quaternions",
    tex: "q_1 q_2 &: \\; 120^\\circ \\text{ about } \\tfrac{1}{\\sqrt3}(-1, 1, 1)",
  },
  {
    lecture: "around axis (-1,1,1)",
    lesson: "03-rotation-quaternions",
    tex: "q_1 q_2 &: \\; 120^\\circ \\text{ about } \\tfrac{1}{\\sqrt3}(-1, 1, 1)",
  },
  { lecture: "q^{-1} is inverse", notFormula: PROSE },
  { lecture: "What is q^{-1} ?", notFormula: "a question, answered by the formulas that follow" },
  {
    lecture: "(w, \\mathbf{v})^{-1} = (\\cos(\\theta/2), \\sin(\\theta/2) \\cdot \\mathbf{r})^{-1}",
    lesson: "03-rotation-quaternions",
    tex: "(w, \\mathbf{v})^{-1} &= (\\cos(\\theta/2), \\sin(\\theta/2) \\cdot \\mathbf{r})^{-1}",
  },
  {
    lecture: "(w, \\mathbf{v})^{-1} = (\\cos(-\\theta/2), \\sin(-\\theta/2)\\mathbf{r})",
    lesson: "03-rotation-quaternions",
    tex: "(w, \\mathbf{v})^{-1} &= (\\cos(-\\theta/2), \\sin(-\\theta/2)\\mathbf{r})",
  },
  {
    lecture: "(w, \\mathbf{v})^{-1} = (\\cos(\\theta/2), -\\sin(\\theta/2)\\mathbf{r})",
    lesson: "03-rotation-quaternions",
    tex: "(w, \\mathbf{v})^{-1} &= (\\cos(\\theta/2), -\\sin(\\theta/2)\\mathbf{r})",
  },
  {
    lecture: "(w, \\mathbf{v})^{-1} = (w, -\\mathbf{v})",
    lesson: "03-rotation-quaternions",
    tex: "(w, \\mathbf{v})^{-1} &= (w, -\\mathbf{v})",
  },
  { lecture: "Only true if \\mathbf{q} is normalized", notFormula: PROSE },
  { lecture: "- i.e. \\mathbf{r} is a unit vector", notFormula: PROSE },
  {
    lecture: "- do not confuse   with q^*",
    lesson: "03-rotation-quaternions",
    tex: "q^* = (w, -\\mathbf{v})",
  },
  // Lesson 4
  { lecture: "- Treat \\mathbf{p} as quaternion", notFormula: PROSE },
  { lecture: "- Rotation of \\mathbf{p} by \\mathbf{q} is", notFormula: PROSE },
  {
    lecture:
      "https://en.wikipedia.org/wiki/Quaternions_and_spatial_rotation#Proof_of_the_quaternion_rotation_identity",
    notFormula: URL_TEXT,
  },
  { lecture: "x' = q \\times q^*", erratum: "half-angle-x-prime", tex: "x' = q\\,x\\,q^*" },
  {
    lecture: "You get a   from q on the left, and another   from q^* on the right, which adds up to a θ",
    notFormula: PROSE,
  },
  {
    lecture: "then rotation of π about any axis would give you the same result",
    lesson: "04-rotating-vectors",
    tex: "\\cos\\pi + \\sin\\pi\\,\\vec{u} = -1",
  },
  { lecture: "<https://www.youtube.com/watch?v=d4EgbgTm0Bg>", notFormula: URL_TEXT },
  // Lesson 5
  { lecture: "Have vector \\mathbf{v}_1 , want to rotate to \\mathbf{v}_2", notFormula: PROSE },
  { lecture: "Need rotation vector \\mathbf{r} , angle θ", notFormula: PROSE },
  {
    lecture: "\\mathbf{r} = \\mathbf{v}_1 \\times \\mathbf{v}_2",
    erratum: "arccos-normalize-axis",
    tex: "\\hat{\\mathbf{r}} = \\frac{\\mathbf{v}_1 \\times \\mathbf{v}_2}{|\\mathbf{v}_1 \\times \\mathbf{v}_2|}",
  },
  {
    lecture: "\\mathbf{q} = (2s, \\mathbf{r} / s)",
    erratum: "melax-scalar-part",
    tex: "\\mathbf{q} = \\left(\\frac{s}{2}, \\frac{\\mathbf{r}}{s}\\right)",
  },
  // Lesson 7
  { lecture: "- \\mathbf{q} and   rotate vector to same place (almost)", erratum: "q-minus-q-interpolation" },
  {
    lecture: "- `Vector3.lerp` + normalization?",
    notFormula: "“+” joins two steps in words (lerp, then normalize)",
  },
  {
    lecture: "If \\mathbf{p}, \\mathbf{q} are unit quaternions, and α is the angle between them",
    notFormula: PROSE,
  },
  {
    lecture: "t = t*(b*t + c) + d;",
    erratum: "fast-slerp-horner",
    code: "t = t*(t*(b*t + c) + d);",
    tex: "t' = 2k\\,t^3 - 3k\\,t^2 + (1 + k)\\,t",
  },
  {
    lecture: "Lerp + normalize is good enough",
    notFormula: "“+” joins two steps in words (lerp, then normalize)",
  },
  { lecture: "\\alpha > 180", erratum: "dot-negative-angle", tex: "\\alpha > 90^\\circ" },
  // Lesson 8
  {
    lecture: "- Check collinearity (dot prod = 0) before performing cross prod (infinite)",
    erratum: "collinearity-check",
    tex: "|\\hat{\\mathbf{a}} \\cdot \\hat{\\mathbf{b}}| = 1",
  },
  { lecture: "<https://www.essentialmath.com/tutorial.htm>", notFormula: URL_TEXT },
  { lecture: "<http://studylib.net/doc/9456410/quaternions>", notFormula: URL_TEXT },
  {
    lecture: "<https://www.docsity.com/en/animation-lecture-slides-computer-graphics-and-animation-2/35739/>",
    notFormula: URL_TEXT,
  },
];

/**
 * The one answer model of the checked exercises: when a typed number counts as the true
 * value. Pure, no DOM; every checker (exercise-product, exercise-rotation, exercise-interp)
 * reads its answers and compares them here, and has no tolerance of its own.
 *
 * A typed decimal is right when it equals the true value to the precision the student typed:
 * within half a unit in its last digit ("0.612" for 0.61237: within 0.0005). That is bounded
 * both ways. Never looser than CEILING (1e-3, three decimals): "0.7" is not √2/2, however
 * honestly rounded, and neither is 0.71; such an answer is "coarse", right but too rough, and
 * is told so instead of being called a mistake. Never stricter than FLOOR (1e-4): four or
 * more decimals, rounded or cut off as a calculator's display cuts them, all pass.
 *
 * A whole number alone ("0", "1", "−2") is a decimal with no decimals: it is held to CEILING,
 * as "0.000" would be. An exact form, written with fractions, roots, π or cos/sin of degrees
 * and no decimal point ("√2/2", "1/2", "cos(45°)"), claims the exact value and is compared to
 * EXACT_TOLERANCE, which only absorbs the rounding of doubles. An expression that mixes
 * decimals with exact parts is as precise as its coarsest decimal. When the problem's data
 * are themselves shown rounded (four decimals), the true value is known only to that
 * rounding: the exact form the student recognised then differs from it by the data's
 * rounding, and is held to FLOOR instead (`exact`).
 */
import type { Expr } from "./parse";
import {
  evaluate,
  parseComplex,
  parseList,
  parseNumber,
  parseQuat,
  parseQuatSyntax,
  parseVec3,
} from "./parse";

/** The loosest a typed decimal is ever taken: three decimals, rounded. */
export const CEILING = 1e-3;
/** The strictest a typed decimal is ever held to: four decimals, rounded or cut off, pass. */
export const FLOOR = 1e-4;
/** An exact form against a double: the doubles' rounding, relative to the value's size. */
export const EXACT_TOLERANCE = 1e-9;
/** The decimals CEILING asks for: what "give 3" says. */
export const NEEDED_DECIMALS = 3;

/** A number as typed: its value, and its decimals, or undefined for an exact form. */
export interface TypedNumber {
  readonly value: number;
  readonly decimals?: number;
}

/** How the answer as a whole compares with the true value. */
export type Agreement =
  | { readonly kind: "right" }
  /**
   * Right to the `decimals` that agree, not to the precision asked for (`cutOff`: the
   * `typed` decimals are the true value's, the rest cut off rather than rounded).
   */
  | {
      readonly kind: "coarse";
      readonly decimals: number;
      readonly typed: number;
      readonly cutOff: boolean;
      readonly component: number;
    }
  /** Not the value, even roughly: `component` is the first one that is off. */
  | { readonly kind: "wrong"; readonly component: number };

/** The decimals a number literal was typed with: "0.612" 3, "7.07e-1" 3, "2." 0, "5" 0. */
export function literalDecimals(text: string): number {
  const m = /^\d*(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/u.exec(text);
  if (!m) return 0;
  return Math.max(0, (m[1] ?? "").length - Number(m[2] ?? "0"));
}

interface Literals {
  /** The fewest decimals of any decimal literal in it; undefined when it has none. */
  readonly decimals?: number;
  /** It has something only an exact form has: a fraction, a root, π, an angle, a power. */
  readonly exactParts: boolean;
}

function literals(e: Expr): Literals {
  switch (e.type) {
    case "num":
      return /[.eE]/u.test(e.text)
        ? { decimals: literalDecimals(e.text), exactParts: false }
        : { exactParts: false };
    case "pi":
      return { exactParts: true };
    case "unit":
      return { exactParts: false };
    case "neg":
      return literals(e.arg);
    case "deg":
    case "call":
      return { ...literals(e.arg), exactParts: true };
    case "pow":
      return { ...both(literals(e.base), literals(e.exponent)), exactParts: true };
    case "binary": {
      const l = both(literals(e.left), literals(e.right));
      return e.op === "/" ? { ...l, exactParts: true } : l;
    }
  }
}

function both(a: Literals, b: Literals): Literals {
  const ds = [a.decimals, b.decimals].filter((d): d is number => d !== undefined);
  return {
    ...(ds.length > 0 ? { decimals: Math.min(...ds) } : {}),
    exactParts: a.exactParts || b.exactParts,
  };
}

/** The precision of one typed expression: its coarsest decimal, 0 for whole numbers, undefined for an exact form. */
export function precisionOf(e: Expr): number | undefined {
  const l = literals(e);
  if (l.decimals !== undefined) return l.decimals;
  return l.exactParts ? undefined : 0;
}

/**
 * How an exact form is held: EXACT_TOLERANCE when the problem's data are exact, FLOOR when
 * they are shown rounded, so that the truth computed from them is off by their rounding.
 */
export type ExactTolerance = typeof EXACT_TOLERANCE | typeof FLOOR;

/** How far a typed number may be from `truth` and still be right. */
export function tolerance(t: TypedNumber, truth: number, exact: ExactTolerance = EXACT_TOLERANCE): number {
  const size = Math.max(1, Math.abs(truth));
  if (t.decimals === undefined) return exact * size;
  const half = 0.5 * 10 ** -t.decimals;
  // The doubles' own rounding: 0.0125 typed as 0.013 is exactly half a unit off, and must pass.
  return Math.min(Math.max(half, FLOOR), CEILING) + 1e-12 * size;
}

/** The most decimals (1 up to `typed`) to which `off` is still within half a unit; 0 if none. */
function agreeingDecimals(off: number, typed: number, truth: number): number {
  const slack = 1e-12 * Math.max(1, Math.abs(truth));
  for (let k = typed; k >= 1; k--) if (off <= 0.5 * 10 ** -k + slack) return k;
  return 0;
}

/**
 * Whether `typed` is `truth` with its digits after the `decimals`-th cut off, as a
 * calculator's display cuts them (0.353 for 0.35355), rather than a rounding gone wrong
 * (0.708 for 0.70711).
 */
function isCutOff(typed: number, truth: number, decimals: number): boolean {
  // Cut in decimal, on the digits as written: 0.29 · 100 is 28.999999999999996 in doubles.
  const [whole, fraction = ""] = Math.abs(truth)
    .toFixed(Math.min(100, decimals + 12))
    .split(".");
  const cut = Math.sign(truth) * Number(`${whole}.${fraction.slice(0, decimals)}`);
  return Math.abs(typed - cut) <= 1e-3 * 10 ** -decimals;
}

/** The typed components against the true ones, component by component. */
export function compare(
  typed: readonly TypedNumber[],
  truth: readonly number[],
  exact: ExactTolerance = EXACT_TOLERANCE,
): Agreement {
  let coarse: Extract<Agreement, { kind: "coarse" }> | undefined;
  for (let n = 0; n < typed.length; n++) {
    const t = typed[n]!;
    const v = truth[n] ?? 0;
    const off = Math.abs(t.value - v);
    if (off <= tolerance(t, v, exact)) continue;
    const k = t.decimals === undefined ? 0 : agreeingDecimals(off, t.decimals, v);
    if (k === 0) return { kind: "wrong", component: n };
    // Cut off, and not also the rounding (0.61 for 0.6124 is both): nothing to round better.
    const cutOff =
      t.decimals !== undefined && off > 0.5 * 10 ** -t.decimals && isCutOff(t.value, v, t.decimals);
    if (!coarse || k < coarse.decimals) {
      coarse = { kind: "coarse", decimals: k, typed: t.decimals ?? 0, cutOff, component: n };
    }
  }
  return coarse ?? { kind: "right" };
}

/** Whether the typed answer is `truth`, to the precision typed. */
export function agrees(
  typed: readonly TypedNumber[],
  truth: readonly number[],
  exact: ExactTolerance = EXACT_TOLERANCE,
): boolean {
  return compare(typed, truth, exact).kind === "right";
}

/**
 * Whether the typed answer is what `truth` gives rounded to the decimals typed: right, or
 * coarse with every component within half a unit in its own last digit. Such an answer
 * cannot be told apart from the truth at that precision, so it is never diagnosed as a
 * mistake whose value happens to round the same way (a checker asks this first). A whole
 * number is no rounding ("1" for 0.6 is not 1 decimal of it): it is held as 0.000 would be.
 */
export function roundsFrom(
  typed: readonly TypedNumber[],
  truth: readonly number[],
  exact: ExactTolerance = EXACT_TOLERANCE,
): boolean {
  return typed.every((t, n) => {
    const v = truth[n] ?? 0;
    const off = Math.abs(t.value - v);
    if (off <= tolerance(t, v, exact)) return true;
    return (
      t.decimals !== undefined &&
      t.decimals >= 1 &&
      off <= 0.5 * 10 ** -t.decimals + 1e-12 * Math.max(1, Math.abs(v))
    );
  });
}

/** What to tell a student whose answer is right but too rough: "Right to 2 decimals: give 3." */
export function coarseText(a: {
  readonly decimals: number;
  readonly typed: number;
  readonly cutOff: boolean;
}): string {
  const plural = (n: number): string => `${n} decimal${n === 1 ? "" : "s"}`;
  const notTyped = `Right to ${plural(a.decimals)}, not to the ${plural(a.typed)} typed: keep more digits while working`;
  if (a.cutOff) return `${notTyped}, and round the last one, not cut it off.`;
  // Enough decimals typed, the last of them wrong: more of them would not help.
  return a.typed >= NEEDED_DECIMALS
    ? `${notTyped}.`
    : `Right to ${plural(a.decimals)}: give ${NEEDED_DECIMALS}.`;
}

/* ---------------------------------------------------------------- reading typed answers */

/** The additive terms of an expression: a − b + c is a, b, c (signs do not change a precision). */
function terms(e: Expr): Expr[] {
  if (e.type === "binary" && (e.op === "+" || e.op === "-")) return [...terms(e.left), ...terms(e.right)];
  if (e.type === "neg") return terms(e.arg);
  return [e];
}

/**
 * The precision of each of the `n` components of one expression in i, j, k such as
 * "0.612 + 0.354i + …": each component is as precise as the terms that land in it; a
 * component no term lands in was not typed and is exactly 0.
 */
function componentPrecisions(e: Expr, n: number): (number | undefined)[] {
  const out: (number | undefined | null)[] = new Array<null>(n).fill(null);
  for (const term of terms(e)) {
    const q = evaluate(term);
    const p = precisionOf(term);
    [q.w, q.x, q.y, q.z].slice(0, n).forEach((v, c) => {
      if (v === 0) return;
      const before = out[c];
      out[c] =
        before === null ? p : before === undefined ? p : p === undefined ? before : Math.min(before, p);
    });
  }
  return out.map((p) => (p === null ? undefined : p));
}

function typedList(values: readonly number[], precisions: readonly (number | undefined)[]): TypedNumber[] {
  return values.map((value, n) => {
    const decimals = precisions[n];
    return decimals === undefined ? { value } : { value, decimals };
  });
}

/** A real number as parseNumber reads it, with its precision. Throws parse.ts's errors. */
export function readNumber(text: string): TypedNumber {
  const value = parseNumber(text);
  const [e] = parseList(text, { single: true });
  return typedList([value], [e ? precisionOf(e) : undefined])[0]!;
}

/** A quaternion (w, x, y, z) as parseQuat reads it, with the precision of each component. */
export function readQuat(text: string): TypedNumber[] {
  const q = parseQuat(text);
  const items = parseQuatSyntax(text);
  const precisions = items.length === 1 ? componentPrecisions(items[0]!, 4) : items.map(precisionOf);
  return typedList([q.w, q.x, q.y, q.z], precisions);
}

/** A vector (x, y, z) as parseVec3 reads it, with the precision of each component. */
export function readVec3(text: string): TypedNumber[] {
  const v = parseVec3(text);
  return typedList([v.x, v.y, v.z], parseList(text).map(precisionOf));
}

/** A complex number a + bi as parseComplex reads it: (re, im), each with its precision. */
export function readComplex(text: string): TypedNumber[] {
  const z = parseComplex(text);
  const [e] = parseList(text, { single: true });
  return typedList([z.re, z.im], e ? componentPrecisions(e, 2) : []);
}

/** The values alone. */
export function values(typed: readonly TypedNumber[]): number[] {
  return typed.map((t) => t.value);
}

/** −typed, keeping each precision. */
export function negated(typed: readonly TypedNumber[]): TypedNumber[] {
  return typed.map((t) => ({ ...t, value: t.value === 0 ? 0 : -t.value }));
}

/** The tree with every sin, cos and tan of a bare number read in degrees; undefined if there is none. */
function trigToDegrees(e: Expr): Expr | undefined {
  const again = (x: Expr): Expr => trigToDegrees(x) ?? x;
  switch (e.type) {
    case "num":
    case "pi":
    case "unit":
      return undefined;
    case "call": {
      const arg = again(e.arg);
      if (e.name !== "sqrt" && arg.type !== "deg" && !mentionsPi(arg)) {
        return { ...e, arg: { type: "deg", arg, start: arg.start, end: arg.end } };
      }
      return arg === e.arg ? undefined : { ...e, arg };
    }
    case "neg":
    case "deg": {
      const arg = trigToDegrees(e.arg);
      return arg ? { ...e, arg } : undefined;
    }
    case "pow": {
      const base = trigToDegrees(e.base);
      const exponent = trigToDegrees(e.exponent);
      return base || exponent ? { ...e, base: base ?? e.base, exponent: exponent ?? e.exponent } : undefined;
    }
    case "binary": {
      const left = trigToDegrees(e.left);
      const right = trigToDegrees(e.right);
      return left || right ? { ...e, left: left ?? e.left, right: right ?? e.right } : undefined;
    }
  }
}

/** cos(π/4) is in radians on purpose. */
function mentionsPi(e: Expr): boolean {
  switch (e.type) {
    case "pi":
      return true;
    case "num":
    case "unit":
      return false;
    case "neg":
    case "deg":
    case "call":
      return mentionsPi(e.arg);
    case "pow":
      return mentionsPi(e.base) || mentionsPi(e.exponent);
    case "binary":
      return mentionsPi(e.left) || mentionsPi(e.right);
  }
}

/**
 * What the typed quaternion or complex number would be with "cos(45)" read as cos(45°):
 * the components, or undefined when no sin, cos or tan of a bare number was typed. For the
 * hint on a calculator left in radians. Throws parse.ts's errors on unreadable text.
 */
export function trigInDegrees(text: string, shape: "quaternion" | "complex"): number[] | undefined {
  const items = shape === "quaternion" ? parseQuatSyntax(text) : parseList(text, { single: true });
  const changed = items.map(trigToDegrees);
  if (changed.every((c) => c === undefined)) return undefined;
  const trees = items.map((e, n) => changed[n] ?? e);
  try {
    if (trees.length === 1) {
      const q = evaluate(trees[0]!);
      return shape === "quaternion" ? [q.w, q.x, q.y, q.z] : [q.w, q.x];
    }
    return trees.map((e) => evaluate(e).w);
  } catch {
    // In degrees the text may divide by zero (tan(90°)): then it was not meant so.
    return undefined;
  }
}

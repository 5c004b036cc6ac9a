/**
 * Reading what a student types: numbers, vectors and quaternions (w first).
 *
 * Accepted, for example:
 *   (√2/2, 0, 0, √2/2)      sqrt(2)/2 0 0 sqrt(2)/2      1/2, 1/2, 1/2, 1/2
 *   0.5 + 0.5i - 0.5j + 0.5k      cos(45°) + sin(45°)k      (1 + i)(1 + j)/2
 *   (0,5; 0,5; 0,5; 0,5)      −(√2/2, 1/2, 1/2, 0)      ½ + ½i + ½j + ½k      45º
 * Numbers may use − (U+2212), ·, ×, ÷, π or pi, ° (or º, the key of Spanish keyboards), ²,
 * √, sqrt, sin, cos, tan and ½ ⅓ ⅔ ¼ ¾.
 *
 * Decimal commas, as written in Catalonia and Spain: a comma between two digits is a decimal
 * comma wherever it cannot separate anything (a single number or complex number: "20,0")
 * and wherever ";" separates the components ("0,707; 0; 0; 0,707"). In a list without ";"
 * the comma separates, and a refusal of such a list says how to write decimal commas.
 *
 * parseQuatExact and parseNumberExact evaluate the same tree in ./exact's field (rationals
 * and square roots of rationals) where every step stays in it, for display without rounding.
 *
 * Text is parsed into a small syntax tree first and evaluated second, so that the same
 * tree can also be evaluated exactly (lesson 2's calculator). Every failure is a
 * SyntaxError or a RangeError subclass that carries the position of the fault
 * (`start`, `end`: offsets into the text) and says in words what is wrong and where;
 * no function here returns a non-finite number.
 */
import type { Exact, ExactQuat } from "./exact";
import {
  E0,
  E1,
  eDiv,
  eIsRational,
  eIsZero,
  eMul,
  eQuat,
  eqAdd,
  eqIsReal,
  eqMul,
  eqNeg,
  eqSub,
  rational,
  sqrtOf,
} from "./exact";
import type { Complex } from "./complex";
import { complex } from "./complex";
import type { Quat } from "./quat";
import { mul as qmul, quat } from "./quat";
import type { Vec3 } from "./vec3";
import { vec3 } from "./vec3";

/** Input longer than this is refused before parsing: nobody types it, and a hostile URL could. */
export const MAX_INPUT_LENGTH = 500;
/** Deeper nesting than this is refused rather than risking the call stack on hostile input. */
export const MAX_DEPTH = 64;

interface Located {
  readonly start: number;
  readonly end: number;
}

export class InputSyntaxError extends SyntaxError implements Located {
  constructor(
    message: string,
    readonly start: number,
    readonly end: number,
  ) {
    super(message);
    this.name = "SyntaxError";
  }
}

export class InputRangeError extends RangeError implements Located {
  constructor(
    message: string,
    readonly start: number,
    readonly end: number,
  ) {
    super(message);
    this.name = "RangeError";
  }
}

/* ---------------------------------------------------------------- tokens */

type TokenKind = "num" | "name" | "op" | "open" | "close" | "comma" | "end";

interface Token extends Located {
  readonly kind: TokenKind;
  readonly text: string;
  /** The characters as typed, for messages: "×" where `text` is "*", "PI" where it is "pi". */
  readonly source: string;
  /** Whitespace stands right before / right after it: lists are split on that. */
  readonly spaceBefore: boolean;
  readonly spaceAfter: boolean;
}

const OPERATORS: Readonly<Record<string, string>> = {
  "+": "+",
  "-": "-",
  "\u2212": "-", // − minus sign
  "\u2013": "-", // – en dash, which word processors put in for a minus
  "*": "*",
  "\u00b7": "*", // ·
  "\u22c5": "*", // ⋅
  "\u00d7": "*", // ×
  "/": "/",
  "\u00f7": "/", // ÷
  "^": "^",
  "\u221a": "√",
  "\u00b0": "°",
  "\u00ba": "°", // º, the ordinal indicator: the degree key of Spanish and Catalan keyboards
  "\u00b2": "²",
  "\u00b3": "³",
};

const FUNCTIONS = new Set(["sqrt", "sin", "cos", "tan"]);

/** The vulgar fractions a keyboard or a copied text may give, as numerator and denominator. */
const VULGAR: Readonly<Record<string, readonly [string, string]>> = {
  "\u00bd": ["1", "2"], // ½
  "\u2153": ["1", "3"], // ⅓
  "\u2154": ["2", "3"], // ⅔
  "\u00bc": ["1", "4"], // ¼
  "\u00be": ["3", "4"], // ¾
};

/** Plain decimals, and with `decimalComma` also "0,707": the comma only between two digits. */
const NUMBER = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+\-\u2212\u2013]?\d+)?/u;
const NUMBER_OR_COMMA = /^(?:\d+(?:,\d+|\.\d*)?|\.\d+)(?:[eE][+\-\u2212\u2013]?\d+)?/u;

function isSpace(c: string): boolean {
  return /\s/u.test(c);
}

const CLOSING: Readonly<Record<string, string>> = { "(": ")", "[": "]" };

/** Every bracket must be closed, by its own kind: "(1, 2" and "(1, 2]" are refused here. */
function checkBrackets(
  tokens: readonly { kind: TokenKind; text: string; start: number; end: number }[],
): void {
  const open: { text: string; start: number; end: number }[] = [];
  for (const t of tokens) {
    if (t.kind === "open") open.push(t);
    else if (t.kind === "close") {
      const o = open.pop();
      if (!o) {
        throw new InputSyntaxError(
          `"${t.text}" at character ${t.start + 1} closes a bracket that was never opened`,
          t.start,
          t.end,
        );
      }
      if (CLOSING[o.text] !== t.text) {
        throw new InputSyntaxError(
          `"${t.text}" at character ${t.start + 1} does not match the "${o.text}" at character ${o.start + 1}: close it with "${CLOSING[o.text] ?? ""}"`,
          t.start,
          t.end,
        );
      }
    }
  }
  const unclosed = open.pop();
  if (unclosed) {
    throw new InputSyntaxError(
      `the "${unclosed.text}" at character ${unclosed.start + 1} is never closed`,
      unclosed.start,
      unclosed.end,
    );
  }
}

/**
 * `decimalComma`: "0,5" is one number, and only ";" separates. Otherwise "," and ";" both do.
 */
function tokenize(text: string, decimalComma: boolean): Token[] {
  const raw: { kind: TokenKind; text: string; start: number; end: number }[] = [];
  let i = 0;
  while (i < text.length) {
    const c = text[i]!;
    if (isSpace(c)) {
      i++;
      continue;
    }
    const start = i;
    const number = (decimalComma ? NUMBER_OR_COMMA : NUMBER).exec(text.slice(i));
    if (number) {
      i += number[0].length;
      raw.push({
        kind: "num",
        text: number[0].replace(/[\u2212\u2013]/u, "-").replace(",", "."),
        start,
        end: i,
      });
      continue;
    }
    const vulgar = VULGAR[c];
    if (vulgar) {
      const before = raw[raw.length - 1];
      // "2½" is 2.5 to a reader but would be 2·½ here: refused rather than read as 1.
      if (before && before.kind === "num" && before.end === start) {
        throw new InputSyntaxError(
          `"${text.slice(before.start, start + 1)}" at character ${before.start + 1} mixes a whole number and a fraction: write ${before.text} + ${c}`,
          before.start,
          start + 1,
        );
      }
      // ½ is read as the bracketed (1/2), every token spanning the one character.
      i++;
      const [n, d] = vulgar;
      raw.push(
        { kind: "open", text: "(", start, end: i },
        { kind: "num", text: n, start, end: i },
        { kind: "op", text: "/", start, end: i },
        { kind: "num", text: d, start, end: i },
        { kind: "close", text: ")", start, end: i },
      );
      continue;
    }
    if (c === "π") {
      i++;
      raw.push({ kind: "name", text: "π", start, end: i });
      continue;
    }
    const word = /^[A-Za-z]+/u.exec(text.slice(i));
    if (word) {
      // "sqrt2", "2pi", "ij": split a run of letters into the known names it is made of.
      let w = word[0].toLowerCase();
      let at = i;
      while (w.length > 0) {
        const name = ["sqrt", "sin", "cos", "tan", "deg", "pi", "i", "j", "k"].find((n) => w.startsWith(n));
        if (!name) {
          throw new InputSyntaxError(
            `"${word[0]}" at character ${start + 1} is not something I can read: use numbers, π or pi, √ or sqrt, sin, cos, tan, and i, j, k`,
            start,
            start + word[0].length,
          );
        }
        raw.push({ kind: "name", text: name, start: at, end: at + name.length });
        at += name.length;
        w = w.slice(name.length);
      }
      i += word[0].length;
      continue;
    }
    if (c === "(" || c === "[") {
      raw.push({ kind: "open", text: c, start, end: ++i });
      continue;
    }
    if (c === ")" || c === "]") {
      raw.push({ kind: "close", text: c, start, end: ++i });
      continue;
    }
    const semicolons = decimalComma && text.includes(";");
    if (c === ";" || (c === "," && !semicolons)) {
      raw.push({ kind: "comma", text: ",", start, end: ++i });
      continue;
    }
    if (c === ",") {
      throw new InputSyntaxError(
        `the "," at character ${start + 1} is not a decimal comma (one between two digits, as in 0,5): with ";" between the components, a comma can only be a decimal comma`,
        start,
        start + 1,
      );
    }
    const op = OPERATORS[c];
    if (op !== undefined) {
      raw.push({ kind: "op", text: op, start, end: ++i });
      continue;
    }
    // A whole code point, so that an emoji is not cut in half; its code, in case it is invisible.
    const ch = String.fromCodePoint(text.codePointAt(i)!);
    const code = ch.codePointAt(0)!.toString(16).toUpperCase().padStart(4, "0");
    throw new InputSyntaxError(
      `the character "${ch}" (U+${code}) at character ${start + 1} has no meaning here`,
      start,
      start + ch.length,
    );
  }
  checkBrackets(raw);
  const tokens: Token[] = raw.map((t, n) => ({
    ...t,
    source: text.slice(t.start, t.end),
    spaceBefore: n > 0 && t.start > raw[n - 1]!.end,
    spaceAfter: n + 1 < raw.length && raw[n + 1]!.start > t.end,
  }));
  tokens.push({
    kind: "end",
    text: "",
    source: "",
    start: text.length,
    end: text.length,
    spaceBefore: false,
    spaceAfter: false,
  });
  return tokens;
}

/* ---------------------------------------------------------------- syntax tree */

export type Expr =
  | (Located & { readonly type: "num"; readonly value: number; readonly text: string })
  | (Located & { readonly type: "pi" })
  | (Located & { readonly type: "unit"; readonly name: "i" | "j" | "k" })
  | (Located & { readonly type: "neg"; readonly arg: Expr })
  | (Located & { readonly type: "deg"; readonly arg: Expr })
  | (Located & { readonly type: "call"; readonly name: "sqrt" | "sin" | "cos" | "tan"; readonly arg: Expr })
  | (Located & { readonly type: "pow"; readonly base: Expr; readonly exponent: Expr })
  | (Located & {
      readonly type: "binary";
      readonly op: "+" | "-" | "*" | "/";
      readonly left: Expr;
      readonly right: Expr;
      /** The operator's own position, for messages such as "division by zero". */
      readonly opStart: number;
    });

/** How the parts of a list are separated, which decides where whitespace ends a part. */
type Mode = "single" | "spaces";

class Parser {
  private pos = 0;
  private depth = 0;

  constructor(
    private readonly tokens: Token[],
    private mode: Mode,
  ) {}

  peek(): Token {
    return this.tokens[this.pos]!;
  }

  next(): Token {
    return this.tokens[this.pos++]!;
  }

  atEnd(): boolean {
    return this.peek().kind === "end";
  }

  /** Whitespace before a new operand ends a list item: "1 -2 3 4" is four numbers. */
  private endsItem(t: Token): boolean {
    return this.mode === "spaces" && t.spaceBefore;
  }

  /** Counts one level of recursion, refusing more than MAX_DEPTH; `leave` undoes it. */
  private enter(t: Located): void {
    if (++this.depth > MAX_DEPTH) {
      throw new InputRangeError(
        `the input nests too deeply at character ${t.start + 1} (more than ${MAX_DEPTH} levels)`,
        t.start,
        t.end,
      );
    }
  }

  private leave(): void {
    this.depth--;
  }

  expr(): Expr {
    this.enter(this.peek());
    let left = this.term();
    for (;;) {
      const t = this.peek();
      if (t.kind !== "op" || (t.text !== "+" && t.text !== "-")) break;
      // In a space-separated list, " -2" (space before, none after) starts the next item.
      if (this.endsItem(t) && !t.spaceAfter) break;
      this.next();
      const right = this.term();
      left = { type: "binary", op: t.text, left, right, opStart: t.start, start: left.start, end: right.end };
    }
    this.leave();
    return left;
  }

  private startsOperand(t: Token): boolean {
    return t.kind === "num" || t.kind === "name" || t.kind === "open" || (t.kind === "op" && t.text === "√");
  }

  private term(): Expr {
    let left = this.unary();
    for (;;) {
      const t = this.peek();
      if (t.kind === "op" && (t.text === "*" || t.text === "/")) {
        this.next();
        const right = this.unary();
        left = {
          type: "binary",
          op: t.text,
          left,
          right,
          opStart: t.start,
          start: left.start,
          end: right.end,
        };
        continue;
      }
      // Implicit multiplication: 2π, 3i, √2 k, (1 + i)(1 + j). Not "1 2", which is a typo
      // or a list, and not across a space in a space-separated list.
      if (this.startsOperand(t) && t.kind !== "num" && !this.endsItem(t)) {
        const right = this.unary();
        left = { type: "binary", op: "*", left, right, opStart: t.start, start: left.start, end: right.end };
        continue;
      }
      break;
    }
    return left;
  }

  private unary(): Expr {
    const t = this.peek();
    if (t.kind === "op" && (t.text === "-" || t.text === "+")) {
      this.next();
      this.enter(t);
      const arg = this.unary();
      this.leave();
      return t.text === "-" ? { type: "neg", arg, start: t.start, end: arg.end } : arg;
    }
    return this.power();
  }

  private power(): Expr {
    const base = this.postfix();
    const t = this.peek();
    if (t.kind === "op" && t.text === "^") {
      this.next();
      this.enter(t);
      const exponent = this.unary();
      this.leave();
      return { type: "pow", base, exponent, start: base.start, end: exponent.end };
    }
    return base;
  }

  private postfix(): Expr {
    let e = this.primary();
    for (;;) {
      const t = this.peek();
      if ((t.kind === "op" && t.text === "°") || (t.kind === "name" && t.text === "deg")) {
        if (e.type === "deg") {
          throw new InputSyntaxError(
            `"${t.source}" at character ${t.start + 1} comes after an angle that is already in degrees`,
            t.start,
            t.end,
          );
        }
        this.next();
        e = { type: "deg", arg: e, start: e.start, end: t.end };
      } else if (t.kind === "op" && (t.text === "²" || t.text === "³")) {
        this.next();
        const value = t.text === "²" ? 2 : 3;
        const exponent: Expr = { type: "num", value, text: String(value), start: t.start, end: t.end };
        e = { type: "pow", base: e, exponent, start: e.start, end: t.end };
      } else {
        return e;
      }
    }
  }

  private primary(): Expr {
    const t = this.next();
    switch (t.kind) {
      case "num": {
        const value = Number(t.text);
        if (!Number.isFinite(value)) {
          throw new InputRangeError(`the number at character ${t.start + 1} is too large`, t.start, t.end);
        }
        return { type: "num", value, text: t.text, start: t.start, end: t.end };
      }
      case "name": {
        if (t.text === "pi" || t.text === "π") return { type: "pi", start: t.start, end: t.end };
        if (t.text === "i" || t.text === "j" || t.text === "k") {
          return { type: "unit", name: t.text, start: t.start, end: t.end };
        }
        if (FUNCTIONS.has(t.text)) {
          const name = t.text as "sqrt" | "sin" | "cos" | "tan";
          const open = this.peek();
          if (open.kind !== "open") {
            if (name === "sqrt") {
              this.enter(t);
              const arg = this.postfix();
              this.leave();
              return { type: "call", name, arg, start: t.start, end: arg.end };
            }
            throw new InputSyntaxError(
              `${name} at character ${t.start + 1} needs its argument in brackets, as in ${name}(45°)`,
              t.start,
              t.end,
            );
          }
          const arg = this.bracketed();
          return { type: "call", name, arg, start: t.start, end: arg.end };
        }
        throw new InputSyntaxError(
          `"${t.source}" at character ${t.start + 1} must follow a number`,
          t.start,
          t.end,
        );
      }
      case "op":
        if (t.text === "√") {
          this.enter(t);
          const arg = this.postfix();
          this.leave();
          return { type: "call", name: "sqrt", arg, start: t.start, end: arg.end };
        }
        throw new InputSyntaxError(
          `a number is missing before "${t.source}" at character ${t.start + 1}`,
          t.start,
          t.end,
        );
      case "open":
        this.pos--;
        return this.bracketed();
      case "close":
        throw new InputSyntaxError(
          `"${t.text}" at character ${t.start + 1} closes a bracket that was never opened`,
          t.start,
          t.end,
        );
      case "comma":
        throw new InputSyntaxError(
          `a number is missing before the "," at character ${t.start + 1}`,
          t.start,
          t.end,
        );
      case "end": {
        // unwrap() turns the bracket closing the whole input into the end: "(1, )".
        if (t.text !== "") {
          throw new InputSyntaxError(
            `a number is missing before the "${t.text}" at character ${t.start + 1}`,
            t.start,
            t.end,
          );
        }
        const before = this.tokens[this.pos - 2];
        if (!before) throw new InputSyntaxError("nothing was typed", 0, t.start);
        throw new InputSyntaxError(
          `the input ends too early: a number is missing after the "${before.source}" at character ${before.start + 1}`,
          before.start,
          before.end,
        );
      }
    }
  }

  private bracketed(): Expr {
    const open = this.next();
    const inner = this.withSingleMode(() => this.expr());
    const close = this.next();
    if (close.kind !== "close") {
      throw new InputSyntaxError(
        close.kind === "end"
          ? `the "${open.text}" at character ${open.start + 1} is never closed`
          : `expected "${CLOSING[open.text] ?? ")"}" at character ${close.start + 1}, to close the "${open.text}" at character ${open.start + 1}`,
        close.kind === "end" ? open.start : close.start,
        close.kind === "end" ? open.end : close.end,
      );
    }
    return { ...inner, start: open.start, end: close.end };
  }

  /** Inside brackets, spaces separate nothing: "(1 + 2)" in a list is one item. */
  private withSingleMode<T>(f: () => T): T {
    const saved = this.mode;
    this.mode = "single";
    try {
      return f();
    } finally {
      this.mode = saved;
    }
  }
}

/* ---------------------------------------------------------------- evaluation */

function fail(message: string, at: Located): never {
  throw new InputRangeError(message, at.start, at.end);
}

function finite(q: Quat, at: Located): Quat {
  if (Number.isFinite(q.w) && Number.isFinite(q.x) && Number.isFinite(q.y) && Number.isFinite(q.z)) return q;
  fail(`the value at characters ${at.start + 1}–${at.end} is too large to compute`, at);
}

function isReal(q: Quat): boolean {
  return q.x === 0 && q.y === 0 && q.z === 0;
}

function real(e: Expr, what: string): number {
  const q = evaluate(e);
  if (!isReal(q)) fail(`${what} at character ${e.start + 1} must be a real number, without i, j or k`, e);
  return q.w;
}

const UNITS = { i: quat(0, 1, 0, 0), j: quat(0, 0, 1, 0), k: quat(0, 0, 0, 1) } as const;

/** Evaluates a syntax tree in floating point, with i, j, k multiplied by Hamilton's rules. */
export function evaluate(e: Expr): Quat {
  switch (e.type) {
    case "num":
      return quat(e.value, 0, 0, 0);
    case "pi":
      return quat(Math.PI, 0, 0, 0);
    case "unit":
      return UNITS[e.name];
    case "neg": {
      const a = evaluate(e.arg);
      return quat(-a.w, -a.x, -a.y, -a.z);
    }
    case "deg":
      // x/180·π, not x·π/180: the product overflows for x near 1e308. Both give the same
      // doubles for 30°, 45°, 60°, 90°, 180° and the like.
      return finite(quat((real(e.arg, "an angle in degrees") / 180) * Math.PI, 0, 0, 0), e);
    case "call": {
      const x = real(e.arg, `the argument of ${e.name}`);
      if (e.name === "sqrt") {
        if (x < 0) fail(`the square root at character ${e.start + 1} is of a negative number (${x})`, e);
        return quat(Math.sqrt(x), 0, 0, 0);
      }
      const v = e.name === "sin" ? Math.sin(x) : e.name === "cos" ? Math.cos(x) : Math.tan(x);
      return finite(quat(v, 0, 0, 0), e);
    }
    case "pow": {
      const n = real(e.exponent, "an exponent");
      const b = evaluate(e.base);
      if (isReal(b)) {
        if (b.w === 0 && n < 0) fail(`the power at character ${e.start + 1} divides by zero`, e);
        const v = Math.pow(b.w, n);
        if (Number.isNaN(v)) fail(`the power at character ${e.start + 1} has no real value`, e);
        return finite(quat(v, 0, 0, 0), e);
      }
      if (!Number.isInteger(n) || n < 0 || n > 64) {
        fail(
          `a quaternion can be raised only to a whole power from 0 to 64 (at character ${e.exponent.start + 1})`,
          e.exponent,
        );
      }
      let r = quat(1, 0, 0, 0);
      for (let m = 0; m < n; m++) r = qmul(r, b);
      return finite(r, e);
    }
    case "binary": {
      const a = evaluate(e.left);
      const b = evaluate(e.right);
      switch (e.op) {
        case "+":
          return finite(quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z), e);
        case "-":
          return finite(quat(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z), e);
        case "*":
          return finite(qmul(a, b), e);
        case "/": {
          const at = { start: e.opStart, end: e.opStart + 1 };
          // p/q could mean p q⁻¹ or q⁻¹ p, which differ: only real divisors are allowed.
          if (!isReal(b))
            fail(
              `division by a quaternion at character ${e.opStart + 1} is ambiguous: multiply by its inverse instead`,
              at,
            );
          if (b.w === 0) fail(`division by zero at character ${e.opStart + 1}`, at);
          return finite(quat(a.w / b.w, a.x / b.w, a.y / b.w, a.z / b.w), e);
        }
      }
    }
  }
}

/* ---------------------------------------------------------------- exact evaluation */

/** A step leaves the exact field (π, sin, °, a root of a root): the value has no exact form here. */
class NotExact extends Error {}

/** Beyond this exponent a power is not kept exact: 2^4096 is already past MAX_MAGNITUDE in ./exact. */
const MAX_EXACT_EXPONENT = 4096;
/** A decimal exponent beyond this (1e-5000) would make a denominator past ./exact's size bound. */
const MAX_EXACT_DECIMAL_EXPONENT = 1000;

const EXACT_UNITS = {
  i: eQuat(E0, E1, E0, E0),
  j: eQuat(E0, E0, E1, E0),
  k: eQuat(E0, E0, E0, E1),
} as const;

function realQuat(x: Exact): ExactQuat {
  return eQuat(x, E0, E0, E0);
}

/** A number token's text ("0.5", "1e-3", "2.", ".25") as the rational it denotes. */
function exactNumber(text: string): Exact {
  const m = /^(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?$/u.exec(text);
  if (!m) throw new NotExact();
  const exponent = Number(m[3] ?? "0");
  if (Math.abs(exponent) > MAX_EXACT_DECIMAL_EXPONENT) throw new NotExact();
  const fraction = m[2] ?? "";
  const digits = BigInt(`${m[1] ?? ""}${fraction}` || "0");
  const scale = exponent - fraction.length;
  return scale >= 0 ? rational(digits * 10n ** BigInt(scale)) : rational(digits, 10n ** BigInt(-scale));
}

function realExact(e: Expr): Exact {
  const q = evaluateExact(e);
  if (!eqIsReal(q)) throw new NotExact();
  return q.w;
}

function divideExact(a: Exact, b: Exact): Exact {
  const v = eDiv(a, b);
  if (!v) throw new NotExact();
  return v;
}

function powerExact<T>(base: T, n: number, one: T, times: (a: T, b: T) => T): T {
  let result = one;
  let square = base;
  for (let m = n; m > 0; m >>= 1) {
    if (m & 1) result = times(result, square);
    if (m > 1) square = times(square, square);
  }
  return result;
}

/**
 * Evaluates a syntax tree exactly, or throws NotExact (or ./exact's RangeError for a value
 * too large to keep). Called only on trees that `evaluate` accepted, so the faults a
 * student is told about have already been found and said there.
 */
function evaluateExact(e: Expr): ExactQuat {
  switch (e.type) {
    case "num":
      return realQuat(exactNumber(e.text));
    case "pi":
    case "deg":
      throw new NotExact();
    case "unit":
      return EXACT_UNITS[e.name];
    case "neg":
      return eqNeg(evaluateExact(e.arg));
    case "call":
      if (e.name !== "sqrt") throw new NotExact();
      return realQuat(sqrtOf(realExact(e.arg)));
    case "pow": {
      const exponent = realExact(e.exponent);
      const t = exponent.terms[0];
      if (!eIsRational(exponent) || (t && t.d !== 1n)) throw new NotExact();
      const n = Number(t?.n ?? 0n);
      if (Math.abs(n) > MAX_EXACT_EXPONENT) throw new NotExact();
      const b = evaluateExact(e.base);
      if (!eqIsReal(b)) return powerExact(b, n, realQuat(E1), eqMul);
      const v = powerExact(b.w, Math.abs(n), E1, eMul);
      return realQuat(n < 0 ? divideExact(E1, v) : v);
    }
    case "binary": {
      const a = evaluateExact(e.left);
      const b = evaluateExact(e.right);
      switch (e.op) {
        case "+":
          return eqAdd(a, b);
        case "-":
          return eqSub(a, b);
        case "*":
          return eqMul(a, b);
        case "/": {
          if (!eqIsReal(b) || eIsZero(b.w)) throw new NotExact();
          const d = b.w;
          return eQuat(divideExact(a.w, d), divideExact(a.x, d), divideExact(a.y, d), divideExact(a.z, d));
        }
      }
    }
  }
}

/** Runs an exact evaluation, with undefined for a value outside the exact field. */
function tryExact<T>(f: () => T): T | undefined {
  try {
    return f();
  } catch (e) {
    if (e instanceof NotExact || e instanceof RangeError) return undefined;
    throw e;
  }
}

/* ---------------------------------------------------------------- entry points */

function prepare(text: string, decimalComma: boolean): Token[] {
  if (typeof text !== "string") throw new InputSyntaxError("expected text", 0, 0);
  if (text.length > MAX_INPUT_LENGTH) {
    throw new InputRangeError(
      `the input is too long: ${text.length} characters, at most ${MAX_INPUT_LENGTH} (the excess starts at character ${MAX_INPUT_LENGTH + 1})`,
      MAX_INPUT_LENGTH,
      text.length,
    );
  }
  return tokenize(text, decimalComma || text.includes(";"));
}

function hasTopLevel(tokens: Token[], pred: (t: Token) => boolean): boolean {
  let depth = 0;
  for (const t of tokens) {
    if (t.kind === "open") depth++;
    else if (t.kind === "close") depth--;
    else if (depth <= 0 && pred(t)) return true;
  }
  return false;
}

/** Strips one pair of brackets around the whole input: "(a, b, c, d)" and "[a b c d]". */
function unwrap(tokens: Token[]): Token[] {
  if (tokens.length < 3 || tokens[0]!.kind !== "open") return tokens;
  let depth = 0;
  for (let n = 0; n < tokens.length - 1; n++) {
    const t = tokens[n]!;
    if (t.kind === "open") depth++;
    else if (t.kind === "close" && --depth === 0) {
      if (n !== tokens.length - 2) return tokens; // "(1+i)(1+j)": the bracket closes early
      const close = tokens[n]!;
      // The closing bracket becomes the end, keeping its text for messages such as "(1, )".
      return [...tokens.slice(1, n), { ...close, kind: "end" }];
    }
  }
  return tokens;
}

/**
 * "−(a, b, c, d)": a minus before a bracket that holds the whole list, which negates each
 * item. Returns the list inside and the minus, or undefined when the input is not so.
 */
function negatedList(tokens: Token[]): { inner: Token[]; minus: Token } | undefined {
  const minus = tokens[0];
  if (!minus || minus.kind !== "op" || minus.text !== "-" || tokens[1]?.kind !== "open") return undefined;
  const rest = unwrap(tokens.slice(1));
  if (rest.length === tokens.length - 1) return undefined;
  // Only a list needs this: "−(1 + i)" is one negated expression, read as it always was.
  return hasTopLevel(rest, (t) => t.kind === "comma") ? { inner: rest, minus } : undefined;
}

/** How a list is read: `single` for parsers that take one item, where a comma can only be a decimal comma. */
interface ListOptions {
  readonly single?: boolean;
}

/** The parsed items of a list of expressions, separated by commas or by whitespace. */
export function parseList(text: string, options: ListOptions = {}): Expr[] {
  const all = prepare(text, options.single === true);
  const negated = negatedList(all);
  const inner = negated ? negated.inner : unwrap(all);
  const commas = hasTopLevel(inner, (t) => t.kind === "comma");
  const algebraic = inner.some(
    (t) => t.kind === "name" && (t.text === "i" || t.text === "j" || t.text === "k"),
  );
  const mode: Mode = commas || algebraic ? "single" : "spaces";
  const parser = new Parser(inner, mode);
  const items: Expr[] = [];
  for (;;) {
    items.push(parser.expr());
    const t = parser.peek();
    if (t.kind === "end") break;
    if (t.kind === "comma") {
      parser.next();
      continue;
    }
    if (mode === "spaces" && t.spaceBefore) continue;
    if (t.kind === "close") {
      throw new InputSyntaxError(
        `"${t.text}" at character ${t.start + 1} closes a bracket that was never opened`,
        t.start,
        t.end,
      );
    }
    throw new InputSyntaxError(
      t.kind === "num"
        ? `an operator (such as + or *) or a "," is missing before the number at character ${t.start + 1}`
        : `unexpected "${t.source}" at character ${t.start + 1}`,
      t.start,
      t.end,
    );
  }
  if (!negated) return items;
  const { minus } = negated;
  return items.map((arg) => ({ type: "neg", arg, start: minus.start, end: arg.end }));
}

/** "0,707": a comma between two digits, which a reader may have meant as a decimal comma. */
function hasDigitComma(text: string): boolean {
  return /\d,\d/u.test(text) && !text.includes(";");
}

const COMMA_NOTE =
  'If a comma is a decimal comma, separate the components with ";", as in (0,5; 0,5; 0,5; 0,5)';

/**
 * A list whose commas are used both ways: "0,5, 0,5" or "1,5, 2", a comma between two digits
 * (with no decimal point beside them, so possibly a decimal comma) and a comma followed by a
 * space (a separator). Whatever the count, either reading may be wrong, so it is refused.
 */
function checkMixedCommas(text: string): void {
  if (text.includes(";")) return;
  const decimal = /(?<![\d.])\d+(,)\d+(?![\d.])/u.exec(text);
  const separator = /,\s/u.exec(text);
  if (!decimal || !separator) return;
  const at = decimal.index + decimal[0].indexOf(",");
  throw new InputSyntaxError(
    `the "," at character ${at + 1} may be a decimal comma, but the "," at character ${separator.index + 1} separates components: the list is ambiguous. ${COMMA_NOTE}`,
    at,
    at + 1,
  );
}

/**
 * A list refused for its length or a missing operator, or read with commas used both ways,
 * when a comma in it may have been a decimal comma: say how to write one.
 */
function withCommaNote<T>(text: string, read: () => T): T {
  try {
    const value = read();
    // Read, but perhaps only because the count happened to match: "0,5, 0,5".
    checkMixedCommas(text);
    return value;
  } catch (e) {
    if (
      e instanceof InputSyntaxError &&
      hasDigitComma(text) &&
      /components? \(|were given|was given|is missing before the number/u.test(e.message)
    ) {
      throw new InputSyntaxError(`${e.message}. ${COMMA_NOTE}`, e.start, e.end);
    }
    throw e;
  }
}

/** Refuses a list of the wrong length, pointing at the extra items or after the last one. */
function checkCount(items: readonly Expr[], wanted: number, needs: string): void {
  if (items.length === wanted) return;
  const last = items[items.length - 1]!;
  if (items.length > wanted) {
    const extra = items[wanted]!;
    const which = items.length - wanted === 1 ? "the extra one starts" : "the extra ones start";
    throw new InputSyntaxError(
      `${needs}, but ${items.length} were given: ${which} at character ${extra.start + 1}`,
      extra.start,
      last.end,
    );
  }
  throw new InputSyntaxError(
    `${needs}, but only ${items.length} ${items.length === 1 ? "was" : "were"} given: another is needed after character ${last.end}`,
    last.start,
    last.end,
  );
}

/** −0 as 0: "−i" is (0, −1, 0, 0), not (−0, −1, −0, −0), which would display as "−0". */
function plain(v: number): number {
  return v === 0 ? 0 : v;
}

/** Whether i, j or k appears in the expression (whatever its value: "0i" and "i·i" count). */
function mentionsUnit(e: Expr): boolean {
  switch (e.type) {
    case "num":
    case "pi":
      return false;
    case "unit":
      return true;
    case "neg":
    case "deg":
    case "call":
      return mentionsUnit(e.arg);
    case "pow":
      return mentionsUnit(e.base) || mentionsUnit(e.exponent);
    case "binary":
      return mentionsUnit(e.left) || mentionsUnit(e.right);
  }
}

/**
 * A real number: "0.5", "−1/2", "√2/2", "sqrt(3)/2", "π/2", "pi/2", "90°" (= π/2: degrees
 * become radians), "cos(45°)", "1e-3".
 */
export function parseNumber(text: string): number {
  const items = parseList(text, { single: true });
  checkCount(items, 1, "expected one number");
  return plain(real(items[0]!, "the value"));
}

/** A vector: "x,y,z", "(1, 2, 3)", "1 0 -1", "√2/2, √2/2, 0". */
export function parseVec3(text: string): Vec3 {
  const items = withCommaNote(text, () => {
    const list = parseList(text);
    checkCount(list, 3, "a vector needs 3 components (x, y, z)");
    return list;
  });
  const [x, y, z] = items.map((e, n) => plain(real(e, `component ${"xyz"[n]}`))) as [number, number, number];
  return vec3(x, y, z);
}

/**
 * A quaternion, w first: four components "(w, x, y, z)" or "w x y z", or one expression in
 * i, j, k such as "0.5 + 0.5i − 0.5j + 0.5k". A single real number r is (r, 0, 0, 0).
 */
export function parseQuat(text: string): Quat {
  const q = evaluateQuatItems(parseQuatSyntax(text));
  return quat(plain(q.w), plain(q.x), plain(q.y), plain(q.z));
}

/**
 * The syntax of a quaternion: one expression in i, j, k, or its four components. The two
 * forms are not mixed: a component that mentions i, j or k is refused, even "0i".
 */
export function parseQuatSyntax(text: string): Expr[] {
  const algebraic = algebraicWithDecimalCommas(text);
  if (algebraic) return algebraic;
  const items = withCommaNote(text, () => {
    const list = parseList(text);
    if (list.length !== 1) checkCount(list, 4, "a quaternion needs 4 components (w, x, y, z)");
    return list;
  });
  if (items.length === 1) return items;
  items.forEach((e, n) => {
    if (mentionsUnit(e)) {
      throw new InputSyntaxError(
        `component ${"wxyz"[n]}, at character ${e.start + 1}, contains i, j or k: write either (w, x, y, z) or w + xi + yj + zk, not both`,
        e.start,
        e.end,
      );
    }
  });
  return items;
}

/**
 * "0,612 + 0,354i + 0,612j + 0,354k": one expression in i, j, k written with decimal commas,
 * which no comma in it can separate. Read so only when the whole text is then one such
 * expression: "1,2i,3,4" stays a list (and is refused as one), and every text read before
 * is read as before, since none of them has a comma between two digits inside one term.
 */
function algebraicWithDecimalCommas(text: string): Expr[] | undefined {
  if (!hasDigitComma(text) || !/[ijk]/iu.test(text)) return undefined;
  let items: Expr[];
  try {
    items = parseList(text, { single: true });
  } catch {
    return undefined;
  }
  return items.length === 1 && mentionsUnit(items[0]!) ? items : undefined;
}

/**
 * The exact value of a real number typed as parseNumber reads it: "√2/2", "0.5", "1/3";
 * undefined where it has none in ./exact's field ("π/2", "cos(45°)", "2^0.5"). Bad input
 * throws the same error as parseNumber.
 */
export function parseNumberExact(text: string): Exact | undefined {
  const items = parseList(text, { single: true });
  checkCount(items, 1, "expected one number");
  real(items[0]!, "the value");
  return tryExact(() => realExact(items[0]!));
}

/**
 * The exact value of a quaternion typed as parseQuat reads it: "(√2/2, 0, 0, √2/2)",
 * "1/2, 1/2, 1/2, 1/2", "0.5 + 0.5i − 0.5j + 0.5k"; undefined where a component has no
 * exact form here (π, sin, °, a non-integer power, a division by a sum of roots such as
 * 1/(1 + √2), or a divisor that is zero only exactly). Bad input throws the same error as
 * parseQuat, found by the same floating-point evaluation.
 */
export function parseQuatExact(text: string): ExactQuat | undefined {
  const items = parseQuatSyntax(text);
  evaluateQuatItems(items);
  return tryExact(() => {
    if (items.length === 1) return evaluateExact(items[0]!);
    const [w, x, y, z] = items.map(realExact) as [Exact, Exact, Exact, Exact];
    return eQuat(w, x, y, z);
  });
}

function evaluateQuatItems(items: Expr[]): Quat {
  if (items.length === 1) return evaluate(items[0]!);
  const [w, x, y, z] = items.map((e) => real(e, "a component")) as [number, number, number, number];
  return quat(w, x, y, z);
}

/** The first j or k in the expression, for refusing it in a complex number. */
function quaternionUnitIn(e: Expr): (Located & { readonly name: "j" | "k" }) | undefined {
  switch (e.type) {
    case "num":
    case "pi":
      return undefined;
    case "unit":
      return e.name === "i" ? undefined : { name: e.name, start: e.start, end: e.end };
    case "neg":
    case "deg":
    case "call":
      return quaternionUnitIn(e.arg);
    case "pow":
      return quaternionUnitIn(e.base) ?? quaternionUnitIn(e.exponent);
    case "binary":
      return quaternionUnitIn(e.left) ?? quaternionUnitIn(e.right);
  }
}

/**
 * A complex number a + bi, read as parseQuat reads a quaternion with i only: "0.5 + 0.866i",
 * "√3/2 + 1/2 i", "(1 − √3)/2 + (1 + √3)/2 i", "2i", "−1". The complex numbers are the
 * quaternions w + xi, so the same tree and the same evaluation serve (i² = −1 either way);
 * j and k are refused, as is a list such as "0.5, 0.866", which is a point, not a number.
 */
export function parseComplex(text: string): Complex {
  const items = parseList(text, { single: true });
  checkCount(items, 1, "expected one complex number, such as 0.5 + 0.866i");
  const e = items[0]!;
  const unit = quaternionUnitIn(e);
  if (unit) {
    throw new InputSyntaxError(
      `"${unit.name}" at character ${unit.start + 1} is a quaternion unit: a complex number is a + bi, with i alone`,
      unit.start,
      unit.end,
    );
  }
  const q = evaluate(e);
  return complex(plain(q.w), plain(q.x));
}

/** The position of a parse error, for underlining it in the input; undefined for others. */
export function errorSpan(e: unknown): Located | undefined {
  return e instanceof InputSyntaxError || e instanceof InputRangeError
    ? { start: e.start, end: e.end }
    : undefined;
}

/**
 * Exact arithmetic in the numbers the slides use: finite sums of rational multiples of
 * square roots of square-free integers, such as 1/2 + (√3/2)i's 1/2 and √3/2, or
 * √2/2 + √6/4. They are closed under +, − and ×; division is kept only where it stays
 * simple (a divisor of one term, see eDiv). Rationals are bigint fractions, so that
 * √2/2 · √2/2 is 1/2, not 0.5000000000000001.
 *
 * Values are immutable. An Exact is a list of terms c·√r with c ≠ 0, r square-free and
 * r = 1 for the rational part, sorted by r: two equal numbers have equal lists, because
 * the square roots of distinct square-free integers are linearly independent over ℚ.
 *
 * Exact quaternions are w FIRST, as on the slides and in ./quat.
 */
import type { Quat } from "./quat";
import { quat } from "./quat";

/** A fraction n/d in lowest terms with d > 0. */
interface Rational {
  readonly n: bigint;
  readonly d: bigint;
}

export interface ExactTerm {
  /** The rational coefficient, n/d in lowest terms with d > 0 and n ≠ 0. */
  readonly n: bigint;
  readonly d: bigint;
  /** The square-free radicand r ≥ 1 of the term (n/d)·√r; 1 for the rational part. */
  readonly r: bigint;
}

export interface Exact {
  /** The non-zero terms, by increasing radicand; empty for 0. */
  readonly terms: readonly ExactTerm[];
}

/**
 * Beyond this size a numerator or denominator is refused (RangeError): a typed number never
 * gets there, while a hostile "(1/3)^4096" would make every later step slow. Doubles
 * overflow long before (2^1024).
 */
const MAX_MAGNITUDE = 1n << 4096n;
/**
 * Beyond this many terms a value is refused (RangeError): products of sums of roots of
 * different primes double their terms each time, and the slides need at most two.
 */
export const MAX_TERMS = 64;
/**
 * Trial division by every integer up to this bound finds the square factors of any
 * radicand below its cube (1e15): what is left after it is 1, a prime, a product of two
 * distinct primes or a square, and a square is recognised by its integer square root.
 */
const TRIAL_LIMIT = 100_000n;

function abs(a: bigint): bigint {
  return a < 0n ? -a : a;
}

function gcd(a: bigint, b: bigint): bigint {
  a = abs(a);
  b = abs(b);
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
}

function tooLarge(): never {
  throw new RangeError("the number is too large to keep exact");
}

function ratio(n: bigint, d: bigint): Rational {
  if (d === 0n) throw new RangeError("division by zero");
  if (d < 0n) {
    n = -n;
    d = -d;
  }
  const g = gcd(n, d);
  const r = g > 1n ? { n: n / g, d: d / g } : { n, d };
  if (abs(r.n) > MAX_MAGNITUDE || r.d > MAX_MAGNITUDE) tooLarge();
  return r;
}

/** Builds an Exact from terms in any order, possibly repeated or zero. */
function fromTerms(terms: readonly ExactTerm[]): Exact {
  const byRadicand = new Map<bigint, Rational>();
  for (const t of terms) {
    const sum = byRadicand.get(t.r);
    byRadicand.set(t.r, sum ? ratio(sum.n * t.d + t.n * sum.d, sum.d * t.d) : { n: t.n, d: t.d });
  }
  const out: ExactTerm[] = [];
  for (const [r, c] of byRadicand) if (c.n !== 0n) out.push({ n: c.n, d: c.d, r });
  out.sort((a, b) => (a.r < b.r ? -1 : a.r > b.r ? 1 : 0));
  if (out.length > MAX_TERMS) {
    throw new RangeError(`the value has more than ${MAX_TERMS} terms: too complicated to keep exact`);
  }
  return Object.freeze({ terms: Object.freeze(out.map((t) => Object.freeze(t))) });
}

function toBigInt(v: number | bigint, what: string): bigint {
  if (typeof v === "bigint") return v;
  if (!Number.isSafeInteger(v)) throw new RangeError(`${what} must be a whole number, not ${v}`);
  return BigInt(v);
}

/** num/den exactly; whole numbers only (as number or bigint). RangeError for den = 0. */
export function rational(num: number | bigint, den: number | bigint = 1): Exact {
  const c = ratio(toBigInt(num, "the numerator"), toBigInt(den, "the denominator"));
  return c.n === 0n ? E0 : fromTerms([{ n: c.n, d: c.d, r: 1n }]);
}

export const E0: Exact = Object.freeze({ terms: Object.freeze([]) });
export const E1: Exact = rational(1);

/** ⌊√n⌋ for n ≥ 0, by Newton's method on bigints. */
function isqrt(n: bigint): bigint {
  if (n < 2n) return n;
  let x = BigInt(Math.floor(Math.sqrt(Number(n))));
  // The double's guess may be off either way for large n: Newton corrects it, then the
  // two loops settle it on the floor.
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x - 1n && y <= x + 1n) {
      x = y;
      break;
    }
    x = y;
  }
  while (x * x > n) x--;
  while ((x + 1n) * (x + 1n) <= n) x++;
  return x;
}

/** Factorings already done: the calculator re-reads its input on every keystroke. */
const squareFreeCache = new Map<bigint, [bigint, bigint]>();
/** Enough for every radicand of a page; beyond it the cache starts over rather than grow. */
const SQUARE_FREE_CACHE_SIZE = 256;

/** n = s²·r with r square-free: returns [s, r]. RangeError when n is too large to factor. */
function squareFree(n: bigint): [bigint, bigint] {
  const known = squareFreeCache.get(n);
  if (known) return known;
  if (squareFreeCache.size >= SQUARE_FREE_CACHE_SIZE) squareFreeCache.clear();
  const found = factorSquares(n);
  squareFreeCache.set(n, found);
  return found;
}

function factorSquares(n: bigint): [bigint, bigint] {
  let s = 1n;
  let r = 1n;
  let m = n;
  for (let p = 2n; p <= TRIAL_LIMIT && p * p <= m; p += p === 2n ? 1n : 2n) {
    let e = 0;
    while (m % p === 0n) {
      m /= p;
      e++;
    }
    for (let k = 0; k + 1 < e; k += 2) s *= p;
    if (e % 2 === 1) r *= p;
  }
  if (m > 1n) {
    const root = isqrt(m);
    if (root * root === m) s *= root;
    else if (m < TRIAL_LIMIT * TRIAL_LIMIT * TRIAL_LIMIT) r *= m;
    else throw new RangeError("the number under the square root is too large to keep exact");
  }
  return [s, r];
}

/** Whether `e` is rational (one term under √1, or 0). */
export function eIsRational(e: Exact): boolean {
  return e.terms.every((t) => t.r === 1n);
}

/**
 * √n of a non-negative rational (a whole number, or an Exact that is rational): √8 = 2√2,
 * √(1/2) = √2/2 (rationalized: √(a/b) = √(ab)/b). RangeError for a negative number, for an
 * irrational Exact (√√2 is not in this field) and for a radicand too large to factor.
 */
export function sqrtOf(n: number | bigint | Exact): Exact {
  let c: Rational;
  if (typeof n === "object") {
    if (!eIsRational(n)) throw new RangeError("the square root of an irrational number is not kept exact");
    const t = n.terms[0];
    c = t ? { n: t.n, d: t.d } : { n: 0n, d: 1n };
  } else {
    c = { n: toBigInt(n, "the radicand"), d: 1n };
  }
  if (c.n < 0n) throw new RangeError("the square root of a negative number is not real");
  if (c.n === 0n) return E0;
  const [s, r] = squareFree(c.n * c.d);
  return fromTerms([{ ...ratio(s, c.d), r }]);
}

export function eAdd(a: Exact, b: Exact): Exact {
  return fromTerms([...a.terms, ...b.terms]);
}

export function eNeg(a: Exact): Exact {
  return fromTerms(a.terms.map((t) => ({ n: -t.n, d: t.d, r: t.r })));
}

export function eSub(a: Exact, b: Exact): Exact {
  return eAdd(a, eNeg(b));
}

/** √a·√b for square-free a, b: with g = gcd(a, b), ab = g²·(a/g)(b/g), and (a/g)(b/g) is square-free. */
function mulTerms(s: ExactTerm, t: ExactTerm): ExactTerm {
  const g = gcd(s.r, t.r);
  const c = ratio(s.n * t.n * g, s.d * t.d);
  return { n: c.n, d: c.d, r: (s.r / g) * (t.r / g) };
}

export function eMul(a: Exact, b: Exact): Exact {
  const terms: ExactTerm[] = [];
  for (const s of a.terms) for (const t of b.terms) terms.push(mulTerms(s, t));
  return fromTerms(terms);
}

/**
 * a/b when b has a single term c√r: a·√r/(c·r). Undefined when b has two or more terms
 * (1/(1 + √2) would need rationalizing by conjugates, which this module does not do).
 * RangeError when b is 0.
 */
export function eDiv(a: Exact, b: Exact): Exact | undefined {
  if (b.terms.length === 0) throw new RangeError("division by zero");
  if (b.terms.length > 1) return undefined;
  const t = b.terms[0]!;
  const c = ratio(t.d, t.n * t.r);
  return eMul(a, fromTerms([{ n: c.n, d: c.d, r: t.r }]));
}

export function eIsZero(a: Exact): boolean {
  return a.terms.length === 0;
}

export function eEquals(a: Exact, b: Exact): boolean {
  return (
    a.terms.length === b.terms.length &&
    a.terms.every((s, n) => {
      const t = b.terms[n]!;
      return s.n === t.n && s.d === t.d && s.r === t.r;
    })
  );
}

function bitLength(a: bigint): number {
  return abs(a).toString(2).length;
}

/** Bits kept of a numerator or denominator beyond a double's range: rounding to 53 of them anyway. */
const KEPT_BITS = 1000;

/** n/d as a double, also when n or d alone is beyond a double's range (2^1024). */
function ratioToNumber(n: bigint, d: bigint): number {
  const a = Math.max(0, bitLength(n) - KEPT_BITS);
  const b = Math.max(0, bitLength(d) - KEPT_BITS);
  const mantissa = Number(n >> BigInt(a)) / Number(d >> BigInt(b));
  // 2^(a−b) in two halves, so that a power beyond the range does not overflow a product within it.
  const k = a - b;
  const half = Math.trunc(k / 2);
  return mantissa * 2 ** half * 2 ** (k - half);
}

export function eToNumber(a: Exact): number {
  let sum = 0;
  for (const t of a.terms) sum += ratioToNumber(t.n, t.d) * (t.r === 1n ? 1 : Math.sqrt(Number(t.r)));
  return sum;
}

/* ---------------------------------------------------------------- formatting */

/** One term without its sign, as text ("3√2/4") and TeX ("\tfrac{3\sqrt{2}}{4}"). */
function termMagnitude(t: ExactTerm): { text: string; tex: string } {
  const n = abs(t.n);
  const root = t.r === 1n ? { text: "", tex: "" } : { text: `√${t.r}`, tex: `\\sqrt{${t.r}}` };
  // "1√2" is written √2; a rational 1 stays 1.
  const top =
    root.text === ""
      ? { text: String(n), tex: String(n) }
      : n === 1n
        ? root
        : { text: `${n}${root.text}`, tex: `${n}${root.tex}` };
  if (t.d === 1n) return top;
  return { text: `${top.text}/${t.d}`, tex: `\\tfrac{${top.tex}}{${t.d}}` };
}

function format(a: Exact, minus: string, sep: { plus: string; minus: string }, key: "text" | "tex"): string {
  if (a.terms.length === 0) return "0";
  return a.terms
    .map((t, n) => {
      const m = termMagnitude(t)[key];
      if (n === 0) return t.n < 0n ? `${minus}${m}` : m;
      return `${t.n < 0n ? sep.minus : sep.plus}${m}`;
    })
    .join("");
}

/** TeX: "\tfrac{\sqrt{2}}{2}", "-\tfrac{1}{2}", "\tfrac{1}{2} + \tfrac{\sqrt{3}}{2}". */
export function eToTex(a: Exact): string {
  return format(a, "-", { plus: " + ", minus: " - " }, "tex");
}

/** Text, with the minus sign U+2212: "√2/2", "−1/2", "1/2 + √3/2". */
export function eToText(a: Exact): string {
  return format(a, "\u2212", { plus: " + ", minus: " \u2212 " }, "text");
}

/** Whether `a` is negative: exact for a single term, by its value otherwise. */
export function eIsNegative(a: Exact): boolean {
  if (a.terms.length <= 1) return (a.terms[0]?.n ?? 0n) < 0n;
  // Distinct roots never cancel exactly, and two doubles this far apart are not rounding.
  return eToNumber(a) < 0;
}

/* ---------------------------------------------------------------- quaternions */

/** An exact quaternion, w FIRST: w + xi + yj + zk. */
export interface ExactQuat {
  readonly w: Exact;
  readonly x: Exact;
  readonly y: Exact;
  readonly z: Exact;
}

export function eQuat(w: Exact, x: Exact, y: Exact, z: Exact): ExactQuat {
  return Object.freeze({ w, x, y, z });
}

export function eqAdd(p: ExactQuat, q: ExactQuat): ExactQuat {
  return eQuat(eAdd(p.w, q.w), eAdd(p.x, q.x), eAdd(p.y, q.y), eAdd(p.z, q.z));
}

export function eqSub(p: ExactQuat, q: ExactQuat): ExactQuat {
  return eQuat(eSub(p.w, q.w), eSub(p.x, q.x), eSub(p.y, q.y), eSub(p.z, q.z));
}

export function eqNeg(q: ExactQuat): ExactQuat {
  return eQuat(eNeg(q.w), eNeg(q.x), eNeg(q.y), eNeg(q.z));
}

export function eqConj(q: ExactQuat): ExactQuat {
  return eQuat(q.w, eNeg(q.x), eNeg(q.y), eNeg(q.z));
}

/** The same product as ./quat's mul, term for term (the slides' expanded form). */
export function eqMul(p: ExactQuat, q: ExactQuat): ExactQuat {
  const m = eMul;
  return eQuat(
    eSub(eSub(eSub(m(p.w, q.w), m(p.x, q.x)), m(p.y, q.y)), m(p.z, q.z)),
    eSub(eAdd(eAdd(m(p.w, q.x), m(p.x, q.w)), m(p.y, q.z)), m(p.z, q.y)),
    eAdd(eAdd(eSub(m(p.w, q.y), m(p.x, q.z)), m(p.y, q.w)), m(p.z, q.x)),
    eAdd(eSub(eAdd(m(p.w, q.z), m(p.x, q.y)), m(p.y, q.x)), m(p.z, q.w)),
  );
}

export function eqEquals(p: ExactQuat, q: ExactQuat): boolean {
  return eEquals(p.w, q.w) && eEquals(p.x, q.x) && eEquals(p.y, q.y) && eEquals(p.z, q.z);
}

export function eqIsReal(q: ExactQuat): boolean {
  return eIsZero(q.x) && eIsZero(q.y) && eIsZero(q.z);
}

/** |q|² = w² + x² + y² + z². */
export function eqNormSq(q: ExactQuat): Exact {
  return eAdd(eAdd(eMul(q.w, q.w), eMul(q.x, q.x)), eAdd(eMul(q.y, q.y), eMul(q.z, q.z)));
}

/**
 * q⁻¹ = q* ÷ |q|², when |q|² has a single term (a non-zero |q|² always has a positive rational
 * part, so that single term is rational); undefined otherwise, as for q = 1 + √2 + i.
 * RangeError for q = 0, which has no inverse.
 */
export function eqInverse(q: ExactQuat): ExactQuat | undefined {
  const n = eqNormSq(q);
  if (eIsZero(n)) throw new RangeError("0 has no inverse");
  const c = eqConj(q);
  const w = eDiv(c.w, n);
  const x = eDiv(c.x, n);
  const y = eDiv(c.y, n);
  const z = eDiv(c.z, n);
  return w && x && y && z ? eQuat(w, x, y, z) : undefined;
}

/** To ./quat's floating-point Quat. */
export function eqToQuat(q: ExactQuat): Quat {
  return quat(eToNumber(q.w), eToNumber(q.x), eToNumber(q.y), eToNumber(q.z));
}

/** 1 = (1, 0, 0, 0), the identity. */
export const EQ1: ExactQuat = eQuat(E1, E0, E0, E0);

interface QuatTerm {
  /** Written with a minus in front: a single negative term ("− (√2/2)i"); a sum keeps its signs inside. */
  readonly negative: boolean;
  /** The coefficient as written after that sign. */
  readonly c: Exact;
  /** A sum of several roots, which needs brackets before i, j or k. */
  readonly sum: boolean;
  readonly unit: "" | "i" | "j" | "k";
}

function quatTerms(q: ExactQuat): QuatTerm[] {
  const parts = [
    { c: q.w, unit: "" },
    { c: q.x, unit: "i" },
    { c: q.y, unit: "j" },
    { c: q.z, unit: "k" },
  ] as const;
  return parts
    .filter((t) => !eIsZero(t.c))
    .map((t) => {
      const sum = t.c.terms.length > 1;
      const negative = !sum && eIsNegative(t.c);
      return { negative, c: negative ? eNeg(t.c) : t.c, sum, unit: t.unit };
    });
}

/** w + xi + yj + zk as text, zero terms left out: "1/2 − (1/2)i + (√2/2)j + k". */
export function eqToText(q: ExactQuat): string {
  const terms = quatTerms(q);
  if (terms.length === 0) return "0";
  return terms
    .map((t, n) => {
      let text = eToText(t.c);
      if (t.unit !== "") {
        // "1i" reads as a typo; "√2/2k" could be read as √2 over 2k, and "√2i" as √(2i).
        if (text === "1") text = "";
        else if (t.sum || /[/√]/u.test(text)) text = `(${text})`;
      }
      const op = n === 0 ? (t.negative ? "\u2212" : "") : t.negative ? " \u2212 " : " + ";
      return `${op}${text}${t.unit}`;
    })
    .join("");
}

/** w + xi + yj + zk as TeX, zero terms left out: "\tfrac{1}{2} - \tfrac{1}{2} i + k". */
export function eqToTex(q: ExactQuat): string {
  const terms = quatTerms(q);
  if (terms.length === 0) return "0";
  return terms
    .map((t, n) => {
      let tex = eToTex(t.c);
      if (t.unit !== "") {
        if (tex === "1") tex = "";
        else if (t.sum) tex = `\\left(${tex}\\right)`;
        tex = tex === "" ? t.unit : `${tex} ${t.unit}`;
      }
      const op = n === 0 ? (t.negative ? "-" : "") : t.negative ? " - " : " + ";
      return `${op}${tex}`;
    })
    .join("");
}

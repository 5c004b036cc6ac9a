import fc from "fast-check";
import { describe, expect, test } from "vitest";
import {
  errorSpan,
  InputRangeError,
  InputSyntaxError,
  MAX_DEPTH,
  MAX_INPUT_LENGTH,
  parseComplex,
  parseNumber,
  parseNumberExact,
  parseQuat,
  parseQuatExact,
  parseVec3,
} from "../../src/math/parse";
import type { ExactQuat } from "../../src/math/exact";
import {
  eEquals,
  eqEquals,
  eqToQuat,
  eqToText,
  eQuat,
  eToText,
  E0,
  rational,
  sqrtOf,
  eMul,
} from "../../src/math/exact";
import type { Quat } from "../../src/math/quat";

// Values the parser computes through a rounded transcendental (cos(π/4) of an already rounded
// π/4) differ from the correctly rounded constant by an ulp or so: 0.5 and Math.SQRT1_2 are
// both within [0.5, 1), where one ulp is Number.EPSILON / 2, so 2 EPSILON allows four ulps.
// Where every step is exact (√2/2 is Math.sqrt(2) halved, 90° is π/2) the tests use toBe.
const FEW_ULPS = 2 * Number.EPSILON;

const MINUS = "\u2212"; // −, what word processors and the slides use

function expectQuat(actual: Quat, w: number, x: number, y: number, z: number): void {
  expect(actual).toEqual({ w, x, y, z });
}

function expectQuatNear(actual: Quat, w: number, x: number, y: number, z: number, tolerance: number): void {
  const err = Math.max(
    Math.abs(actual.w - w),
    Math.abs(actual.x - x),
    Math.abs(actual.y - y),
    Math.abs(actual.z - z),
  );
  expect(err, JSON.stringify(actual)).toBeLessThanOrEqual(tolerance);
}

type ErrorClass = typeof InputSyntaxError | typeof InputRangeError;

interface Fault {
  readonly type: ErrorClass;
  readonly start: number;
  readonly end: number;
  /** What is wrong, and where, in words. */
  readonly message: RegExp;
}

function caught(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error("expected an error, but none was thrown");
}

function expectFault(f: () => unknown, fault: Fault): void {
  const e = caught(f);
  expect(e).toBeInstanceOf(fault.type);
  // The base classes, which is all a caller that knows nothing of this module can test for.
  expect(e).toBeInstanceOf(fault.type === InputSyntaxError ? SyntaxError : RangeError);
  const err = e as InputSyntaxError | InputRangeError;
  expect(err.name).toBe(fault.type === InputSyntaxError ? "SyntaxError" : "RangeError");
  expect(err.message).toMatch(fault.message);
  expect({ start: err.start, end: err.end }).toEqual({ start: fault.start, end: fault.end });
  expect(errorSpan(err)).toEqual({ start: fault.start, end: fault.end });
}

describe("parseQuat reads the notations the lessons use", () => {
  test("(√2/2, 0, 0, √2/2) is the quarter turn about z, with √2/2 exactly Math.SQRT1_2", () => {
    expectQuat(parseQuat("(√2/2, 0, 0, √2/2)"), Math.SQRT1_2, 0, 0, Math.SQRT1_2);
  });

  test("sqrt(2)/2 0 0 sqrt(2)/2 separated by spaces is the same quaternion", () => {
    expectQuat(parseQuat("sqrt(2)/2 0 0 sqrt(2)/2"), Math.SQRT1_2, 0, 0, Math.SQRT1_2);
  });

  test("1/2, 1/2, 1/2, 1/2 separated by commas gives exact halves", () => {
    expectQuat(parseQuat("1/2, 1/2, 1/2, 1/2"), 0.5, 0.5, 0.5, 0.5);
  });

  test("0.5 + 0.5i - 0.5j + 0.5k is read as w + xi + yj + zk", () => {
    expectQuat(parseQuat("0.5 + 0.5i - 0.5j + 0.5k"), 0.5, 0.5, -0.5, 0.5);
  });

  test("semicolons separate components like commas", () => {
    expectQuat(parseQuat("1; 2; 3; 4"), 1, 2, 3, 4);
  });

  test("square brackets around the list are stripped like round ones", () => {
    expectQuat(parseQuat("[1, 2, 3, 4]"), 1, 2, 3, 4);
    expectQuat(parseQuat("(1 2 3 4)"), 1, 2, 3, 4);
  });

  test("a minus after a space starts a new component in a space-separated list", () => {
    expectQuat(parseQuat("[1 -2 3 4]"), 1, -2, 3, 4);
    expectQuat(parseQuat("-1 -2 -3 -4"), -1, -2, -3, -4);
  });

  test("a minus with no space before it subtracts, even in a space-separated list", () => {
    expectQuat(parseQuat("1-2 3 4 5"), -1, 3, 4, 5);
  });

  test("a minus with spaces on both sides subtracts, so 1 - 2 3 4 is three components", () => {
    expectFault(() => parseQuat("1 - 2 3 4"), {
      type: InputSyntaxError,
      start: 8,
      end: 9,
      message: /needs 4 components.*only 3 were given.*after character 9/,
    });
  });

  test("inside brackets spaces separate nothing, so (1 -2) is one component", () => {
    expectQuat(parseQuat("(1 -2) 3 4 5"), -1, 3, 4, 5);
  });

  test(`the minus sign U+2212 is a minus, as a sign and as a separator`, () => {
    expectQuat(parseQuat(`${MINUS}1`), -1, 0, 0, 0);
    expectQuat(parseQuat(`1 ${MINUS}2 3 ${MINUS}4`), 1, -2, 3, -4);
  });

  test("a single real number r is the quaternion (r, 0, 0, 0)", () => {
    expectQuat(parseQuat("2"), 2, 0, 0, 0);
  });

  test("cos(45°) + sin(45°)k is the quarter turn about z, to within a few ulps", () => {
    expectQuatNear(parseQuat("cos(45°) + sin(45°)k"), Math.SQRT1_2, 0, 0, Math.SQRT1_2, FEW_ULPS);
  });

  test("(1 + i)(1 + j)/2 is a Hamilton product by juxtaposition, giving exact halves", () => {
    // (1 + i)(1 + j) = 1 + i + j + ij = 1 + i + j + k.
    expectQuat(parseQuat("(1 + i)(1 + j)/2"), 0.5, 0.5, 0.5, 0.5);
  });

  test("i*j is k and j*i is −k: the product does not commute", () => {
    expectQuat(parseQuat("i*j"), 0, 0, 0, 1);
    expectQuat(parseQuat("j*i"), 0, 0, 0, -1);
  });

  test("j k = i and k i = j, the rest of the cycle", () => {
    expectQuat(parseQuat("j*k"), 0, 1, 0, 0);
    expectQuat(parseQuat("k*i"), 0, 0, 1, 0);
  });

  test("i² = j² = k² = ijk = −1, written with ², ^ and juxtaposition", () => {
    for (const text of ["i²", "j^2", "k*k", "ijk"]) expectQuat(parseQuat(text), -1, 0, 0, 0);
  });

  test("negating a unit gives +0, not −0, in the components that were not typed", () => {
    const q = parseQuat(`${MINUS}i`);
    expectQuat(q, 0, -1, 0, 0);
    expect(Object.is(q.w, 0) && Object.is(q.y, 0) && Object.is(q.z, 0)).toBe(true);
  });

  test("any four doubles written with String() read back exactly, in all three notations", () => {
    const double = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(double, double, double, double, (w, x, y, z) => {
        const [sw, sx, sy, sz] = [w, x, y, z].map(String) as [string, string, string, string];
        // −0 reads back as 0 (see the test above), which toEqual tells apart from −0.
        const want = { w: w + 0, x: x + 0, y: y + 0, z: z + 0 };
        expect(parseQuat(`(${sw}, ${sx}, ${sy}, ${sz})`)).toEqual(want);
        expect(parseQuat(`${sw} ${sx} ${sy} ${sz}`)).toEqual(want);
        expect(parseQuat(`${sw} + ${sx}i + ${sy}j + ${sz}k`)).toEqual(want);
      }),
      { numRuns: 500 },
    );
  });
});

describe("parseNumber reads one real number", () => {
  test.each([
    { text: `${MINUS}1`, value: -1, what: "a minus sign U+2212" },
    { text: `${MINUS}1/2`, value: -0.5, what: "a minus sign before a fraction" },
    { text: "90°", value: Math.PI / 2, what: "degrees, converted to radians" },
    { text: "π/2", value: Math.PI / 2, what: "π" },
    { text: "pi/2", value: Math.PI / 2, what: "pi spelled out" },
    { text: "√2/2", value: Math.SQRT1_2, what: "√ binding tighter than /" },
    { text: "sqrt(3)/2", value: Math.sqrt(3) / 2, what: "sqrt with brackets" },
    { text: "1e-3", value: 0.001, what: "an exponent" },
    { text: "2π", value: 2 * Math.PI, what: "a number times π by juxtaposition" },
  ])("$text is read exactly ($what)", ({ text, value }) => {
    expect(parseNumber(text)).toBe(value);
  });

  test("cos(60°) is 1/2 to within a few ulps", () => {
    expect(Math.abs(parseNumber("cos(60°)") - 0.5)).toBeLessThanOrEqual(FEW_ULPS);
  });

  test("an angle near the largest double in degrees converts to finite radians", () => {
    // 1e308 × π overflows; 1e308 / 180 × π does not.
    expect(parseNumber("1e308°")).toBeCloseTo((1e308 / 180) * Math.PI, -300);
    expect(Number.isFinite(parseNumber("1e308°"))).toBe(true);
  });

  test("two numbers are refused, pointing at the second", () => {
    expectFault(() => parseNumber("1 2"), {
      type: InputSyntaxError,
      start: 2,
      end: 3,
      message: /one number, but 2 were given.*character 3/,
    });
  });
});

describe("decimal commas, ½ ⅓ ⅔ ¼ ¾, º and a minus before the whole list", () => {
  test("with ; between the components, 0,707 is a decimal comma", () => {
    expectQuat(parseQuat("(0,612; 0,354; 0,612; 0,354)"), 0.612, 0.354, 0.612, 0.354);
    expectQuat(parseQuat("0,5; −0,5; 0,5; 0,5"), 0.5, -0.5, 0.5, 0.5);
    expect(parseVec3("1,5; 2; −3,25")).toEqual({ x: 1.5, y: 2, z: -3.25 });
  });

  test("a single number or complex number reads a decimal comma: 20,0 is one number", () => {
    expect(parseNumber("20,0")).toBe(20);
    expect(parseNumber("−0,5")).toBe(-0.5);
    expect(parseComplex("0,5 + 0,866i")).toEqual({ re: 0.5, im: 0.866 });
    // Exactly, as the rationals they denote.
    expect(eToText(parseNumberExact("0,25")!)).toBe("1/4");
  });

  test("without ;, commas separate, and a refused list says how to write decimal commas", () => {
    expect(parseVec3("1,2,3")).toEqual({ x: 1, y: 2, z: 3 });
    expectFault(() => parseQuat("0,5, 0,5, 0,5, 0,5"), {
      type: InputSyntaxError,
      start: 10,
      end: 18,
      message: /4 components.*8 were given.*decimal comma, separate the components with ";"/u,
    });
  });

  test("with ;, a comma that is not between two digits is refused as ambiguous, at the comma", () => {
    expectFault(() => parseQuat("(0,5, 1; 2; 3)"), {
      type: InputSyntaxError,
      start: 4,
      end: 5,
      message: /"," at character 5 is not a decimal comma/u,
    });
  });

  test("½ ⅓ ⅔ ¼ ¾ are the fractions they show, exactly", () => {
    expectQuat(parseQuat("½ + ½i + ½j + ½k"), 0.5, 0.5, 0.5, 0.5);
    expectQuat(parseQuat("(½, −½, ¼, ¾)"), 0.5, -0.5, 0.25, 0.75);
    expect(parseNumber("⅓")).toBe(1 / 3);
    expect(parseNumber("⅔")).toBe(2 / 3);
    expect(eToText(parseNumberExact("½√2")!)).toBe("√2/2");
  });

  test("2½ is refused rather than read as 2·½", () => {
    expectFault(() => parseNumber("2½"), { type: InputSyntaxError, start: 0, end: 2, message: /2 \+ ½/u });
  });

  test("º, the degree key of Spanish and Catalan keyboards, is a degree sign", () => {
    expect(parseNumber("45º")).toBe(parseNumber("45°"));
    expect(parseNumber("cos(60º)")).toBe(parseNumber("cos(60°)"));
  });

  test("a minus before the bracketed list negates every component", () => {
    expectQuat(parseQuat(`${MINUS}(√2/2, 1/2, 1/2, 0)`), -Math.SQRT1_2, -0.5, -0.5, 0);
    expectQuat(parseQuat("-(0,5; 0; 0; 0,5)"), -0.5, 0, 0, -0.5);
    expect(parseVec3("−(1, 2, 3)")).toEqual({ x: -1, y: -2, z: -3 });
    expect(eqToText(parseQuatExact("−(1/2, 1/2, 1/2, 1/2)")!)).toBe("−1/2 − (1/2)i − (1/2)j − (1/2)k");
    // One expression keeps its own reading: −(1 + i) is −1 − i.
    expectQuat(parseQuat("−(1 + i)"), -1, -1, 0, 0);
  });
});

describe("parseVec3 reads three real components", () => {
  test("1,2,3 separated by commas alone", () => {
    expect(parseVec3("1,2,3")).toEqual({ x: 1, y: 2, z: 3 });
  });

  test("(1, 2, 3) in brackets", () => {
    expect(parseVec3("(1, 2, 3)")).toEqual({ x: 1, y: 2, z: 3 });
  });

  test("1 0 -1 separated by spaces, with the minus starting the third", () => {
    expect(parseVec3("1 0 -1")).toEqual({ x: 1, y: 0, z: -1 });
  });

  test("four components are refused, pointing at the fourth", () => {
    expectFault(() => parseVec3("1 2 3 4"), {
      type: InputSyntaxError,
      start: 6,
      end: 7,
      message: /needs 3 components.*4 were given.*character 7/,
    });
  });
});

describe("every refusal is a SyntaxError or RangeError that says what is wrong and where", () => {
  test("empty input says nothing was typed", () => {
    expectFault(() => parseQuat(""), {
      type: InputSyntaxError,
      start: 0,
      end: 0,
      message: /nothing was typed/,
    });
  });

  test("input of only spaces also says nothing was typed, and spans the spaces", () => {
    expectFault(() => parseQuat("   "), {
      type: InputSyntaxError,
      start: 0,
      end: 3,
      message: /nothing was typed/,
    });
  });

  test("two commas in a row point at the second comma", () => {
    expectFault(() => parseQuat("1,,2,3,4"), {
      type: InputSyntaxError,
      start: 2,
      end: 3,
      message: /number is missing before the "," at character 3/,
    });
  });

  test("an unclosed bracket points at the bracket, not at what follows it", () => {
    expectFault(() => parseQuat("(1, 2"), {
      type: InputSyntaxError,
      start: 0,
      end: 1,
      message: /"\(" at character 1 is never closed/,
    });
  });

  test("a bracket closed by the other kind is refused at the closing one", () => {
    expectFault(() => parseQuat("[1, 2, 3, 4)"), {
      type: InputSyntaxError,
      start: 11,
      end: 12,
      message: /"\)" at character 12 does not match the "\[" at character 1/,
    });
  });

  test("a closing bracket with no opening one points at it", () => {
    expectFault(() => parseQuat(")"), {
      type: InputSyntaxError,
      start: 0,
      end: 1,
      message: /"\)" at character 1 closes a bracket that was never opened/,
    });
  });

  test("empty brackets say a number is missing before the closing bracket", () => {
    expectFault(() => parseQuat("()"), {
      type: InputSyntaxError,
      start: 1,
      end: 2,
      message: /number is missing before the "\)" at character 2/,
    });
  });

  test("three components for a quaternion are refused, pointing at the last", () => {
    expectFault(() => parseQuat("1 2 3"), {
      type: InputSyntaxError,
      start: 4,
      end: 5,
      message: /quaternion needs 4 components.*only 3 were given.*after character 5/,
    });
  });

  test("five components for a quaternion are refused, pointing at the fifth", () => {
    expectFault(() => parseQuat("1, 2, 3, 4, 5"), {
      type: InputSyntaxError,
      start: 12,
      end: 13,
      message: /quaternion needs 4 components.*5 were given.*character 13/,
    });
  });

  test("division by zero is a RangeError at the division sign", () => {
    expectFault(() => parseQuat("1/0"), {
      type: InputRangeError,
      start: 1,
      end: 2,
      message: /division by zero at character 2/,
    });
  });

  test("division by zero that is computed, not typed, is caught too", () => {
    expectFault(() => parseNumber("1/(1 - 1)"), {
      type: InputRangeError,
      start: 1,
      end: 2,
      message: /division by zero at character 2/,
    });
  });

  test("zero to a negative power is a division by zero, not 'too large'", () => {
    expectFault(() => parseNumber("0^-1"), {
      type: InputRangeError,
      start: 0,
      end: 4,
      message: /power at character 1 divides by zero/,
    });
  });

  test("division by a quaternion is refused as ambiguous (p q⁻¹ or q⁻¹ p)", () => {
    expectFault(() => parseQuat("1/i"), {
      type: InputRangeError,
      start: 1,
      end: 2,
      message: /division by a quaternion at character 2 is ambiguous/,
    });
  });

  test("a literal beyond the largest double is a RangeError on the literal", () => {
    expectFault(() => parseQuat("1e999"), {
      type: InputRangeError,
      start: 0,
      end: 5,
      message: /number at character 1 is too large/,
    });
  });

  test("the square root of a negative number is a RangeError on the whole call", () => {
    expectFault(() => parseQuat("sqrt(-1)"), {
      type: InputRangeError,
      start: 0,
      end: 8,
      message: /square root at character 1 is of a negative number/,
    });
  });

  test("an unknown word is a SyntaxError on the word", () => {
    expectFault(() => parseQuat("foo"), {
      type: InputSyntaxError,
      start: 0,
      end: 3,
      message: /"foo" at character 1 is not something I can read/,
    });
  });

  test("a trailing operator says the input ends too early, pointing at the operator", () => {
    expectFault(() => parseQuat("1 + "), {
      type: InputSyntaxError,
      start: 2,
      end: 3,
      message: /ends too early: a number is missing after the "\+" at character 3/,
    });
  });

  test("messages quote the operator as typed, − and not -", () => {
    expectFault(() => parseNumber(`1 ${MINUS}`), {
      type: InputSyntaxError,
      start: 2,
      end: 3,
      message: new RegExp(`after the "${MINUS}" at character 3`),
    });
  });

  test("a component with i, j or k in the four-component form is refused as mixing forms", () => {
    expectFault(() => parseQuat("(1,2,3,4i)"), {
      type: InputSyntaxError,
      start: 7,
      end: 9,
      message: /component z, at character 8, contains i, j or k.*not both/,
    });
  });

  test("mixing forms is refused even when the unit part is zero, as in 0i", () => {
    expectFault(() => parseQuat("1, 2, 3, 0i"), {
      type: InputSyntaxError,
      start: 9,
      end: 11,
      message: /component z, at character 10, contains i, j or k/,
    });
  });

  test("a degree sign after an angle already in degrees is refused", () => {
    expectFault(() => parseNumber("45°°"), {
      type: InputSyntaxError,
      start: 3,
      end: 4,
      message: /"°" at character 4 comes after an angle that is already in degrees/,
    });
  });

  test("an unknown character outside the BMP is reported whole, with its code point", () => {
    expectFault(() => parseQuat("1 😀"), {
      type: InputSyntaxError,
      start: 2,
      end: 4,
      message: /"😀" \(U\+1F600\) at character 3 has no meaning here/,
    });
  });

  test("input longer than MAX_INPUT_LENGTH is a RangeError on the excess, before parsing", () => {
    const text = "1".repeat(10000);
    expectFault(() => parseQuat(text), {
      type: InputRangeError,
      start: MAX_INPUT_LENGTH,
      end: text.length,
      message: new RegExp(
        `too long: 10000 characters, at most ${MAX_INPUT_LENGTH}.*character ${MAX_INPUT_LENGTH + 1}`,
      ),
    });
  });

  test("a thousand nested brackets are a RangeError, not a stack overflow", () => {
    const text = "(".repeat(1000) + "1" + ")".repeat(1000);
    expectFault(() => parseQuat(text), {
      type: InputRangeError,
      start: MAX_INPUT_LENGTH,
      end: text.length,
      message: /too long/,
    });
  });

  test("nesting within the length limit but beyond MAX_DEPTH is a RangeError at the bracket too deep", () => {
    const text = "(".repeat(200) + "1" + ")".repeat(200);
    expect(text.length).toBeLessThanOrEqual(MAX_INPUT_LENGTH);
    // The outermost pair is the list's own brackets, stripped before parsing; the expression
    // inside them is level 1, so the bracket at offset MAX_DEPTH + 1 opens the first level too many.
    expectFault(() => parseQuat(text), {
      type: InputRangeError,
      start: MAX_DEPTH + 1,
      end: MAX_DEPTH + 2,
      message: new RegExp(
        `nests too deeply at character ${MAX_DEPTH + 2} \\(more than ${MAX_DEPTH} levels\\)`,
      ),
    });
  });

  test("nesting up to MAX_DEPTH brackets still parses", () => {
    const n = MAX_DEPTH - 4;
    expect(parseNumber("(".repeat(n) + "2" + ")".repeat(n))).toBe(2);
  });

  test.each([
    { what: "signs", text: "-".repeat(400) + "1" },
    { what: "square roots", text: "√".repeat(400) + "1" },
    { what: "powers", text: "2^".repeat(200) + "1" },
  ])("a long chain of prefix $what is refused at MAX_DEPTH too", ({ text }) => {
    const e = caught(() => parseNumber(text));
    expect(e).toBeInstanceOf(InputRangeError);
    expect((e as InputRangeError).message).toMatch(/nests too deeply at character \d+/);
  });

  test("a product that overflows is a RangeError on the part that overflowed first", () => {
    expectFault(() => parseQuat("1e200*1e200*1e200"), {
      type: InputRangeError,
      start: 0,
      end: 11,
      message: /value at characters 1–11 is too large to compute/,
    });
  });
});

describe("random input gives a finite value or a located SyntaxError/RangeError, nothing else", () => {
  // Every character here is one UTF-16 unit, so splitting by code point is exact.
  const ALPHABET = Array.from("0123456789.+-−*/^()[],; √°º²½⅓⅔¼¾πpisqrtcosintajk e");
  // Whole words and numbers as well as single characters, so that many strings come close
  // to valid input and reach the evaluator instead of failing in the tokenizer.
  const PIECES = [
    ...ALPHABET,
    "sqrt",
    "sin",
    "cos",
    "tan",
    "pi",
    "deg",
    "1e308",
    "1e-320",
    "0.5",
    " -",
    ", ",
    // The decimal-comma forms: "0,5" with ";" between components, "20,0" alone, −( … ).
    "0,5",
    "20,0",
    "; ",
    "−(",
    "-(",
    "45º",
    "½",
  ];
  const nearValid = fc.oneof(
    fc.array(fc.constantFrom(...ALPHABET), { maxLength: 40 }).map((cs) => cs.join("")),
    fc.array(fc.constantFrom(...PIECES), { maxLength: 20 }).map((ps) => ps.join("")),
  );
  // Any code points, lone surrogates included.
  const anyText = fc.string({ unit: "binary", maxLength: 60 });
  const parsers: readonly ((text: string) => number | Quat | { x: number; y: number; z: number })[] = [
    parseNumber,
    parseVec3,
    parseQuat,
  ];

  /** Whether the text was read; throws (failing the property) on any other outcome than the two allowed. */
  function readsOrRefusesCleanly(text: string): boolean {
    let read = false;
    for (const parse of parsers) {
      let value;
      try {
        value = parse(text);
      } catch (e) {
        // The module's own classes, so that a stack overflow (a plain RangeError) fails.
        if (!(e instanceof InputSyntaxError || e instanceof InputRangeError)) throw e;
        if (!(0 <= e.start && e.start <= e.end && e.end <= text.length)) {
          throw new Error(`span ${e.start}–${e.end} is outside the text: ${e.message}`, { cause: e });
        }
        if (!/characters? \d+|nothing was typed/.test(e.message))
          throw new Error(`no position: ${e.message}`, { cause: e });
        continue;
      }
      const components = typeof value === "number" ? [value] : Object.values(value);
      for (const c of components) {
        if (!Number.isFinite(c) || Object.is(c, -0))
          throw new Error(`${String(c)} from ${JSON.stringify(text)}`);
      }
      read = true;
    }
    return read;
  }

  test("strings over the grammar's own alphabet, many of them nearly valid", () => {
    let read = 0;
    fc.assert(
      fc.property(nearValid, (text) => {
        if (readsOrRefusesCleanly(text)) read++;
      }),
      { numRuns: 6000 },
    );
    // The property is not vacuous: a fair share of the strings get past the parser.
    expect(read).toBeGreaterThan(300);
  });

  test("arbitrary unicode strings", () => {
    fc.assert(
      fc.property(anyText, (text) => {
        readsOrRefusesCleanly(text);
      }),
      { numRuns: 4000 },
    );
  });
});

describe("parseQuatExact and parseNumberExact evaluate the same syntax exactly", () => {
  const half = rational(1, 2);
  const r2half = eMul(sqrtOf(2), half);
  const q1 = eQuat(r2half, E0, E0, r2half);

  function exactOf(text: string): ExactQuat {
    const q = parseQuatExact(text);
    expect(q, `${text} has an exact value`).toBeDefined();
    return q!;
  }

  test("(√2/2, 0, 0, √2/2) and sqrt(2)/2 0 0 sqrt(2)/2 are exactly √2/2 + (√2/2)k", () => {
    expect(eqEquals(exactOf("(√2/2, 0, 0, √2/2)"), q1)).toBe(true);
    expect(eqEquals(exactOf("sqrt(2)/2 0 0 sqrt(2)/2"), q1)).toBe(true);
    expect(eqToText(exactOf("(√2/2, 0, 0, √2/2)"))).toBe("√2/2 + (√2/2)k");
  });

  test("1/2, 1/2, 1/2, 1/2 and 0.5 + 0.5i - 0.5j + 0.5k are exact halves", () => {
    expect(eqEquals(exactOf("1/2, 1/2, 1/2, 1/2"), eQuat(half, half, half, half))).toBe(true);
    expect(eqEquals(exactOf("0.5 + 0.5i - 0.5j + 0.5k"), eQuat(half, half, rational(-1, 2), half))).toBe(
      true,
    );
  });

  test("decimals and exponents are read as the rationals they denote: 0.1 is 1/10, not a double", () => {
    expect(eToText(parseNumberExact("0.1")!)).toBe("1/10");
    expect(eToText(parseNumberExact("1e-3")!)).toBe("1/1000");
    expect(eToText(parseNumberExact("2.5E2")!)).toBe("250");
    expect(eToText(parseNumberExact(".25")!)).toBe("1/4");
    expect(eToText(parseNumberExact("−3.")!)).toBe("−3");
  });

  test("roots of rationals are reduced and rationalized: √8 = 2√2, sqrt(1/2) = √2/2, √0.75 = √3/2", () => {
    expect(eToText(parseNumberExact("√8")!)).toBe("2√2");
    expect(eEquals(parseNumberExact("sqrt(1/2)")!, r2half)).toBe(true);
    expect(eToText(parseNumberExact("√0.75")!)).toBe("√3/2");
    expect(eToText(parseNumberExact("√2·√3")!)).toBe("√6");
  });

  test("√2/2 · √2/2 is exactly 1/2, where doubles give 0.5000000000000001", () => {
    expect(eToText(parseNumberExact("√2/2 · √2/2")!)).toBe("1/2");
    expect(parseNumber("√2/2 · √2/2")).not.toBe(0.5);
  });

  test("Exercise 1's product typed as one expression is (1/2, −1/2, 1/2, 1/2) exactly", () => {
    const product = exactOf("(√2/2 + √2/2 k)(√2/2 + √2/2 j)");
    expect(eqEquals(product, eQuat(half, rational(-1, 2), half, half))).toBe(true);
  });

  test("i, j, k multiply by Hamilton's rules, and integer powers are exact: (1 + i)^4 = −4, 2^−2 = 1/4", () => {
    expect(eqToText(exactOf("ijk"))).toBe("\u22121");
    expect(eqToText(exactOf("(1 + i)^4"))).toBe("\u22124");
    expect(eToText(parseNumberExact("2^-2")!)).toBe("1/4");
    expect(eToText(parseNumberExact("(√2)³")!)).toBe("2√2");
    expect(eToText(parseNumberExact("(1/2)^0")!)).toBe("1");
  });

  test("division by a single root is exact: 1/√2 = √2/2; by a sum of roots there is no exact form here", () => {
    expect(eEquals(parseNumberExact("1/√2")!, r2half)).toBe(true);
    expect(parseNumberExact("1/(1 + √2)")).toBeUndefined();
    expect(parseNumber("1/(1 + √2)")).toBeCloseTo(Math.SQRT2 - 1, 15);
  });

  test("π, degrees, sin/cos/tan, non-integer powers and roots of roots have no exact form: undefined", () => {
    for (const text of ["π/2", "90°", "cos(45°) + sin(45°)k", "2^0.5", "√√2", "sin(0)", "4^(1/2)"]) {
      expect(parseQuatExact(text), text).toBeUndefined();
    }
    expect(parseNumberExact("pi")).toBeUndefined();
  });

  test("a divisor that only rounding kept away from zero has no exact quotient: undefined, not an error", () => {
    expect(parseNumberExact("1/(√2·√2 − 2)")).toBeUndefined();
    expect(Number.isFinite(parseNumber("1/(√2·√2 − 2)"))).toBe(true);
  });

  test("numbers too large to keep exact fall back to undefined: 1e-1500, (1/3)^5000", () => {
    expect(parseNumberExact("1e-1500")).toBeUndefined();
    expect(parseNumberExact("(1/3)^5000")).toBeUndefined();
  });

  test("bad input throws exactly the error parseQuat throws, with the same position", () => {
    for (const text of ["", "(1, 2", "1, 2, 3", "1/0", "√-1", "1 + 2i, 0, 0, 0", "i/j", "1e999", "foo"]) {
      let expected: unknown;
      try {
        parseQuat(text);
      } catch (e) {
        expected = e;
      }
      expect(expected, text).toBeDefined();
      expect(() => parseQuatExact(text), text).toThrow(expected);
      try {
        parseQuatExact(text);
      } catch (e) {
        expect(errorSpan(e), text).toEqual(errorSpan(expected));
        expect((e as Error).constructor, text).toBe((expected as Error).constructor);
      }
    }
    expect(() => parseNumberExact("1 2")).toThrow(InputSyntaxError);
  });

  /**
   * Random strings of digits, operators, roots and units: the exact value, where there is one,
   * is the double value to within rounding. Numbers here are single digits and the strings
   * short, so every intermediate stays below about 1e9 and a double's rounding below 1e-6 of
   * it; relative to the size of the result (at least 1) that allows 1e-9, far below any shown digit.
   */
  const AGREES_WITH_DOUBLES = 1e-9;
  const EXACT_ALPHABET = Array.from("0123456789.+-−*/^()√²ijk ,;½⅓⅔¼¾");
  const exactish = fc
    .array(fc.constantFrom(...EXACT_ALPHABET, "sqrt", "1/2", "√2/2", "√3/2", "0,5", "−("), { maxLength: 16 })
    .map((ps) => ps.join(""));

  test("on random input, the exact value agrees with parseQuat, or both refuse it the same way", () => {
    let exactCount = 0;
    fc.assert(
      fc.property(exactish, (text) => {
        let float: Quat | undefined;
        let error: unknown;
        try {
          float = parseQuat(text);
        } catch (e) {
          error = e;
        }
        if (float === undefined) {
          expect(() => parseQuatExact(text)).toThrow(error);
          return;
        }
        const exact = parseQuatExact(text);
        if (!exact) return;
        exactCount++;
        const e = eqToQuat(exact);
        const scale = Math.max(1, ...Object.values(float).map(Math.abs));
        const off = Math.max(...(["w", "x", "y", "z"] as const).map((c) => Math.abs(e[c] - float[c])));
        expect(
          off / scale,
          `${text}: exact ${eqToText(exact)}, doubles ${JSON.stringify(float)}`,
        ).toBeLessThan(AGREES_WITH_DOUBLES);
      }),
      { numRuns: 4000 },
    );
    // Not vacuous: many strings have an exact value.
    expect(exactCount).toBeGreaterThan(200);
  });
});

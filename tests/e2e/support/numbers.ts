/** Reading figures back out of what a widget shows, as a reader would copy them. */

/**
 * The numbers in a readout's text, in order: "−0.7071" (a typographic minus) reads as
 * -0.7071, and "1e-7" as one number, not as 1 and -7.
 */
export function numbers(text: string): number[] {
  return [...text.replaceAll("\u2212", "-").matchAll(/-?\d+(?:\.\d+)?(?:e-?\d+)?/gu)].map((m) =>
    Number(m[0]),
  );
}

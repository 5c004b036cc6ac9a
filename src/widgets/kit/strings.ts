/**
 * The words the kit itself puts on screen, in one place: the controls every widget shares
 * (Reset, Play and Pause, a refused entry) speak through these, so a second language is one
 * file here and the widgets' own texts, not twelve copies of each phrase.
 */

export const RESET = "Reset";
export const PAUSE = "Pause";

/** A lesson or an embed wrote an attribute this widget does not have. */
export function unknownAttributeText(title: string, name: string, known: readonly string[]): string {
  const shown = name.length > 40 ? `${name.slice(0, 40)}…` : name;
  return `${title}: ignored the attribute ${shown}, which this widget does not have (it has ${known.join(", ")}).`;
}

/** The reason a typed value was refused, from the Error the parser threw. */
export function reasonOf(e: unknown, fallback: string): string {
  return e instanceof Error && e.message !== "" ? e.message : fallback;
}

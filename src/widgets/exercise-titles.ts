/**
 * The title of each checked exercise, by widget and kind: what the course map lists a result
 * under ("The quaternion of an axis and an angle: 1 of 1"), where the progress store keys it
 * by lesson and section only. Pure data, read at build time (src/content/site.ts).
 */
import { WIDGETS } from "../core/schema";

const BY_KIND: Readonly<Record<string, Readonly<Record<string, string>>>> = {
  "exercise-rotation": {
    "complex-rotate": "Rotate a point by θ",
    "axis-angle": "The quaternion of an axis and an angle",
    compose: "Where q2q1 sends p",
    cross: "The cross product a × b",
  },
  "exercise-interp": {
    "shortest-arc": "The shortest arc from a to b",
    gimbal: "Gimbal lock or not",
    "short-way": "slerp's short way",
    average: "The mean of three rotations",
  },
};

/** The exercise's title; undefined for a widget that is no checked exercise. */
export function exerciseTitle(widget: string, kind?: string): string | undefined {
  if (widget === "exercise-product") return WIDGETS["exercise-product"].title;
  const kinds = BY_KIND[widget];
  if (!kinds) return undefined;
  const spec = widget === "exercise-rotation" ? WIDGETS["exercise-rotation"] : WIDGETS["exercise-interp"];
  const fallback = spec.attributes.kind.default;
  return kinds[kind !== undefined && Object.hasOwn(kinds, kind) ? kind : fallback];
}

/**
 * The checked exercises in a lesson's sections, by section id (the key the progress store
 * uses after the lesson's slug): the tags in each section's HTML, titled.
 */
export function exerciseTitlesIn(
  sections: readonly { readonly id: string; readonly html: string }[],
): Record<string, string> {
  const titles: Record<string, string> = {};
  for (const s of sections) {
    for (const m of s.html.matchAll(/<(exercise-[a-z]+)\b([^>]*)>/gu)) {
      const kind = / kind="([^"]*)"/u.exec(m[2] ?? "")?.[1];
      const title = exerciseTitle(m[1] ?? "", kind);
      if (title !== undefined) titles[s.id] = title;
    }
  }
  return titles;
}

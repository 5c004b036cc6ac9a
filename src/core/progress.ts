/**
 * The one store of the student's progress, `localStorage["rotations.progress.v1"]`:
 * `{ visited: { [slug]: isoDate }, exercises: { [id]: { score, max, at } }, sound?: true,
 * convention?: "unity" }`.
 * Whatever is stored there (another app's data, a hand edit, a half-written value) is read
 * as far as it is valid; the rest is treated as no progress, never as an error.
 */

import type { Convention } from "../math/convention";
import { COURSE, formatConvention, parseConvention, sameConvention } from "../math/convention";

export const STORAGE_KEY = "rotations.progress.v1";

/**
 * The key this page reads and writes: STORAGE_KEY, except in the SCORM launch page's frame,
 * where the store is the LMS learner's own: page.ts sets it, before any read, to the key
 * src/lms/learner.ts names.
 */
let storageKey = STORAGE_KEY;

export function useStorageKey(key: string): void {
  storageKey = key;
}

export interface ExerciseResult {
  readonly score: number;
  readonly max: number;
  /** ISO date-time of the attempt. */
  readonly at: string;
}

export interface Progress {
  readonly visited: Readonly<Record<string, string>>;
  readonly exercises: Readonly<Record<string, ExerciseResult>>;
  /** The reader turned the demos' sound on (it is off unless this is true). */
  readonly sound?: boolean;
  /** The convention the reader chose (formatConvention's text); absent is the course's own. */
  readonly convention?: string;
}

export type Listener = (progress: Progress) => void;

/** Ids and slugs longer than this are not ours. */
const MAX_ID_LENGTH = 200;

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === "object" && v !== null && !Array.isArray(v);
}

function isIsoDate(v: unknown): v is string {
  return typeof v === "string" && v.length <= 40 && !Number.isNaN(Date.parse(v));
}

function validId(id: string): boolean {
  return id.length > 0 && id.length <= MAX_ID_LENGTH;
}

function parseExercise(v: unknown): ExerciseResult | undefined {
  if (!isRecord(v)) return undefined;
  const { score, max, at } = v;
  if (typeof score !== "number" || typeof max !== "number" || !isIsoDate(at)) return undefined;
  if (!Number.isFinite(score) || !Number.isFinite(max) || max <= 0 || score < 0 || score > max)
    return undefined;
  return { score, max, at };
}

export function emptyProgress(): Progress {
  return { visited: {}, exercises: {} };
}

/** The stored text as progress, keeping every valid entry and dropping the rest. */
export function parseProgress(text: string | null): Progress {
  if (text === null) return emptyProgress();
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return emptyProgress();
  }
  if (!isRecord(data)) return emptyProgress();
  // fromEntries defines own properties, so a key such as "__proto__" stays a plain key.
  const visited = isRecord(data.visited)
    ? Object.fromEntries(Object.entries(data.visited).filter(([k, v]) => validId(k) && isIsoDate(v)))
    : {};
  const exercises = isRecord(data.exercises)
    ? Object.fromEntries(
        Object.entries(data.exercises).flatMap(([k, v]) => {
          const r = validId(k) ? parseExercise(v) : undefined;
          return r ? [[k, r] as const] : [];
        }),
      )
    : {};
  // Only a real true turns the sound on, and only a convention that parses is kept: anything
  // else stored there leaves the default.
  const convention =
    typeof data.convention === "string" && data.convention.length <= MAX_ID_LENGTH
      ? parseConvention(data.convention)
      : undefined;
  return {
    visited,
    exercises,
    ...(data.sound === true ? { sound: true } : {}),
    ...(convention && !sameConvention(convention, COURSE)
      ? { convention: formatConvention(convention) }
      : {}),
  } as Progress;
}

function storage(): Storage | undefined {
  try {
    return window.localStorage;
  } catch {
    // Blocked storage (a sandboxed LMS frame, strict privacy settings) means no progress kept.
    return undefined;
  }
}

const listeners = new Set<Listener>();

export function read(): Progress {
  try {
    return parseProgress(storage()?.getItem(storageKey) ?? null);
  } catch {
    return emptyProgress();
  }
}

function write(progress: Progress): void {
  try {
    storage()?.setItem(storageKey, JSON.stringify(progress));
  } catch {
    // A full or refused store: the page still works, only the record is lost.
  }
  for (const listener of listeners) listener(progress);
}

export function visit(slug: string, now: Date = new Date()): void {
  if (!validId(slug)) return;
  const p = read();
  write({ ...p, visited: Object.fromEntries([...Object.entries(p.visited), [slug, now.toISOString()]]) });
}

export function recordExercise(id: string, score: number, max: number, now: Date = new Date()): void {
  const result = parseExercise({ score, max, at: now.toISOString() });
  if (!validId(id) || !result) return;
  const p = read();
  write({ ...p, exercises: Object.fromEntries([...Object.entries(p.exercises), [id, result]]) });
}

/** Turns the demos' sound on or off, for every lesson and tab (off is the default). */
export function setSound(on: boolean): void {
  const { visited, exercises, convention } = read();
  const rest = convention === undefined ? { visited, exercises } : { visited, exercises, convention };
  write(on ? { ...rest, sound: true } : rest);
}

/** Keeps the reader's convention for every lesson and tab; the course's own is stored as absent. */
export function setConvention(c: Convention): void {
  const { visited, exercises, sound } = read();
  const rest = sound === true ? { visited, exercises, sound } : { visited, exercises };
  write(sameConvention(c, COURSE) ? rest : { ...rest, convention: formatConvention(c) });
}

let listeningToOtherTabs = false;

/** Calls `listener` after every change, here or in another tab. Returns the unsubscribe. */
export function subscribe(listener: Listener): () => void {
  listeners.add(listener);
  if (!listeningToOtherTabs && typeof window !== "undefined") {
    listeningToOtherTabs = true;
    window.addEventListener("storage", (e) => {
      if (e.key !== storageKey && e.key !== null) return;
      const p = read();
      for (const l of listeners) l(p);
    });
  }
  return () => {
    listeners.delete(listener);
  };
}

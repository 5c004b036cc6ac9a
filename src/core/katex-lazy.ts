/**
 * Pages ship their formulas rendered at build time; KaTeX's script is only needed when a
 * live readout changes, so it is loaded then, once, and shared by every widget.
 */
import type { KatexOptions } from "katex";

type Render = (tex: string, el: HTMLElement, options: KatexOptions) => void;

let loading: Promise<Render> | undefined;

function load(): Promise<Render> {
  loading ??= import("katex").then((m) => m.default.render.bind(m.default) as Render);
  return loading;
}

/**
 * Renders `tex` into `el`. Until KaTeX has loaded (or if it cannot load), the element
 * shows `fallback` as plain text, so the readout is never empty or stale.
 */
export async function renderTex(
  el: HTMLElement,
  tex: string,
  displayMode = false,
  fallback?: string,
): Promise<void> {
  if (fallback !== undefined && !el.hasChildNodes()) el.textContent = fallback;
  // Tag each request so that a slow, earlier render cannot overwrite a later one.
  const ticket = String(Number(el.dataset.texTicket ?? "0") + 1);
  el.dataset.texTicket = ticket;
  try {
    const render = await load();
    if (el.dataset.texTicket !== ticket) return;
    render(tex, el, { displayMode, throwOnError: false, output: "htmlAndMathml" });
  } catch {
    if (el.dataset.texTicket === ticket) el.textContent = fallback ?? tex;
  }
}

/** Prose with inline math cut into its words and its formulas ($…$), as the build and the page both set it. */
export function splitProse(prose: string): { readonly math: boolean; readonly text: string }[] {
  const parts = prose.split("$");
  // The "." or "," after a formula is set inside it: a line break could otherwise fall
  // between KaTeX's box and the stop, and leave the stop alone at the start of a line.
  for (let n = 2; n < parts.length; n += 2) {
    const stop = /^[.,]/u.exec(parts[n] ?? "");
    if (stop) {
      parts[n - 1] = `${parts[n - 1] ?? ""}${stop[0]}`;
      parts[n] = (parts[n] ?? "").slice(1);
    }
  }
  return parts.map((text, n) => ({ math: n % 2 === 1, text }));
}

/**
 * Prose with inline math, "Turning by $\theta$ multiplies by $e^{i\theta}$": the words as
 * text, each $…$ typeset by KaTeX, so that a hint wraps like prose on a phone. Until KaTeX
 * has loaded (and if it cannot), `el` shows `fallback`, the same in plain Unicode. With
 * `prerendered`, the build's typesetting of the same prose, KaTeX is not loaded at all.
 */
export async function renderProse(
  el: HTMLElement,
  prose: string,
  fallback: string,
  prerendered?: DocumentFragment,
): Promise<void> {
  const ticket = String(Number(el.dataset.texTicket ?? "0") + 1);
  el.dataset.texTicket = ticket;
  if (prerendered) {
    el.replaceChildren(prerendered);
    return;
  }
  el.textContent = fallback;
  let render: Render;
  try {
    render = await load();
  } catch {
    return;
  }
  if (el.dataset.texTicket !== ticket) return;
  try {
    const nodes = splitProse(prose).map((part) => {
      if (!part.math) return document.createTextNode(part.text);
      const span = document.createElement("span");
      render(part.text, span, { displayMode: false, throwOnError: false, output: "htmlAndMathml" });
      return span;
    });
    el.replaceChildren(...nodes);
  } catch {
    // KaTeX refuses some documents outright (quirks mode): the fallback's plain words stay, as renderTex's do.
  }
}

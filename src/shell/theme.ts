/**
 * `<html data-theme="light|dark|projector">`; without it the page follows
 * prefers-color-scheme. `?theme=` wins for this visit (a projected link), then the choice
 * stored by the toolbar control. Choosing a theme in the control also rewrites ?theme=, so
 * that the address (and Copy link, and a reload) says what the page shows.
 */
import { notify } from "../core/notice";
import { quoteForNotice, replaceSearch, splitQuery, withShellParam } from "../core/url-state";

export const THEMES = ["light", "dark", "projector"] as const;
export type Theme = (typeof THEMES)[number];
export const THEME_KEY = "rotations.theme";

export function isTheme(v: unknown): v is Theme {
  return typeof v === "string" && (THEMES as readonly string[]).includes(v);
}

/** The theme to apply, or undefined to follow the system. Invalid values count as absent. */
export function resolveTheme(fromUrl: string | undefined, stored: string | null): Theme | undefined {
  if (isTheme(fromUrl)) return fromUrl;
  if (isTheme(stored)) return stored;
  return undefined;
}

function readStored(): string | null {
  try {
    return localStorage.getItem(THEME_KEY);
  } catch {
    return null;
  }
}

function store(theme: Theme | undefined): void {
  try {
    if (theme) localStorage.setItem(THEME_KEY, theme);
    else localStorage.removeItem(THEME_KEY);
  } catch {
    // Without storage the choice lasts for this page only.
  }
}

export function applyTheme(theme: Theme | undefined): void {
  if (theme) document.documentElement.dataset.theme = theme;
  else delete document.documentElement.dataset.theme;
}

const LABELS: Record<Theme | "system", string> = {
  system: "System",
  light: "Light",
  dark: "Dark",
  projector: "Projector",
};

/** The notice for a ?theme= that is not a theme, or undefined when it is one (or absent). */
export function themeProblem(fromUrl: string | undefined): string | undefined {
  if (fromUrl === undefined || isTheme(fromUrl)) return undefined;
  return `Ignored ?theme=${quoteForNotice(fromUrl)}: not a theme (${THEMES.join(", ")})`;
}

/**
 * The query after the student picks `chosen` (undefined: System) with `search` in the
 * address: a ?theme= there follows the choice (System drops it); without one the address is
 * left alone, since the stored choice already survives a reload.
 */
export function searchAfterChoice(search: string, chosen: Theme | undefined): string {
  const has = splitQuery(search).some(([k]) => k === "theme");
  return has ? withShellParam(search, "theme", chosen ?? null) : search;
}

export function setupTheme(fromUrl: string | undefined, toolbar: HTMLElement | null): void {
  const problem = themeProblem(fromUrl);
  if (problem !== undefined) notify(problem, { ignored: "?theme" });
  const theme = resolveTheme(fromUrl, readStored());
  applyTheme(theme);
  if (!toolbar) return;
  const label = document.createElement("label");
  label.className = "toolbar-theme";
  label.append("Theme ");
  const select = document.createElement("select");
  select.name = "theme";
  for (const value of ["system", ...THEMES] as const) {
    const option = document.createElement("option");
    option.value = value;
    option.textContent = LABELS[value];
    select.append(option);
  }
  select.value = theme ?? "system";
  select.addEventListener("change", () => {
    const chosen = isTheme(select.value) ? select.value : undefined;
    applyTheme(chosen);
    store(chosen);
    const next = searchAfterChoice(location.search, chosen);
    if (next !== location.search) replaceSearch(next);
  });
  label.append(select);
  toolbar.append(label);
}

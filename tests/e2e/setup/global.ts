/**
 * Runs once before all browser tests: finds Chromium, checks that a build exists, and serves
 * it under a nested sub-path. A missing browser is a failure, never a skip: a CI run that
 * silently tests nothing would look green.
 */
import { accessSync, constants, existsSync, readdirSync } from "node:fs";
import { join, relative, resolve, sep } from "node:path";
import type { TestProject } from "vitest/node";
import { serveStatic } from "./server";
import "./context";

/** Deep on purpose: an LMS unpacks a course a few directories down, never at the root. */
export const MOUNT = "/courses/rotations/";

const CANDIDATES = [
  "/usr/bin/chromium",
  "/usr/bin/chromium-browser",
  "/usr/bin/google-chrome",
  "/usr/bin/google-chrome-stable",
  "/snap/bin/chromium",
];

function isExecutable(path: string): boolean {
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

export function findChromium(env: NodeJS.ProcessEnv = process.env): string {
  const fromEnv = env.CHROME_PATH?.trim();
  if (fromEnv) {
    // A CHROME_PATH that points nowhere is a mistake to report, not a hint to ignore.
    if (!isExecutable(fromEnv)) {
      throw new Error(`CHROME_PATH is set to ${fromEnv}, which is not an executable file.`);
    }
    return fromEnv;
  }
  const found = CANDIDATES.find(isExecutable);
  if (found) return found;
  throw new Error(
    [
      "No Chromium found for the browser tests. Looked at $CHROME_PATH (unset) and:",
      ...CANDIDATES.map((c) => `  ${c}`),
      "Install one with:  sudo apt-get install -y chromium",
      "or point CHROME_PATH at a Chromium or Chrome executable:  CHROME_PATH=/path/to/chrome npm run test:e2e",
    ].join("\n"),
  );
}

function listPages(dir: string, root = dir): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = join(dir, entry.name);
    if (entry.isDirectory()) return listPages(full, root);
    return entry.name.endsWith(".html") ? [relative(root, full).split(sep).join("/")] : [];
  });
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const chromePath = findChromium();
  // E2E_DIST points the suite at another build, e.g. one broken on purpose to see a test fail.
  const distDir = resolve(project.config.root, process.env.E2E_DIST ?? "dist");
  if (!existsSync(join(distDir, "index.html"))) {
    throw new Error(`No build in ${distDir}: run \`npx vite build\` first (\`npm run test:e2e\` does both).`);
  }
  const pages = listPages(distDir).sort();
  const server = await serveStatic(distDir, MOUNT);

  project.provide("baseURL", server.baseURL);
  project.provide("chromePath", chromePath);
  project.provide("distDir", distDir);
  project.provide("pages", pages);

  return () => server.close();
}

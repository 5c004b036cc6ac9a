/**
 * Lighthouse on every built page, mobile profile, one page at a time, plus the gzipped
 * JavaScript and CSS each page loads before its first interaction and lazily after it.
 *
 * Run after `vite build` (`npm run audit`); `node bench/audit.mjs lessons/x.html` audits only
 * the pages named. Writes a table to stdout and to
 * bench/audit-report.md, and the raw Lighthouse results to $TMPDIR/rotations-audit/.
 * A missed target is reported, not fatal: this is a benchmark. Only a crash, or a page
 * Lighthouse could not measure, makes the exit code non-zero.
 */
import { createServer } from "node:http";
import { mkdir, readFile, readdir, writeFile } from "node:fs/promises";
import { existsSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import lighthouse from "lighthouse";
import * as chromeLauncher from "chrome-launcher";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
// AUDIT_DIST lets an audit read a build made elsewhere, while another build uses dist/.
const DIST = process.env.AUDIT_DIST ? path.resolve(process.env.AUDIT_DIST) : path.join(ROOT, "dist");
const REPORT = path.join(ROOT, "bench", "audit-report.md");
const RAW_DIR = path.join(tmpdir(), "rotations-audit");
const CHROME_PATH = process.env.CHROME_PATH ?? "/usr/bin/chromium";

const CHROME_FLAGS = [
  "--headless=new",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  // Without a GPU, WebGL in headless Chromium needs SwiftShader, which it no longer enables
  // by itself: without it the 3D pages would be measured on their no-WebGL fallback.
  "--enable-unsafe-swiftshader",
];

// Lighthouse's simulated throttling scales the main-thread time it observes, so on a shared
// machine TBT swings from run to run; AUDIT_RUNS=3 reports each page's median run instead.
/** Deck pages (issue 14): a lesson with 3D widgets, opened in presentation mode. */
const DECK_PAGES = ["lessons/06-gimbal-lock.html?present", "lessons/07-interpolation.html?present"];
const RUNS = Math.max(1, Number.parseInt(process.env.AUDIT_RUNS ?? "1", 10) || 1);

const TARGETS = {
  accessibility: 100,
  bestPractices: 100,
  performanceFlat: 95,
  performance3d: 90,
  initialJsFlatKiB: 40,
};

// The widgets of src/core/schema.ts with needs3d: true. Used only when a page lacks
// data-needs-3d, which the build is meant to write on every page's body.
const WIDGETS_3D = [
  "axis-angle",
  "rotate-vector",
  "compose-order",
  "shortest-arc",
  "gimbal-lock",
  "slerp-sphere",
];

/**
 * The widget names, read from the schema's source: a widget's module is lazy JavaScript of
 * a page only if the page has that widget, although every page's loader can import it.
 */
async function widgetNames() {
  const source = await readFile(path.join(ROOT, "src", "core", "schema.ts"), "utf8");
  return [...source.matchAll(/^ {2}"([a-z][a-z0-9]*(?:-[a-z0-9]+)+)": \{/gmu)].map((m) => m[1]);
}

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".webp": "image/webp",
  ".ico": "image/x-icon",
  ".txt": "text/plain; charset=utf-8",
  ".xml": "application/xml",
  ".webmanifest": "application/manifest+json",
  ".woff2": "font/woff2",
  ".woff": "font/woff",
  ".ttf": "font/ttf",
  ".wasm": "application/wasm",
};
const COMPRESSIBLE = new Set([
  ".html",
  ".js",
  ".mjs",
  ".css",
  ".json",
  ".map",
  ".svg",
  ".txt",
  ".xml",
  ".ttf",
]);

/** Every file under `dir`, as paths relative to it with forward slashes. */
async function walk(dir, prefix = "") {
  const out = [];
  for (const entry of await readdir(dir, { withFileTypes: true })) {
    const rel = prefix + entry.name;
    if (entry.isDirectory()) out.push(...(await walk(path.join(dir, entry.name), rel + "/")));
    else out.push(rel);
  }
  return out;
}

/**
 * Serves dist/ as a plain static host would. It gzips text, because every host an LMS
 * course is put on does: uncompressed responses would make Lighthouse's simulated mobile
 * network slower than any real deployment and flag uses-text-compression for nothing.
 */
function serve(root) {
  const gzCache = new Map();
  const server = createServer((req, res) => {
    void (async () => {
      try {
        const url = new URL(req.url ?? "/", "http://localhost");
        let rel = decodeURIComponent(url.pathname);
        if (rel.endsWith("/")) rel += "index.html";
        const file = path.resolve(root, "." + rel);
        if (file !== root && !file.startsWith(root + path.sep)) {
          res.writeHead(403).end();
          return;
        }
        const body = await readFile(file);
        const ext = path.extname(file);
        const headers = { "Content-Type": MIME[ext] ?? "application/octet-stream" };
        let payload = body;
        if (COMPRESSIBLE.has(ext) && /\bgzip\b/u.test(String(req.headers["accept-encoding"] ?? ""))) {
          payload = gzCache.get(file) ?? gzipSync(body);
          gzCache.set(file, payload);
          headers["Content-Encoding"] = "gzip";
          headers.Vary = "Accept-Encoding";
        }
        // Vite's hashed assets never change under the same name, and any host worth the
        // name says so; without it Lighthouse flags uses-long-cache-ttl on every page.
        if (/^\/assets\//u.test(rel)) headers["Cache-Control"] = "public, max-age=31536000, immutable";
        headers["Content-Length"] = payload.length;
        res.writeHead(200, headers).end(req.method === "HEAD" ? undefined : payload);
      } catch {
        res.writeHead(404, { "Content-Type": "text/plain; charset=utf-8" }).end("not found");
      }
    })();
  });
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      resolve(server);
    });
  });
}

/* ------------------------------------------------------------ bytes per page */

const gzSizes = new Map();
async function gzSize(rel) {
  if (!gzSizes.has(rel)) gzSizes.set(rel, gzipSync(await readFile(path.join(DIST, rel))).length);
  return gzSizes.get(rel);
}

function attr(tag, name) {
  const m = new RegExp(`\\s${name}\\s*=\\s*(?:"([^"]*)"|'([^']*)'|([^\\s>]+))`, "iu").exec(tag);
  return m ? (m[1] ?? m[2] ?? m[3] ?? "") : undefined;
}

/** A reference from `fromRel` (a file in dist) to a local file, or undefined for anything else. */
function resolveLocal(fromRel, ref) {
  if (ref === undefined || ref === "" || /^(?:[a-z][\w+.-]*:|\/\/|#)/iu.test(ref)) return undefined;
  const clean = ref.split(/[?#]/u)[0];
  const base = clean.startsWith("/") ? "" : path.posix.dirname(fromRel);
  const rel = path.posix.normalize(path.posix.join(base, clean)).replace(/^\/+/u, "");
  return rel.startsWith("..") ? undefined : rel;
}

/** What the HTML itself asks for: scripts, module preloads and style sheets, plus inline code. */
function htmlRequests(rel, html) {
  const js = new Set();
  const css = new Set();
  let inlineJs = 0;
  let inlineCss = 0;
  for (const m of html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script>/giu)) {
    const tag = `<script${m[1]}>`;
    const type = (attr(tag, "type") ?? "").toLowerCase();
    if (type !== "" && type !== "module" && !type.includes("javascript")) continue;
    const src = resolveLocal(rel, attr(tag, "src"));
    if (src !== undefined) js.add(src);
    else inlineJs += gzipSync(m[2]).length;
  }
  for (const m of html.matchAll(/<link\b[^>]*>/giu)) {
    const relAttr = (attr(m[0], "rel") ?? "").toLowerCase().split(/\s+/u);
    const href = resolveLocal(rel, attr(m[0], "href"));
    if (href === undefined) continue;
    if (relAttr.includes("modulepreload")) js.add(href);
    else if (relAttr.includes("stylesheet")) css.add(href);
  }
  for (const m of html.matchAll(/<style\b[^>]*>([\s\S]*?)<\/style>/giu)) inlineCss += gzipSync(m[1]).length;
  return { js, css, inlineJs, inlineCss };
}

/**
 * The module graph: for each JS file its static imports, dynamic imports and the CSS it
 * brings. From Vite's manifest when the build writes one (build.manifest), which knows the
 * CSS of every chunk exactly; otherwise from the chunks' own import statements.
 */
async function moduleGraph(files) {
  const manifestPath = [".vite/manifest.json", "manifest.json"].find((p) => files.includes(p));
  if (manifestPath !== undefined) {
    const manifest = JSON.parse(await readFile(path.join(DIST, manifestPath), "utf8"));
    const byKey = new Map(Object.entries(manifest));
    const byFile = new Map();
    for (const chunk of byKey.values()) byFile.set(chunk.file, chunk);
    const fileOf = (key) => byKey.get(key)?.file;
    return {
      source: `Vite manifest (${manifestPath})`,
      widgetOf(file, names) {
        const src = byFile.get(file)?.src ?? "";
        return names.find((n) => src.startsWith(`src/widgets/${n}/`));
      },
      edges(file) {
        const chunk = byFile.get(file);
        if (chunk === undefined) return { imports: [], dynamic: [], css: [] };
        return {
          imports: (chunk.imports ?? []).map(fileOf).filter(Boolean),
          dynamic: (chunk.dynamicImports ?? []).map(fileOf).filter(Boolean),
          css: chunk.css ?? [],
        };
      },
    };
  }
  const known = new Set(files);
  const cache = new Map();
  return {
    source: "import statements in the built chunks (no Vite manifest in dist)",
    widgetOf(file, names) {
      const base = path.posix.basename(file);
      return names.find((n) => base.startsWith(`${n}-`));
    },
    edges(file) {
      if (cache.has(file)) return cache.get(file);
      const result = { imports: [], dynamic: [], css: [], lazyCss: [] };
      cache.set(file, result);
      return result;
    },
    async load(file) {
      if (!file.endsWith(".js") || !known.has(file)) return;
      const code = await readFile(path.join(DIST, file), "utf8");
      const edges = this.edges(file);
      const local = (spec) => {
        const rel = resolveLocal(file, spec);
        return rel !== undefined && known.has(rel) ? rel : undefined;
      };
      // Minified output: `import{a as b}from"./x.js"`, `import"./x.js"`, `export*from"./x.js"`.
      const staticRe = /(?:^|[;\s})])(?:import|export)\s*(?:[\w$*{},\s]*?\s*from\s*)?["']([^"'\n]+)["']/gu;
      for (const m of code.matchAll(staticRe)) {
        const rel = local(m[1]);
        if (rel !== undefined && !edges.imports.includes(rel)) edges.imports.push(rel);
      }
      for (const m of code.matchAll(/\bimport\s*\(\s*["']([^"'\n]+)["']\s*\)/gu)) {
        const rel = local(m[1]);
        if (rel !== undefined && !edges.dynamic.includes(rel)) edges.dynamic.push(rel);
      }
      // Vite names a lazy chunk's CSS in its importer's __vite__mapDeps, as paths relative to
      // the base: such a file, unless the HTML links it, loads with a dynamic import.
      for (const m of code.matchAll(/["']([^"'\s]+\.css)["']/gu)) {
        const name = path.posix.basename(m[1]);
        const rel = files.find((f) => path.posix.basename(f) === name);
        if (rel !== undefined && !edges.lazyCss.includes(rel)) edges.lazyCss.push(rel);
      }
    },
  };
}

async function pageBytes(rel, html, graph, names) {
  const present = new Set(names.filter((n) => new RegExp(`<${n}[\\s>]`, "u").test(html)));
  const req = htmlRequests(rel, html);
  const initialJs = new Set();
  const initialCss = new Set(req.css);
  const namedLazyCss = new Set();
  const visit = async (file, jsSet, cssSet) => {
    if (jsSet.has(file)) return [];
    jsSet.add(file);
    await graph.load?.(file);
    const e = graph.edges(file);
    for (const c of e.css) cssSet.add(c);
    for (const c of e.lazyCss ?? []) namedLazyCss.add(c);
    const dynamic = [...e.dynamic];
    for (const dep of e.imports) dynamic.push(...(await visit(dep, jsSet, cssSet)));
    return dynamic;
  };
  const pendingDynamic = [];
  for (const file of req.js) pendingDynamic.push(...(await visit(file, initialJs, initialCss)));
  // Anything reachable only through a dynamic import loads after the first paint: the
  // widgets' modules and three.js. A chunk that is also imported statically counts as initial.
  const lazyJs = new Set();
  const lazyCss = new Set();
  const seen = new Set(initialJs);
  const queue = [...pendingDynamic];
  while (queue.length > 0) {
    const file = queue.shift();
    if (seen.has(file)) continue;
    seen.add(file);
    const widget = graph.widgetOf(file, names);
    if (widget !== undefined && !present.has(widget)) continue;
    lazyJs.add(file);
    await graph.load?.(file);
    const e = graph.edges(file);
    for (const c of e.css) if (!initialCss.has(c)) lazyCss.add(c);
    for (const c of e.lazyCss ?? []) namedLazyCss.add(c);
    queue.push(...e.imports, ...e.dynamic);
  }
  for (const c of namedLazyCss) if (!initialCss.has(c)) lazyCss.add(c);
  const sum = async (set) => {
    let n = 0;
    for (const f of set) if (existsSync(path.join(DIST, f))) n += await gzSize(f);
    return n;
  };
  return {
    initialJs: (await sum(initialJs)) + req.inlineJs,
    lazyJs: await sum(lazyJs),
    initialCss: (await sum(initialCss)) + req.inlineCss,
    lazyCss: await sum(lazyCss),
    initialJsFiles: initialJs.size,
    lazyJsFiles: lazyJs.size,
    widgets: [...present],
  };
}

function is3d(html) {
  const body = /<body\b[^>]*>/iu.exec(html)?.[0] ?? "";
  const flag = attr(body, "data-needs-3d");
  if (flag !== undefined) return { value: flag === "true", from: "data-needs-3d" };
  const found = WIDGETS_3D.some((name) => new RegExp(`<${name}[\\s>]`, "u").test(html));
  return { value: found, from: "widget tags" };
}

/* ------------------------------------------------------------ Lighthouse */

const CATEGORIES = ["performance", "accessibility", "best-practices", "seo"];

/** The audits that cost points: failed ones in the scored categories, with where they failed. */
function failures(lhr) {
  const out = [];
  for (const id of CATEGORIES) {
    const category = lhr.categories[id];
    if (category === undefined) continue;
    for (const ref of category.auditRefs) {
      const audit = lhr.audits[ref.id];
      if (audit === undefined || audit.score === null) continue;
      if (!["binary", "numeric", "metricSavings"].includes(audit.scoreDisplayMode)) continue;
      // Performance metrics and insights below 0.9 are "needs improvement" in Lighthouse's
      // own colours; elsewhere any failure costs the category its 100.
      const threshold = id === "performance" ? 0.9 : 1;
      if (audit.score >= threshold) continue;
      if (id !== "performance" && ref.weight === 0 && audit.scoreDisplayMode === "metricSavings") continue;
      const items = Array.isArray(audit.details?.items) ? audit.details.items : [];
      const where = items
        .slice(0, 3)
        .map((item) => item.node?.selector ?? item.url ?? item.source?.url ?? item.description)
        .filter((s) => typeof s === "string" && s !== "")
        .map((s) => s.replace(/^https?:\/\/127\.0\.0\.1:\d+\//u, ""));
      out.push({
        unweighted: ref.weight === 0,
        category: id,
        id: ref.id,
        title: audit.title,
        score: audit.score,
        display: audit.displayValue ?? "",
        where,
        more: Math.max(0, items.length - where.length),
      });
    }
  }
  return out;
}

/** What Lighthouse saw arrive during the load, by resource type, in transferred (gzipped) bytes. */
function transferred(lhr) {
  const items = lhr.audits["network-requests"]?.details?.items ?? [];
  const sum = (type) =>
    items.filter((r) => r.resourceType === type).reduce((n, r) => n + (r.transferSize ?? 0), 0);
  return { js: sum("Script"), css: sum("Stylesheet"), fonts: sum("Font") };
}

/** Audits Lighthouse could not run: their verdict is missing, not passed. */
function erroredAudits(lhr) {
  return Object.values(lhr.audits)
    .filter((a) => a.scoreDisplayMode === "error")
    .map((a) => `${a.id} (${(a.errorMessage ?? "").slice(0, 120)})`);
}

async function runLighthouse(url, port) {
  const result = await lighthouse(url, {
    port,
    output: "json",
    logLevel: "error",
    onlyCategories: CATEGORIES,
  });
  if (result === undefined) throw new Error(`Lighthouse returned nothing for ${url}`);
  return result.lhr;
}

/* ------------------------------------------------------------ report */

const kib = (bytes) => (bytes / 1024).toFixed(1);
const files = (n) => (n === 1 ? "1 file" : `${n} files`);
const score = (lhr, id) => {
  const s = lhr.categories[id]?.score;
  return s === null || s === undefined ? undefined : Math.round(s * 100);
};

function targetCells(row) {
  if (row.error !== undefined) return ["not measured", "not measured", "not measured", "not measured"];
  const check = (ok, shown) => (ok ? `met (${shown})` : `**MISSED** (${shown})`);
  const perfTarget = row.threeD ? TARGETS.performance3d : TARGETS.performanceFlat;
  return [
    check(row.a11y === TARGETS.accessibility, row.a11y),
    check(row.bp === TARGETS.bestPractices, row.bp),
    check(row.perf >= perfTarget, `${row.perf} vs ≥ ${perfTarget}`),
    row.threeD
      ? "n/a (3D)"
      : check(row.bytes.initialJs <= TARGETS.initialJsFlatKiB * 1024, `${kib(row.bytes.initialJs)} KiB`),
  ];
}

function table(header, rows) {
  const lines = [`| ${header.join(" | ")} |`, `| ${header.map(() => "---").join(" | ")} |`];
  for (const r of rows) lines.push(`| ${r.map((c) => String(c).replaceAll("|", "\\|")).join(" | ")} |`);
  return lines.join("\n");
}

function report(rows, meta) {
  const out = [];
  out.push("# Lighthouse audit of the built site", "");
  out.push(
    `Lighthouse ${meta.lighthouse}, mobile profile (default form factor and simulated throttling), ` +
      `${meta.chrome}, pages served from dist/ with gzip on a local port, one page at a time. ` +
      `Generated ${meta.date}; ${RUNS === 1 ? "one run per page" : `median of ${RUNS} runs per page, by performance score`}. Byte sizes are gzipped (node:zlib, default level); the split comes from ${meta.graph}.`,
    "",
  );
  out.push("## Scores and bytes per page", "");
  out.push(
    table(
      [
        "Page",
        "3D",
        "Perf",
        "A11y",
        "BP",
        "SEO",
        "LCP",
        "TBT",
        "JS initial (KiB gz)",
        "JS lazy (KiB gz)",
        "CSS initial (KiB gz)",
        "CSS lazy (KiB gz)",
        "Loaded in the run: JS / CSS / fonts (KiB)",
        "CPU index",
      ],
      rows.map((r) => [
        r.page,
        r.threeD ? "yes" : "no",
        r.perf ?? "—",
        r.a11y ?? "—",
        r.bp ?? "—",
        r.seo ?? "—",
        r.lcp === undefined ? "—" : `${(r.lcp / 1000).toFixed(2)} s`,
        r.tbt === undefined ? "—" : `${Math.round(r.tbt)} ms`,
        `${kib(r.bytes.initialJs)} (${files(r.bytes.initialJsFiles)})`,
        `${kib(r.bytes.lazyJs)} (${files(r.bytes.lazyJsFiles)})`,
        kib(r.bytes.initialCss),
        kib(r.bytes.lazyCss),
        r.transfer === undefined
          ? "—"
          : `${kib(r.transfer.js)} / ${kib(r.transfer.css)} / ${kib(r.transfer.fonts)}`,
        r.benchmarkIndex === undefined ? "—" : Math.round(r.benchmarkIndex),
      ]),
    ),
    "",
  );
  out.push(
    "Initial: the HTML's scripts, module preloads and style sheets with their static imports, " +
      "what loads before the first interaction. Lazy: what the page's dynamic imports can add, " +
      "counting a widget's module only on a page that has the widget (embed.html gets its one " +
      "widget from ?widget=, so its lazy figure leaves the widget out). Loaded in the run: the " +
      "bytes Lighthouse saw transferred while loading the page, from its network records. " +
      "CPU index: Lighthouse's benchmarkIndex for the run; a low one (a busy machine) inflates TBT " +
      "and lowers the performance score.",
    "",
  );
  out.push("## Targets", "");
  out.push(
    `Accessibility and best practices ${TARGETS.accessibility} on every page; performance ≥ ${TARGETS.performanceFlat} ` +
      `without 3D, ≥ ${TARGETS.performance3d} with 3D; at most ${TARGETS.initialJsFlatKiB} KiB gzipped JS before the first ` +
      `interaction on a page without 3D.`,
    "",
  );
  out.push(
    table(
      ["Page", "Accessibility 100", "Best practices 100", "Performance", "Initial JS ≤ 40 KiB"],
      rows.map((r) => [r.page, ...targetCells(r)]),
    ),
    "",
  );
  const missed = rows.flatMap((r) =>
    targetCells(r).filter((c) => !c.startsWith("met") && !c.startsWith("n/a")),
  );
  out.push(
    missed.length === 0
      ? "All targets met."
      : `${missed.length} target checks missed or not measured out of ${rows.length * 4 - rows.filter((r) => r.threeD).length}.`,
    "",
  );
  const errored = new Map();
  for (const r of rows) for (const e of r.errored ?? []) errored.set(e, [...(errored.get(e) ?? []), r.page]);
  if (errored.size > 0) {
    out.push("## Audits Lighthouse could not run", "");
    for (const [e, pages] of errored) {
      out.push(`- ${e}: ${pages.length === rows.length ? "every page" : pages.join(", ")}`);
    }
    out.push("");
  }
  out.push("## Audits that cost points", "");
  const notes = rows.filter(
    (r) => r.error !== undefined || r.failures.length > 0 || r.threeDFrom !== "data-needs-3d",
  );
  if (notes.length === 0) out.push("None.", "");
  for (const r of notes) {
    out.push(`### ${r.page}`, "");
    if (r.error !== undefined) out.push(`- not measured: ${r.error}`);
    if (r.threeDFrom !== "data-needs-3d")
      out.push(`- no data-needs-3d on <body>: 3D decided from the widget tags`);
    for (const f of r.failures ?? []) {
      const where =
        f.where.length > 0 ? ` — ${f.where.join("; ")}${f.more > 0 ? `; and ${f.more} more` : ""}` : "";
      const shown = f.display !== "" ? `, ${f.display}` : "";
      const weight = f.unweighted && f.category !== "performance" ? ", not counted in the score" : "";
      out.push(
        `- ${f.category} \`${f.id}\` (score ${f.score.toFixed(2)}${shown}${weight}): ${f.title}${where}`,
      );
    }
    out.push("");
  }
  return out.join("\n");
}

/* ------------------------------------------------------------ main */

async function main() {
  if (!existsSync(path.join(DIST, "index.html"))) {
    throw new Error(`no build in ${DIST}: run \`vite build\` first (npm run audit does)`);
  }
  const files = await walk(DIST);
  // Page paths given on the command line audit just those, for checking one fix.
  const only = process.argv.slice(2);
  const pages = [
    ...files.filter((f) => f.endsWith(".html") && (only.length === 0 || only.includes(f))).sort(),
    // A lesson's deck is the same file in another mode: audited as a lecturer opens it.
    ...(only.length === 0 ? DECK_PAGES : only.filter((p) => p.includes("?"))),
  ];
  if (pages.length === 0)
    throw new Error(`no pages to audit in ${DIST} (asked for: ${only.join(", ") || "all"})`);
  const graph = await moduleGraph(files);
  const names = await widgetNames();
  await mkdir(RAW_DIR, { recursive: true });

  const server = await serve(DIST);
  const address = server.address();
  const origin = `http://127.0.0.1:${typeof address === "object" && address !== null ? address.port : 0}`;
  const chrome = await chromeLauncher.launch({ chromePath: CHROME_PATH, chromeFlags: CHROME_FLAGS });
  const rows = [];
  let lhVersion = "?";
  let chromeVersion = "Chromium";
  let unmeasured = 0;
  try {
    for (const page of pages) {
      const file = page.split("?")[0];
      const html = await readFile(path.join(DIST, file), "utf8");
      const threeD = is3d(html);
      const bytes = await pageBytes(file, html, graph, names);
      const row = { page, threeD: threeD.value, threeDFrom: threeD.from, bytes, failures: [] };
      process.stderr.write(`audit: ${page} … `);
      try {
        const runs = [];
        for (let i = 0; i < RUNS; i++) runs.push(await runLighthouse(`${origin}/${page}`, chrome.port));
        runs.sort((a, b) => (a.categories.performance?.score ?? 0) - (b.categories.performance?.score ?? 0));
        const lhr = runs[Math.floor(runs.length / 2)];
        await writeFile(path.join(RAW_DIR, page.replaceAll(/[/?]/gu, "__") + ".json"), JSON.stringify(lhr));
        lhVersion = lhr.lighthouseVersion;
        chromeVersion =
          lhr.environment?.hostUserAgent?.match(/(?:Headless)?Chrome\/[\d.]+/u)?.[0] ?? chromeVersion;
        if (lhr.runtimeError !== undefined)
          throw new Error(`${lhr.runtimeError.code}: ${lhr.runtimeError.message}`);
        Object.assign(row, {
          perf: score(lhr, "performance"),
          a11y: score(lhr, "accessibility"),
          bp: score(lhr, "best-practices"),
          seo: score(lhr, "seo"),
          lcp: lhr.audits["largest-contentful-paint"]?.numericValue,
          tbt: lhr.audits["total-blocking-time"]?.numericValue,
          failures: failures(lhr),
          transfer: transferred(lhr),
          benchmarkIndex: lhr.environment?.benchmarkIndex,
          errored: erroredAudits(lhr),
        });
        process.stderr.write(`perf ${row.perf}, a11y ${row.a11y}, bp ${row.bp}\n`);
      } catch (error) {
        row.error = error instanceof Error ? error.message : String(error);
        unmeasured++;
        process.stderr.write(`not measured: ${row.error}\n`);
      }
      rows.push(row);
    }
  } finally {
    chrome.kill();
    server.close();
  }

  const text = report(rows, {
    lighthouse: lhVersion,
    chrome: chromeVersion,
    date: new Date().toISOString().slice(0, 16).replace("T", " ") + " UTC",
    graph: graph.source,
  });
  process.stdout.write(text + "\n");
  await writeFile(REPORT, text + "\n");
  process.stderr.write(`audit: wrote ${path.relative(ROOT, REPORT)}; raw results in ${RAW_DIR}\n`);
  if (unmeasured > 0) process.exitCode = 1;
}

await main();

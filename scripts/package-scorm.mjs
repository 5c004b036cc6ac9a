/**
 * `npm run package:scorm`, after `vite build --mode scorm --outDir dist-scorm/site`: writes
 * dist-scorm/site/imsmanifest.xml and zips the folder as dist-scorm/rotations-in-3d.zip, a
 * single-SCO SCORM 1.2 package whose launch page is scorm.html. With $SCORM_OUT, the same in
 * that folder instead ($SCORM_OUT/site, $SCORM_OUT/rotations-in-3d.zip). Then checks what it wrote:
 * the manifest is well-formed XML with relative paths only, every file it lists is in the
 * zip, and every file in the zip (but the manifest itself) is listed. Any problem fails.
 */
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join, relative, resolve, sep } from "node:path";
import { readZip, writeZip } from "./zip.mjs";

const ROOT = resolve(import.meta.dirname, "..");
// SCORM_OUT builds elsewhere (a helper's own folder) without touching dist-scorm/.
const OUT = resolve(ROOT, process.env.SCORM_OUT ?? "dist-scorm");
const SITE = join(OUT, "site");
const ZIP = join(OUT, "rotations-in-3d.zip");
const LAUNCH = "scorm.html";
const MANIFEST = "imsmanifest.xml";

function fail(message) {
  console.error(`package:scorm: ${message}`);
  process.exit(1);
}

/** Every file under dir, "/"-separated, sorted; the build's own metadata (.vite/) left out. */
function listFiles(dir) {
  const walk = (d) =>
    readdirSync(d, { withFileTypes: true }).flatMap((e) => {
      const full = join(d, e.name);
      if (e.isDirectory()) return e.name === ".vite" ? [] : walk(full);
      return [relative(dir, full).split(sep).join("/")];
    });
  return walk(dir)
    .filter((f) => f !== MANIFEST)
    .sort();
}

const xml = (s) =>
  s.replace(/&/gu, "&amp;").replace(/</gu, "&lt;").replace(/>/gu, "&gt;").replace(/"/gu, "&quot;");
const href = (path) => path.split("/").map(encodeURIComponent).join("/");

/** The pass mark the launch page was built with (src/content/scorm-page.ts): one source. */
function masteryScore() {
  const html = readFileSync(join(SITE, LAUNCH), "utf8");
  const json = /<script type="application\/json" id="scorm-data">([^<]*)<\/script>/u.exec(html)?.[1];
  const score = json === undefined ? NaN : JSON.parse(json).masteryScore;
  if (typeof score !== "number" || !(score >= 0 && score <= 100)) fail(`${LAUNCH} has no mastery score`);
  return score;
}

function manifest({ name, version, title, files, mastery }) {
  const fileLines = files.map((f) => `      <file href="${xml(href(f))}" />`).join("\n");
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(name)}" version="${xml(version)}"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="${xml(name)}-org">
    <organization identifier="${xml(name)}-org">
      <title>${xml(title)}</title>
      <item identifier="${xml(name)}-item" identifierref="${xml(name)}-sco" isvisible="true">
        <title>${xml(`${title} (version ${version})`)}</title>
        <adlcp:masteryscore>${mastery}</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="${xml(name)}-sco" type="webcontent" adlcp:scormtype="sco" href="${LAUNCH}">
${fileLines}
    </resource>
  </resources>
</manifest>
`;
}

/**
 * Well-formedness, as far as this manifest can break it: one root, every tag closed in order,
 * attributes quoted and not repeated, only the five predefined entities or character
 * references. (The e2e test also parses it with Chromium's XML parser.)
 */
export function checkWellFormed(text) {
  const body = text.replace(/^<\?xml[^?]*\?>\s*/u, "");
  const stack = [];
  let roots = 0;
  const token =
    /<(\/?)([A-Za-z_][\w:.-]*)((?:\s+[A-Za-z_][\w:.-]*\s*=\s*(?:"[^"<]*"|'[^'<]*'))*)\s*(\/?)>|([^<]+)|(<)/gu;
  for (const m of body.matchAll(token)) {
    const [, close, tag, attrs, selfClose, textPart, stray] = m;
    if (stray !== undefined) return `a "<" that starts no tag at offset ${m.index}`;
    const chars = textPart ?? attrs ?? "";
    for (const amp of chars.matchAll(/&([^;\s]*);?/gu)) {
      if (!/^&(?:amp|lt|gt|quot|apos|#\d+|#x[0-9a-fA-F]+);$/u.test(amp[0])) return `bad entity ${amp[0]}`;
    }
    if (textPart !== undefined) {
      if (stack.length === 0 && textPart.trim() !== "") return "text outside the root element";
      continue;
    }
    if (close) {
      if (stack.pop() !== tag) return `</${tag}> closes nothing open`;
      continue;
    }
    const names = [...(attrs ?? "").matchAll(/([A-Za-z_][\w:.-]*)\s*=/gu)].map((a) => a[1]);
    if (new Set(names).size !== names.length) return `<${tag}> repeats an attribute`;
    if (stack.length === 0) roots++;
    if (!selfClose) stack.push(tag);
  }
  if (roots !== 1) return `${roots} root elements`;
  if (stack.length > 0) return `<${stack.at(-1)}> is never closed`;
  return undefined;
}

function main() {
  if (!existsSync(join(SITE, LAUNCH))) {
    fail(
      `no ${LAUNCH} in ${relative(ROOT, SITE)}: build it with vite build --mode scorm --outDir ${relative(ROOT, SITE)}`,
    );
  }
  const pkg = JSON.parse(readFileSync(join(ROOT, "package.json"), "utf8"));
  const files = listFiles(SITE);
  // The package registers no service worker: no worker file, and no registration in the code.
  const worker = files.find((f) => /(?:^|\/)(?:sw|service-worker|workbox-[\w-]+)\.js$/u.test(f));
  if (worker) fail(`${worker} is a service worker: the SCORM build must not have one`);
  const registers = files.find(
    (f) =>
      /\.(?:js|html)$/u.test(f) && readFileSync(join(SITE, f), "utf8").includes("serviceWorker.register"),
  );
  if (registers) fail(`${registers} registers a service worker: the SCORM build must not`);

  const mastery = masteryScore();
  const text = manifest({ name: pkg.name, version: pkg.version, title: "Rotations in 3D", files, mastery });
  writeFileSync(join(SITE, MANIFEST), text);
  const entries = [MANIFEST, ...files].map((name) => ({ name, data: readFileSync(join(SITE, name)) }));
  const zip = writeZip(entries);
  writeFileSync(ZIP, zip);

  // Check what was written, from the zip itself.
  const inZip = readZip(readFileSync(ZIP));
  const manifestEntry = inZip.find((e) => e.name === MANIFEST);
  if (!manifestEntry) fail(`the zip has no ${MANIFEST}`);
  const written = manifestEntry.data.toString("utf8");
  const problem = checkWellFormed(written);
  if (problem) fail(`${MANIFEST} is not well-formed XML: ${problem}`);
  const listed = [...written.matchAll(/<file href="([^"]*)"/gu)].map((m) => decodeURIComponent(m[1]));
  const names = new Set(inZip.map((e) => e.name));
  for (const f of listed) {
    if (f.startsWith("/") || f.includes("..") || /^[a-z][a-z0-9+.-]*:/iu.test(f))
      fail(`${f} is not a relative path`);
    if (!names.has(f)) fail(`${MANIFEST} lists ${f}, which is not in the zip`);
  }
  const unlisted = [...names].filter((n) => n !== MANIFEST && !listed.includes(n));
  if (unlisted.length > 0) fail(`in the zip but not in ${MANIFEST}: ${unlisted.join(", ")}`);
  if (!listed.includes(LAUNCH)) fail(`${MANIFEST} does not list the launch page ${LAUNCH}`);
  const unpacked = entries.reduce((n, e) => n + e.data.length, 0);
  console.log(
    `package:scorm: ${relative(ROOT, ZIP)}: ${(statSync(ZIP).size / 1024).toFixed(0)} kB ` +
      `(${(unpacked / 1024).toFixed(0)} kB unpacked), ${inZip.length} files, version ${pkg.version}, ` +
      `mastery score ${mastery}`,
  );
}

if (process.argv[1] === import.meta.filename) main();

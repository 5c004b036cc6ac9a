/**
 * What the browser benchmarks share (frames.mjs, soak.mjs): the Chromium flags that give
 * WebGL2 on SwiftShader without a GPU, and a static server for a build on loopback, so that
 * a benchmark measures the built site as a reader gets it.
 */
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import path from "node:path";

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".css": "text/css",
  ".woff2": "font/woff2",
  ".svg": "image/svg+xml",
  ".json": "application/json",
  ".png": "image/png",
  ".webmanifest": "application/manifest+json",
};

export const ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--enable-unsafe-swiftshader",
];

/** Serves the folder `root` on 127.0.0.1 at a free port; resolves to the listening server. */
export function serve(root) {
  const server = createServer((req, res) => {
    void (async () => {
      try {
        let rel = decodeURIComponent(new URL(req.url ?? "/", "http://localhost").pathname);
        if (rel.endsWith("/")) rel += "index.html";
        const file = path.resolve(root, "." + rel);
        // A path that climbs out of the build is refused, not read.
        if (!file.startsWith(root + path.sep)) throw new Error("outside");
        const body = await readFile(file);
        res
          .writeHead(200, { "Content-Type": MIME[path.extname(file)] ?? "application/octet-stream" })
          .end(body);
      } catch {
        res.writeHead(404).end();
      }
    })();
  });
  return new Promise((resolve) => {
    server.listen(0, "127.0.0.1", () => {
      resolve(server);
    });
  });
}

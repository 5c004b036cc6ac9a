/**
 * The smallest static server that behaves like a course unpacked somewhere deep in an LMS:
 * the built site answers only under a nested sub-path, and everything else is a 404. A page
 * that reaches for "/assets/…" instead of "./assets/…" breaks here as it would in Canvas.
 */
import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { extname, join, normalize, sep } from "node:path";

const MIME: Readonly<Record<string, string>> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".jpeg": "image/jpeg",
  ".gif": "image/gif",
  ".webp": "image/webp",
  ".avif": "image/avif",
  ".ico": "image/x-icon",
  ".woff": "font/woff",
  ".woff2": "font/woff2",
  ".ttf": "font/ttf",
  ".otf": "font/otf",
  ".wasm": "application/wasm",
  ".txt": "text/plain; charset=utf-8",
  ".xml": "application/xml; charset=utf-8",
  ".webmanifest": "application/manifest+json",
  ".glb": "model/gltf-binary",
  ".gltf": "model/gltf+json",
};

export function mimeType(path: string): string {
  return MIME[extname(path).toLowerCase()] ?? "application/octet-stream";
}

export interface StaticServer {
  /** Ends with "/": the site's root, e.g. http://127.0.0.1:41234/courses/rotations/ */
  readonly baseURL: string;
  close(): Promise<void>;
}

function notFound(res: import("node:http").ServerResponse, why: string): void {
  res.writeHead(404, { "content-type": "text/plain; charset=utf-8", "cache-control": "no-store" });
  res.end(`404: ${why}\n`);
}

/** Serves `root` at `mount` (which must start and end with "/") on 127.0.0.1, on a free port. */
/**
 * `cacheControl` is "no-store" unless given: every run must see the build just made. A test
 * of the back/forward cache passes "no-cache" (revalidate each time), since Chromium keeps no
 * "no-store" page in that cache.
 */
export async function serveStatic(
  root: string,
  mount: string,
  cacheControl = "no-store",
): Promise<StaticServer> {
  if (!mount.startsWith("/") || !mount.endsWith("/")) throw new Error(`mount must be /…/, got ${mount}`);
  const rootDir = normalize(root);

  const server: Server = createServer((req, res) => {
    void (async () => {
      if (req.method !== "GET" && req.method !== "HEAD") {
        res.writeHead(405, { allow: "GET, HEAD" });
        res.end();
        return;
      }
      const url = new URL(req.url ?? "/", "http://localhost");
      let pathname: string;
      try {
        pathname = decodeURIComponent(url.pathname);
      } catch {
        notFound(res, "malformed path");
        return;
      }
      if (pathname === mount.slice(0, -1)) {
        res.writeHead(301, { location: mount + url.search });
        res.end();
        return;
      }
      if (!pathname.startsWith(mount)) {
        notFound(res, `outside the site (${mount})`);
        return;
      }
      let rel = pathname.slice(mount.length);
      if (rel === "" || rel.endsWith("/")) rel += "index.html";
      const file = normalize(join(rootDir, rel));
      if (file !== rootDir && !file.startsWith(rootDir + sep)) {
        notFound(res, "outside the site");
        return;
      }
      let size: number;
      try {
        const s = await stat(file);
        if (!s.isFile()) {
          notFound(res, "not a file");
          return;
        }
        size = s.size;
      } catch {
        notFound(res, "no such file");
        return;
      }
      res.writeHead(200, {
        "content-type": mimeType(file),
        "content-length": size,
        // Every run must see the build just made, never a cached one.
        "cache-control": cacheControl,
        "x-content-type-options": "nosniff",
      });
      if (req.method === "HEAD") {
        res.end();
        return;
      }
      createReadStream(file)
        .on("error", () => res.destroy())
        .pipe(res);
    })();
  });

  await new Promise<void>((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      resolve();
    });
  });
  const { port } = server.address() as AddressInfo;
  return {
    baseURL: `http://127.0.0.1:${port}${mount}`,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => {
          resolve();
        });
      }),
  };
}

/**
 * Loads the math module the way the course ships it, bundled into one scope, instead of
 * through Vitest's module runner.
 *
 * The runner turns every import into a property read on the imported module's exports
 * object, a dictionary-mode object with a getter per export, and does so on every call,
 * including the calls between src/math files (interpolate → quat → vec3). In a hot loop
 * that costs about 15 ns a call (gl-matrix's quat.multiply: 22 ns through the runner,
 * 5 ns when bound directly), which would be charged to our code and not to three.js,
 * which Vitest loads natively. A production build has none of it: Vite's bundler turns
 * the same imports into direct calls. So the benchmark bundles src/math with Vite's own
 * build and evaluates the result in this context.
 */
import { runInThisContext } from "node:vm";
import { fileURLToPath } from "node:url";
import { build } from "vite";
import type * as GlLib from "./gl";
import type * as MathLib from "./lib";

export type BundledMath = typeof MathLib;
export type BundledGl = typeof GlLib;

export function loadBundledMath(): Promise<BundledMath> {
  return loadBundled("./lib.ts") as Promise<BundledMath>;
}

export function loadBundledGl(): Promise<BundledGl> {
  return loadBundled("./gl.ts") as Promise<BundledGl>;
}

async function loadBundled(entry: string): Promise<object> {
  const result = await build({
    configFile: false,
    logLevel: "silent",
    root: fileURLToPath(new URL("..", import.meta.url)),
    publicDir: false,
    build: {
      write: false,
      // Minification renames but does not change what the JIT compiles; readable output
      // makes a profile of the benchmark easier to read.
      minify: false,
      lib: { entry: fileURLToPath(new URL(entry, import.meta.url)), formats: ["cjs"] },
    },
  });
  const outputs = Array.isArray(result) ? result : [result];
  const chunk = outputs.flatMap((o) => ("output" in o ? o.output : [])).find((c) => c.type === "chunk");
  if (chunk?.type !== "chunk") throw new Error(`bundling ${entry} produced no code`);
  // CommonJS output needs nothing but an exports object: it has no imports left.
  const factory = runInThisContext(`(function (exports) {\n${chunk.code}\n})`, {
    filename: `${entry}.bundle.cjs`,
  }) as (exports: object) => void;
  const exports = {};
  factory(exports);
  return exports;
}

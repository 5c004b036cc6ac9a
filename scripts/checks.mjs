/**
 * The checks before the browser tests, side by side: the typecheck, the lint, the format check
 * and the unit tests. One after another they left one of CI's two cores idle for much of a
 * minute (tsc is one thread; eslint is barely more); together they keep both busy. Each one's
 * output is printed whole when it ends, so that the log reads as if they had run in turn, and
 * the run fails if any of them does.
 */
import { spawn } from "node:child_process";

const CHECKS = [
  ["typecheck", "tsc", ["--noEmit"]],
  ["lint", "eslint", ["."]],
  ["format", "prettier", ["--check", "."]],
  ["unit tests", "vitest", ["run"]],
];

function run([name, command, args]) {
  return new Promise((resolve) => {
    const started = Date.now();
    const child = spawn("npx", ["--no-install", command, ...args], {
      stdio: ["ignore", "pipe", "pipe"],
      env: { ...process.env, FORCE_COLOR: process.env.FORCE_COLOR ?? "1" },
    });
    const out = [];
    child.stdout.on("data", (d) => out.push(d));
    child.stderr.on("data", (d) => out.push(d));
    child.on("close", (code) => {
      const seconds = ((Date.now() - started) / 1000).toFixed(1);
      process.stdout.write(`\n=== ${name}: ${command} ${args.join(" ")} (${seconds} s, exit ${code})\n`);
      process.stdout.write(Buffer.concat(out));
      resolve(code === 0);
    });
    child.on("error", (e) => {
      process.stdout.write(`\n=== ${name}: could not start ${command}: ${e.message}\n`);
      resolve(false);
    });
  });
}

const results = await Promise.all(CHECKS.map(run));
const failed = CHECKS.filter((_, i) => !results[i]).map(([name]) => name);
if (failed.length > 0) {
  process.stdout.write(`\nFailed: ${failed.join(", ")}.\n`);
  process.exit(1);
}

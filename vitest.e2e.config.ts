/**
 * The browser tests: the built site (dist/, made by `vite build` in `npm run test:e2e`),
 * served under a nested sub-path and driven with Chromium through playwright-core.
 */
import { defineConfig } from "vitest/config";
import LongestFirst from "./tests/e2e/setup/sequencer";

export default defineConfig({
  test: {
    include: ["tests/e2e/**/*.e2e.ts"],
    globalSetup: ["tests/e2e/setup/global.ts"],
    // Two cores, and Chromium (SwiftShader's WebGL most of all) wants more of them than the
    // test code does: two workers, each keeping one browser for all the files it runs.
    pool: "forks",
    maxWorkers: 2,
    // Without isolation a worker process runs file after file with the same globals, so the
    // browser it launched for its first file (kept on globalThis) serves all the others.
    isolate: false,
    testTimeout: 120_000,
    hookTimeout: 120_000,
    teardownTimeout: 30_000,
    reporters: ["default"],
    // Longest files first, so that both workers end together (see the sequencer).
    sequence: { sequencer: LongestFirst },
  },
});

import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["tests/**/*.test.ts"],
    setupFiles: ["tests/setup/fast-check.ts"],
    benchmark: { include: ["bench/**/*.bench.ts"] },
    // Two cores on the CI machine: one worker per core.
    maxWorkers: 2,
  },
});

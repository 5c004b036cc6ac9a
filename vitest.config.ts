import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["tests/**/*.test.ts"],
    benchmark: { include: ["bench/**/*.bench.ts"] },
    // Two cores on the CI machine: one worker per core.
    maxWorkers: 2,
  },
});

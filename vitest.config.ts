import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["tests/**/*.test.ts"],
    setupFiles: ["tests/setup/fast-check.ts"],
    benchmark: { include: ["bench/**/*.bench.ts"] },
    // Two cores on the CI machine: one worker per core.
    maxWorkers: 2,
    // One module graph per worker, not one per file: 56 s → 35 s on CI's two cores (imports
    // and environments were 27 s of it). The files share no state that one of them changes
    // and another reads: the suite passes with its files shuffled (--sequence.shuffle.files).
    isolate: false,
  },
});

import { defineConfig } from 'vitest/config';

// The frame-time benchmark (make bench-viewer): not part of the tests.
export default defineConfig({
  test: { include: ['test/bench/**/*.bench-run.ts'], testTimeout: 600_000, hookTimeout: 120_000, fileParallelism: false },
});

import { defineConfig } from 'vitest/config';

// End-to-end tests: playwright-core drives Debian's chromium against the built viewer.
export default defineConfig({
  test: { include: ['test/e2e/**/*.test.ts'], testTimeout: 120_000, hookTimeout: 120_000, fileParallelism: false },
});

import { defineConfig } from 'vitest/config';

// The viewer imports the scenario files from ../scenarios (bundled at build time) and loads the
// core from public/cpgwalk.wasm (copied there by `make wasm`).
export default defineConfig({
  base: './',
  server: { host: '127.0.0.1', port: 8080, strictPort: true, fs: { allow: ['..'] } },
  preview: { host: '127.0.0.1', port: 8080, strictPort: true },
  build: { target: 'es2022', chunkSizeWarningLimit: 2000 },
  test: { include: ['test/unit/**/*.test.ts', 'test/determinism/**/*.test.ts'], testTimeout: 60_000 },
});

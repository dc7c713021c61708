// Vitest: unit tests of the TypeScript side and tests of the .wasm core under Node.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts', 'tests/wasm/**/*.test.ts'],
    testTimeout: 120_000,
    hookTimeout: 120_000,
  },
});

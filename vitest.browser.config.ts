// Vitest for the browser end-to-end tests (tests/browser): the built editor in Debian's
// headless Chromium through playwright-core; run with `npx vitest run -c vitest.browser.config.ts`.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    globalSetup: ['tests/browser/global-setup.ts'],
    testTimeout: 120_000,
    hookTimeout: 180_000,
    fileParallelism: false,
  },
});

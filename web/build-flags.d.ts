// Constants the Vite build replaces (vite.config.ts `define`), so that code behind them is
// left out of a build that does not need it.

/**
 * True in the browser tests' build (`vite build --mode test`): the test hook
 * (window.__hedgehog) and the worker's test-only calls are compiled in. False in production.
 */
declare const __HEDGEHOG_TEST_HOOKS__: boolean;

// Entry of `npm run bench`: loads the TypeScript benchmark (bench/browser-bench.ts) through
// Vite's module runner, so that it shares the browser tests' harness without a build step.
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const entry = fileURLToPath(new URL('./browser-bench.ts', import.meta.url));
const { module } = await runnerImport(entry, { configFile: false, logLevel: 'error' });
await module.main();

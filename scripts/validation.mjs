// Entry of `npm run validation`: the sweeps of docs/validation.md through the CLI, its plots
// (docs/images/validation-*.svg) and numbers (docs/validation-data.json). Loads the TypeScript
// script (scripts/validation.ts) through Vite's module runner, as `npm run bench` does.
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const entry = fileURLToPath(new URL('./validation.ts', import.meta.url));
const { module } = await runnerImport(entry, { configFile: false, logLevel: 'error' });
await module.main();

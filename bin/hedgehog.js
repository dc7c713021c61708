#!/usr/bin/env node
// The hedgehog command: runs the compiled CLI (npm run build makes dist/ and build/wasm/).
import { existsSync } from 'node:fs';

const entry = new URL('../dist/web/cli/main.js', import.meta.url);
if (!existsSync(entry)) {
  process.stderr.write('hedgehog: not built yet; run `npm run build` in the repository first\n');
  process.exit(1);
}
const { main } = await import(entry.href);
process.exitCode = await main(process.argv.slice(2));

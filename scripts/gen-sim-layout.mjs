// Writes wasm-core/src/bindings/sim_layout.h from web/design/sim-layout.ts (through the
// compiled CLI in dist/, so run `npx tsc -p tsconfig.node.json` first: `npm run gen:layout`).
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { renderCHeader } from '../dist/web/design/sim-layout.js';

const out = fileURLToPath(new URL('../wasm-core/src/bindings/sim_layout.h', import.meta.url));
writeFileSync(out, renderCHeader());
console.log(`wrote ${out}`);

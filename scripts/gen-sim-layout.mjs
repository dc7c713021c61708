// Writes the core's generated layout headers (through the compiled CLI in dist/, so run
// `npx tsc -p tsconfig.node.json` first: `npm run gen:layout`):
// wasm-core/src/bindings/sim_layout.h from web/design/sim-layout.ts (the simulation block) and
// wasm-core/src/sim/frame_layout.h from web/design/trajectory.ts (a frame of the output).
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { renderCHeader } from '../dist/web/design/sim-layout.js';
import { renderFrameHeader } from '../dist/web/design/trajectory.js';

for (const [path, text] of [
  ['../wasm-core/src/bindings/sim_layout.h', renderCHeader()],
  ['../wasm-core/src/sim/frame_layout.h', renderFrameHeader()],
]) {
  const out = fileURLToPath(new URL(path, import.meta.url));
  writeFileSync(out, text);
  console.log(`wrote ${out}`);
}

// Loads the WebAssembly core in Node (CLI, tests, benchmark): the ES module glue from
// build/wasm with the .wasm bytes read from disk (the web build cannot locate files in Node).
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { HedgehogCore } from './core.js';
import type { CreateHedgehogWasm } from './wasm-module.js';

/** The repository (package) root: the nearest folder above this file with a package.json. */
export function packageRoot(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  while (!existsSync(join(dir, 'package.json'))) {
    const up = dirname(dir);
    if (up === dir) throw new Error('hedgehog: cannot find the package root');
    dir = up;
  }
  return dir;
}

let loaded: Promise<HedgehogCore> | undefined;

/** The core, loaded once per process. */
export function loadCore(): Promise<HedgehogCore> {
  loaded ??= (async () => {
    const dir = join(packageRoot(), 'build', 'wasm');
    const glue = join(dir, 'hedgehog-core.mjs');
    if (!existsSync(glue)) {
      throw new Error(`hedgehog: the WebAssembly core is not built (${glue}); run npm run build`);
    }
    const mod = (await import(pathToFileURL(glue).href)) as { default: CreateHedgehogWasm };
    const wasm = await mod.default({ wasmBinary: readFileSync(join(dir, 'hedgehog-core.wasm')) });
    return new HedgehogCore(wasm);
  })();
  return loaded;
}

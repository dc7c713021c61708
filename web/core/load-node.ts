// Loads the WebAssembly core in Node (CLI, tests, benchmark): the ES module glue from
// build/wasm, instantiating a module compiled once per process from the .wasm bytes on disk
// (the web build cannot locate files in Node), or the module a worker thread was given.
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

/**
 * A compiled WebAssembly.Module, opaque here (the CLI's TypeScript lib has no WebAssembly
 * types; Node has the API), and the two calls of that API used.
 */
export type WasmModule = object & { readonly __compiledWasm?: never };
type WasmInstance = object;
const wasmApi = (
  globalThis as unknown as {
    WebAssembly: {
      compile(bytes: Uint8Array): Promise<WasmModule>;
      instantiate(module: WasmModule, imports: object): Promise<WasmInstance>;
    };
  }
).WebAssembly;

/** The Emscripten factory's options used here (instantiateWasm: Emscripten's own hook). */
type NodeCoreOptions = Parameters<CreateHedgehogWasm>[0] & {
  instantiateWasm?: (
    imports: object,
    receive: (instance: WasmInstance, module: WasmModule) => void,
  ) => object;
};

function wasmDir(): string {
  return join(packageRoot(), 'build', 'wasm');
}

let compiled: Promise<WasmModule> | undefined;

/**
 * The core's compiled WebAssembly module, compiled once per process. A WebAssembly.Module is
 * structured-cloneable: worker threads given it (workerData) instantiate it without compiling.
 */
export function coreModule(): Promise<WasmModule> {
  compiled ??= wasmApi.compile(readFileSync(join(wasmDir(), 'hedgehog-core.wasm')));
  return compiled;
}

let loaded: Promise<HedgehogCore> | undefined;

/**
 * The core, loaded once per process: an instance of `module` where given (a worker thread
 * given its parent's), else of coreModule().
 */
export function loadCore(module?: WasmModule): Promise<HedgehogCore> {
  loaded ??= (async () => {
    const glue = join(wasmDir(), 'hedgehog-core.mjs');
    if (!existsSync(glue)) {
      throw new Error(`hedgehog: the WebAssembly core is not built (${glue}); run npm run build`);
    }
    const mod = (await import(pathToFileURL(glue).href)) as {
      default: (options: NodeCoreOptions) => ReturnType<CreateHedgehogWasm>;
    };
    const compiledModule = module ?? (await coreModule());
    let fail: (error: unknown) => void = () => {};
    const failed = new Promise<never>((_, reject) => (fail = reject));
    const wasm = await Promise.race([
      mod.default({
        instantiateWasm: (imports, receive) => {
          wasmApi
            .instantiate(compiledModule, imports)
            .then((instance) => receive(instance, compiledModule), fail);
          return {};
        },
      }),
      failed,
    ]);
    return new HedgehogCore(wasm);
  })();
  return loaded;
}

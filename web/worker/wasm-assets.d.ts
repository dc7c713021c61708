// Types of the build outputs the worker imports through Vite: the core's ES module glue
// (build/wasm/hedgehog-core.mjs) and the URL of its .wasm file.
declare module '*/hedgehog-core.mjs' {
  import type { CreateHedgehogWasm } from '../core/wasm-module.js';
  const createHedgehogCore: CreateHedgehogWasm;
  export default createHedgehogCore;
}

declare module '*.wasm?url' {
  const url: string;
  export default url;
}

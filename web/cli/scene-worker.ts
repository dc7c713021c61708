// A worker thread of `hedgehog scene` (scene-pool.ts): instantiates the WebAssembly module its
// parent compiled (no compile here), takes the prepared scene from its workerData, and
// simulates the objects it is sent, one message each (the object's index), replying with the
// object's frames (their buffer transferred, not copied).
import { parentPort, workerData } from 'node:worker_threads';

import { CoreError } from '../core/core.js';
import { loadCore } from '../core/load-node.js';
import type { WasmModule } from '../core/load-node.js';
import type { ObjectFall, PreparedScene } from '../scene/run.js';
import { simulateObjectFall } from '../scene/run.js';

/** The worker's reply for one object. */
export type SceneWorkerReply = ObjectFall | { index: number; error: string; badInput: boolean };

const port = parentPort;
if (!port) throw new Error('scene-worker.ts runs as a worker thread');
/** What a scene worker is started with. */
export interface SceneWorkerData {
  prepared: PreparedScene;
  module: WasmModule;
}

const { prepared, module } = workerData as SceneWorkerData;
const core = await loadCore(module);
port.on('message', (index: number) => {
  try {
    const fall = simulateObjectFall(core, prepared, index);
    port.postMessage(fall satisfies SceneWorkerReply, [fall.frames.buffer]);
  } catch (error) {
    const reply: SceneWorkerReply = {
      index,
      error: error instanceof Error ? error.message : String(error),
      badInput: error instanceof CoreError,
    };
    port.postMessage(reply);
  }
});

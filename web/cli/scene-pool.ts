// The worker-thread pool of `hedgehog scene --threads N`: N workers (scene-worker.ts), each
// with its own instance of the core's module (compiled once, here, and given to every worker),
// take the objects as web/scene/run.ts poolRunner hands them out (the editor's pool does the
// same); results are put back in object order, so the scene is the same whatever the number
// of threads (an object's frames depend on its own inputs only).
import { Worker } from 'node:worker_threads';

import { CoreError } from '../core/core.js';
import { coreModule } from '../core/load-node.js';
import type { SimulationResult } from '../core/core.js';
import type { ObjectRunner, PreparedScene } from '../scene/run.js';
import { poolRunner } from '../scene/run.js';
import type { SceneWorkerData, SceneWorkerReply } from './scene-worker.js';

/** A runner over `threads` worker threads (the workers end when the run does). */
export function workerRunner(prepared: PreparedScene, threads: number): ObjectRunner {
  return async (indices, onDone) => {
    if (indices.length === 0) return [];
    const workerData: SceneWorkerData = { prepared, module: await coreModule() };
    /** The objects sent and not answered, by index. */
    const pending = new Map<
      number,
      { resolve(r: SimulationResult): void; reject(e: Error): void }
    >();
    const count = Math.max(1, Math.min(threads, indices.length));
    const workers = Array.from({ length: count }, () => {
      const worker = new Worker(new URL('./scene-worker.js', import.meta.url), { workerData });
      worker.on('error', (error) => {
        for (const p of pending.values()) p.reject(error);
        pending.clear();
      });
      worker.on('message', (reply: SceneWorkerReply) => {
        const p = pending.get(reply.index);
        pending.delete(reply.index);
        if (!('error' in reply)) {
          p?.resolve(reply);
        } else {
          const message = `object ${reply.index}: ${reply.error}`;
          p?.reject(reply.badInput ? new CoreError(message) : new Error(message));
        }
      });
      return worker;
    });
    const run = (w: number, index: number) =>
      new Promise<SimulationResult>((resolve, reject) => {
        pending.set(index, { resolve, reject });
        workers[w].postMessage(index);
      });
    try {
      return await poolRunner(count, run)(indices, onDone);
    } finally {
      await Promise.all(workers.map((w) => w.terminate()));
    }
  };
}

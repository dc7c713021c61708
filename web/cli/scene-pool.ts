// The worker-thread pool of `hedgehog scene --threads N`: N workers (scene-worker.ts), each
// with its own instance of the core's module (compiled once, here, and given to every worker),
// take the objects one at a time, each worker holding IN_FLIGHT of them so that it never
// waits for its next one; results are put back in object order, so the scene is the same
// whatever the number of threads (an object's frames depend on its own inputs only).
import { Worker } from 'node:worker_threads';

import { CoreError } from '../core/core.js';
import { coreModule } from '../core/load-node.js';
import type { SimEnd, SimulationResult } from '../core/core.js';
import type { ObjectRunner, PreparedScene } from '../scene/run.js';
import type { SceneWorkerData, SceneWorkerReply } from './scene-worker.js';

/** Objects sent to a worker ahead of its replies: one running, one waiting in its queue. */
const IN_FLIGHT = 2;

/** A runner over `threads` worker threads (the workers end when the run does). */
export function workerRunner(prepared: PreparedScene, threads: number): ObjectRunner {
  return async (indices, onDone) => {
    const module = indices.length === 0 ? undefined : await coreModule();
    return new Promise<SimulationResult[]>((resolve, reject) => {
      if (indices.length === 0) {
        resolve([]);
        return;
      }
      const results = new Array<SimulationResult>(indices.length);
      const slot = new Map(indices.map((index, i) => [index, i]));
      const workers: Worker[] = [];
      let next = 0;
      let finished = 0;
      let failed = false;
      const stop = () => Promise.all(workers.map((w) => w.terminate()));
      const fail = (error: Error) => {
        if (failed) return;
        failed = true;
        void stop().then(() => reject(error));
      };
      const feed = (worker: Worker) => {
        if (next < indices.length) worker.postMessage(indices[next++]);
      };
      const count = Math.max(1, Math.min(threads, indices.length));
      for (let w = 0; w < count; w++) {
        const workerData: SceneWorkerData = { prepared, module: module! };
        const worker = new Worker(new URL('./scene-worker.js', import.meta.url), { workerData });
        workers.push(worker);
        worker.on('error', fail);
        worker.on('message', (reply: SceneWorkerReply) => {
          if (failed) return;
          if ('error' in reply) {
            const message = `object ${reply.index}: ${reply.error}`;
            fail(reply.badInput ? new CoreError(message) : new Error(message));
            return;
          }
          const { frames, frameCount } = reply;
          results[slot.get(reply.index)!] = { frames, frameCount, end: reply.end as SimEnd };
          onDone(reply.index);
          if (++finished === indices.length) {
            void stop().then(() => resolve(results));
          } else {
            feed(worker);
          }
        });
        for (let k = 0; k < IN_FLIGHT; k++) feed(worker);
      }
    });
  };
}

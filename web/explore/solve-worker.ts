// The solve worker: a core of its own for the ensemble, "land here" and "follow a path"
// (solve-protocol.ts, answered by solve-answers.ts, their buffers transferred). Requests run
// one after another; progress is posted at most every PROGRESS_MS; a cancel ends this worker
// (solve-client.ts), so nothing here needs to stop.
import createHedgehogCore from '../../build/wasm/hedgehog-core.mjs';
import wasmUrl from '../../build/wasm/hedgehog-core.wasm?url';
import { HedgehogCore } from '../core/core.js';
import type { HedgehogWasm } from '../core/wasm-module.js';
import type { Progress } from '../steer/budget.js';
import { transferablesOf } from '../worker/protocol.js';
import { solveAnswer } from './solve-answers.js';
import type { SolveMessage, SolveRequest } from './solve-protocol.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const PROGRESS_MS = 60;

const post = (message: SolveMessage, transfer: Transferable[] = []) =>
  scope.postMessage(message, transfer);

const corePromise = createHedgehogCore({ locateFile: () => wasmUrl }).then(
  (wasm: HedgehogWasm) => new HedgehogCore(wasm),
);
corePromise.then(
  () => post({ type: 'ready', ok: true }),
  (error: unknown) => post({ type: 'ready', ok: false, error: String(error) }),
);

function progressOf(id: number): (p: Progress) => void {
  let last = 0;
  return (progress) => {
    const now = performance.now();
    if (now - last < PROGRESS_MS) return;
    last = now;
    post({ type: 'progress', id, progress: { ...progress } });
  };
}

let queue: Promise<void> = Promise.resolve();
scope.onmessage = (event: MessageEvent<SolveRequest>) => {
  const request = event.data;
  queue = queue.then(async () => {
    try {
      const core = await corePromise;
      const result = solveAnswer(core, request, progressOf(request.id));
      post({ type: 'done', id: request.id, ok: true, result }, transferablesOf(result));
    } catch (error) {
      const e = error instanceof Error ? error : new Error(String(error));
      post({
        type: 'done',
        id: request.id,
        ok: false,
        error: { name: e.name, message: e.message },
      });
    }
  });
};

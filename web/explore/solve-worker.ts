// The solve worker: a core of its own for the ensemble, "land here" and "follow a path"
// (solve-protocol.ts). Requests run one after another; progress is posted at most every
// PROGRESS_MS; a cancel ends this worker (solve-client.ts), so nothing here needs to stop.
import createHedgehogCore from '../../build/wasm/hedgehog-core.mjs';
import wasmUrl from '../../build/wasm/hedgehog-core.wasm?url';
import { HedgehogCore } from '../core/core.js';
import type { HedgehogWasm } from '../core/wasm-module.js';
import type { HistoryEntry } from '../design/types.js';
import type { Progress } from '../steer/budget.js';
import { followPath } from '../steer/follow.js';
import { solveLanding } from '../steer/land.js';
import { parseTargetPath } from '../steer/path-csv.js';
import { FREE_QUANTITIES } from '../steer/start-space.js';
import { ensembleWorlds } from './ensemble-worlds.js';
import type { FollowAnswer, LandAnswer, SolveMessage, SolveRequest } from './solve-protocol.js';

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

function run(
  core: HedgehogCore,
  request: SolveRequest,
): { result: unknown; transfer: Transferable[] } {
  const contactVertices = request.input.contactVertices ?? undefined;
  const design = request.input.design;
  const began = performance.now();
  switch (request.type) {
    case 'ensemble': {
      const result = ensembleWorlds(core, request.input, request);
      return { result, transfer: [result.frames.buffer, result.offsets.buffer] };
    }
    case 'land': {
      // The gust seed is free only where the design has gusts (else it changes nothing).
      const gusty = design.air.gust.intensity.some((s) => s > 0);
      const solved = solveLanding(core, design, request.target, {
        free: gusty ? FREE_QUANTITIES : FREE_QUANTITIES.filter((q) => q !== 'wind-seed'),
        contactVertices,
        onProgress: progressOf(request.id),
      });
      const result: LandAnswer = {
        reached: solved.reached,
        landing: solved.landing,
        miss: solved.miss,
        timeMiss: solved.timeMiss,
        evaluations: solved.evaluations,
        set: solved.entry ? solved.entry.set : null,
        notes: solved.notes,
        ms: performance.now() - began,
      };
      return { result, transfer: [] };
    }
    case 'follow': {
      const path = parseTargetPath(request.csv, request.name);
      const solved = followPath(core, design, path, {
        contactVertices,
        onProgress: progressOf(request.id),
      });
      const entries: HistoryEntry[] = [...solved.edits];
      if (solved.params) entries.push({ op: 'params', set: solved.params.set });
      const result: FollowAnswer = {
        rmsBefore: solved.rmsBefore,
        rmsAfter: solved.rmsAfter,
        evaluations: solved.evaluations,
        entries,
        t: path.t,
        position: path.position,
        ms: performance.now() - began,
      };
      return { result, transfer: [path.t.buffer, path.position.buffer] };
    }
  }
}

let queue: Promise<void> = Promise.resolve();
scope.onmessage = (event: MessageEvent<SolveRequest>) => {
  const request = event.data;
  queue = queue.then(async () => {
    try {
      const core = await corePromise;
      const { result, transfer } = run(core, request);
      post({ type: 'done', id: request.id, ok: true, result } as SolveMessage, transfer);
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

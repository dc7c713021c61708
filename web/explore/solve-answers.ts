// The answers of the solve worker's calls (solve-protocol.ts): the many-worlds ensemble,
// "land here" and "follow a path" for the design of a request's SolveInput, on the given
// core. The worker (solve-worker.ts) posts them with their buffers transferred; the tests
// make them here, as the worker does.
import type { HedgehogCore } from '../core/core.js';
import type { HistoryEntry } from '../design/types.js';
import type { Progress } from '../steer/budget.js';
import { followPath } from '../steer/follow.js';
import { solveLanding } from '../steer/land.js';
import { parseTargetPath } from '../steer/path-csv.js';
import { FREE_QUANTITIES } from '../steer/start-space.js';
import { ensembleWorlds } from './ensemble-worlds.js';
import type { SolveCalls, SolveRequest, SolveType } from './solve-protocol.js';

/** The answer to `request`; `onProgress` hears a long solve's progress (land, follow). */
export function solveAnswer(
  core: HedgehogCore,
  request: SolveRequest,
  onProgress?: (progress: Progress) => void,
): SolveCalls[SolveType]['result'] {
  const contactVertices = request.input.contactVertices ?? undefined;
  const design = request.input.design;
  const began = performance.now();
  switch (request.type) {
    case 'ensemble':
      return ensembleWorlds(core, request.input, request);
    case 'land': {
      // The gust seed is free only where the design has gusts (else it changes nothing).
      const gusty = design.air.gust.intensity.some((s) => s > 0);
      const solved = solveLanding(core, design, request.target, {
        free: gusty ? FREE_QUANTITIES : FREE_QUANTITIES.filter((q) => q !== 'wind-seed'),
        contactVertices,
        onProgress,
      });
      return {
        reached: solved.reached,
        landing: solved.landing,
        miss: solved.miss,
        timeMiss: solved.timeMiss,
        evaluations: solved.evaluations,
        set: solved.entry ? solved.entry.set : null,
        notes: solved.notes,
        ms: performance.now() - began,
      };
    }
    case 'follow': {
      const path = parseTargetPath(request.csv, request.name);
      const solved = followPath(core, design, path, { contactVertices, onProgress });
      const entries: HistoryEntry[] = [...solved.edits];
      if (solved.params) entries.push({ op: 'params', set: solved.params.set });
      return {
        rmsBefore: solved.rmsBefore,
        rmsAfter: solved.rmsAfter,
        evaluations: solved.evaluations,
        entries,
        t: path.t,
        position: path.position,
        ms: performance.now() - began,
      };
    }
  }
}

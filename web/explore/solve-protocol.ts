// The messages between the main thread and the solve worker (solve-worker.ts): the
// many-worlds ensemble, "land here" and "follow a path" of issue 10, run on a core of their
// own so that a long solve never holds up the editor's edits and can be cancelled at once
// (the worker is ended). Their answers are only proposals: the main thread commits them
// through the core worker's design document (`commitEntries`), which refuses them if the
// design changed meanwhile.
import type { EnsembleAnswer, EnsembleArgs } from './ensemble-worlds.js';
import type { HistoryEntry } from '../design/types.js';
import type { Progress } from '../steer/budget.js';
import type { GroundHit } from '../engine/fall-runner.js';
import type { LandTarget } from '../steer/land.js';
import type { SolveInput } from '../worker/protocol.js';

export type { EnsembleAnswer, EnsembleArgs, SolveInput };

export interface LandAnswer {
  reached: boolean;
  landing: GroundHit | null;
  miss: number;
  timeMiss: number | null;
  evaluations: number;
  /** The params entry's `set` (null: the design's own start already lands there). */
  set: Record<string, unknown> | null;
  notes: string[];
  ms: number;
}

export interface FollowAnswer {
  rmsBefore: number;
  rmsAfter: number;
  evaluations: number;
  /** Field edits, then at most one params entry: ordinary history entries. */
  entries: HistoryEntry[];
  /** The target path as read: times and world positions (3 a row). */
  t: Float64Array;
  position: Float64Array;
  ms: number;
}

export interface SolveCalls {
  ensemble: { args: EnsembleArgs; result: EnsembleAnswer };
  land: { args: { target: LandTarget }; result: LandAnswer };
  follow: { args: { csv: string; name: string }; result: FollowAnswer };
}

export type SolveType = keyof SolveCalls;

export type SolveRequest = {
  [K in SolveType]: { id: number; type: K; input: SolveInput } & SolveCalls[K]['args'];
}[SolveType];

export type SolveMessage =
  | { type: 'ready'; ok: boolean; error?: string }
  | { type: 'progress'; id: number; progress: Progress }
  | { type: 'done'; id: number; ok: true; result: SolveCalls[SolveType]['result'] }
  | { type: 'done'; id: number; ok: false; error: { name: string; message: string } };

// The main thread's handle on the solve worker (solve-worker.ts): one promise per request,
// progress to a callback, and cancel: the worker is ended at once (a solve is a loop of
// falls that no message could interrupt) and a new one started for the next request.
import type { Progress } from '../steer/budget.js';
import type { SolveCalls, SolveInput, SolveMessage, SolveType } from './solve-protocol.js';

/** A solve stopped by the user: nothing was changed. */
export class SolveCancelledError extends Error {
  override name = 'SolveCancelled';
  constructor() {
    super('cancelled; nothing changed');
  }
}

export interface SolveJob<T> {
  promise: Promise<T>;
  cancel(): void;
}

interface Pending {
  resolve: (value: unknown) => void;
  reject: (error: Error) => void;
  onProgress?: (p: Progress) => void;
}

export class SolveClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();

  /** Requests not yet answered. */
  get busy(): number {
    return this.pending.size;
  }

  run<K extends SolveType>(
    type: K,
    input: SolveInput,
    args: SolveCalls[K]['args'],
    onProgress?: (p: Progress) => void,
  ): SolveJob<SolveCalls[K]['result']> {
    const worker = this.started();
    const id = this.nextId++;
    const promise = new Promise<SolveCalls[K]['result']>((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (v: unknown) => void, reject, onProgress });
    });
    worker.postMessage({ ...args, id, type, input });
    return {
      promise,
      cancel: () => {
        if (!this.pending.has(id)) return;
        // Every request queued in the worker goes with it: they fail as cancelled too.
        this.stop(new SolveCancelledError());
      },
    };
  }

  /** Ends the worker; every pending request fails with `error`. */
  stop(error: Error = new SolveCancelledError()): void {
    this.worker?.terminate();
    this.worker = null;
    const pending = [...this.pending.values()];
    this.pending.clear();
    for (const p of pending) p.reject(error);
  }

  private started(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL('./solve-worker.ts', import.meta.url), {
      type: 'module',
      name: 'hedgehog-solve',
    });
    worker.addEventListener('message', (event: MessageEvent<SolveMessage>) => {
      const message = event.data;
      if (message.type === 'ready') {
        if (!message.ok)
          this.stop(new Error(`the solver's core failed to start: ${message.error}`));
        return;
      }
      const pending = this.pending.get(message.id);
      if (!pending) return;
      if (message.type === 'progress') {
        pending.onProgress?.(message.progress);
        return;
      }
      this.pending.delete(message.id);
      if (message.ok) pending.resolve(message.result);
      else {
        const error = new Error(message.error.message);
        error.name = message.error.name;
        pending.reject(error);
      }
    });
    worker.addEventListener('error', (event) => {
      event.preventDefault();
      this.stop(new Error(event.message || 'the solver worker failed'));
    });
    this.worker = worker;
    return worker;
  }
}

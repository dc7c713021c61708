// The editor's pool of scene workers (2 to 4 module workers, each with its own core): the
// first prepares the scene, the others are given it, and the objects go out one at a time to
// whichever worker is free (two in flight each, so none waits for its next), through the
// scene runner's runScene and poolRunner (web/scene/run.ts), as `hedgehog scene` runs them.
// A run can be cancelled: no more objects are sent and the replies still on their way are
// dropped; the workers stay up (their cores loaded) for the next run.
import type { Design } from '../design/types.js';
import type { ObjectRunner, PreparedScene, SceneRun } from '../scene/run.js';
import { poolRunner, runScene } from '../scene/run.js';
import type { SceneFile } from '../scene/scene-document.js';
import type { SceneCalls, SceneCallType, SceneWorkerMessage } from './scene-protocol.js';

/** A run stopped by cancel() (not an error to show as one). */
export class SceneCancelled extends Error {
  constructor() {
    super('the simulation was cancelled');
    this.name = 'SceneCancelled';
  }
}

/** A worker's refusal or failure (its message, e.g. a scene key path). */
export class SceneWorkerError extends Error {
  constructor(
    message: string,
    readonly kind: string,
  ) {
    super(message);
    this.name = kind === 'InputError' ? 'InputError' : 'SceneWorkerError';
  }
}

class SceneWorker {
  private readonly worker: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, (m: SceneWorkerMessage) => void>();
  readonly ready: Promise<void>;

  constructor(n: number) {
    this.worker = new Worker(new URL('./scene-worker.ts', import.meta.url), {
      type: 'module',
      name: `hedgehog-scene-${n}`,
    });
    this.ready = new Promise((resolve, reject) => {
      this.worker.addEventListener('message', (event: MessageEvent<SceneWorkerMessage>) => {
        const m = event.data;
        if (!('id' in m)) {
          if (m.ok) resolve();
          else reject(new Error(`a scene worker could not start: ${m.error}`));
          return;
        }
        const done = this.pending.get(m.id);
        this.pending.delete(m.id);
        done?.(m);
      });
      this.worker.addEventListener('error', (e) => {
        e.preventDefault();
        reject(new Error(e.message || 'a scene worker failed'));
        for (const done of this.pending.values()) {
          done({ id: 0, ok: false, error: { name: 'Error', message: 'a scene worker failed' } });
        }
        this.pending.clear();
      });
    });
  }

  async call<K extends SceneCallType>(
    type: K,
    args: SceneCalls[K]['args'],
  ): Promise<SceneCalls[K]['result']> {
    await this.ready;
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, (m) => {
        if (!('id' in m)) return;
        if (m.ok) resolve(m.result as SceneCalls[K]['result']);
        else reject(new SceneWorkerError(m.error.message, m.error.name));
      });
      this.worker.postMessage({ id, type, ...args });
    });
  }

  terminate(): void {
    this.worker.terminate();
  }
}

/** Workers for this machine: 2 … 4, one core left to the page where there are few. */
export function poolSize(): number {
  const cores = navigator.hardwareConcurrency || 2;
  return Math.max(2, Math.min(4, cores - 1));
}

export class ScenePool {
  private workers: SceneWorker[] = [];
  private generation = 0;

  constructor(readonly size = poolSize()) {}

  private started(): SceneWorker[] {
    if (this.workers.length === 0) {
      this.workers = Array.from({ length: this.size }, (_, n) => new SceneWorker(n));
    }
    return this.workers;
  }

  /** The first worker, for the calls that are not a run (presets, links). */
  call<K extends SceneCallType>(
    type: K,
    args: SceneCalls[K]['args'],
  ): Promise<SceneCalls[K]['result']> {
    return this.started()[0].call(type, args);
  }

  presetDesign(name: string): Promise<Design> {
    return this.call('preset', { name });
  }

  /** Stops the run under way, if any (it rejects with SceneCancelled). */
  cancel(): void {
    this.generation += 1;
  }

  /** Simulates every object of the scene; progress as objects finish. */
  async simulate(
    file: SceneFile,
    onProgress: (done: number, total: number) => void,
  ): Promise<SceneRun> {
    const generation = ++this.generation;
    const check = () => {
      if (generation !== this.generation) throw new SceneCancelled();
    };
    const workers = this.started();
    const prepared = await workers[0].call('prepare', { file });
    check();
    await Promise.all(workers.slice(1).map((w) => w.call('load', { prepared })));
    check();
    const run = await runScene(prepared, this.runner(workers, generation), { onProgress });
    check();
    return run;
  }

  private runner(workers: SceneWorker[], generation: number): ObjectRunner {
    return poolRunner(
      workers.length,
      (w, index) =>
        workers[w].call('run', { index }).catch((error: Error) => {
          throw new SceneWorkerError(`object ${index}: ${error.message}`, 'InputError');
        }),
      () => (generation !== this.generation ? new SceneCancelled() : null),
    );
  }

  dispose(): void {
    for (const w of this.workers) w.terminate();
    this.workers = [];
  }
}

export type { PreparedScene };

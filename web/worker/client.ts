// The main thread's handle on the core worker: one promise per request id, stroke previews
// coalesced (at most one in flight, only the latest waiting), and a watchdog that declares
// the worker dead when it crashes or stops answering.
import type { Design, HistoryEntry } from '../design/types.js';
import type { ImportOptions } from '../engine/mesh-import.js';
import type { Loaded, MeshSummary, PreviewSnapshot, Snapshot } from '../design/view-model.js';
import type { Calls, CallType, LocalMesh, ParamSet, Request, WorkerMessage } from './protocol.js';

/** A request the worker refused or failed on; the design in the worker is unchanged. */
export class WorkerError extends Error {
  constructor(
    message: string,
    readonly kind: string,
  ) {
    super(message);
    this.name = 'WorkerError';
  }
}

interface Pending {
  resolve: (value: unknown) => void;
  reject: (error: Error) => void;
  sent: number;
  type: CallType;
}

/**
 * A request unanswered for this long means the worker hangs. The slowest ordinary answers
 * (a change of λ, a new fit factor, about 150 ms; a 120 s fall, tens of ms) are far below it,
 * and a user waiting on a frozen view should not wait longer.
 */
export const HANG_TIMEOUT_MS = 5_000;
/** Opening a design replays its history (a new λ per entry costs a new fit factor each). */
const LONG_CALLS: ReadonlySet<CallType> = new Set([
  'loadPreset',
  'openDesign',
  'openLink',
  'inspectMesh',
  'importMesh',
]);
const LONG_CALL_TIMEOUT_MS = 30_000;

type ArgsOf<K extends CallType> = Calls[K]['args'];

export class CoreClient {
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  private readonly ready: Promise<void>;
  private dead = false;
  private readonly watchdog: ReturnType<typeof setInterval>;
  /** Called once when the worker crashed, hung or was stopped; pending requests are rejected. */
  onFailure: ((error: WorkerError) => void) | null = null;
  /** The watchdog's limit for ordinary requests, ms (tests shorten it). */
  hangTimeoutMs = HANG_TIMEOUT_MS;
  private previewInFlight = false;
  private queuedPreview: {
    entry: HistoryEntry;
    mirror: HistoryEntry | undefined;
    resolve: (s: PreviewSnapshot | null) => void;
    reject: (e: Error) => void;
  } | null = null;

  constructor(private readonly worker: Worker) {
    this.ready = new Promise((resolve, reject) => {
      worker.addEventListener('message', (event: MessageEvent<WorkerMessage>) => {
        const message = event.data;
        if (!('id' in message)) {
          if (message.ok) resolve();
          else reject(new WorkerError(message.error.message, message.error.name));
          return;
        }
        const pending = this.pending.get(message.id);
        if (!pending) return;
        this.pending.delete(message.id);
        if (message.ok) pending.resolve(message.result);
        else pending.reject(new WorkerError(message.error.message, message.error.name));
      });
      worker.addEventListener('error', (event) => {
        event.preventDefault();
        const error = new WorkerError(event.message || 'the core worker failed', 'WorkerCrash');
        reject(error);
        this.fail(error);
      });
    });
    this.ready.catch(() => undefined);
    this.watchdog = setInterval(() => {
      const now = performance.now();
      // Requests queued behind a long call wait for it: they get the long limit too.
      const long = [...this.pending.values()].some((p) => LONG_CALLS.has(p.type));
      for (const p of this.pending.values()) {
        const limit = long
          ? Math.max(LONG_CALL_TIMEOUT_MS, this.hangTimeoutMs)
          : this.hangTimeoutMs;
        if (now - p.sent > limit) {
          this.fail(new WorkerError('the core worker stopped answering', 'WorkerHang'));
          return;
        }
      }
    }, 250);
  }

  get alive(): boolean {
    return !this.dead;
  }

  /** Stops the worker for good (as a crash would: pending requests fail, onFailure runs). */
  kill(reason = 'the core worker was stopped'): void {
    this.fail(new WorkerError(reason, 'WorkerCrash'));
  }

  private fail(error: WorkerError): void {
    if (this.dead) return;
    this.dead = true;
    clearInterval(this.watchdog);
    this.worker.terminate();
    this.queuedPreview?.reject(error);
    this.queuedPreview = null;
    for (const p of this.pending.values()) p.reject(error);
    this.pending.clear();
    this.onFailure?.(error);
  }

  /** The worker for the app's core, bundled by Vite as a module worker. */
  static start(): CoreClient {
    const worker = new Worker(new URL('./core-worker.ts', import.meta.url), {
      type: 'module',
      name: 'hedgehog-core',
    });
    return new CoreClient(worker);
  }

  whenReady(): Promise<void> {
    return this.ready;
  }

  /** Requests not yet answered (previews included). */
  get busy(): number {
    return this.pending.size + (this.queuedPreview ? 1 : 0);
  }

  call<K extends CallType>(type: K, args: ArgsOf<K>): Promise<Calls[K]['result']> {
    const id = this.nextId++;
    const request = { ...args, id, type } as Request;
    return new Promise((resolve, reject) => {
      if (this.dead) {
        reject(new WorkerError('the core worker is not running', 'WorkerCrash'));
        return;
      }
      this.pending.set(id, {
        resolve: resolve as (v: unknown) => void,
        reject,
        sent: performance.now(),
        type,
      });
      // Sent at once: the worker queues requests until its core is ready (and answers each
      // with the start's error if it failed), so a first request made during startup is
      // handled as soon as the core has booted, without waiting for the main thread.
      this.worker.postMessage(request);
    });
  }

  loadPreset(name: string): Promise<Loaded> {
    return this.call('loadPreset', { name });
  }

  /**
   * The stroke so far, applied to the stroke's starting state and not committed. Resolves
   * with null where a later preview replaced this one before it was sent. `mirror`: the
   * stroke's mirrored copy (the mirror option), applied after it.
   */
  preview(entry: HistoryEntry, mirror?: HistoryEntry): Promise<PreviewSnapshot | null> {
    return new Promise((resolve, reject) => {
      if (this.previewInFlight) {
        this.queuedPreview?.resolve(null);
        this.queuedPreview = { entry, mirror, resolve, reject };
        return;
      }
      this.sendPreview(entry, mirror, resolve, reject);
    });
  }

  /**
   * Ends a stroke: the entry becomes one history entry (with `mirror`, two entries and one
   * undo step). Queued previews are dropped.
   */
  commit(entry: HistoryEntry, mirror?: HistoryEntry): Promise<Snapshot> {
    this.dropQueuedPreview();
    return this.call('applyEdit', { entry, mirror, preview: false }).then(full);
  }

  /** Gives a stroke up: the state at the history's cursor again. */
  cancelPreview(): Promise<Snapshot> {
    this.dropQueuedPreview();
    return this.call('cancelPreview', {});
  }

  undo(): Promise<Snapshot> {
    return this.call('undo', {});
  }

  redo(): Promise<Snapshot> {
    return this.call('redo', {});
  }

  jumpTo(index: number): Promise<Snapshot> {
    return this.call('jumpTo', { index });
  }

  getDesign(withRedo = false): Promise<{ design: Design; cursor: number }> {
    return this.call('getDesign', { withRedo });
  }

  /** Opens a design file's content (checked by the worker; a refusal changes nothing). */
  openDesign(design: Design | unknown, cursor?: number): Promise<Loaded> {
    return this.call('openDesign', { design, cursor });
  }

  /** Opens the design a share link holds; rejects with the link's message. */
  openLink(link: string, localMesh?: LocalMesh): Promise<Loaded> {
    return this.call('openLink', { link, localMesh });
  }

  /** Reads and checks a mesh file in the worker; rejects with the refusal's message. */
  inspectMesh(fileName: string, bytes: Uint8Array): Promise<MeshSummary> {
    return this.call('inspectMesh', { fileName, bytes });
  }

  /** Imports a mesh file as the new design; on a refusal the design is unchanged. */
  importMesh(fileName: string, bytes: Uint8Array, options: ImportOptions): Promise<Loaded> {
    return this.call('importMesh', { fileName, bytes, options });
  }

  /**
   * Parameters changed (key paths of a params entry and their values): one undoable history
   * entry; with `preview`, shown and not kept (a drag under way, committed at its end).
   */
  setParams(params: ParamSet, preview: true): Promise<PreviewSnapshot>;
  setParams(params: ParamSet, preview?: false): Promise<Snapshot>;
  setParams(params: ParamSet, preview = false): Promise<Snapshot | PreviewSnapshot> {
    return this.call('setParams', { params, preview });
  }

  private sendPreview(
    entry: HistoryEntry,
    mirror: HistoryEntry | undefined,
    resolve: (s: PreviewSnapshot | null) => void,
    reject: (e: Error) => void,
  ): void {
    this.previewInFlight = true;
    this.call('applyEdit', { entry, mirror, preview: true })
      .then((s) => resolve(s as PreviewSnapshot), reject)
      .finally(() => {
        this.previewInFlight = false;
        const next = this.queuedPreview;
        this.queuedPreview = null;
        if (next) this.sendPreview(next.entry, next.mirror, next.resolve, next.reject);
      });
  }

  private dropQueuedPreview(): void {
    this.queuedPreview?.resolve(null);
    this.queuedPreview = null;
  }
}

/** A commit's answer: a full snapshot (the worker answers a PreviewSnapshot to previews only). */
function full(snapshot: Snapshot | PreviewSnapshot): Snapshot {
  if (snapshot.preview) throw new Error('the worker answered a commit with a preview');
  return snapshot;
}

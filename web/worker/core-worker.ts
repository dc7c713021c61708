// The module Web Worker that holds the WebAssembly core and the design session: it answers
// each request of protocol.ts in order, with its result's buffers transferred.
import createHedgehogCore from '../../build/wasm/hedgehog-core.mjs';
import wasmUrl from '../../build/wasm/hedgehog-core.wasm?url';
import { HedgehogCore } from '../core/core.js';
import { DesignSession } from './design-session.js';
import { prefetchPreset } from '../engine/preset-library.js';
import { FetchAssets } from './fetch-assets.js';
import type { Calls, CallType, ReadyMessage, Reply, Request, WorkerErrorInfo } from './protocol.js';
import { transferablesOf } from './protocol.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;

function errorInfo(error: unknown): WorkerErrorInfo {
  if (error instanceof Error) return { name: error.name, message: error.message };
  return { name: 'Error', message: String(error) };
}

const assets = new FetchAssets(`${scope.location.origin}/`);

async function start(): Promise<DesignSession> {
  const wasm = await createHedgehogCore({ locateFile: () => wasmUrl });
  const core = new HedgehogCore(wasm);
  // No fit is needed to open a preset (their fields are precomputed); the open design's own
  // fitter is prepared after the first reply (prepareEditsAfter).
  return new DesignSession(core, assets);
}

type Handler<K extends CallType> = (
  session: DesignSession,
  request: Extract<Request, { type: K }>,
) => Calls[K]['result'] | Promise<Calls[K]['result']>;

/** Every call but the tests' `hang`, which only the test build has (web/build-flags.d.ts). */
type TestCall = 'hang';
const handlers: { [K in Exclude<CallType, TestCall>]: Handler<K> } & {
  [K in TestCall]?: Handler<K>;
} = {
  loadPreset: (s, r) => s.loadPreset(r.name),
  applyEdit: (s, r) => s.applyEdit(r.entry, r.preview, r.mirror),
  cancelPreview: (s) => s.cancelPreview(),
  undo: (s) => s.undo(),
  redo: (s) => s.redo(),
  jumpTo: (s, r) => s.jumpTo(r.index),
  setParams: (s, r) => s.setParams(r.params, r.preview),
  getDesign: (s, r) => s.getDesign(r.withRedo),
  openDesign: (s, r) => s.openDesign(r.design, r.cursor),
  openLink: (s, r) => s.openLink(r.link, r.localMesh),
  inspectMesh: (s, r) => s.inspectMesh(r.fileName, r.bytes),
  importMesh: (s, r) => s.importMesh(r.fileName, r.bytes, r.options),
  solveInput: (s) => s.solveInput(),
  commitEntries: (s, r) => s.commitEntries(r.entries, r.basis),
  ...(__HEDGEHOG_TEST_HOOKS__
    ? {
        hang: () => {
          for (;;) {
            // A hung core, as the watchdog's test needs it: no answer, no message handled.
          }
        },
      }
    : {}),
};

const session = start();
session.then(
  () => scope.postMessage({ type: 'ready', ok: true } satisfies ReadyMessage),
  (error: unknown) =>
    scope.postMessage({ type: 'ready', ok: false, error: errorInfo(error) } satisfies ReadyMessage),
);

// Requests are handled one after another, in the order they came, even the asynchronous ones.
let queue: Promise<void> = Promise.resolve();

// The fit from zero of the first design needs only the Cholesky factor; the fast edit's G and
// P (~0.13 s) are formed once that design has been answered, off the startup critical path and
// before the user's first edit (which would otherwise form them itself). A short pause first:
// the main thread draws the design meanwhile (0.2-0.4 s in software WebGL), and on two cores
// the worker's work would compete with that first frame.
const PREPARE_DELAY_MS = 500;
let editsPrepared = false;
function prepareEditsAfter(request: Request, reply: Reply): void {
  if (editsPrepared || !reply.ok) return;
  if (request.type !== 'loadPreset' && request.type !== 'openDesign') return;
  editsPrepared = true;
  setTimeout(() => {
    queue = queue.then(async () => {
      try {
        (await session).prepareEdits();
      } catch {
        // Not needed for correctness: the first edit forms them instead.
      }
    });
  }, PREPARE_DELAY_MS);
}

scope.onmessage = (event: MessageEvent<Request>) => {
  const request = event.data;
  // The page asks for its first preset while the core still compiles: its files are read
  // meanwhile, not after.
  if (request.type === 'loadPreset') prefetchPreset(assets, request.name);
  queue = queue.then(async () => {
    let reply: Reply;
    try {
      const handler = handlers[request.type] as Handler<CallType> | undefined;
      if (!handler) throw new Error(`no call "${request.type}" in this build`);
      const result = await handler(await session, request as never);
      reply = { id: request.id, type: request.type, ok: true, result } as Reply;
    } catch (error) {
      reply = { id: request.id, type: request.type, ok: false, error: errorInfo(error) };
    }
    const transfer = reply.ok ? transferablesOf(reply.result) : [];
    scope.postMessage(reply, transfer);
    prepareEditsAfter(request, reply);
  });
};

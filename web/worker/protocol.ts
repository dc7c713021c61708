// The messages between the main thread and the core worker: each request carries an id and a
// type, each reply the same id; both are discriminated unions checked by the compiler.
import type { Design, FieldName, HistoryEntry } from '../design/types.js';
import type { Loaded, MeshSummary, PreviewSnapshot, Snapshot } from '../design/view-model.js';
import type { ImportOptions } from '../engine/mesh-import.js';

/** An imported mesh this browser keeps (the autosave's), for a link that names it. */
export interface LocalMesh {
  name: string;
  data: unknown;
}

/** A params entry's `set`: parameter key paths of the design and their new values. */
export type ParamSet = Record<string, unknown>;

/** A mesh file as dropped, with the import choices (engine/mesh-import.ts). */
export interface MeshFileArgs {
  fileName: string;
  bytes: Uint8Array;
}

/** The design a solve of web/explore starts from (the cursor's), and its contact vertices. */
export interface SolveInput {
  design: Design;
  contactVertices: Float64Array | null;
  /** The document's cursor and entry count when it was taken (commitEntries checks them). */
  basis: { cursor: number; entries: number };
}

/** Each call: its arguments and its result. */
export interface Calls {
  loadPreset: { args: { name: string }; result: Loaded };
  /** `mirror`: the entry's mirrored copy, committed with it as one undo step. */
  applyEdit: {
    args: { entry: HistoryEntry; mirror?: HistoryEntry; preview: boolean };
    /** A PreviewSnapshot for a preview (only what it changes). */
    result: Snapshot | PreviewSnapshot;
  };
  cancelPreview: { args: Record<string, never>; result: Snapshot };
  undo: { args: Record<string, never>; result: Snapshot };
  redo: { args: Record<string, never>; result: Snapshot };
  jumpTo: { args: { index: number }; result: Snapshot };
  /** One params history entry of `params` (with `preview`, not kept: a drag under way). */
  setParams: { args: { params: ParamSet; preview?: boolean }; result: Snapshot | PreviewSnapshot };
  /** The design at the cursor; with `withRedo`, its history holds the undone entries too. */
  getDesign: { args: { withRedo?: boolean }; result: { design: Design; cursor: number } };
  /**
   * Opens a design file's content, checked in the worker (a restart restores the last one):
   * history replayed, cursor set.
   */
  openDesign: { args: { design: Design | unknown; cursor?: number }; result: Loaded };
  /** Opens the design a share link holds, with its undo history. */
  openLink: { args: { link: string; localMesh?: LocalMesh }; result: Loaded };
  /** Reads and checks a mesh file (nothing changes); a MeshError for a refused file. */
  inspectMesh: { args: MeshFileArgs; result: MeshSummary };
  /** Imports a mesh file as a new design (history empty); on failure nothing changes. */
  importMesh: { args: MeshFileArgs & { options: ImportOptions }; result: Loaded };
  /**
   * The design at the cursor for a solve of web/explore (ensemble, land here, follow a path),
   * with its contact vertices and the basis `commitEntries` checks.
   */
  solveInput: { args: Record<string, never>; result: SolveInput };
  /**
   * A solve's answer committed as one undo step (a params entry; follow's field edits and
   * params entry); refused, nothing changed, where the design moved off `basis` meanwhile.
   */
  commitEntries: {
    args: { entries: HistoryEntry[]; basis: SolveInput['basis'] };
    result: Snapshot;
  };
  /** For the tests of the watchdog: the worker spins for ever and answers nothing more. */
  hang: { args: Record<string, never>; result: null };
}

export type CallType = keyof Calls;

export type Request = {
  [K in CallType]: { id: number; type: K } & Calls[K]['args'];
}[CallType];

export type Reply = {
  [K in CallType]:
    | { id: number; type: K; ok: true; result: Calls[K]['result'] }
    | { id: number; type: K; ok: false; error: WorkerErrorInfo };
}[CallType];

/** A refused request or a failure inside the worker, as plain data. */
export interface WorkerErrorInfo {
  name: string;
  message: string;
}

/** Sent once by the worker when its core has loaded (or failed to). */
export type ReadyMessage =
  { type: 'ready'; ok: true } | { type: 'ready'; ok: false; error: WorkerErrorInfo };

export type WorkerMessage = Reply | ReadyMessage;

export type { FieldName };

/**
 * The buffers of a result to transfer, so that posting it moves rather than copies them: the
 * buffer of every typed array (and every ArrayBuffer) reachable from it, through objects and
 * arrays at any depth, each once. A view on part of a larger buffer (a subarray, the wasm
 * heap) is left out: moving its buffer would take more than the result, and maybe what the
 * worker still uses; it is copied. The worker's replies make every array a copy of its own
 * (tests/wasm/worker-transfers.test.ts checks that nothing is copied).
 */
export function transferablesOf(result: unknown): Transferable[] {
  const buffers = new Set<ArrayBuffer>();
  const visited = new Set<object>();
  const visit = (value: unknown): void => {
    if (value === null || typeof value !== 'object' || visited.has(value)) return;
    visited.add(value);
    if (value instanceof ArrayBuffer) {
      buffers.add(value);
    } else if (ArrayBuffer.isView(value)) {
      const whole = value.byteOffset === 0 && value.byteLength === value.buffer.byteLength;
      if (whole && value.buffer instanceof ArrayBuffer) buffers.add(value.buffer);
    } else if (Array.isArray(value)) {
      for (const item of value) if (typeof item === 'object') visit(item);
    } else {
      for (const item of Object.values(value)) visit(item);
    }
  };
  visit(result);
  return [...buffers];
}

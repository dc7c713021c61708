// The messages between the main thread and the core worker: each request carries an id and a
// type, each reply the same id; both are discriminated unions checked by the compiler.
import type { Design, FieldName, HistoryEntry } from '../design/types.js';
import type { TrajectoryEnd } from '../design/trajectory.js';
import type { ImportOptions } from '../engine/mesh-import.js';

/** M x 3 arrows (C = Y A at the sample directions) of both fields, body frame. */
export interface FieldArrows {
  force: Float64Array;
  torque: Float64Array;
}

/** A fall as the core packs it: frameCount x 23 doubles in the CSV order of formats.md. */
export interface PackedTrajectory {
  frames: Float64Array;
  frameCount: number;
  fps: number;
  end: TrajectoryEnd;
}

/** The body's mesh in the body frame (centred on the centre of mass), for drawing. */
export interface BodyMesh {
  vertices: Float64Array;
  triangles: Uint32Array;
}

/** The parameters the parameters panel edits (a subset of the design, with units in names). */
export interface DesignParams {
  dropHeight: number;
  duration: number;
  lambda: number;
  mass: number;
  airDensity: number;
  wind: [number, number, number];
  initialVelocity: [number, number, number];
  initialSpin: [number, number, number];
  /** Initial orientation as Euler angles in degrees (XYZ order). */
  initialTiltDegrees: [number, number, number];
}

/** The edit history: every entry that can be undone or redone, and how many are applied. */
export interface HistoryView {
  entries: HistoryEntry[];
  cursor: number;
}

/** What the views need after every change: arrows, the fall, the history and the params. */
export interface Snapshot {
  /** Counts every answer that changed something, so a view can skip stale ones. */
  revision: number;
  /** True for an uncommitted preview of a stroke under way. */
  preview: boolean;
  name: string;
  arrows: FieldArrows;
  trajectory: PackedTrajectory;
  history: HistoryView;
  params: DesignParams;
}

/** What loading a design adds to a snapshot: the sample directions and the body. */
export interface Loaded {
  snapshot: Snapshot;
  /** M x 3 unit sample directions d_i (body frame). */
  directions: Float64Array;
  mesh: BodyMesh | null;
  /** Largest arrow length of each field at the design's origin: the panels' fixed scale. */
  originScale: { force: number; torque: number };
  /** Notes for the user about the opened design (an imported mesh's checks, a stand-in mesh). */
  notes?: string[];
}

/** A mesh file as dropped, with the import choices (engine/mesh-import.ts). */
export interface MeshFileArgs {
  fileName: string;
  bytes: Uint8Array;
}

/** What a mesh file holds, checked, before it is imported (for the import dialog). */
export interface MeshSummary {
  fileName: string;
  format: string;
  vertices: number;
  triangles: number;
  closed: boolean;
  openEdges: number;
  nonManifoldEdges: number;
  /** Bounding-box size in file units. */
  extent: [number, number, number];
  /** A scale that makes an absurd size plausible, or null. */
  suggestedScale: number | null;
  notes: string[];
}

/** Each call: its arguments and its result. */
export interface Calls {
  loadPreset: { args: { name: string }; result: Loaded };
  /** `mirror`: the entry's mirrored copy, committed with it as one undo step. */
  applyEdit: {
    args: { entry: HistoryEntry; mirror?: HistoryEntry; preview: boolean };
    result: Snapshot;
  };
  cancelPreview: { args: Record<string, never>; result: Snapshot };
  undo: { args: Record<string, never>; result: Snapshot };
  redo: { args: Record<string, never>; result: Snapshot };
  jumpTo: { args: { index: number }; result: Snapshot };
  setParams: { args: { params: Partial<DesignParams> }; result: Snapshot };
  /** The design at the cursor; with `withRedo`, its history holds the undone entries too. */
  getDesign: { args: { withRedo?: boolean }; result: { design: Design; cursor: number } };
  /** Opens a design (a restart restores the last one): history replayed, cursor set. */
  openDesign: { args: { design: Design; cursor?: number }; result: Loaded };
  /** Reads and checks a mesh file (nothing changes); a MeshError for a refused file. */
  inspectMesh: { args: MeshFileArgs; result: MeshSummary };
  /** Imports a mesh file as a new design (history empty); on failure nothing changes. */
  importMesh: { args: MeshFileArgs & { options: ImportOptions }; result: Loaded };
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

/** The transferable buffers of a result, so that posting it moves rather than copies them. */
export function transferablesOf(result: unknown): Transferable[] {
  const out: Transferable[] = [];
  const seen = new Set<ArrayBufferLike>();
  const visit = (value: unknown, depth: number): void => {
    if (depth > 4 || value === null || typeof value !== 'object') return;
    if (ArrayBuffer.isView(value)) {
      const buffer = value.buffer;
      if (buffer instanceof ArrayBuffer && !seen.has(buffer)) {
        seen.add(buffer);
        out.push(buffer);
      }
      return;
    }
    if (Array.isArray(value)) return;
    for (const item of Object.values(value)) visit(item, depth + 1);
  };
  visit(result, 0);
  return out;
}

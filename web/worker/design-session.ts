// The worker's side of the editor: the open design document (engine/design-document.ts owns
// the design, its history, cursor, caches and mesh) and the views' data made of it after every
// request (snapshots, the sample directions, the body mesh). Mesh files are read and imported
// here too, every check before the open document is replaced.
import type { HedgehogCore, SimulationResult, TriangleMesh } from '../core/core.js';
import { InputError } from '../design/errors.js';
import type { ParamState } from '../design/params.js';
import { paramSections } from '../design/params.js';
import type { HistoryEntry } from '../design/types.js';
import { isParamsEntry } from '../design/types.js';
import type {
  BodyMesh,
  Loaded,
  MeshSummary,
  PackedTrajectory,
  ParameterView,
  PreviewSnapshot,
  Snapshot,
} from '../design/view-model.js';
import { findSymmetryPlane } from '../engine/symmetry-plane.js';
import type { OpenedDocument } from '../engine/design-document.js';
import { DesignDocument } from '../engine/design-document.js';
import type { DesignFields } from '../engine/editing.js';
import type { ImportOptions } from '../engine/mesh-import.js';
import {
  importDesign,
  MAX_IMPORT_BYTES,
  MeshError,
  readMeshFile,
  suggestedScale,
} from '../engine/mesh-import.js';
import type { AssetSource } from '../engine/preset-library.js';
import { decodeLink } from '../share/link.js';
import type { Design } from '../design/types.js';
import type { LocalMesh, SolveInput } from './protocol.js';

export class DesignSession {
  private document: DesignDocument | null = null;
  private revision = 0;

  constructor(
    private readonly core: HedgehogCore,
    private readonly assets: AssetSource,
  ) {}

  /** Replaces the design by a preset's; on failure the current design is kept. */
  async loadPreset(name: string): Promise<Loaded> {
    return this.show({
      document: await DesignDocument.fromPreset(this.core, this.assets, name),
      notes: [],
    });
  }

  /**
   * Opens a design file's content (untrusted; a parsed Design too): checked, its preset's
   * values where it lacks them, its mesh, its history replayed, the cursor at `cursor`
   * entries (all of them where absent). A refusal leaves the open design as it was.
   */
  async openDesign(design: unknown, cursor?: number): Promise<Loaded> {
    return this.show(await DesignDocument.read(this.core, this.assets, design, cursor));
  }

  /**
   * Opens the design a share link holds (the link text, a fragment or a URL); `localMesh`, an
   * imported mesh this browser keeps, is put in where the link names it (links hold none).
   */
  async openLink(link: string, localMesh?: LocalMesh): Promise<Loaded> {
    const decoded = decodeLink(link);
    if (!decoded.ok) throw new InputError(decoded.message);
    const content = decoded.content;
    const body = content.design.body;
    if (localMesh && body.mesh === localMesh.name && body.meshData === undefined) {
      body.meshData = localMesh.data;
    }
    return this.show(await DesignDocument.fromLink(this.core, this.assets, content));
  }

  /** Reads and checks a mesh file; nothing in the session changes. */
  inspectMesh(fileName: string, bytes: Uint8Array): MeshSummary {
    const read = readMeshFile(fileName, checkedBytes(fileName, bytes));
    return {
      fileName: read.fileName,
      format: read.format,
      vertices: read.mesh.vertices.length / 3,
      triangles: read.mesh.triangles.length / 3,
      closed: read.closed,
      openEdges: read.openEdges,
      nonManifoldEdges: read.nonManifoldEdges,
      extent: read.extent,
      suggestedScale: suggestedScale(read.extent),
      notes: read.notes,
    };
  }

  /**
   * Replaces the design by one made of a mesh file (history empty), as a preset's is made;
   * every check runs before the current design is touched, so a refusal changes nothing.
   */
  importMesh(fileName: string, bytes: Uint8Array, options: ImportOptions = {}): Loaded {
    const read = readMeshFile(fileName, checkedBytes(fileName, bytes));
    const made = importDesign(this.core, read, options);
    return this.show({
      document: DesignDocument.fromDesign(this.core, made.design, made.mesh),
      notes: made.notes,
    });
  }

  /**
   * One change from the cursor's state: a field edit (with `mirror`, its mirrored copy: one
   * undo step) or a params entry. A preview is not kept: the next preview or the commit starts
   * from the same state again, so a stroke or a slider's drag is one step however many moves
   * it had. A commit of the last preview's entries, nothing changed since, takes that preview's
   * fields and fall as they are (the document promotes it: no fit or simulation again).
   */
  applyEdit(input: HistoryEntry, preview: true, mirror?: HistoryEntry): PreviewSnapshot;
  applyEdit(input: HistoryEntry, preview: false, mirror?: HistoryEntry): Snapshot;
  applyEdit(
    input: HistoryEntry,
    preview: boolean,
    mirror?: HistoryEntry,
  ): Snapshot | PreviewSnapshot;
  applyEdit(
    input: HistoryEntry,
    preview: boolean,
    mirror?: HistoryEntry,
  ): Snapshot | PreviewSnapshot {
    const document = this.current();
    const entries = mirror ? [input, mirror] : [input];
    if (preview) return this.previewSnapshot(document.preview(entries), entries);
    document.commit(entries);
    return this.snapshot();
  }

  /** The parameters `set` (key paths of formats.md's params entry) as one history entry. */
  setParams(set: Record<string, unknown>, preview: true): PreviewSnapshot;
  setParams(set: Record<string, unknown>, preview?: false): Snapshot;
  setParams(set: Record<string, unknown>, preview?: boolean): Snapshot | PreviewSnapshot;
  setParams(set: Record<string, unknown>, preview = false): Snapshot | PreviewSnapshot {
    return this.applyEdit({ op: 'params', set }, preview);
  }

  /** The state at the cursor again (a stroke given up). */
  cancelPreview(): Snapshot {
    return this.snapshot();
  }

  /** One step back: an entry, or the whole group of a mirrored stroke. */
  undo(): Snapshot {
    this.current().undo();
    return this.snapshot();
  }

  redo(): Snapshot {
    this.current().redo();
    return this.snapshot();
  }

  /** Moves the cursor to `index` entries applied (0: the origin), keeping every entry. */
  jumpTo(index: number): Snapshot {
    this.current().jumpTo(index);
    return this.snapshot();
  }

  /**
   * The design file at the cursor: its coefficients, and the history up to the cursor (or,
   * `withRedo`, every entry, the undone ones after the cursor, with the state after all).
   */
  getDesign(withRedo = false): { design: Design; cursor: number } {
    const document = this.current();
    return { design: document.designAt(document.cursor, withRedo), cursor: document.cursor };
  }

  /** The design at the cursor for a solve (web/explore), its contact vertices and basis. */
  solveInput(): SolveInput {
    const document = this.current();
    return {
      design: document.designAt(document.cursor),
      contactVertices: document.mesh ? document.mesh.vertices.slice() : null,
      basis: { cursor: document.cursor, entries: document.entryCount },
    };
  }

  /**
   * A solve's entries committed as one undo step, if the design is still the one the solve
   * started from (`basis`); otherwise refused and nothing changes.
   */
  commitEntries(entries: HistoryEntry[], basis: SolveInput['basis']): Snapshot {
    const document = this.current();
    if (document.cursor !== basis.cursor || document.entryCount !== basis.entries) {
      throw new InputError(
        'the design changed while this was being worked out; nothing was applied (try again)',
      );
    }
    if (entries.length === 0) return this.snapshot();
    document.commit(entries);
    return this.snapshot();
  }

  /** Builds the open design's fast-edit factors (the first edit would otherwise). */
  prepareEdits(): void {
    this.document?.prepareEdits();
  }

  private current(): DesignDocument {
    if (!this.document) throw new InputError('no design is open yet');
    return this.document;
  }

  /** Makes an opened document the session's, and the views' data of it. */
  private show(opened: OpenedDocument): Loaded {
    const { document, notes } = opened;
    this.document = document;
    const origin = document.fieldsAt(0).originArrows;
    const loaded: Loaded = {
      snapshot: this.snapshot(),
      directions: this.core.samples(document.samples),
      mesh: document.mesh ? bodyMeshOf(document.mesh) : null,
      // Searched once per body mesh: each opened document has its own.
      symmetry: document.mesh ? findSymmetryPlane(document.mesh.vertices) : null,
      originScale: { force: largestArrow(origin.force), torque: largestArrow(origin.torque) },
    };
    if (notes.length) loaded.notes = notes;
    return loaded;
  }

  /**
   * A preview's answer: the arrows of the fields its entries edit, the fall and the
   * parameters (copied; no history, no name: they are the cursor's).
   */
  private previewSnapshot(
    previewed: { fields: DesignFields; params: ParamState },
    entries: readonly HistoryEntry[],
  ): PreviewSnapshot {
    const document = this.current();
    const { fields, params } = previewed;
    const arrows: PreviewSnapshot['arrows'] = {};
    for (const entry of entries) {
      if (!isParamsEntry(entry)) arrows[entry.field] = fields[entry.field].arrows.slice();
    }
    this.revision += 1;
    return {
      revision: this.revision,
      preview: true,
      arrows,
      trajectory: packed(document.previewFall(), params['sim.fps'] as number),
      params: parameterView(params, document.meshScale),
    };
  }

  /** The views' data at the cursor, copied (the copies are transferred to the main thread). */
  private snapshot(): Snapshot {
    const document = this.current();
    const params = document.paramsAt();
    const fields = document.fieldsAt();
    const fall = document.fallAt();
    this.revision += 1;
    return {
      revision: this.revision,
      preview: false,
      name: document.name,
      arrows: { force: fields.force.arrows.slice(), torque: fields.torque.arrows.slice() },
      trajectory: packed(fall, params['sim.fps'] as number),
      history: { entries: document.history(), cursor: document.cursor },
      params: parameterView(params, document.meshScale),
    };
  }
}

function packed(fall: SimulationResult, fps: number): PackedTrajectory {
  const out: PackedTrajectory = {
    frames: fall.frames.slice(),
    frameCount: fall.frameCount,
    fps,
    end: fall.end,
  };
  if (fall.note) out.note = fall.note;
  return out;
}

/** The parameters of a state in the design's sections, for the panel. */
function parameterView(params: ParamState, meshScale: number): ParameterView {
  const view = paramSections(params) as unknown as ParameterView;
  view.body.meshScale = meshScale;
  return view;
}

function bodyMeshOf(mesh: TriangleMesh): BodyMesh {
  return { vertices: mesh.vertices.slice(), triangles: Uint32Array.from(mesh.triangles) };
}

/** The bytes of a mesh file as posted (a Uint8Array, or an ArrayBuffer), size-checked. */
function checkedBytes(fileName: string, bytes: unknown): Uint8Array {
  const data =
    bytes instanceof Uint8Array
      ? bytes
      : bytes instanceof ArrayBuffer
        ? new Uint8Array(bytes)
        : null;
  if (!data) throw new MeshError(`${fileName}: no file data`);
  if (data.length > MAX_IMPORT_BYTES) {
    throw new MeshError(`${fileName}: the file is larger than ${MAX_IMPORT_BYTES / 2 ** 20} MB`);
  }
  return data;
}

function largestArrow(arrows: Float64Array): number {
  let best = 0;
  for (let i = 0; i < arrows.length; i += 3) {
    best = Math.max(best, Math.hypot(arrows[i], arrows[i + 1], arrows[i + 2]));
  }
  return best;
}

// The worker's state: the current design, its edit history with a cursor (undo/redo), the
// stroke previews applied to the cursor's state without committing, and the fall of each state.
import type { HedgehogCore } from '../core/core.js';
import type { DesignFields } from '../engine/editing.js';
import { applyEntry, designFields } from '../engine/editing.js';
import { rows } from '../engine/fields.js';
import type { AssetSource } from '../engine/preset-library.js';
import { loadPresetMesh, loadPresetSpec } from '../engine/preset-library.js';
import { presetBody, presetDesign } from '../engine/preset.js';
import type { ImportOptions } from '../engine/mesh-import.js';
import {
  importDesign,
  localBodyMesh,
  MAX_IMPORT_BYTES,
  MeshError,
  readMeshFile,
  suggestedScale,
} from '../engine/mesh-import.js';
import { simulationParams } from '../engine/simulation.js';
import { DEFAULTS } from '../design/defaults.js';
import { InputError } from '../design/errors.js';
import { freshGroup, GROUP_KEY, stepAfter, stepBefore } from '../design/history-steps.js';
import type { Design, HistoryEntry, Vec3 } from '../design/types.js';
import { parseDesign, parseEdit } from '../design/validate.js';
import { eulerDegreesFromQuaternion, quaternionFromEulerDegrees } from './orientation.js';
import type {
  BodyMesh,
  DesignParams,
  Loaded,
  MeshSummary,
  PackedTrajectory,
  Snapshot,
} from './protocol.js';

/** States kept beyond this many are dropped (all but every tenth) and replayed on demand. */
const MAX_CACHED_STATES = 120;

export class DesignSession {
  private design: Design | null = null;
  private entries: HistoryEntry[] = [];
  private cursor = 0;
  /** states[i]: both fields after the first i entries (sparse beyond MAX_CACHED_STATES). */
  private states: (DesignFields | undefined)[] = [];
  private falls: (PackedTrajectory | undefined)[] = [];
  private contact: Float64Array | undefined;
  private revision = 0;

  constructor(
    private readonly core: HedgehogCore,
    private readonly assets: AssetSource,
  ) {}

  /** Replaces the design by a preset's; on failure the current design is kept. */
  async loadPreset(name: string): Promise<Loaded> {
    const spec = await loadPresetSpec(this.assets, name);
    const mesh = await loadPresetMesh(this.assets, spec);
    const design = presetDesign(this.core, spec, mesh);
    const body = presetBody(this.core, spec, mesh);
    return this.open(design, {
      vertices: body.mesh.vertices,
      triangles: Uint32Array.from(body.mesh.triangles),
    });
  }

  /**
   * Opens a design file: the mesh of its preset (if it names one), its history replayed, the
   * cursor at `cursor` entries (all of them where absent).
   */
  async openDesign(design: Design, cursor = design.history.length): Promise<Loaded> {
    let mesh: BodyMesh | null = null;
    const notes: string[] = [];
    const name = typeof design.body.mesh === 'string' ? design.body.mesh : '';
    if (name.startsWith('preset:')) {
      const spec = await loadPresetSpec(this.assets, name.slice('preset:'.length));
      const body = presetBody(this.core, spec, await loadPresetMesh(this.assets, spec));
      mesh = { vertices: body.mesh.vertices, triangles: Uint32Array.from(body.mesh.triangles) };
    } else {
      // An imported mesh travels in body.meshData; without it, a box of the body's inertia.
      const local = localBodyMesh(design);
      if (local) {
        mesh = { vertices: local.mesh.vertices, triangles: Uint32Array.from(local.mesh.triangles) };
        if (local.placeholder) {
          notes.push(
            `The mesh ${name} is not in this design (an imported mesh stays on the computer ` +
              'it was imported on): a box of the same mass and inertia stands in for it.',
          );
        }
      }
    }
    const loaded = this.open(parseDesign(design), mesh);
    if (notes.length) loaded.notes = notes;
    if (cursor === this.cursor) return loaded;
    return { ...loaded, snapshot: this.jumpTo(cursor) };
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
    const loaded = this.open(made.design, {
      vertices: made.mesh.vertices,
      triangles: Uint32Array.from(made.mesh.triangles),
    });
    loaded.notes = made.notes;
    return loaded;
  }

  /** Opens a design (its history replayed); `mesh` is what the views draw. */
  open(design: Design, mesh: BodyMesh | null): Loaded {
    const start = designFields(this.core, {
      ...design,
      force: { coefficients: design.origin.force },
      torque: { coefficients: design.origin.torque },
    });
    const states: DesignFields[] = [start];
    for (const entry of design.history) {
      const before = states[states.length - 1];
      states.push({ ...before, [entry.field]: applyEntry(this.core, design, before, entry) });
    }
    this.design = { ...design, history: [] };
    this.entries = design.history.map((e) => structuredClone(e));
    this.cursor = this.entries.length;
    this.states = states;
    this.falls = [];
    this.contact = mesh ? mesh.vertices.slice() : undefined;
    const snapshot = this.snapshot(false);
    return {
      snapshot,
      directions: this.core.samples(design.samples),
      mesh: mesh ? { vertices: mesh.vertices.slice(), triangles: mesh.triangles.slice() } : null,
      originScale: {
        force: largestArrow(start.originArrows.force),
        torque: largestArrow(start.originArrows.torque),
      },
    };
  }

  /**
   * One edit from the cursor's state (and, with the mirror option, its mirrored copy: the two
   * entries share a fresh `group` and are one undo step). A preview is not kept: the next
   * preview or the commit starts from the same state again, so a stroke is one step however
   * many moves it had.
   */
  applyEdit(input: HistoryEntry, preview: boolean, mirror?: HistoryEntry): Snapshot {
    const design = this.current();
    const entries = [input, ...(mirror ? [mirror] : [])].map((e) => {
      const entry = parseEdit(e, design.samples);
      if (entry.indices.length === 0) throw new InputError('edit.indices: the selection is empty');
      entry.lambda ??= design.lambda;
      delete entry[GROUP_KEY];
      return entry;
    });
    if (entries.length > 1) {
      const group = freshGroup(this.entries.slice(0, this.cursor));
      for (const entry of entries) entry[GROUP_KEY] = group;
    }
    let fields = this.stateAt(this.cursor);
    const steps: DesignFields[] = [];
    for (const entry of entries) {
      fields = { ...fields, [entry.field]: applyEntry(this.core, design, fields, entry) };
      steps.push(fields);
    }
    if (preview) return this.snapshot(true, fields);
    this.entries.splice(this.cursor);
    this.states.splice(this.cursor + 1);
    this.falls.splice(this.cursor + 1);
    entries.forEach((entry, k) => {
      this.entries.push(entry);
      this.cursor += 1;
      this.states[this.cursor] = steps[k];
    });
    this.thinCache();
    return this.snapshot(false);
  }

  /** The state at the cursor again (a stroke given up). */
  cancelPreview(): Snapshot {
    return this.snapshot(false);
  }

  /** One step back: an entry, or the whole group of a mirrored stroke. */
  undo(): Snapshot {
    return this.jumpTo(stepBefore(this.entries, this.cursor));
  }

  redo(): Snapshot {
    return this.jumpTo(stepAfter(this.entries, this.cursor));
  }

  /** Moves the cursor to `index` entries applied (0: the origin), keeping every entry. */
  jumpTo(index: number): Snapshot {
    this.current();
    if (!Number.isInteger(index) || index < 0 || index > this.entries.length) {
      throw new InputError(`history index ${index} out of range 0..${this.entries.length}`);
    }
    this.cursor = index;
    return this.snapshot(false);
  }

  setParams(params: Partial<DesignParams>): Snapshot {
    const d = structuredClone(this.current());
    const finite = (v: number, what: string, min = -Infinity) => {
      if (!Number.isFinite(v) || v < min)
        throw new InputError(`${what}: must be a number ≥ ${min}`);
      return v;
    };
    const vec = (v: number[], what: string): Vec3 => {
      if (v.length !== 3) throw new InputError(`${what}: needs three values`);
      return v.map((x) => finite(x, what)) as Vec3;
    };
    if (params.dropHeight !== undefined) {
      d.initial.position[1] = d.sim.ground + finite(params.dropHeight, 'drop height', 0);
    }
    if (params.duration !== undefined) {
      const t = finite(params.duration, 'duration', 0);
      if (t <= 0 || t > 120) throw new InputError('duration: must be in (0, 120] s');
      d.sim.duration = t;
    }
    if (params.lambda !== undefined) d.lambda = finite(params.lambda, 'λ', 0);
    if (params.mass !== undefined) {
      const m = finite(params.mass, 'mass', 0);
      if (m <= 0) throw new InputError('mass: must be positive');
      // The inertia scales with the mass for the same shape.
      const k = m / d.body.mass;
      d.body.inertia = d.body.inertia.map((row) => row.map((x) => x * k));
      d.body.mass = m;
    }
    if (params.airDensity !== undefined)
      d.air.density = finite(params.airDensity, 'air density', 0);
    if (params.wind) d.air.wind = vec(params.wind, 'wind');
    if (params.initialVelocity) d.initial.velocity = vec(params.initialVelocity, 'velocity');
    if (params.initialSpin) d.initial.angularVelocity = vec(params.initialSpin, 'spin');
    if (params.initialTiltDegrees) {
      d.initial.orientation = quaternionFromEulerDegrees(vec(params.initialTiltDegrees, 'tilt'));
    }
    this.design = d;
    this.falls = [];
    return this.snapshot(false);
  }

  /**
   * The design file at the cursor: its coefficients, and the history up to the cursor (or,
   * `withRedo`, every entry, the undone ones after the cursor, with the coefficients of all).
   */
  getDesign(withRedo = false): { design: Design; cursor: number } {
    const design = this.current();
    const upTo = withRedo ? this.entries.length : this.cursor;
    const fields = this.stateAt(upTo);
    const file = structuredClone({
      ...design,
      force: { ...design.force, coefficients: rows(fields.force.coefficients) },
      torque: { ...design.torque, coefficients: rows(fields.torque.coefficients) },
      history: this.entries.slice(0, upTo),
    });
    return { design: file, cursor: this.cursor };
  }

  /** Builds the open design's fast-edit factors (the first edit would otherwise). */
  prepareEdits(): void {
    const d = this.design ?? DEFAULTS;
    this.core.fitter(d.samples, d.degree, d.lambda).prepare();
  }

  private current(): Design {
    if (!this.design) throw new InputError('no design is open yet');
    return this.design;
  }

  /** The fields after `index` entries, replayed from the nearest kept state if dropped. */
  private stateAt(index: number): DesignFields {
    let from = index;
    while (!this.states[from]) from -= 1;
    let fields = this.states[from] as DesignFields;
    const design = this.current();
    for (let i = from; i < index; i++) {
      const entry = this.entries[i];
      fields = { ...fields, [entry.field]: applyEntry(this.core, design, fields, entry) };
      this.states[i + 1] = fields;
    }
    return fields;
  }

  private thinCache(): void {
    const kept = this.states.reduce((n, s) => n + (s ? 1 : 0), 0);
    if (kept <= MAX_CACHED_STATES) return;
    for (let i = 1; i < this.states.length; i++) {
      if (i % 10 !== 0 && Math.abs(i - this.cursor) > 2) {
        this.states[i] = undefined;
        this.falls[i] = undefined;
      }
    }
  }

  private simulate(fields: DesignFields): PackedTrajectory {
    const design = this.current();
    const result = this.core.simulate({
      params: simulationParams(design),
      degree: design.degree,
      force: fields.force.coefficients,
      torque: fields.torque.coefficients,
      contactVertices: this.contact,
    });
    return { ...result, fps: design.sim.fps };
  }

  /** The views' data, copied (the copies are transferred to the main thread). */
  private snapshot(preview: boolean, previewFields?: DesignFields): Snapshot {
    const design = this.current();
    let fields: DesignFields;
    let fall: PackedTrajectory;
    if (previewFields) {
      fields = previewFields;
      fall = this.simulate(fields);
    } else {
      fields = this.stateAt(this.cursor);
      fall = this.falls[this.cursor] ?? this.simulate(fields);
      this.falls[this.cursor] = fall;
    }
    this.revision += 1;
    return {
      revision: this.revision,
      preview,
      name: design.name,
      arrows: { force: fields.force.arrows.slice(), torque: fields.torque.arrows.slice() },
      trajectory: { ...fall, frames: fall.frames.slice() },
      history: { entries: structuredClone(this.entries), cursor: this.cursor },
      params: paramsOf(design),
    };
  }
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

function paramsOf(d: Design): DesignParams {
  return {
    dropHeight: d.initial.position[1] - d.sim.ground,
    duration: d.sim.duration,
    lambda: d.lambda,
    mass: d.body.mass,
    airDensity: d.air.density,
    wind: [...d.air.wind],
    initialVelocity: [...d.initial.velocity],
    initialSpin: [...d.initial.angularVelocity],
    initialTiltDegrees: eulerDegreesFromQuaternion(d.initial.orientation),
  };
}

function largestArrow(arrows: Float64Array): number {
  let best = 0;
  for (let i = 0; i < arrows.length; i += 3) {
    best = Math.max(best, Math.hypot(arrows[i], arrows[i + 1], arrows[i + 2]));
  }
  return best;
}

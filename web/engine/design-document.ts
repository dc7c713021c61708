// The one owner of a design and its history, for the worker, the CLI and the tests alike:
// opening (a file, a link, a preset), the parameters and fields after every entry (the
// replay), the undo cursor, the caches of replayed states and falls, and the body's mesh.
// Every change is a history entry: a field edit or a `params` entry (formats.md), committed
// at the cursor (the entries after it are dropped), one undo step however many entries.
import type { HedgehogCore, SimulationResult, TriangleMesh } from '../core/core.js';
import { InputError } from '../design/errors.js';
import { freshGroup, GROUP_KEY, stepAfter, stepBefore } from '../design/history-steps.js';
import { putValueAt, valueAt } from '../design/layout-values.js';
import type { ParamState } from '../design/params.js';
import {
  afterEntry,
  makeParamsEntry,
  packParams,
  paramsOf,
  paramStates,
  withParams,
} from '../design/params.js';
import type { Design, FitPrior, HistoryEntry, Origin } from '../design/types.js';
import { isParamsEntry } from '../design/types.js';
import { parseDesign, parseEdit, presetDefaultedKeys } from '../design/validate.js';
import type { LinkContent } from '../design/presets.js';
import { originFingerprint } from '../design/presets.js';
import { resolveBodyMesh, scaledMesh } from './body-mesh.js';
import type { DesignFields, FitChoice } from './editing.js';
import { applyEntry, fitterFor, originFields } from './editing.js';
import { rows } from './fields.js';
import type { AssetSource } from './preset-library.js';
import { buildPreset, isPresetName, loadPreset } from './preset-library.js';
import { presetBody } from './preset.js';

/** Replayed states kept beyond this many are dropped (all but every tenth), replayed on demand. */
const MAX_CACHED_STATES = 120;

/** A document just opened, and what the user should be told about it. */
export interface OpenedDocument {
  document: DesignDocument;
  notes: string[];
}

/** The fit in effect at a state: its λ and prior. */
function fitOf(state: ParamState): FitChoice {
  return { lambda: state.lambda as number, prior: state['fit.prior'] as FitPrior };
}

/** Entries made at the cursor's state: the entries, and the parameters and fields after each. */
interface Made {
  entries: HistoryEntry[];
  params: ParamState[];
  fields: DesignFields[];
}

/** Deep equality of plain data, numbers by Object.is (−0 is not 0): a preview's input again. */
function sameValue(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' || typeof b === 'number') return Object.is(a, b);
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b) || ArrayBuffer.isView(a) !== ArrayBuffer.isView(b)) {
    return false;
  }
  if (Object.getPrototypeOf(a) !== Object.getPrototypeOf(b)) return false;
  const keysA = Object.keys(a);
  const keysB = Object.keys(b);
  if (keysA.length !== keysB.length) return false;
  const recordB = b as Record<string, unknown>;
  return keysA.every(
    (key) =>
      Object.hasOwn(recordB, key) && sameValue((a as Record<string, unknown>)[key], recordB[key]),
  );
}

export class DesignDocument {
  /** The design as opened, without its history; its parameters and fields come from the states. */
  private readonly base: Design;
  private entries: HistoryEntry[];
  private cursorAt: number;
  /** params[i]: the parameters after the first i entries (always complete). */
  private params: ParamState[];
  /** fields[i]: both fields after the first i entries (sparse beyond MAX_CACHED_STATES). */
  private fields: (DesignFields | undefined)[];
  private falls: (SimulationResult | undefined)[] = [];
  /**
   * The last preview (its input, what it made and, once simulated, its fall), while the
   * cursor's state is the one it was made at: a commit of the same input promotes it.
   */
  private previewed: {
    input: readonly unknown[];
    made: Made;
    fall?: SimulationResult;
  } | null = null;
  /** The body's mesh (body frame, scaled by body.meshScale): drawn and touching the ground. */
  readonly mesh: TriangleMesh | null;

  private constructor(
    private readonly core: HedgehogCore,
    design: Design,
    mesh: TriangleMesh | null,
    cursor: number,
  ) {
    const entries = design.history.map((e) => structuredClone(e));
    if (!Number.isInteger(cursor) || cursor < 0 || cursor > entries.length) {
      throw new InputError(`history index ${cursor} out of range 0..${entries.length}`);
    }
    this.base = structuredClone({ ...design, history: [] });
    this.entries = entries;
    this.cursorAt = cursor;
    this.params = paramStates(paramsOf(design), entries);
    this.mesh = mesh;
    // The whole history replayed now: an entry the core refuses is refused on opening.
    const states: DesignFields[] = [originFields(core, design)];
    entries.forEach((entry, i) => states.push(this.after(states[i], entry, this.params[i])));
    this.fields = states;
    this.thinCache();
  }

  /** A validated, complete design (parseDesign's) with its resolved mesh. */
  static fromDesign(
    core: HedgehogCore,
    design: Design,
    mesh: TriangleMesh | null = null,
    cursor = design.history.length,
  ): DesignDocument {
    return new DesignDocument(core, design, mesh, cursor);
  }

  /**
   * A design file's content (untrusted: parsed and checked), its preset's values put where it
   * names a preset and lacks them, its mesh resolved, its history replayed.
   */
  static async read(
    core: HedgehogCore,
    assets: AssetSource,
    input: unknown,
    cursor?: number,
  ): Promise<OpenedDocument> {
    const parsed = parseDesign(input);
    const design = await withPresetDefaults(core, assets, parsed, presetDefaultedKeys(input));
    return DesignDocument.opened(core, assets, design, cursor, []);
  }

  /**
   * A decoded link's design: the preset's origin put in where the link names it (a warning
   * where the preset changed since), the preset's values where the link lacks them.
   */
  static async fromLink(
    core: HedgehogCore,
    assets: AssetSource,
    content: LinkContent,
  ): Promise<OpenedDocument> {
    let design = structuredClone(content.design);
    const notes: string[] = [];
    if (content.presetOrigin) {
      const preset = await buildPreset(core, assets, content.presetOrigin.name);
      const origin: Origin = { force: preset.origin.force, torque: preset.origin.torque };
      design.origin = { ...design.origin, ...origin };
      if (originFingerprint(origin) !== content.presetOrigin.fingerprint) {
        notes.push(
          `The preset "${content.presetOrigin.name}" has changed since this link was made; ` +
            'its edits were replayed on the preset as it is now.',
        );
      }
    }
    design = await withPresetDefaults(core, assets, design, content.presetDefaulted);
    return DesignDocument.opened(core, assets, design, content.cursor, notes);
  }

  /** A shipped preset's design (history empty; the build's precomputed one) and its mesh. */
  static async fromPreset(core: HedgehogCore, assets: AssetSource, name: string) {
    const { spec, mesh, design } = await loadPreset(core, assets, name);
    const body = scaledMesh(presetBody(core, spec, mesh).mesh, design.body.meshScale);
    return new DesignDocument(core, design, body, 0);
  }

  private static async opened(
    core: HedgehogCore,
    assets: AssetSource,
    design: Design,
    cursor: number | undefined,
    notes: string[],
  ): Promise<OpenedDocument> {
    const resolved = await resolveBodyMesh(core, assets, design);
    const document = new DesignDocument(
      core,
      design,
      resolved.mesh,
      cursor ?? design.history.length,
    );
    return { document, notes: resolved.note ? [...notes, resolved.note] : notes };
  }

  /** Entries applied (0: the origin). */
  get cursor(): number {
    return this.cursorAt;
  }

  /** How many entries the history holds, the undone ones after the cursor included. */
  get entryCount(): number {
    return this.entries.length;
  }

  /** Every entry, the undone ones after the cursor included (copies). */
  history(): HistoryEntry[] {
    return structuredClone(this.entries);
  }

  /** body.meshScale (not a parameter: it belongs to the mesh). */
  get meshScale(): number {
    return this.base.body.meshScale;
  }

  get name(): string {
    return this.base.name;
  }

  get samples(): number {
    return this.base.samples;
  }

  get degree(): number {
    return this.base.degree;
  }

  /** The parameters after `index` entries (the cursor's where absent). */
  paramsAt(index = this.cursorAt): ParamState {
    return this.params[this.checkedIndex(index)];
  }

  /** The fields after `index` entries, replayed from the nearest kept state if dropped. */
  fieldsAt(index = this.cursorAt): DesignFields {
    this.checkedIndex(index);
    let from = index;
    while (!this.fields[from]) from -= 1;
    let fields = this.fields[from] as DesignFields;
    for (let i = from; i < index; i++) {
      fields = this.after(fields, this.entries[i], this.params[i]);
      this.fields[i + 1] = fields;
    }
    return fields;
  }

  /**
   * The design file after `index` entries: its parameters, its coefficients, and the history
   * up to there; with `withRedo`, every entry and the state after all of them.
   */
  designAt(index = this.cursorAt, withRedo = false): Design {
    const upTo = withRedo ? this.entries.length : this.checkedIndex(index);
    const fields = this.fieldsAt(upTo);
    const design = withParams(this.base, this.params[upTo]);
    design.force = { ...design.force, coefficients: rows(fields.force.coefficients) };
    design.torque = { ...design.torque, coefficients: rows(fields.torque.coefficients) };
    design.history = structuredClone(this.entries.slice(0, upTo));
    return design;
  }

  /**
   * Entries (untrusted: each checked as parseEdit does) made at the cursor's state, not kept:
   * the fields and parameters they give. Field edits get the λ in effect; params entries the
   * values before (`from`); several entries share a fresh `group` (one undo step).
   */
  preview(input: readonly unknown[]): { fields: DesignFields; params: ParamState } {
    const made = this.make(input);
    this.previewed = { input: structuredClone(input), made };
    return {
      fields: made.fields[made.fields.length - 1],
      params: made.params[made.params.length - 1],
    };
  }

  /**
   * The fall of the last preview, simulated once (a commit of the same input keeps it as
   * the new state's).
   */
  previewFall(): SimulationResult {
    const previewed = this.previewed;
    if (!previewed) throw new InputError('no preview to simulate');
    const { fields, params } = previewed.made;
    previewed.fall ??= this.simulate(fields[fields.length - 1], params[params.length - 1]);
    return previewed.fall;
  }

  /**
   * Commits entries at the cursor (the undone ones after it are dropped). Returns them. Where
   * the input is the last preview's and nothing changed since, that preview's fields and fall
   * are taken as they are (no fit, no simulation again).
   */
  commit(input: readonly unknown[]): HistoryEntry[] {
    const previewed = this.previewed;
    this.previewed = null;
    const promoted = previewed !== null && sameValue(previewed.input, input);
    const made = promoted ? previewed.made : this.make(input);
    if (made.entries.length === 0) return [];
    this.entries.splice(this.cursorAt);
    this.params.splice(this.cursorAt + 1);
    this.fields.splice(this.cursorAt + 1);
    this.falls.splice(this.cursorAt + 1);
    made.entries.forEach((entry, k) => {
      this.entries.push(entry);
      this.cursorAt += 1;
      this.params[this.cursorAt] = made.params[k + 1];
      this.fields[this.cursorAt] = made.fields[k + 1];
    });
    if (promoted && previewed.fall) this.falls[this.cursorAt] = previewed.fall;
    this.thinCache();
    return structuredClone(made.entries);
  }

  /** One step back: an entry, or the whole group of a mirrored stroke. */
  undo(): number {
    return this.jumpTo(stepBefore(this.entries, this.cursorAt));
  }

  redo(): number {
    return this.jumpTo(stepAfter(this.entries, this.cursorAt));
  }

  /** Moves the cursor to `index` entries applied (0: the origin), keeping every entry. */
  jumpTo(index: number): number {
    this.cursorAt = this.checkedIndex(index);
    this.previewed = null;
    return this.cursorAt;
  }

  /** The fall after `index` entries (kept until that state changes). */
  fallAt(index = this.cursorAt): SimulationResult {
    this.checkedIndex(index);
    const kept = this.falls[index];
    if (kept) return kept;
    const fall = this.simulate(this.fieldsAt(index), this.params[index]);
    this.falls[index] = fall;
    return fall;
  }

  /** The fall of given fields and parameters (a preview's; not kept). */
  simulate(fields: DesignFields, params: ParamState, exact = false): SimulationResult {
    return this.core.simulate({
      params: packParams(params),
      degree: this.base.degree,
      force: fields.force.coefficients,
      torque: fields.torque.coefficients,
      contactVertices: this.mesh?.vertices,
      exact,
    });
  }

  /** Builds the fast-edit factors of the cursor's fit (the first edit would otherwise). */
  prepareEdits(): void {
    fitterFor(this.core, this.base, fitOf(this.paramsAt())).prepare();
  }

  private checkedIndex(index: number): number {
    if (!Number.isInteger(index) || index < 0 || index > this.entries.length) {
      throw new InputError(`history index ${index} out of range 0..${this.entries.length}`);
    }
    return index;
  }

  /** The fields after one entry at a state (a params entry leaves them as they were). */
  private after(fields: DesignFields, entry: HistoryEntry, state: ParamState): DesignFields {
    if (isParamsEntry(entry)) return fields;
    return {
      ...fields,
      [entry.field]: applyEntry(this.core, this.base, fields, entry, fitOf(state)),
    };
  }

  private make(input: readonly unknown[]): Made {
    const entries: HistoryEntry[] = [];
    const params: ParamState[] = [this.paramsAt()];
    const fields: DesignFields[] = [this.fieldsAt()];
    for (const [k, value] of input.entries()) {
      const path = input.length > 1 ? `edit[${k}]` : 'edit';
      const parsed = parseEdit(value, this.samples, path);
      const state = params[params.length - 1];
      let entry: HistoryEntry;
      if (isParamsEntry(parsed)) {
        const made = makeParamsEntry(state, parsed.set, `${path}.set`);
        if (!made) continue; // Sets every key to the value it has: nothing to undo.
        const extra: Record<string, unknown> = { ...parsed };
        delete extra.set;
        delete extra.from;
        entry = { ...extra, ...made };
      } else {
        entry = parsed;
        entry.lambda ??= state.lambda as number;
      }
      delete entry[GROUP_KEY];
      fields.push(this.after(fields[fields.length - 1], entry, state));
      params.push(afterEntry(state, entry));
      entries.push(entry);
    }
    if (entries.length > 1) {
      const group = freshGroup(this.entries.slice(0, this.cursorAt));
      for (const entry of entries) entry[GROUP_KEY] = group;
    }
    return { entries, params, fields };
  }

  private thinCache(): void {
    const kept = this.fields.reduce((n, s) => n + (s ? 1 : 0), 0);
    if (kept <= MAX_CACHED_STATES) return;
    for (let i = 1; i < this.fields.length; i++) {
      if (i % 10 !== 0 && Math.abs(i - this.cursorAt) > 2) {
        this.fields[i] = undefined;
        this.falls[i] = undefined;
      }
    }
  }
}

/**
 * The design with `keys` (of PRESET_DEFAULT_KEYS, absent where it was read) set to its
 * preset's values: the added mass and rotational lift the preset computes from its mesh.
 */
async function withPresetDefaults(
  core: HedgehogCore,
  assets: AssetSource,
  design: Design,
  keys: readonly string[],
): Promise<Design> {
  const mesh = design.body.mesh;
  if (keys.length === 0 || typeof mesh !== 'string' || !mesh.startsWith('preset:')) return design;
  const name = mesh.slice('preset:'.length);
  if (!isPresetName(name)) return design;
  const preset = await buildPreset(core, assets, name);
  const copy = structuredClone(design);
  for (const key of keys) putValueAt(copy, key, structuredClone(valueAt(preset, key)));
  // Through the validator again: the preset's values are checked like the design's own.
  return parseDesign(copy);
}

/** The design with one more entry (a field edit or params), its coefficients refitted. */
export function applyEdit(core: HedgehogCore, design: Design, entry: unknown): Design {
  const document = DesignDocument.fromDesign(core, design);
  document.commit([entry]);
  return document.designAt();
}

/** Replays a design's history from its origin: the fields it gives. */
export function replayHistory(core: HedgehogCore, design: Design): DesignFields {
  return DesignDocument.fromDesign(core, design).fieldsAt();
}

// Loading a design (formats.md, format version 1) from untrusted input: every key checked,
// missing keys given their defaults, unknown keys kept, and InputError naming the key path.
import { copyDefault, DEFAULTS, layoutDefault, zeroCoefficients } from './defaults.js';
import { parseJsonText } from './json-text.js';
import { readLayoutValue } from './layout-values.js';
import {
  MAX_DEGREE,
  MAX_MESH_SCALE,
  MAX_SAMPLES,
  MIN_DEGREE,
  MIN_MESH_SCALE,
  MIN_SAMPLES,
} from './limits.js';
import { checkRun, paramPath, paramsOf, paramStates, readParamValue } from './params.js';
import {
  copyUnknownKeys,
  fail,
  indexPath,
  isJsonObject,
  type JsonObject,
  keyPath,
  own,
  readArray,
  readCoefficientRows,
  readInteger,
  readNumber,
  readNumberWhere,
  readObject,
  readString,
} from './readers.js';
import { layoutField } from './sim-layout.js';
import type {
  AddedMass,
  Air,
  Body,
  CoefficientField,
  Design,
  FitPrior,
  FitSettings,
  Gust,
  Surface,
  HistoryEntry,
  InitialState,
  Origin,
  SimSettings,
  Vec3,
} from './types.js';
import { isParamsEntry } from './types.js';
import { parseEdit } from './validate-edit.js';

export { parseEdit } from './validate-edit.js';

const FORMAT = 'hedgehog-design';
const VERSION = 1;

/**
 * A new, normalised design from a parsed JSON value (or any JS object), or InputError.
 * - A missing key (absent or `undefined`) takes its default (defaults.ts); `null` is a
 *   wrong type except for `body.mesh`.
 * - A missing `format` or `version` is taken as "hedgehog-design", 1.
 * - `initial.orientation` and rotate axes are normalised (zero is refused; one already unit
 *   to 1e−12 is kept as written). An inertia within the symmetry tolerance is kept as written.
 * - `origin` absent: copies of the coefficients if the history is empty, else refused.
 * - Unknown keys at any level are deep-copied after the known ones; they must be JSON values.
 */
export function parseDesign(input: unknown): Design {
  const source = readObject(input, '');
  const get = (key: string): unknown => own(source, key);

  const format = get('format');
  if (format !== undefined && format !== FORMAT) fail('format', `expected "${FORMAT}"`);
  const version = get('version');
  if (version !== undefined) {
    readNumber(version, 'version');
    if (version !== VERSION) {
      fail('version', `unsupported version ${version} (this Hedgehog reads version ${VERSION})`);
    }
  }

  const name = orDefault(get('name'), DEFAULTS.name, (v) => readString(v, 'name'));
  const degree = orDefault(get('degree'), DEFAULTS.degree, (v) =>
    readInteger(v, 'degree', MIN_DEGREE, MAX_DEGREE),
  );
  const samples = orDefault(get('samples'), DEFAULTS.samples, (v) =>
    readInteger(v, 'samples', MIN_SAMPLES, MAX_SAMPLES),
  );
  const lambda = orDefault(
    get('lambda'),
    DEFAULTS.lambda,
    (v) => readParamValue('lambda', v, 'lambda') as number,
  );

  const body = readBody(get('body'));
  const air = readAir(get('air'));
  const gravity = readSimKey<Vec3>(get, 'gravity');
  const initial = readInitial(get('initial'));
  const sim = readSim(get('sim'));
  const fit = readFit(get('fit'));
  const force = readField(get('force'), 'force', degree);
  const torque = readField(get('torque'), 'torque', degree);
  const history = readHistory(get('history'), samples);
  const origin = readOrigin(get('origin'), degree, force, torque, history.length > 0);

  const design: Design = {
    format: FORMAT,
    version: VERSION,
    name,
    degree,
    samples,
    lambda,
    body,
    air,
    gravity,
    initial,
    sim,
    fit,
    force,
    torque,
    origin,
    history,
  };
  checkParamStates(design);
  copyUnknownKeys(source, new Set(Object.keys(design)), design, '', 1);
  return design;
}

/**
 * The keys a design that names a preset mesh takes from its preset where they are absent
 * (the equivalent-ellipsoid added mass and the strip estimate of c_R, model.md): any other
 * missing key takes its default.
 */
export const PRESET_DEFAULT_KEYS: readonly string[] = Object.freeze([
  'body.addedMass.translational',
  'body.addedMass.rotational',
  'air.rotationalLift',
  'air.rotationalLiftArm',
  'air.surface.panels',
  'air.surface.oneSided',
]);

/**
 * Which of PRESET_DEFAULT_KEYS a design as given (before parseDesign) lacks, where it names
 * a preset mesh (`"preset:NAME"`); [] otherwise. Its owner puts the preset's values there.
 */
export function presetDefaultedKeys(input: unknown): string[] {
  if (!isJsonObject(input)) return [];
  const body = own(input, 'body');
  if (!isJsonObject(body)) return [];
  const mesh = own(body, 'mesh');
  if (typeof mesh !== 'string' || !mesh.startsWith('preset:')) return [];
  return PRESET_DEFAULT_KEYS.filter((key) => {
    let at: unknown = input;
    for (const part of key.split('.')) {
      if (!isJsonObject(at)) return true;
      at = own(at, part);
    }
    return at === undefined;
  });
}

/** parseDesign of JSON text, with too large, too deep or malformed text refused (path ''). */
export function parseDesignText(text: string): Design {
  return parseDesign(parseJsonText(text, 'design'));
}

/** parseEdit of JSON text (the CLI's `edit --op edit.json`). */
export function parseEditText(text: string, samples: number, path = 'edit'): HistoryEntry {
  return parseEdit(parseJsonText(text, 'edit'), samples, path);
}

/** `read(value)`, or a copy of `fallback` where the value is missing. */
function orDefault<T>(value: unknown, fallback: T, read: (value: unknown) => T): T {
  return value === undefined ? copyDefault(fallback) : read(value);
}

/** The object at `path`, {} where missing; and a reader of its keys. */
function readSection(value: unknown, path: string): [JsonObject, (key: string) => unknown] {
  const section = value === undefined ? {} : readObject(value, path);
  return [section, (key) => own(section, key)];
}

/** A key of the simulation block, read with its SIM_FIELDS check and range (sim-layout.ts). */
function readSimKey<T>(get: (key: string) => unknown, key: string): T {
  const f = layoutField(key);
  if (!f) throw new Error(`sim-layout.ts has no field ${key}`);
  const value = get(key.slice(key.lastIndexOf('.') + 1));
  return (value === undefined ? layoutDefault(f) : readLayoutValue(f, value, key)) as T;
}

/**
 * A section of simulation keys only (`initial`, `sim`, `air.gust`, `body.addedMass`): each key
 * read with its SIM_FIELDS check and range or given its default, in the order of `keys` (the
 * format's), and the section's unknown keys kept.
 */
function readLayoutSection<T>(
  value: unknown,
  section: string,
  keys: readonly (keyof T & string)[],
): T {
  const [source, get] = readSection(value, section);
  const out: JsonObject = {};
  for (const key of keys) out[key] = readSimKey(get, `${section}.${key}`);
  copyUnknownKeys(source, new Set(keys), out, section, section.split('.').length + 1);
  return out as T;
}

function readBody(value: unknown): Body {
  const [source, get] = readSection(value, 'body');
  const mesh = orDefault(get('mesh'), DEFAULTS.body.mesh, (v) => {
    if (v === null) return null;
    const text = readString(v, 'body.mesh');
    if (text === '') fail('body.mesh', 'expected a non-empty string or null');
    return text;
  });
  const addedMass = readLayoutSection<AddedMass>(get('addedMass'), 'body.addedMass', [
    'translational',
    'rotational',
  ]);
  const body: Body = {
    mass: readSimKey(get, 'body.mass'),
    inertia: readSimKey(get, 'body.inertia'),
    mesh,
    addedMass,
    meshScale: orDefault(get('meshScale'), DEFAULTS.body.meshScale, (v) =>
      readNumberWhere(
        v,
        'body.meshScale',
        (x) => x >= MIN_MESH_SCALE && x <= MAX_MESH_SCALE,
        `in [${MIN_MESH_SCALE}, ${MAX_MESH_SCALE}]`,
      ),
    ),
  };
  copyUnknownKeys(source, new Set(Object.keys(body)), body, 'body', 2);
  return body;
}

function readAir(value: unknown): Air {
  const [source, get] = readSection(value, 'air');
  const gust = readLayoutSection<Gust>(get('gust'), 'air.gust', ['seed', 'intensity', 'band']);
  const surface = readLayoutSection<Surface>(get('surface'), 'air.surface', ['panels', 'oneSided']);
  const air: Air = {
    density: readSimKey(get, 'air.density'),
    wind: readSimKey(get, 'air.wind'),
    rotationalDrag: readSimKey(get, 'air.rotationalDrag'),
    rotationalLift: readSimKey(get, 'air.rotationalLift'),
    rotationalLiftArm: readSimKey(get, 'air.rotationalLiftArm'),
    gust,
    surface,
  };
  copyUnknownKeys(source, new Set(Object.keys(air)), air, 'air', 2);
  return air;
}

function readInitial(value: unknown): InitialState {
  return readLayoutSection<InitialState>(value, 'initial', [
    'position',
    'orientation',
    'velocity',
    'angularVelocity',
  ]);
}

function readSim(value: unknown): SimSettings {
  return readLayoutSection<SimSettings>(value, 'sim', [
    'duration',
    'dt',
    'fps',
    'ground',
    'start',
    'contact',
    'friction',
    'restitution',
  ]);
}

function readFit(value: unknown): FitSettings {
  const [source, get] = readSection(value, 'fit');
  const prior = get('prior');
  const fit: FitSettings = {
    prior:
      prior === undefined
        ? DEFAULTS.fit.prior
        : (readParamValue('fit.prior', prior, 'fit.prior') as FitPrior),
  };
  copyUnknownKeys(source, new Set(Object.keys(fit)), fit, 'fit', 2);
  return fit;
}

/**
 * The parameters along the history: the last entry that sets a key must set the value the
 * design has (so that replaying the history gives the design's parameters, as it gives its
 * coefficients), and each state is checked across keys (the run's step count): a state after
 * a params entry blames the keys it sets, the state before it its `from`.
 */
function checkParamStates(design: Design): void {
  const end = paramsOf(design);
  checkRun(end, (key) => key, ['sim.dt', 'sim.duration', 'sim.fps']);
  const last = new Set<string>();
  for (let i = design.history.length - 1; i >= 0; i--) {
    const entry = design.history[i];
    if (!isParamsEntry(entry)) continue;
    for (const [key, value] of Object.entries(entry.set)) {
      if (last.has(key)) continue;
      last.add(key);
      if (JSON.stringify(value) !== JSON.stringify(end[key])) {
        fail(
          paramPath(`${indexPath('history', i)}.set`, key),
          `${JSON.stringify(value)} is not the design's ${key} (${JSON.stringify(end[key])}): ` +
            'the last change of a parameter must leave the value the design has',
        );
      }
    }
  }
  const states = paramStates(end, design.history);
  design.history.forEach((entry, i) => {
    if (!isParamsEntry(entry)) return;
    const at = indexPath('history', i);
    checkRun(states[i + 1], (key) => paramPath(`${at}.set`, key), Object.keys(entry.set));
    if (entry.from) {
      checkRun(states[i], (key) => paramPath(`${at}.from`, key), Object.keys(entry.from));
    }
  });
}

function readField(value: unknown, path: string, degree: number): CoefficientField {
  const [source, get] = readSection(value, path);
  const coefficients = get('coefficients');
  const field: CoefficientField = {
    coefficients:
      coefficients === undefined
        ? zeroCoefficients(degree)
        : readCoefficientRows(coefficients, keyPath(path, 'coefficients'), degree),
  };
  copyUnknownKeys(source, new Set(Object.keys(field)), field, path, 2);
  return field;
}

function readHistory(value: unknown, samples: number): HistoryEntry[] {
  if (value === undefined) return [];
  return readArray(value, 'history').map((entry, i) =>
    parseEdit(entry, samples, indexPath('history', i), 3),
  );
}

function readOrigin(
  value: unknown,
  degree: number,
  force: CoefficientField,
  torque: CoefficientField,
  hasHistory: boolean,
): Origin {
  const copyRows = (rows: number[][]): number[][] => rows.map((row) => [...row]);
  if (value === undefined) {
    if (hasHistory) fail('origin', 'required when history is not empty');
    return { force: copyRows(force.coefficients), torque: copyRows(torque.coefficients) };
  }
  const [source, get] = readSection(value, 'origin');
  const rows = (key: 'force' | 'torque', current: CoefficientField): number[][] => {
    const given = get(key);
    if (given !== undefined) return readCoefficientRows(given, `origin.${key}`, degree);
    if (hasHistory) fail(`origin.${key}`, 'required when history is not empty');
    return copyRows(current.coefficients);
  };
  const origin: Origin = { force: rows('force', force), torque: rows('torque', torque) };
  copyUnknownKeys(source, new Set(Object.keys(origin)), origin, 'origin', 2);
  return origin;
}

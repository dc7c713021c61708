// Loading a design (formats.md, format version 1) from untrusted input: every key checked,
// missing keys given their defaults, unknown keys kept, and InputError naming the key path.
import { copyDefault, DEFAULTS, zeroCoefficients } from './defaults.js';
import { isPositiveDefinite, isSymmetric } from './inertia.js';
import { parseJsonText } from './json-text.js';
import {
  MAX_DEGREE,
  MAX_DURATION,
  MAX_FPS,
  MAX_SAMPLES,
  MIN_DEGREE,
  MIN_SAMPLES,
} from './limits.js';
import {
  copyUnknownKeys,
  fail,
  indexPath,
  type JsonObject,
  keyPath,
  own,
  readArray,
  readCoefficientRows,
  readInteger,
  readNumber,
  readNumbers,
  readNumberWhere,
  readObject,
  readString,
  readVec3,
} from './readers.js';
import type {
  Air,
  Body,
  CoefficientField,
  Design,
  HistoryEntry,
  InitialState,
  Origin,
  Quat,
  SimSettings,
} from './types.js';
import { normalisedOrNull } from './unit-vectors.js';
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
  const lambda = orDefault(get('lambda'), DEFAULTS.lambda, (v) => readNonNegative(v, 'lambda'));

  const body = readBody(get('body'));
  const air = readAir(get('air'));
  const gravity = orDefault(get('gravity'), DEFAULTS.gravity, (v) => readVec3(v, 'gravity'));
  const initial = readInitial(get('initial'));
  const sim = readSim(get('sim'));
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
    force,
    torque,
    origin,
    history,
  };
  copyUnknownKeys(source, new Set(Object.keys(design)), design, '', 1);
  return design;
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

function readNonNegative(value: unknown, path: string): number {
  return readNumberWhere(value, path, (x) => x >= 0, 'non-negative');
}

/** The object at `path`, {} where missing; and a reader of its keys. */
function readSection(value: unknown, path: string): [JsonObject, (key: string) => unknown] {
  const section = value === undefined ? {} : readObject(value, path);
  return [section, (key) => own(section, key)];
}

function readBody(value: unknown): Body {
  const [source, get] = readSection(value, 'body');
  const mass = orDefault(get('mass'), DEFAULTS.body.mass, (v) =>
    readNumberWhere(v, 'body.mass', (x) => x > 0, 'positive'),
  );
  const inertia = orDefault(get('inertia'), DEFAULTS.body.inertia, (v) =>
    readInertia(v, 'body.inertia'),
  );
  const mesh = orDefault(get('mesh'), DEFAULTS.body.mesh, (v) => {
    if (v === null) return null;
    const text = readString(v, 'body.mesh');
    if (text === '') fail('body.mesh', 'expected a non-empty string or null');
    return text;
  });
  const body: Body = { mass, inertia, mesh };
  copyUnknownKeys(source, new Set(Object.keys(body)), body, 'body', 2);
  return body;
}

/** A symmetric (to 1e−9 relative) positive definite 3×3 matrix. */
function readInertia(value: unknown, path: string): number[][] {
  const rows = readArray(value, path);
  if (rows.length !== 3) fail(path, `expected 3 rows, got ${rows.length}`);
  const matrix = rows.map((row, i) => readNumbers(row, indexPath(path, i), 3));
  if (!isSymmetric(matrix)) fail(path, 'not symmetric');
  if (!isPositiveDefinite(matrix)) fail(path, 'not positive definite');
  return matrix;
}

function readAir(value: unknown): Air {
  const [source, get] = readSection(value, 'air');
  const air: Air = {
    density: orDefault(get('density'), DEFAULTS.air.density, (v) =>
      readNonNegative(v, 'air.density'),
    ),
    wind: orDefault(get('wind'), DEFAULTS.air.wind, (v) => readVec3(v, 'air.wind')),
    rotationalDrag: orDefault(get('rotationalDrag'), DEFAULTS.air.rotationalDrag, (v) => {
      const drag = readVec3(v, 'air.rotationalDrag');
      drag.forEach((x, i) => {
        if (x < 0) fail(indexPath('air.rotationalDrag', i), 'must be non-negative');
      });
      return drag;
    }),
  };
  copyUnknownKeys(source, new Set(Object.keys(air)), air, 'air', 2);
  return air;
}

function readInitial(value: unknown): InitialState {
  const [source, get] = readSection(value, 'initial');
  const defaults = DEFAULTS.initial;
  const vec = (key: 'position' | 'velocity' | 'angularVelocity') =>
    orDefault(get(key), defaults[key], (v) => readVec3(v, `initial.${key}`));
  const initial: InitialState = {
    position: vec('position'),
    orientation: orDefault(get('orientation'), defaults.orientation, (v) => {
      const q = normalisedOrNull(readNumbers(v, 'initial.orientation', 4) as Quat);
      if (q === null) fail('initial.orientation', 'must not be the zero quaternion');
      return q;
    }),
    velocity: vec('velocity'),
    angularVelocity: vec('angularVelocity'),
  };
  copyUnknownKeys(source, new Set(Object.keys(initial)), initial, 'initial', 2);
  return initial;
}

function readSim(value: unknown): SimSettings {
  const [source, get] = readSection(value, 'sim');
  const duration = orDefault(get('duration'), DEFAULTS.sim.duration, (v) =>
    readNumberWhere(
      v,
      'sim.duration',
      (x) => x > 0 && x <= MAX_DURATION,
      `in (0, ${MAX_DURATION}]`,
    ),
  );
  const fps = orDefault(get('fps'), DEFAULTS.sim.fps, (v) =>
    readNumberWhere(v, 'sim.fps', (x) => x > 0 && x <= MAX_FPS, `in (0, ${MAX_FPS}]`),
  );
  const dt = orDefault(get('dt'), DEFAULTS.sim.dt, (v) =>
    readNumberWhere(
      v,
      'sim.dt',
      (x) => x > 0 && x <= 1 / fps,
      `positive and at most 1/fps = ${1 / fps}`,
    ),
  );
  const ground = orDefault(get('ground'), DEFAULTS.sim.ground, (v) => readNumber(v, 'sim.ground'));
  const sim: SimSettings = { duration, dt, fps, ground };
  copyUnknownKeys(source, new Set(Object.keys(sim)), sim, 'sim', 2);
  return sim;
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

// Validation of one edit (a history entry of formats.md, or the CLI's `edit --op edit.json`):
// field, operation, selection, weights, λ and the operation's parameters, with key paths.
import { MAX_FACTOR, MIN_FACTOR } from './limits.js';
import {
  copyUnknownKeys,
  fail,
  indexPath,
  keyPath,
  own,
  readArray,
  readInteger,
  readNumber,
  readNumberWhere,
  readObject,
  readString,
  readVec3,
  setOwn,
  type JsonObject,
} from './readers.js';
import { checkParamKey, paramPath, readParamValue } from './params.js';
import type { EditOp, FieldEdit, FieldName, HistoryEntry, ParamsEntry } from './types.js';
import { normalisedOrNull } from './unit-vectors.js';

const FIELDS: readonly FieldName[] = ['force', 'torque'];
const OPS: readonly EditOp[] = ['scale', 'rotate', 'set', 'smooth', 'reset'];

/**
 * A validated copy of one edit on a design of `samples` samples, or InputError with a path
 * under `path` (`edit.factor: must be in [1e-6, 1e6]`, `history[3].indices[0]: out of
 * range 0..499`). `depth` is the nesting depth of the edit object in its document.
 * The rotation axis is normalised; parameters of other operations are kept as unknown keys.
 */
export function parseEdit(input: unknown, samples: number, path = 'edit', depth = 1): HistoryEntry {
  const source = readObject(input, path);
  if (own(source, 'op') === 'params') return parseParamsEntry(source, path, depth);
  return parseFieldEdit(source, samples, path, depth);
}

/**
 * A `params` entry (formats.md): `set`, a non-empty object of parameter key paths and their
 * values, each checked as the design's own key (`history[3].set["body.mass"]: must be …`);
 * `from`, optional, the values before, checked alike and only for keys of `set`.
 */
export function parseParamsEntry(source: JsonObject, path: string, depth: number): ParamsEntry {
  const at = (key: string): string => keyPath(path, key);
  const readValues = (value: unknown, where: string): Record<string, unknown> => {
    const object = readObject(value, where);
    const out: Record<string, unknown> = {};
    for (const key of Object.keys(object)) {
      checkParamKey(key, paramPath(where, key));
      if (object[key] === undefined) continue;
      setOwn(out, key, readParamValue(key, object[key], paramPath(where, key)));
    }
    return out;
  };
  const setValue = own(source, 'set');
  if (setValue === undefined) fail(at('set'), 'required: the parameters this entry sets');
  const set = readValues(setValue, at('set'));
  if (Object.keys(set).length === 0) fail(at('set'), 'must set at least one parameter');
  const entry: ParamsEntry = { op: 'params', set };
  const fromValue = own(source, 'from');
  if (fromValue !== undefined) {
    const from = readValues(fromValue, at('from'));
    for (const key of Object.keys(from)) {
      if (!Object.hasOwn(set, key)) fail(paramPath(at('from'), key), 'not set by this entry');
    }
    entry.from = from;
  }
  copyUnknownKeys(source, new Set(Object.keys(entry)), entry, path, depth);
  return entry;
}

function parseFieldEdit(
  source: JsonObject,
  samples: number,
  path: string,
  depth: number,
): FieldEdit {
  const at = (key: string): string => keyPath(path, key);
  const required = (key: string, detail: string): unknown => {
    const value = own(source, key);
    if (value === undefined) fail(at(key), detail);
    return value;
  };

  const fieldName = readString(required('field', 'required: "force" or "torque"'), at('field'));
  if (!(FIELDS as readonly string[]).includes(fieldName)) {
    fail(at('field'), `unknown field "${fieldName}" (expected "force" or "torque")`);
  }
  const field = fieldName as FieldName;

  const opName = readString(required('op', `required: one of ${OPS.join(', ')}`), at('op'));
  if (!(OPS as readonly string[]).includes(opName)) {
    fail(at('op'), `unknown operation "${opName}" (expected ${OPS.join(', ')} or params)`);
  }
  const op = opName as EditOp;

  const indices = readIndices(
    required('indices', 'required: the selected sample indices'),
    at('indices'),
    samples,
  );
  const entry: FieldEdit = { field, op, indices };

  const weights = own(source, 'weights');
  if (weights !== undefined) entry.weights = readWeights(weights, at('weights'), indices.length);

  const lambda = own(source, 'lambda');
  if (lambda !== undefined) {
    entry.lambda = readParamValue('lambda', lambda, at('lambda')) as number;
  }

  const param = (key: string): unknown => required(key, `required by "${op}"`);
  switch (op) {
    case 'scale':
      entry.factor = readNumberWhere(
        param('factor'),
        at('factor'),
        (x) => x >= MIN_FACTOR && x <= MAX_FACTOR,
        'in [1e-6, 1e6]',
      );
      break;
    case 'rotate': {
      const axis = normalisedOrNull(readVec3(param('axis'), at('axis')));
      if (axis === null) fail(at('axis'), 'must not be the zero vector');
      entry.axis = axis;
      entry.angle = readNumber(param('angle'), at('angle'));
      break;
    }
    case 'set':
      entry.vector = readVec3(param('vector'), at('vector'));
      break;
    case 'smooth':
      entry.strength = readNumberWhere(
        param('strength'),
        at('strength'),
        (x) => x >= 0 && x <= 1,
        'in [0, 1]',
      );
      break;
    case 'reset':
      break;
  }

  // Everything not read above (including another operation's parameters) is kept as written.
  copyUnknownKeys(source, new Set(Object.keys(entry)), entry, path, depth);
  return entry;
}

/** A non-empty array of distinct integer sample indices in 0 … samples−1. */
function readIndices(value: unknown, path: string, samples: number): number[] {
  const array = readArray(value, path);
  if (array.length === 0) fail(path, 'must not be empty (select at least one sample)');
  const seen = new Set<number>();
  return array.map((item, i) => {
    const index = readInteger(item, indexPath(path, i), 0, samples - 1);
    if (seen.has(index)) fail(indexPath(path, i), `duplicate index ${index}`);
    seen.add(index);
    return index;
  });
}

/** One weight per index, each in (0, 1]. */
function readWeights(value: unknown, path: string, count: number): number[] {
  const array = readArray(value, path);
  if (array.length !== count) {
    fail(path, `expected ${count} numbers (one per index), got ${array.length}`);
  }
  return array.map((item, i) =>
    readNumberWhere(item, indexPath(path, i), (w) => w > 0 && w <= 1, 'in (0, 1]'),
  );
}

// Readers of untrusted JSON values (a parsed file, a decoded link, a JS object): each checks
// one value's type, finiteness, length or range and throws InputError naming its key path.
import { InputError } from './errors.js';
import { MAX_NESTING } from './limits.js';
import type { Vec3 } from './types.js';

/** A JSON object as read: any keys, values still unchecked. */
export type JsonObject = Record<string, unknown>;

export function fail(path: string, detail: string): never {
  throw InputError.at(path, detail);
}

/** `body` + `mass` → `body.mass`; '' + `degree` → `degree`. */
export function keyPath(path: string, key: string): string {
  return path === '' ? key : `${path}.${key}`;
}

/** `history` + 3 → `history[3]`. */
export function indexPath(path: string, index: number): string {
  return `${path}[${index}]`;
}

export function isJsonObject(value: unknown): value is JsonObject {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The kind of a value as a message names it: `a string`, `an array`, `null`. */
export function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  switch (typeof value) {
    case 'object':
      return 'an object';
    case 'undefined':
      return 'nothing';
    case 'string':
    case 'number':
    case 'boolean':
    case 'bigint':
    case 'symbol':
    case 'function':
      return `a ${typeof value}`;
  }
  return 'an unknown value';
}

/** The own value of `key` (inherited properties such as `constructor` are not keys). */
export function own(object: JsonObject, key: string): unknown {
  return Object.hasOwn(object, key) ? object[key] : undefined;
}

/** Defines `key` as an own data property, safe for keys such as `__proto__`. */
export function setOwn(object: JsonObject, key: string, value: unknown): void {
  Object.defineProperty(object, key, {
    value,
    enumerable: true,
    writable: true,
    configurable: true,
  });
}

export function readObject(value: unknown, path: string): JsonObject {
  if (!isJsonObject(value)) fail(path, `expected an object, got ${describe(value)}`);
  return value;
}

export function readArray(value: unknown, path: string): unknown[] {
  if (!Array.isArray(value)) fail(path, `expected an array, got ${describe(value)}`);
  return value;
}

export function readString(value: unknown, path: string): string {
  if (typeof value !== 'string') fail(path, `expected a string, got ${describe(value)}`);
  return value;
}

/** A finite number (strings such as "NaN" are the wrong type). */
export function readNumber(value: unknown, path: string): number {
  if (typeof value !== 'number') fail(path, `expected a number, got ${describe(value)}`);
  if (!Number.isFinite(value)) fail(path, 'not a finite number');
  return value;
}

/** A finite number accepted by `inRange`; otherwise `must be <range>`. */
export function readNumberWhere(
  value: unknown,
  path: string,
  inRange: (n: number) => boolean,
  range: string,
): number {
  const n = readNumber(value, path);
  if (!inRange(n)) fail(path, `must be ${range}`);
  return n;
}

/** An integer in min..max. */
export function readInteger(value: unknown, path: string, min: number, max: number): number {
  const n = readNumber(value, path);
  if (!Number.isInteger(n)) fail(path, `expected an integer, got ${n}`);
  if (n < min || n > max) fail(path, `out of range ${min}..${max}`);
  return n;
}

/** An array of exactly `length` finite numbers. */
export function readNumbers(value: unknown, path: string, length: number): number[] {
  const array = readArray(value, path);
  if (array.length !== length) fail(path, `expected ${length} numbers, got ${array.length}`);
  return array.map((item, i) => readNumber(item, indexPath(path, i)));
}

export function readVec3(value: unknown, path: string): Vec3 {
  return readNumbers(value, path, 3) as Vec3;
}

/** K rows of [x, y, z]: a coefficient field of the given degree. */
export function readCoefficientRows(value: unknown, path: string, degree: number): number[][] {
  const rows = readArray(value, path);
  const expected = (degree + 1) * (degree + 1);
  if (rows.length !== expected) {
    fail(path, `expected ${expected} rows (degree ${degree}), got ${rows.length}`);
  }
  return rows.map((row, k) => readNumbers(row, indexPath(path, k), 3));
}

/**
 * A deep copy of a value this version does not interpret, checked to be JSON (null, boolean,
 * string, finite number, array, object) and at most MAX_NESTING deep, so that it writes back
 * unchanged. Keys whose value is `undefined` are dropped, as JSON.stringify would.
 */
export function copyJsonValue(value: unknown, path: string, depth: number): unknown {
  if (value === null || typeof value === 'boolean' || typeof value === 'string') return value;
  if (typeof value === 'number') return readNumber(value, path);
  if (typeof value !== 'object') fail(path, `not a JSON value (${describe(value)})`);
  if (depth > MAX_NESTING) fail(path, `nested more than ${MAX_NESTING} levels deep`);
  if (Array.isArray(value)) {
    return value.map((item, i) => copyJsonValue(item, indexPath(path, i), depth + 1));
  }
  const copy: JsonObject = {};
  copyUnknownKeys(value as JsonObject, new Set(), copy, path, depth);
  return copy;
}

/**
 * Copies the keys of `source` not in `known` into `target` (after its known keys), so that
 * unknown keys survive a load and a save. `depth` is the nesting depth of `source`.
 */
export function copyUnknownKeys(
  source: JsonObject,
  known: ReadonlySet<string>,
  target: JsonObject,
  path: string,
  depth: number,
): void {
  for (const key of Object.keys(source)) {
    if (known.has(key)) continue;
    const value = source[key];
    if (value === undefined) continue;
    setOwn(target, key, copyJsonValue(value, keyPath(path, key), depth + 1));
  }
}

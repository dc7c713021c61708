// The values of the simulation block's fields (sim-layout.ts) as a design holds them: read
// from untrusted input with the table's check and range, got and put by key path, and
// flattened into the packed block. The one reader of every simulation key: parseDesign, the
// `params` history entries and the CLI all go through readLayoutValue.
import { isPositiveDefinite, isSymmetric, symmetricEigenvalues } from './inertia.js';
import { INERTIA_PIVOT_TOLERANCE } from './limits.js';
import { fail, indexPath, isJsonObject, readArray, readNumber, readNumbers } from './readers.js';
import type { LayoutField } from './sim-layout.js';
import { numberText, rangeText, SIM_FIELDS, SIM_OFFSETS, SIM_PARAM_COUNT } from './sim-layout.js';
import type { Design } from './types.js';
import { normalisedOrNull } from './unit-vectors.js';

/** A field's value in a design: a number, a vector, a 3×3 tensor as rows, or a word of a
 *  field with choices (sim.contact). */
export type LayoutValue = number | number[] | number[][] | string;

/** Whether a field is a 3×3 tensor (held as 3 rows of 3). */
export function isTensor(f: LayoutField): boolean {
  return f.check === 'spd' || f.check === 'psd';
}

/** A refusal that says what the field allows, in the core's words (param_checks.cpp). */
function refuse(path: string, what: string, f: LayoutField): never {
  fail(path, `${what}, must be ${rangeText(f)}`);
}

function outOfRange(path: string, shown: string, f: LayoutField): never {
  refuse(path, `${shown} is out of range`, f);
}

/** A number of a field: a non-finite one refused with the field's range. */
function fieldNumber(f: LayoutField, value: unknown, path: string): number {
  if (typeof value === 'number' && !Number.isFinite(value)) {
    refuse(path, 'not a finite number', f);
  }
  return readNumber(value, path);
}

/** `length` numbers of a field (readNumbers, each through fieldNumber). */
function fieldNumbers(f: LayoutField, value: unknown, path: string, length: number): number[] {
  if (Array.isArray(value)) value.forEach((x, i) => fieldNumber(f, x, indexPath(path, i)));
  return readNumbers(value, path, length);
}

function inRange(x: number, f: LayoutField): boolean {
  return (f.minInclusive ? x >= f.min : x > f.min) && x <= f.max;
}

/** `[1, 2, 3]` as a message shows a vector. */
function shownVector(v: readonly number[]): string {
  return `[${v.map(numberText).join(', ')}]`;
}

/**
 * A field's value read from untrusted input and checked against the table (sim-layout.ts):
 * a copy, in the design's shape; a quaternion normalised. InputError names `path` (or one
 * component of it) and the allowed range.
 */
export function readLayoutValue(f: LayoutField, value: unknown, path: string): LayoutValue {
  if (f.choices) return readChoice(f.choices, value, path);
  if (isTensor(f)) return readTensor(f, value, path);
  if (f.check === 'panels') return readPanels(f, value, path);
  if (f.length === 1) {
    const x = fieldNumber(f, value, path);
    if (f.check === 'integer' && !Number.isInteger(x)) {
      refuse(path, `${numberText(x)} is not an integer`, f);
    }
    if (!inRange(x, f)) outOfRange(path, numberText(x), f);
    return x;
  }
  const v = fieldNumbers(f, value, path, f.length);
  switch (f.check) {
    case 'vector':
      v.forEach((x, i) => {
        if (!inRange(x, f)) outOfRange(indexPath(path, i), numberText(x), f);
      });
      return v;
    case 'norm': {
      const length = Math.hypot(...v);
      if (!inRange(length, f)) {
        outOfRange(path, `${shownVector(v)} (length ${numberText(length)})`, f);
      }
      return v;
    }
    case 'quaternion': {
      const q = normalisedOrNull(v);
      if (q === null) refuse(path, `${shownVector(v)} is the zero quaternion`, f);
      return q;
    }
    case 'band': {
      const [lo, hi] = v;
      if (!(lo > 0 && lo < hi && hi <= f.max)) outOfRange(path, shownVector(v), f);
      return v;
    }
    default:
      fail(path, `field check ${f.check} of length ${f.length} is not readable`);
  }
}

/** One of a field's words ("stop" or "settle"). */
function readChoice(choices: readonly string[], value: unknown, path: string): string {
  if (typeof value !== 'string' || !choices.includes(value)) {
    const words = choices.map((c) => `"${c}"`).join(' or ');
    fail(path, `expected ${words}, got ${JSON.stringify(value) ?? String(value)}`);
  }
  return value;
}

/** Rows of 6 numbers (a panel's position and area vector), at most length / 6 of them. */
function readPanels(f: LayoutField, value: unknown, path: string): number[][] {
  const rows = readArray(value, path);
  const most = f.length / 6;
  if (rows.length > most) fail(path, `${rows.length} panels, at most ${most}`);
  return rows.map((row, i) => {
    const v = fieldNumbers(f, row, indexPath(path, i), 6);
    v.forEach((x, j) => {
      if (!inRange(x, f)) outOfRange(indexPath(indexPath(path, i), j), numberText(x), f);
    });
    return v;
  });
}

/** A symmetric 3×3 tensor whose principal values the table bounds. */
function readTensor(f: LayoutField, value: unknown, path: string): number[][] {
  const rows = readArray(value, path);
  if (rows.length !== 3) fail(path, `expected 3 rows, got ${rows.length}`);
  const m = rows.map((row, i) => fieldNumbers(f, row, indexPath(path, i), 3));
  if (!isSymmetric(m)) refuse(path, 'not symmetric', f);
  const eig = symmetricEigenvalues(m);
  const largest = Math.max(Math.abs(eig[0]), Math.abs(eig[2]));
  if (f.check === 'spd') {
    if (!isPositiveDefinite(m)) refuse(path, 'not positive definite', f);
  } else if (eig[0] < -INERTIA_PIVOT_TOLERANCE * largest) {
    refuse(path, `not positive semi-definite (principal value ${numberText(eig[0])})`, f);
  }
  for (const x of eig) {
    const clamped = f.check === 'psd' ? Math.max(0, x) : x;
    if (!inRange(clamped, f)) outOfRange(path, `principal value ${numberText(x)}`, f);
  }
  return m;
}

/** The object holding a key path's last part, and that part: `air.gust.seed` → gust, seed. */
function holder(design: object, key: string): [Record<string, unknown>, string] {
  const parts = key.split('.');
  let at = design as Record<string, unknown>;
  for (const part of parts.slice(0, -1)) {
    const next = at[part];
    if (!isJsonObject(next)) throw new Error(`design has no object at ${part} of ${key}`);
    at = next;
  }
  return [at, parts[parts.length - 1]];
}

/** The value at a dotted key path of a design (not copied). */
export function valueAt(design: object, key: string): unknown {
  const [at, last] = holder(design, key);
  return at[last];
}

/** Sets the value at a dotted key path of a design (its sections must exist). */
export function putValueAt(design: object, key: string, value: unknown): void {
  const [at, last] = holder(design, key);
  at[last] = value;
}

/** A field's numbers in the block's order (tensors row by row). */
export function flatValue(f: LayoutField, value: LayoutValue): number[] {
  if (typeof value === 'string') {
    const index = f.choices?.indexOf(value) ?? -1;
    if (index < 0) throw new Error(`${f.key}: "${value}" is not one of its words`);
    return [index];
  }
  if (typeof value === 'number') return [value];
  if (f.check === 'panels') {
    const flat = (value as number[][]).flat();
    return flat.concat(new Array<number>(f.length - flat.length).fill(0));
  }
  return isTensor(f) ? (value as number[][]).flat() : [...(value as number[])];
}

/** The packed simulation block of a design: every field of SIM_FIELDS at its offset. */
export function packSimulation(design: Design): Float64Array {
  const block = new Float64Array(SIM_PARAM_COUNT);
  for (const f of SIM_FIELDS) {
    const values = flatValue(f, valueAt(design, f.key) as LayoutValue);
    if (values.length !== f.length) {
      throw new Error(`${f.key}: ${values.length} numbers where the layout has ${f.length}`);
    }
    block.set(values, SIM_OFFSETS[f.key]);
  }
  return block;
}

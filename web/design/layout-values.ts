// The values of the simulation block's fields (sim-layout.ts) as a design holds them: read
// from untrusted input with the table's check and range, got and put by key path, and
// flattened into the packed block. The one reader of every simulation key: parseDesign, the
// `params` history entries and the CLI all go through readLayoutValue.
import { isPositiveDefinite, isSymmetric, symmetricEigenvalues } from './inertia.js';
import { INERTIA_PIVOT_TOLERANCE } from './limits.js';
import { fail, indexPath, isJsonObject, readArray, readNumber, readNumbers } from './readers.js';
import type { LayoutField } from './sim-layout.js';
import { rangeText, SIM_FIELDS, SIM_OFFSETS, SIM_PARAM_COUNT } from './sim-layout.js';
import type { Design } from './types.js';
import { normalisedOrNull } from './unit-vectors.js';

/** A field's value in a design: a number, a vector, or a 3×3 tensor as rows. */
export type LayoutValue = number | number[] | number[][];

/** Whether a field is a 3×3 tensor (held as 3 rows of 3). */
export function isTensor(f: LayoutField): boolean {
  return f.check === 'spd' || f.check === 'psd';
}

function outOfRange(path: string, shown: string, f: LayoutField): never {
  fail(path, `${shown} is out of range, must be ${rangeText(f)}`);
}

function inRange(x: number, f: LayoutField): boolean {
  return (f.minInclusive ? x >= f.min : x > f.min) && x <= f.max;
}

/** `[1, 2, 3]` as a message shows a vector. */
function shownVector(v: readonly number[]): string {
  return `[${v.join(', ')}]`;
}

/**
 * A field's value read from untrusted input and checked against the table (sim-layout.ts):
 * a copy, in the design's shape; a quaternion normalised. InputError names `path` (or one
 * component of it) and the allowed range.
 */
export function readLayoutValue(f: LayoutField, value: unknown, path: string): LayoutValue {
  if (isTensor(f)) return readTensor(f, value, path);
  if (f.length === 1) {
    const x = readNumber(value, path);
    if (f.check === 'integer' && !Number.isInteger(x)) {
      fail(path, `${x} is not an integer, must be ${rangeText(f)}`);
    }
    if (!inRange(x, f)) outOfRange(path, String(x), f);
    return x;
  }
  const v = readNumbers(value, path, f.length);
  switch (f.check) {
    case 'vector':
      v.forEach((x, i) => {
        if (!inRange(x, f)) outOfRange(indexPath(path, i), String(x), f);
      });
      return v;
    case 'norm': {
      const length = Math.hypot(...v);
      if (!inRange(length, f)) outOfRange(path, `${shownVector(v)} (length ${length})`, f);
      return v;
    }
    case 'quaternion': {
      const q = normalisedOrNull(v);
      if (q === null) fail(path, 'must not be the zero quaternion');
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

/** A symmetric 3×3 tensor whose principal values the table bounds. */
function readTensor(f: LayoutField, value: unknown, path: string): number[][] {
  const rows = readArray(value, path);
  if (rows.length !== 3) fail(path, `expected 3 rows, got ${rows.length}`);
  const m = rows.map((row, i) => readNumbers(row, indexPath(path, i), 3));
  if (!isSymmetric(m)) fail(path, 'not symmetric');
  const eig = symmetricEigenvalues(m);
  const largest = Math.max(Math.abs(eig[0]), Math.abs(eig[2]));
  if (f.check === 'spd') {
    if (!isPositiveDefinite(m)) fail(path, 'not positive definite');
  } else if (eig[0] < -INERTIA_PIVOT_TOLERANCE * largest) {
    fail(path, `not positive semi-definite (principal value ${eig[0]})`);
  }
  for (const x of eig) {
    const clamped = f.check === 'psd' ? Math.max(0, x) : x;
    if (!inRange(clamped, f)) outOfRange(path, `principal value ${x}`, f);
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
  if (typeof value === 'number') return [value];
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

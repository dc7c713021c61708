// The parameters panel's view of the mesh-estimated terms (model.md "Beyond OmniAD"): added
// mass on/off and its scale, rotational lift's scale, rotational drag's scale. The design
// stores only the values (`body.addedMass.*`, `air.rotationalLift`, `air.rotationalDrag`);
// "on/off and ×scale" are read from them against **the estimate**, the values the design had
// at the origin of its history (what the preset or the imported mesh wrote: the value at
// scale 1). The history carries the origin (every params entry's `from` holds the values
// before it), so the estimate survives undo, links, autosave and reloads without a key of
// its own: before the first entry that sets a key, the key had its origin value. A term that
// was zero at the origin takes the first non-zero value its history holds (a hand-written
// design that switched it on). A change is one params entry: scale × estimate, zeros when off.
import { layoutField } from './sim-layout.js';
import type { HistoryEntry, ParamsEntry } from './types.js';
import { isParamsEntry } from './types.js';

export type TermName = 'addedMass' | 'rotationalLift' | 'rotationalDrag';

export interface Term {
  name: TermName;
  /** As the panel and the history list say it. */
  label: string;
  /** The design keys scaled together (one factor). */
  keys: readonly string[];
  /** Whether the panel offers on/off (the others: scale 0 is off). */
  toggle: boolean;
}

export const TERMS: Readonly<Record<TermName, Term>> = {
  addedMass: {
    name: 'addedMass',
    label: 'added mass',
    keys: ['body.addedMass.translational', 'body.addedMass.rotational'],
    toggle: true,
  },
  rotationalLift: {
    name: 'rotationalLift',
    label: 'rotational lift',
    keys: ['air.rotationalLift'],
    toggle: false,
  },
  rotationalDrag: {
    name: 'rotationalDrag',
    label: 'rotational drag',
    keys: ['air.rotationalDrag'],
    toggle: false,
  },
};

/** One number list per key of a term (tensors row by row). */
export type TermValues = number[][];

/** A key's value flattened (a tensor's rows, a vector), or null where it is not numbers. */
function flatNumbers(value: unknown): number[] | null {
  const flat = Array.isArray(value) ? (value as unknown[]).flat() : [value];
  return flat.every((x) => typeof x === 'number') ? (flat as number[]) : null;
}

/** The term's values from a reader of key values (a design, a view, a params entry's `set`). */
export function termValues(term: Term, read: (key: string) => unknown): TermValues {
  return term.keys.map((key) => flatNumbers(read(key)) ?? []);
}

const isZero = (values: TermValues) => values.every((v) => v.every((x) => x === 0));

/**
 * The estimate: each key's value at the history's origin (the `from` of the first entry that
 * sets it, else, set by no entry, its value now); where that is zero for the whole term, the
 * first non-zero value of the term an entry came from or set.
 */
export function termEstimate(
  term: Term,
  entries: readonly HistoryEntry[],
  current: TermValues,
): TermValues {
  const params = entries.filter(isParamsEntry);
  const origin = term.keys.map((key, k) => {
    const first = params.find((e) => Object.hasOwn(e.set, key));
    if (!first) return current[k] ?? [];
    return flatNumbers(first.from?.[key] ?? first.set[key]) ?? [];
  });
  if (!isZero(origin)) return origin;
  for (const e of params) {
    for (const source of [e.from, e.set]) {
      if (!source || !term.keys.some((key) => Object.hasOwn(source, key))) continue;
      const values = term.keys.map((key, k) =>
        Object.hasOwn(source, key) ? (flatNumbers(source[key]) ?? []) : origin[k],
      );
      if (!isZero(values)) return values;
    }
  }
  return origin;
}

/**
 * The factor of `values` over `estimate` (keys `only`, by index, where given), or null where
 * they are not a multiple of it (a hand-edited value) or the estimate is zero.
 */
export function termScale(
  values: TermValues,
  estimate: TermValues,
  only?: readonly number[],
): number | null {
  const ks = only ?? values.map((_, k) => k);
  let ve = 0;
  let ee = 0;
  let largest = 0;
  for (const k of ks) {
    const v = values[k] ?? [];
    const e = estimate[k] ?? [];
    if (v.length !== e.length) return null;
    for (let i = 0; i < e.length; i++) {
      ve += v[i] * e[i];
      ee += e[i] * e[i];
      largest = Math.max(largest, Math.abs(e[i]));
    }
  }
  if (!(ee > 0)) return null;
  const s = ve / ee;
  for (const k of ks) {
    const v = values[k];
    const e = estimate[k];
    for (let i = 0; i < e.length; i++) {
      if (Math.abs(v[i] - s * e[i]) > 1e-9 * largest * Math.max(1, Math.abs(s))) return null;
    }
  }
  return s;
}

/** A params entry's `set` for scale × estimate (scale 0: off), tensors as 3 rows. */
export function scaledSet(
  term: Term,
  estimate: TermValues,
  scale: number,
): Record<string, unknown> {
  const set: Record<string, unknown> = {};
  term.keys.forEach((key, k) => {
    const flat = (estimate[k] ?? []).map((x) => (scale === 0 ? 0 : scale * x));
    set[key] =
      layoutField(key)?.check === 'psd' ? [0, 3, 6].map((i) => flat.slice(i, i + 3)) : flat;
  });
  return set;
}

/**
 * The scale an off term is turned on with: the one it had before the last entry (before the
 * cursor) that changed it, where that was a multiple of the estimate; else 1.
 */
export function restoreScale(
  term: Term,
  entries: readonly HistoryEntry[],
  cursor: number,
  estimate: TermValues,
  current: TermValues,
): number {
  for (let i = Math.min(cursor, entries.length) - 1; i >= 0; i--) {
    const e = entries[i];
    if (!isParamsEntry(e) || !term.keys.some((key) => Object.hasOwn(e.set, key))) continue;
    const before = term.keys.map((key, k) => flatNumbers(e.from?.[key]) ?? current[k]);
    const s = termScale(before, estimate);
    return s !== null && s > 0 ? s : 1;
  }
  return 1;
}

/** Largest principal value of a symmetric 3×3 (row by row), closed form (Smith 1961). */
export function largestEigenvalue(m: readonly number[]): number {
  const [a, b, c, , d, e, , , f] = m;
  const p1 = b * b + c * c + e * e;
  const q = (a + d + f) / 3;
  if (p1 === 0) return Math.max(a, d, f);
  const p2 = (a - q) ** 2 + (d - q) ** 2 + (f - q) ** 2 + 2 * p1;
  const p = Math.sqrt(p2 / 6);
  const bm = [a - q, b, c, b, d - q, e, c, e, f - q].map((x) => x / p);
  const det =
    bm[0] * (bm[4] * bm[8] - bm[5] * bm[7]) -
    bm[1] * (bm[3] * bm[8] - bm[5] * bm[6]) +
    bm[2] * (bm[3] * bm[7] - bm[4] * bm[6]);
  const r = Math.max(-1, Math.min(1, det / 2));
  return q + 2 * p * Math.cos(Math.acos(r) / 3);
}

/**
 * The largest scale the limits table allows for this estimate (SIM_FIELDS: each component or
 * principal value at most the field's max), Infinity for a zero estimate.
 */
export function maxScale(term: Term, estimate: TermValues): number {
  let best = Infinity;
  term.keys.forEach((key, k) => {
    const f = layoutField(key);
    const e = estimate[k] ?? [];
    if (!f || e.length === 0) return;
    const size = f.check === 'psd' ? largestEigenvalue(e) : Math.max(...e.map(Math.abs));
    if (size > 0) best = Math.min(best, f.max / size);
  });
  return best;
}

/** Every term's estimate along a history, from its entries alone (for the history list). */
export function termEstimates(entries: readonly HistoryEntry[]): Record<TermName, TermValues> {
  const out = {} as Record<TermName, TermValues>;
  for (const term of Object.values(TERMS)) {
    out[term.name] = termEstimate(
      term,
      entries,
      term.keys.map(() => []),
    );
  }
  return out;
}

/** A scale as the panel and the history list show it: "×1.5". */
export function scaleText(s: number): string {
  return `×${+s.toPrecision(3)}`;
}

/**
 * A params entry's change of a term in the panel's words ("added mass on → off", "rotational
 * lift ×1 → ×1.5"), or null where the entry does not set it or its values are not multiples
 * of the estimate (the history list then says the values).
 */
export function describeTermChange(
  term: Term,
  entry: ParamsEntry,
  estimate: TermValues | undefined,
): string | null {
  if (!estimate) return null;
  const ks = term.keys.flatMap((key, k) => (Object.hasOwn(entry.set, key) ? [k] : []));
  if (ks.length === 0 || !entry.from) return null;
  const read = (source: Record<string, unknown>) =>
    term.keys.map((key) => flatNumbers(source[key]) ?? []);
  const from = termScale(read(entry.from), estimate, ks);
  const to = termScale(read(entry.set), estimate, ks);
  if (from === null || to === null) return null;
  const state = (s: number) => (term.toggle ? (s === 0 ? 'off' : 'on') : scaleText(s));
  if (term.toggle && (from === 0 || to === 0)) {
    const on = (s: number) => (s === 1 || s === 0 ? state(s) : `on ${scaleText(s)}`);
    return `${term.label} ${on(from)} → ${on(to)}`;
  }
  return `${term.label} ${scaleText(from)} → ${scaleText(to)}`;
}

// The parameters panel's on/off and ×scale over the mesh-estimated terms
// (web/design/term-scales.ts) and the history list's words for them: the estimate is the
// origin's value, kept by the history's `from` values, so off → on gives it back after undo,
// a link or a reload; out-of-table scales are bounded by SIM_FIELDS.
import { describe, expect, it } from 'vitest';
import { describeEntry } from '../../web/design/history-text.js';
import { makeParamsEntry } from '../../web/design/params.js';
import type { ParamState } from '../../web/design/params.js';
import {
  largestEigenvalue,
  maxScale,
  restoreScale,
  scaledSet,
  termEstimate,
  termEstimates,
  termScale,
  termValues,
  TERMS,
} from '../../web/design/term-scales.js';
import type { HistoryEntry, ParamsEntry } from '../../web/design/types.js';

const A = [
  [0.01, 0.001, 0],
  [0.001, 0.2, 0],
  [0, 0, 0.02],
];
const B = [
  [2e-5, 0, 0],
  [0, 1e-6, 0],
  [0, 0, 3e-5],
];
const LIFT = [0.004, 0, 0.002];
const am = TERMS.addedMass;

/** A state of the term keys only (what the tests need of a design's parameters). */
function state(over: Record<string, unknown> = {}): ParamState {
  return {
    'body.addedMass.translational': A,
    'body.addedMass.rotational': B,
    'air.rotationalLift': LIFT,
    'air.rotationalDrag': [1e-6, 2e-6, 1e-6],
    'air.gust.intensity': [0, 0],
    'air.gust.band': [0.05, 2],
    'sim.duration': 10,
    'sim.fps': 60,
    'sim.dt': 0.001,
    ...over,
  } as ParamState;
}

/** Entries made one after the other from `start`, as the document makes them. */
function history(start: ParamState, sets: Record<string, unknown>[]): ParamsEntry[] {
  let s: Record<string, unknown> = { ...start };
  return sets.map((set) => {
    const entry = makeParamsEntry(s as ParamState, set)!;
    s = { ...s, ...entry.set };
    return entry;
  });
}

const read = (s: Record<string, unknown>) => (key: string) => s[key];

describe('term scales', () => {
  it('reads the origin as scale 1 and writes scale × estimate, zeros when off', () => {
    const values = termValues(am, read(state()));
    expect(termScale(values, values)).toBe(1);
    const set = scaledSet(am, values, 1.5);
    expect(set['body.addedMass.translational']).toEqual(A.map((r) => r.map((x) => 1.5 * x)));
    expect(termScale(termValues(am, read(set)), values)).toBeCloseTo(1.5, 12);
    const off = scaledSet(am, values, 0);
    expect(off['body.addedMass.rotational']).toEqual([
      [0, 0, 0],
      [0, 0, 0],
      [0, 0, 0],
    ]);
    expect(termScale(termValues(am, read(off)), values)).toBe(0);
  });

  it('says "custom" (null) for a value that is not a multiple of the estimate', () => {
    const estimate = termValues(am, read(state()));
    const bent = termValues(am, read(state({ 'body.addedMass.rotational': A })));
    expect(termScale(bent, estimate)).toBeNull();
    expect(
      termScale(
        estimate,
        termValues(am, () => [
          [0, 0, 0],
          [0, 0, 0],
          [0, 0, 0],
        ]),
      ),
    ).toBeNull();
  });

  it('keeps the estimate through off, on, undo: from the history’s `from` values', () => {
    const start = state();
    const estimate0 = termValues(am, read(start));
    const entries = history(start, [scaledSet(am, estimate0, 1.5), scaledSet(am, estimate0, 0)]);
    // At the end (off), the estimate is still the origin's, and on restores ×1.5.
    const now = termValues(am, read({ ...start, ...entries[0].set, ...entries[1].set }));
    const estimate = termEstimate(am, entries, now);
    expect(estimate).toEqual(estimate0);
    expect(termScale(now, estimate)).toBe(0);
    expect(restoreScale(am, entries, 2, estimate, now)).toBeCloseTo(1.5, 12);
    // Undone back to the origin (cursor 0): the same estimate, scale 1.
    expect(termEstimate(am, entries, estimate0)).toEqual(estimate0);
    expect(restoreScale(am, entries, 0, estimate, estimate0)).toBe(1);
    // Off straight from the origin: on gives scale 1.
    const offOnly = history(start, [scaledSet(am, estimate0, 0)]);
    expect(restoreScale(am, offOnly, 1, estimate0, now)).toBe(1);
  });

  it('takes the first non-zero value where the origin has none', () => {
    const zero = state({ 'air.rotationalLift': [0, 0, 0] });
    const entries = history(zero, [{ 'air.rotationalLift': [0.01, 0, 0] }]);
    const lift = TERMS.rotationalLift;
    expect(termEstimate(lift, entries, [[0.01, 0, 0]])).toEqual([[0.01, 0, 0]]);
    expect(termEstimate(lift, [], [[0, 0, 0]])).toEqual([[0, 0, 0]]);
  });

  it('bounds the scale by the table: each component, or the largest principal value', () => {
    expect(largestEigenvalue([2, 0, 0, 0, 5, 0, 0, 0, 1])).toBe(5);
    expect(largestEigenvalue([2, 1, 0, 1, 2, 0, 0, 0, 1])).toBeCloseTo(3, 12);
    expect(maxScale(TERMS.rotationalLift, [LIFT])).toBeCloseTo(1000 / 0.004, 6);
    const estimate = termValues(am, read(state()));
    const lmax = largestEigenvalue(A.flat());
    expect(maxScale(am, estimate)).toBeCloseTo(1000 / lmax, 6);
    expect(maxScale(TERMS.rotationalLift, [[0, 0, 0]])).toBe(Infinity);
  });

  it('lists the changes in the panel’s words', () => {
    const start = state();
    const estimate0 = termValues(am, read(start));
    const lift0 = [LIFT];
    const entries: HistoryEntry[] = history(start, [
      scaledSet(am, estimate0, 0),
      scaledSet(am, estimate0, 1),
      scaledSet(am, estimate0, 1.5),
      scaledSet(TERMS.rotationalLift, lift0, 1.5),
      scaledSet(TERMS.rotationalDrag, [[1e-6, 2e-6, 1e-6]], 0.5),
      { 'air.gust.intensity': [0.8, 0] },
      { 'air.gust.band': [0.05, 3] },
    ]);
    const estimates = termEstimates(entries);
    expect(entries.map((e) => describeEntry(e, 0, estimates))).toEqual([
      'added mass on → off',
      'added mass off → on',
      'added mass ×1 → ×1.5',
      'rotational lift ×1 → ×1.5',
      'rotational drag ×1 → ×0.5',
      'gust intensity σh 0 → 0.8 m/s',
      'gust band high 2 → 3 Hz',
    ]);
    // Without the estimates (or for a hand-written tensor) the values are said as before.
    expect(describeEntry(entries[3])).toBe(
      'rotational lift (0.004, 0, 0.002) → (0.006, 0, 0.003) m³',
    );
    expect(describeEntry(entries[0])).toBe('added mass changed; added inertia changed');
  });
});

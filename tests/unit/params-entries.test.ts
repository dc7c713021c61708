// `params` history entries (formats.md "Every change is a history entry") without the core:
// each bad entry refused with its key path, the parameters along a history, the history
// list's words, and links and design files that carry them.
import { describe, expect, it } from 'vitest';

import { defaultDesign } from '../../web/design/defaults.js';
import { InputError } from '../../web/design/errors.js';
import { describeEntry } from '../../web/design/history-text.js';
import { putValueAt } from '../../web/design/layout-values.js';
import { makeParamsEntry, paramsOf, paramStates } from '../../web/design/params.js';
import { designToJson } from '../../web/design/serialize.js';
import type { Design, HistoryEntry, ParamsEntry } from '../../web/design/types.js';
import { parseDesign, parseDesignText, parseEdit } from '../../web/design/validate.js';
import { decodeLink, encodeLink } from '../../web/share/link.js';
import { refusal } from '../support/input-error.js';
import { diag } from '../support/matrix.js';

/** A small design with a history of one field edit and the given entry at index 1. */
function withEntry(entry: unknown): unknown {
  const design = JSON.parse(JSON.stringify(defaultDesign(1, 12))) as Record<string, unknown>;
  design.history = [{ field: 'force', op: 'scale', indices: [1, 2], factor: 1.5 }, entry];
  return design;
}

/** withEntry, the design's own keys set to the values its params entry sets last. */
function consistent(entry: { set: Record<string, unknown> } & Record<string, unknown>): unknown {
  const design = withEntry(entry) as Design;
  for (const [key, value] of Object.entries(entry.set)) putValueAt(design, key, value);
  return design;
}

/** The InputError parseDesign refuses `input` with. */
const designRefusal = (input: unknown): InputError => refusal(() => parseDesign(input));

describe('a params entry in a design', () => {
  const bad: [string, unknown, string, string][] = [
    [
      'unknown key',
      { op: 'params', set: { 'air.viscosity': 1 } },
      'history[1].set["air.viscosity"]',
      'unknown parameter "air.viscosity"',
    ],
    [
      'a coefficient key',
      { op: 'params', set: { 'force.coefficients': [[0, 0, 0]] } },
      'history[1].set["force.coefficients"]',
      'is a coefficient key',
    ],
    [
      'the origin',
      { op: 'params', set: { 'origin.force': [] } },
      'history[1].set["origin.force"]',
      'is a coefficient key',
    ],
    [
      'a key that is not a parameter',
      { op: 'params', set: { degree: 3 } },
      'history[1].set["degree"]',
      'not a parameter',
    ],
    [
      'NaN',
      { op: 'params', set: { 'air.density': Number.NaN } },
      'history[1].set["air.density"]',
      'not a finite number',
    ],
    [
      'a zero quaternion',
      { op: 'params', set: { 'initial.orientation': [0, 0, 0, 0] } },
      'history[1].set["initial.orientation"]',
      'is the zero quaternion, must be a unit quaternion',
    ],
    [
      'a negative mass',
      { op: 'params', set: { 'body.mass': -0.002 } },
      'history[1].set["body.mass"]',
      '-0.002 is out of range, must be in [1e-07, 1000] kg',
    ],
    [
      'an absurd mass',
      { op: 'params', set: { 'body.mass': 1e-300 } },
      'history[1].set["body.mass"]',
      '1e-300 is out of range',
    ],
    [
      'a negative coefficient',
      { op: 'params', set: { 'air.rotationalLift': [0, -1, 0] } },
      'history[1].set["air.rotationalLift"][1]',
      'out of range',
    ],
    [
      'an indefinite added mass',
      {
        op: 'params',
        set: {
          'body.addedMass.translational': diag(1, -1, 1),
        },
      },
      'history[1].set["body.addedMass.translational"]',
      'not positive semi-definite',
    ],
    [
      'a non-symmetric added mass',
      {
        op: 'params',
        set: {
          'body.addedMass.rotational': [
            [1, 0.5, 0],
            [0, 1, 0],
            [0, 0, 1],
          ],
        },
      },
      'history[1].set["body.addedMass.rotational"]',
      'not symmetric',
    ],
    [
      'a bad gust band',
      { op: 'params', set: { 'air.gust.band': [2, 1] } },
      'history[1].set["air.gust.band"]',
      '0 < low < high <= 50 Hz',
    ],
    [
      'a seed that is not an integer',
      { op: 'params', set: { 'air.gust.seed': 1.5 } },
      'history[1].set["air.gust.seed"]',
      'not an integer',
    ],
    [
      'an unknown prior',
      { op: 'params', set: { 'fit.prior': 'wavy' } },
      'history[1].set["fit.prior"]',
      'unknown prior "wavy"',
    ],
    [
      'a last value that is not the design’s',
      { op: 'params', set: { 'air.density': 1.1 } },
      'history[1].set["air.density"]',
      'the last change of a parameter must leave the value the design has',
    ],
    ['no set', { op: 'params' }, 'history[1].set', 'required'],
    ['an empty set', { op: 'params', set: {} }, 'history[1].set', 'at least one parameter'],
    ['set not an object', { op: 'params', set: [1] }, 'history[1].set', 'expected an object'],
    [
      'from for a key not set',
      { op: 'params', set: { lambda: 2 }, from: { 'body.mass': 0.1 } },
      'history[1].from["body.mass"]',
      'not set by this entry',
    ],
    [
      'a bad from value',
      { op: 'params', set: { lambda: 2 }, from: { lambda: -1 } },
      'history[1].from["lambda"]',
      'out of range',
    ],
  ];
  for (const [what, entry, path, message] of bad) {
    it(`refuses ${what}, naming ${path}`, () => {
      const error = designRefusal(withEntry(entry));
      expect(error.path).toBe(path);
      expect(error.message).toContain(`${path}: `);
      expect(error.message).toContain(message);
    });
  }

  it('refuses a state with too many steps, naming the entry that made it', () => {
    const input = withEntry({ op: 'params', set: { 'sim.dt': 1e-6 }, from: { 'sim.dt': 0.001 } });
    const design = input as { history: unknown[]; sim: Record<string, number> };
    design.history.push({ op: 'params', set: { 'sim.dt': 0.001 }, from: { 'sim.dt': 1e-6 } });
    design.sim.duration = 3600;
    const error = designRefusal(input);
    expect(error.path).toBe('history[1].set["sim.dt"]');
    expect(error.message).toContain('steps in a run');
  });

  it('accepts every kind of parameter, values normalised as the design’s own', () => {
    const design = parseDesign(
      consistent({
        op: 'params',
        set: {
          'initial.position': [0, 3, 0],
          'initial.orientation': [0, 0, 0, 2],
          'air.wind': [1, 0, 0],
          'air.gust.seed': 7,
          'air.gust.intensity': [0.5, 0.2],
          'sim.start': 2,
          'fit.prior': 'smooth',
          lambda: 0.5,
        },
        from: { 'initial.position': [0, 2, 0] },
        note: 'kept',
      }),
    );
    expect(design.air.wind).toEqual([1, 0, 0]);
    const entry = design.history[1] as ParamsEntry;
    expect(entry.set['initial.orientation']).toEqual([0, 0, 0, 1]);
    expect(entry.note).toBe('kept');
    expect(parseDesignText(designToJson(design))).toEqual(design);
  });

  it('parseEdit reads a params entry as the CLI’s edit file', () => {
    const entry = parseEdit({ op: 'params', set: { 'body.mass': 0.004 } }, 12);
    expect(entry).toEqual({ op: 'params', set: { 'body.mass': 0.004 } });
    expect(() => parseEdit({ op: 'params', set: { 'body.mass': 0 } }, 12)).toThrow(
      'edit.set["body.mass"]: 0 is out of range',
    );
  });
});

describe('the parameters along a history', () => {
  const end = paramsOf(parseDesign({ lambda: 0.1, initial: { position: [0, 5, 0] } }));
  const entries: HistoryEntry[] = [
    { op: 'params', set: { lambda: 0.5 }, from: { lambda: 1 } },
    { field: 'force', op: 'reset', indices: [0] },
    { op: 'params', set: { lambda: 0.1, 'initial.position': [0, 5, 0] } },
  ];

  it('walks back from the end: `from` where given, else the last earlier value set', () => {
    const states = paramStates(end, entries);
    expect(states.map((s) => s.lambda)).toEqual([1, 0.5, 0.5, 0.1]);
    // No `from` and no earlier value: undoing it leaves the value as it is.
    expect(states.map((s) => (s['initial.position'] as number[])[1])).toEqual([5, 5, 5, 5]);
  });

  it('a new entry holds the values before it, and one that changes nothing is none', () => {
    const made = makeParamsEntry(end, { lambda: 2, 'sim.duration': 10 });
    expect(made).toEqual({ op: 'params', set: { lambda: 2 }, from: { lambda: 0.1 } });
    expect(makeParamsEntry(end, { lambda: 0.1 })).toBeNull();
    expect(() => makeParamsEntry(end, { 'body.mass': -1 })).toThrow(
      'params["body.mass"]: -1 is out of range',
    );
  });
});

describe('the history list', () => {
  it('says a parameter change in the panel’s words and units', () => {
    const params = (set: Record<string, unknown>, from: Record<string, unknown>): ParamsEntry => ({
      op: 'params',
      set,
      from,
    });
    expect(
      describeEntry(params({ 'initial.position': [0, 5, 0] }, { 'initial.position': [0, 3, 0] })),
    ).toBe('drop height 3 → 5 m');
    expect(
      describeEntry(
        params({ 'initial.position': [0, 5, 0] }, { 'initial.position': [0, 3, 0] }),
        1,
      ),
    ).toBe('drop height 2 → 4 m');
    expect(
      describeEntry(
        params(
          { 'body.mass': 0.005, 'body.inertia': [[1]] },
          { 'body.mass': 0.0021, 'body.inertia': [[1]] },
        ),
      ),
    ).toBe('mass 2.1 → 5 g (inertia with it)');
    expect(describeEntry(params({ 'air.wind': [1, 0, 0] }, { 'air.wind': [0, 0, 0] }))).toBe(
      'wind x 0 → 1 m/s',
    );
    expect(describeEntry(params({ lambda: 0.3 }, { lambda: 1 }))).toBe('λ 1 → 0.3');
    expect(describeEntry(params({ 'fit.prior': 'smooth' }, {}))).toBe('fit prior → smooth');
    expect(
      describeEntry(
        params(
          { 'initial.orientation': [Math.sin(Math.PI / 12), 0, 0, Math.cos(Math.PI / 12)] },
          {
            'initial.orientation': [0, 0, 0, 1],
          },
        ),
      ),
    ).toBe('tilt x 0 → 30°');
    expect(describeEntry({ field: 'force', op: 'scale', indices: [1, 2], factor: 1.5 })).toBe(
      'scale ×1.50 · force · 2 arrows',
    );
  });
});

describe('links and new keys', () => {
  function designWithParams(): Design {
    return parseDesign({
      ...(consistent({
        op: 'params',
        set: { 'initial.position': [0, 4, 0], 'air.gust.intensity': [0.4, 0.1] },
        from: { 'initial.position': [0, 2, 0], 'air.gust.intensity': [0, 0] },
      }) as object),
      initial: { position: [0, 4, 0] },
      air: { gust: { intensity: [0.4, 0.1], seed: 3 } },
      body: {
        addedMass: {
          translational: diag(1e-4, 2e-4, 1e-4),
        },
      },
      sim: { start: 1.5 },
      fit: { prior: 'smooth' },
    });
  }

  it('a link carries params entries, their `from`, and every new key', () => {
    const design = designWithParams();
    const result = decodeLink(encodeLink(design, { cursor: 1 }));
    if (!result.ok) throw new Error(result.message);
    expect(result.content.cursor).toBe(1);
    expect(result.content.design.history).toEqual(design.history);
    const strip = (d: Design) => ({ ...d, force: null, torque: null });
    expect(strip(result.content.design)).toEqual(strip(design));
  });

  it('new keys at their defaults are left out of a link, except a preset design’s physics', () => {
    const plain = parseDesign({});
    const link = encodeLink(plain);
    const preset = parseDesign({ body: { mesh: 'preset:leaf' } });
    const presetLink = encodeLink(preset);
    const decoded = decodeLink(link);
    const decodedPreset = decodeLink(presetLink);
    if (!decoded.ok || !decodedPreset.ok) throw new Error('not decoded');
    expect(decoded.content.design.body.addedMass).toEqual(plain.body.addedMass);
    expect(decoded.content.presetDefaulted).toEqual([]);
    // The zeros are written for the preset design: absent, they would mean the preset's values.
    expect(decodedPreset.content.presetDefaulted).toEqual([]);
    expect(presetLink.length).toBeGreaterThan(link.length);
  });
});

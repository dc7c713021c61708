// The simulation block's limits seen from TypeScript through the wasm boundary: for every
// field of the layout table (web/design/sim-layout.ts, the list the TS design validator
// uses too) values just outside its rule are refused by core.simulate with a CoreError that
// names the key path and what is allowed; the defaults and values on the boundary run. The
// same invalid values are refused by the TypeScript validator (a design file, a params
// entry) with the same key path and the same range text.
import { beforeAll, describe, expect, it } from 'vitest';

import { CoreError, type HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { isTensor } from '../../web/design/layout-values.js';
import type { LayoutField } from '../../web/design/sim-layout.js';
import {
  rangeText,
  SIM_FIELDS,
  SIM_OFFSETS,
  SIM_PARAM_COUNT,
} from '../../web/design/sim-layout.js';
import { parseDesign } from '../../web/design/validate.js';
import { DesignDocument } from '../../web/engine/design-document.js';
import { refusal as inputRefusal } from '../support/input-error.js';

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

function defaults(): Float64Array {
  const block = new Float64Array(SIM_PARAM_COUNT);
  for (const f of SIM_FIELDS) block.set(f.defaults, SIM_OFFSETS[f.key]);
  return block;
}

function simulate(params: Float64Array) {
  const zero = new Float64Array(3); // degree 0: no aerodynamic field
  return core.simulate({ params, degree: 0, force: zero, torque: zero });
}

function refusal(params: Float64Array): string {
  try {
    simulate(params);
  } catch (error) {
    expect(error).toBeInstanceOf(CoreError);
    return (error as Error).message;
  }
  throw new Error('accepted');
}

const diag = (a: number, b: number, c: number) => [a, 0, 0, 0, b, 0, 0, 0, c];

/** Values breaking a field's rule, each with what it shows. */
function badValues(f: LayoutField): { what: string; values: number[] }[] {
  const out: { what: string; values: number[] }[] = [];
  const withFirst = (x: number) => [x, ...f.defaults.slice(1)];
  for (let i = 0; i < f.length; i++) {
    const values = [...f.defaults];
    values[i] = NaN;
    out.push({ what: `NaN in component ${i}`, values });
  }
  switch (f.check) {
    case 'scalar':
    case 'vector':
    case 'panels':
      out.push({ what: 'above max', values: withFirst(f.max * 2 + 1) });
      out.push({
        what: f.minInclusive ? 'below min' : 'at the open min',
        values: withFirst(f.minInclusive ? f.min - Math.max(1, Math.abs(f.min)) : f.min),
      });
      if (f.min > 0) out.push({ what: 'far below min', values: withFirst(f.min * 1e-293) });
      break;
    case 'norm':
      out.push({ what: 'too long', values: [f.max * 0.8, f.max * 0.8, 0] });
      break;
    case 'quaternion':
      // A design's quaternion is normalised on reading (only zero is refused there); the
      // core's block must hold a unit one.
      out.push({ what: 'zero', values: [0, 0, 0, 0] });
      break;
    case 'spd':
      out.push({ what: 'indefinite', values: diag(1e-6, -1e-6, 1e-6) });
      out.push({ what: 'non-symmetric', values: [1e-6, 1e-7, 0, 0, 1e-6, 0, 0, 0, 1e-6] });
      out.push({ what: 'below min', values: diag(f.min / 10, 1e-6, 1e-6) });
      out.push({ what: 'above max', values: diag(f.max * 2, 1e-6, 1e-6) });
      break;
    case 'psd':
      out.push({ what: 'indefinite', values: diag(1e-4, -1e-4, 0) });
      out.push({ what: 'non-symmetric', values: [1e-4, 1e-5, 0, 0, 1e-4, 0, 0, 0, 1e-4] });
      out.push({ what: 'above max', values: diag(f.max * 2, 0, 0) });
      break;
    case 'integer':
      out.push({ what: 'fractional', values: [1.5] });
      out.push({ what: 'above max', values: [f.max + 1] });
      out.push({ what: 'negative', values: [-1] });
      break;
    case 'band':
      out.push({ what: 'reversed', values: [2, 1] });
      out.push({ what: 'from zero', values: [0, 1] });
      out.push({ what: 'above max', values: [1, f.max * 2] });
      break;
  }
  return out;
}

describe('simulation limits across the wasm boundary (from the layout table)', () => {
  it('the layout defaults run', () => {
    const result = simulate(defaults());
    expect(result.end).toBe('ground');
    expect(result.note).toBeUndefined();
  });

  for (const f of SIM_FIELDS) {
    it(`${f.key} (${f.check}): each bad value is refused, naming the key and its range`, () => {
      for (const { what, values } of badValues(f)) {
        const params = defaults();
        params.set(values, SIM_OFFSETS[f.key]);
        const message = refusal(params);
        expect(message, `${f.key} ${what}`).toMatch(
          new RegExp(`^${f.key.replace(/\./g, '\\.')}: `),
        );
        expect(message, `${f.key} ${what}`).toContain('must be');
      }
    });
  }

  it('values on the boundary of inclusive ranges run', () => {
    for (const f of SIM_FIELDS) {
      if ((f.check !== 'scalar' && f.check !== 'vector') || f.key.startsWith('sim.')) continue;
      for (const x of f.minInclusive ? [f.min, f.max] : [f.max]) {
        const params = defaults();
        params.set(
          f.defaults.map(() => x),
          SIM_OFFSETS[f.key],
        );
        expect(() => simulate(params), `${f.key} = ${x}`).not.toThrow();
      }
    }
  });

  it('the exact messages of the brief, and the step-count rule', () => {
    const params = defaults();
    params[SIM_OFFSETS['body.mass']] = 1e-300;
    expect(refusal(params)).toBe('body.mass: 1e-300 is out of range, must be in [1e-07, 1000] kg');
    const long = defaults();
    long[SIM_OFFSETS['sim.duration']] = 3600;
    long[SIM_OFFSETS['sim.dt']] = 1e-6;
    expect(refusal(long)).toMatch(/^sim\.dt: more than 1e8 steps/);
  });

  it('a diverged run says why in its note', () => {
    const force = new Float64Array([0, 1e12, 0]);
    const params = defaults();
    params.set([0, 100, 0], SIM_OFFSETS['initial.position']);
    params.set([0, -1, 0], SIM_OFFSETS['initial.velocity']);
    const result = core.simulate({ params, degree: 0, force, torque: new Float64Array(3) });
    expect(result.end).toBe('diverged');
    expect(result.note).toMatch(/^diverged at t = .* above 1e3 m\/s$/);
  });

  it('addedMass and rotationalLift of an elliptic plate', () => {
    const n = 720;
    const a = 0.03;
    const b = 0.02;
    const vertices = new Float64Array(3 * (n + 1));
    const triangles = new Int32Array(3 * n);
    for (let j = 0; j < n; j++) {
      const phi = (2 * Math.PI * j) / n;
      vertices.set([a * Math.cos(phi), 0, b * Math.sin(phi)], 3 * (j + 1));
      triangles.set([0, 1 + j, 1 + ((j + 1) % n)], 3 * j);
    }
    const mesh = { vertices, triangles };
    const c = core.rotationalLift(mesh);
    const want = [(Math.PI * 16 * a * b * b) / 3, 0, (Math.PI * 16 * a * a * b) / 3];
    expect(Math.abs(c[0] / want[0] - 1)).toBeLessThan(1e-4);
    expect(Math.abs(c[1])).toBeLessThan(1e-12);
    expect(Math.abs(c[2] / want[2] - 1)).toBeLessThan(1e-4);
    const added = core.addedMass(mesh, 'thin', 1.225);
    // vectors/added_mass.json: the leaf's ellipse (0.03, 0.001, 0.02) has A_y = 4.6e-5 kg;
    // this plate's floor thickness 3e-5 m gives slightly more, toward 8/3 rho a b^2-ish.
    expect(added.translational[1][1]).toBeGreaterThan(4.6e-5);
    expect(added.translational[1][1]).toBeLessThan(5.2e-5);
    expect(added.translational[0][1]).toBeCloseTo(0, 15);
    expect(() => core.addedMass(mesh, 'thin', 1e6)).toThrow(/^density: 1000000 is out of range/);
  });
});

/** A field's flat values as a design holds them (a number, a vector, or rows of a tensor). */
function designValue(f: LayoutField, values: number[]): unknown {
  if (f.length === 1) return values[0];
  if (isTensor(f)) return [values.slice(0, 3), values.slice(3, 6), values.slice(6, 9)];
  if (f.check === 'panels') {
    return Array.from({ length: f.length / 6 }, (_, i) => values.slice(6 * i, 6 * i + 6));
  }
  return values;
}

/** A design file's content holding only `key` (every other key at its default). */
function designWith(key: string, value: unknown): Record<string, unknown> {
  const parts = key.split('.');
  const out: Record<string, unknown> = {};
  let at = out;
  for (const part of parts.slice(0, -1)) at = (at[part] = {}) as Record<string, unknown>;
  at[parts[parts.length - 1]] = value;
  return out;
}

describe('the same invalid values refused from both languages, in the same words', () => {
  const quote = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

  // A key of words (sim.contact) is read as its words, not as the block's integer: below.
  for (const f of SIM_FIELDS.filter((g) => !g.choices)) {
    it(`${f.key}: the core, a design file and a params entry name the key and its range`, () => {
      const document = DesignDocument.fromDesign(core, parseDesign({}));
      const range = `must be ${rangeText(f)}`;
      for (const { what, values } of badValues(f)) {
        const label = `${f.key} ${what}`;
        const params = defaults();
        params.set(values, SIM_OFFSETS[f.key]);
        const inCore = refusal(params);
        const value = designValue(f, values);
        const inFile = inputRefusal(() => parseDesign(designWith(f.key, value)));
        const inEntry = inputRefusal(() =>
          document.commit([{ op: 'params', set: { [f.key]: value } }]),
        );
        // The key path (the validator may name one component of it) and the range text.
        expect(inCore, label).toMatch(new RegExp(`^${quote(f.key)}: .*, ${quote(range)}$`));
        expect(inFile.message, label).toMatch(
          new RegExp(`^${quote(f.key)}(\\[\\d+\\])*: .*, ${quote(range)}$`),
        );
        expect(inFile.path, label).toMatch(new RegExp(`^${quote(f.key)}(\\[\\d+\\])*$`));
        expect(inEntry.message, label).toBe(
          `edit.set["${f.key}"]${inFile.message.slice(f.key.length)}`,
        );
      }
      expect(document.history()).toEqual([]);
    });
  }

  it('sim.contact: the core refuses a number not 0 or 1, a file and an entry another word', () => {
    const document = DesignDocument.fromDesign(core, parseDesign({}));
    for (const bad of [1.5, 2, -1]) {
      const params = defaults();
      params[SIM_OFFSETS['sim.contact']] = bad;
      expect(refusal(params)).toMatch(/^sim\.contact: .*, must be an integer in \[0, 1\]$/);
    }
    const words = 'expected "stop" or "settle"';
    for (const bad of ['bounce', 1, null]) {
      const inFile = inputRefusal(() => parseDesign({ sim: { contact: bad } }));
      expect(inFile.message).toBe(`sim.contact: ${words}, got ${JSON.stringify(bad)}`);
      const inEntry = inputRefusal(() =>
        document.commit([{ op: 'params', set: { 'sim.contact': bad } }]),
      );
      expect(inEntry.message).toBe(`edit.set["sim.contact"]: ${words}, got ${JSON.stringify(bad)}`);
    }
    expect(document.history()).toEqual([]);
  });

  it('a value refused by both reads the same in both (the range and the number)', () => {
    const params = defaults();
    params[SIM_OFFSETS['body.mass']] = 1e-300;
    const message = 'body.mass: 1e-300 is out of range, must be in [1e-07, 1000] kg';
    expect(refusal(params)).toBe(message);
    expect(inputRefusal(() => parseDesign({ body: { mass: 1e-300 } })).message).toBe(message);
  });

  it('a quaternion that is not unit: the core refuses it, a design normalises it', () => {
    const params = defaults();
    params.set([0, 0, 0, 2], SIM_OFFSETS['initial.orientation']);
    expect(refusal(params)).toMatch(/^initial\.orientation: .*, must be a unit quaternion$/);
    const design = parseDesign({ initial: { orientation: [0, 0, 0, 2] } });
    expect(design.initial.orientation).toEqual([0, 0, 0, 1]);
  });
});

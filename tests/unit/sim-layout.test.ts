// The one layout and limits table (web/design/sim-layout.ts): the C header the core is built
// with is the one generated from it, and the TypeScript validator refuses every field's value
// just outside its range and accepts it just inside (the core's own tests do the same with the
// same table, from sim_layout.h).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

import { packageRoot } from '../../web/core/load-node.js';
import { DEFAULTS, defaultDesign, layoutDefault } from '../../web/design/defaults.js';
import { InputError } from '../../web/design/errors.js';
import { packSimulation, putValueAt, valueAt } from '../../web/design/layout-values.js';
import { MAX_DURATION, MAX_FPS } from '../../web/design/limits.js';
import type { LayoutField } from '../../web/design/sim-layout.js';
import {
  rangeText,
  renderCHeader,
  SIM_FIELDS,
  SIM_OFFSETS,
  SIM_PARAM_COUNT,
} from '../../web/design/sim-layout.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';

/** A default design with one key's value replaced (as plain data, before parseDesign). */
function designWith(key: string, value: unknown): unknown {
  const design = JSON.parse(JSON.stringify(defaultDesign(1, 12))) as Design;
  putValueAt(design, key, value);
  return design;
}

function accepted(key: string, value: unknown): void {
  expect(
    () => parseDesign(designWith(key, value)),
    `${key} = ${JSON.stringify(value)}`,
  ).not.toThrow();
}

function refused(key: string, value: unknown): InputError {
  try {
    parseDesign(designWith(key, value));
  } catch (error) {
    expect(error).toBeInstanceOf(InputError);
    expect((error as InputError).path.startsWith(key), (error as Error).message).toBe(true);
    return error as InputError;
  }
  throw new Error(`${key} = ${JSON.stringify(value)} was accepted`);
}

const below = (x: number) => (x === 0 ? -1e-12 : x > 0 ? x * (1 - 1e-9) : x * (1 + 1e-9));
const above = (x: number) => (x === 0 ? 1e-12 : x > 0 ? x * (1 + 1e-9) : x * (1 - 1e-9));
const diag = (x: number) => [
  [x, 0, 0],
  [0, x, 0],
  [0, 0, x],
];

/** Values of a field just inside and just outside its range (design shape). */
function cases(f: LayoutField): { inside: unknown[]; outside: unknown[] } {
  const withComponent = (x: number) => {
    const v = layoutDefault(f) as number[];
    v[0] = x;
    return v;
  };
  // A key of words (sim.contact): each word in, a number or another word out.
  if (f.choices) return { inside: [...f.choices], outside: [0, 1, 'bounce', ''] };
  switch (f.check) {
    case 'scalar':
      return {
        inside: [f.minInclusive ? f.min : above(f.min), f.max],
        outside: [f.minInclusive ? below(f.min) : f.min, above(f.max)],
      };
    case 'integer':
      return { inside: [f.min, f.max], outside: [f.min - 1, f.max + 1, f.min + 0.5] };
    case 'vector':
      return {
        inside: [withComponent(f.min), withComponent(f.max)],
        outside: [withComponent(below(f.min)), withComponent(above(f.max))],
      };
    case 'norm':
      return {
        inside: [
          [f.max, 0, 0],
          [0, 0, 0],
        ],
        outside: [
          [above(f.max), 0, 0],
          [0, -above(f.max), 0],
        ],
      };
    case 'spd':
      return {
        inside: [diag(f.min), diag(f.max)],
        outside: [diag(below(f.min)), diag(above(f.max))],
      };
    case 'psd':
      return { inside: [diag(0), diag(f.max)], outside: [diag(-1e-9), diag(above(f.max))] };
    case 'band':
      return {
        inside: [
          [1e-9, f.max],
          [0.05, 2],
        ],
        outside: [
          [0, 2],
          [1, above(f.max)],
          [2, 1],
          [-1, 2],
        ],
      };
    case 'quaternion':
      return {
        inside: [
          [0, 0, 0, 2],
          [0.5, 0.5, 0.5, 0.5],
        ],
        outside: [[0, 0, 0, 0]],
      };
    case 'panels': {
      const row = (x: number) => [[0.01, 0, 0, 0, x, 0]];
      const tooMany = new Array(f.length / 6 + 1).fill([0, 0, 0, 0, 1e-4, 0]);
      return {
        inside: [[], row(f.min), row(f.max)],
        outside: [row(below(f.min)), row(above(f.max)), tooMany, [[0, 0, 0, 1]]],
      };
    }
  }
}

describe('the simulation layout', () => {
  it('the generated C header is the one the core is built with', () => {
    const header = readFileSync(
      join(packageRoot(), 'wasm-core', 'src', 'bindings', 'sim_layout.h'),
      'utf8',
    );
    expect(header).toBe(renderCHeader());
  });

  it('offsets follow the lengths, and the block packs every field at its offset', () => {
    let at = 0;
    for (const f of SIM_FIELDS) {
      expect(SIM_OFFSETS[f.key], f.key).toBe(at);
      expect(f.defaults, f.key).toHaveLength(f.length);
      at += f.length;
    }
    expect(SIM_PARAM_COUNT).toBe(at);
    const design = parseDesign({ initial: { position: [1, 2, 3] }, sim: { start: 7 } });
    const block = packSimulation(design);
    expect(block).toHaveLength(SIM_PARAM_COUNT);
    expect(
      Array.from(
        block.subarray(SIM_OFFSETS['initial.position'], SIM_OFFSETS['initial.position'] + 3),
      ),
    ).toEqual([1, 2, 3]);
    expect(block[SIM_OFFSETS['sim.start']]).toBe(7);
    expect(block[SIM_OFFSETS['body.mass']]).toBe(DEFAULTS.body.mass);
  });

  it('every default of a design is its field’s default in the table', () => {
    for (const f of SIM_FIELDS) expect(valueAt(DEFAULTS, f.key), f.key).toEqual(layoutDefault(f));
  });

  it('the other limits are read from the table', () => {
    expect(MAX_FPS).toBe(SIM_FIELDS.find((f) => f.key === 'sim.fps')?.max);
    expect(MAX_DURATION).toBe(SIM_FIELDS.find((f) => f.key === 'sim.duration')?.max);
  });

  for (const f of SIM_FIELDS) {
    it(`${f.key} (${f.check}): refused just outside its range, accepted just inside`, () => {
      const { inside, outside } = cases(f);
      for (const value of inside) accepted(f.key, value);
      for (const value of outside) refused(f.key, value);
    });
  }

  it('an absurd value is refused with the allowed range in the message', () => {
    const mass = SIM_FIELDS.find((f) => f.key === 'body.mass') as LayoutField;
    expect(refused('body.mass', 1e-300).message).toBe(
      `body.mass: 1e-300 is out of range, must be ${rangeText(mass)}`,
    );
    expect(refused('body.mass', 1e-300).message).toBe(
      'body.mass: 1e-300 is out of range, must be in [1e-07, 1000] kg',
    );
    expect(refused('air.density', 1e6).message).toContain('must be in [0, 1500] kg/m^3');
    expect(refused('gravity', [0, -1e4, 0]).message).toContain('of length at most 100 m/s^2');
    expect(refused('body.inertia', diag(1e6)).message).toContain('principal value 1000000');
  });

  it('the step count of a run is limited as the core counts it', () => {
    // 3600 s at 1000 fps with dt 1e-6: 3.6e6 frame intervals of 1000 steps, 3.6e9 > 1e8.
    const error = (() => {
      try {
        parseDesign({ sim: { duration: 3600, fps: 1000, dt: 1e-6 } });
      } catch (e) {
        return e as InputError;
      }
      return null;
    })();
    expect(error?.path).toBe('sim.dt');
    expect(error?.message).toContain('steps in a run');
    expect(() => parseDesign({ sim: { duration: 100, fps: 1000, dt: 1e-6 } })).not.toThrow();
  });
});

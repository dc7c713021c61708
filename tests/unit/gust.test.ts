// The editor's gusty wind (web/design/gust.ts) against model.md's vector
// (/work/shared/spec/vectors/gust_seed3.json): the splitmix64 uniforms exactly, the wind at
// every case to 1e-12 m/s, its rate along the motion to 1e-9.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { splitmix64Uniforms, windField } from '../../web/design/gust.js';
import type { Air } from '../../web/design/types.js';

interface GustVector {
  air: Pick<Air, 'wind' | 'gust'>;
  sim: { start: number };
  splitmix64_seed3: number[];
  cases: { t: number; x: number[]; v: number[]; wind: number[]; windRate: number[] }[];
}

const vector = JSON.parse(
  readFileSync('/work/shared/spec/vectors/gust_seed3.json', 'utf8'),
) as GustVector;

describe('gusty wind (model.md)', () => {
  it('draws the phases from splitmix64 as the vector does', () => {
    expect(splitmix64Uniforms(3, 4)).toEqual(vector.splitmix64_seed3);
  });

  it('gives the wind to 1e-12 m/s and its rate to 1e-9 at every case', () => {
    const field = windField(vector.air, vector.sim.start);
    expect(field.gusty).toBe(true);
    const w = [0, 0, 0];
    const r = [0, 0, 0];
    expect(vector.cases.length).toBeGreaterThan(10);
    for (const c of vector.cases) {
      field.at(c.t, c.x, w);
      field.rate(c.t, c.x, c.v, r);
      for (let a = 0; a < 3; a++) {
        expect(Math.abs(w[a] - c.wind[a])).toBeLessThan(1e-12);
        expect(Math.abs(r[a] - c.windRate[a])).toBeLessThan(1e-9);
      }
    }
  });

  it('is the steady wind where the intensity is 0', () => {
    const field = windField(
      { wind: [1, 0, 2], gust: { seed: 7, intensity: [0, 0], band: [0.05, 2] } },
      0,
    );
    const w = [0, 0, 0];
    field.at(3.7, [1, 2, 3], w);
    expect(field.gusty).toBe(false);
    expect(w).toEqual([1, 0, 2]);
  });

  it('lets gusts in still air depend on time only (no advection below 1e-9 m/s)', () => {
    const field = windField(
      { wind: [0, 0, 0], gust: { seed: 3, intensity: [0.8, 0.3], band: [0.05, 2] } },
      2,
    );
    const [a, b] = [
      [0, 0, 0],
      [0, 0, 0],
    ];
    field.at(1, [0, 0, 0], a);
    field.at(1, [5, -3, 9], b);
    expect(b).toEqual(a);
    expect(Math.hypot(...a)).toBeGreaterThan(0);
  });
});

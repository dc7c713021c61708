// The independent test vectors of shared/spec/vectors (scipy), reproduced by the .wasm core.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore, packageRoot } from '../../web/core/load-node.js';
import { parseDesign } from '../../web/design/validate.js';
import { flat } from '../../web/engine/fields.js';
import { simulateDesign } from '../../web/engine/simulation.js';

const vectorsDir = join(packageRoot(), '..', 'shared', 'spec', 'vectors');
const vector = (name: string) => JSON.parse(readFileSync(join(vectorsDir, name), 'utf8'));

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

describe('shared test vectors', () => {
  it('SH values at N = 30 match scipy to 1e-12 relative', () => {
    const v = vector('sh_n30.json');
    const values = core.shEval(v.degree, (v.directions as number[][]).flat());
    const k = core.shCount(v.degree);
    let worst = 0;
    (v.values as number[][]).forEach((row, i) => {
      row.forEach((expected, j) => {
        const l = Math.floor(Math.sqrt(j));
        const scale = Math.sqrt((2 * l + 1) / (4 * Math.PI));
        worst = Math.max(worst, Math.abs(values[i * k + j] - expected) / scale);
      });
    });
    expect(worst).toBeLessThan(1e-12);
  });

  it('Fibonacci samples match to 1e-15', () => {
    const v = vector('samples_m500.json');
    const dirs = core.samples(v.samples);
    for (const [index, expected] of Object.entries(v.points as Record<string, number[]>)) {
      const i = Number(index);
      for (let c = 0; c < 3; c++)
        expect(Math.abs(dirs[3 * i + c] - expected[c])).toBeLessThan(1e-15);
    }
  });

  it('the dense eq. 3 fit at N = 4, M = 30 matches to 1e-10', () => {
    const v = vector('fit_n4_m30.json');
    const fitter = core.fitter(v.samples, v.degree, v.lambda);
    const A = flat(v.A);
    const arrows = fitter.arrows(A);
    const request = {
      op: v.edit.op,
      params: [v.edit.factor],
      indices: v.edit.indices,
      weights: v.edit.weights,
      coefficients: A,
      arrows,
    };
    const expected = flat(v.A_new);
    for (const result of [fitter.edit(request), fitter.editDense(request)]) {
      let worst = 0;
      result.coefficients.forEach((x, i) => (worst = Math.max(worst, Math.abs(x - expected[i]))));
      expect(worst).toBeLessThan(1e-10);
    }
  });

  it('the isotropic-drag fall matches scipy positions to 1e-6 m at the listed times', () => {
    const v = vector('isotropic_fall.json');
    const design = parseDesign(v.design);
    const trajectory = simulateDesign(core, design, { exact: true });
    const fps = design.sim.fps;
    for (const [t, px, py, pz, qx, qy, qz, qw] of v.states as number[][]) {
      const frame = trajectory.frames[Math.round(t * fps)];
      expect(frame.t).toBeCloseTo(t, 12);
      const position = [px, py, pz];
      frame.position.forEach((x, c) => expect(Math.abs(x - position[c])).toBeLessThan(1e-6));
      const q = [qx, qy, qz, qw];
      const dot = Math.abs(frame.orientation.reduce((s, x, c) => s + x * q[c], 0));
      expect(1 - dot).toBeLessThan(1e-6);
    }
  });
});

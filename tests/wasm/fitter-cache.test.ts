// The core keeps a bounded number of fitters (one factorisation per λ and prior): dragging the
// λ slider through many values must not grow memory without end, and evicted fitters come back.
import { expect, it } from 'vitest';

import { loadCore } from '../../web/core/load-node.js';

it('keeps at most six fitters alive and rebuilds an evicted one on demand', async () => {
  const core = await loadCore();
  const first = core.fitter(30, 4, 0.5);
  const A = new Float64Array(25 * 3).map((_, i) => Math.sin(i));
  const before = first.arrows(A);
  for (let i = 1; i <= 6; i++) core.fitter(30, 4, 0.5 + i);
  expect(first.destroyed).toBe(true);
  expect(() => first.arrows(A)).toThrow(/evicted/);
  const again = core.fitter(30, 4, 0.5);
  expect(again.destroyed).toBe(false);
  expect(Array.from(again.arrows(A))).toEqual(Array.from(before));
});

it('keys fitters by the prior too: the smooth fitter is another factorisation whose fast edit matches its dense form', async () => {
  const core = await loadCore();
  const paper = core.fitter(30, 4, 0.5);
  const smooth = core.fitter(30, 4, 0.5, 'smooth');
  expect(smooth).not.toBe(paper);
  expect(smooth.prior).toBe('smooth');
  expect(core.fitter(30, 4, 0.5, 'smooth')).toBe(smooth);
  const target = new Float64Array(30 * 3).map((_, i) => Math.cos(0.7 * i));
  const a = paper.fitArrows(target).coefficients;
  const b = smooth.fitArrows(target).coefficients;
  expect(Math.max(...a.map((x, i) => Math.abs(x - b[i])))).toBeGreaterThan(1e-3);
  const start = smooth.fitArrows(target);
  const request = {
    op: 'scale' as const,
    params: [1.5],
    indices: [1, 4, 9],
    coefficients: start.coefficients,
    arrows: start.arrows,
  };
  const fast = smooth.edit(request);
  const dense = smooth.editDense(request);
  const scale = Math.max(...dense.coefficients.map(Math.abs));
  const diff = Math.max(...fast.coefficients.map((x, i) => Math.abs(x - dense.coefficients[i])));
  expect(diff / scale).toBeLessThan(1e-9);
  expect(() => core.fitter(30, 4, 0.5, 'bumpy' as never)).toThrow(/prior/);
});

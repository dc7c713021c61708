// The core keeps a bounded number of fitters (one factorisation per λ): dragging the λ slider
// through many values must not grow memory without end, and evicted fitters come back.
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

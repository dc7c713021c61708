// The small design of the link and scene tests: degree 1 (4 coefficient rows, each distinct),
// 12 samples, a light leaf's mass and inertia, its fields and an explicit origin equal to them.
// Each test puts over it its own name, history and the keys it is about.
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';

/** Degree 1's 4 coefficient rows, distinct, scaled by `s`. */
const rows = (s: number) => [0, 1, 2, 3].map((k) => [s * (k + 1), 0 - s * k, 0.25 * s]);

/**
 * The small design with `keys` put over it, read as a design file is: a section given
 * replaces the small design's, except `body`, whose keys are put over its mass and inertia.
 */
export function smallDesign(keys: Record<string, unknown>): Design {
  const body = {
    mass: 0.003,
    inertia: [
      [2e-6, 0, 0],
      [0, 3e-6, 0],
      [0, 0, 2e-6],
    ],
    mesh: null,
  };
  return parseDesign({
    degree: 1,
    samples: 12,
    lambda: 0.5,
    initial: { position: [0, 3, 0], orientation: [0, 0, 0, 1] },
    sim: { duration: 5, dt: 0.001, fps: 60, ground: 0 },
    force: { coefficients: rows(0.001) },
    torque: { coefficients: rows(0.0001) },
    origin: { force: rows(0.001), torque: rows(0.0001) },
    ...keys,
    body: { ...body, ...(keys.body as object | undefined) },
  });
}

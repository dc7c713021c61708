// The ensemble's perturbed starts (engine/perturb.ts) and its landing spread
// (engine/ensemble-run.ts): bounds of each perturbation, determinism, and radii on landings
// placed where the answer is known.
import { describe, expect, it } from 'vitest';

import type { InitialState, Quat } from '../../web/design/types.js';
import { landingSpread } from '../../web/engine/ensemble-run.js';
import { perturbedStarts } from '../../web/engine/perturb.js';

const initial: InitialState = {
  position: [0.1, 3, -0.2],
  orientation: [0.0623920035, 0, 0.0311960018, 0.9975640568],
  velocity: [0.05, -0.1, 0],
  angularVelocity: [0, 2, 0],
};

/** a ⊗ b⁻¹ for unit quaternions: the world-frame rotation taking b to a. */
function relative(a: Quat, b: Quat): Quat {
  const [bx, by, bz, bw] = b;
  const [ax, ay, az, aw] = a;
  const [cx, cy, cz, cw] = [-bx, -by, -bz, bw];
  return [
    aw * cx + ax * cw + ay * cz - az * cy,
    aw * cy - ax * cz + ay * cw + az * cx,
    aw * cz + ax * cy - ay * cx + az * cw,
    aw * cw - ax * cx - ay * cy - az * cz,
  ];
}

describe('perturbedStarts', () => {
  const spread = { tilt: 10, spin: 3, throw: 0.5 };
  const starts = perturbedStarts(initial, 64, 7, spread);

  it('start 0 is the design’s own; the others differ', () => {
    expect(starts).toHaveLength(64);
    expect(starts[0]).toEqual(initial);
    expect(starts[0]).not.toBe(initial);
    expect(new Set(starts.map((s) => JSON.stringify(s))).size).toBe(64);
  });

  it('tilts by at most `tilt` degrees about a horizontal axis', () => {
    let largest = 0;
    for (const s of starts) {
      const [x, y, z, w] = relative(s.orientation, initial.orientation);
      expect(Math.abs(y)).toBeLessThan(1e-12);
      const angle = (2 * Math.atan2(Math.hypot(x, z), Math.abs(w)) * 180) / Math.PI;
      expect(angle).toBeLessThanOrEqual(10 + 1e-9);
      largest = Math.max(largest, angle);
      expect(Math.hypot(...s.orientation)).toBeCloseTo(1, 9);
    }
    // 63 uniform draws: the largest comes near the bound.
    expect(largest).toBeGreaterThan(8);
  });

  it('changes ω by at most `spin` per axis and throws horizontally by at most `throw`', () => {
    for (const s of starts) {
      s.angularVelocity.forEach((w, a) =>
        expect(Math.abs(w - initial.angularVelocity[a])).toBeLessThanOrEqual(3),
      );
      const thrown = Math.hypot(
        s.velocity[0] - initial.velocity[0],
        s.velocity[2] - initial.velocity[2],
      );
      expect(thrown).toBeLessThanOrEqual(0.5 + 1e-12);
      expect(s.velocity[1]).toBe(initial.velocity[1]);
      expect(s.position).toEqual(initial.position);
    }
  });

  it('is deterministic for a seed, and another seed gives other starts', () => {
    expect(perturbedStarts(initial, 64, 7, spread)).toEqual(starts);
    expect(perturbedStarts(initial, 64, 8, spread)[1]).not.toEqual(starts[1]);
  });

  it('a start’s tilt does not depend on the spin and throw spreads', () => {
    const tiltOnly = perturbedStarts(initial, 64, 7, { tilt: 10, spin: 0, throw: 0 });
    tiltOnly.forEach((s, i) => {
      expect(s.orientation).toEqual(starts[i].orientation);
      expect(s.angularVelocity).toEqual(initial.angularVelocity);
      expect(s.velocity).toEqual(initial.velocity);
    });
  });
});

describe('landingSpread', () => {
  it('radii about the mean landing point holding half and 90% of the landings', () => {
    // About (1, 2): four at 0.1, four at 0.3, two opposite at 1.0 — the mean is (1, 2).
    const ring = (r: number, angles: number[]) =>
      angles.map((a) => ({ x: 1 + r * Math.cos(a), z: 2 + r * Math.sin(a) }));
    const quarter = [0, 0.5, 1, 1.5].map((k) => k * Math.PI);
    const points = [...ring(0.1, quarter), ...ring(0.3, quarter), ...ring(1, [0.3, 0.3 + Math.PI])];
    const times = [2.9, 3.1, 3, 2.8, 3.3, 3.2, 2.7, 3.4, 3.05, 2.95];
    const spread = landingSpread(points.map((p, i) => ({ ...p, t: times[i] })));
    // 10 landings: half is the 5th nearest (0.3), 90% the 9th (1.0).
    expect(spread.radius_50).toBeCloseTo(0.3, 12);
    expect(spread.radius_90).toBeCloseTo(1, 12);
    expect(spread.landing_time).toEqual({ min: 2.7, median: (3 + 3.05) / 2, max: 3.4 });
  });

  it('no landing: nulls', () => {
    expect(landingSpread([])).toEqual({ radius_50: null, radius_90: null, landing_time: null });
  });
});

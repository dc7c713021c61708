// The flow numbers of the motion statistics (design/flow-regime.ts): a disk's I* is Field et
// al.'s πσ/(64 ρ d), its Re the path speed × diameter / ν, and the note outside the range.
import { describe, expect, it } from 'vitest';

import { CHECKED_RANGE, flowNumbers } from '../../web/design/flow-regime.js';
import { motionStats } from '../../web/design/stats.js';
import type { Frame } from '../../web/design/trajectory.js';
import type { InitialState } from '../../web/design/types.js';

/** A thin disk of diameter d and areal density σ: mass and inertia (normal y). */
function disk(d: number, sigma: number) {
  const mass = sigma * Math.PI * (d / 2) ** 2;
  const rim = (mass * d * d) / 16; // about a diameter
  return {
    mass,
    inertia: [
      [rim, 0, 0],
      [0, 2 * rim, 0],
      [0, 0, rim],
    ],
  };
}

describe('flow numbers', () => {
  it("a disk's I* is πσ/(64 ρ d) and its Re U d / ν", () => {
    const d = 0.05;
    const sigma = 0.08;
    const flow = flowNumbers(0.8, disk(d, sigma), { density: 1.225 })!;
    expect(flow.inertia_ratio / ((Math.PI * sigma) / (64 * 1.225 * d)) - 1).toBeCloseTo(0, 12);
    expect(flow.reynolds / ((0.8 * d * 1.225) / 1.81e-5) - 1).toBeCloseTo(0, 12);
    expect(flow.model_note).toBeNull();
  });

  it('water has its own viscosity', () => {
    const flow = flowNumbers(0.1, disk(0.01, 2.7), { density: 1000 })!;
    expect(flow.reynolds).toBeCloseTo((0.1 * 0.01) / 1e-6, 6);
  });

  it('says where the quasi-steady model does not hold, and where the laws were not checked', () => {
    const slow = flowNumbers(0.01, disk(0.005, 0.02), { density: 1.225 })!;
    expect(slow.reynolds).toBeLessThan(CHECKED_RANGE.reynoldsQuasiSteady);
    expect(slow.model_note).toMatch(/quasi-steady model does not hold/);
    const heavy = flowNumbers(3, disk(0.02, 200), { density: 1.225 })!;
    expect(heavy.model_note).toMatch(/heavier than the bodies the laws were checked over/);
  });

  it('are part of the motion statistics where the design gives a body and air', () => {
    const frames: Frame[] = [0, 1].map((t) => ({
      t,
      position: [0, 3 - t, 0],
      orientation: [0, 0, 0, 1],
      velocity: [0, -1, 0],
      angularVelocity: [0, 0, 0],
      windDirection: [0, 1, 0],
      force: [0, 0, 0],
      torque: [0, 0, 0],
    }));
    const body = disk(0.05, 0.08);
    const initial: InitialState = {
      position: [0, 3, 0],
      orientation: [0, 0, 0, 1],
      velocity: [0, 0, 0],
      angularVelocity: [0, 0, 0],
    };
    const stats = motionStats(
      { end: 'duration', frames },
      {
        initial,
        body,
        air: { density: 1.225 },
      },
    );
    expect(stats.reynolds).toBeCloseTo((1 * 0.05 * 1.225) / 1.81e-5, 6);
    expect(stats.inertia_ratio).toBeGreaterThan(0);
    expect(motionStats({ end: 'duration', frames }).reynolds).toBeNull();
  });
});

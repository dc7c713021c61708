// Each shipped preset's default fall shows what targets.md ("Falls that look like the real
// thing") asks of it, measured from its own trajectory with the motion statistics of
// `hedgehog stats` (motionStats on the fall `hedgehog simulate` gives), and keeps its regime
// across the ensemble of `hedgehog ensemble --count 32` (seed 1, tilt 10°): at least 28 of
// the 32 starts in the default start's regime. The figures are in docs/presets.md and
// docs/physics.md.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { motionStats } from '../../web/design/stats.js';
import type { MotionStats } from '../../web/design/stats.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Design, Vec3 } from '../../web/design/types.js';
import { publicAssets } from '../../web/cli/io.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { runEnsemble } from '../../web/engine/ensemble-run.js';
import { buildPreset, PRESET_NAMES } from '../../web/engine/preset-library.js';
import type { PresetName } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';
import { rotate } from '../support/quaternion.js';

interface Fall {
  design: Design;
  vertices: Float64Array | null;
  trajectory: Trajectory;
  stats: MotionStats;
}

let core: HedgehogCore;
const falls = new Map<PresetName, Fall>();
beforeAll(async () => {
  core = await loadCore();
  for (const name of PRESET_NAMES) {
    const design = await buildPreset(core, publicAssets, name);
    const vertices = (await contactVertices(core, publicAssets, design)) ?? null;
    const trajectory = simulateDesign(core, design, vertices ? { contactVertices: vertices } : {});
    falls.set(name, { design, vertices, trajectory, stats: motionStats(trajectory, design) });
  }
});

const fall = (name: PresetName) => falls.get(name)!;

/** Net turns ∫ ω_a dt / 2π about each body axis (trapezoid over the frames). */
function turnsPerAxis(trajectory: Trajectory): Vec3 {
  const turns: Vec3 = [0, 0, 0];
  const f = trajectory.frames;
  for (let i = 1; i < f.length; i++) {
    const dt = f[i].t - f[i - 1].t;
    for (let a = 0; a < 3; a++) {
      turns[a] +=
        (0.5 * dt * (f[i].angularVelocity[a] + f[i - 1].angularVelocity[a])) / (2 * Math.PI);
    }
  }
  return turns;
}

/** The body axis (0 x, 1 y, 2 z) along which the body-frame mesh is longest. */
function longAxis(vertices: Float64Array): number {
  const extent = [0, 1, 2].map((a) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = a; i < vertices.length; i += 3) {
      lo = Math.min(lo, vertices[i]);
      hi = Math.max(hi, vertices[i]);
    }
    return hi - lo;
  });
  return extent.indexOf(Math.max(...extent));
}

describe('each preset falls as targets.md asks, from its own trajectory', () => {
  it('leaf: a swinging flutter (swings >= 3, lateral_max >= 0.15 m, tilt_max 20-120 degrees, descent 0.4-1.2 m/s from 3 m)', () => {
    const { design, trajectory, stats } = fall('leaf');
    expect(design.initial.position[1] - design.sim.ground).toBe(3);
    expect(trajectory.end).toBe('ground');
    // Measured: 15 swings, 0.224 m, 68 degrees, 0.718 m/s, flutter.
    expect(stats.swings).toBeGreaterThanOrEqual(3);
    expect(stats.lateral_max).toBeGreaterThanOrEqual(0.15);
    expect(stats.tilt_max).toBeGreaterThanOrEqual(20);
    expect(stats.tilt_max).toBeLessThanOrEqual(120);
    expect(stats.descent_speed).toBeGreaterThanOrEqual(0.4);
    expect(stats.descent_speed).toBeLessThanOrEqual(1.2);
    expect(stats.regime).toBe('flutter');
  });

  it('leaf: swings from side to side at about 2 Hz, not a 4 Hz buzz', () => {
    const { stats } = fall('leaf');
    // A swing is a half period: swings over the time after the 0.2 s release transient.
    const frequency = stats.swings / 2 / (stats.duration - 0.2);
    expect(frequency).toBeGreaterThan(1);
    expect(frequency).toBeLessThan(3);
    // Each swing carries it a visible distance: over 4 chords (6 cm) of path per swing.
    expect(stats.lateral_path / stats.swings).toBeGreaterThan(0.1);
  });

  it('paper: glides and flutters (lateral_max >= 0.3 m, swings >= 2, descent 0.3-1.2 m/s)', () => {
    const { trajectory, stats } = fall('paper');
    expect(trajectory.end).toBe('ground');
    // Measured: 0.807 m, 8 swings, 0.404 m/s, flutter.
    expect(stats.lateral_max).toBeGreaterThanOrEqual(0.3);
    expect(stats.swings).toBeGreaterThanOrEqual(2);
    expect(stats.descent_speed).toBeGreaterThanOrEqual(0.3);
    expect(stats.descent_speed).toBeLessThanOrEqual(1.2);
    expect(stats.regime).toBe('flutter');
  });

  it('card: tumbles, >= 2 turns about its long axis in a 3 m fall, drifting lateral_max >= 0.3 m', () => {
    const { design, vertices, trajectory, stats } = fall('card');
    expect(design.initial.position[1] - design.sim.ground).toBe(3);
    expect(trajectory.end).toBe('ground');
    const turns = turnsPerAxis(trajectory);
    const axis = longAxis(vertices!);
    // Measured: 11.6 turns about body z (the 8.8 cm side), 1.70 m sideways, tumble.
    expect(Math.abs(turns[axis])).toBeGreaterThanOrEqual(2);
    expect(Math.abs(turns[axis])).toBeCloseTo(stats.turns, 9); // the axis stats reports
    expect(stats.lateral_max).toBeGreaterThanOrEqual(0.3);
    expect(stats.regime).toBe('tumble');
  });

  it('maple seed: autorotates at 13-24 rev/s, descending at 0.9-1.4 m/s', () => {
    const { trajectory, stats } = fall('maple-seed');
    expect(trajectory.end).toBe('ground');
    // Measured: 18.4 rev/s, 1.285 m/s (Acer palmatum: 20.8 rev/s, 1.2 m/s).
    expect(stats.spin_rate).toBeGreaterThanOrEqual(13);
    expect(stats.spin_rate).toBeLessThanOrEqual(24);
    expect(stats.descent_speed).toBeGreaterThanOrEqual(0.9);
    expect(stats.descent_speed).toBeLessThanOrEqual(1.4);
    expect(stats.regime).toBe('autorotate');
  });

  it('sphere: isotropic (falls straight, no swing, no tumble), terminal speed within 5% of sqrt(2mg/(rho 0.47 pi r^2))', () => {
    const { design, vertices, trajectory, stats } = fall('sphere');
    expect(trajectory.end).toBe('ground');
    const height = design.initial.position[1] - design.sim.ground;
    expect(stats.lateral_max).toBeLessThan(0.002 * height);
    expect(stats.swings).toBe(0);
    expect(stats.turns).toBeLessThan(1);
    expect(stats.regime).toBe('steady');
    let radius = 0;
    for (let i = 0; i < vertices!.length; i += 3) {
      radius = Math.max(radius, Math.hypot(vertices![i], vertices![i + 1], vertices![i + 2]));
    }
    const last = trajectory.frames[trajectory.frames.length - 1];
    const g = Math.hypot(...design.gravity);
    const real = Math.sqrt(
      (2 * design.body.mass * g) / (design.air.density * 0.47 * Math.PI * radius * radius),
    );
    expect(Math.abs(Math.hypot(...last.velocity) - real) / real).toBeLessThan(0.05);
  });

  it.each(['umbrella', 'hat'] as const)('%s: falls upright (canopy-up / crown-up)', (name) => {
    const { trajectory, stats } = fall(name);
    expect(trajectory.end).toBe('ground');
    // Body +y is the canopy's / crown's up; measured tilt_max: umbrella 8.1, hat 6.0 degrees.
    expect(stats.tilt_max).toBeLessThan(30);
    for (const f of trajectory.frames)
      expect(rotate(f.orientation, [0, 1, 0])[1]).toBeGreaterThan(0.8);
  });
});

describe.each(PRESET_NAMES)('preset %s ensemble', (name) => {
  it('keeps its regime across 32 starts (hedgehog ensemble --count 32: >= 28 as the default start)', () => {
    const { design, vertices, stats } = fall(name);
    const result = runEnsemble(core, design, {
      count: 32,
      seed: 1,
      spread: { tilt: 10, spin: 0, throw: 0 },
      simulate: vertices ? { contactVertices: vertices } : {},
    });
    expect(result.members).toHaveLength(32);
    expect(result.members[0].stats).toEqual(stats); // member 0 is the default start
    const same = result.members.filter((m) => m.stats.regime === stats.regime).length;
    expect(same).toBeGreaterThanOrEqual(28);
  });
});

// The maple-seed preset autorotates like a real samara (docs/presets.md, "maple seed"):
// after a short transient it spins fast about a near-vertical axis, its blade coned a little
// above level, and falls well below the speed of a seed that does not spin (with its
// mesh-estimated added mass and rotational lift, docs/physics.md).
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Trajectory } from '../../web/design/trajectory.js';
import type { Design } from '../../web/design/types.js';
import { publicAssets } from '../../web/cli/io.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { buildPreset } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';
import { rotate } from '../support/quaternion.js';

let core: HedgehogCore;
let seed: Design;
let fall: Trajectory;
beforeAll(async () => {
  core = await loadCore();
  seed = await buildPreset(core, publicAssets, 'maple-seed');
  fall = simulateDesign(core, seed, {
    contactVertices: await contactVertices(core, publicAssets, seed),
  });
});

const degrees = (radians: number) => (radians * 180) / Math.PI;

describe('maple-seed preset', () => {
  it('the maple seed autorotates: it spins about a near-vertical axis and falls slowly', () => {
    expect(fall.end).toBe('ground');
    const transient = 0.5;
    const after = fall.frames.filter((f) => f.t >= transient);
    // A 3 m fall that lasts: most of it after the transient.
    expect(fall.frames[fall.frames.length - 1].t).toBeGreaterThan(2);
    let spinAxisTilt = 0;
    let longAxisTilt = 0;
    let slowestSpin = Infinity;
    let fastestDescent = 0;
    for (const f of after) {
      const spin = rotate(f.orientation, f.angularVelocity); // world frame
      const rate = Math.hypot(...spin);
      spinAxisTilt = Math.max(spinAxisTilt, degrees(Math.acos(Math.abs(spin[1]) / rate)));
      // The blade's long (body x) axis against the horizontal.
      longAxisTilt = Math.max(
        longAxisTilt,
        degrees(Math.asin(Math.abs(rotate(f.orientation, [1, 0, 0])[1]))),
      );
      slowestSpin = Math.min(slowestSpin, rate);
      fastestDescent = Math.max(fastestDescent, -f.velocity[1]);
    }
    // Measured: spin axis within 1.4 degrees of vertical, long axis within 21 degrees of
    // level, at least 69 rad/s, at most 1.36 m/s (the seed tipped nutlet-down and whirled
    // about its long axis at 2.8 m/s before its seed's mass was placed under the blade).
    expect(spinAxisTilt).toBeLessThan(10);
    expect(longAxisTilt).toBeLessThan(25);
    expect(slowestSpin).toBeGreaterThan(60);
    expect(fastestDescent).toBeLessThan(1.45);
  });

  it('settles into a steady helicopter descent, spinning up to 80-150 rad/s, its blade coned tip-up by 10-20 degrees', () => {
    const last = fall.frames[fall.frames.length - 1];
    const coning = degrees(Math.asin(rotate(last.orientation, [1, 0, 0])[1]));
    // Measured at landing: coned 11.9 degrees, 127 rad/s (real samaras: 80-150 rad/s,
    // targets.md); the spin still rises slowly (57 rad/s at 0.2 s, 106 at 1.4 s) as the cone
    // flattens from 23 degrees.
    expect(coning).toBeGreaterThan(10);
    expect(coning).toBeLessThan(20);
    const rate = Math.hypot(...last.angularVelocity);
    expect(rate).toBeGreaterThan(80);
    expect(rate).toBeLessThan(150);
    // Steady: the descent speed hardly changes over the last second.
    const secondBefore = fall.frames.find((f) => f.t >= last.t - 1)!;
    expect(Math.abs(last.velocity[1] - secondBefore.velocity[1])).toBeLessThan(0.02);
    // The spin does not wander off: little horizontal drift over the whole fall.
    expect(Math.hypot(last.position[0], last.position[2])).toBeLessThan(0.05);
  });

  it('scales its rotational drag per body axis: x10 about the long axis (pitch damping at the spin speed), 1/20 about the spin axis (edge-on), 1 about z; c_R x0.5', async () => {
    const unscaled = await buildPreset(
      core,
      {
        async readText(path: string) {
          const text = await publicAssets.readText(path);
          if (!path.endsWith('maple-seed.json')) return text;
          return JSON.stringify({
            ...JSON.parse(text),
            rotationalDragScale: 1,
            rotationalLiftScale: 1,
          });
        },
      },
      'maple-seed',
    );
    const scale = seed.air.rotationalDrag.map((c, i) => c / unscaled.air.rotationalDrag[i]);
    expect(scale[0]).toBeCloseTo(10, 12);
    expect(scale[1]).toBeCloseTo(0.05, 12);
    expect(scale[2]).toBeCloseTo(1, 12);
    seed.air.rotationalLift.forEach((c, i) => {
      expect(c).toBeGreaterThan(0);
      expect(c / unscaled.air.rotationalLift[i]).toBeCloseTo(0.5, 12);
    });
  });
});

// The core writes its frames in the layout of web/design/trajectory.ts FRAME_FIELDS (the C
// side reads the generated sim/frame_layout.h): a fall's first frame, unpacked by that table,
// holds the design's start where the table says, and the next frame's time one frame later.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import { defaultDesign } from '../../web/design/defaults.js';
import { simulateDesign } from '../../web/engine/simulation.js';

let core: HedgehogCore;
beforeAll(async () => {
  core = await loadCore();
});

describe("the core's frames", () => {
  it('put t, position, orientation, velocity and angular velocity at their offsets', () => {
    const design = defaultDesign();
    const q = [0.1, -0.2, 0.3, 0.9];
    const n = Math.hypot(...q);
    design.initial = {
      position: [0.3, 4, -0.2],
      orientation: [q[0] / n, q[1] / n, q[2] / n, q[3] / n],
      velocity: [0.5, -1, 0.25],
      angularVelocity: [1, -2, 3],
    };
    const { frames } = simulateDesign(core, design);
    const [first, second] = frames;
    expect(first.t).toBe(0);
    for (const key of ['position', 'orientation', 'velocity', 'angularVelocity'] as const) {
      first[key].forEach((x, i) =>
        expect(x, `${key}[${i}]`).toBeCloseTo(design.initial[key][i], 12),
      );
    }
    expect(Math.hypot(...first.windDirection)).toBeCloseTo(1, 9);
    expect(second.t).toBeCloseTo(1 / design.sim.fps, 12);
  });
});

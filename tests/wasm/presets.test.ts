// Every shipped preset: a valid design whose fast simulation matches the definition
// integrated with a 1e-5 s step, and a sphere whose terminal speed is the analytic one.
import { beforeAll, describe, expect, it } from 'vitest';

import type { HedgehogCore } from '../../web/core/core.js';
import { loadCore } from '../../web/core/load-node.js';
import type { Design } from '../../web/design/types.js';
import { parseDesign } from '../../web/design/validate.js';
import { publicAssets } from '../../web/cli/io.js';
import { contactVertices } from '../../web/engine/body-mesh.js';
import { buildPreset, PRESET_NAMES } from '../../web/engine/preset-library.js';
import { simulateDesign } from '../../web/engine/simulation.js';

let core: HedgehogCore;
const presets = new Map<string, Design>();
beforeAll(async () => {
  core = await loadCore();
  for (const name of PRESET_NAMES) presets.set(name, await buildPreset(core, publicAssets, name));
});

/** Quaternion distance 1 - |q1 . q2| (0 for the same rotation, either sign). */
const quaternionDistance = (a: number[], b: number[]) =>
  1 - Math.abs(a.reduce((s, x, i) => s + x * b[i], 0));

describe.each(PRESET_NAMES)('preset %s', (name) => {
  it('is a valid design that reads back unchanged', () => {
    const design = presets.get(name)!;
    expect(parseDesign(JSON.parse(JSON.stringify(design)))).toEqual(design);
    expect(design.body.mass).toBeGreaterThan(0);
    expect(design.history).toEqual([]);
  });

  it('falls, and its fast path matches a 1e-5 s exact run over the first second', async () => {
    const design = presets.get(name)!;
    const second: Design = { ...design, sim: { ...design.sim, duration: 1 } };
    const vertices = await contactVertices(core, publicAssets, design);
    const fast = simulateDesign(core, second, { contactVertices: vertices });
    const fine: Design = { ...second, sim: { ...second.sim, dt: 1e-5 } };
    const reference = simulateDesign(core, fine, { contactVertices: vertices, exact: true });
    expect(fast.end).not.toBe('diverged');
    expect(fast.frames.length).toBe(reference.frames.length);
    let worstPosition = 0;
    let worstOrientation = 0;
    fast.frames.forEach((frame, i) => {
      const ref = reference.frames[i];
      worstPosition = Math.max(worstPosition, Math.hypot(...frame.position.map((x, c) => x - ref.position[c])));
      worstOrientation = Math.max(worstOrientation, quaternionDistance(frame.orientation, ref.orientation));
    });
    expect(worstPosition).toBeLessThan(1e-3);
    expect(worstOrientation).toBeLessThan(1e-3);
    // It moves: after one second the body has fallen.
    const last = fast.frames[fast.frames.length - 1];
    expect(last.position[1]).toBeLessThan(design.initial.position[1]);
  });
});

describe('sphere preset', () => {
  it('reaches the analytic terminal speed sqrt(2 m g / (rho C_D pi r^2)) for its own C_D, within 1%', async () => {
    const sphere = presets.get('sphere')!;
    const trajectory = simulateDesign(core, sphere, {
      contactVertices: await contactVertices(core, publicAssets, sphere),
    });
    expect(trajectory.end).toBe('ground');
    const last = trajectory.frames[trajectory.frames.length - 1];
    // The drag area C_D pi r^2 of the sphere's own field, at the wind it falls through.
    const field = core.fieldEval(sphere.degree, sphere.force.coefficients.flat(), last.windDirection);
    const dragArea = Math.hypot(field[0], field[1], field[2]);
    const g = Math.hypot(...sphere.gravity);
    const analytic = Math.sqrt((2 * sphere.body.mass * g) / (sphere.air.density * dragArea));
    const speed = Math.hypot(...last.velocity);
    expect(Math.abs(speed - analytic) / analytic).toBeLessThan(0.01);
    // Isotropic drag: the force is along the wind, so the fall stays close to vertical (the
    // N = 30 fit from 500 samples rings between samples: a few cm of drift over 10 m).
    const height = sphere.initial.position[1] - sphere.sim.ground;
    expect(Math.hypot(last.position[0], last.position[2])).toBeLessThan(0.02 * height);
  });
});

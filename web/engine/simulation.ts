// A design's falling motion: the core's simulation inputs packed from the design (layout of
// hedgehog_api.h) and its frames unpacked into the trajectory of formats.md.
import type { HedgehogCore, SimulationResult } from '../core/core.js';
import { SIM_PARAMS } from '../core/core.js';
import { framesFromFlat } from '../design/trajectory.js';
import type { Trajectory } from '../design/trajectory.js';
import type { Design } from '../design/types.js';
import { flat } from './fields.js';

export function simulationParams(design: Design): Float64Array {
  const { body, air, initial, sim } = design;
  const p = new Float64Array(SIM_PARAMS);
  p[0] = body.mass;
  p.set(body.inertia.flat(), 1);
  p[10] = air.density;
  p.set(air.wind, 11);
  p.set(air.rotationalDrag, 14);
  p.set(design.gravity, 17);
  p.set(initial.position, 20);
  p.set(initial.orientation, 23);
  p.set(initial.velocity, 27);
  p.set(initial.angularVelocity, 30);
  p[33] = sim.duration;
  p[34] = sim.dt;
  p[35] = sim.fps;
  p[36] = sim.ground;
  return p;
}

export interface SimulateOptions {
  /** Body-frame mesh vertices for ground contact (none: the centre of mass). */
  contactVertices?: Float64Array;
  /** Evaluate the fields exactly at every stage instead of the fast path. */
  exact?: boolean;
  /** Override of the packed parameters (the ensemble perturbs starts this way). */
  params?: Float64Array;
}

export function simulateRaw(core: HedgehogCore, design: Design, options: SimulateOptions = {}) {
  return core.simulate({
    params: options.params ?? simulationParams(design),
    degree: design.degree,
    force: flat(design.force.coefficients),
    torque: flat(design.torque.coefficients),
    contactVertices: options.contactVertices,
    exact: options.exact,
  });
}

export function toTrajectory(design: Design, result: SimulationResult): Trajectory {
  return {
    format: 'hedgehog-trajectory',
    version: 1,
    fps: design.sim.fps,
    end: result.end,
    frames: framesFromFlat(result.frames, result.frameCount),
  };
}

export function simulateDesign(
  core: HedgehogCore,
  design: Design,
  options: SimulateOptions = {},
): Trajectory {
  return toTrajectory(design, simulateRaw(core, design, options));
}

// A design's falling motion: the core's simulation input packed from the design (the layout
// of sim-layout.ts, generated into the core's sim_layout.h) and its frames unpacked into the
// trajectory of formats.md.
import type { ContactSet, HedgehogCore, SimulationResult } from '../core/core.js';
import { packSimulation } from '../design/layout-values.js';
import { framesFromFlat } from '../design/trajectory.js';
import type { Trajectory } from '../design/trajectory.js';
import type { Design } from '../design/types.js';
import { flat } from './fields.js';

/** The packed simulation block of a design (every SIM_FIELDS key at its offset). */
export function simulationParams(design: Design): Float64Array {
  return packSimulation(design);
}

export interface SimulateOptions {
  /** Body-frame mesh vertices for ground contact (none: the centre of mass). */
  contactVertices?: Float64Array;
  /** Evaluate the fields exactly at every stage instead of the fast path. */
  exact?: boolean;
  /** The set a settling fall also lands on (a scene's, HedgehogCore.createSet). */
  set?: ContactSet;
}

export function simulateRaw(core: HedgehogCore, design: Design, options: SimulateOptions = {}) {
  return core.simulate({
    params: simulationParams(design),
    degree: design.degree,
    force: flat(design.force.coefficients),
    torque: flat(design.torque.coefficients),
    contactVertices: options.contactVertices,
    exact: options.exact,
    set: options.set,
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

// One fall of a design for the steering solvers, as cheap as the core makes it: the packed
// simulation block and the flat coefficients prepared once, the starts (and the fields, for
// `follow`) swapped in per evaluation. The same simulation as `hedgehog simulate` (the
// default, fast path of simulateDesign), so a solution found here is the fall the design
// file gives.
import type { HedgehogCore, SimulationResult } from '../core/core.js';
import { SIM_OFFSETS } from '../design/sim-layout.js';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';
import type { Design, InitialState } from '../design/types.js';
import { packSimulation } from '../design/layout-values.js';
import { flat } from './fields.js';

/** Where a fall touched the ground: the centre of mass (world, m) and the time (s). */
export interface GroundHit {
  x: number;
  z: number;
  t: number;
}

/** A design's fall with its start and fields replaceable per run. */
export class FallRunner {
  private readonly params: Float64Array;
  private force: Float64Array;
  private torque: Float64Array;

  constructor(
    private readonly core: HedgehogCore,
    readonly design: Design,
    private readonly contactVertices: Float64Array | undefined,
  ) {
    this.params = packSimulation(design);
    this.force = flat(design.force.coefficients);
    this.torque = flat(design.torque.coefficients);
  }

  /** The fall from `initial` (and `seed` for the gusts, where given). */
  run(initial: InitialState, options: { seed?: number; duration?: number } = {}): SimulationResult {
    const p = this.params.slice();
    p.set(initial.position, SIM_OFFSETS['initial.position']);
    p.set(initial.orientation, SIM_OFFSETS['initial.orientation']);
    p.set(initial.velocity, SIM_OFFSETS['initial.velocity']);
    p.set(initial.angularVelocity, SIM_OFFSETS['initial.angularVelocity']);
    if (options.seed !== undefined) p[SIM_OFFSETS['air.gust.seed']] = options.seed;
    if (options.duration !== undefined) p[SIM_OFFSETS['sim.duration']] = options.duration;
    return this.core.simulate({
      params: p,
      degree: this.design.degree,
      force: this.force,
      torque: this.torque,
      contactVertices: this.contactVertices,
    });
  }

  /** Flat K×3 coefficients to simulate with from now on (follow's trial fields). */
  setFields(force: Float64Array, torque: Float64Array): void {
    this.force = force;
    this.torque = torque;
  }
}

/** The ground contact of a fall (or, for a settled fall, where it came to rest); null where it
 *  ended otherwise (duration, diverged). */
export function groundHit(result: SimulationResult): GroundHit | null {
  if ((result.end !== 'ground' && result.end !== 'rest') || result.frameCount === 0) return null;
  const o = (result.frameCount - 1) * FRAME_STRIDE;
  const p = o + FRAME_OFFSETS.position;
  return { x: result.frames[p], z: result.frames[p + 2], t: result.frames[o + FRAME_OFFSETS.t] };
}

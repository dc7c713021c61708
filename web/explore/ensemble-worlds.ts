// The Variations view's worlds: the design dropped from perturbed starts (engine/perturb.ts,
// the starts `hedgehog ensemble` uses for the same seed and spreads), each world's frames
// kept for the trails and the plots' band, its landing, and the spread of the landings
// (engine/ensemble-run.ts landingSpread: radius_50, radius_90). One FallRunner: the packed
// block and the coefficients are prepared once, only the start changes per world.
import type { HedgehogCore } from '../core/core.js';
import { FRAME_STRIDE } from '../design/trajectory.js';
import { landingSpread } from '../engine/ensemble-run.js';
import { perturbedStarts, seededRandom } from '../engine/perturb.js';
import { FallRunner, groundHit } from '../engine/fall-runner.js';
import type { GroundHit } from '../engine/fall-runner.js';
import type { LandingSpread } from '../engine/ensemble-run.js';
import type { StartSpread } from '../engine/perturb.js';
import type { Design, InitialState } from '../design/types.js';

/** Mixed into the seed of the gust seeds' generator, so the starts' draws stay as they are. */
const GUST_STREAM = 0x5bd1e995;

export const MAX_WORLDS = 256;

export interface EnsembleSpread extends StartSpread {
  /** Each world also gets its own gust seed (only where the design has gusts). */
  gusts: boolean;
}

export interface EnsembleArgs {
  count: number;
  /** The generator's seed: another seed, other worlds. */
  seed: number;
  spread: EnsembleSpread;
}

export interface EnsembleAnswer {
  count: number;
  fps: number;
  /** Every world's frames one after another (FRAME_STRIDE doubles a frame). */
  frames: Float64Array;
  /** World i's frames are offsets[i] ≤ frame < offsets[i + 1]. */
  offsets: Int32Array;
  starts: InitialState[];
  gustSeeds: number[];
  landings: (GroundHit | null)[];
  spread: LandingSpread;
  /** The mean landing point of the worlds that land. */
  centre: { x: number; z: number } | null;
  ms: number;
}

/** The design of the worlds and its contact vertices (the solve worker's SolveInput). */
export interface WorldsInput {
  design: Design;
  contactVertices: Float64Array | null;
}

/** The worlds of `args` for the design of `input`; `check` runs before every fall. */
export function ensembleWorlds(
  core: HedgehogCore,
  input: WorldsInput,
  args: EnsembleArgs,
  check: () => void = () => undefined,
): EnsembleAnswer {
  const began = performance.now();
  const { design } = input;
  if (!Number.isInteger(args.count) || args.count < 1 || args.count > MAX_WORLDS) {
    throw new RangeError(`worlds: ${args.count}, must be an integer in [1, ${MAX_WORLDS}]`);
  }
  const starts = perturbedStarts(design.initial, args.count, args.seed, args.spread);
  const gusty = design.air.gust.intensity.some((s) => s > 0);
  const nextSeed = seededRandom((args.seed ^ GUST_STREAM) >>> 0);
  const gustSeeds = starts.map((_, i) =>
    i > 0 && gusty && args.spread.gusts ? Math.floor(nextSeed() * 2 ** 32) : design.air.gust.seed,
  );
  const runner = new FallRunner(core, design, input.contactVertices ?? undefined);
  const parts: Float64Array[] = [];
  const offsets = new Int32Array(args.count + 1);
  const landings: (GroundHit | null)[] = [];
  starts.forEach((initial, i) => {
    check();
    const fall = runner.run(initial, { seed: gustSeeds[i] });
    parts.push(fall.frames.subarray(0, fall.frameCount * FRAME_STRIDE));
    offsets[i + 1] = offsets[i] + fall.frameCount;
    landings.push(groundHit(fall));
  });
  const frames = new Float64Array(offsets[args.count] * FRAME_STRIDE);
  parts.forEach((part, i) => frames.set(part, offsets[i] * FRAME_STRIDE));
  const landed = landings.filter((l): l is GroundHit => l !== null);
  const centre = landed.length
    ? {
        x: landed.reduce((s, l) => s + l.x, 0) / landed.length,
        z: landed.reduce((s, l) => s + l.z, 0) / landed.length,
      }
    : null;
  return {
    count: args.count,
    fps: design.sim.fps,
    frames,
    offsets,
    starts,
    gustSeeds,
    landings,
    spread: landingSpread(landed),
    centre,
    ms: performance.now() - began,
  };
}

/** The params entry's `set` that makes world i's start the design's. */
export function adoptionSet(answer: EnsembleAnswer, i: number): Record<string, unknown> {
  const start = answer.starts[i];
  return {
    'initial.orientation': start.orientation,
    'initial.velocity': start.velocity,
    'initial.angularVelocity': start.angularVelocity,
    'air.gust.seed': answer.gustSeeds[i],
  };
}

// The many-worlds ensemble of formats.md (`hedgehog ensemble`): the design dropped from
// perturbed starts (engine/perturb.ts), each fall described by its motion statistics, and
// the spread of the landings. Every member is an ordinary design fall (simulateDesign).
import type { HedgehogCore } from '../core/core.js';
import { motionStats } from '../design/stats.js';
import type { Landing, MotionStats } from '../design/stats.js';
import type { Design, InitialState } from '../design/types.js';
import { perturbedStarts } from './perturb.js';
import type { StartSpread } from './perturb.js';
import { simulateDesign } from './simulation.js';
import type { SimulateOptions } from './simulation.js';

export interface EnsembleMember {
  initial: InitialState;
  stats: MotionStats;
}

export interface LandingSpread {
  /** m, around the members' mean landing point; null where no member lands. */
  radius_50: number | null;
  radius_90: number | null;
  /** s, over the members that land; null where none does. */
  landing_time: { min: number; median: number; max: number } | null;
}

export interface EnsembleResult extends LandingSpread {
  members: EnsembleMember[];
}

export interface EnsembleOptions {
  count: number;
  seed: number;
  spread: StartSpread;
  /** As for simulateDesign (contact vertices, exact path). */
  simulate?: SimulateOptions;
}

/**
 * The smallest radius about the mean landing point that holds at least the fraction q of the
 * landings: the ⌈q·n⌉-th smallest distance.
 */
function radiusHolding(sortedDistances: readonly number[], q: number): number {
  const k = Math.max(1, Math.ceil(q * sortedDistances.length));
  return sortedDistances[k - 1];
}

function median(sorted: readonly number[]): number {
  const n = sorted.length;
  return n % 2 === 1 ? sorted[(n - 1) / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

/** Radii holding half and 90% of the landings, and the landing times (formats.md). */
export function landingSpread(landings: readonly Landing[]): LandingSpread {
  if (landings.length === 0) return { radius_50: null, radius_90: null, landing_time: null };
  const n = landings.length;
  const cx = landings.reduce((s, l) => s + l.x, 0) / n;
  const cz = landings.reduce((s, l) => s + l.z, 0) / n;
  const distances = landings.map((l) => Math.hypot(l.x - cx, l.z - cz)).sort((a, b) => a - b);
  const times = landings.map((l) => l.t).sort((a, b) => a - b);
  return {
    radius_50: radiusHolding(distances, 0.5),
    radius_90: radiusHolding(distances, 0.9),
    landing_time: { min: times[0], median: median(times), max: times[n - 1] },
  };
}

/** The ensemble: member 0 is the design's own start, the others perturbed (perturbedStarts). */
export function runEnsemble(
  core: HedgehogCore,
  design: Design,
  options: EnsembleOptions,
): EnsembleResult {
  const starts = perturbedStarts(design.initial, options.count, options.seed, options.spread);
  const members = starts.map((initial) => {
    const member: Design = { ...design, initial };
    return { initial, stats: motionStats(simulateDesign(core, member, options.simulate), member) };
  });
  const landings = members.flatMap((m) => (m.stats.landing ? [m.stats.landing] : []));
  return { members, ...landingSpread(landings) };
}

// "Land here" (issue 10): a start whose fall lands within `tol` of a point on the ground (and
// within TIME_TOLERANCE of a time, where given), found by changing only the free quantities
// of start-space.ts. Falls are chaotic, so the method is global, then local:
//  1. the design's own start, then a round of many worlds: random starts over the free space
//     at three spreads, each also turned about the vertical through the release point so that
//     its landing points at the target (exact where the wind is calm, which leaves only the
//     distance to find);
//  2. damped Gauss–Newton (least-squares.ts) on the landing point from the best few;
//  3. further rounds until a start lands, the budget is spent, or two rounds in a row bring
//     the closest landing no nearer (unreachable).
// The answer is one `params` history entry; docs/steering.md has the reasons and figures.
import type { HedgehogCore } from '../core/core.js';
import { InputError } from '../design/errors.js';
import type { Design, InitialState, ParamsEntry } from '../design/types.js';
import { seededRandom } from '../engine/perturb.js';
import { appendEntries, paramsEntryFor } from './append.js';
import { EvaluationBudget } from './budget.js';
import type { SolveControl } from './budget.js';
import { FallRunner, groundHit } from '../engine/fall-runner.js';
import type { GroundHit } from '../engine/fall-runner.js';
import { levenbergMarquardt } from './least-squares.js';
import { FREE_QUANTITIES, StartSpace } from './start-space.js';
import type { FreeQuantity } from './start-space.js';

/** s: a landing time within this of the asked time counts. */
export const TIME_TOLERANCE = 0.1;
/** m: the default distance tolerance. */
export const DEFAULT_TOLERANCE = 0.02;
/** Falls one solve may simulate by default. */
export const DEFAULT_MAX_EVALUATIONS = 1500;

const SAMPLES_PER_ROUND = 24;
const SPREADS = [0.25, 0.5, 1];
const REFINED_PER_ROUND = 3;
const LM_ITERATIONS = 12;

export interface LandTarget {
  /** World, m. */
  x: number;
  z: number;
  /** s after the release, optional. */
  time?: number;
}

export interface LandOptions extends SolveControl {
  /** The quantities that may change (default: all four). */
  free?: readonly FreeQuantity[];
  /** m (default 2 cm). */
  tol?: number;
  maxEvaluations?: number;
  /** The many-worlds generator's seed (default 1): the same seed, the same solve. */
  seed?: number;
  /** Body-frame contact vertices (the design's mesh), as for simulateDesign. */
  contactVertices?: Float64Array;
}

export interface LandResult {
  /** Whether a start lands within tol (and TIME_TOLERANCE). */
  reached: boolean;
  /** The closest landing found (null where no fall touched the ground). */
  landing: GroundHit | null;
  /** m, horizontal distance of that landing from the target. */
  miss: number;
  /** s, landing time minus the asked time (null without one). */
  timeMiss: number | null;
  /** Falls simulated. */
  evaluations: number;
  /** The start of the closest landing, and the gust seed it used. */
  initial: InitialState;
  seed: number;
  /** The params history entry of that start (null where it is the design's own). */
  entry: ParamsEntry | null;
  /** Things the user should know (a free quantity that changes nothing). */
  notes: string[];
}

interface Candidate {
  u: Float64Array;
  seed: number;
  hit: GroundHit;
  score: number;
}

function checkTarget(target: LandTarget, tol: number): void {
  if (!Number.isFinite(target.x) || !Number.isFinite(target.z)) {
    throw new InputError('--at: X and Z must be finite numbers', '--at');
  }
  if (target.time !== undefined && !(Number.isFinite(target.time) && target.time > 0)) {
    throw new InputError(`--time ${target.time}: must be a positive number of seconds`, '--time');
  }
  if (!(Number.isFinite(tol) && tol > 0)) {
    throw new InputError(`--tol ${tol}: must be a positive distance in m`, '--tol');
  }
}

/** The horizontal heading of (x, z): atan2(x, z), as turnAboutVertical turns it. */
function heading(x: number, z: number): number {
  return Math.atan2(x, z);
}

/** A start whose fall lands at the target (or the closest found): see the file's head. */
export function solveLanding(
  core: HedgehogCore,
  design: Design,
  target: LandTarget,
  options: LandOptions = {},
): LandResult {
  const tol = options.tol ?? DEFAULT_TOLERANCE;
  checkTarget(target, tol);
  const free = options.free ?? FREE_QUANTITIES;
  const notes: string[] = [];
  const gusty = design.air.gust.intensity.some((s) => s > 0);
  if (free.includes('wind-seed') && !gusty) {
    notes.push(
      'wind-seed: the design has no gusts (air.gust.intensity 0): its seed changes nothing',
    );
  }
  const seedFree = free.includes('wind-seed') && gusty;
  const space = new StartSpace(design.initial, free);
  const runner = new FallRunner(core, design, options.contactVertices);
  const budget = new EvaluationBudget(options.maxEvaluations ?? DEFAULT_MAX_EVALUATIONS, options);
  const timeWeight = tol / TIME_TOLERANCE;
  const withTime = target.time !== undefined;
  const release = design.initial.position;

  const residual = (hit: GroundHit): Float64Array => {
    const r = [hit.x - target.x, hit.z - target.z];
    if (withTime) r.push(timeWeight * (hit.t - (target.time as number)));
    return Float64Array.from(r);
  };
  const within = (r: Float64Array) =>
    Math.hypot(r[0], r[1]) <= tol && (!withTime || Math.abs(r[2]) <= tol);
  const scoreOf = (r: Float64Array) => Math.hypot(...r);

  let best: Candidate | null = null;
  let bestInitial: InitialState = design.initial;
  const evaluate = (u: Float64Array, seed: number): Candidate | null => {
    budget.check();
    const initial = space.initial(u);
    const hit = groundHit(runner.run(initial, { seed }));
    const score = hit ? scoreOf(residual(hit)) : Infinity;
    budget.spent(score);
    if (!hit) return null;
    const candidate = { u, seed, hit, score };
    if (!best || score < best.score) {
      best = candidate;
      bestInitial = initial;
    }
    return candidate;
  };
  const reached = () => best !== null && within(residual(best.hit));

  const next = seededRandom(options.seed ?? 1);
  const ownSeed = design.air.gust.seed;
  evaluate(new Float64Array(space.size), ownSeed);
  const pool: Candidate[] = [];
  let stale = 0;
  while (!reached() && !budget.exhausted && stale < 2 && (space.size > 0 || seedFree)) {
    const before = (best as Candidate | null)?.score ?? Infinity;
    budget.phase = 'sample';
    for (let i = 0; i < SAMPLES_PER_ROUND && !reached() && !budget.exhausted; i++) {
      const seed = seedFree ? Math.floor(next() * 2 ** 32) : ownSeed;
      const sampled = evaluate(space.sample(next, SPREADS[i % SPREADS.length]), seed);
      if (!sampled) continue;
      pool.push(sampled);
      const ox = sampled.hit.x - release[0];
      const oz = sampled.hit.z - release[2];
      const gx = target.x - release[0];
      const gz = target.z - release[2];
      if (space.size === 0 || Math.hypot(ox, oz) < 1e-9 || Math.hypot(gx, gz) < 1e-9) continue;
      if (reached() || budget.exhausted) break;
      const turned = evaluate(space.turned(sampled.u, heading(gx, gz) - heading(ox, oz)), seed);
      if (turned) pool.push(turned);
    }
    budget.phase = 'refine';
    pool.sort((a, b) => a.score - b.score);
    const starts = pool.splice(0, REFINED_PER_ROUND);
    for (const start of starts) {
      if (reached() || budget.exhausted || space.size === 0) break;
      const problem = {
        residual: (u: Float64Array) => {
          const c = evaluate(u, start.seed);
          return c ? residual(c.hit) : null;
        },
        project: (u: Float64Array) => space.project(u),
        steps: space.steps(),
        done: within,
        canSpend: () => !budget.exhausted,
      };
      levenbergMarquardt(problem, start.u, residual(start.hit), {
        maxIterations: LM_ITERATIONS,
      });
    }
    const after = (best as Candidate | null)?.score ?? Infinity;
    stale = after < before * 0.99 ? 0 : stale + 1;
  }

  const found = best as Candidate | null;
  const r = found ? residual(found.hit) : null;
  const set: Record<string, unknown> = {};
  if (free.includes('tilt')) set['initial.orientation'] = bestInitial.orientation;
  if (free.includes('spin')) set['initial.angularVelocity'] = bestInitial.angularVelocity;
  if (free.includes('throw')) set['initial.velocity'] = bestInitial.velocity;
  if (seedFree) set['air.gust.seed'] = found?.seed ?? ownSeed;
  return {
    reached: reached(),
    landing: found?.hit ?? null,
    miss: r ? Math.hypot(r[0], r[1]) : Infinity,
    timeMiss: found && withTime ? found.hit.t - (target.time as number) : null,
    evaluations: budget.used,
    initial: bestInitial,
    seed: found?.seed ?? ownSeed,
    entry: paramsEntryFor(design, set),
    notes,
  };
}

/** The design with the landing's params entry appended (unchanged where it has none). */
export function landedDesign(core: HedgehogCore, design: Design, result: LandResult): Design {
  if (!result.reached) throw new Error('landedDesign: the target was not reached');
  return appendEntries(core, design, [], result.entry);
}

// "Follow a path" (issue 10; OmniAD's inverse step): fit the fields and the start of a design
// so that its fall follows a target motion, the answer expressed as ordinary history entries
// (model.md field edits and at most one `params` entry) so it stays editable and shareable.
// The unknowns are a few smooth edits and the start:
//  - the force field's arrows in `regions` brush regions along the fall's wind directions
//    (field-regions.ts), each scaled (factor e^s) and turned (rotation vector r): the loads
//    the fall actually feels, and nothing else;
//  - the start: position = the path's first point, velocity (fitted), orientation = the
//    path's first quaternion where it has one, else the design's tilted (fitted).
// The RMS distance between the fall and the path at the path's times (the fall resting where
// it landed after touching the ground) is minimised by damped Gauss–Newton with forward
// differences over the simulation (least-squares.ts). docs/steering.md has the choices.
import type { HedgehogCore } from '../core/core.js';
import type { SimulationResult } from '../core/core.js';
import { SIM_FIELDS } from '../design/sim-layout.js';
import { FRAME_OFFSETS, FRAME_STRIDE } from '../design/trajectory.js';
import type { Design, FieldEdit, InitialState, ParamsEntry, Quat, Vec3 } from '../design/types.js';
import { normalisedOrNull } from '../design/unit-vectors.js';
import { DesignDocument } from '../engine/design-document.js';
import { fieldsAfter, paramsEntryFor } from './append.js';
import { EvaluationBudget } from './budget.js';
import type { SolveControl } from './budget.js';
import { FallRunner } from '../engine/fall-runner.js';
import { levenbergMarquardt } from './least-squares.js';
import { regionsAlong } from './field-regions.js';
import type { BrushRegion } from './field-regions.js';
import { checkPathStart } from './path-csv.js';
import type { TargetPath } from './path-csv.js';
import { multiplyQuaternions as multiply } from '../design/orientation.js';

export const FOLLOW_DEFAULTS = {
  /** Brush regions of the force field. */
  regions: 3,
  /** Their radius, rad (26°). */
  regionRadius: 0.45,
  /** Falls one fit may simulate. */
  maxEvaluations: 3000,
  /** Rows of the path the fit compares (evenly spaced; the RMS reported uses all). */
  fitRows: 240,
  /** Gauss–Newton iterations. */
  iterations: 40,
} as const;

/** Bounds of the unknowns: |s| (log scale), |r| (rad), |Δv| per axis (m/s), tilt (rad). */
const BOUNDS = { logScale: 3, rotation: Math.PI / 2, velocity: 5, tilt: Math.PI / 3 } as const;
const STEP = 1e-3;

export interface FollowOptions extends SolveControl {
  contactVertices?: Float64Array;
  regions?: number;
  regionRadius?: number;
  maxEvaluations?: number;
  fitRows?: number;
}

export interface FollowResult {
  /** m, RMS distance over every row of the path: the design as given, and as fitted. */
  rmsBefore: number;
  rmsAfter: number;
  evaluations: number;
  /** The entries appended (field edits, then the params entry where there is one). */
  edits: FieldEdit[];
  params: ParamsEntry | null;
  design: Design;
}

/** Position of a fall at time τ (s after its first frame): interpolated, held after its end. */
function positionAt(result: SimulationResult, fps: number, tau: number, out: number[]): void {
  const f = result.frames;
  const last = result.frameCount - 1;
  const time = (i: number) => f[i * FRAME_STRIDE + FRAME_OFFSETS.t];
  const position = (i: number, k: number) => f[i * FRAME_STRIDE + FRAME_OFFSETS.position + k];
  if (tau >= time(last) || last === 0) {
    for (let k = 0; k < 3; k++) out[k] = position(last, k);
    return;
  }
  let i = Math.min(last - 1, Math.max(0, Math.floor(tau * fps)));
  while (i > 0 && time(i) > tau) i--;
  while (i < last - 1 && time(i + 1) <= tau) i++;
  const t0 = time(i);
  const t1 = time(i + 1);
  const a = t1 > t0 ? (tau - t0) / (t1 - t0) : 0;
  for (let k = 0; k < 3; k++) {
    const p0 = position(i, k);
    out[k] = p0 + a * (position(i + 1, k) - p0);
  }
}

/** Per-row differences fall − path at `rows`, scaled so that their norm is the RMS distance. */
function pathResidual(
  result: SimulationResult,
  fps: number,
  path: TargetPath,
  rows: readonly number[],
): Float64Array {
  const r = new Float64Array(3 * rows.length);
  const p = [0, 0, 0];
  const scale = 1 / Math.sqrt(rows.length);
  rows.forEach((row, j) => {
    positionAt(result, fps, path.t[row] - path.t[0], p);
    for (let k = 0; k < 3; k++) r[3 * j + k] = scale * (p[k] - path.position[3 * row + k]);
  });
  return r;
}

function rms(r: Float64Array): number {
  let s = 0;
  for (const x of r) s += x * x;
  return Math.sqrt(s);
}

function evenlySpaced(count: number, most: number): number[] {
  if (count <= most) return Array.from({ length: count }, (_, i) => i);
  return Array.from({ length: most }, (_, j) => Math.round((j * (count - 1)) / (most - 1)));
}

/** The rotation by the rotation vector r (rad, world frame). */
function rotation(r: Vec3): Quat {
  const angle = Math.hypot(...r);
  if (angle === 0) return [0, 0, 0, 1];
  const s = Math.sin(angle / 2) / angle;
  return [r[0] * s, r[1] * s, r[2] * s, Math.cos(angle / 2)];
}

/** The unknowns, their meaning, and the entries they give. */
class FollowModel {
  readonly size: number;
  private readonly fitTilt: boolean;

  constructor(
    private readonly design: Design,
    private readonly regions: readonly BrushRegion[],
    private readonly start: InitialState,
    orientationGiven: boolean,
  ) {
    this.fitTilt = !orientationGiven;
    this.size = 4 * regions.length + 3 + (this.fitTilt ? 2 : 0);
  }

  /** Field edits of x: per region a scale and a rotation, where they change anything. */
  edits(x: ArrayLike<number>): FieldEdit[] {
    const out: FieldEdit[] = [];
    this.regions.forEach((region, j) => {
      const s = x[4 * j];
      const r: Vec3 = [x[4 * j + 1], x[4 * j + 2], x[4 * j + 3]];
      const angle = Math.hypot(...r);
      const brush = { indices: region.indices, weights: region.weights };
      if (s !== 0) out.push({ field: 'force', op: 'scale', ...brush, factor: Math.exp(s) });
      if (angle > 0) {
        const axis = r.map((c) => c / angle) as Vec3;
        out.push({ field: 'force', op: 'rotate', ...brush, axis, angle });
      }
    });
    return out;
  }

  initial(x: ArrayLike<number>): InitialState {
    const k = 4 * this.regions.length;
    const initial = structuredClone(this.start);
    initial.velocity = this.start.velocity.map((v, i) => v + x[k + i]) as Vec3;
    if (this.fitTilt) {
      const q = multiply(rotation([x[k + 3], 0, x[k + 4]]), this.start.orientation);
      initial.orientation = normalisedOrNull(q) ?? this.start.orientation;
    }
    return initial;
  }

  project(x: Float64Array): Float64Array {
    const out = x.slice();
    const clamp = (i: number, b: number) => (out[i] = Math.min(b, Math.max(-b, out[i])));
    this.regions.forEach((_, j) => {
      clamp(4 * j, BOUNDS.logScale);
      const r = Math.hypot(out[4 * j + 1], out[4 * j + 2], out[4 * j + 3]);
      if (r > BOUNDS.rotation) for (let c = 1; c < 4; c++) out[4 * j + c] *= BOUNDS.rotation / r;
    });
    const k = 4 * this.regions.length;
    for (let i = 0; i < 3; i++) clamp(k + i, BOUNDS.velocity);
    if (this.fitTilt) {
      const t = Math.hypot(out[k + 3], out[k + 4]);
      if (t > BOUNDS.tilt) for (let c = 3; c < 5; c++) out[k + c] *= BOUNDS.tilt / t;
    }
    return out;
  }

  /** The params entry's keys for x (the start, and a duration long enough for the path). */
  paramsSet(x: ArrayLike<number>, duration: number): Record<string, unknown> {
    const initial = this.initial(x);
    const set: Record<string, unknown> = {
      'initial.position': initial.position,
      'initial.velocity': initial.velocity,
      'initial.orientation': initial.orientation,
    };
    if (duration > this.design.sim.duration) set['sim.duration'] = duration;
    return set;
  }
}

/** The largest run a design allows (sim.duration's upper limit). */
const MAX_DURATION = SIM_FIELDS.find((f) => f.key === 'sim.duration')?.max ?? 3600;

/** The design fitted to follow `path` (see the file's head). */
export function followPath(
  core: HedgehogCore,
  design: Design,
  path: TargetPath,
  options: FollowOptions = {},
): FollowResult {
  checkPathStart(path, design.sim.ground);
  const fps = design.sim.fps;
  const span = path.t[path.rows - 1] - path.t[0];
  // A run long enough for the path, ending on a frame after its last time.
  const needed = Math.min(MAX_DURATION, (Math.ceil(span * fps) + 1) / fps);
  const allRows = Array.from({ length: path.rows }, (_, i) => i);
  const fitRows = evenlySpaced(path.rows, options.fitRows ?? FOLLOW_DEFAULTS.fitRows);
  const budget = new EvaluationBudget(
    options.maxEvaluations ?? FOLLOW_DEFAULTS.maxEvaluations,
    options,
  );
  const runner = new FallRunner(core, design, options.contactVertices);
  const run = (initial: InitialState) => runner.run(initial, { duration: needed });

  // Before: the design as it is (its own duration).
  budget.check();
  const before = runner.run(design.initial, {
    duration: Math.min(design.sim.duration, needed),
  });
  const rmsBefore = rms(pathResidual(before, fps, path, allRows));
  budget.spent(rmsBefore);

  // The start the path gives, and the fall from it on the design's own fields.
  const q0 = path.orientation
    ? (Array.from(path.orientation.subarray(0, 4)) as Quat)
    : design.initial.orientation;
  const start: InitialState = {
    ...structuredClone(design.initial),
    position: Array.from(path.position.subarray(0, 3)) as Vec3,
    orientation: normalisedOrNull(q0) ?? design.initial.orientation,
  };
  budget.check();
  const fromStart = run(start);
  budget.spent(rms(pathResidual(fromStart, fps, path, allRows)));
  const winds: number[] = [];
  for (let i = 0; i < fromStart.frameCount; i++) {
    const o = i * FRAME_STRIDE + FRAME_OFFSETS.windDirection;
    winds.push(fromStart.frames[o], fromStart.frames[o + 1], fromStart.frames[o + 2]);
  }
  const samples = core.samples(design.samples);
  const regions = regionsAlong(
    samples,
    Float64Array.from(winds),
    options.regions ?? FOLLOW_DEFAULTS.regions,
    options.regionRadius ?? FOLLOW_DEFAULTS.regionRadius,
  );
  const model = new FollowModel(design, regions, start, path.orientation !== null);
  // Trials start from the fields the owner replays, as the committed entries will.
  const document = DesignDocument.fromDesign(core, design);
  const baseFields = document.fieldsAt();
  const simulate = (x: ArrayLike<number>) => {
    const fields = fieldsAfter(core, design, baseFields, model.edits(x));
    runner.setFields(fields.force.coefficients, fields.torque.coefficients);
    return run(model.initial(x));
  };

  budget.phase = 'fit';
  const residual = (x: Float64Array): Float64Array | null => {
    budget.check();
    const result = simulate(x);
    if (result.end === 'diverged') {
      budget.spent(Infinity);
      return null;
    }
    const r = pathResidual(result, fps, path, fitRows);
    budget.spent(rms(r));
    return r;
  };
  const x0 = new Float64Array(model.size);
  const r0 = residual(x0);
  let x: Float64Array = x0;
  if (r0) {
    const fit = levenbergMarquardt(
      {
        residual,
        project: (v) => model.project(v),
        steps: new Float64Array(model.size).fill(STEP),
        done: (r) => rms(r) <= 1e-3,
        canSpend: () => !budget.exhausted,
      },
      x0,
      r0,
      { maxIterations: FOLLOW_DEFAULTS.iterations, marquardt: true },
    );
    x = fit.x;
  }

  const edits = model.edits(x);
  const params = paramsEntryFor(design, model.paramsSet(x, needed));
  document.commit(params ? [...edits, params] : edits);
  const fitted = document.designAt();
  // After: the fitted design's own fall (its keys as written), over every row.
  const check = new FallRunner(core, fitted, options.contactVertices);
  const after = check.run(fitted.initial, { duration: needed });
  return {
    rmsBefore,
    rmsAfter: rms(pathResidual(after, fps, path, allRows)),
    evaluations: budget.used + 1,
    edits: fitted.history.slice(
      design.history.length,
      design.history.length + edits.length,
    ) as FieldEdit[],
    params,
    design: fitted,
  };
}

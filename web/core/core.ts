// Typed access to the WebAssembly core: every call copies its inputs into the heap, runs one
// C function and copies the results out (never views of the heap, which can move), so the
// results are plain arrays that may be transferred to another thread.
import { SIM_OFFSETS, SIM_PARAM_COUNT } from '../design/sim-layout.js';
import { FRAME_STRIDE } from '../design/trajectory.js';
import type { HedgehogWasm, Ptr } from './wasm-module.js';

/** Bad input refused by the core, with the core's own message. */
export class CoreError extends Error {
  override name = 'CoreError';
}

export const EDIT_OPS = { scale: 0, rotate: 1, set: 2, smooth: 3, reset: 4 } as const;
export type EditOpName = keyof typeof EDIT_OPS;

/**
 * The fit's priors as the core numbers them (hh_fit_prior, model.md "A smoother fit"): the
 * paper's w ≡ 1, or the degree weight w(l) = ((20 + l(l+1)) / 92)³.
 */
export const FIT_PRIORS = { paper: 0, smooth: 1 } as const;
export type FitPriorName = keyof typeof FIT_PRIORS;

/** Doubles in hh_simulate's parameter block (HH_SIM_PARAMS of sim_layout.h). */
export const SIM_PARAMS = SIM_PARAM_COUNT;
export const SIM_ENDS = ['duration', 'ground', 'diverged', 'rest'] as const;
export type SimEnd = (typeof SIM_ENDS)[number];

/** A triangle mesh: vertices x y z per row, triangles as three vertex indices. */
export interface TriangleMesh {
  vertices: Float64Array;
  triangles: Int32Array;
}

export interface EditRequest {
  op: EditOpName;
  /** scale: [factor]; rotate: [ax, ay, az, angle]; set: [x, y, z]; smooth: [strength]. */
  params: ArrayLike<number>;
  indices: ArrayLike<number>;
  weights?: ArrayLike<number>;
  /** K x 3 current coefficients and M x 3 current arrows (Y A). */
  coefficients: Float64Array;
  arrows: Float64Array;
  /** M x 3 arrows of the design's origin, needed by reset. */
  originArrows?: Float64Array;
}

export interface FieldState {
  coefficients: Float64Array;
  arrows: Float64Array;
}

export interface SimulationInput {
  /** SIM_PARAMS values in the layout of web/design/sim-layout.ts (sim_layout.h). */
  params: Float64Array;
  degree: number;
  force: Float64Array;
  torque: Float64Array;
  /** Body-frame vertices for ground contact; empty: the centre of mass. */
  contactVertices?: Float64Array;
  /** The set a settling run (sim.contact "settle") also lands on (createSet); none: the ground. */
  set?: ContactSet;
  exact?: boolean;
}

export interface SimulationResult {
  /** frameCount x FRAME_STRIDE values (design/trajectory.ts FRAME_OFFSETS), CSV order. */
  frames: Float64Array;
  frameCount: number;
  end: SimEnd;
  /** Why the run diverged (non-finite state or loads, or a speed above 1e3 m/s, and when). */
  note?: string;
}

/** Added-mass tensors of a mesh's equivalent ellipsoid (body frame, rows). */
export interface AddedMass {
  /** A, kg. */
  translational: number[][];
  /** B, kg m². */
  rotational: number[][];
}

export interface MassProperties {
  mass: number;
  centreOfMass: [number, number, number];
  inertia: number[][];
}

export interface MeshFields {
  force: Float64Array;
  torque: Float64Array;
  rotationalDrag: [number, number, number];
}

type Input = { data: ArrayLike<number>; int?: boolean } | null;

/** Fitters (factorisations for distinct λ) kept alive at once. */
const MAX_FITTERS = 6;

export class HedgehogCore {
  private readonly fitters = new Map<string, Fitter>();

  constructor(readonly wasm: HedgehogWasm) {}

  shCount(degree: number): number {
    return (degree + 1) * (degree + 1);
  }

  /** n x K basis values at n directions (x y z rows; normalised by the core). */
  shEval(degree: number, dirs: ArrayLike<number>, definition = false): Float64Array {
    const n = dirs.length / 3;
    const [out] = this.run([{ data: dirs }], [n * this.shCount(degree)], ([d], [o]) =>
      definition
        ? this.wasm._hh_sh_eval_definition(degree, d, n, o)
        : this.wasm._hh_sh_eval(degree, d, n, o),
    );
    return out;
  }

  /** n x 3 values of the field with coefficients (K x 3) at n directions. */
  fieldEval(
    degree: number,
    coefficients: ArrayLike<number>,
    dirs: ArrayLike<number>,
  ): Float64Array {
    const n = dirs.length / 3;
    this.expectLength('coefficients', coefficients, this.shCount(degree) * 3);
    const [out] = this.run([{ data: coefficients }, { data: dirs }], [n * 3], ([c, d], [o]) =>
      this.wasm._hh_field_eval(degree, c, d, n, o),
    );
    return out;
  }

  /** The M Fibonacci sample directions, M x 3. */
  samples(count: number): Float64Array {
    const [out] = this.run([], [count * 3], (_, [o]) => this.wasm._hh_samples(count, o));
    return out;
  }

  /**
   * The fitter for (M, N, λ, prior), kept for reuse: the most recently used MAX_FITTERS stay
   * alive (each holds a factorisation of several MB in the core), older ones are destroyed.
   */
  fitter(samples: number, degree: number, lambda: number, prior: FitPriorName = 'paper'): Fitter {
    const code = FIT_PRIORS[prior];
    if (code === undefined) throw new CoreError(`unknown fit prior "${String(prior)}"`);
    const key = `${samples}/${degree}/${lambda}/${prior}`;
    let fitter = this.fitters.get(key);
    if (fitter) {
      this.fitters.delete(key); // re-inserted below: the Map's order is the LRU order
    } else {
      const handle = this.wasm._hh_fitter_create(samples, degree, lambda, code);
      if (handle <= 0) throw new CoreError(this.lastError());
      fitter = new Fitter(this, handle, samples, degree, lambda, prior);
    }
    this.fitters.set(key, fitter);
    while (this.fitters.size > MAX_FITTERS) {
      const [oldestKey, oldest] = this.fitters.entries().next().value as [string, Fitter];
      this.fitters.delete(oldestKey);
      oldest.destroyed = true;
      this.wasm._hh_fitter_destroy(oldest.handle);
    }
    return fitter;
  }

  simulate(input: SimulationInput): SimulationResult {
    this.expectLength('params', input.params, SIM_PARAMS);
    const k3 = this.shCount(input.degree) * 3;
    this.expectLength('force coefficients', input.force, k3);
    this.expectLength('torque coefficients', input.torque, k3);
    const maxFrames = this.wasm._hh_sim_max_frames(
      input.params[SIM_OFFSETS['sim.duration']],
      input.params[SIM_OFFSETS['sim.fps']],
    );
    if (!(maxFrames > 0)) throw new CoreError(this.lastError() || 'bad duration or fps');
    const vertices = input.contactVertices ?? new Float64Array(0);
    if (input.set?.destroyed) throw new CoreError('set: used after it was destroyed');
    const set = input.set?.handle ?? 0;
    const [frames, count, end] = this.run(
      [{ data: input.params }, { data: input.force }, { data: input.torque }, { data: vertices }],
      [maxFrames * FRAME_STRIDE, 1, 1],
      ([p, f, t, v], [o, c, e]) =>
        this.wasm._hh_simulate_on_set(
          p,
          input.degree,
          f,
          t,
          vertices.length ? v : 0,
          vertices.length / 3,
          input.exact ? 1 : 0,
          set,
          o,
          maxFrames,
          c,
          e,
        ),
      [false, true, true],
    );
    const frameCount = count[0];
    const result: SimulationResult = {
      frames: frames.slice(0, frameCount * FRAME_STRIDE),
      frameCount,
      end: SIM_ENDS[end[0]] ?? 'diverged',
    };
    if (result.end === 'diverged')
      result.note = this.wasm.UTF8ToString(this.wasm._hh_last_run_note());
    return result;
  }

  /**
   * A set (formats.md: a static triangle mesh, world coordinates) held in the core with its
   * bounding-volume hierarchy, for simulate's `set`; destroy() frees it. CoreError where the
   * mesh is unusable (no triangles, a bad index, a non-finite coordinate, too many triangles).
   */
  createSet(mesh: TriangleMesh): ContactSet {
    let handle = 0;
    this.run([{ data: mesh.vertices }, { data: mesh.triangles, int: true }], [], ([v, t]) => {
      handle = this.wasm._hh_set_create(v, mesh.vertices.length / 3, t, mesh.triangles.length / 3);
      return handle > 0 ? 0 : 1;
    });
    return new ContactSet(this, handle);
  }

  /** The contact hull of body-frame vertices (at most 48 points, x y z rows; sim/contact_hull.h). */
  contactHull(vertices: Float64Array, maxPoints = 48): Float64Array {
    let count = 0;
    const [out] = this.run([{ data: vertices }], [maxPoints * 3], ([v], [o]) => {
      count = this.wasm._hh_contact_hull(v, vertices.length / 3, maxPoints, o);
      return count > 0 ? 0 : 1;
    });
    return out.slice(0, count * 3);
  }

  /**
   * The added mass of a mesh (centred on its centre of mass) from its equivalent ellipsoid
   * (model.md): principal axes of its area (thin) or volume (solid) second moments, semi-axes
   * half its extents, Lamb's coefficients for a fluid of this density (kg/m³).
   */
  addedMass(mesh: TriangleMesh, kind: 'thin' | 'solid', density: number): AddedMass {
    const [a, b] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [9, 9],
      ([v, t], [ao, bo]) =>
        this.wasm._hh_added_mass(
          v,
          mesh.vertices.length / 3,
          t,
          mesh.triangles.length / 3,
          kind === 'thin' ? 1 : 0,
          density,
          ao,
          bo,
        ),
    );
    const rows = (m: Float64Array) =>
      [0, 1, 2].map((r) => Array.from(m.subarray(3 * r, 3 * r + 3)));
    return { translational: rows(a), rotational: rows(b) };
  }

  /**
   * The thin-shape rotational-lift coefficients c_R (m³, per body axis) of a mesh centred on
   * its centre of mass: π ∫ ℓ(s)² ds over the chords in the plane of its two largest
   * principal extents (presets/rotational_lift.h).
   */
  rotationalLift(mesh: TriangleMesh): [number, number, number] {
    const [c] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [3],
      ([v, t], [o]) =>
        this.wasm._hh_rotational_lift(v, mesh.vertices.length / 3, t, mesh.triangles.length / 3, o),
    );
    return [c[0], c[1], c[2]];
  }

  /**
   * The default c_R of a design (m³, per body axis): the strip integral with the finite-span
   * factor of the planform's aspect ratio and the thickness factor; and its aerodynamic centre
   * per body axis (m, a quarter of the mean chord; presets/rotational_lift.h).
   */
  bodyRotationalLift(
    mesh: TriangleMesh,
    kind: 'thin' | 'solid',
  ): {
    lift: [number, number, number];
    arm: [number, number, number];
  } {
    const [c, arm] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [3, 3],
      ([v, t], [o, a]) =>
        this.wasm._hh_body_rotational_lift(
          v,
          mesh.vertices.length / 3,
          t,
          mesh.triangles.length / 3,
          kind === 'thin' ? 1 : 0,
          o,
          a,
        ),
    );
    return { lift: [c[0], c[1], c[2]], arm: [arm[0], arm[1], arm[2]] };
  }

  /**
   * The surface panels of the rotation coupling (presets/surface_panels.h): at most 16 rows
   * [x, y, z, a·n_x, a·n_y, a·n_z] of a mesh centred on its centre of mass; a solid's are
   * outward and felt on their windward side only.
   */
  surfacePanels(mesh: TriangleMesh, kind: 'thin' | 'solid'): number[][] {
    const [rows, count] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [96, 1],
      ([v, t], [o, n]) =>
        this.wasm._hh_surface_panels(
          v,
          mesh.vertices.length / 3,
          t,
          mesh.triangles.length / 3,
          kind === 'solid' ? 1 : 0,
          o,
          n,
        ),
      [false, true],
    );
    return Array.from({ length: count[0] }, (_, i) => Array.from(rows.subarray(6 * i, 6 * i + 6)));
  }

  massProperties(mesh: TriangleMesh, kind: 'thin' | 'solid', density: number): MassProperties {
    const [mass, com, inertia] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [1, 3, 9],
      ([v, t], [m, c, i]) =>
        this.wasm._hh_mass_properties(
          v,
          mesh.vertices.length / 3,
          t,
          mesh.triangles.length / 3,
          kind === 'thin' ? 1 : 0,
          density,
          m,
          c,
          i,
        ),
    );
    return {
      mass: mass[0],
      centreOfMass: [com[0], com[1], com[2]],
      inertia: [0, 1, 2].map((r) => Array.from(inertia.subarray(3 * r, 3 * r + 3))),
    };
  }

  sampleMeshFields(mesh: TriangleMesh, closed: boolean, samples: number): MeshFields {
    const [force, torque, rot] = this.run(
      [{ data: mesh.vertices }, { data: mesh.triangles, int: true }],
      [samples * 3, samples * 3, 3],
      ([v, t], [f, tq, r]) =>
        this.wasm._hh_sample_mesh_fields(
          v,
          mesh.vertices.length / 3,
          t,
          mesh.triangles.length / 3,
          closed ? 1 : 0,
          samples,
          f,
          tq,
          r,
        ),
    );
    return { force, torque, rotationalDrag: [rot[0], rot[1], rot[2]] };
  }

  lastError(): string {
    return this.wasm.UTF8ToString(this.wasm._hh_last_error());
  }

  /**
   * Copies inputs into the heap, allocates outputs (doubles, or int32 where outInt says so),
   * runs `call`, throws CoreError on a non-zero status, and returns copies of the outputs.
   */
  run(
    inputs: Input[],
    outputSizes: number[],
    call: (inPtrs: Ptr[], outPtrs: Ptr[]) => number,
    outInt: boolean[] = [],
  ): Float64Array[] {
    const wasm = this.wasm;
    const allocated: Ptr[] = [];
    try {
      const inPtrs = inputs.map((input) => {
        if (!input) return 0;
        const n = input.data.length;
        const ptr = wasm._malloc(Math.max(8, n * 8));
        allocated.push(ptr);
        if (input.int) wasm.HEAP32.set(input.data, ptr >> 2);
        else wasm.HEAPF64.set(input.data, ptr >> 3);
        return ptr;
      });
      const outPtrs = outputSizes.map((n) => {
        const ptr = wasm._malloc(Math.max(8, n * 8));
        allocated.push(ptr);
        return ptr;
      });
      const status = call(inPtrs, outPtrs);
      if (status !== 0) throw new CoreError(this.lastError());
      return outPtrs.map((ptr, i) => {
        const n = outputSizes[i];
        if (outInt[i]) return Float64Array.from(wasm.HEAP32.subarray(ptr >> 2, (ptr >> 2) + n));
        return wasm.HEAPF64.slice(ptr >> 3, (ptr >> 3) + n);
      });
    } finally {
      for (const ptr of allocated) wasm._free(ptr);
    }
  }

  private expectLength(what: string, data: ArrayLike<number>, n: number): void {
    if (data.length !== n) throw new CoreError(`${what}: expected ${n} values, got ${data.length}`);
  }
}

/** A set held in the core (HedgehogCore.createSet): a handle to pass to simulate. */
export class ContactSet {
  destroyed = false;
  constructor(
    private readonly core: HedgehogCore,
    readonly handle: number,
  ) {}

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.core.wasm._hh_set_destroy(this.handle);
  }
}

/** The regularised fit for one (M, N, λ, prior): edits, the dense reference, fits from zero. */
export class Fitter {
  /** Set when the core evicted this fitter: ask core.fitter() for a live one. */
  destroyed = false;

  constructor(
    private readonly core: HedgehogCore,
    readonly handle: number,
    readonly samples: number,
    readonly degree: number,
    readonly lambda: number,
    readonly prior: FitPriorName,
  ) {}

  edit(request: EditRequest): FieldState {
    return this.apply(request, false);
  }

  /** The dense form (eq. 3, with the prior's W): the reference the fast form is checked against. */
  editDense(request: EditRequest): FieldState {
    return this.apply(request, true);
  }

  private live(): number {
    if (this.destroyed) throw new Error('Fitter used after the core evicted it');
    return this.handle;
  }

  /**
   * Forms what the fast edit needs beyond the fit from zero (G and P, ~0.15 s at M = 500,
   * N = 30), so that the first edit does not: otherwise that edit builds them.
   */
  prepare(): void {
    this.core.wasm._hh_fitter_prepare(this.live());
  }

  /** Forgets the dense form's cached factor: the next editDense solves from scratch. */
  dropDenseFactor(): void {
    this.core.wasm._hh_fitter_drop_dense_factor(this.live());
  }

  /** Coefficients fitted from A = 0 to target arrows (M x 3): how presets get their fields. */
  fitArrows(target: ArrayLike<number>): FieldState {
    const m3 = this.samples * 3;
    if (target.length !== m3) throw new CoreError(`target arrows: expected ${m3} values`);
    const [coefficients, arrows] = this.core.run(
      [{ data: target }],
      [this.core.shCount(this.degree) * 3, m3],
      ([t], [a, c]) => this.core.wasm._hh_fit_arrows(this.live(), t, a, c),
    );
    return { coefficients, arrows };
  }

  /** C = Y A at the samples. */
  arrows(coefficients: ArrayLike<number>): Float64Array {
    const [c] = this.core.run([{ data: coefficients }], [this.samples * 3], ([a], [o]) =>
      this.core.wasm._hh_arrows(this.live(), a, o),
    );
    return c;
  }

  private apply(r: EditRequest, dense: boolean): FieldState {
    const k3 = this.core.shCount(this.degree) * 3;
    const m3 = this.samples * 3;
    if (r.coefficients.length !== k3) throw new CoreError(`coefficients: expected ${k3} values`);
    if (r.arrows.length !== m3) throw new CoreError(`arrows: expected ${m3} values`);
    if (r.weights && r.weights.length !== r.indices.length) {
      throw new CoreError('weights: expected one per index');
    }
    const op = EDIT_OPS[r.op];
    if (op === undefined) throw new CoreError(`unknown operation "${String(r.op)}"`);
    const wasm = this.core.wasm;
    const [coefficients, arrows] = this.core.run(
      [
        { data: r.coefficients },
        { data: r.arrows },
        r.originArrows ? { data: r.originArrows } : null,
        { data: r.params.length ? r.params : [0] },
        { data: r.indices.length ? r.indices : [0], int: true },
        r.weights ? { data: r.weights } : null,
      ],
      [k3, m3],
      ([a, c, o, p, i, w], [ao, co]) =>
        (dense ? wasm._hh_edit_dense : wasm._hh_edit).call(
          wasm,
          this.live(),
          a,
          c,
          o,
          op,
          p,
          i,
          w,
          r.indices.length,
          ao,
          co,
        ),
    );
    return { coefficients, arrows };
  }
}

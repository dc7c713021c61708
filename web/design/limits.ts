// Bounds a design and an edit must stay within, and the size limits of untrusted input text:
// one place for the numbers that validation, the editor and the CLI refuse beyond. The
// simulation block's ranges live in sim-layout.ts (SIM_FIELDS, shared with the C++ core);
// the figures here that concern it are read from that table, so that nothing disagrees.
import { layoutField, type LayoutField } from './sim-layout.js';

function simField(key: string): LayoutField {
  const f = layoutField(key);
  if (!f) throw new Error(`sim-layout.ts has no field ${key}`);
  return f;
}

export const MIN_DEGREE = 0;
export const MAX_DEGREE = 60;
export const MIN_SAMPLES = 1;
export const MAX_SAMPLES = 100_000;
/** s; a run is at most one hour of motion (SIM_FIELDS' sim.duration). */
export const MAX_DURATION = simField('sim.duration').max;
/** Output frames per second (SIM_FIELDS' sim.fps). */
export const MAX_FPS = simField('sim.fps').max;
/**
 * Integration steps of one run: frame intervals floor(duration·fps + 1e−6) times steps per
 * frame max(1, ceil(1/(fps·dt) − 1e−9)), as the core counts them (simulation.cpp).
 */
export const MAX_STEPS = 1e8;
/** The fit's λ: 0 (interpolate) up to a regularisation that keeps every arrow as it was. */
export const MAX_LAMBDA = 1e6;
/** body.meshScale: the mesh drawn and used for contact, scaled (a similar shape). */
export const MIN_MESH_SCALE = 1e-3;
export const MAX_MESH_SCALE = 1e3;
/** A scale edit's factor lies in [MIN_FACTOR, MAX_FACTOR] (so 0 and 1e12 are refused). */
export const MIN_FACTOR = 1e-6;
export const MAX_FACTOR = 1e6;
/** Inertia symmetry tolerance, relative to the largest entry's magnitude. */
export const INERTIA_SYMMETRY_TOLERANCE = 1e-9;
/**
 * Each Cholesky pivot of the inertia must exceed this times its largest diagonal entry:
 * a condition number beyond ~1e12 is singular for the simulation.
 */
export const INERTIA_PIVOT_TOLERANCE = 1e-12;
/** A quaternion or axis whose length is within this of 1 is kept as written (no rounding drift). */
export const UNIT_LENGTH_TOLERANCE = 1e-12;
/** Longest design or edit text read, in UTF-16 code units (about bytes for JSON). */
export const MAX_TEXT_LENGTH = 50 * 1024 * 1024;
/** Deepest nesting of arrays and objects accepted (a design itself needs 4). */
export const MAX_NESTING = 64;

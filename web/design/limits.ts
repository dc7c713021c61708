// Bounds a design and an edit must stay within, and the size limits of untrusted input text:
// one place for the numbers that validation, the editor and the CLI refuse beyond.

export const MIN_DEGREE = 0;
export const MAX_DEGREE = 60;
export const MIN_SAMPLES = 1;
export const MAX_SAMPLES = 100_000;
/** s; a run is at most one hour of motion. */
export const MAX_DURATION = 3600;
export const MAX_FPS = 1000;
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

// Checks that a body's inertia tensor is usable by the simulation: symmetric (to a relative
// tolerance) and positive definite (by a Cholesky factorisation of its symmetric part).
import { INERTIA_PIVOT_TOLERANCE, INERTIA_SYMMETRY_TOLERANCE } from './limits.js';

/** A 3×3 matrix as rows (a Mat3 or number[][] of 3 rows of 3). */
type Matrix3 = readonly (readonly number[])[];

/** Whether |I_ij − I_ji| ≤ 1e−9 · max |I_kl| for every pair. */
export function isSymmetric(m: Matrix3): boolean {
  let scale = 0;
  for (const row of m) for (const x of row) scale = Math.max(scale, Math.abs(x));
  const tolerance = INERTIA_SYMMETRY_TOLERANCE * scale;
  return (
    Math.abs(m[0][1] - m[1][0]) <= tolerance &&
    Math.abs(m[0][2] - m[2][0]) <= tolerance &&
    Math.abs(m[1][2] - m[2][1]) <= tolerance
  );
}

/**
 * Whether the symmetric part of a matrix is positive definite: its Cholesky factorisation
 * (lower triangle, off-diagonal pairs averaged) exists with every pivot above 1e−12 times the
 * largest diagonal entry, so that a numerically singular tensor, such as that of an ideal
 * rod, is refused rather than blowing up the simulation.
 */
export function isPositiveDefinite(m: Matrix3): boolean {
  const a10 = (m[1][0] + m[0][1]) / 2;
  const a20 = (m[2][0] + m[0][2]) / 2;
  const a21 = (m[2][1] + m[1][2]) / 2;
  const largest = Math.max(m[0][0], m[1][1], m[2][2]);
  if (!(largest > 0)) return false;
  const floor = INERTIA_PIVOT_TOLERANCE * largest;
  const p0 = m[0][0];
  if (!(p0 > floor)) return false;
  const l00 = Math.sqrt(p0);
  const l10 = a10 / l00;
  const l20 = a20 / l00;
  const p1 = m[1][1] - l10 * l10;
  if (!(p1 > floor)) return false;
  const l11 = Math.sqrt(p1);
  const l21 = (a21 - l20 * l10) / l11;
  const p2 = m[2][2] - l20 * l20 - l21 * l21;
  return p2 > floor;
}

/**
 * The eigenvalues of the symmetric part of a 3×3 matrix, ascending (closed form: the
 * trigonometric solution of the characteristic cubic, exact for diagonal matrices).
 */
export function symmetricEigenvalues(m: Matrix3): [number, number, number] {
  const a = m[0][0];
  const b = m[1][1];
  const c = m[2][2];
  const d = (m[0][1] + m[1][0]) / 2;
  const e = (m[1][2] + m[2][1]) / 2;
  const f = (m[0][2] + m[2][0]) / 2;
  const off = d * d + e * e + f * f;
  if (off === 0) return [a, b, c].sort((x, y) => x - y) as [number, number, number];
  const q = (a + b + c) / 3;
  const p = Math.sqrt(((a - q) ** 2 + (b - q) ** 2 + (c - q) ** 2 + 2 * off) / 6);
  // B = (M − qI) / p; r = det(B) / 2 in [−1, 1].
  const [ba, bb, bc, bd, be, bf] = [(a - q) / p, (b - q) / p, (c - q) / p, d / p, e / p, f / p];
  const det = ba * (bb * bc - be * be) - bd * (bd * bc - be * bf) + bf * (bd * be - bb * bf);
  const r = Math.max(-1, Math.min(1, det / 2));
  const phi = Math.acos(r) / 3;
  const largest = q + 2 * p * Math.cos(phi);
  const smallest = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
  return [smallest, 3 * q - largest - smallest, largest];
}
